// gyrify stability: the linear stability of a plate with sinusoidally varying bending rigidity
// on an elastic half-space (docs/physics.md, The analytic model; engine/plate/PlateStability.hpp). L = 1 and
// kappa0 = 1: --kappa-ratio is kappa1 / kappa0, --E-hat is in kappa0 / L^3, gamma in kappa0 / L^2.
// With --bilayer anywhere: the homogeneous bilayer of a scene instead (apps/BilayerStabilityCommand.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <Tpetra_Core.hpp>

#include "apps/Commands.hpp"
#include "apps/Help.hpp"
#include "apps/Provenance.hpp"
#include "engine/io/ResultFile.hpp"
#include "engine/io/ResultSchema.hpp"
#include "engine/plate/PlateStability.hpp"

namespace gyrify {

namespace {

bool number(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && !text.empty() && std::isfinite(out);
}

struct StabilityArguments {
  PlateModel model;
  bool threshold = false, gamma_given = false;
  double count = 4, points = 512, modes = 64;
  std::string out = "plate_stability.h5";
};

// The command line into `s`; false (the problem printed) on a bad one.
bool parse_stability(const std::vector<std::string>& args, bool root, StabilityArguments& s) {
  PlateModel& m = s.model;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](double& v) {
      if (i + 1 >= args.size() || !number(args[i + 1], v)) {
        if (root) std::fprintf(stderr, "gyrify stability: %s needs a number\n%s", a.c_str(), usage_of("stability"));
        return false;
      }
      ++i;
      return true;
    };
    bool ok = true;
    if (a == "--kappa-ratio")
      ok = value(m.kappa1);
    else if (a == "--E-hat")
      ok = value(m.E_hat);
    else if (a == "--gamma")
      ok = value(m.gamma), s.gamma_given = true;
    else if (a == "--threshold")
      s.threshold = true;
    else if (a == "--modes")
      ok = value(s.modes);
    else if (a == "--count")
      ok = value(s.count);
    else if (a == "--points")
      ok = value(s.points);
    else if (a == "-o" && i + 1 < args.size())
      s.out = args[++i];
    else {
      if (root) std::fprintf(stderr, "gyrify stability: unknown argument '%s'\n%s", a.c_str(), usage_of("stability"));
      return false;
    }
    if (!ok) return false;
  }
  return true;
}

// Why the arguments cannot be used ("" if they can); sets the model's mode count.
const char* stability_problem(StabilityArguments& s) {
  PlateModel& m = s.model;
  if (s.threshold && s.gamma_given) return "--gamma and --threshold exclude each other";
  if (!(m.kappa1 >= 0.0 && m.kappa1 < 1.0)) return "--kappa-ratio must be in [0, 1)";
  if (!(m.E_hat > 0.0)) return "--E-hat must be > 0";
  if (s.modes < 1 || s.modes != std::floor(s.modes) || s.modes > 4096) return "--modes must be an integer in [1, 4096]";
  m.modes = int(s.modes);
  if (s.count < 1 || s.count != std::floor(s.count) || s.count > 2 * s.modes)
    return "--count must be an integer in [1, 2N]";
  if (s.points < 2 || s.points != std::floor(s.points)) return "--points must be an integer >= 2";
  return "";
}

// gamma_c at N/4, N/2, N and 2N modes (N/2 may be skipped when N = 1); sets m.gamma to gamma_c at N.
std::vector<std::pair<int, double>> threshold_convergence(PlateModel& m) {
  std::vector<std::pair<int, double>> convergence;  // (N, gamma_c)
  for (int n : {m.modes / 4, m.modes / 2, m.modes, 2 * m.modes}) {
    if (n < 1) continue;
    PlateModel c = m;
    c.modes = n;
    convergence.emplace_back(n, buckling_threshold(c));
  }
  m.gamma = convergence[convergence.size() - 2].second;  // at N itself
  for (const auto& [n, g] : convergence) std::printf("# N = %4d: gamma_c = %.12g\n", n, g);
  std::printf("gamma_c = %.12g\n", m.gamma);
  return convergence;
}

