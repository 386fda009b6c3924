#include "engine/io/XdmfIndex.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/io/OutputPath.hpp"
#include "engine/io/ResultFile.hpp"
#include "engine/io/ResultSchema.hpp"

namespace gyrify {

namespace {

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
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"growth\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < l.thetas.size(); ++k) {
    char theta[32];
    std::snprintf(theta, sizeof theta, "%.17g", l.thetas[k]);
    x << "   <Grid Name=\"theta " << theta << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << theta << "\"/>\n"
      << "    <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << nc << "\">"
      << hdf(l, schema::dataset::view_cells, nc + " 4", "Int", 8) << "</Topology>\n"
      << "    <Geometry GeometryType=\"XY\">"
      << hdf(l, schema::view_field_path(schema::dataset::view_points, k), nn + " 2", "Float", 8) << "</Geometry>\n"
      << "    <Attribute Name=\"displacement\" AttributeType=\"Vector\" Center=\"Node\">"
      << hdf(l, schema::view_field_path(schema::dataset::view_displacement, k), nn + " 2", "Float", 8)
      << "</Attribute>\n"
      << "    <Attribute Name=\"region\" AttributeType=\"Scalar\" Center=\"Cell\">"
      << hdf(l, schema::dataset::view_region, nc, "Int", 4) << "</Attribute>\n"
      << "   </Grid>\n";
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
// has no room for: a write that fails half-way leaves HDF5 in a state in which even its shutdown
// at the end of the program crashes, and the view is optional.
void check_room(const std::string& view, std::size_t nodes, std::size_t cells, std::size_t stored) {
  const double bytes = 1.1 * (32.0 * double(nodes) * double(stored) + 36.0 * double(cells)) + double(1 << 20);
  std::error_code error;
  const std::filesystem::path dir = std::filesystem::absolute(view).parent_path();
  double room = double(std::filesystem::space(dir, error).available);
  if (error) room = 0.0;
  rlimit limit{};
  if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    room = std::min(room, double(limit.rlim_cur));
  if (bytes > room) {
    char text[160];
    std::snprintf(text, sizeof text, "%s: not written, it needs about %.1f MB and there is room for %.1f MB",
                  view.c_str(), bytes / 1e6, room / 1e6);
    throw std::runtime_error(text);
  }
}
}  // namespace

void write_view_file(const std::string& result_path, const std::vector<std::int64_t>& source,
                     const std::vector<double>& reference, const std::vector<std::int64_t>& cells) {
  const std::string view = view_path_for(result_path);
  try {
    const ResultReader result(result_path);
    const std::size_t stored = result.field_thetas().size();
    check_room(view, source.size(), cells.size() / 4, stored);
    ResultFile out(view);
    out.write_view_mesh(cells, result.mesh().region);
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
    }
    out.finish();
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
