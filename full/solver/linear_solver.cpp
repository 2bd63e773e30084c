#include "full/solver/linear_solver.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <chrono>
#include <limits>

#include "full/solver/gmres.hpp"
#include "src/core/stopwatch.hpp"

namespace heddle::full {

namespace {
using Matrix = Eigen::SparseMatrix<double>;
using Clock = std::chrono::steady_clock;
using Ldlt = Eigen::CholmodSimplicialLDLT<Matrix, Eigen::Lower>;

template <class Solver>
void quiet(Solver& s) {
  s.cholmod().print = 0;  // non-positive-definite is an expected outcome here, not a warning to print
}

/// For each stored entry k of a structurally symmetric CSC matrix, the index of its mirror entry.
/// Empty when the pattern is not symmetric.
std::vector<int> mirror_index(const Matrix& A) {
  std::vector<int> mirror(A.nonZeros(), -1);
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  std::vector<int> next(outer, outer + A.outerSize());  // next unmatched entry of each column
  // Row i of column j ↔ row j of column i. Columns are scanned in order, so the entries of column
  // i with row j < i are met in increasing j: a per-column cursor finds each mirror in O(1).
  for (int j = 0; j < A.outerSize(); ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int i = inner[k];
      if (i < j) continue;
      int& m = next[i];
      if (m >= outer[i + 1] || inner[m] != j) return {};
      mirror[k] = m, mirror[m] = k;
      ++m;
    }
  for (int k : mirror)
    if (k < 0) return {};
  return mirror;
}
constexpr int kMaxKrylov = 40;              // GMRES iterations (no restart) before the LU fallback
constexpr double kKrylovTolerance = 1e-10;  // on ‖b − A y‖ / ‖b‖, per GMRES cycle
constexpr int kMaxRefinements = 3;          // refinement steps on the true residual

/// Symbolic analysis when the pattern is new, then the numeric factorization; timings and counts
/// go into `stats`.
template <class Solver>
bool factor(Solver& solver, const Matrix& M, bool& ready, std::uint64_t& pattern, std::uint64_t fingerprint,
            SparseLinearSolver& stats) {
  if (!ready || pattern != fingerprint) {
    const auto t0 = Clock::now();
    solver.analyzePattern(M);
    stats.analyze_seconds += seconds_since(t0);
    ++stats.analyses;
    ready = true;
    pattern = fingerprint;
  }
  const auto t0 = Clock::now();
  solver.factorize(M);
  stats.factorize_seconds += seconds_since(t0);
  ++stats.factorizations;
  return solver.info() == Eigen::Success;
}
}  // namespace

enum class Method { none, llt, ldlt, ldlt_gmres, lu };

struct SparseLinearSolver::Impl {
  Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> llt;
  Ldlt ldlt;
  Ldlt sym_ldlt;  // LDLᵀ of the symmetric part of an unsymmetric A
  Eigen::UmfPackLU<Matrix> lu;
  std::uint64_t llt_pattern = 0, ldlt_pattern = 0, sym_pattern = 0, lu_pattern = 0;
  bool llt_ready = false, ldlt_ready = false, sym_ready = false, lu_ready = false;
  bool indefinite_seen = false;  // once LLᵀ failed for this pattern, go straight to LDLᵀ
  Method active = Method::none;
  const Matrix* unsymmetric = nullptr;  // A of the last unsymmetric factorization
  std::uint64_t unsymmetric_pattern = 0;
  Matrix sym;  // (A + Aᵀ)/2 on A's pattern
  std::vector<int> mirror;
  std::uint64_t mirror_pattern = 0;
};

SparseLinearSolver::SparseLinearSolver() : impl_(std::make_unique<Impl>()) {
  quiet(impl_->llt);
  quiet(impl_->ldlt);
  quiet(impl_->sym_ldlt);
}
SparseLinearSolver::~SparseLinearSolver() = default;

bool SparseLinearSolver::factorize(const Matrix& A, std::uint64_t fingerprint, bool symmetric) {
  Impl& s = *impl_;
  s.active = Method::none;
  auto run = [&](auto& solver, const Matrix& M, bool& ready, std::uint64_t& pattern) {
    return factor(solver, M, ready, pattern, fingerprint, *this);
  };
  if (!symmetric) {
    s.unsymmetric = &A;
    s.unsymmetric_pattern = fingerprint;
    if (s.mirror_pattern != fingerprint || s.mirror.empty()) {
      s.mirror = mirror_index(A);
      s.mirror_pattern = fingerprint;
      if (!s.mirror.empty()) s.sym = A;  // takes the pattern
    }
    if (unsymmetric_method_ == Unsymmetric::gmres_on_symmetric_part && !s.mirror.empty()) {
      const double* a = A.valuePtr();
      double* v = s.sym.valuePtr();
      for (std::size_t k = 0; k < s.mirror.size(); ++k)
        v[k] = 0.5 * (a[k] + a[s.mirror[k]]);
      if (run(s.sym_ldlt, s.sym, s.sym_ready, s.sym_pattern)) {
        s.active = Method::ldlt_gmres;
        return true;
      }
    }
    if (run(s.lu, A, s.lu_ready, s.lu_pattern)) s.active = Method::lu;
    return s.active != Method::none;
  }
  if (s.llt_pattern != fingerprint) s.indefinite_seen = false;
  if (!s.indefinite_seen) {
    if (run(s.llt, A, s.llt_ready, s.llt_pattern)) {
      s.active = Method::llt;
      return true;
    }
    s.indefinite_seen = true;
  }
  if (run(s.ldlt, A, s.ldlt_ready, s.ldlt_pattern)) {
    s.active = Method::ldlt;
    return true;
  }
  if (run(s.lu, A, s.lu_ready, s.lu_pattern)) s.active = Method::lu;  // last resort: pivoting LU
  return s.active != Method::none;
}

Eigen::VectorXd SparseLinearSolver::solve(const Eigen::VectorXd& b) {
  const auto t0 = Clock::now();
  Impl& s = *impl_;
  Eigen::VectorXd y;
  switch (s.active) {
    case Method::llt:
      y = s.llt.solve(b);
      break;
    case Method::ldlt:
      y = s.ldlt.solve(b);
      break;
    case Method::ldlt_gmres: {
      // Right-preconditioned GMRES (gmres.hpp): it stops on the true residual, ‖b − A y‖ <= 1e-10
      // ‖b‖. Where round-off leaves the computed residual above that, refinement (GMRES on the
      // residual) brings it down while each step at least halves it. Newton needs it that small: a
      // residual left at 1e-8 ‖b‖ doubled column 1's Newton iterations, while refining on to the
      // round-off level of a direct solve cost 2.5 times the Krylov iterations on two-heddles and
      // saved no Newton iteration (docs/benchmarks.md).
      const Matrix& A = *s.unsymmetric;
      const LinearOperator apply_A = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
        out.noalias() = A * v;
      };
      const LinearOperator apply_Minv = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
        out = s.sym_ldlt.solve(v);
      };
      const GmresSettings gs{.tolerance = kKrylovTolerance, .max_iterations = kMaxKrylov};
      y = Eigen::VectorXd::Zero(b.size());
      GmresResult g = gmres_right(apply_A, apply_Minv, b, y, gs);
      krylov_iterations += g.iterations;
      bool converged = g.converged;
      Eigen::VectorXd residual = b - A * y;
      double norm = residual.norm();
      for (int k = 0; converged && k < kMaxRefinements && norm > kKrylovTolerance * b.norm(); ++k) {
        Eigen::VectorXd correction;  // A δ = b − A y, to the same relative tolerance
        g = gmres_right(apply_A, apply_Minv, residual, correction, gs);
        krylov_iterations += g.iterations;
        const Eigen::VectorXd better = y + correction;
        Eigen::VectorXd r2 = b - A * better;
        if (!(r2.norm() < 0.5 * norm)) break;  // stagnated at round-off
        y = better, residual = std::move(r2), norm = residual.norm();
      }
      if (converged && y.allFinite()) break;
      ++lu_fallbacks;
      solve_seconds += seconds_since(t0);
      if (!factor(s.lu, *s.unsymmetric, s.lu_ready, s.lu_pattern, s.unsymmetric_pattern, *this)) {
        s.active = Method::none;
        return Eigen::VectorXd::Constant(b.size(), std::numeric_limits<double>::quiet_NaN());
      }
      s.active = Method::lu;
      return solve(b);
    }
    case Method::lu:
      y = s.lu.solve(b);
      break;
    case Method::none:
      y = Eigen::VectorXd::Constant(b.size(), std::numeric_limits<double>::quiet_NaN());
      break;
  }
  solve_seconds += seconds_since(t0);
  return y;
}

void SparseLinearSolver::forget_failures() {
  impl_->indefinite_seen = false;
}

const char* SparseLinearSolver::method() const {
  switch (impl_->active) {
    case Method::llt:
      return "CHOLMOD supernodal LLt";
    case Method::ldlt:
      return "CHOLMOD simplicial LDLt";
    case Method::ldlt_gmres:
      return "GMRES preconditioned by CHOLMOD LDLt of the symmetric part";
    case Method::lu:
      return "UMFPACK LU";
    default:
      return "none";
  }
}

}  // namespace heddle::full
