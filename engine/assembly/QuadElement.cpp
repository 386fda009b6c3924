// Q1 element kernel of the growing body. See QuadElement.hpp.
//
// With G = F_g^-1 and the "grown" shape gradients G_aM = sum_J dN_a/dX_J G_JM (so that
// dF_e_iM / du_ai = G_aM), per Gauss point, s = w j J_g:
//   r_ai   += s sum_M P_e_iM G_aM
//   K_aibk += s sum_{M,N} G_aM A_e_iMkN G_bN
// which is sum_{J,L} dN_a/dX_J dP_iJ/dF_kL dN_b/dX_L with dP_iJ/dF_kL = J_g A_e_iMkN G_JM G_LN.
// The law gives P_e and A_e (MaterialLaw::at) from H_e = F_e - I, formed from grad u without
// adding I (GrowthPoint::elastic_H); the contraction is the same for every law and growth law.
// No heap allocation; only what `request` asks for is computed.
#include "engine/assembly/QuadElement.hpp"

#include <cmath>
#include <limits>

namespace gyrify {

namespace {

constexpr double kGauss = 0.57735026918962576451;  // 1/sqrt(3); the 2x2 weights are all 1
constexpr double kXiNode[4] = {-1.0, 1.0, 1.0, -1.0};
constexpr double kEtaNode[4] = {-1.0, -1.0, 1.0, 1.0};
constexpr double kXiGauss[4] = {-kGauss, kGauss, kGauss, -kGauss};
constexpr double kEtaGauss[4] = {-kGauss, -kGauss, kGauss, kGauss};

// Reference shape gradients dN_a/dxi, dN_a/deta at the Gauss points, and at the cell centre
// (xi = eta = 0: dN_a/dxi = xi_a / 4, dN_a/deta = eta_a / 4).
struct RefGrad {
  double d[4][4][2] = {};  // [q][a][xi/eta]
};

constexpr RefGrad make_ref_grad() {
  RefGrad r;
  for (int q = 0; q < 4; ++q)
    for (int a = 0; a < 4; ++a) {
      r.d[q][a][0] = 0.25 * kXiNode[a] * (1.0 + kEtaNode[a] * kEtaGauss[q]);
      r.d[q][a][1] = 0.25 * kEtaNode[a] * (1.0 + kXiNode[a] * kXiGauss[q]);
    }
  return r;
}

constexpr RefGrad kRef = make_ref_grad();

// Shape functions N_a at the Gauss points.
struct GaussShape {
  double N[4][4] = {};  // [q][a]
};

constexpr GaussShape make_gauss_shape() {
  GaussShape g;
  for (int q = 0; q < 4; ++q)
    for (int a = 0; a < 4; ++a)
      g.N[q][a] = 0.25 * (1.0 + kXiNode[a] * kXiGauss[q]) * (1.0 + kEtaNode[a] * kEtaGauss[q]);
  return g;
}

constexpr GaussShape kShape = make_gauss_shape();

struct CentreGrad {
  double d[4][2] = {};  // [a][xi/eta]
};

constexpr CentreGrad make_centre_grad() {
  CentreGrad c;
  for (int a = 0; a < 4; ++a) {
    c.d[a][0] = 0.25 * kXiNode[a];
    c.d[a][1] = 0.25 * kEtaNode[a];
  }
  return c;
}

constexpr CentreGrad kCentre = make_centre_grad();

// Jacobian determinant j of the reference map at the point whose reference shape gradients are
// d[a] and, if dN != nullptr, the physical shape gradients dN[a][J] = dN_a/dX_J there.
inline double reference_map(const CellCoords& X, const double (*d)[2], double (*dN)[2]) {
  double x_xi = 0.0, x_eta = 0.0, y_xi = 0.0, y_eta = 0.0;
  for (int a = 0; a < 4; ++a) {
    x_xi += X[2 * a] * d[a][0];
    x_eta += X[2 * a] * d[a][1];
    y_xi += X[2 * a + 1] * d[a][0];
    y_eta += X[2 * a + 1] * d[a][1];
  }
  const double j = x_xi * y_eta - x_eta * y_xi;
  if (dN != nullptr) {
    const double inv_j = 1.0 / j;
    for (int a = 0; a < 4; ++a) {
      const double dxi = d[a][0], deta = d[a][1];
      dN[a][0] = (y_eta * dxi - y_xi * deta) * inv_j;
      dN[a][1] = (x_xi * deta - x_eta * dxi) * inv_j;
    }
  }
  return j;
}

// H = grad u = sum_a u_a (x) dN_a/dX, row-major {xx, xy, yx, yy}.
inline Mat2 displacement_gradient(const double (*dN)[2], const CellVector& u) {
  Mat2 H{};
  for (int a = 0; a < 4; ++a) {
    const double ux = u[2 * a], uy = u[2 * a + 1];
    H[0] += ux * dN[a][0];
    H[1] += ux * dN[a][1];
    H[2] += uy * dN[a][0];
    H[3] += uy * dN[a][1];
  }
  return H;
}

}  // namespace

double quad_area(const CellCoords& X) {
  double area = 0.0;
  for (int q = 0; q < 4; ++q) area += reference_map(X, kRef.d[q], nullptr);
  return area;
}

std::array<QuadPoint, 4> quad_points(const CellCoords& X) {
  std::array<QuadPoint, 4> points;
  for (int q = 0; q < 4; ++q) {
    QuadPoint& p = points[q];
    p.weight = reference_map(X, kRef.d[q], nullptr);
    for (int a = 0; a < 4; ++a) {
      p.N[a] = kShape.N[q][a];
      p.x += p.N[a] * X[2 * a];
      p.y += p.N[a] * X[2 * a + 1];
    }
  }
  return points;
}

namespace {

// Kinematics at the 4 Gauss points: j_q, dN_a/dX_J and H = grad u.
struct GaussKinematics {
  double dN[4][4][2];
  double j[4];
  Mat2 H[4];
};

// Fills k; sets out.min_J and out.valid (false: inverted or degenerate somewhere).
void kinematics(const CellCoords& X, const CellVector& u, GaussKinematics& k, QuadElementResult& out) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double min_J = kInf;
  bool valid = true;
  for (int q = 0; q < 4; ++q) {
    k.j[q] = reference_map(X, kRef.d[q], k.dN[q]);
    const Mat2& H = k.H[q] = displacement_gradient(k.dN[q], u);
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
void add_residual(const Mat2& P, const double (*G)[2], double s, double* r) {
  for (int a = 0; a < 4; ++a) {
    r[2 * a] += s * (P[0] * G[a][0] + P[1] * G[a][1]);
    r[2 * a + 1] += s * (P[2] * G[a][0] + P[3] * G[a][1]);
  }
}

// K_aibk += s sum_{M,N} G_aM A_iMkN G_bN; the upper block triangle only (mirrored by the caller).
void add_tangent(const Tangent2& A, const double (*G)[2], double s, double* K) {
  double B[4][2][2][2];  // B[a][i][k][N] = s sum_M G_aM A_iMkN
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 2; ++i)
      for (int k = 0; k < 2; ++k)
        for (int N = 0; N < 2; ++N)
          B[a][i][k][N] = s * (G[a][0] * A[(2 * i) * 4 + 2 * k + N] + G[a][1] * A[(2 * i + 1) * 4 + 2 * k + N]);
  for (int a = 0; a < 4; ++a)
    for (int c = a; c < 4; ++c) {
      double* Ka = K + (2 * a) * 8 + 2 * c;
      for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 2; ++k) Ka[8 * i + k] += B[a][i][k][0] * G[c][0] + B[a][i][k][1] * G[c][1];
    }
}

// The growth at Gauss point q of a law that varies along the slab.
GrowthPoint growth_at(const CellGrowth& growth, const CellCoords& X, int q) {
  double x = 0.0;
  for (int a = 0; a < 4; ++a) x += kShape.N[q][a] * X[2 * a];
  return growth.at(x);
}

// The full 8 x 8 tangent from its upper block triangle.
void mirror_tangent(const double* K, CellMatrix& tangent) {
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 8; ++k)  // rows/cols in the same node block are all filled; across blocks only a < c
      tangent[i * 8 + k] = ((i >> 1) <= (k >> 1)) ? K[i * 8 + k] : K[k * 8 + i];
}

}  // namespace

