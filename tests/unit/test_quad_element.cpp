// Unit tests of the element kernel (engine/assembly/QuadElement) and its shape tables
// (engine/mesh/ElementShape), of both orders; docs/physics.md, Material and growth
#include <gtest/gtest.h>

#include "tests/unit/ArrayNorms.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "engine/assembly/QuadElement.hpp"
#include "engine/material/LayerGrowth.hpp"
#include "engine/material/MooneyRivlin.hpp"
#include "engine/material/NeoHookean.hpp"

namespace gyrify {
namespace {

constexpr unsigned kAll = kEnergy | kResidual | kTangent;

const NeoHookean kGray = NeoHookean::from_E_nu(3.0, 0.35);
const NeoHookean kWhite = NeoHookean::from_E_nu(1.0, 0.35);
const LayerGrowth kStudyGrowth;  // F_g = diag(theta, 1)
const MooneyRivlin kMooney(3.0, 0.35, 0.5);
// Growth that varies along the cell (period 1.5, of the order of kQuadA), across the layer at half
// the tangential rate.
const LayerGrowth kFieldGrowth({0.5, 0.4, 1.5, 0.2});

// General (non-rectangular, non-parallelogram) counter-clockwise cells: an O(1) one and a small
// flat one like those near the cortex (size 1e-2, aspect ~4, skewed).
const CellCoords kQuadA = {0.0, 0.0, 1.0, 0.15, 1.25, 1.1, -0.15, 0.9};
const CellCoords kQuadB = {0.50, 0.30, 0.54, 0.302, 0.5415, 0.3128, 0.5012, 0.3105};

// A cell of either order: the order-2 cells have the corners of kQuadA / kQuadB, their other nodes
// where the bilinear map puts them, moved by `bend` x the cell size (curved edges).
struct TestCell {
  const ElementShape* shape;
  CellCoords X;
  int dofs() const { return 2 * shape->nodes; }
};

TestCell biquadratic(const CellCoords& corners, double bend) {
  const ElementShape& q2 = element_shape(2);
  TestCell c{&q2, {}};
  const double size = std::sqrt(std::fabs((corners[4] - corners[0]) * (corners[7] - corners[3]) -
                                          (corners[6] - corners[2]) * (corners[5] - corners[1])) /
                                2.0);
  for (int a = 0; a < 9; ++a) {
    const double xi = q2.node_xi[a][0], eta = q2.node_xi[a][1];
    const double w[4] = {0.25 * (1 - xi) * (1 - eta), 0.25 * (1 + xi) * (1 - eta), 0.25 * (1 + xi) * (1 + eta),
                         0.25 * (1 - xi) * (1 + eta)};
    for (int i = 0; i < 2; ++i) {
      for (int b = 0; b < 4; ++b) c.X[2 * a + i] += w[b] * corners[2 * b + i];
      if (a >= 4) c.X[2 * a + i] += bend * size * (i == 0 ? std::sin(1.0 + a) : std::cos(2.0 * a));
    }
  }
  return c;
}

const TestCell kCellA{&element_shape(1), kQuadA}, kCellB{&element_shape(1), kQuadB};
const TestCell kCellA2 = biquadratic(kQuadA, 0.08), kCellB2 = biquadratic(kQuadB, 0.05);
const TestCell kCells[] = {kCellA, kCellB, kCellA2, kCellB2};

using gyrify_test::norm;
using gyrify_test::rel_err;

double cell_size(const TestCell& c) { return std::sqrt(quad_area(*c.shape, c.X)); }

QuadElementResult eval(const TestCell& c, const CellVector& u, const MaterialLaw& law, double theta,
                       unsigned request = kAll, const GrowthLaw& growth = kStudyGrowth) {
  QuadElementResult r;
  evaluate_quad(*c.shape, c.X, u, law, CellGrowth{growth, Layer::gray, theta}, request, r);
  return r;
}

Mat2 mul(const Mat2& A, const Mat2& B) {
  return {A[0] * B[0] + A[1] * B[2], A[0] * B[1] + A[1] * B[3], A[2] * B[0] + A[3] * B[2], A[2] * B[1] + A[3] * B[3]};
}

// u_a = (F0 - I) X_a + c, a homogeneous deformation.
CellVector homogeneous(const TestCell& c, const Mat2& F0, double cx = 0.0, double cy = 0.0) {
  const CellCoords& X = c.X;
  CellVector u{};
  for (int a = 0; a < c.shape->nodes; ++a) {
    const double x = X[2 * a], y = X[2 * a + 1];
    u[2 * a] = (F0[0] - 1.0) * x + F0[1] * y + cx;
    u[2 * a + 1] = F0[2] * x + (F0[3] - 1.0) * y + cy;
  }
  return u;
}

// Random displacement fields with det F > 0.05 at every Gauss point: a random homogeneous part
// around F_base (I or F_g) plus random nodal perturbations of size `amp` x cell size.
std::vector<CellVector> random_fields(const TestCell& X, double theta, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double h = cell_size(X);
  std::vector<CellVector> out;
  const double amps[] = {1e-4, 0.05, 0.2, 0.4};
  for (int n = 0; out.size() < 16 && n < 10000; ++n) {
    const double amp = amps[out.size() % 4];
    const bool grown = (out.size() / 4) % 2 == 1;
    Mat2 F0 = {(grown ? theta : 1.0) + amp * U(rng), amp * U(rng), amp * U(rng), 1.0 + amp * U(rng)};
    CellVector u = homogeneous(X, F0, 0.3 * h * U(rng), 0.3 * h * U(rng));
    for (int d = 0; d < X.dofs(); ++d) u[d] += amp * h * U(rng);
    const QuadElementResult r = eval(X, u, kWhite, 1.0, 0u);
    if (r.valid && r.min_J > 0.05) out.push_back(u);
  }
  EXPECT_EQ(out.size(), 16u);
  return out;
}

struct Case {
  const char* name;
  const MaterialLaw* law;
  double theta;
  const GrowthLaw* growth = &kStudyGrowth;
};
const Case kCases[] = {{"gray theta=1", &kGray, 1.0},
                       {"gray theta=2", &kGray, 2.0},
                       {"white theta=1", &kWhite, 1.0},
                       {"white theta=2", &kWhite, 2.0}};
// The derivative checks also run on another law and a growth law that varies inside the cell.
const Case kDerivativeCases[] = {{"gray theta=1", &kGray, 1.0},
                                 {"gray theta=2", &kGray, 2.0},
                                 {"white theta=2", &kWhite, 2.0},
                                 {"mooney-rivlin theta=2", &kMooney, 2.0},
                                 {"growth field, across, theta=1.8", &kGray, 1.8, &kFieldGrowth}};

// Twice the signed area of the polygon of the cell's corners (shoelace).
double corner_shoelace(const CellCoords& X) {
  double s = 0.0;
  for (int a = 0; a < 4; ++a) {
    const int b = (a + 1) % 4;
    s += X[2 * a] * X[2 * b + 1] - X[2 * b] * X[2 * a + 1];
  }
  return s;
}

TEST(QuadElement, QuadAreaOfKnownQuads) {
  const ElementShape& q1 = element_shape(1);
  EXPECT_NEAR(quad_area(q1, {0, 0, 1, 0, 1, 1, 0, 1}), 1.0, 1e-15);
  EXPECT_NEAR(quad_area(q1, {1, 2, 4, 2, 4, 2.5, 1, 2.5}), 1.5, 1e-15);
  // (0,0),(2,0),(3,2),(0,1): shoelace (0 + 4 + 3 + 0) / 2 = 3.5. The bilinear j is linear in
  // (xi, eta), so the 2x2 Gauss sum is exact.
  EXPECT_NEAR(quad_area(q1, {0, 0, 2, 0, 3, 2, 0, 1}), 3.5, 1e-14);
  EXPECT_NEAR(quad_area(q1, kQuadA), 0.5 * corner_shoelace(kQuadA), 1e-15);
}

// A biquadratic cell's edges are parabolas through their mid-edge nodes: its area is the corner
// polygon's plus, per edge, Archimedes' 2/3 x chord x offset of the parabolic segment (the
// centre node moves no boundary). Its j has degree 3 in each of xi, eta, which 3 x 3 Gauss
// points integrate exactly.
TEST(QuadElement, QuadAreaOfCurvedBiquadraticCells) {
  for (const TestCell& c : {kCellA2, kCellB2}) {
    const CellCoords& X = c.X;
    double area = 0.5 * corner_shoelace(X);
    for (int e = 0; e < 4; ++e) {
      const int a = e, b = (e + 1) % 4, m = 4 + e;  // edge a-b, its mid-edge node m
      const double ox = X[2 * m] - 0.5 * (X[2 * a] + X[2 * b]), oy = X[2 * m + 1] - 0.5 * (X[2 * a + 1] + X[2 * b + 1]);
      const double cx = X[2 * b] - X[2 * a], cy = X[2 * b + 1] - X[2 * a + 1];
      area -= 2.0 / 3.0 * (cx * oy - cy * ox);  // an offset to the left of a -> b (inwards) takes
    }
    EXPECT_NEAR(quad_area(*c.shape, X), area, 1e-12 * area);  // the shoelace of a small cell far from 0 loses digits
    // ... and a parallelogram's 9 nodes on its bilinear map give its area.
    const TestCell flat = biquadratic({0, 0, 2, 0, 3, 1.5, 1, 1.5}, 0.0);
    EXPECT_NEAR(quad_area(*flat.shape, flat.X), 3.0, 1e-14);
  }
}

// The shape tables: at every Gauss point the functions sum to 1 and their slopes to 0, they
// interpolate the polynomials of their order exactly (xi^p eta^p), and the weights integrate
// xi^(2p+1... ) the rule's degree: sum w = 4, sum w xi^2 = 4/3, for order 2 sum w xi^4 = 4/5.
TEST(ElementShape, TablesInterpolateTheirPolynomialsAndIntegrateTheRulesDegree) {
  for (int order : {1, 2}) {
    const ElementShape& s = element_shape(order);
    EXPECT_EQ(s.nodes, (order + 1) * (order + 1));
    double w = 0.0, w2 = 0.0, w4 = 0.0;
    for (int q = 0; q < s.points; ++q) {
      double sum = 0.0, dx = 0.0, dy = 0.0, xi = 0.0, eta = 0.0, p = 0.0, dp = 0.0;
      for (int a = 0; a < s.nodes; ++a) {
        const double xa = s.node_xi[a][0], ya = s.node_xi[a][1];
        sum += s.N[q][a];
        dx += s.dN[q][a][0];
        dy += s.dN[q][a][1];
        xi += s.N[q][a] * xa;
        eta += s.N[q][a] * ya;
        p += s.N[q][a] * std::pow(xa, order) * std::pow(ya, order);
        dp += s.dN[q][a][0] * std::pow(xa, order) * std::pow(ya, order);
      }
      EXPECT_NEAR(sum, 1.0, 1e-15);
      EXPECT_NEAR(dx, 0.0, 1e-15);
      EXPECT_NEAR(dy, 0.0, 1e-15);
      EXPECT_NEAR(p, std::pow(xi, order) * std::pow(eta, order), 1e-15);
      EXPECT_NEAR(dp, order * std::pow(xi, order - 1) * std::pow(eta, order), 1e-14);
      w += s.weight[q];
      w2 += s.weight[q] * xi * xi;
      w4 += s.weight[q] * std::pow(xi, 4) * std::pow(eta, 2);
    }
    EXPECT_NEAR(w, 4.0, 1e-15);
    EXPECT_NEAR(w2, 4.0 / 3.0, 1e-15);
    if (order == 2) {
      EXPECT_NEAR(w4, 0.4 * 2.0 / 3.0, 1e-15);  // int xi^4 = 2/5, int eta^2 = 2/3
    }
    double lumped = 0.0;
    for (int a = 0; a < s.nodes; ++a) {
      EXPECT_GT(s.lumped[a], 0.0);
      lumped += s.lumped[a];
      double integral = 0.0;  // the integral of N_a / 4
      for (int q = 0; q < s.points; ++q) integral += 0.25 * s.weight[q] * s.N[q][a];
      EXPECT_NEAR(s.lumped[a], integral, 1e-15);
    }
    EXPECT_NEAR(lumped, 1.0, 1e-15);
  }
}

TEST(QuadElement, ZeroDisplacementUngrownIsExactlyZero) {
  for (const TestCell& X : kCells) {
    const QuadElementResult r = eval(X, CellVector{}, kGray, 1.0);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.energy, 0.0);
    EXPECT_EQ(r.min_J, 1.0);
    for (double v : r.residual) EXPECT_EQ(v, 0.0);
  }
}

TEST(QuadElement, ResidualIsDerivativeOfEnergy) {
  double max_err = 0.0;
  for (const TestCell& X : kCells) {
    const double h = 1e-6 * cell_size(X);
    for (const Case& c : kDerivativeCases) {
      for (const CellVector& u : random_fields(X, c.theta, 11)) {
        const QuadElementResult r = eval(X, u, *c.law, c.theta, kAll, *c.growth);
        ASSERT_TRUE(r.valid);
        CellVector fd{};
        for (int d = 0; d < X.dofs(); ++d) {
          CellVector up = u, um = u;
          up[d] += h;
          um[d] -= h;
          fd[d] = (eval(X, up, *c.law, c.theta, kEnergy, *c.growth).energy -
                   eval(X, um, *c.law, c.theta, kEnergy, *c.growth).energy) /
                  (2.0 * h);
        }
        const double e = rel_err(r.residual, fd);
        max_err = std::max(max_err, e);
        EXPECT_LT(e, 1e-6) << c.name;
      }
    }
  }
  std::printf("[ info ] residual vs FD(energy): max rel err %.3e\n", max_err);
}

TEST(QuadElement, TangentIsDerivativeOfResidual) {
  double max_err = 0.0;
  for (const TestCell& X : kCells) {
    const double h = 1e-6 * cell_size(X);
    for (const Case& c : kDerivativeCases) {
      for (const CellVector& u : random_fields(X, c.theta, 12)) {
        const QuadElementResult r = eval(X, u, *c.law, c.theta, kAll, *c.growth);
        ASSERT_TRUE(r.valid);
        CellMatrix fd{};
        for (int d = 0; d < X.dofs(); ++d) {
          CellVector up = u, um = u;
          up[d] += h;
          um[d] -= h;
          const CellVector rp = eval(X, up, *c.law, c.theta, kResidual, *c.growth).residual;
          const CellVector rm = eval(X, um, *c.law, c.theta, kResidual, *c.growth).residual;
          for (int i = 0; i < X.dofs(); ++i) fd[cell_entry(i, d)] = (rp[i] - rm[i]) / (2.0 * h);
        }
        const double e = rel_err(r.tangent, fd);
        max_err = std::max(max_err, e);
        EXPECT_LT(e, 1e-6) << c.name;
      }
    }
  }
  std::printf("[ info ] tangent vs FD(residual): max rel err %.3e\n", max_err);
}

// Straightforward evaluation through MaterialLaw::stress/tangent and the header's formulas
// P = J_g P_e F_g^-T, dP_iJ/dF_kL = J_g sum_{M,N} A_e_iMkN Finv_g_JM Finv_g_LN; checks the
// kernel's contraction against the material class.
void reference_element(const CellCoords& X, const CellVector& u, const MaterialLaw& law, double theta, double& W,
                       CellVector& r, CellMatrix& K) {
  const GrowthPoint g = LayerGrowth().at(theta, 0.0, Layer::gray);
  const Mat2 Fgi = g.inverse;
  const double gp = 1.0 / std::sqrt(3.0);
  const double xiq[4] = {-gp, gp, gp, -gp}, etaq[4] = {-gp, -gp, gp, gp};
  const double xia[4] = {-1, 1, 1, -1}, etaa[4] = {-1, -1, 1, 1};
  W = 0.0;
  r = {};
  K = {};
  for (int q = 0; q < 4; ++q) {
    double dNr[4][2];
    Mat2 Jm = {0, 0, 0, 0};  // dX_i/dxi_J
    for (int a = 0; a < 4; ++a) {
      dNr[a][0] = 0.25 * xia[a] * (1 + etaa[a] * etaq[q]);
      dNr[a][1] = 0.25 * etaa[a] * (1 + xia[a] * xiq[q]);
      for (int i = 0; i < 2; ++i)
        for (int J = 0; J < 2; ++J) Jm[2 * i + J] += X[2 * a + i] * dNr[a][J];
    }
    const double j = det(Jm);
    const Mat2 Jinv = {Jm[3] / j, -Jm[1] / j, -Jm[2] / j, Jm[0] / j};
    double dN[4][2];
    for (int a = 0; a < 4; ++a)
      for (int J = 0; J < 2; ++J) dN[a][J] = dNr[a][0] * Jinv[0 * 2 + J] + dNr[a][1] * Jinv[1 * 2 + J];
    Mat2 F = {1, 0, 0, 1};
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < 2; ++i)
        for (int J = 0; J < 2; ++J) F[2 * i + J] += u[2 * a + i] * dN[a][J];
    const Mat2 Fe = mul(F, Fgi);
    W += j * g.J * law.energy(Fe);
    const Mat2 Pe = law.stress(Fe);
    const Tangent2 A = law.tangent(Fe);
    Mat2 P{};
    for (int i = 0; i < 2; ++i)
      for (int J = 0; J < 2; ++J)
        for (int M = 0; M < 2; ++M) P[2 * i + J] += g.J * Pe[2 * i + M] * Fgi[2 * J + M];
    Tangent2 C{};
    for (int i = 0; i < 2; ++i)
      for (int J = 0; J < 2; ++J)
        for (int k = 0; k < 2; ++k)
          for (int L = 0; L < 2; ++L)
            for (int M = 0; M < 2; ++M)
              for (int N = 0; N < 2; ++N)
                C[(2 * i + J) * 4 + 2 * k + L] +=
                    g.J * A[(2 * i + M) * 4 + 2 * k + N] * Fgi[2 * J + M] * Fgi[2 * L + N];
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < 2; ++i) {
        for (int J = 0; J < 2; ++J) r[2 * a + i] += j * P[2 * i + J] * dN[a][J];
        for (int b = 0; b < 4; ++b)
          for (int k = 0; k < 2; ++k)
            for (int J = 0; J < 2; ++J)
              for (int L = 0; L < 2; ++L)
                K[cell_entry(2 * a + i, 2 * b + k)] += j * dN[a][J] * C[(2 * i + J) * 4 + 2 * k + L] * dN[b][L];
      }
  }
}

