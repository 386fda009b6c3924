// Q1 element kernel of the growing neo-Hookean body. See QuadElement.hpp.
//
// With F_g = diag(theta, 1) and g = (1/theta, 1) the diagonal of F_g^-1, write the "grown"
// shape gradients G_a = (g_x dN_a/dX_x, dN_a/dX_y) and b_a = F_e^-T G_a. Then, per Gauss point,
//   r_ai   += w j theta (P_e G_a)_i
//   K_aibk += w j theta [ mu d_ik (G_a . G_b) + (mu - lambda ln J_e) b_ak b_bi + lambda b_ai b_bk ]
// which is sum_{J,L} dN_a/dX_J dP_iJ/dF_kL dN_b/dX_L with
//   dP_iJ/dF_kL = J_g sum_{M,N} A_e_iMkN Finv_g_JM Finv_g_LN = theta g_J g_L A_e_iJkL.
// The material is evaluated from H_e = F_e - I, formed from grad u without adding I
// (H_e_xx = (H_xx + 1 - theta) / theta, exact at theta = 1), in the cancellation-free forms of
// NeoHookean.cpp. No heap allocation; only what `request` asks for is computed.
#include "engine/assembly/QuadElement.hpp"

#include "engine/material/LogSeries.hpp"

#include <cmath>
#include <limits>

