// Helpers shared by the tests: independent reference computations that do not go through the code
// under test.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "gustload/model/aircraft.hpp"
#include "gustload/model/coefficients.hpp"
#include "gustload/numerics/polynomial.hpp"

namespace gustload::testing {

// sqrt(mean of squares) of x[last-n+1 .. last], summed directly in long double: the reference of
// every trailing-window rms test (hazard, streaming hazard, forecast).
inline double direct_rms(const std::vector<double>& x, std::size_t last, std::size_t n) {
  long double s = 0;
  for (std::size_t i = last + 1 - n; i <= last; ++i) s += static_cast<long double>(x[i]) * x[i];
  return static_cast<double>(std::sqrt(s / static_cast<long double>(n)));
}

inline double relative_difference(std::complex<double> a, std::complex<double> b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale == 0.0 ? 0.0 : std::abs(a - b) / scale;
}

/// Largest |x - y| over the largest |y|: a difference relative to the signal's size.
inline double max_difference_over_scale(const std::vector<double>& x,
                                        const std::vector<double>& y) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    diff = std::max(diff, std::abs(x[i] - y[i]));
    scale = std::max(scale, std::abs(y[i]));
  }
  return scale == 0.0 ? diff : diff / scale;
}

/// Frequencies s = sigma + j w spanning the short period, the lag and the Nyquist range of h = 0.02
/// s.
inline std::vector<std::complex<double>> test_frequencies() {
  std::vector<std::complex<double>> s;
  for (double w : {0.01, 0.1, 0.5, 1.0, 2.0, 3.0, 5.0, 10.0, 30.0, 100.0, 157.0, 500.0, 2000.0}) {
    s.emplace_back(0.0, w);
    s.emplace_back(-0.3 * w, w);
    s.emplace_back(0.2 * w, 0.5 * w);
  }
  return s;
}

/// Controllable canonical realisation of a strictly proper N(s)/prod(s - p) (independent of the
/// library's state-space construction).
struct Realisation {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
  double D = 0;
};
inline Realisation canonical_realisation(const Polynomial& numerator,
                                         const std::vector<std::complex<double>>& poles) {
  const Polynomial den = Polynomial::from_roots(poles);
  const int n = static_cast<int>(poles.size());
  Realisation r;
  r.A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) r.A(i, i + 1) = 1.0;
  for (int i = 0; i < n; ++i) r.A(n - 1, i) = -den[static_cast<std::size_t>(i)];
  r.B = Eigen::VectorXd::Zero(n);
  r.B(n - 1) = 1.0;
  // Proper part: N = D den + remainder.
  r.D = numerator[static_cast<std::size_t>(n)];
  r.C = Eigen::RowVectorXd::Zero(n);
  for (int i = 0; i < n; ++i)
    r.C(i) = numerator[static_cast<std::size_t>(i)] - r.D * den[static_cast<std::size_t>(i)];
  return r;
}

/// Classical RK4 with `substeps` steps per sample interval on x' = A x + B u(t), u linear between
/// samples (exact input for the triangle hold), from rest; y_k = C x(t_k) + D u_k.
inline std::vector<double> rk4_piecewise_linear(const Eigen::MatrixXd& A, const Eigen::VectorXd& B,
                                                const Eigen::RowVectorXd& C, double D,
                                                const std::vector<double>& u, double h,
                                                int substeps) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
  std::vector<double> y(u.size());
  double previous = 0.0;  // u(-h) = 0: rest
  const double dt = h / substeps;
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double u0 = previous, u1 = u[k];
    auto input = [&](double tau) { return u0 + (u1 - u0) * tau / h; };
    for (int i = 0; i < substeps; ++i) {
      const double t = i * dt;
      const Eigen::VectorXd k1 = A * x + B * input(t);
      const Eigen::VectorXd k2 = A * (x + 0.5 * dt * k1) + B * input(t + 0.5 * dt);
      const Eigen::VectorXd k3 = A * (x + 0.5 * dt * k2) + B * input(t + 0.5 * dt);
      const Eigen::VectorXd k4 = A * (x + dt * k3) + B * input(t + dt);
      x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    y[k] = C.dot(x) + D * u[k];
    previous = u[k];
  }
  return y;
}

/// Deterministic, smooth-ish random wind (ft/s) for cross-checks.
inline std::vector<double> test_wind(std::size_t n, unsigned seed = 7) {
  std::vector<double> u(n);
  unsigned state = seed;
  double value = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    state = state * 1664525u + 1013904223u;
    value = 0.9 * value + 3.0 * ((state >> 8) / 16777216.0 - 0.5);
    u[k] = value;
  }
  return u;
}

/// The built-in aircraft at a condition with the derivatives changed (for real/repeated poles).
inline FlightPoint modified_point(const std::string& condition, StabilityDerivatives d) {
  FlightPoint p = resolve(boeing_757_200(), condition);
  p.derivatives = d;
  return p;
}

}  // namespace gustload::testing
