// Element kernel of the growing body, for any order of ElementShape. See QuadElement.hpp.
//
// With G = F_g^-1 and the "grown" shape gradients G_aM = sum_J dN_a/dX_J G_JM (so that
// dF_e_iM / du_ai = G_aM), per Gauss point, s = w j J_g:
//   r_ai   += s sum_M P_e_iM G_aM
//   K_aibk += s sum_{M,N} G_aM A_e_iMkN G_bN
// which is sum_{J,L} dN_a/dX_J dP_iJ/dF_kL dN_b/dX_L with dP_iJ/dF_kL = J_g A_e_iMkN G_JM G_LN.
// The law gives P_e and A_e (MaterialLaw::at) from H_e = F_e - I, formed from grad u without
// adding I (GrowthPoint::elastic_H); the contraction is the same for every law, growth law and
// element order. No heap allocation; only what `request` asks for is computed.
#include "engine/assembly/QuadElement.hpp"

#include <cmath>
#include <limits>

namespace gyrify {

namespace {

// Jacobian determinant j of the isoparametric map at the point whose reference shape gradients
// are d[a] and, if dN != nullptr, the physical shape gradients dN[a][J] = dN_a/dX_J there.
inline double reference_map(int n, const CellCoords& X, const double (*d)[2], double (*dN)[2]) {
  double x_xi = 0.0, x_eta = 0.0, y_xi = 0.0, y_eta = 0.0;
  for (int a = 0; a < n; ++a) {
    x_xi += X[2 * a] * d[a][0];
    x_eta += X[2 * a] * d[a][1];
    y_xi += X[2 * a + 1] * d[a][0];
    y_eta += X[2 * a + 1] * d[a][1];
  }
  const double j = x_xi * y_eta - x_eta * y_xi;
  if (dN != nullptr) {
    const double inv_j = 1.0 / j;
    for (int a = 0; a < n; ++a) {
      const double dxi = d[a][0], deta = d[a][1];
      dN[a][0] = (y_eta * dxi - y_xi * deta) * inv_j;
      dN[a][1] = (x_xi * deta - x_eta * dxi) * inv_j;
    }
  }
  return j;
}

// H = grad u = sum_a u_a (x) dN_a/dX, row-major {xx, xy, yx, yy}.
inline Mat2 displacement_gradient(int n, const double (*dN)[2], const CellVector& u) {
  Mat2 H{};
  for (int a = 0; a < n; ++a) {
    const double ux = u[2 * a], uy = u[2 * a + 1];
    H[0] += ux * dN[a][0];
    H[1] += ux * dN[a][1];
    H[2] += uy * dN[a][0];
    H[3] += uy * dN[a][1];
  }
  return H;
}

// x of the point whose shape functions are N.
inline double point_x(int n, const double* N, const CellCoords& X) {
  double x = 0.0;
  for (int a = 0; a < n; ++a) x += N[a] * X[2 * a];
  return x;
}

}  // namespace

double quad_area(const ElementShape& shape, const CellCoords& X) {
  double area = 0.0;
  for (int q = 0; q < shape.points; ++q) area += shape.weight[q] * reference_map(shape.nodes, X, shape.dN[q], nullptr);
  return area;
}

QuadPoints quad_points(const ElementShape& shape, const CellCoords& X) {
  QuadPoints points;
  points.count = shape.points;
  for (int q = 0; q < shape.points; ++q) {
    QuadPoint& p = points.point[q];
    p.weight = shape.weight[q] * reference_map(shape.nodes, X, shape.dN[q], nullptr);
    for (int a = 0; a < shape.nodes; ++a) {
      p.N[a] = shape.N[q][a];
      p.x += p.N[a] * X[2 * a];
      p.y += p.N[a] * X[2 * a + 1];
    }
  }
  return points;
}

namespace {

// Kinematics at the Gauss points: j_q, dN_a/dX_J and H = grad u.
struct GaussKinematics {
  double dN[kMaxCellPoints][kMaxCellNodes][2];
  double j[kMaxCellPoints];
  Mat2 H[kMaxCellPoints];
};

// Fills k; sets out.min_J and out.valid (false: inverted or degenerate somewhere).
void kinematics(const ElementShape& shape, const CellCoords& X, const CellVector& u, GaussKinematics& k,
                QuadElementResult& out) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double min_J = kInf;
  bool valid = true;
  for (int q = 0; q < shape.points; ++q) {
    k.j[q] = reference_map(shape.nodes, X, shape.dN[q], k.dN[q]);
    const Mat2& H = k.H[q] = displacement_gradient(shape.nodes, k.dN[q], u);
    const double J = 1.0 + (H[0] + H[3] + (H[0] * H[3] - H[1] * H[2]));
    if (!(k.j[q] > 0.0) || !std::isfinite(J)) {
      // Degenerate/clockwise reference cell or non-finite input: report as inverted.
      valid = false;
      min_J = -kInf;
    } else {
      if (J < min_J) min_J = J;
      if (!(J > 0.0)) valid = false;
    }
  }
  out.min_J = min_J;
  out.valid = valid;
}

// r_ai += s (P_e G_a)_i
void add_residual(int n, const Mat2& P, const double (*G)[2], double s, double* r) {
  for (int a = 0; a < n; ++a) {
    r[2 * a] += s * (P[0] * G[a][0] + P[1] * G[a][1]);
    r[2 * a + 1] += s * (P[2] * G[a][0] + P[3] * G[a][1]);
  }
}

// K_aibk += s sum_{M,N} G_aM A_iMkN G_bN; the upper block triangle only (mirrored by the caller).
void add_tangent(int n, const Tangent2& A, const double (*G)[2], double s, double* K) {
  double B[kMaxCellNodes][2][2][2];  // B[a][i][k][N] = s sum_M G_aM A_iMkN
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < 2; ++i)
      for (int k = 0; k < 2; ++k)
        for (int N = 0; N < 2; ++N)
          B[a][i][k][N] = s * (G[a][0] * A[(2 * i) * 4 + 2 * k + N] + G[a][1] * A[(2 * i + 1) * 4 + 2 * k + N]);
  for (int a = 0; a < n; ++a)
    for (int c = a; c < n; ++c) {
      double* Ka = K + cell_entry(2 * a, 2 * c);
      for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 2; ++k) Ka[kMaxCellDofs * i + k] += B[a][i][k][0] * G[c][0] + B[a][i][k][1] * G[c][1];
    }
}

