// The exact pre-buckling state (docs/physics.md, Material and growth), on 1 and 2 ranks: with noise off, a
// homogeneous slab grown to theta = 1.2 stays flat, u_x = 0, the white matter is undeformed and
// the gray matter thickens by the stretch s solving mu (s^2 - 1) + lambda ln(s / theta) = 0
// (P_yy = 0 for F = diag(1, s), F_e = diag(1/theta, s)): u_y = (s - 1)(Y - (H - T)) in the cortex.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/assembly/Assembler.hpp"
#include "engine/effects/SceneTerms.hpp"
#include "engine/material/NeoHookean.hpp"
#include "solvers/GrowthContinuation.hpp"

using namespace gyrify;

namespace {

// Root of mu (s^2 - 1) + lambda ln(s / theta) = 0 by Newton's method (monotone in s).
double thickness_stretch(double mu, double lambda, double theta) {
  double s = 1.0;
  for (int k = 0; k < 60; ++k) {
    const double g = mu * (s * s - 1.0) + lambda * std::log(s / theta);
    const double dg = 2.0 * mu * s + lambda / s;
    s -= g / dg;
  }
  return s;
}

void expect_exact_uniform_thickening(const std::string& linear_method) {
  Scene scene;
  scene.solver.linear.method = linear_method;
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

  const NeoHookean gray = NeoHookean::from_E_nu(scene.materials.gray.E, scene.materials.gray.nu);
  const double s = thickness_stretch(gray.mu, gray.lambda, 1.2);
  ASSERT_GT(s, 1.0);
  ASSERT_LT(s, 1.2);
  const double interface_y = scene.geometry.height - scene.geometry.thickness.base;
  const double top_uy = (s - 1.0) * scene.geometry.thickness.base;

  const Map& map = *dofs.owned_map();
  const auto data = u->getData(0);
  double worst_ux = 0.0, worst_wm = 0.0, worst_gm = 0.0;
  for (LO k = 0; k < LO(map.getNodeNumElements()); ++k) {
    const GO g = map.getGlobalElement(k);
    const auto p = mesh.node_position(g / 2 + mesh.nx());
    if (g % 2 == 0) {
      worst_ux = std::max(worst_ux, std::abs(data[k]));
    } else if (p[1] <= interface_y + 1e-12) {
      worst_wm = std::max(worst_wm, std::abs(data[k]));
    } else {
      worst_gm = std::max(worst_gm, std::abs(data[k] - (s - 1.0) * (p[1] - interface_y)));
    }
  }
  const Teuchos::Comm<int>& comm = *dofs.comm();
  double w[3] = {worst_ux, worst_wm, worst_gm}, gw[3];
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 3, w, gw);
  EXPECT_LT(gw[0], 1e-8 * top_uy) << "u_x must vanish";
  EXPECT_LT(gw[1], 1e-8 * top_uy) << "the white matter must stay undeformed";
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