// The profiles h(x) of the modes at the points x, each scaled so its largest |h| is 1, positive.
std::vector<double> mode_profiles(const PlateModel& m, const PlateModes& found, int count,
                                  const std::vector<double>& x) {
  std::vector<double> profiles;
  const std::size_t n2 = std::size_t(2 * m.modes);
  for (int k = 0; k < count; ++k) {
    const std::vector<double> c(found.coefficients.begin() + k * n2, found.coefficients.begin() + (k + 1) * n2);
    std::vector<double> h = plate_profile(m, c, x);
    double peak = 0.0;
    for (double v : h) peak = std::abs(v) > std::abs(peak) ? v : peak;
    for (double& v : h) v /= peak;
    profiles.insert(profiles.end(), h.begin(), h.end());
    std::printf("mode %d: eigenvalue %.10g\n", k, found.eigenvalues[k]);
  }
  return profiles;
}

void write_plate_result(const StabilityArguments& s, const std::vector<std::pair<int, double>>& convergence,
                        const PlateModes& found, const std::vector<double>& x, const std::vector<double>& profiles) {
  namespace plate = schema::plate;
  const PlateModel& m = s.model;
  ResultFile file(s.out);
  auto prov = provenance(1);
  prov[plate::command] = "stability";
  file.write_provenance(prov);
  for (const auto& [name, v] : std::vector<std::pair<const char*, double>>{{plate::length, m.length},
                                                                           {plate::kappa0, m.kappa0},
                                                                           {plate::kappa1, m.kappa1},
                                                                           {plate::kappa_ratio, m.kappa1 / m.kappa0},
                                                                           {plate::E_hat, m.E_hat},
                                                                           {plate::gamma, m.gamma},
                                                                           {plate::modes, double(m.modes)}})
    file.set_attribute(name, v);
  if (s.threshold) {
    file.set_attribute(plate::gamma_c, m.gamma);
    std::vector<double> ns, gs;
    for (const auto& [n, g] : convergence) ns.push_back(n), gs.push_back(g);
    file.write_array(plate::convergence_modes, ns);
    file.write_array(plate::convergence_gamma_c, gs);
  }
  file.write_array(plate::eigenvalues, found.eigenvalues);
  file.write_array(plate::x, x);
  file.write_matrix(plate::profiles, std::size_t(s.count), x.size(), profiles);
  file.write_matrix(plate::coefficients, std::size_t(s.count), std::size_t(2 * m.modes), found.coefficients);
  file.set_status(schema::status::converged);
  file.finish();
}

}  // namespace

int stability_command(const std::vector<std::string>& args) {
  const bool root = Tpetra::getDefaultComm()->getRank() == 0;
  if (std::find(args.begin(), args.end(), "--bilayer") != args.end()) return bilayer_stability_command(args, root);
  StabilityArguments s;
  if (!parse_stability(args, root, s)) return kExitUsage;
  if (const char* problem = stability_problem(s); *problem) {
    if (root) std::fprintf(stderr, "gyrify stability: %s\n%s", problem, usage_of("stability"));
    return kExitUsage;
  }
  if (!root) return kExitConverged;  // a serial computation: rank 0 does it
  PlateModel& m = s.model;
  std::vector<std::pair<int, double>> convergence;
  if (s.threshold) convergence = threshold_convergence(m);
  const PlateModes found = lowest_plate_modes(m, int(s.count));
  std::vector<double> x(static_cast<std::size_t>(s.points));
  for (std::size_t p = 0; p < x.size(); ++p) x[p] = m.length * double(p) / double(x.size());
  write_plate_result(s, convergence, found, x, mode_profiles(m, found, int(s.count), x));
  return kExitConverged;
}

}  // namespace gyrify
