// bench_linear: Krylov iterations, MueLu setup time, solve time and peak memory of the engine's
// linear solver (Belos + MueLu through Stratimikos, exactly as solvers/LinearSolverSetup.cpp builds
// it) on the stiffness of one scene, at two states:
//
//   zero   K(u = 0, theta = growth.start), rhs -R(0): the first Newton system of a run
//          (the rhs is the perturbation force).
//   grown  K(u*, theta* + dtheta), rhs -R(u*, theta* + dtheta) + R(u*, theta*): the first Newton
//          system of the growth step theta* -> theta* + dtheta (R(u*, theta*) ~ 0 at an
//          equilibrium, so the rhs is the load of the growth increment). u* is a folded
//          equilibrium at theta* (default 1.3, past the folding onset of the growth-history case
//          T0 = 0.45, A = 0.315). It comes from the engine's own GrowthContinuation + StepSolver
//          from u = 0 on the mesh of --source-level (default 12) and is carried to the measured
//          level by interpolation and the engine's Newton solve at theta*, level by level, so
//          every level measures the same physical state. A continuation on each mesh separately
//          can end on different branches (at level 14 it stayed on the unfolded branch, a saddle
//          with many negative eigenvalues near zero). States are cached (--state-dir), keyed by
//          everything that defines the discrete problem but not by solver settings, and reused
//          only while they are still equilibria of the engine as compiled, so before/after
//          comparisons of solver settings measure the same matrices. A state whose Newton polish
//          does not converge is kept as "approximate" (with a warning on every use).
//
// One table row per (state, repetition); lines starting with '#' are information. Collective;
// runs on any number of ranks. docs/multigrid.md has the measurements.
//
//   bench_linear SCENE.yaml [--set key.path=value]... [options]
//     --states zero,grown      which states to measure (default both)
//     --theta 1.3              theta* of the grown state
//     --state-step 0.05        growth step used to reach theta* (cut automatically if needed)
//     --source-level 12        level whose continuation gives u* (0: each level its own)
//     --dtheta 0.01            increment of the measured Newton system past theta*
//     --state-dir DIR          cache of grown states (default ./bench-states)
//     --repeat N               solve each system N times (fresh preconditioner each time)
//     --rhs newton|ones        right-hand side: the Newton rhs (default) or K * (1, 1, ...)
//     --label TEXT             free text in the last column (which also lists --set solver.*)
//     --no-header              omit the table header
//     --print-params           print the Stratimikos list used
//   Exploration (rows then say "custom" instead of "engine"):
//     --muelu 'key=value'      override/add a MueLu key in the Stratimikos list ('sub/key=value'
//                              for a sublist; value typed as int, double, bool or string;
//                              'key=' removes the key)
//     --coords engine|plain|circle   node coordinates given to MueLu: the engine's, the plain
//                              reference (x, y) (the engine before docs/multigrid.md), or x on a
//                              circle (periodic, what the engine now does)
//     --nullspace engine|2|current   near-null space: the engine's (Assembler::rigid_body_modes),
//                              translations only, or the rigid modes of the deformed
//                              configuration (rotation about X + u)
//   Diagnostics:
//     --shift S                measure K + S diag(K) instead of K (S > 0 lifts small eigenvalues)
//     --dump PREFIX            write K and b of each state to PREFIX_<state>_K.mtx / _b.mtx
#include <mpi.h>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <MatrixMarket_Tpetra.hpp>
#include <Stratimikos_DefaultLinearSolverBuilder.hpp>
#include <Stratimikos_MueLuHelpers.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/assembly/Assembler.hpp"
#include "engine/dofs/DofMap.hpp"
#include "engine/dofs/RootGather.hpp"
#include "engine/effects/SceneTerms.hpp"
#include "engine/mesh/SlabMesh.hpp"
#include "engine/scene/SceneLoader.hpp"
#include "solvers/GrowthContinuation.hpp"
#include "solvers/LinearSolverSetup.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/StepSolver.hpp"

