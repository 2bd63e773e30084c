#include "full/solver/linear_solver.hpp"

#include <klu.h>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <chrono>
#include <limits>

#include "full/solver/block_lu.hpp"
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
/// A copy of A without the stored entries that are zero together with their mirror (the diagonal is
/// always kept), so that the factorization does not fill in on couplings that carry nothing: the
/// tangent's pattern holds the blocks of every contact element, and an open contact's are zero. The
/// kept pattern changes when a contact closes, or opens between two Newton solves (within a solve
/// what was kept stays); its symbolic analysis is reused meanwhile.
class ZeroPruner {
 public:
  /// Updates B from A; returns a fingerprint of B's pattern (A's when nothing is pruned). Equal
  /// patterns get equal fingerprints whatever A's was: a contact set renewed with the same pairs
  /// in touch keeps its symbolic analysis.
  std::uint64_t update(const Matrix& A, std::uint64_t fingerprint) {
    if (fingerprint != source_pattern_ || !source_known_) {
      mirror_ = mirror_index(A);
      source_pattern_ = fingerprint, source_known_ = true;
    }
    if (mirror_.empty()) {  // not structurally symmetric: as it is
      B_ = A;
      return fingerprint;
    }
    const double* a = A.valuePtr();
    // Entries kept earlier in this Newton solve stay (both patterns are sorted by row within a
    // column): a contact that opens for an iterate does not change the pattern back and forth.
    const bool union_with_b = keep_previous_ && B_.rows() == A.rows();
    // Most iterates of a solve: the same pattern of A as the last call, and none of the entries
    // dropped then has become nonzero, so B's pattern is the same: only its values are copied.
    const bool pattern_holds = union_with_b && kept_from_ == fingerprint &&
                               std::none_of(dropped_.begin(), dropped_.end(),
                                            [&](int k) { return a[k] != 0 || a[mirror_[k]] != 0; });
    if (!pattern_holds) prune(A, union_with_b), kept_from_ = fingerprint;
    keep_previous_ = true;
    double* b = B_.valuePtr();
    for (std::size_t m = 0; m < kept_.size(); ++m)
      b[m] = a[kept_[m]];
    return pruned_pattern_;
  }
  const Matrix& matrix() const { return B_; }
  /// A Newton solve starts: the next pattern is what is nonzero then, whatever was kept before (so
  /// that a solve does not depend on the ones before it, and a resumed run repeats an
  /// uninterrupted one).
  void restart() { keep_previous_ = false; }

 private:
  /// B's pattern (kept_, dropped_, and B_ resized when it changed) from A's nonzeros, its diagonal
  /// and, with union_with_b, B's entries so far.
  void prune(const Matrix& A, bool union_with_b) {
    const double* a = A.valuePtr();
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    const int* b_outer = B_.outerIndexPtr();
    const int* b_inner = B_.innerIndexPtr();
    kept_.clear(), dropped_.clear(), outer_.assign(A.outerSize() + 1, 0), inner_.clear();
    for (int j = 0; j < A.outerSize(); ++j) {
      int p = union_with_b ? b_outer[j] : 0;
      const int p_end = union_with_b ? b_outer[j + 1] : 0;
      for (int k = outer[j]; k < outer[j + 1]; ++k) {
        while (p < p_end && b_inner[p] < inner[k])
          ++p;
        const bool before = p < p_end && b_inner[p] == inner[k];
        if (inner[k] == j || a[k] != 0 || a[mirror_[k]] != 0 || before)
          kept_.push_back(k), inner_.push_back(inner[k]);
        else
          dropped_.push_back(k);
      }
      outer_[j + 1] = static_cast<int>(inner_.size());
    }
    const bool same = B_.rows() == A.rows() && B_.nonZeros() == static_cast<Eigen::Index>(inner_.size()) &&
                      std::equal(outer_.begin(), outer_.end(), B_.outerIndexPtr()) &&
                      std::equal(inner_.begin(), inner_.end(), B_.innerIndexPtr());
    if (same) return;
    B_.resize(A.rows(), A.cols());
    B_.resizeNonZeros(static_cast<Eigen::Index>(inner_.size()));
    std::copy(outer_.begin(), outer_.end(), B_.outerIndexPtr());
    std::copy(inner_.begin(), inner_.end(), B_.innerIndexPtr());
    std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a over the column counts and row indices
    for (int v : outer_)
      h = (h ^ static_cast<std::uint64_t>(v)) * 0x100000001b3ULL;
    for (int v : inner_)
      h = (h ^ static_cast<std::uint64_t>(v)) * 0x100000001b3ULL;
    pruned_pattern_ = h;
  }

