// gustload/analysis: Analyses: validation and lag fit, certification gust loads, cabin envelope,
// hazard, hazard maps of radar turbulence fields, EDR, wind derivation, batch runs over files.
// Uses every layer below it.
// hazard, EDR, wind derivation, batch runs over files, PSDs. Uses every layer below it.
#pragma once

#include "gustload/analysis/batch_files.hpp"
#include "gustload/analysis/cabin_envelope.hpp"
#include "gustload/analysis/derive_wind.hpp"
#include "gustload/analysis/edr.hpp"
#include "gustload/analysis/exceedance.hpp"
#include "gustload/analysis/forecast.hpp"
#include "gustload/analysis/gust_loads.hpp"
#include "gustload/analysis/hazard.hpp"
#include "gustload/analysis/hazard_map.hpp"
#include "gustload/analysis/hazard_map_file.hpp"
#include "gustload/analysis/psd.hpp"
#include "gustload/analysis/validation.hpp"