namespace {

using namespace gyrify;
using Node = Tpetra::Map<>::node_type;
using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

struct Options {
  std::string scene_path;
  std::vector<std::string> overrides;
  std::vector<std::string> states{"zero", "grown"};
  double theta = 1.3;
  double state_step = 0.05;
  double dtheta = 0.01;
  int source_level = 12;
  std::string state_dir = "bench-states";
  int repeat = 1;
  std::string rhs = "newton";
  std::vector<std::string> muelu;
  std::string nullspace = "engine";
  std::string label;
  bool header = true;
  bool print_params = false;
  std::string dump;
  double shift = 0.0;
  std::string coords = "engine";  // diagnostic: measure K + shift * diag(K) instead of K  // write K and b of each
                                  // state as Matrix Market files with this prefix
};

[[noreturn]] void usage(const std::string& why) {
  throw std::invalid_argument(
      why +
      "\nusage: bench_linear SCENE.yaml [--set key=value]... "
      "[--states zero,grown] [--theta T] [--state-step S] [--dtheta D] "
      "[--source-level N] [--state-dir DIR] [--repeat N] [--rhs newton|ones] "
      "[--muelu key=value]... [--coords engine|plain|circle] [--nullspace engine|2|current] [--label TEXT] "
      "[--no-header] [--print-params]");
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  for (std::string p; std::getline(in, p, sep);)
    if (!p.empty()) parts.push_back(p);
  return parts;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--set")
      o.overrides.push_back(value());
    else if (a == "--states")
      o.states = split(value(), ',');
    else if (a == "--theta")
      o.theta = std::stod(value());
    else if (a == "--state-step")
      o.state_step = std::stod(value());
    else if (a == "--dtheta")
      o.dtheta = std::stod(value());
    else if (a == "--source-level")
      o.source_level = std::stoi(value());
    else if (a == "--state-dir")
      o.state_dir = value();
    else if (a == "--repeat")
      o.repeat = std::stoi(value());
    else if (a == "--rhs")
      o.rhs = value();
    else if (a == "--muelu")
      o.muelu.push_back(value());
    else if (a == "--nullspace")
      o.nullspace = value();
    else if (a == "--label")
      o.label = value();
    else if (a == "--no-header")
      o.header = false;
    else if (a == "--header")
      o.header = true;
    else if (a == "--print-params")
      o.print_params = true;
    else if (a == "--dump")
      o.dump = value();
    else if (a == "--shift")
      o.shift = std::stod(value());
    else if (a == "--coords")
      o.coords = value();
    else if (!a.empty() && a[0] == '-')
      usage("unknown option " + a);
    else if (o.scene_path.empty())
      o.scene_path = a;
    else
      usage("more than one scene file");
  }
  if (o.scene_path.empty()) usage("no scene file");
  for (const auto& s : o.states)
    if (s != "zero" && s != "grown") usage("unknown state " + s);
  if (o.coords != "engine" && o.coords != "plain" && o.coords != "circle")
    usage("--coords must be engine, plain or circle");
  if (o.rhs != "newton" && o.rhs != "ones") usage("--rhs must be newton or ones");
  if (o.nullspace != "engine" && o.nullspace != "2" && o.nullspace != "current")
    usage("--nullspace must be engine, 2 or current");
  if (o.repeat < 1) usage("--repeat must be >= 1");
  return o;
}

// Sets `key=value` in p (sub/key for sublists), typing the value; "key=" removes the key.
void apply_muelu_override(Teuchos::ParameterList& p, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) usage("--muelu needs key=value, got " + text);
  std::vector<std::string> path = split(text.substr(0, eq), '/');
  const std::string v = text.substr(eq + 1);
  if (path.empty()) usage("--muelu: empty key");
  Teuchos::ParameterList* list = &p;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) list = &list->sublist(path[k]);
  const std::string& key = path.back();
  if (v.empty()) {
    list->remove(key, false);
    return;
  }
  char* end = nullptr;
  const long iv = std::strtol(v.c_str(), &end, 10);
  if (*end == '\0') {
    list->set(key, int(iv));
    return;
  }
  const double dv = std::strtod(v.c_str(), &end);
  if (*end == '\0') {
    list->set(key, dv);
    return;
  }
  if (v == "true" || v == "false") {
    list->set(key, v == "true");
    return;
  }
  list->set(key, v);
}

// Peak resident set size since the last reset, in MB (VmHWM; reset through clear_refs).
void reset_peak_rss() {
  std::ofstream f("/proc/self/clear_refs");
  if (f) f << "5";
}
double peak_rss_mb() {
  std::ifstream f("/proc/self/status");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) / 1024.0;
}

