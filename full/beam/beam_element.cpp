#include "full/beam/beam_element.hpp"

#include <cmath>
#include <stdexcept>

namespace heddle::full {

namespace {

constexpr double kGaussXi[kGaussPoints] = {-0.57735026918962576451, 0.57735026918962576451};

struct Shape {
  double N[kElementNodes];
  double dN[kElementNodes];  // d/dξ
};

Shape shape(double xi) {
  return {{0.5 * xi * (xi - 1), 1 - xi * xi, 0.5 * xi * (xi + 1)}, {xi - 0.5, -2 * xi, xi + 0.5}};
}

const Shape& gauss_shape(int g) {
  static const Shape s[kGaussPoints] = {shape(kGaussXi[0]), shape(kGaussXi[1])};
  return s[g];
}

// A node vector (node n, kind t: 0 = r, 1 = d1, 2 = d2) feeds at most two point vectors.
struct Feed {
  int count;
  int point[2];
  double weight[2];
};

Feed feed(const Shape& s, double inv_jac, int n, int t) {
  const double N = s.N[n], dN = s.dN[n] * inv_jac;
  if (t == 0) return {1, {0, 0}, {dN, 0}};
  if (t == 1) return {2, {1, 3}, {N, dN}};
  return {2, {2, 4}, {N, dN}};
}

PointValues point_values(const ElementVector& x, const Shape& s, double inv_jac) {
  PointValues v = PointValues::Zero();
  for (int n = 0; n < kElementNodes; ++n)
    for (int t = 0; t < 3; ++t) {
      const Feed f = feed(s, inv_jac, n, t);
      for (int k = 0; k < f.count; ++k)
        v.segment<3>(3 * f.point[k]) += f.weight[k] * x.segment<3>(9 * n + 3 * t);
    }
  return v;
}

/// Kv += Bᵀ D B, with the sparsity of both: D couples few strains (section_law.hpp: 35 of its 225
/// entries are nonzero), and row m of B is nonzero only on the point vectors a and b of strain m
/// (director_strain.hpp), so Bᵀ (D B) is a sum of 15 updates of at most two 3-row strips. About a
/// sixth of the dense product's work, where Eigen's dense 15 × 15 × 15 products went through its
/// general matrix-matrix kernel (14 % of a column run's profile, measured).
void add_material_tangent(const StrainJacobian& B, const SectionStiffness& D, PointMatrix& Kv) {
  const PointMatrix Bt = B.transpose();   // column n: row n of B
  PointMatrix DBt = PointMatrix::Zero();  // column m: row m of D B
  for (int m = 0; m < kStrains; ++m)
    for (int n = 0; n < kStrains; ++n)
      if (const double d = D(m, n); d != 0) DBt.col(m) += d * Bt.col(n);
  for (int m = 0; m < kStrains; ++m) {
    const StrainTerm& t = kStrainTerms[m];
    Kv.middleRows<3>(3 * t.a).noalias() += Bt.block<3, 1>(3 * t.a, m) * DBt.col(m).transpose();
    if (t.b != t.a)
      Kv.middleRows<3>(3 * t.b).noalias() += Bt.block<3, 1>(3 * t.b, m) * DBt.col(m).transpose();
  }
}

/// A x for the 15 × 15 matrices of a section, column by column: Eigen's matrix-vector kernel for
/// these was 2 % of a column run's profile.
template <class Matrix>
Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1> times(
    const Matrix& A, const Eigen::Matrix<double, Matrix::ColsAtCompileTime, 1>& x) {
  Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1> y =
      Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1>::Zero();
  for (int c = 0; c < A.cols(); ++c)
    y += A.col(c) * x[c];
  return y;
}

/// Aᵀ x, a dot product per column.
template <class Matrix>
Eigen::Matrix<double, Matrix::ColsAtCompileTime, 1> times_transposed(
    const Matrix& A, const Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1>& x) {
  Eigen::Matrix<double, Matrix::ColsAtCompileTime, 1> y;
  for (int c = 0; c < A.cols(); ++c)
    y[c] = A.col(c).dot(x);
  return y;
}

}  // namespace

BeamElementReference beam_element_reference(const ElementVector& X) {
  BeamElementReference ref;
  for (int g = 0; g < kGaussPoints; ++g) {
    const Shape& s = gauss_shape(g);
    Eigen::Vector3d dR = Eigen::Vector3d::Zero();
    for (int n = 0; n < kElementNodes; ++n)
      dR += s.dN[n] * X.segment<3>(9 * n);
    const double J = dR.norm();
    if (!(J > 0)) throw std::invalid_argument("beam_element_reference: degenerate element (zero length)");
    ref.jacobian[g] = J;
    ref.strain[g] = director_strain(point_values(X, s, 1 / J));
  }
  return ref;
}

PointValues beam_point_values(const ElementVector& x, const BeamElementReference& ref, int g) {
  return point_values(x, gauss_shape(g), 1 / ref.jacobian[g]);
}

StrainVector beam_stress_resultants(const ElementVector& x, const BeamElementReference& ref,
                                    const SectionStiffness& D, int g) {
  return times(D, StrainVector(director_strain(beam_point_values(x, ref, g)) - ref.strain[g]));
}

double beam_element_energy(const ElementVector& x, const BeamElementReference& ref,
                           const SectionStiffness& D) {
  double W = 0;
  for (int g = 0; g < kGaussPoints; ++g) {
    const StrainVector e = director_strain(beam_point_values(x, ref, g)) - ref.strain[g];
    W += 0.5 * ref.jacobian[g] * e.dot(D * e);
  }
  return W;
}

void beam_element_residual_tangent(const ElementVector& x, const BeamElementReference& ref,
                                   const SectionStiffness& D, ElementVector& f, ElementMatrix* K,
                                   const GaussStresses* iteration_stress) {
  f.setZero();
  if (K) K->setZero();
  for (int g = 0; g < kGaussPoints; ++g) {
    const Shape& s = gauss_shape(g);
    const double J = ref.jacobian[g], inv_jac = 1 / J;
    const PointValues v = point_values(x, s, inv_jac);
    const StrainJacobian B = director_strain_jacobian(v);
    const StrainVector sigma = times(D, StrainVector(director_strain(v) - ref.strain[g]));
    const PointValues fv = J * times_transposed(B, sigma);
    PointMatrix Kv;
    if (K) {
      const StrainVector& geometric = iteration_stress ? (*iteration_stress)[g] : sigma;
      Kv = director_strain_hessian_contraction(geometric);
      add_material_tangent(B, D, Kv);
      Kv *= J;
    }

    // With G = ∂v/∂x (each node vector feeds at most two point vectors): f += Gᵀ fv and
    // K += Gᵀ Kv G, the latter as T = Kv G first, then Gᵀ T.
    Feed feeds[kElementNodes * 3];
    for (int n = 0; n < kElementNodes; ++n)
      for (int t = 0; t < 3; ++t)
        feeds[3 * n + t] = feed(s, inv_jac, n, t);
    for (int q = 0; q < kElementNodes * 3; ++q)  // node vector q: DOFs 3q..3q+2 (9 n + 3 t)
      for (int k = 0; k < feeds[q].count; ++k)
        f.segment<3>(3 * q) += feeds[q].weight[k] * fv.segment<3>(3 * feeds[q].point[k]);
    if (!K) continue;
    Eigen::Matrix<double, kPointDofs, kElementDofs> T =
        Eigen::Matrix<double, kPointDofs, kElementDofs>::Zero();
    for (int q = 0; q < kElementNodes * 3; ++q)
      for (int k = 0; k < feeds[q].count; ++k)
        T.middleCols<3>(3 * q) += feeds[q].weight[k] * Kv.middleCols<3>(3 * feeds[q].point[k]);
    for (int q = 0; q < kElementNodes * 3; ++q)
      for (int k = 0; k < feeds[q].count; ++k)
        K->middleRows<3>(3 * q) += feeds[q].weight[k] * T.middleRows<3>(3 * feeds[q].point[k]);
  }
}

GaussStresses beam_linearized_stresses(const ElementVector& x, const ElementVector& dx,
                                       const BeamElementReference& ref, const SectionStiffness& D) {
  GaussStresses out;
  for (int g = 0; g < kGaussPoints; ++g) {
    const Shape& s = gauss_shape(g);
    const double inv_jac = 1 / ref.jacobian[g];
    const PointValues v = point_values(x, s, inv_jac);
    const PointValues dv = point_values(dx, s, inv_jac);  // the map x -> v is linear
    out[g] =
        times(D, StrainVector(director_strain(v) - ref.strain[g] + times(director_strain_jacobian(v), dv)));
  }
  return out;
}

}  // namespace heddle::full
