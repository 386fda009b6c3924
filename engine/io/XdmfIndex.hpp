// What ParaView (or VisIt) opens for a finished result OUT.h5: the view file OUT.viz.h5, the
// stored fields on the seam-cut mesh (engine/mesh/SeamView.hpp: the seam's cells drawn where they
// are), and the XDMF index OUT.xdmf, one grid per stored growth step (a temporal collection over
// theta) of references into the view file:
//   geometry     /viz/points/<k>, the deformed positions of the view's nodes, XY
//   topology     /viz/cells, quadrilaterals
//   attributes   displacement (nodes, 2 components, cm), region (/viz/region, cells: 0 white,
//                1 gray matter), and the stress state of each cell (cells, /viz/<name>/<k>, the
//                result's /fields/<name>, docs/observables.md, Stress fields): cauchy_stress
//                (Tensor6: xx, yy, zz, xy, yz = xz = 0), pressure, von_mises, elastic_J, growth
//                and, when the result holds the critical mode at theta_bifurcation
//                (/bifurcation/mode), mode (nodes, 2 components, /viz/mode, the same at every
//                step: a field of the reference mesh, max |v_y| = 1 on the top surface). Not a
//                grid of its own: ParaView 5.11's Xdmf3ReaderS reads only the temporal collection
//                of a domain and ignores any other grid beside it.
// Both are written after the result is finished and renamed: a failure to write them (a full
// disk) costs the result nothing.
// Every reference is a plain HDF5 dataset: ParaView 5.11's default XDMF reader (Xdmf3ReaderS)
// crashes on a geometry computed by an XDMF Function and skips HyperSlab attributes
// (docs/observables.md, Opening a result in ParaView).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gyrify {

struct XdmfLayout {
  std::string h5_name;      // the view file, as the index refers to it (same directory)
  std::size_t n_nodes = 0;  // of the seam-cut view
  std::size_t n_cells = 0;
  int nodes_per_cell = 4;      // 4: Quadrilateral, 9: Quadrilateral_9 (mesh.order 2)
  std::vector<double> thetas;  // growth of each stored field, in order
  bool mode = false;           // the view holds the critical mode (/viz/mode)
};

// The XML text of the index.
std::string xdmf_text(const XdmfLayout& layout);

// "<dir>/<stem>.xdmf" for "<dir>/<stem>.h5" (else path + ".xdmf").
std::string xdmf_path_for(const std::string& h5_path);
// "<dir>/<stem>.viz.h5" for "<dir>/<stem>.h5" (else path + ".viz.h5").
std::string view_path_for(const std::string& h5_path);

// The view file of the finished result `result_path`, through "<view>.partial" renamed into
// place: the view's cells and the mesh's regions, and for every stored field k the displacement
// and deformed position of each view node (view node i: mesh node source[i], reference position
// reference[2i], reference[2i+1]) and the stress state of each cell (the view's cells are the
// mesh's, in its order); and, when the result holds a critical mode, the mode at each view node.
// Returns whether it did (XdmfLayout::mode). Throws
// std::runtime_error, its temporary removed.
bool write_view_file(const std::string& result_path, const std::vector<std::int64_t>& source,
                     const std::vector<double>& reference, const std::vector<std::int64_t>& cells);

// Writes the index to `path` through a temporary file renamed into place; throws
// std::runtime_error on failure.
void write_xdmf(const std::string& path, const XdmfLayout& layout);

}  // namespace gyrify
