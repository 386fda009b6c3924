#include "jobs/PhaseMap.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <tuple>

#include "engine/io/ResultFile.hpp"
#include "engine/io/ResultSchema.hpp"
#include "jobs/PointStatus.hpp"

namespace gyrify {

namespace map = schema::phase_map;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Position of x among sorted distinct values (exact: the values come from the same expansion).
std::size_t position(const std::vector<double>& sorted, double x) {
  return std::size_t(std::lower_bound(sorted.begin(), sorted.end(), x) - sorted.begin());
}

std::vector<double> distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

double attribute_or_nan(const ResultReader& r, const char* name) {
  try {
    return r.numeric_attribute(name);
  } catch (const std::exception&) {
    return kNaN;
  }
}

// Mean, sample standard deviation and count of the finite values of each cell's seeds.
void seed_statistics(const std::vector<double>& per_seed, std::size_t seeds, std::vector<double>& mean,
                     std::vector<double>& std_dev, std::vector<double>& count) {
  const std::size_t cells = per_seed.size() / seeds;
  mean.assign(cells, kNaN);
  std_dev.assign(cells, kNaN);
  count.assign(cells, 0.0);
  for (std::size_t c = 0; c < cells; ++c) {
    double sum = 0.0, n = 0.0;
    for (std::size_t s = 0; s < seeds; ++s)
      if (std::isfinite(per_seed[c * seeds + s])) sum += per_seed[c * seeds + s], n += 1.0;
    count[c] = n;
    if (n == 0) continue;
    mean[c] = sum / n;
    if (n < 2) continue;
    double sq = 0.0;
    for (std::size_t s = 0; s < seeds; ++s)
      if (std::isfinite(per_seed[c * seeds + s])) sq += std::pow(per_seed[c * seeds + s] - mean[c], 2);
    std_dev[c] = std::sqrt(sq / (n - 1.0));
  }
}

}  // namespace

PhaseMapSummary reduce_phase_map(const SweepSpec& spec, const std::vector<SweepPoint>& points,
                                 const std::string& output_path, const std::string& version, const std::string& date) {
  const bool by_fraction =
      std::any_of(spec.axes.begin(), spec.axes.end(), [](const SweepAxis& a) { return a.key == kAmplitudeFraction; });
  auto a_value = [&](const SweepPoint& p) {
    const double T0 = p.scene.geometry.thickness.base, A = p.scene.geometry.thickness.amplitude;
    if (!by_fraction) return A;
    for (const auto& [k, v] : p.parameters)
      if (k == kAmplitudeFraction) return std::stod(v);
    return A / T0;
  };
  std::vector<double> t0s, as, seeds;
  for (const SweepPoint& p : points) {
    t0s.push_back(p.scene.geometry.thickness.base);
    as.push_back(a_value(p));
    seeds.push_back(double(p.scene.effects.noise.seed));
  }
  t0s = distinct(t0s);
  as = distinct(as);
  seeds = distinct(seeds);
  const std::size_t nT = t0s.size(), nA = as.size(), nS = seeds.size();
  const std::size_t cells = nT * nA, slots = cells * nS;

  std::vector<double> index(slots, -1.0), status(slots, 2.0), A(cells, kNaN), A_over_T0(cells, kNaN);
  std::vector<double> theta_c(slots, kNaN), theta_b(slots, kNaN), wavelength(slots, kNaN);
  PhaseMapSummary summary;
  summary.points = points.size();
  std::string failures;
  for (const SweepPoint& p : points) {
    const double T0 = p.scene.geometry.thickness.base;
    const std::size_t t = position(t0s, T0), a = position(as, a_value(p)),
                      s = position(seeds, double(p.scene.effects.noise.seed));
    const std::size_t slot = (t * nA + a) * nS + s;
    if (index[slot] >= 0)
      throw SweepError(spec.path + ": points " + std::to_string(int(index[slot])) + " and " + std::to_string(p.index) +
                       " have the same T0, A and seed: the sweep varies another key, which a phase map over "
                       "(T0, A) cannot show");
    index[slot] = p.index;
    A[t * nA + a] = p.scene.geometry.thickness.amplitude;
    A_over_T0[t * nA + a] = p.scene.geometry.thickness.amplitude / T0;
    const std::string result = point_result(spec, p.index, points.size());
    const PointStatus st = point_status(result, p.hash);
    status[slot] = double(st.state);  // the state is its code (schema::PointState)
    if (st.state == PointState::failed) {
      ++summary.failed;
      failures += "point " + std::to_string(p.index) + " (" + describe_parameters(p) + "): " + st.detail + "\n";
    }
    if (st.state != PointState::done) continue;
    ++summary.done;
    const ResultReader r(result);
    theta_c[slot] = attribute_or_nan(r, schema::attribute::theta_c);
    theta_b[slot] = attribute_or_nan(r, schema::attribute::theta_bifurcation);
    if (r.has(schema::step_path(schema::step::mean_wavelength))) {
      const std::vector<double> w = r.step_series(schema::step::mean_wavelength);
      if (!w.empty()) wavelength[slot] = w.back();
    }
  }
  summary.missing = summary.points - summary.done - summary.failed;
  for (std::size_t c = 0; c < cells; ++c) {  // cells without any point (zip sweeps)
    const std::size_t t = c / nA;
    if (std::isnan(A[c])) {
      A[c] = by_fraction ? as[c % nA] * t0s[t] : as[c % nA];
      A_over_T0[c] = by_fraction ? as[c % nA] : as[c % nA] / t0s[t];
    }
  }

  std::filesystem::path dir = std::filesystem::path(output_path).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  ResultFile out(output_path);
  out.write_array(map::T0, {nT}, t0s);
  out.write_array(map::A, {nT, nA}, A);
  out.write_array(map::A_over_T0, {nT, nA}, A_over_T0);
  out.write_array(map::a_axis, {nA}, as);
  out.write_array(map::seed, {nS}, seeds);
  const std::vector<double>* values[] = {&theta_c, &theta_b, &wavelength};  // in map::quantities' order
  static_assert(std::size(values) == std::size(map::quantities));
  for (std::size_t q = 0; q < std::size(values); ++q) {
    const std::string name = std::string("/") + map::quantities[q];
    std::vector<double> mean, std_dev, count;
    seed_statistics(*values[q], nS, mean, std_dev, count);
    out.write_array(name, {nT, nA}, mean);
    out.write_array(name + map::std_suffix, {nT, nA}, std_dev);
    out.write_array(name + map::count_suffix, {nT, nA}, count);
    out.write_array(name + map::per_seed_suffix, {nT, nA, nS}, *values[q]);
  }
  out.write_array(map::status, {nT, nA, nS}, status);
  out.write_array(map::point_index, {nT, nA, nS}, index);
  out.set_attribute(map::a_axis_name, by_fraction ? "A_over_T0" : "A");
  out.set_attribute(map::status_codes, schema::status_codes_text);
  out.set_attribute(schema::attribute::sweep_path, std::filesystem::absolute(spec.path).lexically_normal().string());
  out.set_attribute(map::sweep_text, spec.text);
  out.set_attribute(schema::attribute::git_hash, version);
  out.set_attribute(schema::attribute::date, date);
  out.set_attribute(map::points, double(summary.points));
  out.set_attribute(map::points_done, double(summary.done));
  out.set_attribute(map::points_failed, double(summary.failed));
  out.set_attribute(map::points_missing, double(summary.missing));
  out.set_attribute(map::failures, failures);
  out.finish();
  return summary;
}

}  // namespace gyrify