  bool keep_previous_ = false;
  std::vector<int> mirror_;  // of A's pattern
  std::uint64_t source_pattern_ = 0, pruned_pattern_ = 0;
  bool source_known_ = false;
  std::vector<int> kept_;           // indices into A's values, in CSC order
  std::vector<int> dropped_;        // the others (A's entries that are zero with their mirror)
  std::uint64_t kept_from_ = 0;     // the pattern of A that kept_ and dropped_ index
  std::vector<int> outer_, inner_;  // the kept pattern, before it is compared with B's
  Matrix B_;
};

/// The blocks of a BlockMatrix that are factorized: the diagonal ones, those written and their
/// mirrors (the structure stays symmetric), and, within one Newton solve, every block kept before in
/// it, also across a renewed pattern (a contact that opens for an iterate does not change the
/// structure back and forth). Only the record of written blocks is read, never the values.
class BlockPruner {
 public:
  const BlockView& update(const BlockMatrix& A) {
    const BlockSparsity& p = A.pattern();
    const auto start = p.column_start();
    const auto rows = p.rows();
    const bool same_source = keep_previous_ && source_ == p.fingerprint() &&
                             kept_.size() == static_cast<std::size_t>(p.block_count());
    bool grown = !same_source;
    if (!same_source) {
      // What the view kept so far in this solve, on the new pattern (both have sorted rows).
      kept_.assign(p.block_count(), 0);
      if (keep_previous_ && view_.node_count() == p.node_count())
        for (int j = 0; j < p.node_count(); ++j) {
          int k = start[j];
          for (int q = view_.start[j]; q < view_.start[j + 1]; ++q) {
            while (k < start[j + 1] && rows[k] < view_.rows[q])
              ++k;
            if (k < start[j + 1] && rows[k] == view_.rows[q]) kept_[k] = 1;
          }
        }
      source_ = p.fingerprint();
    }
    for (int j = 0; j < p.node_count(); ++j)
      for (int k = start[j]; k < start[j + 1]; ++k)
        if (!kept_[k] && (rows[k] == j || A.written(k) || A.written(p.mirror(k)))) kept_[k] = 1, grown = true;
    keep_previous_ = true;
    if (!grown) return view_;  // the same blocks of the same pattern
    view_.start.assign(1, 0), view_.rows.clear(), view_.ids.clear();
    for (int j = 0; j < p.node_count(); ++j) {
      for (int k = start[j]; k < start[j + 1]; ++k)
        if (kept_[k]) view_.rows.push_back(rows[k]), view_.ids.push_back(k);
      view_.start.push_back(static_cast<int>(view_.rows.size()));
    }
    view_.stamp();
    return view_;
  }
  const BlockView& view() const { return view_; }
  /// A Newton solve starts: the next structure is what is written then, whatever was kept before (so
  /// that a solve does not depend on the ones before it, and a resumed run repeats an
  /// uninterrupted one).
  void restart() { keep_previous_ = false; }

 private:
  bool keep_previous_ = false;
  std::uint64_t source_ = 0;         // the pattern kept_ refers to
  std::vector<unsigned char> kept_;  // per block of that pattern
  BlockView view_;
};

/// The blocks of a view as a scalar CSC matrix (each block stored whole); its pattern is built
/// again only when the view's structure changes.
class ScalarCopy {
 public:
  const Eigen::SparseMatrix<double>& update(const BlockView& v, const double* values) {
    copy_to_sparse(v, values, A_, known_ && fingerprint_ == v.fingerprint);
    fingerprint_ = v.fingerprint, known_ = true;
    return A_;
  }

