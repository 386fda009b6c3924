// gyrify stability --bilayer [SCENE.yaml] [--set key=value ...] [--out OUT.h5] [--modes N] [--theta X]:
// the linear stability of the scene's homogeneous bilayer from its 1-D Fourier-mode problem
// (docs/bilayer_stability.md; engine/plate/BilayerStability.hpp), independent of the 2-D engine.
// Only the scene's geometry and materials are read; an uneven cortex (A != 0) is refused.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "apps/Commands.hpp"
#include "apps/Help.hpp"
#include "apps/Provenance.hpp"
#include "engine/io/OutputPath.hpp"
#include "engine/io/ResultFile.hpp"
#include "engine/io/ResultSchema.hpp"
#include "engine/plate/BilayerOperator.hpp"
#include "engine/plate/BilayerStability.hpp"
#include "engine/scene/SceneLoader.hpp"

namespace gyrify {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct BilayerArguments {
  std::string scene_path;  // "" = the scene defaults
  std::vector<std::string> overrides;
  std::string out = "bilayer_stability.h5";
  int modes = 5;                                            // admitted modes reported
  double theta = std::numeric_limits<double>::quiet_NaN();  // --theta: lambda_min there
};

bool integer(const std::string& text, int& out) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  out = int(v);
  return !text.empty() && end && *end == '\0' && v >= 1 && v <= 1000;
}

// The problem with the command line ("" if none).
std::string parse_bilayer(const std::vector<std::string>& args, BilayerArguments& a) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    const bool has_value = i + 1 < args.size();
    if (s == "--bilayer") continue;
    if ((s == "--set" || s == "--out" || s == "-o" || s == "--modes" || s == "--theta") && !has_value)
      return s + " needs a value";
    if (s == "--set") {
      a.overrides.push_back(args[++i]);
    } else if (s.rfind("--set=", 0) == 0) {
      a.overrides.push_back(s.substr(6));
    } else if (s == "--out" || s == "-o") {
      a.out = args[++i];
    } else if (s == "--modes") {
      if (!integer(args[++i], a.modes)) return "--modes must be an integer in [1, 1000]";
    } else if (s == "--theta") {
      char* end = nullptr;
      a.theta = std::strtod(args[++i].c_str(), &end);
      if (!end || *end != '\0' || !(a.theta > 0.0 && a.theta <= kMaxBilayerGrowth))
        return "--theta must be a number in (0, 10]";
    } else if (!s.empty() && s[0] == '-') {
      return "unknown argument '" + s + "'";
    } else if (a.scene_path.empty()) {
      a.scene_path = s;
    } else {
      return "more than one scene given: " + a.scene_path + ", " + s;
    }
  }
  return "";
}

// The scene's bilayer; throws SceneError on a bad scene, returns "" or why it is not a bilayer.
std::string bilayer_of(const Scene& scene, BilayerModel& m) {
  const GeometrySpec& g = scene.geometry;
  if (g.thickness.amplitude != 0.0)
    return "geometry.thickness.amplitude is " + (std::ostringstream() << g.thickness.amplitude).str() +
           ": the calculation is for the homogeneous bilayer (A = 0)";
  for (const LayerMaterial* layer : {&scene.materials.gray, &scene.materials.white})
    if (layer->law != "neo_hookean")
      return "a layer's law is " + layer->law + ": the calculation is for the neo-Hookean bilayer";
  const GrowthSpec& gr = scene.growth;
  if (gr.across_ratio != 0.0 || gr.white_fraction != 0.0 || gr.field.amplitude != 0.0)
    return "growth.across_ratio, growth.white_fraction or growth.field.amplitude is not 0: the calculation is for "
           "the study's growth (the cortex along the slab only)";
  m.width = g.width;
  m.height = g.height;
  m.thickness = g.thickness.base;
  m.gray = {scene.materials.gray.E, scene.materials.gray.nu};
  m.white = {scene.materials.white.E, scene.materials.white.nu};
  validate(m);
  return "";
}

