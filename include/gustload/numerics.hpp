// gustload/numerics: Numerics: polynomials and rational functions, the delta form, load statistics,
// vector-kernel dispatch. Uses base.
#pragma once

#include "gustload/numerics/compensated_sum.hpp"
#include "gustload/numerics/delta_form.hpp"
#include "gustload/numerics/level_crossings.hpp"
#include "gustload/numerics/load_statistics.hpp"
#include "gustload/numerics/polynomial.hpp"
#include "gustload/numerics/simd.hpp"
