#include "engine/observables/StepObservables.hpp"

#include <stdexcept>
#include "engine/io/ResultSchema.hpp"

#include "engine/observables/SelfIntersection.hpp"
#include "engine/observables/SurfaceObservables.hpp"

namespace gyrify {

std::vector<std::int64_t> surface_nodes(const SlabMesh& mesh) {
  std::vector<std::int64_t> nodes;
  for (int row : {mesh.top_row(), mesh.interface_row()})
    for (int i = 0; i < mesh.node_columns(); ++i) nodes.push_back(mesh.node_id(i, row));
  return nodes;
}

StepObservations observe_surface(const SlabMesh& mesh, const ObservablesSpec& spec,
                                 const std::vector<double>& u_surface, const SurfaceShare& share) {
  const auto nodes = surface_nodes(mesh);
  if (u_surface.size() != 2 * nodes.size())
    throw std::invalid_argument("observe_surface: need 2 displacement values per surface node");
  SurfaceGeometry g;
  g.width = mesh.width();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const auto p = mesh.node_position(nodes[k]);
    const bool top = k < std::size_t(mesh.node_columns());
    auto& out = top ? g.top : g.interface;
    out.insert(out.end(), {p[0] + u_surface[2 * k], p[1] + u_surface[2 * k + 1]});
    if (top) {
      g.X.push_back(p[0]);
      g.top_uy.push_back(u_surface[2 * k + 1]);
    }
  }
  // A fold is a sulcus at least a quarter of the mean (reference) cortical thickness deep.
  double thickness = 0.0;
  for (int i = 0; i < mesh.node_columns(); ++i)
    thickness += mesh.node_position(mesh.node_id(i, mesh.top_row()))[1] -
                 mesh.node_position(mesh.node_id(i, mesh.interface_row()))[1];
  g.fold_depth = 0.25 * thickness / mesh.node_columns();
  SurfaceSelection what;
  what.contour_length = spec.wants(schema::group::contour_length);
  what.curvature = spec.wants(schema::group::curvature);
  what.thickness = spec.wants(schema::group::thickness);
  what.spectrum = spec.wants(schema::group::spectrum);
  what.folds = spec.wants(schema::group::folds);

  StepObservations obs;
  auto& v = obs.series;
  if (what.contour_length || what.curvature || what.thickness || what.spectrum || what.folds) {
    SurfaceObservables o = measure_surface(g, what, share);
    if (what.contour_length) v[schema::step::contour_length] = o.contour_length;
    if (what.curvature) v[schema::step::mean_sq_curvature] = o.mean_sq_curvature;
    if (what.thickness) {
      v[schema::step::mean_thickness] = o.mean_thickness;
      v[schema::step::sulcal_thickness] = o.sulcal_thickness;
      v[schema::step::gyral_thickness] = o.gyral_thickness;
    }
    if (what.spectrum) {
      v[schema::step::mean_wavenumber] = o.mean_wavenumber;
      v[schema::step::mean_wavelength] = o.mean_wavelength;
      obs.spectrum = std::move(o.spectrum);
    }
    if (what.folds) v[schema::step::folds] = o.folds;
  }
  if (spec.wants(schema::group::self_intersections))
    v[schema::step::self_intersections] = double(count_self_intersections(g.top, g.width));
  return obs;
}

}  // namespace gyrify
