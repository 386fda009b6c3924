// Self-contact barrier: the point-segment squared distance and the barrier against finite
// differences; the contact term's residual and Jacobian against finite differences of its energy
// and residual on a surface whose nodes crowd together (1 and 2 ranks); inadmissible states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/assembly/Assembler.hpp"
#include "engine/contact/SurfaceBarrier.hpp"
#include "engine/contact/SurfaceContactTerm.hpp"
#include "engine/effects/SceneTerms.hpp"

using namespace gyrify;

TEST(SurfaceBarrier, SquaredDistanceDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int interior = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Coords6 q;
    for (double& v : q) v = U(rng);
    const SquaredDistance d = point_segment_squared_distance(q, true);
    interior += d.interior;
    const double h = 1e-6;
    for (int i = 0; i < 6; ++i) {
      Coords6 qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const SquaredDistance dp = point_segment_squared_distance(qp, true);
      const SquaredDistance dm = point_segment_squared_distance(qm, true);
      if (dp.interior != d.interior || dm.interior != d.interior) continue;  // branch switch
      EXPECT_NEAR((dp.s - dm.s) / (2 * h), d.grad[i], 1e-7);
      for (int j = 0; j < 6; ++j) EXPECT_NEAR((dp.grad[j] - dm.grad[j]) / (2 * h), d.hess[i * 6 + j], 1e-6);
    }
  }
  EXPECT_GT(interior, 5);
  // Exact values: p = (0.5, 2) above the segment (0,0)-(1,0): s = 4, on its left (outer) side.
  const Coords6 above{0.5, 2.0, 0.0, 0.0, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(point_segment_squared_distance(above, false).s, 4.0);
  EXPECT_GT(side_of_segment(above), 0.0);
  EXPECT_DOUBLE_EQ(point_segment_squared_distance({3.0, 4.0, -1.0, 0.0, 0.0, 0.0}, false).s, 25.0);  // end point b
  EXPECT_DOUBLE_EQ(point_segment_squared_distance({3.0, 4.0, -1.0, 1.0, 0.0, 0.0}, false).s, 24.5);  // interior
}

TEST(SurfaceBarrier, BarrierIsC2AtTheActivationDistanceAndDiverges) {
  Barrier b{1.0, 0.04};
  const double h = 1e-7;
  for (double s : {0.001, 0.01, 0.02, 0.039}) {
    EXPECT_NEAR((b.value(s + h) - b.value(s - h)) / (2 * h), b.first(s), 1e-6 * std::max(1.0, std::abs(b.first(s))));
    EXPECT_NEAR((b.first(s + h) - b.first(s - h)) / (2 * h), b.second(s), 1e-5 * std::max(1.0, std::abs(b.second(s))));
  }
  EXPECT_EQ(b.value(0.04), 0.0);
  EXPECT_NEAR(b.first(0.04 - 1e-9), 0.0, 1e-12);
  EXPECT_NEAR(b.second(0.04 - 1e-9), 0.0, 1e-6);
  EXPECT_GT(b.value(1e-12), 1e-3);
  EXPECT_LT(b.first(1e-12), -1e3);
}

namespace {

Scene contact_scene(int order = 1) {
  Scene s;
  s.mesh.order = order;
  s.geometry.width = 2.0;
  s.geometry.height = 1.0;
  s.geometry.thickness = {0.2, 0.0, 2.0};
  s.mesh.cells_x = 16;
  s.effects.noise.enabled = false;
  s.effects.contact.enabled = true;
  s.effects.contact.distance = 0.9;
  return s;
}

// Top-surface nodes crowd together where u_x compresses the surface (to 1 - compression of its
// length at the most: at 0.8 each comes within the activation distance of segments a few nodes
// along, beyond the neighbours that form no pair); a small vertical wave makes the pairs generic.
void crowded_surface(const SlabMesh& mesh, Vector& u, double compression = 0.8) {
  const Map& map = *u.getMap();
  const int columns = mesh.node_columns();  // the surface's nodes, dx apart
  const double dx = mesh.width() / columns;
  for (LO k = 0; k < LO(map.getNodeNumElements()); ++k) {
    const GO g = map.getGlobalElement(k);
    const std::int64_t node = g / 2 + columns;
    if (mesh.node_row(node) != mesh.top_row()) continue;
    const double x = mesh.node_position(node)[0], phase = 2.0 * M_PI * x / mesh.width();
    // u_x' = -compression cos(2 phase): the spacing shrinks to 1 - compression where cos = 1.
    u.replaceLocalValue(k, g % 2 == 0 ? -compression * mesh.width() / (4.0 * M_PI) * std::sin(2.0 * phase)
                                      : 0.05 * dx * std::cos(3.0 * phase));
  }
}

}  // namespace

