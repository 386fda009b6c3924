// The observables a scene asks for (observables.compute), measured at one growth step on the
// deformed top surface and gray/white interface of a slab mesh: the /steps/ series of the
// result file and the spectrum stored with the fields. Only the groups asked for are computed.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/mesh/SlabMesh.hpp"
#include "engine/observables/SurfaceObservables.hpp"

namespace gyrify {

// The nodes whose displacement observe_surface needs: the top-surface row, then the
// gray/white interface row, each column by column (x increasing).
std::vector<std::int64_t> surface_nodes(const SlabMesh& mesh);

struct StepObservations {
  std::map<std::string, double> series;  // /steps/<name> values of the groups asked for
  std::vector<double> spectrum;          // |h_m|^2, m = 1 .. nx/2 (empty unless asked for)
};

// `u_surface`: the displacement (x, y) of surface_nodes(mesh), in that order. With a share the
// costly loops are split over its parts (SurfaceShare): call it on every part.
StepObservations observe_surface(const SlabMesh& mesh, const ObservablesSpec& spec,
                                 const std::vector<double>& u_surface, const SurfaceShare& share = {});

}  // namespace gyrify
