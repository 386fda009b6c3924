// The XDMF index of a result file: a small XML file next to OUT.h5 through which ParaView (or
// VisIt) opens the stored fields directly, one grid per stored growth step (a temporal
// collection over theta). It holds no data, only references into the HDF5 file:
//   geometry     reference nodes + displacement of that step (the deformed slab), XY
//   topology     /mesh/cells, quadrilaterals
//   attributes   u_x, u_y (nodes), region (cells: 0 white matter, 1 gray matter)
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gyrify {

struct XdmfLayout {
  std::string h5_name;  // the result file, as the index refers to it (same directory)
  std::size_t n_nodes = 0;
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
