// The generic HDF5 layer of engine/io (Hdf5Arrays.hpp): datasets, attributes, extendible series
// and strings, each failure a std::runtime_error naming the file and the operation.
#include "engine/io/Hdf5Arrays.hpp"

#include <algorithm>

namespace gyrify::hdf5 {

namespace {

constexpr unsigned kDeflateLevel = 1;
constexpr hsize_t kMaxChunkBytes = hsize_t(1) << 30;  // HDF5 takes chunks below 4 GiB

Handle simple_space(const std::vector<hsize_t>& dims, const std::vector<hsize_t>& max_dims, const std::string& file) {
  return checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data()), H5Sclose, file,
                 "create dataspace");
}

Handle scalar_space(const std::string& file) {
  return checked(H5Screate(H5S_SCALAR), H5Sclose, file, "create scalar dataspace");
}

void delete_if_exists(hid_t loc, const std::string& name, const std::string& file) {
  if (link_exists(loc, name, file)) {
    check(H5Ldelete(loc, name.c_str(), H5P_DEFAULT), file, "delete " + name);
  }
}

Handle create_dataset(hid_t loc, const std::string& name, hid_t type, hid_t space, hid_t create_plist,
                      const std::string& file) {
  return checked(H5Dcreate2(loc, name.c_str(), type, space, H5P_DEFAULT, create_plist, H5P_DEFAULT), H5Dclose, file,
                 "create dataset " + name);
}

bool deflate_available() {
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0) return false;
  unsigned config = 0;
  if (H5Zget_filter_info(H5Z_FILTER_DEFLATE, &config) < 0) return false;
  return (config & H5Z_FILTER_CONFIG_ENCODE_ENABLED) != 0;
}

// The creation properties of a chunked dataset: chunks of shape `chunk`, checksummed by HDF5
// (Fletcher32: a damaged chunk fails to read), compressed when asked and available.
Handle chunked_properties(const std::vector<hsize_t>& chunk, bool compress, const std::string& file,
                          const std::string& name) {
  Handle plist = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, file, "create property list");
  check(H5Pset_chunk(plist.get(), static_cast<int>(chunk.size()), chunk.data()), file, "set chunk size of " + name);
  if (compress && deflate_available()) check(H5Pset_deflate(plist.get(), kDeflateLevel), file, "compress " + name);
  check(H5Pset_fletcher32(plist.get()), file, "set the checksum filter of " + name);
  return plist;
}

// Row `row` of a dataset whose current extent is `dims`: the file dataspace with that row
// selected, and the memory dataspace of one row.
struct RowSpaces {
  Handle file_space;
  Handle mem_space;
};

RowSpaces select_row(hid_t dataset, std::vector<hsize_t> dims, hsize_t row, const std::string& file,
                     const std::string& name) {
  std::vector<hsize_t> start(dims.size(), 0);
  start[0] = row;
  dims[0] = 1;
  RowSpaces r{checked(H5Dget_space(dataset), H5Sclose, file, "get dataspace of " + name),
              simple_space(dims, dims, file)};
  check(H5Sselect_hyperslab(r.file_space.get(), H5S_SELECT_SET, start.data(), nullptr, dims.data(), nullptr), file,
        "select row of " + name);
  return r;
}

}  // namespace

// Fixed-length, NUL-padded UTF-8 string type of the text's length (at least 1 byte).
Handle string_type(std::size_t length, const std::string& file) {
  Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, file, "copy string type");
  check(H5Tset_size(type.get(), std::max<std::size_t>(length, 1)), file, "set string size");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), file, "set string padding");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), file, "set string character set");
  return type;
}

Handle open_or_create_group(hid_t file_id, const std::string& name, const std::string& file) {
  if (link_exists(file_id, name, file)) {
    return checked(H5Gopen2(file_id, name.c_str(), H5P_DEFAULT), H5Gclose, file, "open group " + name);
  }
  return checked(H5Gcreate2(file_id, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, file,
                 "create group " + name);
}

// (Re)writes a fixed-size dataset; an existing dataset of that name is replaced. One that holds
// values is a single chunk (or rows of at most kMaxChunkBytes), so that it is checksummed too.
void write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                   const std::vector<hsize_t>& dims, const void* data, const std::string& file) {
  delete_if_exists(loc, name, file);
  const Handle space = dims.empty() ? scalar_space(file) : simple_space(dims, dims, file);
  const bool chunked = !dims.empty() && H5Sget_simple_extent_npoints(space.get()) > 0;
  Handle plist;
  if (chunked) {
    std::vector<hsize_t> chunk = dims;
    const hsize_t row_bytes = hsize_t(H5Sget_simple_extent_npoints(space.get())) / dims[0] * H5Tget_size(file_type);
    chunk[0] = std::clamp<hsize_t>(kMaxChunkBytes / std::max<hsize_t>(row_bytes, 1), 1, dims[0]);
    plist = chunked_properties(chunk, false, file, name);
  }
  const Handle dataset = create_dataset(loc, name, file_type, space.get(), chunked ? plist.get() : H5P_DEFAULT, file);
  if (H5Sget_simple_extent_npoints(space.get()) == 0) return;
  check(H5Dwrite(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), file, "write dataset " + name);
}

void write_string_dataset(hid_t loc, const std::string& name, const std::string& text, const std::string& file) {
  const std::string bytes = padded(text);
  const Handle type = string_type(bytes.size(), file);
  write_dataset(loc, name, type.get(), type.get(), {}, bytes.data(), file);
}