double max_over(const Comm& comm, double v) {
  double out = v;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, v, Teuchos::outArg(out));
  return out;
}

// FNV-1a, for cache file names that do not depend on the standard library's std::hash.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// Everything that defines the discrete problem and its equilibrium path (no solver settings).
std::string problem_key(const Scene& s) {
  std::ostringstream k;
  k.precision(17);
  const auto& g = s.geometry;
  const auto& m = s.mesh;
  const auto& n = s.effects.noise;
  k << g.width << ' ' << g.height << ' ' << g.thickness.base << ' ' << g.thickness.amplitude << ' '
    << g.thickness.period << " | " << m.level << ' ' << m.cells_x << ' ' << m.gray_cells << ' ' << m.grading << ' '
    << m.max_aspect << " | " << s.materials.gray.E << ' ' << s.materials.gray.nu << ' ' << s.materials.white.E << ' '
    << s.materials.white.nu << " | " << n.enabled << ' ' << n.amplitude << ' ' << n.seed << ' ' << n.redraw_each_step
    << " | " << s.growth.start;
  return k.str();
}

std::string state_path(const Options& o, const std::string& key) {
  char name[64];
  std::snprintf(name, sizeof name, "state_%016llx.bin", static_cast<unsigned long long>(fnv1a(key)));
  return o.state_dir + "/" + name;
}

// Displacement file: "GYRSTATE", int64 node count, double theta, 2 doubles per mesh node.
bool read_state(const std::string& path, const SlabMesh& mesh, const DofMap& dofs, Vector& u, double& theta) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  char magic[8];
  std::int64_t nodes = 0;
  f.read(magic, 8);
  f.read(reinterpret_cast<char*>(&nodes), sizeof nodes);
  f.read(reinterpret_cast<char*>(&theta), sizeof theta);
  if (!f || std::string(magic, 8) != "GYRSTATE" || nodes != mesh.num_nodes()) return false;
  std::vector<double> full(std::size_t(2 * nodes));
  f.read(reinterpret_cast<char*>(full.data()), std::streamsize(full.size() * sizeof(double)));
  if (!f) return false;
  const Map& owned = *dofs.owned_map();
  for (LO k = 0; k < LO(owned.getNodeNumElements()); ++k) {
    const GO g = owned.getGlobalElement(k);
    const std::int64_t node = g / 2 + mesh.node_columns();
    u.replaceLocalValue(k, full[std::size_t(2 * node + g % 2)]);
  }
  return true;
}

// The whole displacement (2 values per mesh node, clamped row included) on every rank.
std::vector<double> gather_everywhere(const DofMap& dofs, const Vector& u) {
  const RootGather gather(dofs);
  std::vector<double> full = gather.displacement(u);
  full.resize(std::size_t(2 * dofs.mesh().num_nodes()));
  Teuchos::broadcast<int, double>(*dofs.comm(), 0, int(full.size()), full.data());
  return full;
}

void write_state(const std::string& path, const DofMap& dofs, const Vector& u, double theta) {
  const std::vector<double> full = gather_everywhere(dofs, u);
  if (dofs.comm()->getRank() != 0) return;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  const std::int64_t nodes = dofs.mesh().num_nodes();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f.write("GYRSTATE", 8);
    f.write(reinterpret_cast<const char*>(&nodes), sizeof nodes);
    f.write(reinterpret_cast<const char*>(&theta), sizeof theta);
    f.write(reinterpret_cast<const char*>(full.data()), std::streamsize(full.size() * sizeof(double)));
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp);
  std::printf("# state saved to %s\n", path.c_str());
}

// ||R(u; theta)|| / ||R(0; theta)|| (infinite if a cell is inverted).
double relative_residual(Assembler& assembler, const Vector& u, double theta) {
  assembler.update_couplings(u);
  const Growth g{theta, 1};
  RCP<Vector> r = assembler.create_vector(), zero = assembler.create_vector();
  const bool finite = assembler.residual(u, g, *r);
  const double r_u = r->norm2();
  assembler.residual(*zero, g, *r);
  const double r_0 = r->norm2();
  return finite && std::isfinite(r_u) ? r_u / r_0 : std::numeric_limits<double>::infinity();
}

