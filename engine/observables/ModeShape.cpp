#include "engine/observables/ModeShape.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "engine/observables/SurfaceObservables.hpp"

namespace gyrify {

namespace {

constexpr double kTie = 1e-6;  // |v_y| this close to the largest counts as a tie

void check_size(const SlabMesh& mesh, const std::vector<double>& mode) {
  if (mode.size() != 2 * std::size_t(mesh.num_nodes()))
    throw std::invalid_argument("a mode needs 2 values per mesh node");
}

double top_uy(const SlabMesh& mesh, const std::vector<double>& mode, int i) {
  return mode[2 * std::size_t(mesh.node_id(i, mesh.top_row())) + 1];
}

}  // namespace

void normalise_mode(const SlabMesh& mesh, std::vector<double>& mode) {
  check_size(mesh, mode);
  double largest = 0.0;
  for (int i = 0; i < mesh.node_columns(); ++i) largest = std::max(largest, std::abs(top_uy(mesh, mode, i)));
  if (!(largest > 0.0) || !std::isfinite(largest))
    throw std::invalid_argument("the mode does not move the top surface");
  double crest = 0.0;  // v_y at the first (in x) top node of the largest |v_y|
  for (int i = 0; i < mesh.node_columns() && crest == 0.0; ++i) {
    const double v = top_uy(mesh, mode, i);
    if (std::abs(v) >= (1.0 - kTie) * largest) crest = v;
  }
  for (double& v : mode) v /= crest;  // the crest's own v_y exactly 1
}

ModeWavelength mode_wavelength(const SlabMesh& mesh, const std::vector<double>& mode) {
  check_size(mesh, mode);
  SurfaceGeometry g;  // the reference surface: only the spectrum of v_y is asked for
  g.width = mesh.width();
  for (int i = 0; i < mesh.node_columns(); ++i) {
    const auto top = mesh.node_position(mesh.node_id(i, mesh.top_row()));
    const auto interface = mesh.node_position(mesh.node_id(i, mesh.interface_row()));
    g.X.push_back(top[0]);
    g.top.insert(g.top.end(), {top[0], top[1]});
    g.interface.insert(g.interface.end(), {interface[0], interface[1]});
    g.top_uy.push_back(top_uy(mesh, mode, i));
  }
  SurfaceSelection what;
  what.contour_length = what.curvature = what.thickness = what.folds = false;
  const SurfaceObservables o = measure_surface(g, what);
  ModeWavelength w;
  double peak = -1.0;
  for (std::size_t m = 0; m < o.spectrum.size(); ++m)
    if (o.spectrum[m] > peak) {
      peak = o.spectrum[m];
      w.n = int(m + 1);
    }
  if (w.n == 0) throw std::invalid_argument("the top surface has no Fourier mode");
  w.wavelength = mesh.width() / double(w.n);
  return w;
}

}  // namespace gyrify
