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

// A point's value on the map's A axis: A/T0 when the sweep varies it, else A.
double a_value(const SweepPoint& p, bool by_fraction) {
  const double T0 = p.scene.geometry.thickness.base, A = p.scene.geometry.thickness.amplitude;
  if (!by_fraction) return A;
  for (const auto& [k, v] : p.parameters)
    if (k == kAmplitudeFraction) return std::stod(v);
  return A / T0;
}

// The map being reduced: its axes and, per (T0, A, seed) slot or (T0, A) cell, its values.
struct MapData {
  bool by_fraction = false;
  std::vector<double> t0s, as, seeds;
  std::size_t nT = 0, nA = 0, nS = 0;
  std::vector<double> index, status, A, A_over_T0;   // slots, slots, cells, cells
  std::vector<double> theta_c, theta_b, wavelength;  // slots
  std::string failures;
};

MapData map_axes(const SweepSpec& spec, const std::vector<SweepPoint>& points) {
  MapData m;
  m.by_fraction =
      std::any_of(spec.axes.begin(), spec.axes.end(), [](const SweepAxis& a) { return a.key == kAmplitudeFraction; });
  for (const SweepPoint& p : points) {
    m.t0s.push_back(p.scene.geometry.thickness.base);
    m.as.push_back(a_value(p, m.by_fraction));
    m.seeds.push_back(double(p.scene.effects.noise.seed));
  }
  m.t0s = distinct(m.t0s);
  m.as = distinct(m.as);
  m.seeds = distinct(m.seeds);
  m.nT = m.t0s.size(), m.nA = m.as.size(), m.nS = m.seeds.size();
  const std::size_t cells = m.nT * m.nA, slots = cells * m.nS;
  m.index.assign(slots, -1.0);
  m.status.assign(slots, double(PointState::pending));
  m.A.assign(cells, kNaN);
  m.A_over_T0.assign(cells, kNaN);
  m.theta_c.assign(slots, kNaN);
  m.theta_b.assign(slots, kNaN);
  m.wavelength.assign(slots, kNaN);
  return m;
}

// One point's state and, when done, its values into the map.
void read_point(const SweepSpec& spec, const SweepPoint& p, std::size_t n_points, MapData& m, PhaseMapSummary& sum) {
  const double T0 = p.scene.geometry.thickness.base;
  const std::size_t t = position(m.t0s, T0), a = position(m.as, a_value(p, m.by_fraction)),
                    s = position(m.seeds, double(p.scene.effects.noise.seed));
  const std::size_t cell = t * m.nA + a, slot = cell * m.nS + s;
  if (m.index[slot] >= 0)
    throw SweepError(spec.path + ": points " + std::to_string(int(m.index[slot])) + " and " + std::to_string(p.index) +
                     " have the same T0, A and seed: the sweep varies another key, which a phase map over "
                     "(T0, A) cannot show");
  m.index[slot] = p.index;
  m.A[cell] = p.scene.geometry.thickness.amplitude;
  m.A_over_T0[cell] = p.scene.geometry.thickness.amplitude / T0;
  const std::string result = point_result(spec, p.index, n_points);
  const PointStatus st = point_status(result, p.hash);
  m.status[slot] = double(st.state);  // the state is its code (schema::PointState)
  if (st.state == PointState::failed) {
    ++sum.failed;
    m.failures += "point " + std::to_string(p.index) + " (" + describe_parameters(p) + "): " + st.detail + "\n";
  }
  if (st.state != PointState::done) return;
  ++sum.done;
  const ResultReader r(result);
  m.theta_c[slot] = attribute_or_nan(r, schema::attribute::theta_c);
  m.theta_b[slot] = attribute_or_nan(r, schema::attribute::theta_bifurcation);
  if (r.has(schema::step_path(schema::step::mean_wavelength))) {
    const std::vector<double> w = r.step_series(schema::step::mean_wavelength);
    if (!w.empty()) m.wavelength[slot] = w.back();
  }
}

// A and A/T0 of the cells no point fell into (zip sweeps), from the axes.
void fill_empty_cells(MapData& m) {
  for (std::size_t c = 0; c < m.A.size(); ++c) {
    const double T0 = m.t0s[c / m.nA], a = m.as[c % m.nA];
    if (std::isnan(m.A[c])) {
      m.A[c] = m.by_fraction ? a * T0 : a;
      m.A_over_T0[c] = m.by_fraction ? a : a / T0;
    }
  }
}

void write_phase_map(const std::string& output_path, const SweepSpec& spec, const MapData& m,
                     const PhaseMapSummary& summary, const std::string& version, const std::string& date) {
  const std::size_t nT = m.nT, nA = m.nA, nS = m.nS;
  std::filesystem::path dir = std::filesystem::path(output_path).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  ResultFile out(output_path);
  out.write_array(map::T0, {nT}, m.t0s);
  out.write_array(map::A, {nT, nA}, m.A);
  out.write_array(map::A_over_T0, {nT, nA}, m.A_over_T0);
  out.write_array(map::a_axis, {nA}, m.as);
  out.write_array(map::seed, {nS}, m.seeds);
  const std::vector<double>* values[] = {&m.theta_c, &m.theta_b, &m.wavelength};  // in map::quantities' order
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
  out.write_array(map::status, {nT, nA, nS}, m.status);
  out.write_array(map::point_index, {nT, nA, nS}, m.index);
  out.set_attribute(map::a_axis_name, m.by_fraction ? "A_over_T0" : "A");
  out.set_attribute(map::status_codes, schema::status_codes_text);
  out.set_attribute(schema::attribute::sweep_path, std::filesystem::absolute(spec.path).lexically_normal().string());
  out.set_attribute(map::sweep_text, spec.text);
  out.set_attribute(schema::attribute::git_hash, version);
  out.set_attribute(schema::attribute::date, date);
  out.set_attribute(map::points, double(summary.points));
  out.set_attribute(map::points_done, double(summary.done));
  out.set_attribute(map::points_failed, double(summary.failed));
  out.set_attribute(map::points_missing, double(summary.missing));
  out.set_attribute(map::failures, m.failures);
  out.finish();
}

}  // namespace

PhaseMapSummary reduce_phase_map(const SweepSpec& spec, const std::vector<SweepPoint>& points,
                                 const std::string& output_path, const std::string& version, const std::string& date) {
  MapData m = map_axes(spec, points);
  PhaseMapSummary summary;
  summary.points = points.size();
  for (const SweepPoint& p : points) read_point(spec, p, points.size(), m, summary);
  summary.missing = summary.points - summary.done - summary.failed;
  fill_empty_cells(m);
  write_phase_map(output_path, spec, m, summary, version, date);
  return summary;
}

}  // namespace gyrify
