#pragma once
// Shared helpers for the full/ tests: reproducible random states and central differences.

#include <Eigen/Core>
#include <functional>
#include <random>

namespace heddle::test {

inline std::mt19937& rng() {
  static std::mt19937 g(20261214);
  return g;
}

inline double uniform(double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng());
}

template <int N>
Eigen::Matrix<double, N, 1> random_vector(int n = N, double amplitude = 1) {
  Eigen::Matrix<double, N, 1> v(n);
  for (int i = 0; i < n; ++i)
    v[i] = uniform(-amplitude, amplitude);
  return v;
}

/// Central-difference gradient of f at x with step h.
template <class Vec>
Vec fd_gradient(const std::function<double(const Vec&)>& f, Vec x, double h) {
  Vec g(x.size());
  for (int i = 0; i < x.size(); ++i) {
    const double xi = x[i];
    x[i] = xi + h;
    const double fp = f(x);
    x[i] = xi - h;
    const double fm = f(x);
    x[i] = xi;
    g[i] = (fp - fm) / (2 * h);
  }
  return g;
}

}  // namespace heddle::test
