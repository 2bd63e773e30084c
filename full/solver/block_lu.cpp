#include "full/solver/block_lu.hpp"

#include <amd.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace heddle::full {

namespace {
constexpr int kN = BlockLU::kSize;
constexpr int kArea = kN * kN;
using Block = Eigen::Matrix<double, kN, kN>;
using BlockMap = Eigen::Map<Block>;
using ConstBlockMap = Eigen::Map<const Block>;
using Segment = Eigen::Matrix<double, kN, 1>;
}  // namespace

void BlockLU::analyze(const BlockView& A) {
  nodes_ = A.node_count();
  const int n = nodes_;

  // The node graph of A + Aᵀ, without its diagonal (AMD ignores it): L and U then have transposed
  // structures even where A's is not symmetric.
  std::vector<std::vector<int>> adjacent(n);
  for (int j = 0; j < n; ++j)
    for (int p = A.start[j]; p < A.start[j + 1]; ++p)
      if (const int i = A.rows[p]; i != j) adjacent[j].push_back(i), adjacent[i].push_back(j);
  std::vector<int> Ap(n + 1, 0), Ai;
  for (int j = 0; j < n; ++j) {
    auto& a = adjacent[j];
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    Ai.insert(Ai.end(), a.begin(), a.end());
    Ap[j + 1] = static_cast<int>(Ai.size());
  }
  perm_.assign(n, 0);
  if (Ai.empty()) {
    for (int k = 0; k < n; ++k)
      perm_[k] = k;
  } else if (amd_order(n, Ap.data(), Ai.data(), perm_.data(), nullptr, nullptr) < AMD_OK) {
    throw std::runtime_error("BlockLU::analyze: AMD ordering failed");
  }
  inverse_.assign(n, 0);
  for (int k = 0; k < n; ++k)
    inverse_[perm_[k]] = k;

  // Block rows of L, column by column: A's rows below k and those of k's children in the
  // elimination tree (each child's parent is its smallest row).
  std::vector<std::vector<int>> lower(n), children(n);
  std::vector<int> mark(n, -1);
  for (int k = 0; k < n; ++k) {
    auto& rows = lower[k];
    auto add = [&](int i) {
      if (i > k && mark[i] != k) mark[i] = k, rows.push_back(i);
    };
    for (int node : adjacent[perm_[k]])
      add(inverse_[node]);
    for (int c : children[k])
      for (int i : lower[c])
        add(i);
    std::sort(rows.begin(), rows.end());
    if (!rows.empty()) children[rows.front()].push_back(k);
  }
  // U has the transposed structure: column k holds the rows j < k whose L column holds k.
  std::vector<std::vector<int>> upper(n);
  for (int j = 0; j < n; ++j)
    for (int k : lower[j])
      upper[k].push_back(j);  // j increases, so each list is sorted

  columns_.assign(n, {});
  upper_rows_.clear(), lower_rows_.clear();
  std::size_t offset = 0;
  for (int k = 0; k < n; ++k) {
    Column& col = columns_[k];
    col.upper_begin = static_cast<int>(upper_rows_.size());
    upper_rows_.insert(upper_rows_.end(), upper[k].begin(), upper[k].end());
    col.upper_end = static_cast<int>(upper_rows_.size());
    col.lower_begin = static_cast<int>(lower_rows_.size());
    lower_rows_.insert(lower_rows_.end(), lower[k].begin(), lower[k].end());
    col.lower_end = static_cast<int>(lower_rows_.size());
    col.upper = offset;
    offset += kArea * upper[k].size();
    col.diagonal = offset;
    offset += kArea;
    col.lower = offset;
    offset += kArea * lower[k].size();
  }
  values_.assign(offset, 0.0);
  pivots_.assign(static_cast<std::size_t>(n) * kN, 0);

  // Where each block of A goes; the others (fill) start at zero.
  slot_.assign(A.block_count(), 0);
  std::vector<unsigned char> covered(offset / kArea, 0);
  for (int j = 0; j < n; ++j) {
    const int k = inverse_[j];
    const Column& col = columns_[k];
    for (int p = A.start[j]; p < A.start[j + 1]; ++p) {
      const int i = inverse_[A.rows[p]];
      std::size_t base = col.diagonal;
      if (i < k) {
        const int* first = upper_rows_.data() + col.upper_begin;
        base = col.upper +
               kArea * (std::lower_bound(first, first + (col.upper_end - col.upper_begin), i) - first);
      } else if (i > k) {
        const int* first = lower_rows_.data() + col.lower_begin;
        base = col.lower +
               kArea * (std::lower_bound(first, first + (col.lower_end - col.lower_begin), i) - first);
      }
      slot_[p] = base;
      covered[base / kArea] = 1;
    }
  }
  fill_.clear();
  for (std::size_t b = 0; b < covered.size(); ++b)
    if (!covered[b]) fill_.push_back(kArea * b);
}