// Both element orders: the surface is the polyline through every top node.
class SurfaceContactOrders : public ::testing::TestWithParam<int> {};

TEST_P(SurfaceContactOrders, ResidualAndJacobianAreConsistentWithTheEnergy) {
  const Scene scene = contact_scene(GetParam());
  const SlabMesh mesh(scene);
  const DofMap dofs(mesh, Tpetra::getDefaultComm());
  Assembler assembler(dofs, scene, scene_terms(dofs, scene));
  const Growth g{1.0, 0};
  auto u = assembler.create_vector();
  crowded_surface(mesh, *u);
  assembler.update_couplings(*u);
  auto r = assembler.create_vector();
  ASSERT_TRUE(assembler.residual(*u, g, *r));
  const auto* contact = dynamic_cast<const SurfaceContactTerm*>(assembler.term("contact"));
  ASSERT_NE(contact, nullptr);
  EXPECT_GE(contact->active_pairs(), 4) << "the test state must activate the barrier";

  auto v = assembler.create_vector();
  v->randomize();
  const double h = 1e-7;
  auto up = assembler.create_vector(), um = assembler.create_vector();
  up->update(1.0, *u, h, *v, 0.0);
  um->update(1.0, *u, -h, *v, 0.0);
  const double dW = (assembler.energy(*up, g) - assembler.energy(*um, g)) / (2 * h);
  EXPECT_NEAR(dW, r->dot(*v), 1e-6 * std::abs(r->dot(*v)));

  auto K = assembler.create_matrix();
  assembler.jacobian(*u, g, *K);
  EXPECT_EQ(contact->dropped_entries(), 0);
  auto Kv = assembler.create_vector(), rp = assembler.create_vector(), rm = assembler.create_vector();
  K->apply(*v, *Kv);
  assembler.residual(*up, g, *rp);
  assembler.residual(*um, g, *rm);
  rp->update(-1.0 / (2 * h), *rm, 1.0 / (2 * h));
  rp->update(-1.0, *Kv, 1.0);
  EXPECT_LT(rp->norm2(), 1e-5 * Kv->norm2());

  // The same state without contact has a different residual: the term is really there.
  Scene off = scene;
  off.effects.contact.enabled = false;
  Assembler plain(dofs, off, scene_terms(dofs, off));
  auto r0 = plain.create_vector();
  plain.residual(*u, g, *r0);
  r0->update(-1.0, *r, 1.0);
  EXPECT_GT(r0->norm2(), 1e-3 * r->norm2());
  EXPECT_EQ(plain.term("contact"), nullptr);
}

INSTANTIATE_TEST_SUITE_P(SurfaceContactTerm, SurfaceContactOrders, ::testing::Values(1, 2));

// Neighbours along the surface are one wall, never the two walls of a sulcus. On biquadratic cells
// with the default d_hat (half the cell width: the node spacing) a node sat at d_hat from the
// segment after the next on a flat surface, so any compression switched the barrier on between
// them; with the surface compressed to 0.7 of its length no pair may be active (the nearest pairs
// left are two node spacings apart along the surface, 1.4 d_hat in space).
TEST(SurfaceContactTerm, NeighboursAlongACompressedSurfaceFormNoPair) {
  Scene scene = contact_scene(2);
  scene.effects.contact.distance = 0.5;
  const SlabMesh mesh(scene);
  const DofMap dofs(mesh, Tpetra::getDefaultComm());
  Assembler assembler(dofs, scene, scene_terms(dofs, scene));
  auto u = assembler.create_vector();
  crowded_surface(mesh, *u, 0.3);
  assembler.update_couplings(*u);
  auto r = assembler.create_vector();
  ASSERT_TRUE(assembler.residual(*u, Growth{1.0, 0}, *r));
  const auto* contact = dynamic_cast<const SurfaceContactTerm*>(assembler.term("contact"));
  ASSERT_NE(contact, nullptr);
  EXPECT_EQ(contact->active_pairs(), 0);
  // The same surface pressed to 0.2 of its length brings pairs beyond the neighbours within d_hat.
  crowded_surface(mesh, *u, 0.8);
  ASSERT_TRUE(assembler.residual(*u, Growth{1.0, 0}, *r));
  EXPECT_GT(contact->active_pairs(), 0);
}

