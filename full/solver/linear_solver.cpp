#include "full/solver/linear_solver.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <chrono>

#include "src/core/stopwatch.hpp"

namespace heddle::full {

namespace {
using Matrix = Eigen::SparseMatrix<double>;
using Clock = std::chrono::steady_clock;

template <class Solver>
void quiet(Solver& s) {
  s.cholmod().print = 0;  // non-positive-definite is an expected outcome here, not a warning to print
}
}  // namespace

enum class Method { none, llt, ldlt, lu };

struct SparseLinearSolver::Impl {
  Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> llt;
  Eigen::CholmodSimplicialLDLT<Matrix, Eigen::Lower> ldlt;
  Eigen::UmfPackLU<Matrix> lu;
  std::uint64_t llt_pattern = 0, ldlt_pattern = 0, lu_pattern = 0;
  bool llt_ready = false, ldlt_ready = false, lu_ready = false;
  bool indefinite_seen = false;  // once LLᵀ failed for this pattern, go straight to LDLᵀ
  Method active = Method::none;
};

SparseLinearSolver::SparseLinearSolver() : impl_(std::make_unique<Impl>()) {
  quiet(impl_->llt);
  quiet(impl_->ldlt);
}
SparseLinearSolver::~SparseLinearSolver() = default;

bool SparseLinearSolver::factorize(const Matrix& A, std::uint64_t fingerprint, bool symmetric) {
  Impl& s = *impl_;
  s.active = Method::none;
  auto run = [&](auto& solver, bool& ready, std::uint64_t& pattern) {
    if (!ready || pattern != fingerprint) {
      const auto t0 = Clock::now();
      solver.analyzePattern(A);
      analyze_seconds += seconds_since(t0);
      ++analyses;
      ready = true;
      pattern = fingerprint;
    }
    const auto t0 = Clock::now();
    solver.factorize(A);
    factorize_seconds += seconds_since(t0);
    ++factorizations;
    return solver.info() == Eigen::Success;
  };
  if (!symmetric) {
    if (run(s.lu, s.lu_ready, s.lu_pattern)) s.active = Method::lu;
    return s.active != Method::none;
  }
  if (s.llt_pattern != fingerprint) s.indefinite_seen = false;
  if (!s.indefinite_seen) {
    if (run(s.llt, s.llt_ready, s.llt_pattern)) {
      s.active = Method::llt;
      return true;
    }
    s.indefinite_seen = true;
  }
  if (run(s.ldlt, s.ldlt_ready, s.ldlt_pattern)) {
    s.active = Method::ldlt;
    return true;
  }
  if (run(s.lu, s.lu_ready, s.lu_pattern)) s.active = Method::lu;  // last resort: pivoting LU
  return s.active != Method::none;
}

Eigen::VectorXd SparseLinearSolver::solve(const Eigen::VectorXd& b) {
  const auto t0 = Clock::now();
  Eigen::VectorXd y;
  switch (impl_->active) {
    case Method::llt:
      y = impl_->llt.solve(b);
      break;
    case Method::ldlt:
      y = impl_->ldlt.solve(b);
      break;
    case Method::lu:
      y = impl_->lu.solve(b);
      break;
    case Method::none:
      y = Eigen::VectorXd::Constant(b.size(), std::numeric_limits<double>::quiet_NaN());
      break;
  }
  solve_seconds += seconds_since(t0);
  return y;
}

const char* SparseLinearSolver::method() const {
  switch (impl_->active) {
    case Method::llt:
      return "CHOLMOD supernodal LLt";
    case Method::ldlt:
      return "CHOLMOD simplicial LDLt";
    case Method::lu:
      return "UMFPACK LU";
    default:
      return "none";
  }
}

}  // namespace heddle::full