TEST(QuadElement, MatchesMaterialClassContraction) {
  double max_err = 0.0;
  for (const TestCell& X : {kCellA, kCellB}) {  // the reference is written for order 1
    for (const Case& c : kCases) {
      for (const CellVector& u : random_fields(X, c.theta, 13)) {
        const QuadElementResult res = eval(X, u, *c.law, c.theta);
        double W;
        CellVector r;
        CellMatrix K;
        reference_element(X.X, u, *c.law, c.theta, W, r, K);
        // The reference goes through F = I + H, losing the digits of H below 1e-16; for the
        // near-identity fields (|H_e| ~ 1e-4) that is ~1e-12 relative, hence 1e-10 here.
        EXPECT_NEAR(res.energy, W, 1e-10 * std::fabs(W)) << c.name;
        const double er = rel_err(res.residual, r), eK = rel_err(res.tangent, K);
        max_err = std::max({max_err, er, eK});
        EXPECT_LT(er, 1e-10) << c.name;
        EXPECT_LT(eK, 1e-12) << c.name;
      }
    }
  }
  std::printf("[ info ] kernel vs NeoHookean-class contraction: max rel err %.3e\n", max_err);
}

TEST(QuadElement, TangentIsSymmetric) {
  for (const TestCell& X : {kCellA, kCellA2})
    for (const Case& c : kCases) {
      for (const CellVector& u : random_fields(X, c.theta, 14)) {
        const QuadElementResult r = eval(X, u, *c.law, c.theta);
        const double scale = norm(r.tangent);
        for (int i = 0; i < X.dofs(); ++i)
          for (int k = 0; k < X.dofs(); ++k)
            EXPECT_LE(std::fabs(r.tangent[cell_entry(i, k)] - r.tangent[cell_entry(k, i)]), 1e-14 * scale);
      }
    }
}

