// Unit tests of the material-law interface (engine/material/MaterialLaw.hpp) on every registered
// law: the stress is the derivative of the energy and the tangent that of the stress (central
// differences), the tangent has major symmetry, the law linearised at F = I is isotropic
// elasticity with its small-strain moduli, it is frame indifferent; the Mooney-Rivlin law agrees
// with its 3-D invariant form (energy, and P_zz by a difference in F_zz), reduces to the
// neo-Hookean law bit for bit at i2_fraction = 0; the registry refuses unknown laws with the list
// of laws and takes a new one. docs/physics.md, Material laws.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/material/LayerGrowth.hpp"
#include "engine/material/MaterialLaws.hpp"
#include "engine/material/MooneyRivlin.hpp"
#include "engine/material/NeoHookean.hpp"

namespace gyrify {
namespace {

struct LawCase {
  std::string name;
  std::shared_ptr<MaterialLaw> law;
};

std::vector<LawCase> law_cases() {
  return {{"neo_hookean E=3 nu=0.35", make_material_law("neo_hookean", 3.0, 0.35)},
          {"mooney_rivlin beta=0.5", make_material_law("mooney_rivlin", 3.0, 0.35, {{"i2_fraction", 0.5}})},
          {"mooney_rivlin beta=1 nu=0.45", make_material_law("mooney_rivlin", 1.0, 0.45, {{"i2_fraction", 1.0}})}};
}

std::vector<Mat2> gradients() {
  std::vector<Mat2> Fs = {{1.0 + 1e-3, 2e-4, -3e-4, 1.0 - 5e-4},
                          {1.2, 0.3, -0.1, 0.9},
                          {3.0, 0.8, 0.1, 1.1},
                          {0.5, -0.2, 0.4, 2.5},
                          {0.3, 0.0, 0.0, 0.4},
                          {1.0, 2.0, 0.0, 1.0}};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-0.6, 0.6);
  while (Fs.size() < 20) {
    const Mat2 F = {1.0 + U(rng), U(rng), U(rng), 1.0 + U(rng)};
    if (det(F) > 0.1) Fs.push_back(F);
  }
  return Fs;
}

double max_abs(const Mat2& A) {
  return std::max(std::max(std::fabs(A[0]), std::fabs(A[1])), std::max(std::fabs(A[2]), std::fabs(A[3])));
}

TEST(MaterialLaws, StressIsTheDerivativeOfTheEnergy) {
  for (const LawCase& c : law_cases())
    for (const Mat2& F : gradients()) {
      const Mat2 P = c.law->stress(F);
      for (int m = 0; m < 4; ++m) {
        const double h = 1e-6;
        Mat2 Fp = F, Fm = F;
        Fp[m] += h;
        Fm[m] -= h;
        const double fd = (c.law->energy(Fp) - c.law->energy(Fm)) / (2 * h);
        EXPECT_NEAR(P[m], fd, 1e-7 * (1.0 + max_abs(P))) << c.name << " component " << m;
      }
    }
}

TEST(MaterialLaws, TangentIsTheDerivativeOfTheStressAndSymmetric) {
  for (const LawCase& c : law_cases())
    for (const Mat2& F : gradients()) {
      const Tangent2 A = c.law->tangent(F);
      double scale = 0.0;
      for (double a : A) scale = std::max(scale, std::fabs(a));
      for (int n = 0; n < 4; ++n) {
        const double h = 1e-6;
        Mat2 Fp = F, Fm = F;
        Fp[n] += h;
        Fm[n] -= h;
        const Mat2 Pp = c.law->stress(Fp), Pm = c.law->stress(Fm);
        for (int m = 0; m < 4; ++m) {
          EXPECT_NEAR(A[m * 4 + n], (Pp[m] - Pm[m]) / (2 * h), 1e-7 * scale) << c.name;
          EXPECT_NEAR(A[m * 4 + n], A[n * 4 + m], 1e-13 * scale) << c.name << " major symmetry";
        }
      }
    }
}

// At F = I: A_iJkL = mu (d_ik d_JL + d_iL d_Jk) + lambda d_iJ d_kL, zero stress and energy.
TEST(MaterialLaws, LinearisedAtIdentityIsIsotropicElasticity) {
  for (const LawCase& c : law_cases()) {
    const LawPoint p = c.law->at({0, 0, 0, 0}, MaterialLaw::kEnergy | MaterialLaw::kStress | MaterialLaw::kTangent);
    EXPECT_EQ(p.energy, 0.0);
    for (double s : p.stress) EXPECT_EQ(s, 0.0);
    const double mu = c.law->shear_modulus(), lam = c.law->lame_lambda();
    for (int i = 0; i < 2; ++i)
      for (int J = 0; J < 2; ++J)
        for (int k = 0; k < 2; ++k)
          for (int L = 0; L < 2; ++L) {
            const double expect = mu * ((i == k && J == L) + (i == L && J == k)) + lam * (i == J && k == L);
            EXPECT_NEAR(p.tangent[(2 * i + J) * 4 + 2 * k + L], expect, 1e-14 * (mu + lam)) << c.name;
          }
  }
  // The small-strain moduli are those of E and nu: mu = E / (2 (1 + nu)), lambda = E nu / ((1 + nu)(1 - 2 nu)).
  const auto mr = make_material_law("mooney_rivlin", 3.0, 0.35, {{"i2_fraction", 0.5}});
  EXPECT_NEAR(mr->shear_modulus(), 3.0 / 2.7, 1e-15);
  EXPECT_NEAR(mr->lame_lambda(), 3.0 * 0.35 / (1.35 * 0.3), 1e-14);
}

TEST(MaterialLaws, FrameIndifference) {
  for (const LawCase& c : law_cases())
    for (const Mat2& F : gradients()) {
      const double phi = 0.7;
      const Mat2 Q = {std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi)};
      const Mat2 QF = {Q[0] * F[0] + Q[1] * F[2], Q[0] * F[1] + Q[1] * F[3], Q[2] * F[0] + Q[3] * F[2],
                       Q[2] * F[1] + Q[3] * F[3]};
      const double W = c.law->energy(F);
      EXPECT_NEAR(c.law->energy(QF), W, 1e-12 * (1.0 + W)) << c.name;
    }
}

