// The slab as a picture draws it: the periodic seam cut open. The mesh is periodic in x (its last
// column of cells joins column nx - 1 to column 0), so a viewer that draws the cells as given
// stretches the seam's cells across the whole slab. The view repeats the nodes of column 0 once
// more at x + L_b and gives the seam's cells those copies: every cell is then drawn where it is,
// and the view's nodes carry the mesh's displacement (a copy carries its source node's). Written
// to the view file OUT.viz.h5 for ParaView (engine/io/XdmfIndex.hpp, docs/observables.md).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/mesh/SlabMesh.hpp"

namespace gyrify {

struct SeamView {
  std::vector<std::int64_t> source;  // mesh node of each view node: the mesh's nodes, then the copies
  std::vector<double> reference;     // 2 per view node: the copies at x + L_b
  std::vector<std::int64_t> cells;   // the mesh's nodes of each cell, in its order; the seam's cells on the copies
};

SeamView seam_view(const SlabMesh& mesh);

}  // namespace gyrify