namespace {

/// In-place LU with partial pivoting of a 9 × 9 block: P D = L U, L unit lower and U upper stored in
/// D, P as the row order `piv` (row r of P D is row piv[r] of D). False when the pivot of a column c
/// is not above `floor` times `scale[c]`, the largest entry of that column below the diagonal
/// blocks above it (what a pivoting LU would choose among).
bool factor_diagonal(BlockMap D, int* piv, const Segment& scale, double floor) {
  for (int r = 0; r < kN; ++r)
    piv[r] = r;
  for (int c = 0; c < kN; ++c) {
    int p = c;
    for (int r = c + 1; r < kN; ++r)
      if (std::abs(D(r, c)) > std::abs(D(p, c))) p = r;
    if (!(std::abs(D(p, c)) > floor * scale[c])) return false;
    if (p != c) D.row(p).swap(D.row(c)), std::swap(piv[p], piv[c]);
    const double inv = 1 / D(c, c);
    for (int r = c + 1; r < kN; ++r) {
      const double l = D(r, c) * inv;
      D(r, c) = l;
      for (int q = c + 1; q < kN; ++q)
        D(r, q) -= l * D(c, q);
    }
  }
  return true;
}

/// x ← D⁻¹ x with D's LU from factor_diagonal. (Loops of fixed size: Eigen's triangular solvers
/// take their general path for these.)
void solve_diagonal(const double* lu, const int* piv, double* x) {
  const ConstBlockMap D(lu);
  Segment y;
  for (int r = 0; r < kN; ++r)
    y[r] = x[piv[r]];
  for (int c = 0; c < kN; ++c)  // L y' = y, L unit lower
    for (int r = c + 1; r < kN; ++r)
      y[r] -= D(r, c) * y[c];
  for (int c = kN - 1; c >= 0; --c) {  // U x = y'
    y[c] /= D(c, c);
    for (int r = 0; r < c; ++r)
      y[r] -= D(r, c) * y[c];
  }
  for (int r = 0; r < kN; ++r)
    x[r] = y[r];
}

/// W ← W D⁻¹ with D's LU from factor_diagonal: W D⁻¹ = W U⁻¹ L⁻¹ P, column by column of W.
void right_divide(const double* lu, const int* piv, BlockMap W) {
  const ConstBlockMap D(lu);
  for (int c = 0; c < kN; ++c) {  // Y U = W
    for (int r = 0; r < c; ++r)
      W.col(c) -= D(r, c) * W.col(r);
    W.col(c) /= D(c, c);
  }
  for (int c = kN - 1; c >= 0; --c)  // Z L = Y, L unit lower
    for (int r = c + 1; r < kN; ++r)
      W.col(c) -= D(r, c) * W.col(r);
  const Block Z = W;
  for (int r = 0; r < kN; ++r)
    W.col(piv[r]) = Z.col(r);
}

}  // namespace