 private:
  bool known_ = false;
  std::uint64_t fingerprint_ = 0;
  Eigen::SparseMatrix<double> A_;
};

/// KLU sparse LU (Davis & Palamadai Natarajan, ACM TOMS 37(3), 2010) of an unsymmetric matrix. The
/// first factorization after restart() pivots; later ones of the same pattern (klu_refactor) keep its
/// row order, at about half the cost, while the smallest pivot, relative to the largest (klu_rcond,
/// O(n)), stays within a factor kRefactorGrowth of the pivoting one's; past that it pivots again.
/// The solve refines on the true residual and falls back to UMFPACK when that fails, so this test
/// only has to catch a pivot that has become tiny. (The reciprocal pivot growth, klu_rgrowth, is a
/// sharper test but costs half a refactorization: 5 % of a whole interlock-28 run's profile, measured.)
class KluLU {
 public:
  KluLU() { klu_defaults(&common_); }
  ~KluLU() { release(); }
  KluLU(const KluLU&) = delete;
  KluLU& operator=(const KluLU&) = delete;

  /// The next factorization pivots (a Newton solve starts: what it computes then does not depend on
  /// earlier solves).
  void restart() { pivots_valid_ = false; }
  bool factorize(const Matrix& A, std::uint64_t pattern, SparseLinearSolver& stats) {
    auto* Ap = const_cast<int*>(A.outerIndexPtr());  // KLU takes non-const pointers; it does not write
    auto* Ai = const_cast<int*>(A.innerIndexPtr());
    auto* Ax = const_cast<double*>(A.valuePtr());
    if (!symbolic_ || pattern != pattern_) {
      release();
      const auto t0 = Clock::now();
      symbolic_ = klu_analyze(static_cast<int>(A.rows()), Ap, Ai, &common_);
      stats.analyze_seconds += seconds_since(t0);
      ++stats.analyses;
      if (!symbolic_) return false;
      pattern_ = pattern;
    }
    const auto t0 = Clock::now();
    ++stats.factorizations;
    if (numeric_ && pivots_valid_ && klu_refactor(Ap, Ai, Ax, symbolic_, numeric_, &common_) &&
        klu_rcond(symbolic_, numeric_, &common_) && common_.rcond >= rcond_ / kRefactorGrowth) {
      stats.factorize_seconds += seconds_since(t0);
      return true;
    }
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    numeric_ = klu_factor(Ap, Ai, Ax, symbolic_, &common_);
    pivots_valid_ = numeric_ && klu_rcond(symbolic_, numeric_, &common_);
    rcond_ = common_.rcond;
    stats.factorize_seconds += seconds_since(t0);
    return numeric_ != nullptr && common_.status == KLU_OK;
  }
  /// Overwrites b with A⁻¹ b.
  bool solve(Eigen::VectorXd& b) {
    return klu_solve(symbolic_, numeric_, static_cast<int>(b.size()), 1, b.data(), &common_) != 0;
  }

 private:
  static constexpr double kRefactorGrowth = 100;
  void release() {
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
    pivots_valid_ = false;
  }
  klu_common common_;
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  std::uint64_t pattern_ = 0;
  bool pivots_valid_ = false;
  double rcond_ = 0;  // min |U_ii| / max |U_ii| of the last pivoting factorization
};

