#include "engine/io/XdmfIndex.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/io/OutputPath.hpp"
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
      << hdf(l, schema::dataset::mesh_region, nc, "Int", 4) << "</Attribute>\n"
      << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  return x.str();
}

std::string xdmf_path_for(const std::string& h5_path) {
  const std::string ext = ".h5";
  if (h5_path.size() > ext.size() && h5_path.compare(h5_path.size() - ext.size(), ext.size(), ext) == 0)
    return h5_path.substr(0, h5_path.size() - ext.size()) + ".xdmf";
  return h5_path + ".xdmf";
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