struct BilayerResult {
  CriticalWave critical;
  std::vector<AdmittedMode> admitted;
  std::vector<double> scan_k, scan_theta_b, eigenvalues;
  double uniform_eigenvalue = std::numeric_limits<double>::quiet_NaN();  // n = 0, at --theta
  BilayerMode box_mode, critical_mode;
};

BilayerResult compute_bilayer(const BilayerModel& m, const BilayerArguments& a) {
  BilayerResult r;
  r.critical = bilayer_critical_wave(m);
  r.admitted = bilayer_admitted_modes(m, r.critical, a.modes);
  const AdmittedMode& best = r.admitted.front();
  r.box_mode = bilayer_lowest_mode(m, best.k, best.theta_b);
  r.critical_mode = bilayer_lowest_mode(m, r.critical.k, r.critical.theta_b);
  const int points = 64;
  for (int i = 0; i < points; ++i) {
    const double k = 0.05 * std::pow(400.0, double(i) / (points - 1)) / m.thickness;  // k T in [0.05, 20]
    r.scan_k.push_back(k);
    r.scan_theta_b.push_back(bilayer_theta_b(m, k));
  }
  if (std::isfinite(a.theta)) {
    for (const AdmittedMode& mode : r.admitted)
      r.eigenvalues.push_back(bilayer_lowest_mode(m, mode.k, a.theta).eigenvalue);
    r.uniform_eigenvalue = bilayer_lowest_mode(m, 0.0, a.theta).eigenvalue;
  }
  return r;
}

void print_bilayer(const BilayerModel& m, const BilayerArguments& a, const BilayerResult& r) {
  const double T = m.thickness;
  std::printf(
      "# bilayer: L_b = %.6g cm, H = %.6g cm, T = %.6g cm, E_GM = %.6g, nu_GM = %.6g, E_WM = %.6g, nu_WM = %.6g\n",
      m.width, m.height, T, m.gray.E, m.gray.nu, m.white.E, m.white.nu);
  std::printf("# 1-D mesh in y: degree %d, %d gray elements, white grading %.6g, %d unknowns\n", m.mesh.degree,
              m.mesh.gray_elements, m.mesh.white_grading, BilayerOperator(m).unknowns());
  std::printf("critical theta_b = %.10f at k = %.8g 1/cm, wavelength = %.8g cm = %.6f T (continuous k)\n",
              r.critical.theta_b, r.critical.k, r.critical.wavelength(), r.critical.wavelength() / T);
  for (std::size_t i = 0; i < r.admitted.size(); ++i) {
    const AdmittedMode& mode = r.admitted[i];
    std::printf("%s theta_b = %.10f (n = %d, wavelength = L_b/%d = %.8g cm = %.6f T)", i == 0 ? "box" : "next",
                mode.theta_b, mode.n, mode.n, mode.wavelength, mode.wavelength / T);
    if (std::isfinite(a.theta)) std::printf(", lambda_min(theta = %.6g) = %.10g E/cm^2", a.theta, r.eigenvalues[i]);
    std::printf("\n");
  }
  if (std::isfinite(a.theta))
    std::printf("uniform mode (n = 0, never unstable): lambda_min(theta = %.6g) = %.10g E/cm^2\n", a.theta,
                r.uniform_eigenvalue);
  const FilmOnSubstrate bonded = film_on_substrate(m, true), literal = film_on_substrate(m, false);
  std::printf("# film on substrate: wavelength %.6f T (Ebar_s), %.6f T (bonded substrate), study's estimate %.6f T\n",
              literal.wavelength / T, bonded.wavelength / T, study_wavelength_estimate(m) / T);
}