// The full tangent of 2n DOFs from its upper block triangle.
void mirror_tangent(int dofs, const double* K, CellMatrix& tangent) {
  for (int i = 0; i < dofs; ++i)
    for (int k = 0; k < dofs; ++k)  // rows/cols in the same node block are all filled; across blocks only a < c
      tangent[cell_entry(i, k)] = ((i >> 1) <= (k >> 1)) ? K[cell_entry(i, k)] : K[cell_entry(k, i)];
}

}  // namespace

void evaluate_quad(const ElementShape& shape, const CellCoords& X, const CellVector& u, const MaterialLaw& law,
                   const CellGrowth& growth, unsigned request, QuadElementResult& out) {
  GaussKinematics k;
  kinematics(shape, X, u, k, out);
  if (!out.valid) {
    out.energy = std::numeric_limits<double>::infinity();
    return;
  }
  const bool want_W = (request & kEnergy) != 0u;
  const bool want_r = (request & kResidual) != 0u;
  const bool want_K = (request & kTangent) != 0u;
  if (!(want_W || want_r || want_K)) return;
  const unsigned parts = (want_W ? MaterialLaw::kEnergy : 0u) | (want_r ? MaterialLaw::kStress : 0u) |
                         (want_K ? MaterialLaw::kTangent : 0u);
  const int n = shape.nodes, dofs = 2 * n;
  const bool uniform = growth.law.uniform_along_slab();
  const GrowthPoint cell_growth = uniform ? growth.at(0.0) : GrowthPoint{};
  double W = 0.0;
  double r[kMaxCellDofs] = {};
  double K[kMaxCellDofs * kMaxCellDofs];
  if (want_K)
    for (int i = 0; i < dofs; ++i)
      for (int c = 0; c < dofs; ++c) K[cell_entry(i, c)] = 0.0;
  for (int q = 0; q < shape.points; ++q) {
    const GrowthPoint g = uniform ? cell_growth : growth.at(point_x(n, shape.N[q], X));
    const LawPoint m = law.at(g.elastic_H(k.H[q]), parts);
    const double s = shape.weight[q] * k.j[q] * g.J;  // w_q j_q J_g
    if (want_W) W += s * m.energy;
    if (!(want_r || want_K)) continue;
    double G[kMaxCellNodes][2];  // grown shape gradients G_aM = dN_a/dX_J (F_g^-1)_JM
    for (int a = 0; a < n; ++a) {
      G[a][0] = k.dN[q][a][0] * g.inverse[0] + k.dN[q][a][1] * g.inverse[2];
      G[a][1] = k.dN[q][a][0] * g.inverse[1] + k.dN[q][a][1] * g.inverse[3];
    }
    if (want_r) add_residual(n, m.stress, G, s, r);
    if (want_K) add_tangent(n, m.tangent, G, s, K);
  }
  if (want_W) out.energy = W;
  if (want_r)
    for (int i = 0; i < dofs; ++i) out.residual[i] = r[i];
  if (want_K) mirror_tangent(dofs, K, out.tangent);
}

Mat2 centre_gradient(const ElementShape& shape, const CellCoords& X, const CellVector& u) {
  double dN[kMaxCellNodes][2];
  reference_map(shape.nodes, X, shape.centre_dN, dN);
  return displacement_gradient(shape.nodes, dN, u);
}

CellStress cell_stress(const ElementShape& shape, const CellCoords& X, const CellVector& u, const MaterialLaw& law,
                       const CellGrowth& growth) {
  const GrowthPoint g = growth.at(point_x(shape.nodes, shape.centre_N, X));
  return {cauchy_stress(law, g.elastic_H(centre_gradient(shape, X, u))), g.J};
}

}  // namespace gyrify
