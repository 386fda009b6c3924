#include "engine/mesh/SeamView.hpp"

namespace gyrify {

SeamView seam_view(const SlabMesh& mesh) {
  SeamView v;
  const std::int64_t n = mesh.num_nodes();
  const int columns = mesh.node_columns(), rows = mesh.top_row() + 1;
  v.source.reserve(std::size_t(n + rows));
  v.reference.reserve(2 * v.source.capacity());
  for (std::int64_t k = 0; k < n; ++k) {
    const auto p = mesh.node_position(k);
    v.source.push_back(k);
    v.reference.insert(v.reference.end(), {p[0], p[1]});
  }
  // The copy of node (0, J) is view node n + J.
  for (int j = 0; j < rows; ++j) {
    const std::int64_t k = std::int64_t(j) * columns;
    const auto p = mesh.node_position(k);
    v.source.push_back(k);
    v.reference.insert(v.reference.end(), {p[0] + mesh.width(), p[1]});
  }
  v.cells.reserve(std::size_t(mesh.nodes_per_cell() * mesh.num_cells()));
  for (std::int64_t c = 0; c < mesh.num_cells(); ++c) {
    const bool seam = c % mesh.nx() == mesh.nx() - 1;  // its right-hand nodes are on lattice column 0
    for (const std::int64_t k : mesh.cell_nodes(c)) v.cells.push_back(seam && k % columns == 0 ? n + k / columns : k);
  }
  return v;
}

}  // namespace gyrify