bool BlockLU::factorize(const BlockView& A, const double* a) {
  if (A.block_count() != static_cast<int>(slot_.size()) || A.node_count() != nodes_)
    throw std::invalid_argument("BlockLU::factorize: not the analyzed structure");
  for (std::size_t f : fill_)
    std::fill_n(values_.begin() + static_cast<std::ptrdiff_t>(f), kArea, 0.0);
  for (std::size_t p = 0; p < slot_.size(); ++p)
    std::copy_n(a + static_cast<std::size_t>(kArea) * A.ids[p], kArea,
                values_.begin() + static_cast<std::ptrdiff_t>(slot_[p]));

  std::vector<std::size_t> where(nodes_, 0);  // value offset of row i's block in the current column
  double* v = values_.data();
  for (int k = 0; k < nodes_; ++k) {
    const Column& col = columns_[k];
    for (int u = col.upper_begin; u < col.upper_end; ++u)
      where[upper_rows_[u]] = col.upper + kArea * (u - col.upper_begin);
    where[k] = col.diagonal;
    for (int l = col.lower_begin; l < col.lower_end; ++l)
      where[lower_rows_[l]] = col.lower + kArea * (l - col.lower_begin);
    // Left-looking: U_jk is final once the columns j' < j have been applied to it.
    for (int u = col.upper_begin; u < col.upper_end; ++u) {
      const int j = upper_rows_[u];
      const double* Ujk = v + col.upper + kArea * (u - col.upper_begin);
      const Column& cj = columns_[j];
      for (int l = cj.lower_begin; l < cj.lower_end; ++l)
        subtract_block_product(v + cj.lower + kArea * (l - cj.lower_begin), Ujk, v + where[lower_rows_[l]]);
    }
    Segment scale = ConstBlockMap(v + col.diagonal).cwiseAbs().colwise().maxCoeff().transpose();
    for (int l = col.lower_begin; l < col.lower_end; ++l)
      scale = scale.cwiseMax(ConstBlockMap(v + col.lower + kArea * (l - col.lower_begin))
                                 .cwiseAbs()
                                 .colwise()
                                 .maxCoeff()
                                 .transpose());
    int* piv = pivots_.data() + static_cast<std::size_t>(kN) * k;
    if (!factor_diagonal(BlockMap(v + col.diagonal), piv, scale, pivot_floor)) return false;
    for (int l = col.lower_begin; l < col.lower_end; ++l)
      right_divide(v + col.diagonal, piv, BlockMap(v + col.lower + kArea * (l - col.lower_begin)));
  }
  return std::all_of(values_.begin(), values_.end(), [](double x) { return std::isfinite(x); });
}

void BlockLU::solve(Eigen::VectorXd& b) const {
  std::vector<double> y(static_cast<std::size_t>(kN) * nodes_);
  for (int k = 0; k < nodes_; ++k)
    std::copy_n(b.data() + static_cast<std::ptrdiff_t>(kN) * perm_[k], kN, y.data() + kN * k);
  const double* v = values_.data();
  for (int j = 0; j < nodes_; ++j) {  // L y = b, L block unit lower, by columns
    const Column& cj = columns_[j];
    for (int l = cj.lower_begin; l < cj.lower_end; ++l)
      add_block_product(v + cj.lower + kArea * (l - cj.lower_begin), y.data() + kN * j,
                        y.data() + kN * lower_rows_[l], -1);
  }
  for (int k = nodes_ - 1; k >= 0; --k) {  // U x = y, by columns
    const Column& ck = columns_[k];
    solve_diagonal(v + ck.diagonal, pivots_.data() + static_cast<std::size_t>(kN) * k, y.data() + kN * k);
    for (int u = ck.upper_begin; u < ck.upper_end; ++u)
      add_block_product(v + ck.upper + kArea * (u - ck.upper_begin), y.data() + kN * k,
                        y.data() + kN * upper_rows_[u], -1);
  }
  for (int k = 0; k < nodes_; ++k)
    std::copy_n(y.data() + kN * k, kN, b.data() + static_cast<std::ptrdiff_t>(kN) * perm_[k]);
}

}  // namespace heddle::full
