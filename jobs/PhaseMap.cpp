#include "jobs/PhaseMap.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <tuple>

#include "engine/io/ResultFile.hpp"
#include "engine/io/ResultSchema.hpp"
#include "engine/mesh/SlabMesh.hpp"
#include "jobs/Extrapolation.hpp"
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

// The last value of a /steps series, NaN without it.
double last_step_value(const ResultReader& r, const char* name) {
  if (!r.has(schema::step_path(name))) return kNaN;
  const std::vector<double> v = r.step_series(name);
  return v.empty() ? kNaN : v.back();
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

// The sweep's refinement axis: mesh.cells_across, mesh.level or mesh.cells_x (finer: larger),
// growth.step (finer: smaller), or "" when none varies.
std::string resolution_key(const SweepSpec& spec) {
  for (const SweepAxis& a : spec.axes)
    if (a.key == "mesh.cells_across" || a.key == "mesh.level" || a.key == "mesh.cells_x" || a.key == "growth.step")
      return a.key;
  return "";
}

// The point's place on the refinement axis, increasing from the coarsest to the finest.
double resolution_of(const SweepPoint& p, const std::string& key) {
  if (key == "mesh.cells_across") return double(p.scene.mesh.cells_across);
  if (key == "mesh.level") return double(p.scene.mesh.level);
  if (key == "mesh.cells_x") return double(p.scene.mesh.cells_x);
  if (key == "growth.step") return -p.scene.growth.step;
  return 0.0;
}

// What the extrapolation calls h: for mesh.cells_across the size of the square cells across the
// thinnest cortex, (T0 - A) / k; the column width L_b / nx for the other mesh axes; the increment
// for growth.step.
double cell_size_of(const SweepPoint& p, const std::string& key, const MeshSize& size) {
  const ThicknessSpec& t = p.scene.geometry.thickness;
  if (key == "growth.step") return p.scene.growth.step;
  if (key == "mesh.cells_across") return (t.base - t.amplitude) / p.scene.mesh.cells_across;
  return p.scene.geometry.width / size.nx;
}

// The map being reduced: its axes and, per (resolution, T0, A, seed) slot or (resolution, T0, A)
// cell, its values. Resolutions run from the coarsest to the finest (increasing level or cells_x).
struct MapData {
  bool by_fraction = false;
  std::string resolution_key;
  std::vector<double> resolutions, t0s, as, seeds;
  std::size_t nR = 0, nT = 0, nA = 0, nS = 0;
  std::vector<double> index, status;                                         // per slot
  std::vector<double> A, A_over_T0;                                          // per (T0, A) cell
  std::vector<double> h, cells;                                              // per (resolution, T0, A) cell
  std::vector<double> theta_c, theta_b, wavelength, thickness_ratio, folds;  // per slot
  std::string failures;

  std::size_t cell(std::size_t r, std::size_t t, std::size_t a) const { return (r * nT + t) * nA + a; }
};

MapData map_axes(const SweepSpec& spec, const std::vector<SweepPoint>& points) {
  MapData m;
  m.by_fraction =
      std::any_of(spec.axes.begin(), spec.axes.end(), [](const SweepAxis& a) { return a.key == kAmplitudeFraction; });
  m.resolution_key = resolution_key(spec);
  for (const SweepPoint& p : points) {
    m.resolutions.push_back(resolution_of(p, m.resolution_key));
    m.t0s.push_back(p.scene.geometry.thickness.base);
    m.as.push_back(a_value(p, m.by_fraction));
    m.seeds.push_back(double(p.scene.effects.noise.seed));
  }
  m.resolutions = distinct(m.resolutions);
  m.t0s = distinct(m.t0s);
  m.as = distinct(m.as);
  m.seeds = distinct(m.seeds);
  m.nR = m.resolutions.size(), m.nT = m.t0s.size(), m.nA = m.as.size(), m.nS = m.seeds.size();
  const std::size_t cells = m.nR * m.nT * m.nA, slots = cells * m.nS;
  m.index.assign(slots, -1.0);
  m.status.assign(slots, double(PointState::pending));
  m.A.assign(m.nT * m.nA, kNaN);
  m.A_over_T0.assign(m.nT * m.nA, kNaN);
  m.h.assign(cells, kNaN);
  m.cells.assign(cells, kNaN);
  m.theta_c.assign(slots, kNaN);
  m.theta_b.assign(slots, kNaN);
  m.wavelength.assign(slots, kNaN);
  m.thickness_ratio.assign(slots, kNaN);
  m.folds.assign(slots, kNaN);
  return m;
}

// One point's state and, when done, its values into the map.
void read_point(const SweepSpec& spec, const SweepPoint& p, std::size_t n_points, MapData& m, PhaseMapSummary& sum) {
  const double T0 = p.scene.geometry.thickness.base;
  const std::size_t level = position(m.resolutions, resolution_of(p, m.resolution_key)), t = position(m.t0s, T0),
                    a = position(m.as, a_value(p, m.by_fraction)),
                    s = position(m.seeds, double(p.scene.effects.noise.seed));
  const std::size_t cell = m.cell(level, t, a), slot = cell * m.nS + s;
  if (m.index[slot] >= 0)
    throw SweepError(spec.path + ": points " + std::to_string(int(m.index[slot])) + " and " + std::to_string(p.index) +
                     " have the same T0, A, seed and mesh: the sweep varies another key, which a phase map over "
                     "(T0, A) cannot show");
  m.index[slot] = p.index;
  m.A[t * m.nA + a] = p.scene.geometry.thickness.amplitude;
  m.A_over_T0[t * m.nA + a] = p.scene.geometry.thickness.amplitude / T0;
  const MeshSize size = mesh_size(p.scene);
  m.h[cell] = cell_size_of(p, m.resolution_key, size);
  m.cells[cell] = double(size.cells);
  const std::string result = point_result(spec, p.index, n_points);
  const PointStatus st = point_status(result, p.hash);
  m.status[slot] = double(st.state);  // the state is its code (schema::PointState)
  if (st.state == PointState::failed) {
    ++sum.failed;
    m.failures += "point " + std::to_string(p.index) + " (" + describe_parameters(p) + "): " + st.detail + "\n";
  }
  if (st.state != PointState::done && st.state != PointState::failed) return;
  // theta_c and theta_bifurcation stand once reached, whatever happened later in the run; the
  // last step's values are the state at growth.stop only for a run that got there.
  const ResultReader r(result);
  m.theta_c[slot] = attribute_or_nan(r, schema::attribute::theta_c);
  m.theta_b[slot] = attribute_or_nan(r, schema::attribute::theta_bifurcation);
  if (st.state != PointState::done) return;
  ++sum.done;
  m.wavelength[slot] = last_step_value(r, schema::step::mean_wavelength);
  m.thickness_ratio[slot] =
      last_step_value(r, schema::step::sulcal_thickness) / last_step_value(r, schema::step::gyral_thickness);
  m.folds[slot] = last_step_value(r, schema::step::folds);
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

// The last of `blocks` equal blocks of v (the finest mesh's part of a per-resolution array).
std::vector<double> finest(const std::vector<double>& v, std::size_t blocks) {
  const std::size_t n = v.size() / blocks;
  return std::vector<double>(v.end() - std::ptrdiff_t(n), v.end());
}

// The per-resolution arrays of one quantity and its extrapolation to the refined mesh, per cell.
void write_refinement(ResultFile& out, const MapData& m, const std::string& name, const std::vector<double>& per_seed,
                      const std::vector<double>& mean) {
  const std::size_t nR = m.nR, nT = m.nT, nA = m.nA, nS = m.nS;
  out.write_array(name + map::by_resolution_suffix, {nR, nT, nA}, mean);
  out.write_array(name + map::per_seed_by_resolution_suffix, {nR, nT, nA, nS}, per_seed);
  std::vector<double> value(nT * nA), error(nT * nA), order(nT * nA), method(nT * nA);
  for (std::size_t c = 0; c < nT * nA; ++c) {
    std::vector<double> h, v;
    for (std::size_t r = 0; r < nR; ++r) h.push_back(m.h[r * nT * nA + c]), v.push_back(mean[r * nT * nA + c]);
    Extrapolated e{std::nan(""), std::nan(""), std::nan(""), ExtrapolationMethod::none};
    try {
      e = extrapolate(h, v);
    } catch (const std::invalid_argument&) {  // two resolutions with the same h (one mesh): not extrapolated
    }
    value[c] = e.value, error[c] = e.error, order[c] = e.order, method[c] = double(e.method);
  }
  out.write_array(name + map::extrapolated_suffix, {nT, nA}, value);
  out.write_array(name + map::error_suffix, {nT, nA}, error);
  out.write_array(name + map::order_suffix, {nT, nA}, order);
  out.write_array(name + map::method_suffix, {nT, nA}, method);
}

void write_quantities(ResultFile& out, const MapData& m) {
  const std::size_t nR = m.nR, nT = m.nT, nA = m.nA, nS = m.nS;
  const std::vector<double>* values[] = {&m.theta_c, &m.theta_b, &m.wavelength, &m.thickness_ratio,
                                         &m.folds};  // in map::quantities' order
  static_assert(std::size(values) == std::size(map::quantities));
  for (std::size_t q = 0; q < std::size(values); ++q) {
    const std::string name = std::string("/") + map::quantities[q];
    std::vector<double> mean, std_dev, count;
    seed_statistics(*values[q], nS, mean, std_dev, count);
    out.write_array(name, {nT, nA}, finest(mean, nR));
    out.write_array(name + map::std_suffix, {nT, nA}, finest(std_dev, nR));
    out.write_array(name + map::count_suffix, {nT, nA}, finest(count, nR));
    out.write_array(name + map::per_seed_suffix, {nT, nA, nS}, finest(*values[q], nR));
    if (nR > 1) write_refinement(out, m, name, *values[q], mean);
  }
  if (nR == 1) return;
  std::vector<double> axis = m.resolutions;  // as the sweep gives them (growth.step: positive)
  if (m.resolution_key == "growth.step")
    for (double& v : axis) v = -v;
  out.write_array(map::resolution, {nR}, axis);
  out.write_array(map::cell_size, {nR, nT, nA}, m.h);
  out.write_array(map::cells, {nR, nT, nA}, m.cells);
  out.write_array(map::status_by_resolution, {nR, nT, nA, nS}, m.status);
  out.set_attribute(map::resolution_key, m.resolution_key);
  out.set_attribute(map::extrapolation_codes, schema::extrapolation_codes_text);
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
  write_quantities(out, m);
  out.write_array(map::status, {nT, nA, nS}, finest(m.status, m.nR));
  out.write_array(map::point_index, {nT, nA, nS}, finest(m.index, m.nR));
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