TEST(QuadElement, EnergyInvariantUnderRigidRotation) {
  for (const TestCell& X : kCells) {
    for (const Case& c : kCases) {
      for (const CellVector& u : random_fields(X, c.theta, 15)) {
        const double W = eval(X, u, *c.law, c.theta).energy;
        for (double phi : {0.4, -1.3, 2.8}) {
          const double cs = std::cos(phi), sn = std::sin(phi);
          CellVector ur{};  // u' = (R - I) X + R u
          for (int a = 0; a < X.shape->nodes; ++a) {
            const double xx = X.X[2 * a] + u[2 * a], xy = X.X[2 * a + 1] + u[2 * a + 1];
            ur[2 * a] = cs * xx - sn * xy - X.X[2 * a];
            ur[2 * a + 1] = sn * xx + cs * xy - X.X[2 * a + 1];
          }
          const QuadElementResult rr = eval(X, ur, *c.law, c.theta);
          ASSERT_TRUE(rr.valid);
          // Fields with amp 1e-4 at theta = 1 have W ~ 1e-8 mu h^2: the rotated gradient
          // R F - I = O(1) carries rounding ~1e-16, i.e. ~1e-12 relative to a strain of 1e-4.
          const double tol = 1e-12 * W + 1e-15 * c.law->shear_modulus() * quad_area(*X.shape, X.X);
          EXPECT_NEAR(rr.energy, W, tol) << c.name << " phi " << phi;
        }
      }
    }
  }
}

