// The names of everything gyrify writes for others to read: the datasets and attributes of a
// run's result file and of a sweep's phase map, the run statuses, the sweep point states and the
// process exit codes. This is the one place they are spelled in C++; tools/gyrify_result.py is
// its Python twin (tests/repository/check_repository.py checks that the two agree and that no
// other source spells a name). The meaning of each entry is in docs/observables.md (result file)
// and docs/phase_map.md (phase map); engine/io/ResultFile.hpp says how they are laid out.
// Plain constants: no HDF5, no Trilinos.
#pragma once

#include <string>

namespace gyrify::schema {

// ---- the result file of one run ----------------------------------------------------------------
namespace dataset {
inline constexpr char scene[] = "/scene";    // resolved scene (YAML text)
inline constexpr char status[] = "/status";  // the run status (below)
inline constexpr char mesh[] = "/mesh";
inline constexpr char mesh_nodes[] = "/mesh/nodes";
inline constexpr char mesh_cells[] = "/mesh/cells";
inline constexpr char mesh_region[] = "/mesh/region";
inline constexpr char steps[] = "/steps";  // one series per step name (namespace step)
inline constexpr char fields[] = "/fields";
inline constexpr char field_theta[] = "/fields/theta";
inline constexpr char field_displacement[] = "/fields/displacement";
inline constexpr char field_spectrum[] = "/fields/spectrum";
// The stress state of every cell at each stored field, at the cell's centre (docs/observables.md,
// Stress fields): [n_stored][n_cells][4] sigma_xx, sigma_yy, sigma_xy, sigma_zz; the others
// [n_stored][n_cells].
inline constexpr char field_cauchy_stress[] = "/fields/cauchy_stress";
inline constexpr char field_pressure[] = "/fields/pressure";
inline constexpr char field_von_mises[] = "/fields/von_mises";
inline constexpr char field_elastic_J[] = "/fields/elastic_J";
inline constexpr char field_growth[] = "/fields/growth";
inline constexpr char bifurcation[] = "/bifurcation";
inline constexpr char bifurcation_theta[] = "/bifurcation/theta";
inline constexpr char bifurcation_negative_eigenvalue[] = "/bifurcation/negative_eigenvalue";
inline constexpr char bifurcation_negative_eigenvalue_count[] = "/bifurcation/negative_eigenvalue_count";
// [n_nodes][2] the critical mode at theta_bifurcation (docs/observables.md, The critical mode):
// the eigenvector of (K, M) whose eigenvalue just crossed zero, max |v_y| on the top surface 1.
inline constexpr char bifurcation_mode[] = "/bifurcation/mode";
inline constexpr char newton[] = "/newton";
inline constexpr char newton_step[] = "/newton/step";
inline constexpr char newton_iteration[] = "/newton/iteration";
inline constexpr char newton_residual[] = "/newton/residual";
inline constexpr char timings[] = "/timings";  // one dataset per timing name (namespace timing)
inline constexpr char checkpoint[] = "/checkpoint";
inline constexpr char checkpoint_displacement[] = "/checkpoint/displacement";
inline constexpr char checkpoint_spectrum[] = "/checkpoint/spectrum";
inline constexpr char checkpoint_previous_displacement[] = "/checkpoint/previous_displacement";
// The view file "<stem>.viz.h5" for ParaView (engine/io/XdmfIndex.hpp), written once the result
// is finished: the seam-cut mesh (engine/mesh/SeamView.hpp) and one dataset per stored field in
// each group (view_field_path).
inline constexpr char view[] = "/viz";
inline constexpr char view_cells[] = "/viz/cells";                // [n_cells][4]
inline constexpr char view_region[] = "/viz/region";              // [n_cells] 0 white, 1 gray matter
inline constexpr char view_points[] = "/viz/points";              // <k>: [n_view_nodes][2] deformed positions
inline constexpr char view_displacement[] = "/viz/displacement";  // <k>: [n_view_nodes][2]
// <k>: [n_cells][6] sigma_xx, sigma_yy, sigma_zz, sigma_xy, 0, 0 (a symmetric tensor in VTK's order)
inline constexpr char view_cauchy_stress[] = "/viz/cauchy_stress";
inline constexpr char view_pressure[] = "/viz/pressure";  // <k>: [n_cells], and so on
inline constexpr char view_von_mises[] = "/viz/von_mises";
inline constexpr char view_elastic_J[] = "/viz/elastic_J";
inline constexpr char view_growth[] = "/viz/growth";
// With a critical mode in the result: the mode at each view node, [n_view_nodes][2] (one dataset,
// not one per stored field).
inline constexpr char view_mode[] = "/viz/critical_mode";
}  // namespace dataset

// The series under /steps/, one value per accepted growth step.
namespace step {
inline constexpr char theta[] = "theta";
inline constexpr char increment[] = "increment";
inline constexpr char newton_iterations[] = "newton_iterations";
inline constexpr char linear_iterations[] = "linear_iterations";
inline constexpr char descent_iterations[] = "descent_iterations";
inline constexpr char converged_by_descent[] = "converged_by_descent";
inline constexpr char cuts[] = "cuts";
inline constexpr char wall_seconds[] = "wall_seconds";
inline constexpr char residual_norm[] = "residual_norm";
inline constexpr char energy[] = "energy";
inline constexpr char min_det_F[] = "min_det_F";
inline constexpr char negative_eigenvalues[] = "negative_eigenvalues";
inline constexpr char active_contacts[] = "active_contacts";  // with contact on
// with solver.branch_switching
inline constexpr char stability_tested[] = "stability_tested";
inline constexpr char negative_eigenvalue[] = "negative_eigenvalue";
inline constexpr char branch_switched[] = "branch_switched";
// the observables of the top surface (observables.compute)
inline constexpr char contour_length[] = "contour_length";
inline constexpr char mean_sq_curvature[] = "mean_sq_curvature";
inline constexpr char mean_thickness[] = "mean_thickness";
inline constexpr char sulcal_thickness[] = "sulcal_thickness";
inline constexpr char gyral_thickness[] = "gyral_thickness";
inline constexpr char mean_wavenumber[] = "mean_wavenumber";
inline constexpr char mean_wavelength[] = "mean_wavelength";
inline constexpr char self_intersections[] = "self_intersections";
inline constexpr char folds[] = "folds";
}  // namespace step

// "/steps/<name>"
inline std::string step_path(const std::string& name) { return std::string(dataset::steps) + "/" + name; }
// "/viz/points/000012": the dataset of stored field k in a view group.
std::string view_field_path(const char* group, std::size_t k);

// Attributes on the root group.
namespace attribute {
// provenance (strings)
inline constexpr char program[] = "program";
inline constexpr char git_hash[] = "git_hash";
inline constexpr char build_type[] = "build_type";
inline constexpr char ranks[] = "ranks";
inline constexpr char date[] = "date";
inline constexpr char host[] = "host";
inline constexpr char scene_hash[] = "scene_hash";
inline constexpr char scene_path[] = "scene_path";
inline constexpr char scene_source[] = "scene_source";
inline constexpr char seed[] = "seed";
inline constexpr char initial_state[] = "initial_state";
inline constexpr char terms[] = "terms";
inline constexpr char linear_route[] = "linear_route";
inline constexpr char resumed_at[] = "resumed_at";
inline constexpr char sweep_path[] = "sweep_path";  // a sweep point's run (also on a phase map)
inline constexpr char sweep_index[] = "sweep_index";
inline constexpr char sweep_parameters[] = "sweep_parameters";
// the run's outcome
inline constexpr char theta_c[] = "theta_c";
inline constexpr char theta_c_reason[] = "theta_c_reason";
// theta_c's final bracket: <C^2> below the threshold at theta_c_low, at or above it at
// theta_c_high (the crossing step re-solved, solvers/run/OnsetBracket.hpp); NaN when not bracketed
inline constexpr char theta_c_low[] = "theta_c_low";
inline constexpr char theta_c_high[] = "theta_c_high";
inline constexpr char theta_c_between_steps[] = "theta_c_between_steps";  // interpolated between the stored steps
inline constexpr char theta_c_bracket_solves[] = "theta_c_bracket_solves";
inline constexpr char curvature_threshold[] = "curvature_threshold";
inline constexpr char theta_bifurcation[] = "theta_bifurcation";
inline constexpr char theta_bifurcation_reason[] = "theta_bifurcation_reason";
// theta_bifurcation's final bracket: the unfolded branch's tangent positive definite at
// theta_bifurcation_low, indefinite at theta_bifurcation_high; NaN when not bracketed. Its width
// is observables.bifurcation_tolerance unless the branch was lost inside it (the reason says so).
inline constexpr char theta_bifurcation_low[] = "theta_bifurcation_low";
inline constexpr char theta_bifurcation_high[] = "theta_bifurcation_high";
// Of the critical mode (NaN without one): its eigenvalue (E / cm^2) and the wavelength L_b / n of
// its dominant Fourier mode n along the top surface (cm).
inline constexpr char theta_bifurcation_eigenvalue[] = "theta_bifurcation_eigenvalue";
inline constexpr char theta_bifurcation_wavelength[] = "theta_bifurcation_wavelength";
inline constexpr char bifurcation_eigen_iterations[] = "bifurcation_eigen_iterations";
inline constexpr char bifurcation_factorizations[] = "bifurcation_factorizations";
inline constexpr char bifurcation_method[] = "bifurcation_method";  // "inertia" | "eigensolver" | "failed"
inline constexpr char effect_noise[] = "effect_noise";              // "on" | "off"
inline constexpr char effect_contact[] = "effect_contact";
inline constexpr char effect_noise_time_share[] = "effect_noise_time_share";
inline constexpr char effect_contact_time_share[] = "effect_contact_time_share";
inline constexpr char branch_switching_failure[] = "branch_switching_failure";
inline constexpr char last_converged_theta[] = "last_converged_theta";
inline constexpr char accepted_steps[] = "accepted_steps";
inline constexpr char step_cuts[] = "step_cuts";
inline constexpr char cpu_seconds[] = "cpu_seconds";              // user + system, summed over the ranks
inline constexpr char peak_memory_bytes[] = "peak_memory_bytes";  // largest resident set of a rank
inline constexpr char newton_tolerance[] = "newton_tolerance";
inline constexpr char newton_rel_tolerance[] = "newton_rel_tolerance";
inline constexpr char stop_reason[] = "stop_reason";
// a checkpoint's (<output>.checkpoint) place in the schedule
inline constexpr char checkpoint_theta[] = "checkpoint_theta";
inline constexpr char checkpoint_increment[] = "checkpoint_increment";
inline constexpr char checkpoint_steps[] = "checkpoint_steps";
inline constexpr char checkpoint_cuts[] = "checkpoint_cuts";
inline constexpr char checkpoint_previous_theta[] = "checkpoint_previous_theta";
// On every group and dataset of a finished result, view, phase map or checkpoint
// (engine/io/ResultChecksums.hpp): 16 hex digits of the FNV-1a 64 hash of its contents.
inline constexpr char checksum[] = "checksum";
}  // namespace attribute

// The datasets under /timings/ (seconds): the program's phases, then "term_<name>" per enabled
// assembly term. Each phase is timed by the Teuchos timer timer_name(phase).
namespace timing {
inline constexpr char total[] = "total";
inline constexpr char setup[] = "setup";
inline constexpr char energy[] = "energy";
inline constexpr char assemble_residual[] = "assemble_residual";
inline constexpr char assemble_jacobian[] = "assemble_jacobian";
inline constexpr char bifurcation[] = "bifurcation";
inline constexpr char direct_analysis[] = "direct_analysis";
inline constexpr char direct_factorization[] = "direct_factorization";
inline constexpr char direct_solve[] = "direct_solve";
inline constexpr char stress_fields[] = "stress_fields";
inline constexpr const char* phases[] = {total,
                                         setup,
                                         energy,
                                         assemble_residual,
                                         assemble_jacobian,
                                         bifurcation,
                                         direct_analysis,
                                         direct_factorization,
                                         direct_solve,
                                         stress_fields};
inline constexpr char term_prefix[] = "term_";
}  // namespace timing

// "assemble_residual" -> "gyrify: assemble residual": the Teuchos timer a phase is timed under.
std::string timer_name(const char* phase);

// The assembly terms (engine/assembly/AssemblyTerm.hpp, name()): the attribute `terms`, the
// timings term_<name>.
namespace term {
inline constexpr char elastic_growth[] = "elastic_growth";
inline constexpr char noise[] = "noise";
inline constexpr char contact[] = "contact";
}  // namespace term

// The observable groups a scene computes (observables.compute; engine/scene/Scene.hpp): each
// writes the /steps series (and the values) docs/observables.md lists for it.
namespace group {
inline constexpr char contour_length[] = "contour_length";
inline constexpr char curvature[] = "curvature";
inline constexpr char thickness[] = "thickness";
inline constexpr char spectrum[] = "spectrum";
inline constexpr char self_intersections[] = "self_intersections";
inline constexpr char folds[] = "folds";
inline constexpr char bifurcation[] = "bifurcation";
inline constexpr const char* all[] = {contour_length,     curvature, thickness,  spectrum,
                                      self_intersections, folds,     bifurcation};
}  // namespace group

// ---- the run status (/status) ------------------------------------------------------------------
// "running" while the run goes on, "converged", or "<kind> at theta = <theta>[: why]" for a run
// that failed or was interrupted (the form of at_theta).
enum class RunStatus { running, converged, failed, interrupted };
namespace status {
inline constexpr char running[] = "running";
inline constexpr char converged[] = "converged";
inline constexpr char failed[] = "failed";                       // "failed at theta = ..." (a step would not converge)
inline constexpr char failed_after[] = "failed after the step";  // "... at theta = ...: what" (an error)
inline constexpr char interrupted[] = "interrupted";             // "interrupted at theta = ..." (a signal)
inline constexpr char failed_to_finish[] = "failed to finish";   // "...: why" (moved away, does not read back)
}  // namespace status

// The values of the attribute bifurcation_method: how theta_bifurcation was found.
namespace bifurcation_method {
inline constexpr char inertia[] = "inertia";          // negative pivots of the L D L^T factorisation
inline constexpr char eigensolver[] = "eigensolver";  // Anasazi on the shift-inverted tangent
inline constexpr char failed[] = "failed";            // the search failed; the reason says why
}  // namespace bifurcation_method
// The kind of a /status text (anything unknown counts as failed).
RunStatus run_status(const std::string& text);
// "<what> at theta = <theta>" (%.6g): the form of every status and reason that names a growth.
std::string at_theta(const char* what, double theta);

// ---- process exit codes ------------------------------------------------------------------------
enum ExitCode : int {
  kExitConverged = 0,
  kExitUsage = 2,        // bad command line or invalid scene: nothing was computed
  kExitFailed = 3,       // a step would not converge, or the computation failed (memory, disk, a library)
  kExitInterrupted = 4,  // a signal stopped the run; the result file says where
  kExitIncomplete = 5    // a sweep: nothing failed here, but points still run in another process
};

// ---- the phase map of a sweep (gyrify sweep reduce) -----------------------------------------------
// Where a sweep point stands (jobs/PointStatus.hpp); its value is the point's code in /status.
enum class PointState { done = 0, failed = 1, pending = 2, running = 3, interrupted = 4 };
inline constexpr char status_codes_text[] = "0 done, 1 failed, 2 pending (missing), 3 running, 4 interrupted";

// How a phase map's cell was extrapolated to the refined mesh (jobs/Extrapolation.hpp); its value
// is the code in /<quantity>_method.
enum class ExtrapolationMethod { none = 0, richardson = 1, linear = 2 };
inline constexpr char extrapolation_codes_text[] = "0 none (one mesh), 1 richardson, 2 linear";

namespace phase_map {
inline constexpr char T0[] = "/T0";                // [nT]
inline constexpr char A[] = "/A";                  // [nT][nA]
inline constexpr char A_over_T0[] = "/A_over_T0";  // [nT][nA]
inline constexpr char a_axis[] = "/a_axis";        // [nA] the sweep's A axis values
inline constexpr char seed[] = "/seed";            // [nS]
inline constexpr char status[] = "/status";        // [nT][nA][nS] PointState codes
inline constexpr char point_index[] = "/point_index";
// The mapped quantities: "/<name>" (mean over seeds), "/<name><suffix>" for the others.
// wavelength, thickness_ratio (sulcal / gyral) and folds: at the run's last step.
inline constexpr const char* quantities[] = {"theta_c", "theta_bifurcation", "wavelength", "thickness_ratio", "folds"};
inline constexpr char std_suffix[] = "_std";
inline constexpr char count_suffix[] = "_count";
inline constexpr char per_seed_suffix[] = "_per_seed";
// With a mesh axis in the sweep (mesh.level or mesh.cells_x; nR values, coarse to fine) the
// datasets above are those of the finest mesh, and these are added:
inline constexpr char resolution[] = "/resolution";                                 // [nR] the axis values
inline constexpr char cell_size[] = "/h";                                           // [nR][nT][nA] L_b / nx
inline constexpr char cells[] = "/cells";                                           // [nR][nT][nA]
inline constexpr char status_by_resolution[] = "/status_by_resolution";             // [nR][nT][nA][nS]
inline constexpr char by_resolution_suffix[] = "_by_resolution";                    // [nR][nT][nA] seed means
inline constexpr char per_seed_by_resolution_suffix[] = "_per_seed_by_resolution";  // [nR][nT][nA][nS]
inline constexpr char extrapolated_suffix[] = "_extrapolated";                      // [nT][nA]
inline constexpr char error_suffix[] = "_error";                                    // [nT][nA]
inline constexpr char order_suffix[] = "_order";                                    // [nT][nA]
inline constexpr char method_suffix[] = "_method";                                  // [nT][nA] ExtrapolationMethod
inline constexpr char resolution_key[] = "resolution_key";                          // attribute: the axis key
inline constexpr char extrapolation_codes[] = "extrapolation_codes";                // attribute
// attributes
inline constexpr char a_axis_name[] = "a_axis";  // "A" | "A_over_T0"
inline constexpr char status_codes[] = "status_codes";
inline constexpr char sweep_text[] = "sweep_text";
inline constexpr char points[] = "points";
inline constexpr char points_done[] = "points_done";
inline constexpr char points_failed[] = "points_failed";
inline constexpr char points_missing[] = "points_missing";
inline constexpr char failures[] = "failures";
}  // namespace phase_map

// ---- the result of the plate model (gyrify stability, docs/plate_stability.md) --------------------
namespace plate {
inline constexpr char command[] = "command";  // attribute: "stability"
inline constexpr char length[] = "length";    // attributes: the model (engine/plate/PlateStability.hpp)
inline constexpr char kappa0[] = "kappa0";
inline constexpr char kappa1[] = "kappa1";
inline constexpr char kappa_ratio[] = "kappa_ratio";
inline constexpr char E_hat[] = "E_hat";
inline constexpr char gamma[] = "gamma";
inline constexpr char modes[] = "modes";
inline constexpr char gamma_c[] = "gamma_c";  // with --threshold
inline constexpr char convergence_modes[] = "/convergence/modes";
inline constexpr char convergence_gamma_c[] = "/convergence/gamma_c";
inline constexpr char eigenvalues[] = "/modes/eigenvalues";
inline constexpr char x[] = "/modes/x";
inline constexpr char profiles[] = "/modes/profiles";
inline constexpr char coefficients[] = "/modes/coefficients";
}  // namespace plate

// ---- the bilayer's linear stability (gyrify stability --bilayer, docs/bilayer_stability.md) ----------
namespace bilayer {
inline constexpr char command[] = "command";  // attribute: "stability --bilayer"
inline constexpr char width[] = "width";      // attributes: the model (engine/plate/BilayerStability.hpp)
inline constexpr char height[] = "height";
inline constexpr char thickness[] = "cortical_thickness";
inline constexpr char E_gray[] = "E_gray";
inline constexpr char nu_gray[] = "nu_gray";
inline constexpr char E_white[] = "E_white";
inline constexpr char nu_white[] = "nu_white";
inline constexpr char degree[] = "degree";
inline constexpr char gray_elements[] = "gray_elements";
inline constexpr char white_grading[] = "white_grading";
inline constexpr char subdivisions[] = "subdivisions";
inline constexpr char critical_k[] = "critical_k";  // the continuous minimum of theta_b(k) [1/cm]
inline constexpr char critical_wavelength[] = "critical_wavelength";
inline constexpr char critical_theta_b[] = "critical_theta_b";
inline constexpr char box_n[] = "box_n";  // the admitted k = 2 pi n / L_b of lowest theta_b
inline constexpr char box_wavelength[] = "box_wavelength";
inline constexpr char box_theta_b[] = "box_theta_b";
inline constexpr char probe_theta[] = "probe_theta";                // with --theta: where /admitted/eigenvalue is
inline constexpr char uniform_eigenvalue[] = "uniform_eigenvalue";  // lambda_min of k = 0 at probe_theta
inline constexpr char scan_k[] = "/scan/k";                         // theta_b(k) on a log grid of k
inline constexpr char scan_theta_b[] = "/scan/theta_b";             // (+inf: stable up to theta = 10)
inline constexpr char admitted_n[] = "/admitted/n";                 // the admitted modes, ascending in theta_b
inline constexpr char admitted_k[] = "/admitted/k";
inline constexpr char admitted_wavelength[] = "/admitted/wavelength";
inline constexpr char admitted_theta_b[] = "/admitted/theta_b";
inline constexpr char admitted_eigenvalue[] = "/admitted/eigenvalue";  // lambda_min at probe_theta [E/cm^2]
inline constexpr char mode_y[] = "/mode/y";  // the box's critical mode at its theta_b: nodes in y
inline constexpr char mode_U[] = "/mode/U";  // du = (U(y) sin kx, V(y) cos kx), max(|U|, |V|) = 1
inline constexpr char mode_V[] = "/mode/V";
inline constexpr char critical_mode_U[] = "/critical_mode/U";  // the same at the continuous k_c (same y)
inline constexpr char critical_mode_V[] = "/critical_mode/V";
}  // namespace bilayer

}  // namespace gyrify::schema
