// The scene's key table (SceneKeyTable.hpp). The meanings are those configs/README.md shows
// (tools/key_tables.py writes its key tables from `gyrify check --explain --markdown`; ctest
// repository_key_tables keeps them the same).
#include "engine/scene/SceneKeyTable.hpp"

#include <algorithm>

#include "engine/material/MaterialLaws.hpp"

namespace gyrify {

namespace {

// The member of Scene a key sets.
#define GYRIFY_SLOT(member) [](Scene& s) { return slot_of(s.member); }

struct KeyEntry {
  const char* path;
  Slot (*slot)(Scene&);
  Interval range;
  Names choices;
  const char* relation;
  const char* meaning;
  bool law_names = false;  // a `law` key: its choices are the registered material laws, when read
};

// clang-format off
const KeyEntry kKeys[] = {
    {"geometry.width", GYRIFY_SLOT(geometry.width), above(0), {}, "",
     "L_b, length of the slab along x [cm]. The system is periodic in x, so only fold wavelengths that divide L_b can form; choose L_b much larger than the wavelength (about 5.96 T0, docs/physics.md, The runs of the study) to study the homogeneous case."},
    {"geometry.height", GYRIFY_SLOT(geometry.height), above(0), {}, "> base + amplitude",
     "H, depth of the slab [cm]; the WM substrate lies below the cortex."},
    {"geometry.thickness.base", GYRIFY_SLOT(geometry.thickness.base), above(0), {}, "",
     "T0, mean cortical thickness [cm]. The study spans 0.1 to 0.5."},
    {"geometry.thickness.amplitude", GYRIFY_SLOT(geometry.thickness.amplitude), at_least(0), {}, "< base",
     "A, amplitude of the thickness modulation [cm]; 0 is the homogeneous cortex. The study spans 0 to 0.9 T0. Must stay below T0 so that T(x) > 0 everywhere."},
    {"geometry.thickness.period", GYRIFY_SLOT(geometry.thickness.period), above(0), {}, "divides width",
     "L_t, wavelength of the thickness modulation [cm]. width / period must be an integer (to 1e-9 relative) so that T is periodic with the slab. Not checked when amplitude = 0, where it has no effect."},
    {"mesh.level", GYRIFY_SLOT(mesh.level), closed(4, 24), {}, "",
     "Refinement level k: about 2^k cells in all. Used when `cells_x` and `cells_across` are 0. The study used 2^12 to 2^20 bilinear cells (the node lattices of levels 10 to 18 at the default order 2), extrapolating observables to infinite resolution. A level refines the columns first: the cells across the cortex grow only once the columns are narrower than T0 / gray_cells, so for a refinement study prefer `cells_across` (docs/accuracy.md)."},
    {"mesh.cells_x", GYRIFY_SLOT(mesh.cells_x), {}, {}, "0 or >= 4",
     "Number of cells along x, when set explicitly; 0 derives it from `cells_across` or `level`."},
    {"mesh.cells_across", GYRIFY_SLOT(mesh.cells_across), closed(0, 64), {}, "not 1",
     "Square cells, this many (k) across the thinnest cortex T0 - A, as a self-similar refinement family: the mesh of one cell across the thinnest cortex (the base map: columns at most T0 - A wide, with `columns: follow_thickness` T(x) wide in every column; about square gray cells; white cells graded by `grading` per base cell and bounded by `max_aspect`) with every cell cut into k x k, so that the mesh at 2k refines every cell of the mesh at k (in place of `gray_cells`). 0 = off; with `cells_x` it is an error. Refines both directions at once and subdivides one fixed graded map: the family to extrapolate, at the element's order (docs/accuracy.md, Self-similar refinement)."},
    {"mesh.gray_cells", GYRIFY_SLOT(mesh.gray_cells), closed(2, 64), {}, "",
     "Least number of cells across the cortex, in every column: the mesh takes max(gray_cells, ceil(T0 / dx)) of them, so that the gray cells are about square at the base thickness (dx the column width; with `columns: follow_thickness` in every column, T(x) / dx(x) being the same everywhere; `gyrify check` prints the number taken and the cells across the thinnest cortex)."},
    {"mesh.grading", GYRIFY_SLOT(mesh.grading), closed(1, 2), {}, "",
     "Ratio of the heights of successive WM cells, going down from the interface; 1 is uniform. With `cells_across`: the ratio between successive cells of the base map (one cell across the thinnest cortex), each then cut into k x k."},
    {"mesh.max_aspect", GYRIFY_SLOT(mesh.max_aspect), closed(1, 100), {}, "",
     "Upper bound on WM cell height / cell width, which stops the geometric coarsening from producing needle cells."},
    {"mesh.columns", GYRIFY_SLOT(mesh.columns), {}, {}, "",
     "`uniform`: columns of equal width L_b / nx. `follow_thickness`: column widths proportional to the local thickness T(x), so that every column has the same number of cells per local thickness and the thin cortex gets as many cells across as the thick one at a fraction of the columns (docs/accuracy.md); below the cortex the columns turn back to uniform ones with depth. With amplitude 0 both are uniform. Where the cortex thickens steeply the white rows are flattened and the columns lean less, so that no cell's corner falls below about 10 degrees (tested down to periods of 2 T0 with A = 0.95 T0)."},
    {"mesh.order", GYRIFY_SLOT(mesh.order), closed(1, 2), {}, "",
     "Element order: 1 bilinear quadrilaterals (Q1, 2 x 2 Gauss points), 2 biquadratic ones (Q2, 9 nodes, 3 x 3 Gauss points). Every other mesh key counts cells, so order 2 has the same cells with 4 times the nodes; its node lattice is that of order 1 with every cell cut into 2 x 2 (nodes on the exact interface). Order 2 converges at twice the rate on smooth states (theta_bifurcation: h^4 against h^2) and reaches the study's accuracy many times cheaper, hence the default; order 1 on the same node lattice takes `level` + 2 and twice `gray_cells` (docs/accuracy.md, Element order)."},
    {"materials.gray.E", GYRIFY_SLOT(materials.gray.E), above(0), {}, "",
     "Young modulus of the cortex (relative)."},
    {"materials.gray.nu", GYRIFY_SLOT(materials.gray.nu), closed_open(0, 0.5), {}, "",
     "Poisson ratio of the cortex. 0.5 (incompressible) is excluded: lambda diverges."},
    {"materials.gray.law", GYRIFY_SLOT(materials.gray.law), {}, {}, "",
     "The material law of the cortex: `neo_hookean` (the study's) or `mooney_rivlin` (docs/physics.md, Material laws). E and nu are its small-strain moduli whatever the law. An unknown name is refused with the list of the laws.", true},
    {"materials.white.E", GYRIFY_SLOT(materials.white.E), above(0), {}, "",
     "Young modulus of the white matter (relative)."},
    {"materials.white.nu", GYRIFY_SLOT(materials.white.nu), closed_open(0, 0.5), {}, "",
     "Poisson ratio of the white matter."},
    {"materials.white.law", GYRIFY_SLOT(materials.white.law), {}, {}, "",
     "The material law of the white matter, as `gray.law`.", true},
    {"growth.start", GYRIFY_SLOT(growth.start), above(0), {}, "",
     "Initial growth theta (1 = ungrown reference)."},
    {"growth.stop", GYRIFY_SLOT(growth.stop), above(0), {}, ">= start",
     "Final growth theta_max."},
    {"growth.step", GYRIFY_SLOT(growth.step), above(0), {}, "",
     "Growth increment per step."},
    {"growth.min_step", GYRIFY_SLOT(growth.min_step), above(0), {}, "<= step",
     "Smallest increment tried when steps are cut after a failed solve."},
    {"growth.max_step", GYRIFY_SLOT(growth.max_step), at_least(0), {}, "0 or >= step, a multiple of step",
     "Largest increment on the stable branch before theta_c; 0 (the study's fixed schedule) is `step`. Each step that Newton alone converges to a state whose tangent stiffness is positive definite (the inertia of its factorisation: the direct route only) doubles the next increment, up to this; a step that needs the energy descent, a cut, or theta_c reached returns to `step`, so that the onset and what follows are grown as without it. Steps land on the grid start + k step. For onset studies and phase maps (docs/physics.md, Solving a growth step)."},
    {"growth.stop_after_onset", GYRIFY_SLOT(growth.stop_after_onset), at_least(0), {}, "",
     "End the run this many accepted steps after theta_c is reached (0: always run to `stop`). The run still ends at `stop` if theta_c is never reached. For onset studies and phase maps, which need theta_c and the first folds only. Needs `curvature` in `observables.compute`."},
    {"growth.predictor", GYRIFY_SLOT(growth.predictor), {}, {}, "",
     "Start of each step's Newton iterations: `secant` extrapolates the last two accepted states linearly in theta to the new growth, and keeps the extrapolation only if it lowers the residual there; `none` starts from the last accepted state."},
    {"growth.across_ratio", GYRIFY_SLOT(growth.across_ratio), closed(0, 10), {}, "",
     "r: the cortex also grows across its thickness, by 1 + r (theta(x) - 1), F_g = diag(theta(x), 1 + r (theta(x) - 1)); 0 is the study's tangential growth, 1 isotropic growth (docs/physics.md, Material and growth)."},
    {"growth.white_fraction", GYRIFY_SLOT(growth.white_fraction), closed(0, 1), {}, "",
     "w: the white matter grows by the fraction w of the cortex's growth, g = 1 + w (theta(x) - 1) in place of theta(x) (with the same across_ratio); 0 is the study's ungrown substrate."},
    {"growth.field.amplitude", GYRIFY_SLOT(growth.field.amplitude), open_open(-1, 1), {}, "",
     "B: the growth varies along the slab, theta(x) = 1 + (theta - 1)(1 + B sin(2 pi x / period)); 0 is the study's uniform growth. theta stays the model's growth parameter (the schedule, theta_c and the results are in theta)."},
    {"growth.field.period", GYRIFY_SLOT(growth.field.period), above(0), {}, "divides width",
     "L_g, wavelength of the growth field [cm]. width / period must be an integer when amplitude is not 0 (so that the growth is periodic with the slab). x = 0 is where the cortex's thickness T(x) crosses T0 going up: the same phase for B > 0 puts the growth maximum over the thickness maximum, B < 0 in antiphase."},
    {"effects.noise.enabled", GYRIFY_SLOT(effects.noise.enabled), {}, {}, "",
     "Apply the perturbation. Without it the flat state stays a (non-generic) equilibrium past the instability."},
    {"effects.noise.kind", GYRIFY_SLOT(effects.noise.kind), {}, {}, "",
     "`nodal`: one random force per GM node (the study's perturbation; it changes with the mesh). `band_limited`: a random force density made of the Fourier modes of wavelength >= `min_wavelength` x (base - amplitude), the same field on every mesh."},
    {"effects.noise.amplitude", GYRIFY_SLOT(effects.noise.amplitude), at_least(0), {}, "",
     "a, relative amplitude of the forces (0.07 is the study's). The study found no significant change when a was doubled or halved; that holds only for a small a: the scenes of configs/paper/ use `band_limited` at 5e-5 (1e-3 for the homogeneous one), under which theta_c changes by at most 0.005 between seeds and over a/2 to 2a (docs/perturbation.md)."},
    {"effects.noise.min_wavelength", GYRIFY_SLOT(effects.noise.min_wavelength), above(0), {}, "",
     "`band_limited` only: the shortest wavelength of the field, in units of the thinnest cortex base - amplitude (the folds' wavelength is about 6 T). It sets the number of modes, M = floor(width / (min_wavelength (base - amplitude))), at most 65536."},
    {"effects.noise.seed", GYRIFY_SLOT(effects.noise.seed), {}, {}, "[0, 2^64 - 1]",
     "Seed of the random field; repeat runs with other seeds to check robustness (the study used 3)."},
    {"effects.noise.redraw_each_step", GYRIFY_SLOT(effects.noise.redraw_each_step), {}, {}, "",
     "Draw a new field at every growth step instead of once per run. Off by default: a field redrawn at every step was found to be the main obstacle to following the folds past onset."},
    {"effects.contact.enabled", GYRIFY_SLOT(effects.contact.enabled), {}, {}, "",
     "Resolve self-contact. Needed as soon as folds close (a few steps past the onset at E_GM/E_WM = 3)."},
    {"effects.contact.distance", GYRIFY_SLOT(effects.contact.distance), open_open(0, 1), {}, "",
     "Activation distance d_hat as a fraction of the cell width L_b / nx (of the narrowest column when the columns follow the thickness), for either element order (`mesh.order: 2` has two surface segments per cell): the closest the walls of a closed sulcus come is a fraction of it."},
    {"effects.contact.stiffness", GYRIFY_SLOT(effects.contact.stiffness), above(0), {}, "",
     "Dimensionless strength of the barrier."},
    {"solver.newton.abs_tolerance", GYRIFY_SLOT(solver.newton.abs_tolerance), above(0), {}, "",
     "Convergence when the 2-norm of the residual R (unscaled) is below this times E_GM T0 (force per unit depth: E_GM times the cortical thickness). Either test suffices."},
    {"solver.newton.rel_tolerance", GYRIFY_SLOT(solver.newton.rel_tolerance), above(0), {}, "",
     "Convergence when the residual norm has dropped by this factor relative to the start of the step."},
    {"solver.newton.max_iterations", GYRIFY_SLOT(solver.newton.max_iterations), at_least(1), {}, "",
     "Newton iterations before the step counts as failed."},
    {"solver.newton.line_search", GYRIFY_SLOT(solver.newton.line_search), {}, {}, "",
     "Step-length rule along the Newton direction: backtracking, polynomial (interpolating) line search, or always the full Newton step."},
    {"solver.newton.descent", GYRIFY_SLOT(solver.newton.descent), {}, {}, "",
     "When line-search Newton fails, retry the step with an energy descent, which can reach an equilibrium where Newton diverges (typically at a snap-through): on the direct route the inertia-shifted Newton descent, entered as soon as a factored tangent is indefinite; on the Krylov route pseudo-transient continuation, after two step cuts (docs/solver.md). The steps it converged are flagged in `/steps/converged_by_descent`, its iterations counted in `/steps/descent_iterations`. Formerly `pseudo_transient`, a name still read."},
    {"solver.newton.descent_max_iterations", GYRIFY_SLOT(solver.newton.descent_max_iterations), at_least(1), {}, "",
     "Iteration limit of that descent in one attempt at a step. When a descent stops at it (still lowering the energy) and the step fails, the step's retry with a cut increment gets twice the limit, up to 8 times it (docs/stability.md, The shipped scenes at order 2). Formerly `pseudo_transient_max_iterations`, a name still read."},
    {"solver.linear.method", GYRIFY_SLOT(solver.linear.method), {}, {}, "",
     "`direct`: sparse L D L^T factorisation with MUMPS (symmetric indefinite, any number of ranks), which also counts the tangent's negative eigenvalues (`/steps/negative_eigenvalues`, theta_bifurcation by inertia, the descent across snap-throughs). `gmres` / `cg`: Krylov method preconditioned by multigrid (`solver.multigrid`); cg needs a positive definite tangent, which fails near and past the buckling point. `auto` picks direct up to 500 000 unknowns and gmres above (docs/performance.md: direct was the faster at every size measured, up to 493 000 unknowns). The settings below apply to the Krylov route only."},
    {"solver.linear.tolerance", GYRIFY_SLOT(solver.linear.tolerance), open_open(0, 1), {}, "",
     "Relative residual reduction of the linear solve (the inexact-Newton forcing term)."},
    {"solver.linear.max_iterations", GYRIFY_SLOT(solver.linear.max_iterations), at_least(1), {}, "",
     "Krylov iterations per linear solve."},
    {"solver.linear.restart", GYRIFY_SLOT(solver.linear.restart), at_least(1), {}, "",
     "GMRES restart length (Krylov subspace size); unused by cg."},
    {"solver.multigrid.smoother", GYRIFY_SLOT(solver.multigrid.smoother), {}, {}, "",
     "Smoother on each level: symmetric Gauss-Seidel (on several ranks: Gauss-Seidel within each rank), Chebyshev polynomial, or Jacobi. sgs needs about half the Krylov iterations of chebyshev past the folding onset (docs/multigrid.md)."},
    {"solver.multigrid.smoother_sweeps", GYRIFY_SLOT(solver.multigrid.smoother_sweeps), at_least(1), {}, "",
     "Number of relaxation sweeps for sgs and jacobi, or Chebyshev polynomial degree."},
    {"solver.multigrid.drop_tolerance", GYRIFY_SLOT(solver.multigrid.drop_tolerance), closed_open(0, 1), {}, "",
     "Aggregation drop tolerance: weak couplings below it are ignored when forming aggregates. This matters on graded, anisotropic cells; 0 keeps all couplings."},
    {"solver.multigrid.drop_scheme", GYRIFY_SLOT(solver.multigrid.drop_scheme), {}, {}, "",
     "How coupling strength is measured: from node distances (usually more robust on stretched cells) or from matrix entries."},
    {"solver.multigrid.coarse_max_size", GYRIFY_SLOT(solver.multigrid.coarse_max_size), at_least(1), {}, "",
     "Coarsening stops once a level has at most this many unknowns; that level goes to the coarse solver."},
    {"solver.multigrid.max_levels", GYRIFY_SLOT(solver.multigrid.max_levels), at_least(1), {}, "",
     "Maximum number of multigrid levels."},
    {"solver.multigrid.reuse", GYRIFY_SLOT(solver.multigrid.reuse), {}, {}, "",
     "Reuse of the multigrid set-up across the Newton systems of one solve: `tP` keeps the aggregates and the tentative prolongator of the first system (MueLu recomputes the prolongator smoothing and the coarse operators), `none` rebuilds everything at every Newton iteration. Measured in docs/performance.md."},
    {"solver.branch_switching", GYRIFY_SLOT(solver.branch_switching), {}, {}, "",
     "After each accepted step, test the tangent stiffness for a negative eigenvalue (Anasazi, as for theta_bifurcation) and, when there is one, push the state along that unstable mode and let the energy descend (the descent stage, then Newton) to the stable branch. Meant for perfect scenes (noise off, uniform cortex), which otherwise follow the unstable flat branch past the bifurcation. Each test costs an eigenvalue solve (tens of linear solves); the tests stop after the first switch. docs/stability.md."},
    {"output.fields_every", GYRIFY_SLOT(output.fields_every), at_least(0), {}, "",
     "Store the displacement field and the stress fields (docs/observables.md, Stress fields) every N accepted growth steps; 0 stores the last step only. Observables (docs/physics.md, What is measured) are recorded at every step regardless."},
    {"output.checkpoint_every", GYRIFY_SLOT(output.checkpoint_every), at_least(0), {}, "",
     "Write `OUT.h5.checkpoint` every N accepted growth steps (and always on SIGTERM, SIGUSR1 or SIGINT); `gyrify run --resume` continues from it to the same result as an uninterrupted run (docs/sweeps.md). 0: only on a signal."},
    {"observables.compute", GYRIFY_SLOT(observables.compute), {}, ObservablesSpec::all(), "",
     "The observable groups to compute; a group not listed is never computed (and costs nothing). `curvature`: /steps/mean_sq_curvature and theta_c. `thickness`: /steps/{mean,sulcal,gyral}_thickness. `spectrum`: /steps/{mean_wavenumber,mean_wavelength} and /fields/spectrum. `self_intersections`: /steps/self_intersections. `folds`: /steps/folds, the number of sulci (minima of the top surface deeper than the crests on either side by a tenth of its height range and by a quarter of the mean cortical thickness). `bifurcation`: theta_bifurcation, from a second, noise-free continuation of the unfolded branch, and its critical mode (/bifurcation/mode, theta_bifurcation_eigenvalue, theta_bifurcation_wavelength; docs/observables.md); the costliest group. Example: `compute: [curvature, spectrum]`."},
    {"observables.curvature_threshold", GYRIFY_SLOT(observables.curvature_threshold), above(0), {}, "",
     "theta_c is the growth at which the mean squared curvature <C^2> of the top surface first reaches this value (cm^-2), interpolated between steps (`onset_interpolation`). The study found the same picture for thresholds 1 to 3."},
    {"observables.onset_interpolation", GYRIFY_SLOT(observables.onset_interpolation), {}, {}, "",
     "How theta_c is placed between the step before the threshold and the step that reaches it. `linear`: linearly in <C^2> (the study's). `geometric`: linearly in log <C^2>, exact for a <C^2> that grows exponentially between the two steps; where <C^2> shoots up over a few steps (a snap, an uneven cortex) linear interpolation puts theta_c early by a fraction of the step, and geometric removes most of that (docs/accuracy.md, The increment and theta_c)."},
    {"observables.bifurcation_tolerance", GYRIFY_SLOT(observables.bifurcation_tolerance), closed(1e-9, 0.05), {}, "",
     "The width in theta of the final bracket of theta_bifurcation: the loss of positive definiteness of the unfolded branch's tangent is bisected down to it, each bisection one Newton solve and one probe (on the direct route one factorisation, whose inertia counts the negative eigenvalues). The default lies well below the discretisation error of the finest meshes a refinement study uses (at 16 cells across the cortex theta_bifurcation is still about 0.3 % of theta - 1, some 1e-3, from its limit), so that an extrapolation over meshes sees the mesh, not the bracket; theta_bifurcation is the bracket's midpoint, within half of it."},
    {"observables.onset_bracket", GYRIFY_SLOT(observables.onset_bracket), closed(0, 0.05), {}, "",
     "The width in theta of theta_c's final bracket. The step in which <C^2> first reaches the threshold is re-solved from the last state below it by bisection (each trial one Newton solve from the bracket's lower end, the stored steps unchanged) until the bracket is this narrow; theta_c is interpolated inside it (`onset_interpolation`) and written with the bracket (`theta_c_low`, `theta_c_high`) and the value between the stored steps (`theta_c_between_steps`). At the onset <C^2> often jumps by ten times within one step (a snap), so between the steps theta_c is known only to the growth step; the default, 1e-3, locates it to +-0.0005 with about four extra solves. 0: theta_c between the stored steps only."},
};
// clang-format on

#undef GYRIFY_SLOT

Names material_law_list() {
  Names names;
  for (const MaterialLawEntry& law : material_laws()) names.push_back(law.name);
  return names;
}

// The parameters of every registered law, `<layer>.<law>.<parameter>`, inserted after the
// layer's `law` key (a block's keys stay contiguous), each slot filled with its default.
void add_law_parameter_keys(const std::string& layer, LayerMaterial& m, std::vector<SceneKey>& keys) {
  std::vector<SceneKey> added;
  for (const MaterialLawEntry& law : material_laws())
    for (const LawParameter& p : law.parameters) {
      double& slot = m.parameters[law.name].try_emplace(p.name, p.value).first->second;
      added.push_back({layer + "." + law.name + "." + p.name,
                       &slot,
                       closed(p.lo, p.hi),
                       {},
                       p.relation,
                       "`" + law.name + "` only: " + p.meaning});
    }
  auto at = std::find_if(keys.begin(), keys.end(), [&](const SceneKey& k) { return k.path == layer + ".law"; });
  keys.insert(at + 1, added.begin(), added.end());
}

// The names a key may take: a law key's from the registry, an enum's from Scene.hpp.
Names choices_of(const KeyEntry& k, const Slot& slot) {
  if (k.law_names) return material_law_list();
  if (const auto* choice = std::get_if<ChoiceSlot>(&slot)) return Names(choice->names, choice->names + choice->count);
  return k.choices;
}

}  // namespace

std::vector<SceneKey> scene_key_table(Scene& s) {
  std::vector<SceneKey> keys;
  for (const KeyEntry& k : kKeys) {
    const Slot slot = k.slot(s);
    keys.push_back({k.path, slot, k.range, choices_of(k, slot), k.relation, k.meaning});
  }
  add_law_parameter_keys("materials.gray", s.materials.gray, keys);
  add_law_parameter_keys("materials.white", s.materials.white, keys);
  return keys;
}

}  // namespace gyrify
