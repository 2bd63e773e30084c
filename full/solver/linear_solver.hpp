#pragma once
/// \file linear_solver.hpp
/// Sparse direct solves through SuiteSparse.
///
/// Symmetric tangents (no friction): CHOLMOD supernodal LLᵀ, with a fallback to simplicial LDLᵀ
/// when the tangent is indefinite.
///
/// Unsymmetric tangents (sliding friction), Unsymmetric::automatic (the default): a block LU on the
/// 9 × 9 node blocks (block_lu.hpp: AMD on the node graph, fixed-size dense block kernels, pivoting
/// within the diagonal blocks only), refined on the true residual. Where a diagonal block cannot be
/// pivoted within itself, or refinement leaves the residual above 1e-6 ‖b‖, KLU (a scalar sparse LU
/// that pivots across blocks) takes over for that solve, and UMFPACK when KLU fails too
/// (lu_fallbacks counts both). On interlock-28's 8,280-DOF column tangents the block LU factorizes
/// in 1.3 ms where KLU takes 3.6 to 5.6 ms (refactorization with a kept row order) and CHOLMOD's
/// LDLᵀ of the symmetric part 4.4 ms (docs/benchmarks.md, nineteenth session).
///
/// Unsymmetric::gmres_on_symmetric_part: K = S + W with S = (K + Kᵀ)/2. The skew part W is tiny
/// against the stiff parts (measured ‖W‖/‖K‖ ≈ 4e-7 on the single-heddle tangent) but not against
/// the yarn's soft modes, so S alone is not a good Newton tangent (plain iterative refinement with
/// S⁻¹ diverges there). S is factorized with CHOLMOD LDLᵀ and K y = b solved with GMRES
/// preconditioned by S⁻¹ (on the right, so that it stops on the true residual; gmres.hpp), which
/// converges in a handful of iterations while few contacts slide, and in 17 to 25 where many do.
/// Unsymmetric::klu and ::umfpack use that LU alone.
///
/// The tangent comes as a BlockMatrix (block_sparsity.hpp). Its pattern holds the blocks of every
/// contact element, and an open contact writes none: only the blocks written, their mirrors and the
/// diagonal ones are factorized (on interlock-28's column 4, 58 % of the pattern's entries), and
/// within one Newton solve every block kept before stays kept, so that a contact opening for an
/// iterate does not change the structure back and forth. The symbolic analyses are kept while the
/// structure of what is kept is unchanged. The block LU works on those blocks in place; the scalar
/// methods (and the fallbacks) get them as a CSC matrix, from which entries stored as zero together
/// with their mirror are dropped too.
///
/// A scalar CSC matrix can be given instead (any pattern; structurally symmetric for GMRES);
/// Unsymmetric::automatic then takes it as 9 × 9 blocks when its size allows.
///
/// Example:
///   SparseLinearSolver ls;
///   if (ls.factorize(K, /*symmetric=*/true)) dx = ls.solve(-r);

#include <Eigen/SparseCore>
#include <cstdint>
#include <memory>

#include "full/solver/block_sparsity.hpp"

namespace heddle::full {

class SparseLinearSolver {
 public:
  /// How unsymmetric matrices are solved: automatic (above), or one method alone for comparison.
  enum class Unsymmetric { automatic, gmres_on_symmetric_part, klu, umfpack };

  SparseLinearSolver();
  ~SparseLinearSolver();
  SparseLinearSolver(const SparseLinearSolver&) = delete;
  SparseLinearSolver& operator=(const SparseLinearSolver&) = delete;

  /// Numeric factorization of the tangent A (and symbolic analysis when the structure of its kept
  /// blocks is new). Returns false when A is numerically singular for every method tried; the caller
  /// treats that as a failed iteration. A must stay alive and unchanged until the last solve() with
  /// this factorization (refinement applies it).
  bool factorize(const BlockMatrix& A, bool symmetric);
  /// The same for a scalar matrix; `fingerprint` identifies its pattern (equal fingerprints, equal
  /// patterns) for the reuse of symbolic analyses.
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
  int lu_fallbacks = 0;       ///< unsymmetric factorizations or solves that the block LU, GMRES or KLU
                              ///< did not finish (KLU, or UMFPACK, then)

 private:
  struct Impl;
  /// The scalar methods on A (the block LU excepted).
  bool factorize_scalar(const Eigen::SparseMatrix<double>& A, std::uint64_t fingerprint, bool symmetric);
  std::unique_ptr<Impl> impl_;
  Unsymmetric unsymmetric_method_ = Unsymmetric::automatic;
};

}  // namespace heddle::full
