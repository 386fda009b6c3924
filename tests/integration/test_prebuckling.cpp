// The exact pre-buckling state (docs/physics.md, Material and growth), on 1 and 2 ranks: with noise off, a
// homogeneous slab grown to theta = 1.2 stays flat, u_x = 0, and each layer thickens uniformly.
// A layer grown by F_g = diag(g, g_y) and held at F_xx = 1 has F = diag(1, s), F_e = diag(1/g, t),
// t = s / g_y, with P_e_yy = 0 (the top is free), which for each law is one equation in t, written
// here from the law's formula and not from its code:
//   neo-Hookean     mu (t^2 - 1) + lambda ln(t / g) = 0
//   Mooney-Rivlin   mu (t^2 - 1) + lambda ln(t / g) + mu2 ((t / g)^2 - 1) = 0   (lambda = lambda(E, nu) - 2 mu2)
// The study's growth (g = theta in the cortex, g_y = 1, the white matter ungrown) leaves the white
// matter undeformed and gives u_y = (s - 1)(Y - (H - T)) in the cortex; with growth across the
// cortex (g_y = 1 + r (g - 1)) and a growing white matter (g = 1 + w (theta - 1)) both layers
// thicken: u_y = (s_w - 1) Y below the interface, (s_w - 1)(H - T) + (s_g - 1)(Y - (H - T)) above.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/assembly/Assembler.hpp"
#include "engine/effects/SceneTerms.hpp"
#include "solvers/GrowthContinuation.hpp"

using namespace gyrify;

namespace {

// A layer's law for the 1-D solution: small-strain moduli and the Mooney-Rivlin part mu2.
struct LayerLaw {
  double mu, lambda_lin, mu2;
};

LayerLaw layer_law(const LayerMaterial& m) {
  const double mu = m.E / (2.0 * (1.0 + m.nu)), lambda = m.E * m.nu / ((1.0 + m.nu) * (1.0 - 2.0 * m.nu));
  const double beta = m.law == "mooney_rivlin" ? m.parameters.at("mooney_rivlin").at("i2_fraction") : 0.0;
  return {mu, lambda, beta * mu};
}

// The thickness stretch s = t g_y of a layer grown by diag(g, g_y): the root t of the law's
// equation (above) by Newton's method (monotone in t).
double thickness_stretch(const LayerLaw& law, double g, double g_y) {
  const double lambda = law.lambda_lin - 2.0 * law.mu2;
  double t = 1.0;
  for (int k = 0; k < 60; ++k) {
    const double f = law.mu * (t * t - 1.0) + lambda * std::log(t / g) + law.mu2 * ((t / g) * (t / g) - 1.0);
    const double df = 2.0 * law.mu * t + lambda / t + 2.0 * law.mu2 * t / (g * g);
    t -= f / df;
  }
  return t * g_y;
}

void expect_exact_uniform_thickening(const std::string& linear_method,
                                     const LayerMaterial& gray = Scene{}.materials.gray, double across_ratio = 0.0,
                                     double white_fraction = 0.0, int order = 1) {
  Scene scene;
  scene.mesh.order = order;
  scene.materials.gray = gray;
  scene.growth.across_ratio = across_ratio;
  scene.growth.white_fraction = white_fraction;
  scene.solver.linear.method = *choice_named<LinearMethod>(linear_method);
  scene.geometry.width = 2.0;
  scene.geometry.height = 2.0;
  scene.geometry.thickness = {0.25, 0.0, 2.0};
  scene.mesh.cells_x = 16;
  scene.mesh.gray_cells = 4;
  scene.effects.noise.enabled = false;
  scene.growth.stop = 1.2;
  scene.growth.step = 0.05;
  scene.solver.newton.abs_tolerance = 1e-13;
  scene.solver.newton.rel_tolerance = 1e-14;
  scene.solver.linear.tolerance = 1e-10;

  const SlabMesh mesh(scene);
  const DofMap dofs(mesh, Tpetra::getDefaultComm());
  Assembler assembler(dofs, scene, scene_terms(dofs, scene));
  StepSolver solver(assembler, scene);
  GrowthContinuation continuation(solver, scene.growth);
  RCP<Vector> u = assembler.create_vector();
  const ContinuationResult result = continuation.run(*u, nullptr, nullptr);
  ASSERT_TRUE(result.converged) << result.status;
  ASSERT_NEAR(result.last_theta, 1.2, 1e-12);

  const double theta = 1.2, g_white = 1.0 + white_fraction * (theta - 1.0);
  const double s = thickness_stretch(layer_law(scene.materials.gray), theta, 1.0 + across_ratio * (theta - 1.0));
  const double s_w = thickness_stretch(layer_law(scene.materials.white), g_white, 1.0 + across_ratio * (g_white - 1.0));
  ASSERT_GT(s, 1.0);
  const double interface_y = scene.geometry.height - scene.geometry.thickness.base;
  const double top_uy = (s - 1.0) * scene.geometry.thickness.base + (s_w - 1.0) * interface_y;

  const Map& map = *dofs.owned_map();
  const auto data = u->getData(0);
  double worst_ux = 0.0, worst_wm = 0.0, worst_gm = 0.0;
  for (LO k = 0; k < LO(map.getNodeNumElements()); ++k) {
    const GO g = map.getGlobalElement(k);
    const auto p = mesh.node_position(g / 2 + mesh.node_columns());
    if (g % 2 == 0) {
      worst_ux = std::max(worst_ux, std::abs(data[k]));
    } else if (p[1] <= interface_y + 1e-12) {
      worst_wm = std::max(worst_wm, std::abs(data[k] - (s_w - 1.0) * p[1]));
    } else {
      worst_gm = std::max(worst_gm, std::abs(data[k] - (s_w - 1.0) * interface_y - (s - 1.0) * (p[1] - interface_y)));
    }
  }
  const Teuchos::Comm<int>& comm = *dofs.comm();
  double w[3] = {worst_ux, worst_wm, worst_gm}, gw[3];
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 3, w, gw);
  EXPECT_LT(gw[0], 1e-8 * top_uy) << "u_x must vanish";
  EXPECT_LT(gw[1], 1e-8 * top_uy) << "white matter thickening by s_w = " << s_w;
  EXPECT_LT(gw[2], 1e-8 * top_uy) << "gray matter thickening by s = " << s;
}

}  // namespace

