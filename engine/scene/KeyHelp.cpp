// What every scene key means, for `gyrify check --explain KEY`: the "meaning" column of the key
// tables of configs/README.md, word for word (ctest repository_key_help keeps the two the same;
// the type, default and allowed values come from the key table itself, engine/scene/SceneLoader.cpp).
#include "engine/scene/KeyHelp.hpp"

namespace gyrify {

namespace {

struct KeyHelp {
  const char* path;
  const char* meaning;
};

// clang-format off
constexpr KeyHelp kKeyHelp[] = {
    {"geometry.width",
     "L_b, length of the slab along x [cm]. The system is periodic in x, so only fold wavelengths that divide L_b can form; choose L_b much larger than the wavelength (about 5.96 T0, docs/physics.md, The runs of the study) to study the homogeneous case."},
    {"geometry.height",
     "H, depth of the slab [cm]; the WM substrate lies below the cortex."},
    {"geometry.thickness.base",
     "T0, mean cortical thickness [cm]. The study spans 0.1 to 0.5."},
    {"geometry.thickness.amplitude",
     "A, amplitude of the thickness modulation [cm]; 0 is the homogeneous cortex. The study spans 0 to 0.9 T0. Must stay below T0 so that T(x) > 0 everywhere."},
    {"geometry.thickness.period",
     "L_t, wavelength of the thickness modulation [cm]. width / period must be an integer (to 1e-9 relative) so that T is periodic with the slab. Not checked when amplitude = 0, where it has no effect."},
    {"mesh.level",
     "Refinement level k: about 2^k cells in all. Used when `cells_x` and `cells_across` are 0. The study used 2^12 to 2^20 cells, extrapolating observables to infinite resolution. A level refines the columns first: the cells across the cortex grow only once the columns are narrower than T0 / gray_cells, so for a refinement study prefer `cells_across` (docs/accuracy.md)."},
    {"mesh.cells_x",
     "Number of cells along x, when set explicitly; 0 derives it from `cells_across` or `level`."},
    {"mesh.cells_across",
     "Square cells, this many (k) across the thinnest cortex T0 - A, as a self-similar refinement family: the mesh of one cell across the thinnest cortex (the base map: columns at most T0 - A wide, with `columns: follow_thickness` T(x) wide in every column; about square gray cells; white cells graded by `grading` per base cell and bounded by `max_aspect`) with every cell cut into k x k, so that the mesh at 2k refines every cell of the mesh at k (in place of `gray_cells`). 0 = off; with `cells_x` it is an error. Refines both directions at once and subdivides one fixed graded map: the family to extrapolate, at the element's order (docs/accuracy.md, Self-similar refinement)."},
    {"mesh.gray_cells",
     "Least number of cells across the cortex, in every column: the mesh takes max(gray_cells, ceil(T0 / dx)) of them, so that the gray cells are about square at the base thickness (dx the column width; with `columns: follow_thickness` in every column, T(x) / dx(x) being the same everywhere; `gyrify check` prints the number taken and the cells across the thinnest cortex)."},
    {"mesh.grading",
     "Ratio of the heights of successive WM cells, going down from the interface; 1 is uniform. With `cells_across`: the ratio between successive cells of the base map (one cell across the thinnest cortex), each then cut into k x k."},
    {"mesh.max_aspect",
     "Upper bound on WM cell height / cell width, which stops the geometric coarsening from producing needle cells."},
    {"mesh.columns",
     "`uniform`: columns of equal width L_b / nx. `follow_thickness`: column widths proportional to the local thickness T(x), so that every column has the same number of cells per local thickness and the thin cortex gets as many cells across as the thick one at a fraction of the columns (docs/accuracy.md); below the cortex the columns turn back to uniform ones with depth. With amplitude 0 both are uniform. Where the cortex thickens steeply the white rows are flattened and the columns lean less, so that no cell's corner falls below about 10 degrees (tested down to periods of 2 T0 with A = 0.95 T0)."},
    {"materials.gray.E",
     "Young modulus of the cortex (relative)."},
    {"materials.gray.nu",
     "Poisson ratio of the cortex. 0.5 (incompressible) is excluded: lambda diverges."},
    {"materials.white.E",
     "Young modulus of the white matter (relative)."},
    {"materials.white.nu",
     "Poisson ratio of the white matter."},
    {"growth.start",
     "Initial growth theta (1 = ungrown reference)."},
    {"growth.stop",
     "Final growth theta_max."},
    {"growth.step",
     "Growth increment per step."},
    {"growth.min_step",
     "Smallest increment tried when steps are cut after a failed solve."},
    {"growth.predictor",
     "Start of each step's Newton iterations: `secant` extrapolates the last two accepted states linearly in theta to the new growth, and keeps the extrapolation only if it lowers the residual there; `none` starts from the last accepted state."},
    {"growth.stop_after_onset",
     "End the run this many accepted steps after theta_c is reached (0: always run to `stop`). The run still ends at `stop` if theta_c is never reached. For onset studies and phase maps, which need theta_c and the first folds only. Needs `curvature` in `observables.compute`."},
    {"effects.noise.enabled",
     "Apply the perturbation. Without it the flat state stays a (non-generic) equilibrium past the instability."},
    {"effects.noise.kind",
     "`nodal`: one random force per GM node (the study's perturbation; it changes with the mesh). `band_limited`: a random force density made of the Fourier modes of wavelength >= `min_wavelength` x (base - amplitude), the same field on every mesh."},
    {"effects.noise.amplitude",
     "a, relative amplitude of the forces (0.07 is the study's). The study found no significant change when a was doubled or halved; that holds only for a small a: the scenes of configs/paper/ use `band_limited` at 5e-5 (1e-3 for the homogeneous one), under which theta_c changes by at most 0.005 between seeds and over a/2 to 2a (docs/perturbation.md)."},
    {"effects.noise.min_wavelength",
     "`band_limited` only: the shortest wavelength of the field, in units of the thinnest cortex base - amplitude (the folds' wavelength is about 6 T). It sets the number of modes, M = floor(width / (min_wavelength (base - amplitude))), at most 65536."},
    {"effects.noise.seed",
     "Seed of the random field; repeat runs with other seeds to check robustness (the study used 3)."},
    {"effects.noise.redraw_each_step",
     "Draw a new field at every growth step instead of once per run. Off by default: a field redrawn at every step was found to be the main obstacle to following the folds past onset."},
    {"effects.contact.enabled",
     "Resolve self-contact. Needed as soon as folds close (a few steps past the onset at E_GM/E_WM = 3)."},
    {"effects.contact.distance",
     "Activation distance d_hat as a fraction of the cell width L_b / nx (of the narrowest column when the columns follow the thickness): the closest the walls of a closed sulcus come is a fraction of it."},
    {"effects.contact.stiffness",
     "Dimensionless strength of the barrier."},
    {"solver.newton.abs_tolerance",
     "Convergence when the 2-norm of the residual R (unscaled) is below this times E_GM T0 (force per unit depth: E_GM times the cortical thickness). Either test suffices."},
    {"solver.newton.rel_tolerance",
     "Convergence when the residual norm has dropped by this factor relative to the start of the step."},
    {"solver.newton.max_iterations",
     "Newton iterations before the step counts as failed."},
    {"solver.newton.line_search",
     "Step-length rule along the Newton direction: backtracking, polynomial (interpolating) line search, or always the full Newton step."},
    {"solver.newton.pseudo_transient",
     "When line-search Newton fails, retry the step with an energy descent, which can reach an equilibrium where Newton diverges (typically at a snap-through): on the direct route the inertia-shifted Newton descent, entered as soon as a factored tangent is indefinite; on the Krylov route pseudo-transient continuation, after two step cuts (docs/solver.md)."},
    {"solver.newton.pseudo_transient_max_iterations",
     "Iteration limit of that descent."},
    {"solver.linear.method",
     "`direct`: sparse L D L^T factorisation with MUMPS (symmetric indefinite, any number of ranks), which also counts the tangent's negative eigenvalues (`/steps/negative_eigenvalues`, theta_bifurcation by inertia, the descent across snap-throughs). `gmres` / `cg`: Krylov method preconditioned by multigrid (`solver.multigrid`); cg needs a positive definite tangent, which fails near and past the buckling point. `auto` picks direct up to 500 000 unknowns and gmres above (docs/performance.md: direct was the faster at every size measured, up to 493 000 unknowns). The settings below apply to the Krylov route only."},
    {"solver.linear.tolerance",
     "Relative residual reduction of the linear solve (the inexact-Newton forcing term)."},
    {"solver.linear.max_iterations",
     "Krylov iterations per linear solve."},
    {"solver.linear.restart",
     "GMRES restart length (Krylov subspace size); unused by cg."},
    {"solver.multigrid.smoother",
     "Smoother on each level: symmetric Gauss-Seidel (on several ranks: Gauss-Seidel within each rank), Chebyshev polynomial, or Jacobi. sgs needs about half the Krylov iterations of chebyshev past the folding onset (docs/multigrid.md)."},
    {"solver.multigrid.smoother_sweeps",
     "Number of relaxation sweeps for sgs and jacobi, or Chebyshev polynomial degree."},
    {"solver.multigrid.reuse",
     "Reuse of the multigrid set-up across the Newton systems of one solve: `tP` keeps the aggregates and the tentative prolongator of the first system (MueLu recomputes the prolongator smoothing and the coarse operators), `none` rebuilds everything at every Newton iteration. Measured in docs/performance.md."},
    {"solver.multigrid.drop_tolerance",
     "Aggregation drop tolerance: weak couplings below it are ignored when forming aggregates. This matters on graded, anisotropic cells; 0 keeps all couplings."},
    {"solver.multigrid.drop_scheme",
     "How coupling strength is measured: from node distances (usually more robust on stretched cells) or from matrix entries."},
    {"solver.multigrid.coarse_max_size",
     "Coarsening stops once a level has at most this many unknowns; that level goes to the coarse solver."},
    {"solver.multigrid.max_levels",
     "Maximum number of multigrid levels."},
    {"solver.branch_switching",
     "After each accepted step, test the tangent stiffness for a negative eigenvalue (Anasazi, as for theta_bifurcation) and, when there is one, push the state along that unstable mode and let the energy descend (pseudo-transient stage, then Newton) to the stable branch. Meant for perfect scenes (noise off, uniform cortex), which otherwise follow the unstable flat branch past the bifurcation. Each test costs an eigenvalue solve (tens of linear solves); the tests stop after the first switch. docs/stability.md."},
    {"output.fields_every",
     "Store the displacement field and the stress fields (docs/observables.md, Stress fields) every N accepted growth steps; 0 stores the last step only. Observables (docs/physics.md, What is measured) are recorded at every step regardless."},
    {"output.checkpoint_every",
     "Write `OUT.h5.checkpoint` every N accepted growth steps (and always on SIGTERM, SIGUSR1 or SIGINT); `gyrify run --resume` continues from it to the same result as an uninterrupted run (docs/sweeps.md). 0: only on a signal."},
    {"observables.compute",
     "The observable groups to compute; a group not listed is never computed (and costs nothing). `curvature`: /steps/mean_sq_curvature and theta_c. `thickness`: /steps/{mean,sulcal,gyral}_thickness. `spectrum`: /steps/{mean_wavenumber,mean_wavelength} and /fields/spectrum. `self_intersections`: /steps/self_intersections. `folds`: /steps/folds, the number of sulci (minima of the top surface deeper than the crests on either side by a tenth of its height range and by a quarter of the mean cortical thickness). `bifurcation`: theta_bifurcation, from a second, noise-free continuation of the unfolded branch, and its critical mode (/bifurcation/mode, theta_bifurcation_eigenvalue, theta_bifurcation_wavelength; docs/observables.md); the costliest group. Example: `compute: [curvature, spectrum]`."},
    {"observables.curvature_threshold",
     "theta_c is the growth at which the mean squared curvature <C^2> of the top surface first reaches this value (cm^-2), interpolated between steps (`onset_interpolation`). The study found the same picture for thresholds 1 to 3."},
    {"observables.onset_interpolation",
     "How theta_c is placed between the step before the threshold and the step that reaches it. `linear`: linearly in <C^2> (the study's). `geometric`: linearly in log <C^2>, exact for a <C^2> that grows exponentially between the two steps; where <C^2> shoots up over a few steps (a snap, an uneven cortex) linear interpolation puts theta_c early by a fraction of the step, and geometric removes most of that (docs/accuracy.md, The increment and theta_c)."},
    {"observables.onset_bracket",
     "The width in theta of theta_c's final bracket. The step in which <C^2> first reaches the threshold is re-solved from the last state below it by bisection (each trial one Newton solve from the bracket's lower end, the stored steps unchanged) until the bracket is this narrow; theta_c is interpolated inside it (`onset_interpolation`) and written with the bracket (`theta_c_low`, `theta_c_high`) and the value between the stored steps (`theta_c_between_steps`). At the onset <C^2> often jumps by ten times within one step (a snap), so between the steps theta_c is known only to the growth step; the default, 1e-3, locates it to +-0.0005 with about four extra solves. 0: theta_c between the stored steps only."},
    {"observables.bifurcation_tolerance",
     "The width in theta of the final bracket of theta_bifurcation: the loss of positive definiteness of the unfolded branch's tangent is bisected down to it, each bisection one Newton solve and one probe (on the direct route one factorisation, whose inertia counts the negative eigenvalues). The default lies well below the discretisation error of the finest meshes a refinement study uses (at 16 cells across the cortex theta_bifurcation is still about 0.3 % of theta - 1, some 1e-3, from its limit), so that an extrapolation over meshes sees the mesh, not the bracket; theta_bifurcation is the bracket's midpoint, within half of it."},
};
// clang-format on

}  // namespace

const char* key_help(const std::string& path) {
  for (const KeyHelp& k : kKeyHelp)
    if (path == k.path) return k.meaning;
  return nullptr;
}

}  // namespace gyrify