constexpr int kMaxKrylov = 40;              // GMRES iterations (no restart) before the LU fallback
constexpr double kKrylovTolerance = 1e-10;  // on ‖b − A y‖ / ‖b‖, per GMRES cycle
constexpr int kMaxRefinements = 3;          // refinement steps on the true residual
/// A block LU solve, refined, is accepted when ‖b − A y‖ <= kBlockTolerance ‖b‖. A pivoting LU
/// (KLU) ends at 4e-10 ‖b‖ (median) to 3e-8 ‖b‖ (largest) on interlock-28's column 4 to pick 4, and
/// the block LU at the same levels on the same matrices (measured, docs/benchmarks.md); a diagonal
/// block that lost its pivots leaves orders of magnitude more.
constexpr double kBlockTolerance = 1e-6;
/// Iterative refinement of y for A y = b on the true residual: y += correction(b − A y) while each
/// step at least halves ‖b − A y‖ and it is above kKrylovTolerance ‖b‖, at most kMaxRefinements
/// times. `apply_A(v, out)` sets out = A v; `correct(r, d)` solves A d = r approximately and returns
/// false when it fails. `final_norm`, when given, receives ‖b − A y‖ of the y returned.
template <class Correct>
bool refine(const LinearOperator& apply_A, const Eigen::VectorXd& b, Eigen::VectorXd& y, Correct correct,
            double* final_norm = nullptr) {
  Eigen::VectorXd Ay;
  apply_A(y, Ay);
  Eigen::VectorXd residual = b - Ay;
  double norm = residual.norm();
  for (int k = 0; k < kMaxRefinements && norm > kKrylovTolerance * b.norm(); ++k) {
    Eigen::VectorXd correction;
    if (!correct(residual, correction)) return false;
    const Eigen::VectorXd better = y + correction;
    apply_A(better, Ay);
    Eigen::VectorXd r2 = b - Ay;
    if (!(r2.norm() < 0.5 * norm)) break;  // stagnated at round-off
    y = better, residual = std::move(r2), norm = residual.norm();
  }
  if (final_norm) *final_norm = norm;
  return true;
}

/// Symbolic analysis (`analyze()`) when the pattern is new, then the numeric factorization
/// (`numeric()`, true on success); timings and counts go into `stats`.
template <class Analyze, class Numeric>
bool timed_factor(bool& ready, std::uint64_t& pattern, std::uint64_t fingerprint, SparseLinearSolver& stats,
                  Analyze analyze, Numeric numeric) {
  if (!ready || pattern != fingerprint) {
    const auto t0 = Clock::now();
    analyze();
    stats.analyze_seconds += seconds_since(t0);
    ++stats.analyses;
    ready = true;
    pattern = fingerprint;
  }
  const auto t0 = Clock::now();
  const bool ok = numeric();
  stats.factorize_seconds += seconds_since(t0);
  ++stats.factorizations;
  return ok;
}

/// timed_factor for an Eigen sparse solver.
template <class Solver>
bool factor(Solver& solver, const Matrix& M, bool& ready, std::uint64_t& pattern, std::uint64_t fingerprint,
            SparseLinearSolver& stats) {
  return timed_factor(
      ready, pattern, fingerprint, stats, [&] { solver.analyzePattern(M); },
      [&] {
        solver.factorize(M);
        return solver.info() == Eigen::Success;
      });
}
}  // namespace

enum class Method { none, llt, ldlt, ldlt_gmres, block_lu, klu, lu };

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
  /// Aᵀ's values on A's pattern (when it is structurally symmetric), that is A by rows: A v is then
  /// a gather over each row instead of a scatter over each column (4 % of the solves' time on
  /// interlock-28's column 4, docs/harness-model.md, seventeenth session).
  std::vector<double> by_rows;
  std::vector<int> mirror;
  std::uint64_t mirror_pattern = 0;
  ZeroPruner pruner;
  BlockPruner blocks;                    // the kept blocks of the last BlockMatrix
  const double* block_values = nullptr;  // its values
  ScalarCopy scalar;                     // those blocks for the scalar methods
  BlockLU block;
  std::uint64_t block_pattern = 0;
  bool block_ready = false;
  std::unique_ptr<BlockSparsity> converted_pattern;  // a scalar matrix taken as blocks
  BlockMatrix converted;
  KluLU klu;

  /// out = A v for the A of the last unsymmetric factorization.
  void multiply(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
    const Matrix& A = *unsymmetric;
    if (by_rows.size() != static_cast<std::size_t>(A.nonZeros())) {
      out.noalias() = A * v;
      return;
    }
    const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>> rows(
        A.rows(), A.cols(), A.nonZeros(), A.outerIndexPtr(), A.innerIndexPtr(), by_rows.data());
    out.noalias() = rows * v;
  }
};