void evaluate_quad(const CellCoords& X, const CellVector& u, const MaterialLaw& law, const CellGrowth& growth,
                   unsigned request, QuadElementResult& out) {
  GaussKinematics k;
  kinematics(X, u, k, out);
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
  const bool uniform = growth.law.uniform_along_slab();
  const GrowthPoint cell_growth = uniform ? growth.at(0.0) : GrowthPoint{};
  double W = 0.0;
  double r[8] = {};
  double K[64] = {};
  for (int q = 0; q < 4; ++q) {
    const GrowthPoint g = uniform ? cell_growth : growth_at(growth, X, q);
    const LawPoint m = law.at(g.elastic_H(k.H[q]), parts);
    const double s = k.j[q] * g.J;  // w_q j_q J_g
    if (want_W) W += s * m.energy;
    if (!(want_r || want_K)) continue;
    double G[4][2];  // grown shape gradients G_aM = dN_a/dX_J (F_g^-1)_JM
    for (int a = 0; a < 4; ++a) {
      G[a][0] = k.dN[q][a][0] * g.inverse[0] + k.dN[q][a][1] * g.inverse[2];
      G[a][1] = k.dN[q][a][0] * g.inverse[1] + k.dN[q][a][1] * g.inverse[3];
    }
    if (want_r) add_residual(m.stress, G, s, r);
    if (want_K) add_tangent(m.tangent, G, s, K);
  }
  if (want_W) out.energy = W;
  if (want_r)
    for (int i = 0; i < 8; ++i) out.residual[i] = r[i];
  if (want_K) mirror_tangent(K, out.tangent);
}

Mat2 centre_gradient(const CellCoords& X, const CellVector& u) {
  double dN[4][2];
  reference_map(X, kCentre.d, dN);
  return displacement_gradient(dN, u);
}

CellStress cell_stress(const CellCoords& X, const CellVector& u, const MaterialLaw& law, const CellGrowth& growth) {
  double x = 0.0;
  for (int a = 0; a < 4; ++a) x += 0.25 * X[2 * a];
  const GrowthPoint g = growth.at(x);
  return {cauchy_stress(law, g.elastic_H(centre_gradient(X, u))), g.J};
}

}  // namespace gyrify
