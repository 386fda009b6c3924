// Unit tests of the plane-strain neo-Hookean law (engine/material), docs/physics.md, Material and growth
#include <gtest/gtest.h>

#include "tests/unit/ArrayNorms.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/material/CauchyStress.hpp"
#include "engine/material/LayerGrowth.hpp"
#include "engine/material/NeoHookean.hpp"

namespace gyrify {
namespace {

const NeoHookean kGray = NeoHookean::from_E_nu(3.0, 0.35);
const NeoHookean kWhite = NeoHookean::from_E_nu(1.0, 0.35);

Mat2 mul(const Mat2& A, const Mat2& B) {
  return {A[0] * B[0] + A[1] * B[2], A[0] * B[1] + A[1] * B[3], A[2] * B[0] + A[3] * B[2], A[2] * B[1] + A[3] * B[3]};
}

Mat2 rotation(double phi) { return {std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi)}; }

using gyrify_test::norm;
using gyrify_test::rel_err;

// Test deformation gradients, all with det F > 0: near I, moderate, strongly stretched/sheared,
// compressed, and random ones.
std::vector<Mat2> test_gradients() {
  std::vector<Mat2> Fs = {
      {1.0 + 1e-3, 2e-4, -3e-4, 1.0 - 5e-4},  // near I
      {1.2, 0.3, -0.1, 0.9},                  // moderate
      {3.0, 0.8, 0.1, 1.1},                   // strongly stretched
      {0.5, -0.2, 0.4, 2.5},                  // compressed in x, stretched in y
      {0.3, 0.0, 0.0, 0.4},                   // strongly compressed
      {1.0, 2.0, 0.0, 1.0},                   // large simple shear
  };
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> U(-0.6, 0.6);
  while (Fs.size() < 26) {
    Mat2 F = {1.0 + U(rng), U(rng), U(rng), 1.0 + U(rng)};
    if (det(F) > 0.1) Fs.push_back(F);
  }
  return Fs;
}

TEST(NeoHookean, LameParameters) {
  const NeoHookean w = NeoHookean::from_E_nu(1.0, 0.35);
  EXPECT_NEAR(w.mu, 1.0 / 2.7, 1e-15);
  EXPECT_NEAR(w.lambda, 0.35 / (1.35 * 0.3), 1e-15);
  EXPECT_THROW(NeoHookean::from_E_nu(1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(NeoHookean::from_E_nu(0.0, 0.3), std::invalid_argument);
}

TEST(NeoHookean, ZeroAtIdentityExactly) {
  const Mat2 I = {1.0, 0.0, 0.0, 1.0};
  for (const NeoHookean& law : {kGray, kWhite}) {
    EXPECT_EQ(law.energy(I), 0.0);
    const Mat2 P = law.stress(I);
    for (double p : P) EXPECT_EQ(p, 0.0);
  }
  EXPECT_EQ(log_det(I), 0.0);
}

TEST(NeoHookean, StressIsDerivativeOfEnergy) {
  double max_err = 0.0;
  for (const NeoHookean& law : {kGray, kWhite}) {
    for (const Mat2& F : test_gradients()) {
      const double h = 1e-6 * std::max(1.0, norm(F));
      Mat2 fd{};
      for (int c = 0; c < 4; ++c) {
        Mat2 Fp = F, Fm = F;
        Fp[c] += h;
        Fm[c] -= h;
        fd[c] = (law.energy(Fp) - law.energy(Fm)) / (2.0 * h);
      }
      const double e = rel_err(law.stress(F), fd);
      max_err = std::max(max_err, e);
      EXPECT_LT(e, 1e-6) << "F = " << F[0] << " " << F[1] << " " << F[2] << " " << F[3];
    }
  }
  RecordProperty("max_rel_err", std::to_string(max_err));
  std::printf("[ info ] stress vs FD(energy): max rel err %.3e\n", max_err);
}

TEST(NeoHookean, TangentIsDerivativeOfStress) {
  double max_err = 0.0;
  for (const NeoHookean& law : {kGray, kWhite}) {
    for (const Mat2& F : test_gradients()) {
      const double h = 1e-6 * std::max(1.0, norm(F));
      Tangent2 fd{};
      for (int c = 0; c < 4; ++c) {
        Mat2 Fp = F, Fm = F;
        Fp[c] += h;
        Fm[c] -= h;
        const Mat2 Pp = law.stress(Fp), Pm = law.stress(Fm);
        for (int r = 0; r < 4; ++r) fd[r * 4 + c] = (Pp[r] - Pm[r]) / (2.0 * h);
      }
      const Tangent2 A = law.tangent(F);
      const double e = rel_err(A, fd);
      max_err = std::max(max_err, e);
      EXPECT_LT(e, 1e-6) << "F = " << F[0] << " " << F[1] << " " << F[2] << " " << F[3];
      // Major symmetry A_iJkL = A_kLiJ (hyperelastic).
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(A[r * 4 + c], A[c * 4 + r], 1e-13 * norm(A));
    }
  }
  std::printf("[ info ] tangent vs FD(stress): max rel err %.3e\n", max_err);
}

TEST(NeoHookean, TangentAtIdentityIsIsotropicElasticity) {
  // A_iJkL(I) = mu (d_ik d_JL + d_iL d_Jk) + lambda d_iJ d_kL.
  const Tangent2 A = kGray.tangent({1.0, 0.0, 0.0, 1.0});
  auto d = [](int a, int b) { return a == b ? 1.0 : 0.0; };
  for (int i = 0; i < 2; ++i)
    for (int J = 0; J < 2; ++J)
      for (int k = 0; k < 2; ++k)
        for (int L = 0; L < 2; ++L) {
          const double ref = kGray.mu * (d(i, k) * d(J, L) + d(i, L) * d(J, k)) + kGray.lambda * d(i, J) * d(k, L);
          EXPECT_NEAR(A[(2 * i + J) * 4 + 2 * k + L], ref, 1e-15);
        }
}

TEST(NeoHookean, LogDetAccurateNearIdentity) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst_naive = 0.0;
  for (int n = 0; n < 100; ++n) {
    const Mat2 F = {1.0 + 1e-12 * U(rng), 1e-12 * U(rng), 1e-12 * U(rng), 1.0 + 1e-12 * U(rng)};
    // H as stored in F (exact: Sterbenz), series ln(1+x) = x - x^2/2 + x^3/3.
    const double hxx = F[0] - 1.0, hxy = F[1], hyx = F[2], hyy = F[3] - 1.0;
    const double x = hxx + hyy + hxx * hyy - hxy * hyx;
    const double series = x - x * x / 2.0 + x * x * x / 3.0;
    EXPECT_NEAR(log_det(F), series, 1e-15 * std::fabs(series) + 1e-300);
    worst_naive = std::max(worst_naive, std::fabs(std::log(det(F)) - series) / std::fabs(series));
  }
  // The naive ln(det F) loses ~4 digits here; the test above would catch it.
  EXPECT_GT(worst_naive, 1e-8);
  // Away from I it agrees with ln det F.
  const Mat2 F = {2.0, 0.3, -0.4, 0.7};
  EXPECT_NEAR(log_det(F), std::log(det(F)), 1e-15);
}

TEST(NeoHookean, EnergyAccurateForSmallStrain) {
  // psi = 1/2 eps : C : eps + O(eps^3); with H = eps * B the relative error of the
  // quadratic form is O(eps). At eps = 1e-7 the naive formula would have no correct digit.
  const double eps = 1e-7;
  const double Bxx = 0.3, Bxy = 0.7, Byx = -0.2, Byy = -0.5;
  const Mat2 F = {1.0 + eps * Bxx, eps * Bxy, eps * Byx, 1.0 + eps * Byy};
  const double hxx = F[0] - 1.0, hxy = F[1], hyx = F[2], hyy = F[3] - 1.0;
  const double exy = 0.5 * (hxy + hyx);
  const double quad =
      kGray.mu * (hxx * hxx + hyy * hyy + 2.0 * exy * exy) + 0.5 * kGray.lambda * (hxx + hyy) * (hxx + hyy);
  EXPECT_NEAR(kGray.energy(F), quad, 1e-5 * quad);
}

TEST(NeoHookean, FrameIndifference) {
  for (const NeoHookean& law : {kGray, kWhite}) {
    for (const Mat2& F : test_gradients()) {
      for (double phi : {0.3, 1.7, -2.9, 3.14159}) {
        const Mat2 R = rotation(phi);
        const Mat2 RF = mul(R, F);
        const double psi = law.energy(F);
        EXPECT_NEAR(law.energy(RF), psi, 1e-12 * psi + 1e-15);
        // P(RF) = R P(F). R F - I is O(1) even when F is near I, so the rotated stress carries
        // an absolute rounding error ~1e-16 (mu + lambda): allow that floor.
        const Mat2 RP = mul(R, law.stress(F));
        EXPECT_LE(rel_err(law.stress(RF), RP) * norm(RP), 1e-12 * norm(RP) + 1e-15 * (law.mu + law.lambda));
      }
    }
  }
}

TEST(NeoHookean, PlaneStrainUniaxialClosedForm) {
  // F = diag(s, 1): J = s, F^-T = diag(1/s, 1)
  //   psi  = mu/2 (s^2 - 1 - 2 ln s) + lambda/2 (ln s)^2
  //   P_xx = mu (s - 1/s) + lambda ln(s) / s,  P_yy = lambda ln s,  P_xy = P_yx = 0
  //   A_xxxx = mu + (mu + lambda - lambda ln s) / s^2,
  //   A_yyyy = mu + (mu - lambda ln s) + lambda = 2 mu + lambda - lambda ln s,
  //   A_xxyy = A_yyxx = lambda / s
  // Small strain: P_xx ~ (2 mu + lambda) (s - 1) (P-wave modulus), P_yy ~ lambda (s - 1).
  for (const NeoHookean& law : {kGray, kWhite}) {
    const double mu = law.mu, lam = law.lambda;
    for (double s : {0.3, 0.8, 0.999, 1.5, 4.0}) {
      const Mat2 F = {s, 0.0, 0.0, 1.0};
      const double ls = std::log(s);
      EXPECT_NEAR(law.energy(F), 0.5 * mu * (s * s - 1.0 - 2.0 * ls) + 0.5 * lam * ls * ls,
                  1e-13 * law.energy(F) + 1e-15 * mu);  // closed form: s^2 - 1 - 2 ln s cancels
      const Mat2 P = law.stress(F);
      EXPECT_NEAR(P[0], mu * (s - 1.0 / s) + lam * ls / s, 1e-13 * std::fabs(P[0]));
      EXPECT_EQ(P[1], 0.0);
      EXPECT_EQ(P[2], 0.0);
      EXPECT_NEAR(P[3], lam * ls, 1e-13 * std::fabs(P[3]));
      const Tangent2 A = law.tangent(F);
      EXPECT_NEAR(A[0 * 4 + 0], mu + (mu + lam - lam * ls) / (s * s), 1e-13 * A[0]);
      EXPECT_NEAR(A[3 * 4 + 3], 2.0 * mu + lam - lam * ls, 1e-13 * A[15]);
      EXPECT_NEAR(A[0 * 4 + 3], lam / s, 1e-13 * lam / s);
      EXPECT_NEAR(A[3 * 4 + 0], lam / s, 1e-13 * lam / s);
    }
    // Near s = 1 the closed forms above cancel catastrophically (s^2 - 1 - 2 ln s, s - 1/s);
    // compare with their expansions instead: psi = (mu + lambda/2) e^2 + O(e^3).
    for (double e : {1e-7, -1e-9, 1e-12}) {
      const Mat2 F = {1.0 + e, 0.0, 0.0, 1.0};
      const double d = F[0] - 1.0;  // e as stored
      EXPECT_NEAR(law.energy(F), (mu + 0.5 * lam) * d * d, 1e-6 * (mu + 0.5 * lam) * d * d);
      const Mat2 P = law.stress(F);
      EXPECT_NEAR(P[0], (2.0 * mu + lam) * d, 1e-6 * (2.0 * mu + lam) * std::fabs(d));
      EXPECT_NEAR(P[3], lam * d, 1e-6 * lam * std::fabs(d));
    }
  }
}

TEST(NeoHookean, InvertedEnergyIsInfinite) {
  EXPECT_EQ(kGray.energy({1.0, 0.0, 0.0, -0.1}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(kGray.energy({0.0, 0.0, 0.0, 1.0}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(kGray.energy({1.0, 2.0, 1.0, 2.0}), std::numeric_limits<double>::infinity());
}

// docs/physics.md, Material and growth exact check, point level. Before folding u_x = 0 and the GM is uniformly
// grown: F = diag(1, s), F_g = diag(theta, 1), so F_e = diag(1/theta, s), J_e = s / theta,
// F_e^-T = diag(theta, 1/s). Then
//   P_e_yy = mu (s - 1/s) + lambda ln(s/theta) / s, P_e_xy = P_e_yx = 0,
//   P = J_g P_e F_g^-T  =>  P_yy = theta P_e_yy = theta/s [mu (s^2 - 1) + lambda ln(s/theta)],
// so a traction-free top (P_yy = 0, the only nonzero traction component on a y-face since
// P_xy = 0) holds iff mu (s^2 - 1) + lambda ln(s/theta) = 0. Its root lies in (1, theta) for
// theta > 1: s <= 1 would make both terms <= 0 with the log < 0, s >= theta both >= 0.
TEST(NeoHookean, SpecUniformGrowthTractionFree) {
  for (const NeoHookean& law : {kGray, kWhite}) {
    const double mu = law.mu, lam = law.lambda;
    for (double theta : {1.0, 1.01, 1.5, 2.0, 2.5, 4.0}) {
      auto f = [&](double s) { return mu * (s * s - 1.0) + lam * std::log(s / theta); };
      double s = 1.0;
      for (int it = 0; it < 50; ++it) {
        const double ds = -f(s) / (2.0 * mu * s + lam / s);
        s += ds;
        if (std::fabs(ds) < 1e-16 * s) break;
      }
      EXPECT_LE(std::fabs(f(s)), 1e-13 * (mu + lam));
      if (theta > 1.0) {
        EXPECT_GT(s, 1.0);
        EXPECT_LT(s, theta);
      } else {
        EXPECT_EQ(s, 1.0);
      }

      const GrowthPoint g = LayerGrowth().at(theta, 0.0, Layer::gray);
      const Mat2 F = {1.0, 0.0, 0.0, s};
      const Mat2 Fe = mul(F, g.inverse);
      const Mat2 Pe = law.stress(Fe);
      const Mat2 Fgi = g.inverse;  // F_g^-T = F_g^-1 (diagonal)
      Mat2 P = mul(Pe, Fgi);
      for (double& p : P) p *= g.J;
      const double scale = mu + lam;
      EXPECT_LE(std::fabs(P[3]), 1e-12 * scale) << "theta " << theta;
      EXPECT_EQ(P[1], 0.0);
      EXPECT_EQ(P[2], 0.0);
      // Closed form of the remaining component: P_xx = theta P_e_xx / theta = P_e_xx,
      // P_e_xx = mu (1/theta - theta) + lambda ln(s/theta) theta.
      const double Pexx = mu * (1.0 / theta - theta) + lam * std::log(s / theta) * theta;
      EXPECT_NEAR(P[0], Pexx, 1e-12 * scale);
      if (theta > 1.0) {
        EXPECT_LT(P[0], 0.0);  // the constrained GM is in compression along x
      }
    }
  }
}

// ---- the Cauchy stress of the elastic part (engine/material/CauchyStress.hpp) -------------------

Mat2 transpose(const Mat2& A) { return {A[0], A[2], A[1], A[3]}; }

// The closed form of the law's Cauchy stress, written independently of NeoHookean::at:
//   sigma = (mu (F F^T - I) + lambda ln J I) / J,  sigma_zz = lambda ln J / J  (F_zz = 1).
struct ClosedForm {
  Mat2 sigma;
  double zz;
};
ClosedForm closed_form_cauchy(const NeoHookean& law, const Mat2& F) {
  const double J = det(F), lnJ = std::log(J);
  const Mat2 B = mul(F, transpose(F));
  return {{(law.mu * (B[0] - 1.0) + law.lambda * lnJ) / J, law.mu * B[1] / J, law.mu * B[2] / J,
           (law.mu * (B[3] - 1.0) + law.lambda * lnJ) / J},
          law.lambda * lnJ / J};
}

// von Mises from the full 3 x 3 stress, sqrt(3/2 s_ij s_ij), and the pressure -tr(sigma)/3.
double von_mises_3x3(const Mat2& sigma, double zz) {
  const double S[3][3] = {{sigma[0], sigma[1], 0.0}, {sigma[2], sigma[3], 0.0}, {0.0, 0.0, zz}};
  const double p = (S[0][0] + S[1][1] + S[2][2]) / 3.0;
  double ss = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double s = S[i][j] - (i == j ? p : 0.0);
      ss += s * s;
    }
  return std::sqrt(1.5 * ss);
}

TEST(CauchyStress, SymmetricAndEqualToTheClosedForm) {
  double worst = 0.0;
  for (const NeoHookean& law : {kGray, kWhite}) {
    for (const Mat2& F : test_gradients()) {
      const CauchyStress c = cauchy_stress(law, {F[0] - 1.0, F[1], F[2], F[3] - 1.0});
      const ClosedForm ref = closed_form_cauchy(law, F);
      const double scale = norm(ref.sigma) + std::fabs(ref.zz) + 1e-300;
      EXPECT_NEAR(c.sigma[1], c.sigma[2], 1e-14 * scale) << "sigma_xy = sigma_yx";
      worst = std::max(worst, rel_err(c.sigma, ref.sigma));
      EXPECT_LT(rel_err(c.sigma, ref.sigma), 1e-12) << "F = " << F[0] << " " << F[1] << " " << F[2] << " " << F[3];
      EXPECT_NEAR(c.sigma_zz, ref.zz, 1e-12 * scale);
      EXPECT_NEAR(c.J_e, det(F), 1e-14 * det(F));
      EXPECT_NEAR(c.pressure(), -(ref.sigma[0] + ref.sigma[3] + ref.zz) / 3.0, 1e-12 * scale);
      EXPECT_NEAR(c.von_mises(), von_mises_3x3(ref.sigma, ref.zz), 1e-12 * scale);
      // By definition sigma = P F^T / J of the law's P.
      const Mat2 P = law.stress(F);
      Mat2 PFt = mul(P, transpose(F));
      for (double& v : PFt) v /= det(F);
      EXPECT_LT(rel_err(c.sigma, PFt), 1e-12);
    }
  }
  std::printf("[ info ] Cauchy stress vs closed form: max rel err %.3e\n", worst);
}

TEST(CauchyStress, ZeroAtIdentityAndFrameIndifferent) {
  const CauchyStress zero = cauchy_stress(kGray, {0.0, 0.0, 0.0, 0.0});
  for (double v : zero.sigma) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(zero.sigma_zz, 0.0);
  EXPECT_EQ(zero.J_e, 1.0);
  EXPECT_EQ(zero.von_mises(), 0.0);
  // sigma(R F) = R sigma(F) R^T; sigma_zz, pressure, von Mises and J_e do not change.
  for (const Mat2& F : test_gradients()) {
    const CauchyStress c = cauchy_stress(kGray, {F[0] - 1.0, F[1], F[2], F[3] - 1.0});
    const Mat2 R = rotation(0.7), RF = mul(R, F);
    const CauchyStress r = cauchy_stress(kGray, {RF[0] - 1.0, RF[1], RF[2], RF[3] - 1.0});
    const Mat2 RsRt = mul(mul(R, c.sigma), transpose(R));
    const double scale = norm(c.sigma) + std::fabs(c.sigma_zz) + kGray.mu + kGray.lambda;
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(r.sigma[k], RsRt[k], 1e-13 * scale);
    EXPECT_NEAR(r.sigma_zz, c.sigma_zz, 1e-13 * scale);
    EXPECT_NEAR(r.pressure(), c.pressure(), 1e-13 * scale);
    EXPECT_NEAR(r.von_mises(), c.von_mises(), 1e-12 * scale);
  }
}

// Near F_e = I the stress is linear elasticity, sigma = 2 mu eps + lambda tr(eps) I with
// eps = sym H, sigma_zz = lambda tr(eps), to a relative O(|H|). At |H| = 1e-10 a stress formed
// from F F^T - I would keep only about six digits; the one from H keeps them all.
TEST(CauchyStress, AccurateForSmallStrain) {
  const double eps = 1e-10;
  const Mat2 H = {0.3 * eps, 0.7 * eps, -0.2 * eps, -0.5 * eps};
  const double exy = 0.5 * (H[1] + H[2]), tr = H[0] + H[3];
  const double mu = kGray.mu, lam = kGray.lambda;
  const Mat2 linear = {2.0 * mu * H[0] + lam * tr, 2.0 * mu * exy, 2.0 * mu * exy, 2.0 * mu * H[3] + lam * tr};
  const CauchyStress c = cauchy_stress(kGray, H);
  EXPECT_LT(rel_err(c.sigma, linear), 1e-8);
  EXPECT_NEAR(c.sigma_zz, lam * tr, 1e-8 * std::fabs(lam * tr));
}

}  // namespace
}  // namespace gyrify
