#pragma once
/// \file linear_solver.hpp
/// Sparse direct solves through SuiteSparse.
///
/// Symmetric tangents (no friction): CHOLMOD supernodal LLᵀ, with a fallback to simplicial LDLᵀ
/// when the tangent is indefinite.
///
/// Unsymmetric tangents (sliding friction): K = S + W with S = (K + Kᵀ)/2. The skew part W is tiny
/// against the stiff parts (measured ‖W‖/‖K‖ ≈ 4e-7 on the single-heddle tangent) but not against
/// the yarn's soft modes, so S alone is not a good Newton tangent (plain iterative refinement with
/// S⁻¹ diverges there). We factorize S with CHOLMOD LDLᵀ and solve K y = b with GMRES preconditioned
/// by S⁻¹ (on the right, so that it stops on the true residual; gmres.hpp), which converges in a
/// handful of iterations (a low-rank perturbation of the identity) while few contacts slide: whole
/// tiny-heddle runs take 0.27 of the time they take with UMFPACK, with the same iterations. Where
/// many slide (a warp column of interlock-28) GMRES takes 17 to 25 iterations per solve, and a KLU LU
/// of K is cheaper: Unsymmetric::automatic, the default, starts every Newton solve (forget_failures)
/// with GMRES and switches to KLU for the rest of that solve after a GMRES solve of more than 12
/// iterations. UMFPACK LU of K is the fallback when neither works (docs/benchmarks.md).
///
/// Before factorizing, entries stored as zero together with their mirror are dropped (the pattern
/// holds the blocks of every contact element, and an open contact's are zero): on interlock-28's
/// column 4 that leaves 58 % of the stored entries and a quarter of the LDLᵀ's flops. The symbolic
/// analyses are kept while the pattern of what is left is unchanged.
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
  /// How unsymmetric matrices are solved: automatic (above), or one method alone for comparison.
  enum class Unsymmetric { automatic, gmres_on_symmetric_part, klu, umfpack };

  SparseLinearSolver();
  ~SparseLinearSolver();
  SparseLinearSolver(const SparseLinearSolver&) = delete;
  SparseLinearSolver& operator=(const SparseLinearSolver&) = delete;

  /// Numeric factorization of A (and symbolic analysis when the pattern is new). Returns false when A
  /// is numerically singular for every method tried; the caller treats that as a failed iteration.
  /// A must have a structurally symmetric pattern and must stay alive and unchanged until the last
  /// solve() with this factorization (the unsymmetric path applies A in GMRES).
  bool factorize(const Eigen::SparseMatrix<double>& A, std::uint64_t fingerprint, bool symmetric);
  /// Solves A y = b with the last successful factorization.
  Eigen::VectorXd solve(const Eigen::VectorXd& b);
  /// Forgets which method failed before (LLᵀ on an indefinite pattern), so that the next
  /// factorizations take the same path whatever was solved earlier: a solve then depends only on
  /// its matrices, and a resumed run repeats an uninterrupted one bit for bit.
  void forget_failures();
  void set_unsymmetric_method(Unsymmetric m) { unsymmetric_method_ = m; }
  /// The method used by the last solve, for reports.
  const char* method() const;

  double analyze_seconds = 0;
  double factorize_seconds = 0;  ///< numeric factorizations, with the copies that drop zero couplings
  double solve_seconds = 0;
  int analyses = 0;
  int factorizations = 0;
  int krylov_iterations = 0;  ///< GMRES iterations over all unsymmetric solves
  int lu_fallbacks = 0;       ///< unsymmetric solves that GMRES or KLU did not finish (UMFPACK then)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Unsymmetric unsymmetric_method_ = Unsymmetric::automatic;
};

}  // namespace heddle::full
