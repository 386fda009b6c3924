// Builds the linear solver of the Newton iterations from solver.linear.method:
//  * gmres | cg: the Krylov solver and its algebraic multigrid preconditioner (Belos + MueLu through
// Stratimikos) from the scene's solver.linear and solver.multigrid settings. MueLu gets the
// rigid-body modes as near-null space and the node coordinates (distance-Laplacian dropping
// for the graded, anisotropic white-matter cells; repartitioning on more than one rank, which
// also keeps Amesos2's KLU2 coarse solve on one rank — see docs/solver.md);
//  * direct: the MUMPS L D L^T factorisation (DirectSolveFactory), which also gives the inertia;
//  * auto: direct up to kDirectMaxDofs unknowns, gmres above (docs/performance.md: the crossover).
#pragma once

#include <string>

#include <Teuchos_ParameterList.hpp>
#include <Thyra_LinearOpWithSolveFactoryBase.hpp>

#include "engine/assembly/Assembler.hpp"
#include "solvers/LinearRoute.hpp"

namespace gyrify {

// The Stratimikos parameter list (also written into the result file as provenance).
RCP<Teuchos::ParameterList> stratimikos_parameters(const Scene& scene, const Assembler& assembler);

RCP<Thyra::LinearOpWithSolveFactoryBase<double>> make_linear_solver(const Scene& scene, const Assembler& assembler);

}  // namespace gyrify
