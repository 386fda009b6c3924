#include "solvers/LinearSolverSetup.hpp"

#include <Stratimikos_DefaultLinearSolverBuilder.hpp>
#include <Stratimikos_MueLuHelpers.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

namespace gyrify {

namespace {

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
  p.set("aggregation: drop scheme", mg.drop_scheme == "classical" ? "classical" : "distance laplacian");
  p.set("aggregation: drop tol", mg.drop_tolerance);
  if (mg.smoother == "chebyshev") {
    p.set("smoother: type", "CHEBYSHEV");
    p.sublist("smoother: params").set("chebyshev: degree", mg.smoother_sweeps);
    p.sublist("smoother: params").set("chebyshev: ratio eigenvalue", 20.0);
  } else {
    p.set("smoother: type", "RELAXATION");
    auto& s = p.sublist("smoother: params");
    s.set("relaxation: type", mg.smoother == "sgs" ? "Symmetric Gauss-Seidel" : "Jacobi");
    s.set("relaxation: sweeps", mg.smoother_sweeps);
    s.set("relaxation: damping factor", mg.smoother == "sgs" ? 1.0 : 0.6);
  }
  if (assembler.dofs().comm()->getSize() > 1) {
    p.set("repartition: enable", true);
    p.set("repartition: partitioner", "zoltan2");
    p.set("repartition: start level", 1);
    p.set("repartition: min rows per proc", 800);
    p.set("repartition: max imbalance", 1.2);
    p.set("repartition: remap parts", false);
  }
  p.set("Coordinates", Teuchos::RCP<Tpetra::MultiVector<double, LO, GO>>(assembler.node_coordinates()));
  p.set("Nullspace", Teuchos::RCP<Tpetra::MultiVector<>>(assembler.rigid_body_modes()));
  return p;
}

}  // namespace

RCP<Teuchos::ParameterList> stratimikos_parameters(const Scene& scene, const Assembler& assembler) {
  const LinearSpec& lin = scene.solver.linear;
  auto p = Teuchos::rcp(new Teuchos::ParameterList("Stratimikos"));
  p->set("Linear Solver Type", "Belos");
  auto& belos = p->sublist("Linear Solver Types").sublist("Belos");
  const std::string type = lin.method == "cg" ? "Pseudo Block CG" : "Block GMRES";
  belos.set("Solver Type", type);
  auto& s = belos.sublist("Solver Types").sublist(type);
  s.set("Convergence Tolerance", lin.tolerance);
  s.set("Maximum Iterations", lin.max_iterations);
  if (lin.method != "cg") s.set("Num Blocks", lin.restart);
  s.set("Verbosity", 0);
  belos.sublist("VerboseObject").set("Verbosity Level", "none");
  p->set("Preconditioner Type", "MueLu");
  p->sublist("Preconditioner Types").sublist("MueLu") = muelu_parameters(scene, assembler);
  return p;
}

RCP<Thyra::LinearOpWithSolveFactoryBase<double>> make_linear_solver(const Scene& scene,
                                                                    const Assembler& assembler) {
  Stratimikos::DefaultLinearSolverBuilder builder;
  Stratimikos::enableMueLu<LO, GO, Tpetra::Map<>::node_type>(builder);
  builder.setParameterList(stratimikos_parameters(scene, assembler));
  return builder.createLinearSolveStrategy("");
}

}  // namespace gyrify
