// theta_bifurcation and the stiffness eigenvalues behind it, on 1 and 2 ranks, against an
// independent dense computation: the tangent stiffness K and the lumped area M of a small
// homogeneous slab are assembled into dense matrices (column by column, K e_j) and LAPACK's
// dsygv gives every eigenvalue of K v = lambda M v. Checked: the lowest eigenvalue while K is
// positive definite, the negative eigenvalue nearest zero once it is not, and that the bracket
// found by find_bifurcation straddles the dense sign change of the lowest eigenvalue.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <mpi.h>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_LAPACK.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/assembly/Assembler.hpp"
#include "engine/dofs/RootGather.hpp"
#include "engine/effects/SceneTerms.hpp"
#include "engine/scene/Scales.hpp"
#include "engine/scene/SceneLoader.hpp"
#include "solvers/GrowthContinuation.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/StiffnessEigenvalue.hpp"
#include "solvers/UnfoldedBranch.hpp"
#include "tests/integration/TwoWavelengthSlab.hpp"

using namespace gyrify;

namespace {

// The unfolded branch of the two-wavelength slab: noise off, Newton only.
Scene slab() {
  Scene s = gyrify_test::two_wavelength_slab();
  s.effects.noise.enabled = false;
  s.solver.newton.descent = false;
  return s;
}

struct Fixture {
  Scene scene = slab();
  SlabMesh mesh{scene};
  DofMap dofs{mesh, Tpetra::getDefaultComm()};
  Assembler assembler{dofs, scene, scene_terms(dofs, scene)};
  StepSolver solver{assembler, scene};

  // The unfolded state at theta (from u = 0).
  RCP<Vector> state(double theta) {
    GrowthSpec g = scene.growth;
    g.stop = theta;
    GrowthContinuation continuation(solver, g);
    RCP<Vector> u = assembler.create_vector();
    const ContinuationResult r = continuation.run(*u, nullptr, nullptr);
    EXPECT_TRUE(r.converged) << r.status;
    solver.model().set_growth(theta, 0);
    return u;
  }

  // Every eigenvalue of (K(u), M), ascending, from dense matrices (the same on every rank).
  std::vector<double> dense_eigenvalues(const Vector& u) {
    const auto map = dofs.owned_map();
    const int n = int(map->getGlobalNumElements());
    EXPECT_EQ(map->getMaxAllGlobalIndex() + 1, GO(n));  // global DOF ids are 0 .. n-1
    RCP<CrsMatrix> K = assembler.create_matrix();
    solver.model().tangent(u, *K);
    std::vector<double> local(std::size_t(n) * n, 0.0), mass_local(n, 0.0);
    Vector e(map), Ke(map);
    for (int j = 0; j < n; ++j) {
      e.putScalar(0.0);
      if (map->isNodeGlobalElement(j)) e.replaceGlobalValue(j, 1.0);
      K->apply(e, Ke);
      const auto col = Ke.getData(0);
      for (LO i = 0; i < LO(col.size()); ++i)
        local[std::size_t(j) * n + std::size_t(map->getGlobalElement(i))] = col[i];  // column-major
    }
    const RCP<Vector> m = assembler.lumped_area();
    const auto md = m->getData(0);
    for (LO i = 0; i < LO(md.size()); ++i) mass_local[std::size_t(map->getGlobalElement(i))] = md[i];
    std::vector<double> A(local.size()), M(local.size(), 0.0), mass(n);
    const auto comm = map->getComm();
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, int(local.size()), local.data(), A.data());
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, n, mass_local.data(), mass.data());
    for (int i = 0; i < n; ++i) M[std::size_t(i) * n + i] = mass[i];
    // Symmetrise what rounding left unsymmetric (K is a Hessian).
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) {
        const double avg = 0.5 * (A[std::size_t(i) * n + j] + A[std::size_t(j) * n + i]);
        A[std::size_t(i) * n + j] = A[std::size_t(j) * n + i] = avg;
      }
    std::vector<double> w(n), work(std::size_t(8) * n);
    int info = 0;
    Teuchos::LAPACK<int, double>().SYGV(1, 'N', 'U', n, A.data(), n, M.data(), n, w.data(), work.data(),
                                        int(work.size()), &info);
    EXPECT_EQ(info, 0);
    return w;
  }
};

double negative_nearest_zero(const std::vector<double>& ascending) {
  double best = std::numeric_limits<double>::infinity();
  for (double l : ascending)
    if (l < 0.0) best = l;  // ascending: the last negative one
  return best;
}

}  // namespace