// Both linear routes: the Krylov + multigrid one and the direct L D L^T one.
TEST(PreBuckling, HomogeneousSlabMatchesTheExactUniformThickeningWithKrylov) {
  expect_exact_uniform_thickening("gmres");
}

TEST(PreBuckling, HomogeneousSlabMatchesTheExactUniformThickeningWithDirect) {
  expect_exact_uniform_thickening("direct");
}

// Another law: Mooney-Rivlin with 80 % of the shear modulus in the second invariant's term.
TEST(PreBuckling, MooneyRivlinCortexMatchesItsExactUniformThickening) {
  LayerMaterial gray = Scene{}.materials.gray;
  gray.law = "mooney_rivlin";
  gray.parameters["mooney_rivlin"]["i2_fraction"] = 0.8;
  expect_exact_uniform_thickening("direct", gray);
}

// Another growth: across the cortex at half the tangential rate, the white matter at 30 % of the gray's.
TEST(PreBuckling, GrowthAcrossTheCortexAndOfTheWhiteMatterMatchExactThickening) {
  expect_exact_uniform_thickening("direct", Scene{}.materials.gray, 0.5, 0.3);
}

// The biquadratic elements hold the same exact states (piecewise linear in y: in their space),
// on both linear routes, another law and another growth.
TEST(PreBuckling, BiquadraticElementsMatchTheExactUniformThickening) {
  expect_exact_uniform_thickening("gmres", Scene{}.materials.gray, 0.0, 0.0, 2);
  expect_exact_uniform_thickening("direct", Scene{}.materials.gray, 0.0, 0.0, 2);
  LayerMaterial gray = Scene{}.materials.gray;
  gray.law = "mooney_rivlin";
  gray.parameters["mooney_rivlin"]["i2_fraction"] = 0.8;
  expect_exact_uniform_thickening("direct", gray, 0.5, 0.3, 2);
}
