// gustload/base: Base layer: errors, quantities and their ranges, units, text helpers, name
// suggestions, record sampling models. Uses nothing of gustload.
#pragma once

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/sampling.hpp"
#include "gustload/base/suggest.hpp"
#include "gustload/base/text.hpp"
#include "gustload/base/units.hpp"
