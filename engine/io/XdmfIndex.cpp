#include "engine/io/XdmfIndex.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "engine/io/FileRoom.hpp"
#include "engine/io/OutputPath.hpp"
#include "engine/io/ResultFile.hpp"
#include "engine/io/ResultSchema.hpp"

namespace gyrify {

namespace {

// The cell attributes of every stored step: the stress state (StressFields) in the view file.
// The Cauchy stress is written as a symmetric tensor in VTK's order (xx, yy, zz, xy, yz, xz),
// which ParaView shows with its components named and can take to its tensor filters.
struct CellAttribute {
  const char* group;                          // in the view file, one dataset per stored step
  const char* type;                           // XDMF AttributeType
  std::vector<double> StressFields::*series;  // the one-value-per-cell source; nullptr: the stress tensor
};
constexpr std::size_t kTensorComponents = 6;
const CellAttribute kCellAttributes[] = {{schema::dataset::view_cauchy_stress, "Tensor6", nullptr},
                                         {schema::dataset::view_pressure, "Scalar", &StressFields::pressure},
                                         {schema::dataset::view_von_mises, "Scalar", &StressFields::von_mises},
                                         {schema::dataset::view_elastic_J, "Scalar", &StressFields::elastic_J},
                                         {schema::dataset::view_growth, "Scalar", &StressFields::growth}};

// The attribute's name: its view group's last part ("/viz/pressure" -> "pressure").
std::string attribute_name(const char* group) {
  const std::string g = group;
  return g.substr(g.rfind('/') + 1);
}

std::string hdf(const XdmfLayout& l, const std::string& dataset, const std::string& dims, const char* type,
                int precision) {
  std::ostringstream s;
  s << "<DataItem Format=\"HDF\" Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << precision
    << "\">" << l.h5_name << ":" << dataset << "</DataItem>";
  return s.str();
}

}  // namespace

std::string xdmf_text(const XdmfLayout& l) {
  const std::string nn = std::to_string(l.n_nodes), nc = std::to_string(l.n_cells);
  const std::string topology = l.nodes_per_cell == 9 ? "Quadrilateral_9" : "Quadrilateral";
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"growth\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < l.thetas.size(); ++k) {
    char theta[32];
    std::snprintf(theta, sizeof theta, "%.17g", l.thetas[k]);
    x << "   <Grid Name=\"theta " << theta << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << theta << "\"/>\n"
      << "    <Topology TopologyType=\"" << topology << "\" NumberOfElements=\"" << nc << "\">"
      << hdf(l, schema::dataset::view_cells, nc + " " + std::to_string(l.nodes_per_cell), "Int", 8) << "</Topology>\n"
      << "    <Geometry GeometryType=\"XY\">"
      << hdf(l, schema::view_field_path(schema::dataset::view_points, k), nn + " 2", "Float", 8) << "</Geometry>\n"
      << "    <Attribute Name=\"displacement\" AttributeType=\"Vector\" Center=\"Node\">"
      << hdf(l, schema::view_field_path(schema::dataset::view_displacement, k), nn + " 2", "Float", 8)
      << "</Attribute>\n"
      << "    <Attribute Name=\"region\" AttributeType=\"Scalar\" Center=\"Cell\">"
      << hdf(l, schema::dataset::view_region, nc, "Int", 4) << "</Attribute>\n";
    if (l.mode)
      x << "    <Attribute Name=\"" << attribute_name(schema::dataset::view_mode)
        << "\" AttributeType=\"Vector\" Center=\"Node\">" << hdf(l, schema::dataset::view_mode, nn + " 2", "Float", 8)
        << "</Attribute>\n";
    for (const CellAttribute& a : kCellAttributes) {
      const std::string dims = a.series ? nc : nc + " " + std::to_string(kTensorComponents);
      x << "    <Attribute Name=\"" << attribute_name(a.group) << "\" AttributeType=\"" << a.type
        << "\" Center=\"Cell\">" << hdf(l, schema::view_field_path(a.group, k), dims, "Float", 8) << "</Attribute>\n";
    }
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  return x.str();
}

namespace {
// "<stem><suffix>" for "<stem>.h5", else path + suffix.
std::string with_suffix(const std::string& h5_path, const char* suffix) {
  const std::string ext = ".h5";
  if (h5_path.size() > ext.size() && h5_path.compare(h5_path.size() - ext.size(), ext.size(), ext) == 0)
    return h5_path.substr(0, h5_path.size() - ext.size()) + suffix;
  return h5_path + suffix;
}
}  // namespace

std::string xdmf_path_for(const std::string& h5_path) { return with_suffix(h5_path, ".xdmf"); }

std::string view_path_for(const std::string& h5_path) { return with_suffix(h5_path, ".viz.h5"); }

namespace {
// Refuses, before HDF5 is asked to write anything, a view file the disk or the file-size limit
// has no room for (engine/io/FileRoom.hpp): the view is optional.
void check_room(const std::string& view, std::size_t nodes, std::size_t cells, std::size_t stored) {
  const double per_cell = double(kTensorComponents + std::size(kCellAttributes) - 1);  // the tensor, the scalars
  const double per_step = 32.0 * double(nodes) + 8.0 * per_cell * double(cells);
  const double mode = 16.0 * double(nodes);  // the critical mode, if any
  check_file_room(view, 1.1 * (per_step * double(stored) + mode + 36.0 * double(cells)) + double(1 << 20), "the view");
}
}  // namespace

namespace {
// The stress state of stored field k as the view's cell attributes.
void write_view_stress(ResultFile& out, const StressFields& stress, std::size_t k) {
  if (stress.empty()) throw std::runtime_error("the result has no stress fields");
  const std::size_t cells = stress.pressure.size();
  for (const CellAttribute& a : kCellAttributes) {
    if (a.series != nullptr) {
      out.write_array(schema::view_field_path(a.group, k), {cells}, stress.*a.series);
      continue;
    }
    std::vector<double> tensor(kTensorComponents * cells, 0.0);
    for (std::size_t c = 0; c < cells; ++c) {
      const double* sigma = &stress.cauchy_stress[4 * c];  // xx, yy, xy, zz
      double* t = &tensor[kTensorComponents * c];          // xx, yy, zz, xy, yz, xz
      t[0] = sigma[0];
      t[1] = sigma[1];
      t[2] = sigma[3];
      t[3] = sigma[2];
    }
    out.write_array(schema::view_field_path(a.group, k), {cells, kTensorComponents}, tensor);
  }
}
}  // namespace

namespace {
// The critical mode on the view's nodes; false if the result has none.
bool write_view_mode(ResultFile& out, const ResultReader& result, const std::vector<std::int64_t>& source) {
  if (!result.has(schema::dataset::bifurcation_mode)) return false;
  const std::vector<double> mode = result.array(schema::dataset::bifurcation_mode);
  std::vector<double> v_view(2 * source.size());
  for (std::size_t i = 0; i < source.size(); ++i)
    for (std::size_t c = 0; c < 2; ++c) v_view[2 * i + c] = mode.at(std::size_t(2 * source[i]) + c);
  out.write_array(schema::dataset::view_mode, {source.size(), 2}, v_view);
  return true;
}
}  // namespace

bool write_view_file(const std::string& result_path, const std::vector<std::int64_t>& source,
                     const std::vector<double>& reference, const std::vector<std::int64_t>& cells) {
  const std::string view = view_path_for(result_path);
  try {
    const ResultReader result(result_path);
    const std::size_t stored = result.field_thetas().size();
    const MeshArrays mesh = result.mesh();
    check_room(view, source.size(), mesh.region.size(), stored);
    ResultFile out(view);
    out.write_view_mesh(cells, mesh.region);
    std::vector<double> u_view(reference.size()), x_view(reference.size());
    for (std::size_t k = 0; k < stored; ++k) {
      const std::vector<double> u = result.displacement(k);
      for (std::size_t i = 0; i < source.size(); ++i)
        for (std::size_t c = 0; c < 2; ++c) {
          u_view[2 * i + c] = u.at(std::size_t(2 * source[i]) + c);
          x_view[2 * i + c] = reference[2 * i + c] + u_view[2 * i + c];
        }
      out.write_array(schema::view_field_path(schema::dataset::view_points, k), {source.size(), 2}, x_view);
      out.write_array(schema::view_field_path(schema::dataset::view_displacement, k), {source.size(), 2}, u_view);
      write_view_stress(out, result.stress(k), k);
    }
    const bool mode = write_view_mode(out, result, source);
    out.finish();
    return mode;
  } catch (const std::exception&) {
    remove_own_temporary(view + ".partial");
    throw;
  }
}

void write_xdmf(const std::string& path, const XdmfLayout& layout) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << xdmf_text(layout);
    out.close();
    if (!out) {
      remove_own_temporary(tmp);
      throw std::runtime_error(tmp + ": cannot write the XDMF index");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    remove_own_temporary(tmp);
    throw std::runtime_error(tmp + ": cannot rename to " + path);
  }
}

}  // namespace gyrify
