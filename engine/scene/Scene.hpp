// The typed scene: every setting of one simulation, as plain data with its defaults.
// Loaded and validated from YAML by SceneLoader (engine/scene/SceneLoader.hpp); the meaning,
// range and default of every key are documented in configs/README.md.
// Units: lengths in cm, moduli relative (only ratios matter), growth theta dimensionless.
#pragma once

#include <cstdint>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/ResultSchema.hpp"

namespace gyrify {

// ---- the choices of name-valued keys, parsed once into these enums --------------------------
// ChoiceNames<E>::names[i] is the scene's name of the enumerator with value i (the key table
// offers them in this order; engine/scene/SceneKeyTable.cpp).
template <class E>
struct ChoiceNames;

#define GYRIFY_CHOICE(Enum, ...)                                   \
  template <>                                                      \
  struct ChoiceNames<Enum> {                                       \
    static constexpr const char* names[] = {__VA_ARGS__};          \
    static constexpr int count = sizeof(names) / sizeof(names[0]); \
  }

enum class ColumnWidths { uniform, follow_thickness };
GYRIFY_CHOICE(ColumnWidths, "uniform", "follow_thickness");
enum class GrowthPredictor { secant, none };
GYRIFY_CHOICE(GrowthPredictor, "secant", "none");
enum class NoiseKind { nodal, band_limited };
GYRIFY_CHOICE(NoiseKind, "nodal", "band_limited");
enum class LineSearch { backtrack, polynomial, full_step };
GYRIFY_CHOICE(LineSearch, "backtrack", "polynomial", "full_step");
enum class LinearMethod { automatic, gmres, cg, direct };
GYRIFY_CHOICE(LinearMethod, "auto", "gmres", "cg", "direct");
enum class Smoother { chebyshev, sgs, jacobi };
GYRIFY_CHOICE(Smoother, "chebyshev", "sgs", "jacobi");
enum class DropScheme { distance_laplacian, classical };
GYRIFY_CHOICE(DropScheme, "distance laplacian", "classical");
enum class MultigridReuse { tP, none };
GYRIFY_CHOICE(MultigridReuse, "tP", "none");
enum class OnsetInterpolation { linear, geometric };
GYRIFY_CHOICE(OnsetInterpolation, "linear", "geometric");

#undef GYRIFY_CHOICE

template <class E>
const char* name_of(E choice) {
  return ChoiceNames<E>::names[static_cast<int>(choice)];
}

// The choice named `name`, if it is one.
template <class E>
std::optional<E> choice_named(const std::string& name) {
  for (int i = 0; i < ChoiceNames<E>::count; ++i)
    if (name == ChoiceNames<E>::names[i]) return static_cast<E>(i);
  return std::nullopt;
}

// T(x) = base + amplitude * sin(2 pi x / period)   (docs/physics.md, The body)
struct ThicknessSpec {
  double base = 0.45;      // T0 [cm]
  double amplitude = 0.0;  // A [cm], 0 <= A < T0
  double period = 10.0;    // L_t [cm]; must divide the width
};

struct GeometrySpec {
  double width = 10.0;   // L_b [cm], periodic in x
  double height = 10.0;  // H [cm]
  ThicknessSpec thickness;
};

// One of `cells_across` (square cells, that many across the thinnest cortex), `cells_x` (cells
// along x) or `level` (about 2^level cells in all) sets the resolution; the vertical distribution
// follows from gray_cells (or cells_across), grading and max_aspect.
struct MeshSpec {
  int level = 10;           // used when cells_x == 0 and cells_across == 0
  int cells_x = 0;          // explicit cells along x (0 = derive from level)
  int cells_across = 0;     // square cells across the thinnest cortex (0 = off)
  int gray_cells = 2;       // minimum cells across the cortex (every column has the same count)
  int order = 2;            // element order: 1 bilinear (Q1), 2 biquadratic (Q2) quadrilaterals
  double grading = 1.2;     // ratio of successive WM cell heights, going down
  double max_aspect = 8.0;  // bound on WM cell height / width
  // follow_thickness: column widths proportional to T(x) (engine/mesh/ColumnPositions.hpp)
  ColumnWidths columns = ColumnWidths::uniform;
};

// E and nu are the small-strain moduli of the layer whatever its law; `law` names a law of the
// registry (engine/material/MaterialLaws.hpp), `parameters[law][name]` its parameters beyond
// E and nu (filled with the registry's defaults when the scene is loaded).
struct LayerMaterial {
  double E = 1.0;
  double nu = 0.35;
  std::string law = "neo_hookean";
  std::map<std::string, std::map<std::string, double>> parameters;
};

struct MaterialsSpec {
  LayerMaterial gray{3.0, 0.35, "neo_hookean", {}};
  LayerMaterial white{1.0, 0.35, "neo_hookean", {}};
};

struct GrowthSpec {
  double start = 1.0;
  double stop = 2.5;
  double step = 0.01;
  double min_step = 1.0e-4;
  // Largest increment on the stable branch before theta_c (0: growth.step, the fixed schedule).
  // Steps double up to it while Newton alone converges to a positive definite tangent; they
  // return to growth.step once theta_c is reached or a step needs more (docs/physics.md).
  double max_step = 0.0;
  // End the run this many accepted steps after theta_c is reached (0: run to `stop`); the run
  // still ends at `stop` if theta_c is never reached. Needs the curvature observable.
  int stop_after_onset = 0;
  // Start of each step's Newton iterations: secant extrapolates the last two accepted states
  // to the new growth (kept only where it lowers the residual), none takes the last state.
  GrowthPredictor predictor = GrowthPredictor::secant;
  // The growth law beyond the study's (engine/material/LayerGrowth.hpp; 0 = the study's law):
  double across_ratio = 0.0;    // r: growth across the cortex, 1 + r (theta - 1)
  double white_fraction = 0.0;  // w: the white matter grows by 1 + w (theta - 1)
  struct Field {
    double amplitude = 0.0;  // B: theta(x) = 1 + (theta - 1)(1 + B sin(2 pi x / period))
    double period = 10.0;    // L_g [cm]; must divide the width when B != 0
  } field;
};

// The perturbation's forces (engine/assembly/PerturbationField.hpp): per node ("nodal", the
// study's) or a band-limited force density, the same field on every mesh ("band_limited").
struct NoiseSpec {
  bool enabled = true;
  NoiseKind kind = NoiseKind::nodal;
  double amplitude = 0.07;      // a: xi uniform in [-a, a); the same root-mean-square density for both kinds
  double min_wavelength = 2.0;  // band_limited: shortest wavelength, in units of the thinnest cortex T0 - A
  std::uint64_t seed = 1;
  bool redraw_each_step = false;
};

// Self-contact of the top surface (docs/physics.md, Self-contact; engine/contact/SurfaceContactTerm.hpp):
// a barrier acting below the distance `distance` x (cell width), of strength
// stiffness * E_GM / (distance x cell width)^2.
struct ContactSpec {
  bool enabled = true;
  double distance = 0.5;   // activation distance d_hat as a fraction of the (narrowest) cell width
  double stiffness = 0.1;  // dimensionless barrier strength
};

struct EffectsSpec {
  NoiseSpec noise;
  ContactSpec contact;
};

struct NewtonSpec {
  double abs_tolerance = 1.0e-8;  // ||R||_2 (unscaled) at convergence, in units of E_GM * T0
  double rel_tolerance = 1.0e-9;  // ||R|| / ||R_0|| of the step
  int max_iterations = 25;
  LineSearch line_search = LineSearch::backtrack;
  // The energy descent when line-search Newton fails or meets an indefinite tangent: the
  // inertia-shifted Newton descent on the direct route, pseudo-transient continuation on the
  // Krylov route (solvers/StepSolver.hpp). Old names: pseudo_transient(_max_iterations).
  bool descent = true;
  int descent_max_iterations = 200;
};

struct LinearSpec {
  // auto: direct up to a size, gmres above (solvers/LinearSolverSetup.hpp) | gmres | cg |
  // direct (MUMPS L D L^T; it also counts the tangent's negative eigenvalues)
  LinearMethod method = LinearMethod::automatic;
  double tolerance = 1.0e-6;  // relative Krylov tolerance (NOX forcing term)
  int max_iterations = 300;
  int restart = 100;  // GMRES Krylov subspace size
};

struct MultigridSpec {
  Smoother smoother = Smoother::sgs;  // docs/multigrid.md
  int smoother_sweeps = 2;            // relaxation sweeps or Chebyshev degree
  double drop_tolerance = 0.02;       // aggregation drop tolerance (distance Laplacian)
  DropScheme drop_scheme = DropScheme::distance_laplacian;
  int coarse_max_size = 500;
  int max_levels = 10;
  MultigridReuse reuse = MultigridReuse::tP;  // tP: keep the aggregation across the Newton systems of a solve
};

struct SolverSpec {
  NewtonSpec newton;
  LinearSpec linear;
  MultigridSpec multigrid;
  // After each accepted step, test the tangent stiffness for a negative eigenvalue and, if it
  // has one, move the state off the unstable branch along that mode (solvers/BranchSwitch.hpp).
  // For perfect scenes (no perturbation), which otherwise follow the unstable flat branch.
  bool branch_switching = false;
};

struct OutputSpec {
  int fields_every = 10;      // store displacement every N accepted growth steps (0 = last only)
  int checkpoint_every = 20;  // write <output>.checkpoint every N accepted steps (0 = only on a signal)
};

// Observables of the deformed surface (docs/physics.md, What is measured; engine/observables/).
struct ObservablesSpec {
  // Every observable group a run may compute (schema::group); a group not in `compute` is
  // never computed.
  //   contour_length      /steps/contour_length
  //   curvature           /steps/mean_sq_curvature and theta_c
  //   thickness           /steps/{mean,sulcal,gyral}_thickness
  //   spectrum            /steps/{mean_wavenumber,mean_wavelength} and /fields/spectrum
  //   self_intersections  /steps/self_intersections
  //   folds               /steps/folds (sulci: engine/observables/SurfaceObservables.hpp)
  //   bifurcation         theta_bifurcation (a second, noise-free continuation; solvers/)
  static std::vector<std::string> all() { return {std::begin(schema::group::all), std::end(schema::group::all)}; }
  bool wants(const std::string& group) const {
    for (const auto& g : compute)
      if (g == group) return true;
    return false;
  }
  std::vector<std::string> compute = all();
  double curvature_threshold = 2.0;  // theta_c: growth at which <C^2> first reaches this [cm^-2]
  OnsetInterpolation onset_interpolation =
      OnsetInterpolation::linear;       // theta_c between steps (geometric: in log <C^2>)
  double bifurcation_tolerance = 1e-5;  // width of theta_bifurcation's final bracket in theta
  double onset_bracket = 1e-3;          // width of theta_c's final bracket in theta (0: between the steps)
};

struct Scene {
  GeometrySpec geometry;
  MeshSpec mesh;
  MaterialsSpec materials;
  GrowthSpec growth;
  EffectsSpec effects;
  SolverSpec solver;
  OutputSpec output;
  ObservablesSpec observables;

  std::string source_path;  // file the scene came from ("" if built in code)
  std::string source_text;  // the YAML as read (before overrides)
};

}  // namespace gyrify