TEST(QuadElement, HomogeneousDeformationPatch) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> U(-0.5, 0.5);
  for (const TestCell& X : kCells) {
    for (const Case& c : kCases) {
      const GrowthPoint g = LayerGrowth().at(c.theta, 0.0, Layer::gray);
      for (int n = 0; n < 10; ++n) {
        Mat2 F0 = {1.0 + U(rng), U(rng), U(rng), 1.0 + U(rng)};
        if (det(F0) < 0.1) continue;
        const CellVector u = homogeneous(X, F0, U(rng), U(rng));
        const QuadElementResult r = eval(X, u, *c.law, c.theta);
        ASSERT_TRUE(r.valid);
        EXPECT_NEAR(r.min_J, det(F0), 1e-13);
        const double expect = quad_area(*X.shape, X.X) * g.J * c.law->energy(mul(F0, g.inverse));
        EXPECT_NEAR(r.energy, expect, 1e-12 * expect) << c.name;
        // Constant stress: the nodal forces of the cell balance, sum_a r_a = P sum_a grad N_a = 0.
        const double scale = norm(r.residual);
        double fx = 0.0, fy = 0.0;
        for (int a = 0; a < X.shape->nodes; ++a) fx += r.residual[2 * a], fy += r.residual[2 * a + 1];
        EXPECT_NEAR(fx, 0.0, 1e-13 * scale);
        EXPECT_NEAR(fy, 0.0, 1e-13 * scale);
      }
    }
  }
}