SparseLinearSolver::SparseLinearSolver() : impl_(std::make_unique<Impl>()) {
  quiet(impl_->llt);
  quiet(impl_->ldlt);
  quiet(impl_->sym_ldlt);
}
SparseLinearSolver::~SparseLinearSolver() = default;

bool SparseLinearSolver::factorize(const BlockMatrix& K, bool symmetric) {
  Impl& s = *impl_;
  const auto t_prune = Clock::now();
  const BlockView& view = s.blocks.update(K);
  s.block_values = K.values();
  factorize_seconds += seconds_since(t_prune);
  s.active = Method::none;
  if (!symmetric && unsymmetric_method_ == Unsymmetric::automatic) {
    if (timed_factor(
            s.block_ready, s.block_pattern, view.fingerprint, *this, [&] { s.block.analyze(view); },
            [&] { return s.block.factorize(view, s.block_values); })) {
      s.active = Method::block_lu;
      return true;
    }
    ++lu_fallbacks;  // a diagonal block of the Schur complement is singular: KLU pivots across blocks
  }
  const auto t_copy = Clock::now();
  const Matrix& A = s.scalar.update(view, s.block_values);
  factorize_seconds += seconds_since(t_copy);
  return factorize_scalar(A, view.fingerprint, symmetric);
}

bool SparseLinearSolver::factorize(const Matrix& A, std::uint64_t fingerprint, bool symmetric) {
  Impl& s = *impl_;
  if (!symmetric && unsymmetric_method_ == Unsymmetric::automatic && A.rows() == A.cols() && A.rows() > 0 &&
      A.rows() % kBlock == 0) {
    s.converted_pattern = std::make_unique<BlockSparsity>(BlockSparsity::of_pattern(A));
    s.converted = BlockMatrix(*s.converted_pattern, A);
    return factorize(s.converted, false);
  }
  return factorize_scalar(A, fingerprint, symmetric);
}