// A cached state is used only while it is an equilibrium of the engine as now compiled (the
// assembly terms may have changed since it was written): ||R(u*)|| <= 1e-6 ||R(0)|| at theta*.
bool load_cached(const std::string& path, const SlabMesh& mesh, const DofMap& dofs, Assembler& assembler, Vector& u,
                 double& theta) {
  const Comm& comm = *dofs.comm();
  int ok = read_state(path, mesh, dofs, u, theta) ? 1 : 0, all = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, ok, Teuchos::outArg(all));
  if (all != 1) return false;
  const double rel = relative_residual(assembler, u, theta);
  const bool good = rel <= 1e-6;
  if (comm.getRank() == 0)
    std::printf(good ? "# state %s: cached, theta* = %.4g, ||R(u*)|| / ||R(0)|| = %.2g\n"
                     : "# state %s: cached, theta* = %.4g, but ||R(u*)|| / ||R(0)|| = %.2g: "
                       "not an equilibrium of this engine, recomputing\n",
                path.c_str(), theta, rel);
  return good;
}

// Equilibrium at theta* of the scene's own mesh by the engine's GrowthContinuation + StepSolver
// from u = 0 (or the cache). Returns the theta reached (smaller than asked if it failed).
double continuation_state(const Options& o, const Scene& scene, const SlabMesh& mesh, const DofMap& dofs,
                          Assembler& assembler, Vector& u) {
  const bool root = dofs.comm()->getRank() == 0;
  std::ostringstream key;
  key << problem_key(scene) << " | continuation " << o.theta << ' ' << o.state_step;
  const std::string path = state_path(o, key.str());
  double theta = 0.0;
  if (load_cached(path, mesh, dofs, assembler, u, theta)) return theta;
  u.putScalar(0.0);
  Scene s = scene;
  s.growth.stop = o.theta;
  s.growth.step = o.state_step;
  s.growth.min_step = std::min(s.growth.min_step, o.state_step / 64.0);
  StepSolver solver(assembler, s);
  GrowthContinuation continuation(solver, s.growth);
  const auto t0 = clock_type::now();
  auto on_step = [&](const StepRecord& r, const Vector&) {
    if (root)
      std::printf("# level %d step %2d: theta %.4f  newton %3d  krylov %5d  descent %3d  cuts %d  %.1f s\n",
                  scene.mesh.level, r.index, r.theta, r.outcome.newton_iterations, r.outcome.linear_iterations,
                  r.outcome.descent_iterations, r.cuts, r.wall_seconds);
    std::fflush(stdout);
    return true;
  };
  const ContinuationResult res = continuation.run(u, on_step, [] { return false; });
  theta = res.last_theta;
  if (root)
    std::printf("# level %d continuation: %s, theta* = %.4g, %d steps, %.1f s\n", scene.mesh.level, res.status.c_str(),
                theta, res.steps, seconds_since(t0));
  write_state(path, dofs, u, theta);
  return theta;
}

// Displacement at reference point (x, y) of a field given on every node of `m` (bilinear in the
// cell containing the point; cells have vertical sides, so the inverse map is explicit).
std::array<double, 2> sample(const SlabMesh& m, const std::vector<double>& full, double x, double y) {
  const int nx = m.node_columns(), ny = m.top_row();  // the node lattice, as bilinear sub-cells
  const double s = x / (m.width() / nx);
  int i = int(std::floor(s));
  const double xi = std::clamp(s - i, 0.0, 1.0);
  i = ((i % nx) + nx) % nx;
  auto height = [&](int ii, int j) { return m.node_position(m.node_id(ii, j))[1]; };
  auto bottom = [&](int j) { return (1.0 - xi) * height(i, j) + xi * height(i + 1, j); };
  int lo = 0, hi = ny;  // bottom(0) = 0 <= y <= bottom(ny) = H
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    (bottom(mid) <= y ? lo : hi) = mid;
  }
  const double eta = std::clamp((y - bottom(lo)) / (bottom(lo + 1) - bottom(lo)), 0.0, 1.0);
  const std::int64_t n[4] = {m.node_id(i, lo), m.node_id(i + 1, lo), m.node_id(i + 1, lo + 1), m.node_id(i, lo + 1)};
  const double w[4] = {(1 - xi) * (1 - eta), xi * (1 - eta), xi * eta, (1 - xi) * eta};
  std::array<double, 2> v{0.0, 0.0};
  for (int a = 0; a < 4; ++a)
    for (int c = 0; c < 2; ++c) v[std::size_t(c)] += w[a] * full[std::size_t(2 * n[a] + c)];
  return v;
}

