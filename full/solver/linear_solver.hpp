#pragma once
/// \file linear_solver.hpp
/// Sparse direct solves through SuiteSparse: CHOLMOD for symmetric tangents (supernodal LLᵀ, with a
/// fallback to LDLᵀ when the tangent is indefinite), UMFPACK for unsymmetric ones (friction).
/// The symbolic analysis is kept while the sparsity fingerprint is unchanged.
///
/// Example:
///   SparseLinearSolver ls;
///   if (ls.factorize(K, pattern.fingerprint(), /*symmetric=*/true)) dx = ls.solve(-r);

#include <Eigen/SparseCore>
#include <cstdint>
#include <memory>

namespace heddle::full {

class SparseLinearSolver {
 public:
  SparseLinearSolver();
  ~SparseLinearSolver();
  SparseLinearSolver(const SparseLinearSolver&) = delete;
  SparseLinearSolver& operator=(const SparseLinearSolver&) = delete;

  /// Numeric factorization of A (and symbolic analysis when the pattern is new). Returns false when A
  /// is numerically singular for every method tried; the caller treats that as a failed iteration.
  bool factorize(const Eigen::SparseMatrix<double>& A, std::uint64_t fingerprint, bool symmetric);
  /// Solves A y = b with the last successful factorization.
  Eigen::VectorXd solve(const Eigen::VectorXd& b);
  /// The method used by the last factorization, for reports.
  const char* method() const;

  double analyze_seconds = 0;
  double factorize_seconds = 0;
  double solve_seconds = 0;
  int analyses = 0;
  int factorizations = 0;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heddle::full