bool SparseLinearSolver::factorize_scalar(const Matrix& full, std::uint64_t full_fingerprint,
                                          bool symmetric) {
  Impl& s = *impl_;
  const auto t_prune = Clock::now();
  const std::uint64_t fingerprint = s.pruner.update(full, full_fingerprint);
  const Matrix& A = s.pruner.matrix();
  factorize_seconds += seconds_since(t_prune);
  s.active = Method::none;
  auto run = [&](auto& solver, const Matrix& M, bool& ready, std::uint64_t& pattern) {
    return factor(solver, M, ready, pattern, fingerprint, *this);
  };
  if (!symmetric) {
    s.unsymmetric = &A;
    s.unsymmetric_pattern = fingerprint;
    const bool use_klu =
        unsymmetric_method_ == Unsymmetric::klu || unsymmetric_method_ == Unsymmetric::automatic;
    const bool use_gmres = unsymmetric_method_ == Unsymmetric::gmres_on_symmetric_part;
    // The mirror map, A by rows and the symmetric part serve GMRES (many products with A); the
    // direct methods' refinement takes one or two products, by columns.
    s.by_rows.clear();
    if (use_gmres && (s.mirror_pattern != fingerprint || s.mirror.empty())) {
      s.mirror = mirror_index(A);
      s.mirror_pattern = fingerprint;
      if (!s.mirror.empty()) s.sym = A;  // takes the pattern
    }
    if (use_gmres && !s.mirror.empty()) {
      const double* a = A.valuePtr();
      s.by_rows.resize(s.mirror.size());
      for (std::size_t k = 0; k < s.mirror.size(); ++k)
        s.by_rows[k] = a[s.mirror[k]];
      double* v = s.sym.valuePtr();
      for (std::size_t k = 0; k < s.mirror.size(); ++k)
        v[k] = 0.5 * (a[k] + s.by_rows[k]);
      if (run(s.sym_ldlt, s.sym, s.sym_ready, s.sym_pattern)) {
        s.active = Method::ldlt_gmres;
        return true;
      }
    }
    if (use_klu && s.klu.factorize(A, fingerprint, *this)) {
      s.active = Method::klu;
      return true;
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
  // An unsymmetric solve that did not finish: factorize with UMFPACK and solve with it from now on.
  auto solve_by_umfpack = [&]() -> Eigen::VectorXd {
    ++lu_fallbacks;
    solve_seconds += seconds_since(t0);
    if (!factor(s.lu, *s.unsymmetric, s.lu_ready, s.lu_pattern, s.unsymmetric_pattern, *this)) {
      s.active = Method::none;
      return Eigen::VectorXd::Constant(b.size(), std::numeric_limits<double>::quiet_NaN());
    }
    s.active = Method::lu;
    return solve(b);
  };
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
      const LinearOperator apply_A = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
        s.multiply(v, out);
      };
      const LinearOperator apply_Minv = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
        out = s.sym_ldlt.solve(v);
      };
      const GmresSettings gs{.tolerance = kKrylovTolerance, .max_iterations = kMaxKrylov};
      y = Eigen::VectorXd::Zero(b.size());
      GmresResult g = gmres_right(apply_A, apply_Minv, b, y, gs);
      krylov_iterations += g.iterations;
      const bool converged =
          g.converged && refine(apply_A, b, y, [&](const Eigen::VectorXd& r, Eigen::VectorXd& d) {
            g = gmres_right(apply_A, apply_Minv, r, d, gs);  // to the same relative tolerance
            krylov_iterations += g.iterations;
            return true;
          });
      if (converged && y.allFinite()) break;
      return solve_by_umfpack();
    }
    case Method::block_lu: {
      // No pivoting between blocks: refinement on the true residual, while each step at least
      // halves it, recovers what a poor diagonal block loses; where that is not enough, KLU.
      y = b;
      s.block.solve(y);
      const LinearOperator apply_A = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
        multiply(s.blocks.view(), s.block_values, v, out);
      };
      double residual = std::numeric_limits<double>::infinity();
      const bool ok = y.allFinite() && refine(
                                           apply_A, b, y,
                                           [&](const Eigen::VectorXd& r, Eigen::VectorXd& d) {
                                             d = r;
                                             s.block.solve(d);
                                             return true;
                                           },
                                           &residual);
      if (ok && y.allFinite() && residual <= kBlockTolerance * b.norm()) break;
      ++lu_fallbacks;
      solve_seconds += seconds_since(t0);
      s.unsymmetric = &s.scalar.update(s.blocks.view(), s.block_values);
      s.unsymmetric_pattern = s.blocks.view().fingerprint;
      if (!s.klu.factorize(*s.unsymmetric, s.unsymmetric_pattern, *this)) return solve_by_umfpack();
      s.active = Method::klu;
      return solve(b);
    }
    case Method::klu: {
      // A pivoting LU is backward stable; refinement on the true residual, while each step at least
      // halves it, recovers what the pivot growth of a kept row order loses.
      y = b;
      const LinearOperator apply_A = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
        s.multiply(v, out);
      };
      const bool ok =
          s.klu.solve(y) && refine(apply_A, b, y, [&](const Eigen::VectorXd& r, Eigen::VectorXd& d) {
            d = r;
            return s.klu.solve(d);
          });
      if (ok && y.allFinite()) break;
      return solve_by_umfpack();  // as when GMRES stalls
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
  impl_->klu.restart();
  impl_->pruner.restart();
  impl_->blocks.restart();
}

const char* SparseLinearSolver::method() const {
  switch (impl_->active) {
    case Method::llt:
      return "CHOLMOD supernodal LLt";
    case Method::ldlt:
      return "CHOLMOD simplicial LDLt";
    case Method::ldlt_gmres:
      return "GMRES preconditioned by CHOLMOD LDLt of the symmetric part";
    case Method::block_lu:
      return "block LU";
    case Method::klu:
      return "KLU LU";
    case Method::lu:
      return "UMFPACK LU";
    default:
      return "none";
  }
}

}  // namespace heddle::full