// The grown state u*: the equilibrium at theta* on this mesh. With --source-level N (and a
// different level here) it is the level-N equilibrium from the continuation, carried to this
// level through every second level in between (N, N+2, ..., each interpolated from the one
// before and polished by the engine's Newton solve at theta*; levels below N come from N
// directly), so that every level measures the same folded state: a continuation on each mesh
// separately can end on different branches (past the onset the unfolded branch is a saddle with
// many negative eigenvalues near zero, the folded one has few).
double grown_state(const Options& o, const Scene& scene, const SlabMesh& mesh, const DofMap& dofs, Assembler& assembler,
                   Vector& u) {
  const int level = scene.mesh.level;
  if (o.source_level == 0 || (scene.mesh.cells_x == 0 && level == o.source_level))
    return continuation_state(o, scene, mesh, dofs, assembler, u);
  const bool root = dofs.comm()->getRank() == 0;
  std::ostringstream key;
  key << problem_key(scene) << " | from level " << o.source_level << ' ' << o.theta << ' ' << o.state_step;
  const std::string path = state_path(o, key.str());
  double theta = 0.0;
  if (load_cached(path, mesh, dofs, assembler, u, theta)) return theta;
  // A state whose Newton polish did not converge (kept so that it is not redone every time).
  const std::string approx = state_path(o, key.str() + " | approximate");
  {
    int ok = read_state(approx, mesh, dofs, u, theta) ? 1 : 0, all = 0;
    Teuchos::reduceAll(*dofs.comm(), Teuchos::REDUCE_MIN, ok, Teuchos::outArg(all));
    if (all == 1) {
      const double rel = relative_residual(assembler, u, theta);
      if (std::isfinite(rel)) {
        if (root)
          std::printf(
              "# WARNING: state %s is approximate (Newton polish did not converge): "
              "||R(u*)|| / ||R(0)|| = %.2g at theta* = %.4g\n",
              approx.c_str(), rel, theta);
        return theta;
      }
    }
  }

  const int previous =
      (scene.mesh.cells_x == 0 && level > o.source_level) ? std::max(o.source_level, level - 2) : o.source_level;
  {
    Scene src = scene;
    src.mesh.level = previous;
    src.mesh.cells_x = 0;
    const SlabMesh smesh(src);
    const DofMap sdofs(smesh, dofs.comm());
    Assembler sassembler(sdofs, src, scene_terms(sdofs, src));
    RCP<Vector> su = sassembler.create_vector();
    theta = grown_state(o, src, smesh, sdofs, sassembler, *su);
    const std::vector<double> source = gather_everywhere(sdofs, *su);
    const Map& owned = *dofs.owned_map();
    for (LO k = 0; k < LO(owned.getNodeNumElements()); ++k) {
      const GO g = owned.getGlobalElement(k);
      const auto p = mesh.node_position(g / 2 + mesh.node_columns());
      u.replaceLocalValue(k, sample(smesh, source, p[0], p[1])[std::size_t(g % 2)]);
    }
  }
  const double before = relative_residual(assembler, u, theta);
  RCP<Vector> interpolated = Teuchos::rcp(new Vector(u, Teuchos::Copy));
  Scene polish = scene;
  polish.solver.newton.max_iterations = std::max(polish.solver.newton.max_iterations, 60);
  StepSolver solver(assembler, polish);
  solver.model().set_growth(theta, 1);
  const auto t0 = clock_type::now();
  // Line-search Newton only: the pseudo-transient fallback took over 15 minutes at level 16.
  const StepOutcome out = solver.solve(u, false);
  const double after = relative_residual(assembler, u, theta);
  if (root)
    std::printf(
        "# level %d state interpolated from level %d (||R|| / ||R(0)|| = %.2g), Newton at "
        "theta* = %.4g: %s, %d iterations, %d Krylov, %.1f s, ||R|| / ||R(0)|| = %.2g\n",
        level, previous, before, theta, out.converged ? "converged" : "NOT converged", out.newton_iterations,
        out.linear_iterations, seconds_since(t0), after);
  if (out.converged && after <= 1e-6) {
    write_state(path, dofs, u, theta);
  } else {
    if (!(after < before)) u.update(1.0, *interpolated, 0.0);
    if (root)
      std::printf("# WARNING: polish did not converge; the %s state is used and cached as approximate\n",
                  after < before ? "partly polished" : "interpolated");
    write_state(approx, dofs, u, theta);
  }
  return theta;
}

