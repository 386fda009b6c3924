// The XDMF index of a result file: a small XML file next to OUT.h5 through which ParaView (or
// VisIt) opens the stored fields directly, one grid per stored growth step (a temporal
// collection over theta). It holds no data, only references into the HDF5 file, to the seam-cut
// view of the slab (engine/mesh/SeamView.hpp: the seam's cells drawn where they are):
//   geometry     /viz/points/<k>, the deformed positions of the view's nodes, XY
//   topology     /viz/cells, quadrilaterals
//   attributes   displacement (nodes, 2 components, cm), region (cells: 0 white, 1 gray matter)
// Every reference is a plain HDF5 dataset: ParaView 5.11's default XDMF reader (Xdmf3ReaderS)
// crashes on a geometry computed by an XDMF Function and skips HyperSlab attributes
// (docs/observables.md, Opening a result in ParaView).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gyrify {

struct XdmfLayout {
  std::string h5_name;  // the result file, as the index refers to it (same directory)
  std::size_t n_nodes = 0;  // of the seam-cut view
  std::size_t n_cells = 0;
  std::vector<double> thetas;  // growth of each stored field, in order
};

// The XML text of the index.
std::string xdmf_text(const XdmfLayout& layout);

// "<dir>/<stem>.xdmf" for "<dir>/<stem>.h5" (else path + ".xdmf").
std::string xdmf_path_for(const std::string& h5_path);

// Writes the index to `path` through a temporary file renamed into place; throws
// std::runtime_error on failure.
void write_xdmf(const std::string& path, const XdmfLayout& layout);

}  // namespace gyrify
