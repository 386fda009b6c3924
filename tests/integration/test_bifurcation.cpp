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
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_LAPACK.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/assembly/Assembler.hpp"
#include "engine/effects/SceneTerms.hpp"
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
  s.solver.newton.pseudo_transient = false;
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
  f.scene.solver.newton.pseudo_transient = true;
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
  krylov.solver.linear.method = "gmres";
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