namespace gyrify {

namespace {

constexpr double kGauss = 0.57735026918962576451;  // 1/sqrt(3); the 2x2 weights are all 1
constexpr double kXiNode[4] = {-1.0, 1.0, 1.0, -1.0};
constexpr double kEtaNode[4] = {-1.0, -1.0, 1.0, 1.0};
constexpr double kXiGauss[4] = {-kGauss, kGauss, kGauss, -kGauss};
constexpr double kEtaGauss[4] = {-kGauss, -kGauss, kGauss, kGauss};

// Reference shape gradients dN_a/dxi, dN_a/deta at the Gauss points.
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

// Jacobian determinant j of the reference map at Gauss point q and, if dN != nullptr,
// the physical shape gradients dN[a][J] = dN_a/dX_J.
inline double reference_map(const CellCoords& X, int q, double (*dN)[2]) {
  double x_xi = 0.0, x_eta = 0.0, y_xi = 0.0, y_eta = 0.0;
  for (int a = 0; a < 4; ++a) {
    x_xi += X[2 * a] * kRef.d[q][a][0];
    x_eta += X[2 * a] * kRef.d[q][a][1];
    y_xi += X[2 * a + 1] * kRef.d[q][a][0];
    y_eta += X[2 * a + 1] * kRef.d[q][a][1];
  }
  const double j = x_xi * y_eta - x_eta * y_xi;
  if (dN != nullptr) {
    const double inv_j = 1.0 / j;
    for (int a = 0; a < 4; ++a) {
      const double dxi = kRef.d[q][a][0], deta = kRef.d[q][a][1];
      dN[a][0] = (y_eta * dxi - y_xi * deta) * inv_j;
      dN[a][1] = (x_xi * deta - x_eta * dxi) * inv_j;
    }
  }
  return j;
}

}  // namespace

double quad_area(const CellCoords& X) {
  double area = 0.0;
  for (int q = 0; q < 4; ++q) area += reference_map(X, q, nullptr);
  return area;
}

void evaluate_quad(const CellCoords& X, const CellVector& u, const NeoHookean& law, const GrowthTensor& growth,
                   unsigned request, QuadElementResult& out) {
  constexpr double kInf = std::numeric_limits<double>::infinity();

  // Pass 1: geometry, displacement gradients H = grad u and det F at the 4 Gauss points.
  double dN[4][4][2];
  double jq[4];
  double H[4][4];  // [q][xx, xy, yx, yy]
  double min_J = kInf;
  bool valid = true;
  for (int q = 0; q < 4; ++q) {
    jq[q] = reference_map(X, q, dN[q]);
    double hxx = 0.0, hxy = 0.0, hyx = 0.0, hyy = 0.0;
    for (int a = 0; a < 4; ++a) {
      const double ux = u[2 * a], uy = u[2 * a + 1];
      hxx += ux * dN[q][a][0];
      hxy += ux * dN[q][a][1];
      hyx += uy * dN[q][a][0];
      hyy += uy * dN[q][a][1];
    }
    H[q][0] = hxx;
    H[q][1] = hxy;
    H[q][2] = hyx;
    H[q][3] = hyy;
    const double J = 1.0 + (hxx + hyy + (hxx * hyy - hxy * hyx));
    if (!(jq[q] > 0.0) || !std::isfinite(J)) {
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
  if (!valid) {
    out.energy = kInf;
    return;
  }

  const bool want_W = (request & kEnergy) != 0u;
  const bool want_r = (request & kResidual) != 0u;
  const bool want_K = (request & kTangent) != 0u;
  if (!(want_W || want_r || want_K)) return;

  const double mu = law.mu, lambda = law.lambda;
  const double theta = growth.theta;
  const double inv_theta = 1.0 / theta;
  const double one_minus_theta = 1.0 - theta;

  double W = 0.0;
  double r[8] = {};
  double K[64] = {};

  // Pass 2: material at each Gauss point.
  for (int q = 0; q < 4; ++q) {
    // H_e = F F_g^-1 - I.
    const double exx = (H[q][0] + one_minus_theta) * inv_theta;
    const double exy = H[q][1];
    const double eyx = H[q][2] * inv_theta;
    const double eyy = H[q][3];
    const double dh = exx * eyy - exy * eyx;
    const double x = exx + eyy + dh;  // J_e - 1
    const double lnJ = std::log1p(x);
    const double s = jq[q] * theta;  // w_q j_q J_g

    if (want_W) {
      const double dev = (exx - eyy) * (exx - eyy) + (exy + eyx) * (exy + eyx);
      W += s * (0.5 * mu * dev + mu * x_minus_log1p(x, lnJ) + 0.5 * lambda * lnJ * lnJ);
    }
    if (!(want_r || want_K)) continue;

    const double invJ = 1.0 / (1.0 + x);
    // Grown shape gradients G_a.
    double G[4][2];
    for (int a = 0; a < 4; ++a) {
      G[a][0] = dN[q][a][0] * inv_theta;
      G[a][1] = dN[q][a][1];
    }

    if (want_r) {
      const double ll = lambda * lnJ;
      const double Pxx = (mu * (2.0 * exx + dh + x * exx) + ll * (1.0 + eyy)) * invJ;
      const double Pxy = (mu * ((1.0 + x) * exy + eyx) - ll * eyx) * invJ;
      const double Pyx = (mu * ((1.0 + x) * eyx + exy) - ll * exy) * invJ;
      const double Pyy = (mu * (2.0 * eyy + dh + x * eyy) + ll * (1.0 + exx)) * invJ;
      for (int a = 0; a < 4; ++a) {
        r[2 * a] += s * (Pxx * G[a][0] + Pxy * G[a][1]);
        r[2 * a + 1] += s * (Pyx * G[a][0] + Pyy * G[a][1]);
      }
    }

    if (want_K) {
      // F_e^-T = cof(F_e) / J_e.
      const double Txx = (1.0 + eyy) * invJ, Txy = -eyx * invJ;
      const double Tyx = -exy * invJ, Tyy = (1.0 + exx) * invJ;
      double b[4][2];
      for (int a = 0; a < 4; ++a) {
        b[a][0] = Txx * G[a][0] + Txy * G[a][1];
        b[a][1] = Tyx * G[a][0] + Tyy * G[a][1];
      }
      const double smu = s * mu;
      const double sc1 = s * (mu - lambda * lnJ);
      const double slam = s * lambda;
      const double sdiag = sc1 + slam;
      for (int a = 0; a < 4; ++a) {
        for (int c = a; c < 4; ++c) {  // upper block triangle; mirrored below
          const double gab = G[a][0] * G[c][0] + G[a][1] * G[c][1];
          double* Ka = K + (2 * a) * 8 + 2 * c;
          Ka[0] += smu * gab + sdiag * b[a][0] * b[c][0];               // (a,x),(c,x)
          Ka[1] += sc1 * b[a][1] * b[c][0] + slam * b[a][0] * b[c][1];  // (a,x),(c,y)
          Ka[8] += sc1 * b[a][0] * b[c][1] + slam * b[a][1] * b[c][0];  // (a,y),(c,x)
          Ka[9] += smu * gab + sdiag * b[a][1] * b[c][1];               // (a,y),(c,y)
        }
      }
    }
  }

  if (want_W) out.energy = W;
  if (want_r)
    for (int i = 0; i < 8; ++i) out.residual[i] = r[i];
  if (want_K) {
    for (int i = 0; i < 8; ++i) {
      for (int k = 0; k < 8; ++k) {
        // Rows/cols in the same node block are all filled; across blocks only a < c was.
        out.tangent[i * 8 + k] = ((i >> 1) <= (k >> 1)) ? K[i * 8 + k] : K[k * 8 + i];
      }
    }
  }
}

}  // namespace gyrify
