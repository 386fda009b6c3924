// A stop request inside a solver phase (solvers/StopRequest.hpp), on 1 and 2 ranks: a stop in the
// middle of a growth step ends the schedule "interrupted" at the last accepted step, with u that
// step's state (what the checkpoint then holds); the descent across a snap-
// through, an eigen-solve and the theta_bifurcation search stop by throwing StopRequested (the
// search does not report it as its own failure). The poll stops after a given number of calls,
// the same on every rank because every rank polls at the same points.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <Tpetra_Core.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/assembly/Assembler.hpp"
#include "engine/effects/SceneTerms.hpp"
#include "engine/io/ResultSchema.hpp"
#include "solvers/GrowthContinuation.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/StiffnessEigenvalue.hpp"
#include "solvers/StopRequest.hpp"
#include "solvers/UnfoldedBranch.hpp"
#include "tests/integration/TwoWavelengthSlab.hpp"

using namespace gyrify;

namespace {

struct Fixture {
  Scene scene = gyrify_test::two_wavelength_slab();  // with its noise
  SlabMesh mesh{scene};
  DofMap dofs{mesh, Tpetra::getDefaultComm()};
  Assembler assembler{dofs, scene, scene_terms(dofs, scene)};
  StepSolver solver{assembler, scene};

  ContinuationResult grow(Vector& u, double stop) {
    GrowthSpec g = scene.growth;
    g.stop = stop;
    GrowthContinuation continuation(solver, g);
    return continuation.run(u, nullptr, nullptr);
  }
};

// Stops from the n-th poll on; none after the test.
struct StopAfter {
  explicit StopAfter(int n) {
    set_stop_poll([this, n] { return ++polls >= n; });
  }
  ~StopAfter() { set_stop_poll({}); }
  int polls = 0;
};

TEST(StopRequest, InsideAStepEndsTheScheduleAtTheLastAcceptedState) {
  Fixture f;
  RCP<Vector> u = f.assembler.create_vector();
  ContinuationResult r;
  int polls = 0;
  {
    StopAfter stop(30);  // a few steps in: Newton polls at each of its iterations
    r = f.grow(*u, 1.3);
    polls = stop.polls;
  }
  EXPECT_EQ(polls, 30);  // the first poll that said stop ended it
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(schema::run_status(r.status), schema::RunStatus::interrupted) << r.status;
  EXPECT_EQ(r.status, schema::at_theta(schema::status::interrupted, r.last_theta));
  ASSERT_GT(r.steps, 1);
  EXPECT_GT(r.last_theta, 1.0);
  EXPECT_LT(r.last_theta, 1.3);
  // u is the accepted state there, not an iterate of the stopped step: the same schedule run to
  // last_theta without a stop (to rounding: on 2 ranks a second factorisation in one process
  // need not repeat the first to the last bit; an unconverged iterate differs by ~1e-6).
  RCP<Vector> reference = f.assembler.create_vector();
  const ContinuationResult full = f.grow(*reference, r.last_theta);
  ASSERT_TRUE(full.converged) << full.status;
  EXPECT_EQ(full.steps, r.steps);
  const double size = reference->normInf();
  ASSERT_GT(size, 0.0);
  reference->update(-1.0, *u, 1.0);
  EXPECT_LE(reference->normInf(), 1e-12 * size);
}

TEST(StopRequest, TheDescentAnEigenSolveAndTheBifurcationSearchThrow) {
  Fixture f;
  RCP<Vector> u = f.assembler.create_vector();
  ASSERT_TRUE(f.grow(*u, 1.2).converged);
  {
    StopAfter stop(1);
    EXPECT_THROW(f.solver.descend(*u), StopRequested);
  }
  {
    StiffnessEigenvalue eigen(f.solver.model(), f.scene);
    StopAfter stop(1);
    EXPECT_THROW(eigen.lowest_positive(*u), StopRequested);
  }
  {
    StopAfter stop(5);
    EXPECT_THROW(estimate_bifurcation(f.dofs, f.scene, std::numeric_limits<double>::quiet_NaN()), StopRequested);
  }
  // Without a stop the same search finds its bracket (the stop was not taken for a failure).
  const BifurcationEstimate b = estimate_bifurcation(f.dofs, f.scene, std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isfinite(b.theta)) << b.reason;
}

}  // namespace