void write_bilayer(const Scene& scene, const BilayerModel& m, const BilayerArguments& a, const BilayerResult& r) {
  namespace b = schema::bilayer;
  ResultFile file(a.out);
  auto prov = provenance(1);
  prov[b::command] = "stability --bilayer";
  file.write_provenance(prov);
  file.write_scene(resolved_yaml(scene));
  const AdmittedMode& best = r.admitted.front();
  for (const auto& [name, v] :
       std::vector<std::pair<const char*, double>>{{b::width, m.width},
                                                   {b::height, m.height},
                                                   {b::thickness, m.thickness},
                                                   {b::E_gray, m.gray.E},
                                                   {b::nu_gray, m.gray.nu},
                                                   {b::E_white, m.white.E},
                                                   {b::nu_white, m.white.nu},
                                                   {b::degree, m.mesh.degree},
                                                   {b::gray_elements, m.mesh.gray_elements},
                                                   {b::white_grading, m.mesh.white_grading},
                                                   {b::subdivisions, m.mesh.subdivisions},
                                                   {b::critical_k, r.critical.k},
                                                   {b::critical_wavelength, r.critical.wavelength()},
                                                   {b::critical_theta_b, r.critical.theta_b},
                                                   {b::box_n, best.n},
                                                   {b::box_wavelength, best.wavelength},
                                                   {b::box_theta_b, best.theta_b},
                                                   {b::probe_theta, a.theta},
                                                   {b::uniform_eigenvalue, r.uniform_eigenvalue}})
    file.set_attribute(name, v);
  file.write_array(b::scan_k, r.scan_k);
  file.write_array(b::scan_theta_b, r.scan_theta_b);
  std::vector<double> n, k, wavelength, theta_b;
  for (const AdmittedMode& mode : r.admitted)
    n.push_back(mode.n), k.push_back(mode.k), wavelength.push_back(mode.wavelength), theta_b.push_back(mode.theta_b);
  file.write_array(b::admitted_n, n);
  file.write_array(b::admitted_k, k);
  file.write_array(b::admitted_wavelength, wavelength);
  file.write_array(b::admitted_theta_b, theta_b);
  if (!r.eigenvalues.empty()) file.write_array(b::admitted_eigenvalue, r.eigenvalues);
  file.write_array(b::mode_y, r.box_mode.y);
  file.write_array(b::mode_U, r.box_mode.U);
  file.write_array(b::mode_V, r.box_mode.V);
  file.write_array(b::critical_mode_U, r.critical_mode.U);
  file.write_array(b::critical_mode_V, r.critical_mode.V);
  file.set_status(schema::status::converged);
  file.finish();
}

}  // namespace

int bilayer_stability_command(const std::vector<std::string>& args, bool root) {
  BilayerArguments a;
  if (const std::string problem = parse_bilayer(args, a); !problem.empty()) {
    if (root) std::fprintf(stderr, "gyrify stability --bilayer: %s\n%s", problem.c_str(), usage_of("stability"));
    return kExitUsage;
  }
  BilayerModel m;
  Scene scene;
  try {
    scene = a.scene_path.empty() ? parse_scene("{}", "<defaults>", a.overrides) : load_scene(a.scene_path, a.overrides);
    if (const std::string why = bilayer_of(scene, m); !why.empty()) {
      if (root) std::fprintf(stderr, "gyrify stability --bilayer: %s: %s\n", a.scene_path.c_str(), why.c_str());
      return kExitUsage;
    }
  } catch (const SceneError& e) {
    if (root) std::fprintf(stderr, "gyrify: %s\n", e.what());
    return kExitUsage;
  }
  if (!root) return kExitConverged;  // a serial computation: rank 0 does it
  const std::vector<std::string> inputs = a.scene_path.empty() ? std::vector<std::string>{} : std::vector{a.scene_path};
  if (const std::string why = prepare_output_path(a.out, inputs); !why.empty()) {
    std::fprintf(stderr, "gyrify stability --bilayer: %s\n", why.c_str());
    return kExitUsage;
  }
  const BilayerResult r = compute_bilayer(m, a);
  print_bilayer(m, a, r);
  write_bilayer(scene, m, a, r);
  return kExitConverged;
}

}  // namespace gyrify
