// The stress fields of a run (docs/observables.md, Stress fields) against the exact homogeneous
// pre-buckled state, as `gyrify run` writes them on 1 and 2 ranks. With noise off a homogeneous
// slab stays flat: u_x = 0, the white matter undeformed and unstressed, and the gray matter
// F = diag(1, s), F_g = diag(theta, 1), F_e = diag(1/theta, s), J_e = s / theta, with s the root of
// mu (s^2 - 1) + lambda ln(s / theta) = 0 (a traction-free top; tests/integration/test_prebuckling.cpp).
// The law's Cauchy stress sigma = (mu (F_e F_e^T - I) + lambda ln J_e I) / J_e then gives
//   sigma_xx = (mu (1/theta^2 - 1) + lambda ln J_e) / J_e,   sigma_yy = (mu (s^2 - 1) + lambda ln J_e) / J_e = 0,
//   sigma_xy = 0,   sigma_zz = lambda ln J_e / J_e,
// in every gray cell, at every stored growth. Asserted to 1e-8 of |sigma_xx|, and 1 and 2 ranks
// to agree. On an uneven, perturbed slab run on 2 ranks, where every cell's stress differs, each
// written cell holds the stress of that cell: recomputed from the written displacement by the
// element kernel, it is the same to the last bits (the gather keeps the global cell order).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/assembly/QuadElement.hpp"
#include "engine/io/ResultFile.hpp"
#include "engine/material/LayerGrowth.hpp"
#include "engine/material/NeoHookean.hpp"
#include "engine/mesh/SlabMesh.hpp"
#include "engine/scene/SceneLoader.hpp"
#include "tests/integration/GyrifyProcess.hpp"

using namespace gyrify;
using namespace gyrify_test;

namespace {

const LayerGrowth kStudyGrowth;  // F_g = diag(theta, 1) in the gray matter

const char* kScene = R"(geometry: {width: 2.0, height: 2.0, thickness: {base: 0.25, amplitude: 0.0}}
mesh: {cells_x: 16, gray_cells: 4}
materials: {gray: {E: 3.0, nu: 0.35}, white: {E: 1.0, nu: 0.35}}
effects: {noise: {enabled: false}}
growth: {start: 1.0, stop: 1.2, step: 0.05}
output: {fields_every: 1}
observables: {compute: [curvature]}
solver: {newton: {abs_tolerance: 1e-13, rel_tolerance: 1e-14}, linear: {tolerance: 1e-10}}
)";

// Root of mu (s^2 - 1) + lambda ln(s / theta) = 0 by Newton's method (monotone in s).
double thickness_stretch(double mu, double lambda, double theta) {
  double s = 1.0;
  for (int k = 0; k < 60; ++k) s -= (mu * (s * s - 1.0) + lambda * std::log(s / theta)) / (2.0 * mu * s + lambda / s);
  return s;
}

// The exact stress state of a cell: sigma_xx, sigma_yy, sigma_xy, sigma_zz, p, sigma_vM, J_e, J_g.
std::vector<double> exact_state(bool gray, double theta) {
  if (!gray) return {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0};
  const NeoHookean law = NeoHookean::from_E_nu(3.0, 0.35);
  const double s = thickness_stretch(law.mu, law.lambda, theta);
  const double J = s / theta, lnJ = std::log(J);
  const double xx = (law.mu * (1.0 / (theta * theta) - 1.0) + law.lambda * lnJ) / J;
  const double zz = law.lambda * lnJ / J;
  const double von_mises = std::sqrt(0.5 * (xx * xx + zz * zz + (zz - xx) * (zz - xx)));
  return {xx, 0.0, 0.0, zz, -(xx + zz) / 3.0, von_mises, J, theta};
}

// The same eight values as written for cell c.
std::vector<double> written_state(const StressFields& f, std::size_t c) {
  const double* sigma = &f.cauchy_stress[4 * c];
  return {sigma[0], sigma[1], sigma[2], sigma[3], f.pressure[c], f.von_mises[c], f.elastic_J[c], f.growth[c]};
}

// Runs the scene on `ranks` ranks; the largest deviation from the exact state over every cell and
// stored field, relative to |sigma_xx| of the gray matter at that growth (absolute at theta = 1).
double worst_deviation(const std::string& output, int ranks) {
  const ProcessResult r =
      run("run " + write_scene("stress.yaml", kScene).string() + " -o " + output + " --quiet", ranks);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const ResultReader result((work_dir() / output).string());
  const std::vector<double> thetas = result.field_thetas();
  EXPECT_EQ(thetas.size(), 5u);
  const std::vector<std::int32_t> region = result.mesh().region;
  double worst = 0.0;
  for (std::size_t k = 0; k < thetas.size(); ++k) {
    const StressFields f = result.stress(k);
    EXPECT_EQ(f.pressure.size(), region.size());
    const double scale = std::max(std::fabs(exact_state(true, thetas[k])[0]), 1.0);
    for (std::size_t c = 0; c < region.size(); ++c) {
      const std::vector<double> want = exact_state(region[c] == 1, thetas[k]), got = written_state(f, c);
      for (std::size_t i = 0; i < want.size(); ++i) worst = std::max(worst, std::fabs(got[i] - want[i]) / scale);
    }
  }
  return worst;
}