// psi of the Mooney-Rivlin law in 3-D from its invariants, F = [[F2, 0], [0, F_zz]]:
// mu1/2 (I1 - 3 - 2 ln J) + mu2/2 (I2 - 3 - 4 ln J) + lambda/2 (ln J)^2.
double mooney_rivlin_3d(double mu1, double mu2, double lambda, const Mat2& F, double Fzz) {
  const double c11 = F[0] * F[0] + F[2] * F[2], c22 = F[1] * F[1] + F[3] * F[3], c12 = F[0] * F[1] + F[2] * F[3];
  const double I1 = c11 + c22 + Fzz * Fzz;
  const double trC2 = c11 * c11 + c22 * c22 + 2 * c12 * c12 + Fzz * Fzz * Fzz * Fzz;
  const double I2 = 0.5 * (I1 * I1 - trC2);
  const double lnJ = std::log(det(F) * Fzz);
  return 0.5 * mu1 * (I1 - 3 - 2 * lnJ) + 0.5 * mu2 * (I2 - 3 - 4 * lnJ) + 0.5 * lambda * lnJ * lnJ;
}

TEST(MooneyRivlin, AgreesWithItsThreeDimensionalInvariantForm) {
  const double E = 3.0, nu = 0.35, beta = 0.6;
  const MooneyRivlin law(E, nu, beta);
  const double mu = E / (2 * (1 + nu)), mu2 = beta * mu, mu1 = mu - mu2;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)) - 2 * mu2;
  for (const Mat2& F : gradients()) {
    const double W3 = mooney_rivlin_3d(mu1, mu2, lambda, F, 1.0);
    EXPECT_NEAR(law.energy(F), W3, 1e-12 * (1 + std::fabs(W3)));
    const double h = 1e-6;
    const double Pzz =
        (mooney_rivlin_3d(mu1, mu2, lambda, F, 1 + h) - mooney_rivlin_3d(mu1, mu2, lambda, F, 1 - h)) / (2 * h);
    const LawPoint p = law.at({F[0] - 1, F[1], F[2], F[3] - 1}, MaterialLaw::kOutOfPlaneStress);
    EXPECT_NEAR(p.stress_zz, Pzz, 1e-7 * (1 + std::fabs(Pzz)));
  }
}