TEST(QuadElement, InvertedCellIsInvalid) {
  // Node 2 (top right of kQuadA) pushed through the opposite (bottom) edge 0-1.
  CellVector u{};
  u[4] = 0.5 - kQuadA[4];
  u[5] = -0.5 - kQuadA[5];
  for (const Case& c : kCases) {
    const QuadElementResult r = eval(kCellA, u, *c.law, c.theta);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.energy, std::numeric_limits<double>::infinity());
    EXPECT_LT(r.min_J, 0.0);
    // The same with only the energy requested.
    const QuadElementResult re = eval(kCellA, u, *c.law, c.theta, kEnergy);
    EXPECT_FALSE(re.valid);
    EXPECT_EQ(re.energy, std::numeric_limits<double>::infinity());
  }
  // A uniform compression through zero volume.
  for (const TestCell& X : {kCellA, kCellA2}) {
    const QuadElementResult r2 = eval(X, homogeneous(X, {1.0, 0.0, 0.0, -0.2}), kGray, 1.0);
    EXPECT_FALSE(r2.valid);
    EXPECT_NEAR(r2.min_J, -0.2, 1e-14);
  }
  // A biquadratic cell folded by its centre node alone pushed far outside.
  CellVector u2{};
  u2[16] = 3.0 * cell_size(kCellA2);
  EXPECT_FALSE(eval(kCellA2, u2, kGray, 1.0).valid);
}