TEST(StressFields, MatchTheExactPreBuckledStressOnOneAndTwoRanks) {
  const double one = worst_deviation("stress_np1.h5", 1), two = worst_deviation("stress_np2.h5", 2);
  std::printf("[ info ] largest deviation from the exact stress state: %.3e (1 rank), %.3e (2 ranks)\n", one, two);
  EXPECT_LT(one, 1e-8);
  EXPECT_LT(two, 1e-8);
  // The gray matter is compressed along the slab and in the plane's normal; sigma_xx at 1.2:
  const std::vector<double> at = exact_state(true, 1.2);
  EXPECT_LT(at[0], 0.0);
  EXPECT_LT(at[3], 0.0);
  EXPECT_GT(at[4], 0.0);

  // 1 and 2 ranks write the same fields in the same cell order.
  const ResultReader a((work_dir() / "stress_np1.h5").string()), b((work_dir() / "stress_np2.h5").string());
  EXPECT_EQ(b.string_attribute("ranks"), "2");
  double diff = 0.0;
  for (std::size_t k = 0; k < a.field_thetas().size(); ++k) {
    const StressFields fa = a.stress(k), fb = b.stress(k);
    for (std::size_t c = 0; c < fa.pressure.size(); ++c) {
      const std::vector<double> va = written_state(fa, c), vb = written_state(fb, c);
      for (std::size_t i = 0; i < va.size(); ++i) diff = std::max(diff, std::fabs(va[i] - vb[i]));
    }
  }
  std::printf("[ info ] 1 against 2 ranks: largest difference %.3e\n", diff);
  EXPECT_LT(diff, 1e-10);
}

const char* kUnevenScene = R"(geometry: {width: 4.0, height: 4.0, thickness: {base: 0.3, amplitude: 0.1, period: 4.0}}
mesh: {cells_x: 32, gray_cells: 3}
growth: {start: 1.0, stop: 1.3, step: 0.02}
effects: {noise: {enabled: true, amplitude: 0.07, seed: 3}}
output: {fields_every: 5}
observables: {compute: [curvature]}
)";

TEST(StressFields, EachCellHoldsItsOwnStressOnTwoRanks) {
  const ProcessResult r = run("run " + write_scene("uneven.yaml", kUnevenScene).string() + " -o uneven.h5 --quiet", 2);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const ResultReader result((work_dir() / "uneven.h5").string());
  const Scene scene = parse_scene(result.scene(), "uneven.h5");
  const SlabMesh mesh(scene);
  const NeoHookean gray = NeoHookean::from_E_nu(scene.materials.gray.E, scene.materials.gray.nu);
  const NeoHookean white = NeoHookean::from_E_nu(scene.materials.white.E, scene.materials.white.nu);
  const std::vector<double> thetas = result.field_thetas();
  ASSERT_GE(thetas.size(), 3u);
  double worst = 0.0, spread = 0.0;
  for (std::size_t k = 0; k < thetas.size(); ++k) {
    const std::vector<double> u = result.displacement(k);
    const StressFields f = result.stress(k);
    for (std::int64_t c = 0; c < mesh.num_cells(); ++c) {
      const bool is_gray = mesh.cell_region(c) == Region::Gray;
      CellVector ue{};
      const auto nodes = mesh.cell_nodes(c);
      for (int a = 0; a < nodes.count; ++a)
        for (int i = 0; i < 2; ++i) ue[2 * a + i] = u[2 * std::size_t(nodes[a]) + i];
      const CellStress s = cell_stress(mesh.shape(), mesh.cell_coords(c), ue, is_gray ? gray : white,
                                       CellGrowth{kStudyGrowth, is_gray ? Layer::gray : Layer::white, thetas[k]});
      const CauchyStress& sigma = s.cauchy;
      const std::vector<double> want = {sigma.sigma[0],   sigma.sigma[3],    sigma.sigma[1], sigma.sigma_zz,
                                        sigma.pressure(), sigma.von_mises(), sigma.J_e,      s.J_g};
      const std::vector<double> got = written_state(f, std::size_t(c));
      for (std::size_t i = 0; i < want.size(); ++i) worst = std::max(worst, std::fabs(got[i] - want[i]));
      spread = std::max(spread, std::fabs(f.von_mises[std::size_t(c)] - f.von_mises[0]));
    }
  }
  std::printf("[ info ] 2 ranks: written against recomputed cell stress, largest difference %.3e\n", worst);
  EXPECT_GT(spread, 1e-3) << "the cells' stresses differ";
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
