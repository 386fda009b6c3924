#include "engine/assembly/PerturbationField.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <map>

#include <Tpetra_Map.hpp>

#include "engine/assembly/CounterRandom.hpp"
#include "engine/assembly/QuadElement.hpp"
#include "engine/scene/Scales.hpp"

namespace gyrify {
namespace {

std::uint64_t stream_of(const NoiseSpec& noise, int step) { return noise.redraw_each_step ? std::uint64_t(step) : 0; }

using CellLoads = std::array<double, kMaxCellNodes>;

// Sums per owned gray node (in global id order) of `load(cell coords)`'s values (one per node of
// the cell) over the local gray cells.
std::vector<NodalForce> gather(const DofMap& dofs, const std::function<CellLoads(const CellCoords&)>& load) {
  const SlabMesh& mesh = dofs.mesh();
  std::map<std::int64_t, double> sum;
  for (std::int64_t c : dofs.local_cells()) {
    if (mesh.cell_region(c) != Region::Gray) continue;
    const auto n = mesh.cell_nodes(c);
    const auto F = load(mesh.cell_coords(c));
    for (int a = 0; a < n.count; ++a)
      if (dofs.owns(n[a])) sum[n[a]] += F[std::size_t(a)];
  }
  const Map& owned = *dofs.owned_map();
  std::vector<NodalForce> forces;
  forces.reserve(sum.size());
  for (const auto& [n, f] : sum) forces.push_back({n, int(owned.getLocalElement(dofs.dof(n, 1))), f});
  return forces;
}

std::vector<NodalForce> nodal_forces(const DofMap& dofs, const Scene& scene, int step) {
  const ElementShape& shape = dofs.mesh().shape();
  std::vector<NodalForce> forces = gather(dofs, [&](const CellCoords& X) {  // the lumped cell area
    const double area = quad_area(shape, X);
    CellLoads F{};
    for (int a = 0; a < shape.nodes; ++a) F[std::size_t(a)] = shape.lumped[a] * area;
    return F;
  });
  const NoiseSpec& noise = scene.effects.noise;
  const double scale = Scales::of(scene).load();
  for (NodalForce& n : forces) {
    const double xi =
        noise.amplitude * (2.0 * counter_uniform(noise.seed, std::uint64_t(n.node), stream_of(noise, step)) - 1.0);
    n.f_y = (n.f_y * scale) * xi;
  }
  return forces;
}

// The band-limited density as the real part of sum_m c_m z^m, z = exp(2 pi i x / L_b),
// c_m = amplitude * exp(i phi_m).
class BandLimitedDensity {
 public:
  BandLimitedDensity(const Scene& scene, int step) : period_(scene.geometry.width) {
    const NoiseSpec& noise = scene.effects.noise;
    const int M = band_modes(scene);
    const double amplitude = noise.amplitude * Scales::of(scene).load() / std::sqrt(3.0) * std::sqrt(2.0 / M);
    for (int m = 1; m <= M; ++m) {
      const double phi = 2.0 * M_PI * counter_uniform(noise.seed, std::uint64_t(m), stream_of(noise, step));
      c_.push_back(std::polar(amplitude, phi));
    }
  }

  double operator()(double x) const {
    const std::complex<double> z = std::polar(1.0, 2.0 * M_PI * x / period_);
    std::complex<double> zm = z, sum = 0.0;
    for (std::size_t m = 0; m < c_.size(); ++m) {
      // Renormalise every 64 modes so that the recurrence's rounding does not grow.
      if (m % 64 == 63) zm = std::polar(1.0, 2.0 * M_PI * double(m + 1) * x / period_);
      sum += c_[m] * zm;
      zm *= z;
    }
    return sum.real();
  }

 private:
  double period_;
  std::vector<std::complex<double>> c_;
};

std::vector<NodalForce> band_limited_forces(const DofMap& dofs, const Scene& scene, int step) {
  const BandLimitedDensity q(scene, step);
  const ElementShape& shape = dofs.mesh().shape();
  return gather(dofs, [&](const CellCoords& X) {
    CellLoads F{};
    for (const QuadPoint& p : quad_points(shape, X)) {
      const double w = p.weight * q(p.x);
      for (int a = 0; a < shape.nodes; ++a) F[std::size_t(a)] += w * p.N[std::size_t(a)];
    }
    return F;
  });
}

}  // namespace

int band_modes(const Scene& scene) {
  const auto& t = scene.geometry.thickness;
  const double shortest = scene.effects.noise.min_wavelength * (t.base - t.amplitude);
  return std::max(1, int(std::floor(scene.geometry.width / shortest * (1.0 + 1e-12))));
}

double band_limited_density(const Scene& scene, double x, int step) { return BandLimitedDensity(scene, step)(x); }

std::vector<NodalForce> perturbation_forces(const DofMap& dofs, const Scene& scene, int step) {
  return scene.effects.noise.kind == NoiseKind::band_limited ? band_limited_forces(dofs, scene, step)
                                                             : nodal_forces(dofs, scene, step);
}

}  // namespace gyrify