TEST(StiffnessEigenvalue, MatchesTheDenseGeneralisedEigenvalues) {
  Fixture f;
  StiffnessEigenvalue eigen(f.solver.model(), f.scene);

  // Positive definite before the onset: the lowest eigenvalue, and no negative one.
  const RCP<Vector> before = f.state(1.2);
  const std::vector<double> w1 = f.dense_eigenvalues(*before);
  ASSERT_GT(w1.front(), 0.0);
  const double lowest = eigen.lowest_positive(*before);
  EXPECT_NEAR(lowest, w1.front(), 1e-4 * w1.front());
  EXPECT_EQ(eigen.negative_eigenvalue(*before), std::numeric_limits<double>::infinity());

  // Past the onset the flat state is a saddle: the negative eigenvalue nearest zero.
  const RCP<Vector> after = f.state(1.45);
  const std::vector<double> w2 = f.dense_eigenvalues(*after);
  ASSERT_LT(w2.front(), 0.0);
  const double expected = negative_nearest_zero(w2);
  const double negative = eigen.negative_eigenvalue(*after);
  EXPECT_NEAR(negative, expected, 1e-4 * std::abs(expected));
  if (Tpetra::getDefaultComm()->getRank() == 0)
    std::printf("theta 1.2: lowest %.8g (dense %.8g); theta 1.45: negative %.8g (dense %.8g, lowest %.8g)\n", lowest,
                w1.front(), negative, expected, w2.front());
}

TEST(UnfoldedBranch, BifurcationBracketStraddlesTheDenseSignChange) {
  Fixture f;
  BifurcationSearch search;
  search.theta_max = 1.6;
  const BifurcationEstimate b = find_bifurcation(f.dofs, f.scene, search);
  ASSERT_TRUE(std::isfinite(b.theta)) << b.reason;
  EXPECT_GT(b.theta, 1.2);
  EXPECT_LT(b.theta, 1.5);
  // The final bracket is at most bifurcation_tolerance wide around b.theta.
  const double tolerance = f.scene.observables.bifurcation_tolerance;
  const double below = b.theta - tolerance, above = b.theta + tolerance;
  EXPECT_GT(f.dense_eigenvalues(*f.state(below)).front(), 0.0) << "theta " << below;
  EXPECT_LT(f.dense_eigenvalues(*f.state(above)).front(), 0.0) << "theta " << above;
  // Every probe recorded: NaN where positive definite, negative otherwise.
  ASSERT_EQ(b.thetas.size(), b.eigenvalues.size());
  for (std::size_t i = 0; i < b.thetas.size(); ++i)
    if (!std::isnan(b.eigenvalues[i])) {
      EXPECT_LT(b.eigenvalues[i], 0.0);
    }
  if (Tpetra::getDefaultComm()->getRank() == 0)
    std::printf("theta_bifurcation = %.5f (%s), %d Krylov-Schur iterations\n", b.theta, b.reason.c_str(),
                b.eigen_iterations);
}

namespace {

// The inertia of the L D L^T factorisation of K + s M counts the eigenvalues of (K, M) below -s:
// checked for shifts s halfway between consecutive dense eigenvalues, from the lowest up (the
// expected count is then known exactly), and at s = 0.
void expect_inertia_counts(Fixture& f, const Vector& u, const std::vector<double>& w) {
  ASSERT_TRUE(f.solver.direct());
  int checked = 0;
  for (std::size_t k = 0; k + 1 < w.size() && checked < 12; ++k) {
    if (w[k + 1] - w[k] < 1e-6 * (std::abs(w[k]) + std::abs(w[k + 1]))) continue;  // no clean gap
    const double s = -0.5 * (w[k] + w[k + 1]);
    EXPECT_EQ(f.solver.negative_eigenvalues(u, s), (long long)(k + 1)) << "shift " << s;
    ++checked;
  }
  EXPECT_GE(checked, 8);
  const long long below_zero = std::count_if(w.begin(), w.end(), [](double l) { return l < 0.0; });
  EXPECT_EQ(f.solver.negative_eigenvalues(u), below_zero);
}

}  // namespace

TEST(Inertia, CountsTheDenseEigenvaluesAtASaddle) {
  Fixture f;
  const RCP<Vector> saddle = f.state(1.6);  // the flat state well past its bifurcation
  const std::vector<double> w = f.dense_eigenvalues(*saddle);
  ASSERT_LT(w[1], 0.0) << "a saddle with more than one unstable mode";
  expect_inertia_counts(f, *saddle, w);
}

