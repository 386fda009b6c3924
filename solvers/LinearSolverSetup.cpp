#include "solvers/LinearSolverSetup.hpp"

#include <cmath>

#include <Stratimikos_DefaultLinearSolverBuilder.hpp>
#include <Stratimikos_MueLuHelpers.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include "solvers/DirectLinearSolver.hpp"

namespace gyrify {

namespace {

using Coordinates = Tpetra::MultiVector<double, LO, GO>;

// Node coordinates for MueLu, which uses them for distance-Laplacian dropping (how strongly two
// nodes are coupled) and for the Zoltan2 repartitioning of coarse levels. The slab is x-periodic,
// and in plain (x, y) the columns on either side of the seam are a whole width L_b apart: every
// coupling across the seam looked weak and was dropped, which cut the aggregation graph and the
// filtered matrix of the prolongator smoothing along the seam on every level (about 2x the Krylov
// iterations at level 14, docs/multigrid.md). So x goes on a circle of circumference L_b:
// (R cos(x/R), R sin(x/R), y) with R = L_b / (2 pi), which keeps the distance between neighbours
// (to a relative O((dx/R)^2)) and joins the seam.
RCP<Coordinates> periodic_coordinates(const Assembler& assembler) {
  const RCP<MultiVector> X = assembler.node_coordinates();
  const double R = assembler.dofs().mesh().width() / (2.0 * M_PI);
  auto C = Teuchos::rcp(new Coordinates(X->getMap(), 3));
  const auto x = X->getData(0), y = X->getData(1);
  for (LO k = 0; k < LO(X->getLocalLength()); ++k) {
    C->replaceLocalValue(k, 0, R * std::cos(x[k] / R));
    C->replaceLocalValue(k, 1, R * std::sin(x[k] / R));
    C->replaceLocalValue(k, 2, y[k]);
  }
  return C;
}

// Smoothed aggregation for plane elasticity on the graded slab mesh (measured in
// docs/multigrid.md with tools/bench/linear_solver_bench.cpp):
// - distance-Laplacian dropping at 0.02 on the periodic coordinates above: where WM cells are
//   tall (aspect up to mesh.max_aspect) the weak vertical couplings are dropped and aggregates
//   follow the strong horizontal ones (semi-coarsening), elsewhere aggregates are isotropic;
// - symmetric Gauss-Seidel, 2 sweeps (scene default): more robust than Chebyshev on the
//   growth-prestressed, indefinite tangent past the folding onset;
// - the rigid-body modes (with the rotation) as near-null space: translations alone double the
//   iterations and can break down.
Teuchos::ParameterList muelu_parameters(const Scene& scene, const Assembler& assembler) {
  const MultigridSpec& mg = scene.solver.multigrid;
  Teuchos::ParameterList p;
  p.set("verbosity", "none");
  p.set("number of equations", 2);
  p.set("multigrid algorithm", "sa");
  p.set("max levels", mg.max_levels);
  p.set("coarse: max size", mg.coarse_max_size);
  p.set("coarse: type", "KLU2");
  p.set("aggregation: type", "uncoupled");
  p.set("aggregation: drop scheme", std::string(name_of(mg.drop_scheme)));
  p.set("aggregation: drop tol", mg.drop_tolerance);
  if (mg.smoother == Smoother::chebyshev) {
    p.set("smoother: type", "CHEBYSHEV");
    p.sublist("smoother: params").set("chebyshev: degree", mg.smoother_sweeps);
    p.sublist("smoother: params").set("chebyshev: ratio eigenvalue", 20.0);
  } else {
    p.set("smoother: type", "RELAXATION");
    auto& s = p.sublist("smoother: params");
    s.set("relaxation: type", mg.smoother == Smoother::sgs ? "Symmetric Gauss-Seidel" : "Jacobi");
    s.set("relaxation: sweeps", mg.smoother_sweeps);
    s.set("relaxation: damping factor", mg.smoother == Smoother::sgs ? 1.0 : 0.6);
  }
  if (assembler.dofs().comm()->getSize() > 1) {
    p.set("repartition: enable", true);
    p.set("repartition: partitioner", "zoltan2");
    p.set("repartition: start level", 1);
    p.set("repartition: min rows per proc", 800);
    p.set("repartition: max imbalance", 1.2);
    p.set("repartition: remap parts", false);
  }
  // Keeps the aggregates and tentative prolongator of the first Newton system of a solve for the
  // later ones (MueLu's "tP" reuse: the prolongator smoothing and the coarse operators are
  // recomputed); "RP" (also keep the smoothed prolongator) breaks once the contact couplings
  // change the coarse operators' pattern (docs/performance.md).
  p.set("reuse: type", std::string(name_of(mg.reuse)));
  p.set("Coordinates", periodic_coordinates(assembler));
  p.set("Nullspace", Teuchos::RCP<Tpetra::MultiVector<>>(assembler.rigid_body_modes()));
  return p;
}

}  // namespace

RCP<Teuchos::ParameterList> stratimikos_parameters(const Scene& scene, const Assembler& assembler) {
  const LinearSpec& lin = scene.solver.linear;
  auto p = Teuchos::rcp(new Teuchos::ParameterList("Stratimikos"));
  p->set("Linear Solver Type", "Belos");
  auto& belos = p->sublist("Linear Solver Types").sublist("Belos");
  const std::string type = lin.method == LinearMethod::cg ? "Pseudo Block CG" : "Block GMRES";
  belos.set("Solver Type", type);
  auto& s = belos.sublist("Solver Types").sublist(type);
  s.set("Convergence Tolerance", lin.tolerance);
  s.set("Maximum Iterations", lin.max_iterations);
  if (lin.method != LinearMethod::cg) s.set("Num Blocks", lin.restart);
  s.set("Verbosity", 0);
  belos.sublist("VerboseObject").set("Verbosity Level", "none");
  p->set("Preconditioner Type", "MueLu");
  p->sublist("Preconditioner Types").sublist("MueLu") = muelu_parameters(scene, assembler);
  return p;
}

RCP<Thyra::LinearOpWithSolveFactoryBase<double>> make_linear_solver(const Scene& scene, const Assembler& assembler) {
  if (linear_method(scene, assembler.dofs().num_global_dofs()) == LinearMethod::direct)
    return Teuchos::rcp(new DirectSolveFactory(assembler.dofs().comm(), assembler.reference_graph()));
  Stratimikos::DefaultLinearSolverBuilder builder;
  Stratimikos::enableMueLu<LO, GO, Tpetra::Map<>::node_type>(builder);
  builder.setParameterList(stratimikos_parameters(scene, assembler));
  return builder.createLinearSolveStrategy("");
}

}  // namespace gyrify
