#pragma once
/// \file beam_cases.hpp
/// The beam verification cases, built and solved with the full model: Mattiasson's cantilever and the
/// pure-bending roll-up. Each returns the FE figures next to the closed form of elastica.hpp.
///
/// Both use a straight beam of length L = 1 m along x, d1 = e_y, steel-like E = 210 GPa, a circular
/// section of radius L / slenderness, clamped at x = 0 (all 9 DOFs of the root node held).
///
/// Example:
///   CantileverResult r = run_cantilever({.load = 10, .elements = 20});
///   double err = r.fe.w_over_L - r.reference.w_over_L;

#include "full/solver/load_path.hpp"
#include "full/verify/elastica.hpp"

namespace heddle::full {

struct CantileverSpec {
  double load = 1;  ///< K = P L² / (E I)
  int elements = 20;
  double slenderness = 1000;  ///< L / R
  double poisson = 0.3;
};

struct CantileverResult {
  CantileverSpec spec;
  ElasticaTip fe{};
  ElasticaTip reference{};
  PathResult path;
  double seconds = 0;
};

/// Throws std::invalid_argument on a bad spec (K outside (0, kMaxElasticaLoad], elements < 1,
/// slenderness <= 1).
CantileverResult run_cantilever(const CantileverSpec& spec);

struct RollupSpec {
  double fraction = 1;  ///< F: M = F 2π E I / L
  int elements = 20;
  double slenderness = 1000;
  double poisson = 0.3;
};

struct RollupResult {
  RollupSpec spec;
  double x_over_L = 0, y_over_L = 0;  ///< FE tip
  RollupTip reference{};
  double tip_error_over_L = 0;  ///< distance from the exact tip / L
  PathResult path;
  double seconds = 0;
};

RollupResult run_rollup(const RollupSpec& spec);

}  // namespace heddle::full