TEST(Inertia, CountsTheDenseEigenvaluesOfAFoldedState) {
  Fixture f;
  f.scene.effects.noise.enabled = true;
  f.scene.solver.newton.descent = true;
  Assembler assembler(f.dofs, f.scene, scene_terms(f.dofs, f.scene));
  StepSolver solver(assembler, f.scene);
  GrowthSpec g = f.scene.growth;
  g.stop = 1.6;
  GrowthContinuation continuation(solver, g);
  RCP<Vector> u = assembler.create_vector();
  ASSERT_TRUE(continuation.run(*u, nullptr, nullptr).converged);
  // The perturbation forces are constant: K is the fixture's (noise-free) tangent at u.
  f.solver.model().set_growth(1.6, 0);
  const std::vector<double> w = f.dense_eigenvalues(*u);
  EXPECT_GT(w.front(), -1e-6) << "a folded state reached by the descent is stable";
  expect_inertia_counts(f, *u, w);
}

TEST(UnfoldedBranch, InertiaAndEigensolverFindTheSameBifurcation) {
  Fixture f;
  BifurcationSearch search;
  search.theta_max = 1.6;
  Scene krylov = f.scene;
  krylov.solver.linear.method = LinearMethod::gmres;
  const BifurcationEstimate by_eigensolver = find_bifurcation(f.dofs, krylov, search);
  const BifurcationEstimate by_inertia = find_bifurcation(f.dofs, f.scene, search);
  EXPECT_EQ(by_eigensolver.method, "eigensolver");
  EXPECT_EQ(by_inertia.method, "inertia");
  EXPECT_EQ(by_inertia.eigen_iterations, 0);
  EXPECT_GT(by_inertia.factorizations, 0);
  EXPECT_NEAR(by_inertia.theta, by_eigensolver.theta, f.scene.observables.bifurcation_tolerance);
  if (Tpetra::getDefaultComm()->getRank() == 0)
    std::printf("theta_bifurcation: inertia %.5f (%d factorisations), eigensolver %.5f (%d Krylov-Schur its)\n",
                by_inertia.theta, by_inertia.factorizations, by_eigensolver.theta, by_eigensolver.eigen_iterations);
}

namespace {

// The homogeneous bilayer in the periodic 6 x 3 cm box, T = 0.25 (configs/accuracy/bilayer_box.yaml).
Scene bilayer_box(int cells_across) {
  return load_scene(std::string(GYRIFY_SOURCE_DIR) + "/configs/accuracy/bilayer_box.yaml",
                    {"mesh.cells_across=" + std::to_string(cells_across)});
}

// The theta_bifurcation search of `scene` on `comm`, with its critical mode.
BifurcationEstimate box_search(const Scene& scene, const RCP<const Comm>& comm) {
  SlabMesh mesh(scene);
  DofMap dofs(mesh, comm);
  BifurcationSearch search;
  search.first_probe = 1.3;
  search.theta_max = 1.5;
  return find_bifurcation(dofs, scene, search);
}

// The critical mode on every rank (it is gathered to rank 0 only).
std::vector<double> everywhere(std::vector<double> mode, const Comm& comm) {
  long long n = (long long)(mode.size());
  Teuchos::broadcast(comm, 0, Teuchos::outArg(n));
  mode.resize(std::size_t(n));
  Teuchos::broadcast(comm, 0, int(n), mode.data());
  return mode;
}

}  // namespace