// Largest |u| over the owned DOFs, and the minimum det F: a summary of how deformed a state is.
double max_abs(const Vector& u) { return u.normInf(); }

struct Row {
  std::string state;
  double theta = 0.0;
  int iterations = 0;
  double setup_s = 0.0, solve_s = 0.0, relres = 0.0, rss_mb = 0.0;
  bool converged = false;
};

// Rigid-body modes of the deformed configuration x = X + u: translations and the rotation
// (-(y - yc), x - xc), which K maps to about zero at an equilibrium (K (W x) = W R(u)).
RCP<MultiVector> current_rigid_modes(const Assembler& assembler, const Vector& u) {
  const DofMap& dofs = assembler.dofs();
  const SlabMesh& mesh = dofs.mesh();
  const Map& owned = *dofs.owned_map();
  auto Z = Teuchos::rcp(new MultiVector(dofs.owned_map(), 3));
  const auto ud = u.getData(0);
  const double xc = 0.5 * mesh.width(), yc = 0.5 * mesh.height();
  for (LO k = 0; k + 1 < LO(owned.getNodeNumElements()); k += 2) {
    const GO g = owned.getGlobalElement(k);  // the x DOF; k + 1 is the y DOF of the same node
    const auto p = mesh.node_position(g / 2 + mesh.node_columns());
    const double x = p[0] + ud[std::size_t(k)] - xc, y = p[1] + ud[std::size_t(k) + 1] - yc;
    Z->replaceLocalValue(k, 0, 1.0);
    Z->replaceLocalValue(k + 1, 1, 1.0);
    Z->replaceLocalValue(k, 2, -y);
    Z->replaceLocalValue(k + 1, 2, x);
  }
  return Z;
}