TEST(QuadElement, RequestsAreIndependent) {
  for (const TestCell& X : {kCellA, kCellA2})
    for (const Case& c : kCases) {
      for (const CellVector& u : random_fields(X, c.theta, 16)) {
        const QuadElementResult all = eval(X, u, *c.law, c.theta);
        const QuadElementResult rW = eval(X, u, *c.law, c.theta, kEnergy);
        const QuadElementResult rr = eval(X, u, *c.law, c.theta, kResidual);
        const QuadElementResult rK = eval(X, u, *c.law, c.theta, kTangent);
        EXPECT_EQ(all.energy, rW.energy);
        EXPECT_EQ(all.residual, rr.residual);
        EXPECT_EQ(all.tangent, rK.tangent);
        EXPECT_EQ(all.min_J, rW.min_J);
      }
    }
}

// docs/physics.md, Material and growth exact check at the element level: a GM cell (any shape) uniformly grown
// with u = (0, (s - 1) Y), s the root of mu (s^2 - 1) + lambda ln(s/theta) = 0, has P_yy = P_yx = 0,
// so every y-component of its nodal forces vanishes (r_ay = int P_yJ dN_a/dX_J).
TEST(QuadElement, SpecUniformGrowthHasNoVerticalForces) {
  const NeoHookean& law = kGray;
  for (double theta : {1.3, 2.0, 2.5}) {
    double s = 1.0;
    for (int it = 0; it < 50; ++it)
      s -= (law.mu * (s * s - 1.0) + law.lambda * std::log(s / theta)) / (2.0 * law.mu * s + law.lambda / s);
    for (const TestCell& X : kCells) {
      const QuadElementResult r = eval(X, homogeneous(X, {1.0, 0.0, 0.0, s}), law, theta);
      ASSERT_TRUE(r.valid);
      const double scale = norm(r.residual);
      EXPECT_GT(scale, 0.0);  // the x-forces do not vanish: the GM is compressed along x
      for (int a = 0; a < X.shape->nodes; ++a) EXPECT_LE(std::fabs(r.residual[2 * a + 1]), 1e-13 * scale);
    }
  }
}