// The critical mode of the homogeneous bilayer box at 4 cells across the cortex (96 columns):
// the box of L_b = 6 admits the wavelengths 6 / n; the film-on-substrate estimate
// pi T (2 E_GM / ((1 - nu^2) E_WM))^(1/3) = 5.96 T = 1.49 cm picks n = 4 (1.5 cm), and so does
// the engine from 4 cells across on (at 2 the cortex's bilinear cells are too stiff in bending
// and n = 3, 2 cm, crosses first; docs/observables.md, The critical mode). Checked on the
// state at the bracket's upper end, solved again here from the ungrown body: the eigenvalue is
// negative and small, K v = lambda M v with the written v to a small residual, the eigenvalue is
// the negative one nearest zero and double (the fold pattern may sit anywhere in the periodic
// box: the inertia of K + s M counts it twice between 1.5 lambda and lambda / 2 and nothing else
// between that and |lambda| / 2), the mode is normalised, and on 2 ranks it is the one a single
// rank finds.
TEST(CriticalMode, BilayerBoxFoldsAtTheAdmittedWavelength) {
  const Scene scene = bilayer_box(4);
  const RCP<const Comm> comm = Tpetra::getDefaultComm();
  const BifurcationEstimate b = box_search(scene, comm);
  ASSERT_TRUE(std::isfinite(b.theta)) << b.reason;
  ASSERT_TRUE(std::isfinite(b.mode_eigenvalue)) << b.reason;
  EXPECT_NEAR(b.wavelength, 6.0 / 4.0, 1e-12);
  const double zero = StiffnessEigenvalue::zero_tolerance(scene);
  EXPECT_LT(b.mode_eigenvalue, -zero);
  EXPECT_GT(b.mode_eigenvalue, -100.0 * zero) << "the eigenvalue crossed zero within the bracket";
  EXPECT_LT(b.mode_residual, 1e-8);
  EXPECT_LE(b.mode_theta - b.theta, scene.observables.bifurcation_tolerance);
  const std::vector<double> mode = everywhere(b.mode, *comm);

  // The state at the bracket's upper end, and the residual of the written mode there.
  Scene branch = scene;
  branch.effects.noise.enabled = false;
  branch.effects.contact.enabled = false;
  branch.solver.newton.descent = false;
  SlabMesh mesh(branch);
  DofMap dofs(mesh, comm);
  Assembler assembler(dofs, branch, scene_terms(dofs, branch));
  StepSolver solver(assembler, branch);
  GrowthSpec g = branch.growth;
  g.stop = b.mode_theta;
  GrowthContinuation continuation(solver, g);
  RCP<Vector> u = assembler.create_vector();
  ASSERT_TRUE(continuation.run(*u, nullptr, nullptr).converged);
  solver.model().set_growth(b.mode_theta, 0);
  Vector v(dofs.owned_map()), Kv(dofs.owned_map()), Mv(dofs.owned_map());
  RootGather(dofs).scatter(mode, v);
  RCP<CrsMatrix> K = assembler.create_matrix();
  solver.model().tangent(*u, *K);
  K->apply(v, Kv);
  Mv.elementWiseMultiply(1.0, *assembler.lumped_area(), v, 0.0);
  const double lambda = v.dot(Kv) / v.dot(Mv);
  Kv.update(-lambda, Mv, 1.0);
  const double residual = Kv.norm2() / (Mv.norm2() * Scales::of(scene).stiffness(1.0));
  // The state solved anew (from the ungrown body in the scene's steps) and the search's (16 steps
  // across the bracket from its lower end) each meet Newton's tolerance; near the crossing K is
  // nearly singular, so they differ along the critical mode by about residual / lambda, which moves
  // lambda by 8.5e-9 here (1.3e-4 of it).
  EXPECT_NEAR(lambda, b.mode_eigenvalue, 1e-3 * std::abs(b.mode_eigenvalue));
  EXPECT_LT(residual, 1e-6);
  const long long below_zero = solver.negative_eigenvalues(*u, 0.0);
  EXPECT_EQ(solver.negative_eigenvalues(*u, -0.5 * lambda), below_zero);
  EXPECT_EQ(solver.negative_eigenvalues(*u, 0.5 * lambda), below_zero);
  EXPECT_EQ(solver.negative_eigenvalues(*u, -1.5 * lambda), below_zero - 2);

  // Normalised: v_y = +1 at a crest of the top surface, and no |v_y| there beyond 1 + 1e-6.
  double largest = 0.0;
  int crests = 0;
  for (int i = 0; i < mesh.nx(); ++i) {
    const double v_y = mode[2 * mesh.node_id(i, mesh.ny()) + 1];
    largest = std::max(largest, std::abs(v_y));
    crests += v_y == 1.0;
  }
  EXPECT_GE(crests, 1);
  EXPECT_LT(largest, 1.0 + 1e-6);

  // The same mode on one rank alone (each rank computes it by itself).
  if (comm->getSize() > 1) {
    const RCP<const Comm> self = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
    const BifurcationEstimate alone = box_search(scene, self);
    ASSERT_EQ(alone.mode.size(), mode.size());
    double diff = 0.0;
    for (std::size_t k = 0; k < mode.size(); ++k) diff = std::max(diff, std::abs(alone.mode[k] - mode[k]));
    EXPECT_LT(diff, 1e-6);
    EXPECT_EQ(alone.theta, b.theta);
    EXPECT_NEAR(alone.mode_eigenvalue, b.mode_eigenvalue, 1e-9 * std::abs(b.mode_eigenvalue));
    if (comm->getRank() == 0) std::printf("1 rank against %d: mode differs by %.3g\n", comm->getSize(), diff);
  }
  if (comm->getRank() == 0)
    std::printf(
        "bilayer box, 4 cells across: theta_bifurcation %.7f, critical eigenvalue %.6g at %.7f "
        "(residual %.2g, here %.2g), wavelength %.4f; %lld negative eigenvalues\n",
        b.theta, b.mode_eigenvalue, b.mode_theta, b.mode_residual, residual, b.wavelength, below_zero);
}