Row measure(const Options& o, const Scene& scene, const Assembler& assembler, const RCP<const CrsMatrix>& K,
            const Vector& b, const Vector& u) {
  const Comm& comm = *assembler.dofs().comm();
  // The engine's list (stratimikos_parameters) and factory (make_linear_solver); with
  // exploration overrides the same list is modified and built the same way.
  RCP<Thyra::LinearOpWithSolveFactoryBase<double>> factory;
  const bool custom = !o.muelu.empty() || o.nullspace != "engine" || o.coords != "engine";
  if (!custom) {
    factory = make_linear_solver(scene, assembler);
  } else {
    RCP<Teuchos::ParameterList> p = stratimikos_parameters(scene, assembler);
    auto& mp = p->sublist("Preconditioner Types").sublist("MueLu");
    for (const auto& m : o.muelu) apply_muelu_override(mp, m);
    if (o.nullspace == "2") {
      const RCP<MultiVector> Z = assembler.rigid_body_modes();
      const Teuchos::Array<std::size_t> cols = Teuchos::tuple<std::size_t>(0, 1);
      RCP<MultiVector> Z2 = Z->subCopy(cols());
      mp.set("Nullspace", Teuchos::RCP<Tpetra::MultiVector<>>(Z2));
    }
    if (o.coords == "plain") {
      mp.set("Coordinates", Teuchos::RCP<Tpetra::MultiVector<double, LO, GO>>(assembler.node_coordinates()));
    } else if (o.coords == "circle") {
      const RCP<MultiVector> X = assembler.node_coordinates();
      auto C = Teuchos::rcp(new Tpetra::MultiVector<double, LO, GO>(X->getMap(), 3));
      const double L = assembler.dofs().mesh().width(), R = L / (2.0 * M_PI);
      const auto x = X->getData(0), y = X->getData(1);
      for (LO k = 0; k < LO(X->getLocalLength()); ++k) {
        C->replaceLocalValue(k, 0, R * std::cos(x[std::size_t(k)] / R));
        C->replaceLocalValue(k, 1, R * std::sin(x[std::size_t(k)] / R));
        C->replaceLocalValue(k, 2, y[std::size_t(k)]);
      }
      mp.set("Coordinates", Teuchos::RCP<Tpetra::MultiVector<double, LO, GO>>(C));
    }
    if (o.nullspace == "current") {
      mp.set("Nullspace", Teuchos::RCP<Tpetra::MultiVector<>>(current_rigid_modes(assembler, u)));
    }
    Stratimikos::DefaultLinearSolverBuilder builder;
    Stratimikos::enableMueLu<LO, GO, Node>(builder);
    builder.setParameterList(p);
    factory = builder.createLinearSolveStrategy("");
  }

  Row row;
  const RCP<const Tpetra::Operator<>> Kop = K;
  const auto Kth = Thyra::createConstLinearOp<double, LO, GO, Node>(Kop);
  const RCP<const Vector> bp = Teuchos::rcpFromRef(b);
  const auto bth = Thyra::createConstVector<double, LO, GO, Node>(bp);
  RCP<Vector> x = Teuchos::rcp(new Vector(b.getMap()));
  const auto xth = Thyra::createVector<double, LO, GO, Node>(x);

  comm.barrier();
  reset_peak_rss();
  auto t0 = clock_type::now();
  auto lows = factory->createOp();
  Thyra::initializeOp<double>(*factory, Kth, lows.ptr());
  comm.barrier();
  row.setup_s = seconds_since(t0);

  t0 = clock_type::now();
  // A breakdown (NaN residual) throws on every rank alike: report it as a failed row.
  try {
    const Thyra::SolveStatus<double> st = lows->solve(Thyra::NOTRANS, *bth, xth.ptr());
    row.converged = st.solveStatus == Thyra::SOLVE_STATUS_CONVERGED;
    row.iterations = (!st.extraParameters.is_null() && st.extraParameters->isParameter("Iteration Count"))
                         ? st.extraParameters->get<int>("Iteration Count")
                         : -1;
  } catch (const std::exception& e) {
    if (comm.getRank() == 0) std::printf("# solve failed: %.200s\n", e.what());
    row.converged = false;
    row.iterations = -1;
  }
  comm.barrier();
  row.solve_s = seconds_since(t0);
  row.rss_mb = max_over(comm, peak_rss_mb());
  // True relative residual ||b - K x|| / ||b||.
  Vector r(b, Teuchos::Copy);
  K->apply(*x, r, Teuchos::NO_TRANS, -1.0, 1.0);
  row.relres = r.norm2() / b.norm2();
  return row;
}