// A homogeneous deformation has the same stress everywhere: the cell's centre stress is the law's
// at F_e = F0 F_g^-1, on any cell shape; the growth of the cell is J_g.
TEST(QuadElement, CellStressOfAHomogeneousDeformationIsThePointStress) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> U(-0.5, 0.5);
  for (const TestCell& X : kCells) {
    for (const Case& c : kCases) {
      const GrowthPoint g = LayerGrowth().at(c.theta, 0.0, Layer::gray);
      for (int n = 0; n < 10; ++n) {
        const Mat2 F0 = {1.0 + U(rng), U(rng), U(rng), 1.0 + U(rng)};
        if (det(F0) < 0.1) continue;
        const CellVector u = homogeneous(X, F0, U(rng), U(rng));
        const Mat2 H = centre_gradient(*X.shape, X.X, u);
        EXPECT_LT(rel_err(H, {F0[0] - 1.0, F0[1], F0[2], F0[3] - 1.0}), 1e-12);
        const CellStress s = cell_stress(*X.shape, X.X, u, *c.law, CellGrowth{kStudyGrowth, Layer::gray, c.theta});
        const Mat2 F_e = mul(F0, g.inverse);
        const CauchyStress ref = cauchy_stress(*c.law, {F_e[0] - 1.0, F_e[1], F_e[2], F_e[3] - 1.0});
        EXPECT_LT(rel_err(s.cauchy.sigma, ref.sigma), 1e-11) << c.name;
        EXPECT_NEAR(s.cauchy.sigma_zz, ref.sigma_zz, 1e-11 * (norm(ref.sigma) + std::fabs(ref.sigma_zz)));
        EXPECT_NEAR(s.cauchy.J_e, det(F_e), 1e-12 * det(F_e));
        EXPECT_EQ(s.J_g, c.theta);
      }
    }
  }
}

// The bilinear mode u = a xi eta (the element's bending mode) strains the Gauss points but not
// the cell's centre: no stress there.
TEST(QuadElement, BendingModeLeavesTheCentreUnstressed) {
  const TestCell X{&element_shape(1), {0.0, 0.0, 2.0, 0.0, 2.0, 1.0, 0.0, 1.0}};
  const double xi_eta[4] = {1.0, -1.0, 1.0, -1.0};  // at the nodes (-1,-1), (1,-1), (1,1), (-1,1)
  CellVector u{};
  for (int a = 0; a < 4; ++a) u[2 * a] = 0.01 * xi_eta[a];
  for (double h : centre_gradient(*X.shape, X.X, u)) EXPECT_EQ(h, 0.0);
  const CellStress s = cell_stress(*X.shape, X.X, u, kGray, CellGrowth{kStudyGrowth, Layer::gray, 1.0});
  for (double v : s.cauchy.sigma) EXPECT_EQ(v, 0.0);
  EXPECT_GT(eval(X, u, kGray, 1.0, kEnergy).energy, 0.0);  // the Gauss points are strained
}

}  // namespace
}  // namespace gyrify
