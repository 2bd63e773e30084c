#include "full/solver/gmres.hpp"

#include <cmath>

namespace heddle::full {

GmresResult gmres_right(const LinearOperator& apply_A, const LinearOperator& apply_Minv,
                        const Eigen::VectorXd& b, Eigen::VectorXd& x, const GmresSettings& settings) {
  GmresResult res;
  const Eigen::Index n = b.size();
  if (x.size() != n) x = Eigen::VectorXd::Zero(n);
  const double b_norm = b.norm();
  if (b_norm == 0) {
    x.setZero();
    res.converged = true;
    return res;
  }
  Eigen::VectorXd r(n), w(n), z(n);
  apply_A(x, w);
  r = b - w;
  const double beta = r.norm();
  res.residual = beta / b_norm;
  if (res.residual <= settings.tolerance) {
    res.converged = true;
    return res;
  }
  const int m = settings.max_iterations;
  // V: the Arnoldi basis; Z = M⁻¹ V, kept so that x needs no further preconditioner solve (the
  // flexible form, Saad Algorithm 9.6, with a fixed M). H is (m + 1) × m upper Hessenberg, reduced to
  // triangular by Givens rotations (c, s) as it grows; g is the rotated β e₁.
  Eigen::MatrixXd V(n, m + 1), Z(n, m), H = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1), c(m), s(m);
  V.col(0) = r / beta;
  g[0] = beta;
  int k = 0;  // columns built
  while (k < m) {
    apply_Minv(V.col(k), z);
    Z.col(k) = z;
    apply_A(z, w);
    for (int i = 0; i <= k; ++i) {  // modified Gram–Schmidt
      H(i, k) = V.col(i).dot(w);
      w -= H(i, k) * V.col(i);
    }
    H(k + 1, k) = w.norm();
    for (int i = 0; i < k; ++i) {  // the earlier rotations on the new column
      const double t = c[i] * H(i, k) + s[i] * H(i + 1, k);
      H(i + 1, k) = -s[i] * H(i, k) + c[i] * H(i + 1, k);
      H(i, k) = t;
    }
    const double rho = std::hypot(H(k, k), H(k + 1, k));
    c[k] = rho > 0 ? H(k, k) / rho : 1;
    s[k] = rho > 0 ? H(k + 1, k) / rho : 0;
    const double h_next = H(k + 1, k);
    H(k, k) = rho, H(k + 1, k) = 0;
    g[k + 1] = -s[k] * g[k];
    g[k] *= c[k];
    ++k;
    res.residual = std::abs(g[k]) / b_norm;
    if (res.residual <= settings.tolerance || h_next == 0) break;  // converged, or the exact solution
    V.col(k) = w / h_next;
  }
  res.iterations = k;
  const Eigen::VectorXd y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
  x += Z.leftCols(k) * y;
  res.converged = res.residual <= settings.tolerance && x.allFinite();
  return res;
}

}  // namespace heddle::full
