// gyrify stability: the linear stability of a plate with sinusoidally varying bending rigidity
// on an elastic half-space (docs/physics.md, The analytic model; engine/plate/PlateStability.hpp). L = 1 and
// kappa0 = 1: --kappa-ratio is kappa1 / kappa0, --E-hat is in kappa0 / L^3, gamma in kappa0 / L^2.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <Tpetra_Core.hpp>

#include "apps/Commands.hpp"
#include "apps/Provenance.hpp"
#include "engine/io/ResultFile.hpp"
#include "engine/plate/PlateStability.hpp"

namespace gyrify {

namespace {

const char* kStabilityUsage =
    "usage: gyrify stability [--kappa-ratio R] [--E-hat E] [--gamma G | --threshold] [--modes N]\n"
    "                        [--count K] [--points P] [-o OUT.h5]\n"
    "  R = kappa1 / kappa0 in [0, 1) (default 0), E = E_hat L^3 / kappa0 > 0 (default 2000),\n"
    "  G = gamma L^2 / kappa0 (default 0; --threshold: gamma_c, the buckling threshold),\n"
    "  N Fourier wavenumbers (default 64), K lowest modes reported (default 4), P profile points\n"
    "  (default 512), OUT.h5 (default plate_stability.h5)\n";

bool number(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && !text.empty() && std::isfinite(out);
}

}  // namespace

int stability_command(const std::vector<std::string>& args) {
  const bool root = Tpetra::getDefaultComm()->getRank() == 0;
  PlateModel m;
  bool threshold = false, gamma_given = false;
  double count = 4, points = 512, modes = 64;
  std::string out = "plate_stability.h5";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](double& v) {
      if (i + 1 >= args.size() || !number(args[i + 1], v)) {
        if (root) std::fprintf(stderr, "gyrify stability: %s needs a number\n%s", a.c_str(), kStabilityUsage);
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
      ok = value(m.gamma), gamma_given = true;
    else if (a == "--threshold")
      threshold = true;
    else if (a == "--modes")
      ok = value(modes);
    else if (a == "--count")
      ok = value(count);
    else if (a == "--points")
      ok = value(points);
    else if (a == "-o" && i + 1 < args.size())
      out = args[++i];
    else {
      if (root) std::fprintf(stderr, "gyrify stability: unknown argument '%s'\n%s", a.c_str(), kStabilityUsage);
      return kExitUsage;
    }
    if (!ok) return kExitUsage;
  }
  auto bad = [&](const char* what) {
    if (root) std::fprintf(stderr, "gyrify stability: %s\n%s", what, kStabilityUsage);
    return kExitUsage;
  };
  if (threshold && gamma_given) return bad("--gamma and --threshold exclude each other");
  if (!(m.kappa1 >= 0.0 && m.kappa1 < 1.0)) return bad("--kappa-ratio must be in [0, 1)");
  if (!(m.E_hat > 0.0)) return bad("--E-hat must be > 0");
  if (modes < 1 || modes != std::floor(modes) || modes > 4096) return bad("--modes must be an integer in [1, 4096]");
  m.modes = int(modes);
  if (count < 1 || count != std::floor(count) || count > 2 * modes) return bad("--count must be an integer in [1, 2N]");
  if (points < 2 || points != std::floor(points)) return bad("--points must be an integer >= 2");
  if (!root) return kExitConverged;  // a serial computation: rank 0 does it

  std::vector<std::pair<int, double>> convergence;  // (N, gamma_c)
  if (threshold) {
    for (int n : {m.modes / 4, m.modes / 2, m.modes, 2 * m.modes}) {
      if (n < 1) continue;
      PlateModel c = m;
      c.modes = n;
      convergence.emplace_back(n, buckling_threshold(c));
    }
    m.gamma = convergence[convergence.size() - 2].second;  // at N itself
    for (const auto& [n, g] : convergence) std::printf("# N = %4d: gamma_c = %.12g\n", n, g);
    std::printf("gamma_c = %.12g\n", m.gamma);
  }
  const PlateModes modes_found = lowest_plate_modes(m, int(count));
  std::vector<double> x(static_cast<std::size_t>(points));
  for (std::size_t p = 0; p < x.size(); ++p) x[p] = m.length * double(p) / double(x.size());
  std::vector<double> profiles;
  const std::size_t n2 = std::size_t(2 * m.modes);
  for (int k = 0; k < int(count); ++k) {
    const std::vector<double> c(modes_found.coefficients.begin() + k * n2,
                                modes_found.coefficients.begin() + (k + 1) * n2);
    std::vector<double> h = plate_profile(m, c, x);
    double peak = 0.0;
    for (double v : h) peak = std::abs(v) > std::abs(peak) ? v : peak;
    for (double& v : h) v /= peak;  // largest |h| = 1, positive
    profiles.insert(profiles.end(), h.begin(), h.end());
    std::printf("mode %d: eigenvalue %.10g\n", k, modes_found.eigenvalues[k]);
  }
  ResultFile file(out);
  auto prov = provenance(1);
  prov["command"] = "stability";
  file.write_provenance(prov);
  for (const auto& [name, v] : std::vector<std::pair<const char*, double>>{{"length", m.length},
                                                                           {"kappa0", m.kappa0},
                                                                           {"kappa1", m.kappa1},
                                                                           {"kappa_ratio", m.kappa1 / m.kappa0},
                                                                           {"E_hat", m.E_hat},
                                                                           {"gamma", m.gamma},
                                                                           {"modes", double(m.modes)}})
    file.set_attribute(name, v);
  if (threshold) {
    file.set_attribute("gamma_c", m.gamma);
    std::vector<double> ns, gs;
    for (const auto& [n, g] : convergence) ns.push_back(n), gs.push_back(g);
    file.write_array("/convergence/modes", ns);
    file.write_array("/convergence/gamma_c", gs);
  }
  file.write_array("/modes/eigenvalues", modes_found.eigenvalues);
  file.write_array("/modes/x", x);
  file.write_matrix("/modes/profiles", std::size_t(count), x.size(), profiles);
  file.write_matrix("/modes/coefficients", std::size_t(count), n2, modes_found.coefficients);
  file.set_status("converged");
  file.finish();
  return kExitConverged;
}

}  // namespace gyrify