void write_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, const void* data,
                     const std::string& file) {
  const htri_t exists = H5Aexists(loc, name.c_str());
  if (exists < 0) fail(file, "look up attribute " + name);
  if (exists > 0) check(H5Adelete(loc, name.c_str()), file, "delete attribute " + name);
  const Handle space = scalar_space(file);
  const Handle attribute = checked(H5Acreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                                   H5Aclose, file, "create attribute " + name);
  check(H5Awrite(attribute.get(), mem_type, data), file, "write attribute " + name);
}

// Empty dataset of rows of shape `row` (row[0] is ignored) whose first dimension grows by
// append_row, stored in chunks of shape `chunk` (default: `row`; each dimension at most row's).
Handle create_extendible(hid_t loc, const std::string& name, std::vector<hsize_t> row, bool compress,
                         const std::string& file, std::vector<hsize_t> chunk) {
  if (chunk.empty()) chunk = row;
  std::vector<hsize_t> dims = row;
  std::vector<hsize_t> max_dims = row;
  dims[0] = 0;
  max_dims[0] = H5S_UNLIMITED;
  const Handle space = simple_space(dims, max_dims, file);
  const Handle plist = chunked_properties(chunk, compress, file, name);
  return create_dataset(loc, name, H5T_IEEE_F64LE, space.get(), plist.get(), file);
}

std::vector<hsize_t> extent(hid_t dataset, const std::string& file, const std::string& name) {
  const Handle space = checked(H5Dget_space(dataset), H5Sclose, file, "get dataspace of " + name);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(file, "get rank of " + name);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0) {
    fail(file, "get extent of " + name);
  }
  return dims;
}

// Appends one row (all dimensions but the first, `values` holding all of it) to `name`.
void append_row(hid_t loc, const std::string& name, const double* values, const std::string& file) {
  const Handle dataset = checked(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, file, "open dataset " + name);
  std::vector<hsize_t> dims = extent(dataset.get(), file, name);
  const hsize_t row = dims[0];
  dims[0] += 1;
  check(H5Dset_extent(dataset.get(), dims.data()), file, "extend dataset " + name);
  const RowSpaces r = select_row(dataset.get(), dims, row, file, name);
  check(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, r.mem_space.get(), r.file_space.get(), H5P_DEFAULT, values), file,
        "append to dataset " + name);
}

Handle open_dataset(hid_t file_id, const std::string& name, const std::string& file) {
  return checked(H5Dopen2(file_id, name.c_str(), H5P_DEFAULT), H5Dclose, file, "open dataset " + name);
}

std::string strip_padding(std::string bytes) {
  while (!bytes.empty() && bytes.back() == '\0') bytes.pop_back();
  return bytes;
}

// Throws unless `type` (of a dataset or attribute) is a fixed-length string type.
void check_fixed_string(hid_t type, const std::string& file, const std::string& name) {
  const H5T_class_t type_class = H5Tget_class(type);
  const htri_t variable = H5Tis_variable_str(type);
  if (type_class != H5T_STRING || variable != 0) {
    reject(file, name + " is not a fixed-length string");
  }
}

std::string read_string_dataset(hid_t file_id, const std::string& name, const std::string& file) {
  const Handle dataset = open_dataset(file_id, name, file);
  const Handle type = checked(H5Dget_type(dataset.get()), H5Tclose, file, "get type of " + name);
  check_fixed_string(type.get(), file, name);
  std::string bytes(H5Tget_size(type.get()), '\0');
  check(H5Dread(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), file, "read dataset " + name);
  return strip_padding(bytes);
}

Handle open_attribute(hid_t file_id, const std::string& name, const std::string& file) {
  return checked(H5Aopen(file_id, name.c_str(), H5P_DEFAULT), H5Aclose, file, "open attribute " + name);
}

double read_scalar(hid_t loc, const std::string& name, const std::string& file) {
  const Handle dataset = open_dataset(loc, name, file);
  if (!extent(dataset.get(), file, name).empty()) reject(file, name + " is not a scalar");
  double value = 0.0;
  check(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), file, "read dataset " + name);
  return value;
}

// Row `index` of an extendible dataset (all dimensions but the first).
std::vector<double> read_row(hid_t file_id, const std::string& name, std::size_t index, const std::string& file) {
  const Handle dataset = open_dataset(file_id, name, file);
  const std::vector<hsize_t> dims = extent(dataset.get(), file, name);
  if (index >= dims[0]) {
    reject(file, name + " row " + std::to_string(index) + " out of range (" + std::to_string(dims[0]) + " stored)");
  }
  const RowSpaces r = select_row(dataset.get(), dims, index, file, name);
  hsize_t size = 1;
  for (std::size_t d = 1; d < dims.size(); ++d) size *= dims[d];
  std::vector<double> values(size);
  check(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, r.mem_space.get(), r.file_space.get(), H5P_DEFAULT, values.data()),
        file, "read " + name);
  return values;
}

// Names of the members of group `name` (sorted by name).
std::vector<std::string> member_names(hid_t loc, const std::string& name, const std::string& file) {
  const Handle group = checked(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose, file, "open group " + name);
  H5G_info_t info;
  check(H5Gget_info(group.get(), &info), file, "get info of " + name);
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t length = H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (length < 0) fail(file, "get name of member " + std::to_string(i) + " of " + name);
    std::string member(static_cast<std::size_t>(length) + 1, '\0');
    H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, member.data(), member.size(), H5P_DEFAULT);
    member.resize(static_cast<std::size_t>(length));
    names.push_back(member);
  }
  return names;
}

double read_attribute(hid_t loc, const std::string& name, const std::string& file) {
  const Handle attribute = checked(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose, file, "open attribute " + name);
  double value = 0.0;
  check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value), file, "read attribute " + name);
  return value;
}

}  // namespace gyrify::hdf5
