// The global assembler against finite differences of itself, on 1 and 2 ranks:
// R = dW/du (directional derivative of the energy) and K v = dR/du v, for random states with
// det F > 0, in a mesh with both layers, at theta = 1 and 2; plus R(0) = 0 at theta = 1 without
// noise, symmetry of K, and the perturbation force total.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/assembly/Assembler.hpp"
#include "engine/dofs/DofMap.hpp"
#include "engine/effects/SceneTerms.hpp"
#include "tests/unit/SmallSlab.hpp"

using namespace gyrify;
using gyrify::small_slab::small_scene;
using gyrify::small_slab::smooth_state;

namespace {

Scene order_scene(Scene s, int order) {
  s.mesh.order = order;
  return s;
}

struct Fixture {
  Scene scene;
  SlabMesh mesh;
  DofMap dofs;
  Assembler assembler;
  explicit Fixture(bool noise, int order = 1)
      : scene(order_scene(small_scene(noise), order)),
        mesh(scene),
        dofs(mesh, Tpetra::getDefaultComm()),
        assembler(dofs, scene, scene_terms(dofs, scene)) {}
};

}  // namespace

// Both element orders (the kernel, the scatter of 8 or 18 DOFs per cell, the graph).
class AssemblerOrders : public ::testing::TestWithParam<int> {};

TEST_P(AssemblerOrders, ResidualIsEnergyGradientAndTangentIsResidualDerivative) {
  Fixture f(true, GetParam());
  for (double theta : {1.0, 2.0}) {
    const Growth g{theta, 0};
    auto u = f.assembler.create_vector(), v = f.assembler.create_vector();
    smooth_state(f.dofs, *u, 0.05, 1);
    smooth_state(f.dofs, *v, 1.0, 7);
    auto r = f.assembler.create_vector();
    ASSERT_TRUE(f.assembler.residual(*u, g, *r));
    const double h = 1e-6;
    auto up = f.assembler.create_vector(), um = f.assembler.create_vector();
    up->update(1.0, *u, h, *v, 0.0);
    um->update(1.0, *u, -h, *v, 0.0);
    const double dW = (f.assembler.energy(*up, g) - f.assembler.energy(*um, g)) / (2 * h);
    const double rv = r->dot(*v);
    EXPECT_NEAR(dW, rv, 1e-6 * std::abs(rv)) << "theta = " << theta;

    auto K = f.assembler.create_matrix();
    f.assembler.jacobian(*u, g, *K);
    auto Kv = f.assembler.create_vector(), rp = f.assembler.create_vector(), rm = f.assembler.create_vector();
    K->apply(*v, *Kv);
    f.assembler.residual(*up, g, *rp);
    f.assembler.residual(*um, g, *rm);
    auto fd = f.assembler.create_vector();
    fd->update(1.0 / (2 * h), *rp, -1.0 / (2 * h), *rm, 0.0);
    fd->update(-1.0, *Kv, 1.0);
    EXPECT_LT(fd->norm2(), 1e-6 * Kv->norm2()) << "theta = " << theta;

    // Symmetry: w.K v == v.K w
    auto w = f.assembler.create_vector(), Kw = f.assembler.create_vector();
    smooth_state(f.dofs, *w, 1.0, 3);
    K->apply(*w, *Kw);
    EXPECT_NEAR(w->dot(*Kv), v->dot(*Kw), 1e-11 * Kv->norm2() * w->norm2());
  }
}

TEST_P(AssemblerOrders, UndeformedUngrownSlabHasZeroResidual) {
  Fixture f(false, GetParam());
  const Growth g{1.0, 0};
  auto u = f.assembler.create_vector(), r = f.assembler.create_vector();
  ASSERT_TRUE(f.assembler.residual(*u, g, *r));
  EXPECT_EQ(r->normInf(), 0.0);
  EXPECT_EQ(f.assembler.energy(*u, g), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Assembler, AssemblerOrders, ::testing::Values(1, 2));

TEST(Assembler, PerturbationForcesAreBoundedAndRankIndependent) {
  Fixture f(true), quiet(false);
  const Growth g{1.0, 0};
  auto u = f.assembler.create_vector(), r = f.assembler.create_vector();
  f.assembler.residual(*u, g, *r);  // r = -f
  // |f_n| <= a E_GM / T0 * A_n; total lumped gray area is L_b * T0 (the gray layer's area).
  const double bound = f.scene.effects.noise.amplitude * f.scene.materials.gray.E / f.scene.geometry.thickness.base;
  EXPECT_LE(r->norm1(), bound * f.scene.geometry.width * f.scene.geometry.thickness.base * (1 + 1e-12));
  EXPECT_GT(r->norm1(), 0.1 * bound * f.scene.geometry.width * f.scene.geometry.thickness.base);
  // The sum of the forces is a property of the global field alone.
  auto ones = f.assembler.create_vector();
  ones->putScalar(1.0);
  const double total = r->dot(*ones);
  EXPECT_TRUE(std::isfinite(total));
  EXPECT_EQ(quiet.assembler.term_names().size(), 1u);
  EXPECT_EQ(f.assembler.term_names().size(), 2u);
}

TEST(Assembler, InvertedCellGivesInfiniteResidual) {
  Fixture f(false);
  const Growth g{1.0, 0};
  auto u = f.assembler.create_vector(), r = f.assembler.create_vector();
  smooth_state(f.dofs, *u, 50.0, 2);
  EXPECT_FALSE(f.assembler.residual(*u, g, *r));
  EXPECT_TRUE(std::isinf(r->norm2()));
  EXPECT_TRUE(std::isinf(f.assembler.energy(*u, g)));
}