int run(int argc, char** argv) {
  const RCP<const Comm> comm = Tpetra::getDefaultComm();
  const bool root = comm->getRank() == 0;
  const Options o = parse(argc, argv);
  const Scene scene = load_scene(o.scene_path, o.overrides);

  auto t0 = clock_type::now();
  const SlabMesh mesh(scene);
  const DofMap dofs(mesh, comm);
  Assembler assembler(dofs, scene, scene_terms(dofs, scene));
  const double build_s = seconds_since(t0);
  const double aspect = mesh.max_aspect_ratio(gyrify::Region::White);
  if (root) {
    std::printf(
        "# %s %s: nx %d, ny %d (gray %d, white %d), %lld cells, %lld DOFs, max aspect %.2f, "
        "%d ranks, mesh+assembler %.2f s\n",
        o.scene_path.c_str(), o.overrides.empty() ? "" : "(with --set)", mesh.nx(), mesh.ny(), mesh.n_gray(),
        mesh.n_white(), static_cast<long long>(mesh.num_cells()), static_cast<long long>(dofs.num_global_dofs()),
        aspect, comm->getSize(), build_s);
    std::fflush(stdout);
  }
  if (o.print_params && root) {
    RCP<Teuchos::ParameterList> p = stratimikos_parameters(scene, assembler);
    auto& mp = p->sublist("Preconditioner Types").sublist("MueLu");
    for (const auto& m : o.muelu) apply_muelu_override(mp, m);
    mp.remove("Coordinates", false);
    mp.remove("Nullspace", false);
    p->print(std::cout, Teuchos::ParameterList::PrintOptions().showTypes(true).indent(2));
  }

  const bool custom = !o.muelu.empty() || o.nullspace != "engine" || o.coords != "engine";
  if (root && o.header)
    std::printf("%-5s %5s %8s %6s %-5s %6s %6s %9s %9s %9s %8s %4s  %s\n", "level", "ranks", "dofs", "aspect", "state",
                "theta", "iters", "setup_s", "solve_s", "relres", "rss_MB", "conv", "config");

  for (const std::string& state : o.states) {
    RCP<Vector> u = assembler.create_vector();
    double theta = scene.growth.start;
    if (state == "grown") theta = grown_state(o, scene, mesh, dofs, assembler, *u) + o.dtheta;
    assembler.update_couplings(*u);  // as the step solver does at the start of each Newton solve
    const Growth g{theta, state == "grown" ? 1 : 0};
    RCP<CrsMatrix> K = assembler.create_matrix();
    assembler.jacobian(*u, g, *K);
    RCP<Vector> b = assembler.create_vector();
    if (o.rhs == "newton") {
      assembler.residual(*u, g, *b);
      b->scale(-1.0);
      if (state == "grown") {
        // Minus the residual left at theta* (about 0 at an equilibrium): b is then the load of the
        // growth increment alone, also for an approximate state.
        RCP<Vector> r_star = assembler.create_vector();
        assembler.residual(*u, Growth{theta - o.dtheta, 1}, *r_star);
        b->update(1.0, *r_star, 1.0);
      }
    } else {
      Vector ones(dofs.owned_map());
      ones.putScalar(1.0);
      K->apply(ones, *b);
    }
    const double umax = max_abs(*u), detF = assembler.min_det_F(*u, g);
    Vector diag(dofs.owned_map());
    K->getLocalDiagCopy(diag);
    double dmin = 1e300, dmax = -1e300;
    for (double d : diag.getData(0)) {
      dmin = std::min(dmin, d);
      dmax = std::max(dmax, d);
    }
    double gmin = dmin, gmax = dmax;
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MIN, dmin, Teuchos::outArg(gmin));
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, dmax, Teuchos::outArg(gmax));
    if (root) {
      std::printf(
          "# state %s: theta %.4g, max|u| %.4g, min det F %.4g, diag(K) in [%.4g, %.4g], "
          "||b|| %.4g\n",
          state.c_str(), theta, umax, detF, gmin, gmax, b->norm2());
      std::fflush(stdout);
    } else {
      b->norm2();  // collective, as on rank 0
    }
    if (o.shift != 0.0) {
      Vector d(dofs.owned_map());
      K->getLocalDiagCopy(d);
      const auto dd = d.getData(0);
      const Map& rows = *K->getRowMap();
      const Map& cols = *K->getColMap();
      K->resumeFill();
      for (LO r = 0; r < LO(rows.getNodeNumElements()); ++r) {
        const LO c = cols.getLocalElement(rows.getGlobalElement(r));
        const double v = o.shift * dd[std::size_t(r)];
        K->sumIntoLocalValues(r, Teuchos::ArrayView<const LO>(&c, 1), Teuchos::ArrayView<const double>(&v, 1));
      }
      K->fillComplete();
    }
    if (!o.dump.empty()) {
      using Writer = Tpetra::MatrixMarket::Writer<CrsMatrix>;
      Writer::writeSparseFile(o.dump + "_" + state + "_K.mtx", K);
      Writer::writeDenseFile(o.dump + "_" + state + "_b.mtx", b);
    }
    for (int rep = 0; rep < o.repeat; ++rep) {
      const Row row = measure(o, scene, assembler, K, *b, *u);
      if (root) {
        std::string config = custom ? "custom" : "engine";
        for (const auto& ov : o.overrides)
          if (ov.rfind("solver.", 0) == 0) config += " " + ov.substr(7);
        if (!o.label.empty()) config += " " + o.label;
        std::printf("%-5d %5d %8lld %6.2f %-5s %6.3f %6d %9.3f %9.3f %9.2e %8.1f %4s  %s\n",
                    scene.mesh.cells_x > 0 ? -1 : scene.mesh.level, comm->getSize(),
                    static_cast<long long>(dofs.num_global_dofs()), aspect, state.c_str(), theta, row.iterations,
                    row.setup_s, row.solve_s, row.relres, row.rss_mb, row.converged ? "yes" : "NO", config.c_str());
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Tpetra::ScopeGuard scope(&argc, &argv);
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_linear: %s\n", e.what());
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, 2);  // the other ranks may be waiting in a collective
    return 2;
  }
}