TEST(SurfaceContactTerm, NodeBehindTheOppositeWallIsInadmissible) {
  Scene scene = contact_scene();
  const SlabMesh mesh(scene);
  const DofMap dofs(mesh, Tpetra::getDefaultComm());
  Assembler assembler(dofs, scene, scene_terms(dofs, scene));
  const Growth g{1.0, 0};
  auto u = assembler.create_vector();
  // Push top node 3 down below the surface level and right, under segment (5, 6): inside the body.
  const double dx = mesh.width() / mesh.nx();
  const std::int64_t node = mesh.node_id(3, mesh.ny());
  const Map& map = *u->getMap();
  const LO lx = map.getLocalElement(dofs.dof(node, 0)), ly = map.getLocalElement(dofs.dof(node, 1));
  if (lx != Teuchos::OrdinalTraits<LO>::invalid()) {
    u->replaceLocalValue(lx, 2.5 * dx);
    u->replaceLocalValue(ly, -0.1 * dx);
  }
  auto r = assembler.create_vector();
  EXPECT_FALSE(assembler.residual(*u, g, *r));
  EXPECT_TRUE(std::isinf(assembler.energy(*u, g)));
}

// Walls that have passed through each other by more than d_hat: top node 2 lifted and node 3
// pushed down, both over segment (5, 6), half a cell from it, so that segment (2, 3) crosses
// (5, 6) while no node is within d_hat (0.1 cell) of a segment it is not incident to. No pair is
// active, and only the crossing tells the contact term the state is inadmissible (the term reads
// the surface alone; the cells under it may be inverted, which the elastic term refuses too).
TEST(SurfaceContactTerm, WallsCrossedBeyondTheBarrierAreInadmissible) {
  Scene scene = contact_scene();
  scene.effects.contact.distance = 0.1;
  const SlabMesh mesh(scene);
  const DofMap dofs(mesh, Tpetra::getDefaultComm());
  Assembler assembler(dofs, scene, scene_terms(dofs, scene));
  const auto* contact = dynamic_cast<const SurfaceContactTerm*>(assembler.term("contact"));
  ASSERT_NE(contact, nullptr);
  auto u = assembler.create_vector();
  const double dx = mesh.width() / mesh.nx();
  const Map& map = *u->getMap();
  const auto place = [&](int column, double x, double y) {  // top node `column` to (x, y) dx from its rest
    const std::int64_t node = mesh.node_id(column, mesh.ny());
    const LO lx = map.getLocalElement(dofs.dof(node, 0)), ly = map.getLocalElement(dofs.dof(node, 1));
    if (lx == Teuchos::OrdinalTraits<LO>::invalid()) return;
    u->replaceLocalValue(lx, x * dx);
    u->replaceLocalValue(ly, y * dx);
  };
  const AssemblyState state{nullptr, u.get(), 1.0, 0};
  std::vector<double> r(map.getNodeNumElements(), 0.0);
  place(2, 3.5, 0.5);
  place(3, 2.5, -0.5);
  EXPECT_TRUE(std::isinf(contact->energy(state)));
  EXPECT_EQ(contact->active_pairs(), 0) << "no pair: the crossing alone must tell";
  EXPECT_FALSE(contact->add_residual(state, r.data()));
  EXPECT_TRUE(std::any_of(r.begin(), r.end(), [](double v) { return std::isinf(v); }) ||
              !dofs.owns(mesh.node_id(2, mesh.ny())));
  // Both nodes above the surface, node 2 over node 3: nothing crosses, the state is admissible.
  place(2, 3.5, 1.0);
  place(3, 2.5, 0.5);
  EXPECT_TRUE(std::isfinite(contact->energy(state)));
  std::fill(r.begin(), r.end(), 0.0);
  EXPECT_TRUE(contact->add_residual(state, r.data()));
}