TEST(MooneyRivlin, ZeroSecondInvariantIsTheNeoHookeanLawExactly) {
  const auto mr = make_material_law("mooney_rivlin", 3.0, 0.35, {{"i2_fraction", 0.0}});
  const auto nh = make_material_law("neo_hookean", 3.0, 0.35);
  const unsigned all =
      MaterialLaw::kEnergy | MaterialLaw::kStress | MaterialLaw::kTangent | MaterialLaw::kOutOfPlaneStress;
  for (const Mat2& F : gradients()) {
    const Mat2 H = {F[0] - 1, F[1], F[2], F[3] - 1};
    const LawPoint a = mr->at(H, all), b = nh->at(H, all);
    EXPECT_EQ(a.energy, b.energy);
    EXPECT_EQ(a.stress, b.stress);
    EXPECT_EQ(a.tangent, b.tangent);
    EXPECT_EQ(a.stress_zz, b.stress_zz);
  }
}

TEST(MaterialLaws, RegistryRefusesUnknownLawsAndTakesNewOnes) {
  try {
    make_material_law("ogden_typo", 1.0, 0.3);
    FAIL() << "an unknown law was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("neo_hookean, mooney_rivlin"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_material_law("mooney_rivlin", 1.0, 0.2, {{"i2_fraction", 0.5}}), std::invalid_argument);
  EXPECT_THROW(register_material_law({"neo_hookean", {}, nullptr, nullptr}), std::invalid_argument);
}

// The growth law (engine/material/LayerGrowth.hpp): the study's F_g = diag(theta, 1) in the cortex
// and I below it, bit for bit, by default; the extensions follow their formulas.
TEST(LayerGrowth, DefaultIsTheStudysTangentialGrowthExactly) {
  const LayerGrowth study;
  for (double theta : {1.0, 1.01, 1.37, 2.0, 2.5}) {
    const GrowthPoint g = study.at(theta, 3.7, Layer::gray);
    EXPECT_EQ(g.J, theta);
    EXPECT_EQ(g.inverse[0], 1.0 / theta);
    EXPECT_EQ(g.inverse[3], 1.0);
    EXPECT_EQ(g.inverse[1], 0.0);
    EXPECT_EQ(g.inverse[2], 0.0);
    EXPECT_EQ(g.inverse_minus_identity[3], 0.0);
    EXPECT_NEAR(g.inverse_minus_identity[0], 1.0 / theta - 1.0, 1e-16);
    const GrowthPoint w = study.at(theta, 3.7, Layer::white);
    EXPECT_EQ(w.J, 1.0);
    for (double d : w.inverse_minus_identity) EXPECT_EQ(d, 0.0);
  }
  EXPECT_TRUE(study.uniform_along_slab());
}

TEST(LayerGrowth, FieldAcrossRatioAndWhiteFractionFollowTheirFormulas) {
  const double B = 0.3, L = 5.0, r = 0.5, w = 0.2, theta = 1.8;
  const LayerGrowth law({r, B, L, w});
  EXPECT_FALSE(law.uniform_along_slab());
  for (double x : {0.0, 1.25, 2.0, 3.75}) {
    const double tx = 1.0 + (theta - 1.0) * (1.0 + B * std::sin(2.0 * M_PI * x / L));
    const GrowthPoint g = law.at(theta, x, Layer::gray);
    EXPECT_NEAR(1.0 / g.inverse[0], tx, 1e-14);
    EXPECT_NEAR(1.0 / g.inverse[3], 1.0 + r * (tx - 1.0), 1e-14);
    EXPECT_NEAR(g.J, tx * (1.0 + r * (tx - 1.0)), 1e-14);
    for (int m : {0, 3}) EXPECT_NEAR(g.inverse_minus_identity[m], g.inverse[m] - 1.0, 1e-15);
    const double tw = 1.0 + w * (tx - 1.0);
    const GrowthPoint gw = law.at(theta, x, Layer::white);
    EXPECT_NEAR(gw.J, tw * (1.0 + r * (tw - 1.0)), 1e-14);
  }
}

}  // namespace
}  // namespace gyrify
