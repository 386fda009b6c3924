#include "engine/io/ResultChecksums.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "engine/io/Hdf5Support.hpp"
#include "engine/io/ResultSchema.hpp"

namespace gyrify::hdf5 {

namespace {

constexpr const char* kChecksum = schema::attribute::checksum;
constexpr std::size_t kReadBlockBytes = std::size_t(16) << 20;  // values are hashed in blocks of this

// FNV-1a, 64 bits: a hash for damage, not against forgery.
class Digest {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
  }
  void add(const std::string& text) {
    const std::uint64_t size = text.size();
    add(&size, sizeof size);
    add(text.data(), text.size());
  }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash_));
    return text;
  }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

// The type to read values of file type `type` into: strings as they are, numbers natively.
Handle memory_type(hid_t type, const std::string& file) {
  if (H5Tget_class(type) == H5T_STRING) return checked(H5Tcopy(type), H5Tclose, file, "copy type");
  return checked(H5Tget_native_type(type, H5T_DIR_ASCEND), H5Tclose, file, "get native type");
}

herr_t collect_name(hid_t, const char* name, const H5A_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}

void add_attributes(hid_t object, Digest& digest, const std::string& file) {
  std::vector<std::string> names;
  check(H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names), file, "list attributes");
  for (const std::string& name : names) {
    if (name == kChecksum) continue;
    const Handle attribute = checked(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, file, "open " + name);
    const Handle type = checked(H5Aget_type(attribute.get()), H5Tclose, file, "get type of " + name);
    const Handle memory = memory_type(type.get(), file);
    const Handle space = checked(H5Aget_space(attribute.get()), H5Sclose, file, "get dataspace of " + name);
    std::string bytes(std::size_t(H5Sget_simple_extent_npoints(space.get())) * H5Tget_size(memory.get()), '\0');
    check(H5Aread(attribute.get(), memory.get(), bytes.data()), file, "read attribute " + name);
    digest.add(name);
    digest.add(bytes);
  }
}

// The values of `dataset`, read in blocks of whole rows (its first dimension).
void add_values(hid_t dataset, Digest& digest, const std::string& file, const std::string& name) {
  const Handle type = checked(H5Dget_type(dataset), H5Tclose, file, "get type of " + name);
  const Handle memory = memory_type(type.get(), file);
  const Handle space = checked(H5Dget_space(dataset), H5Sclose, file, "get dataspace of " + name);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(std::size_t(std::max(rank, 0)));
  if (rank < 0 || H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0) fail(file, "get extent of " + name);
  const std::size_t element = H5Tget_size(memory.get());
  if (rank == 0) {
    std::string bytes(element, '\0');
    check(H5Dread(dataset, memory.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), file, "read " + name);
    digest.add(bytes);
    return;
  }
  std::size_t row = element;
  for (std::size_t d = 1; d < dims.size(); ++d) row *= dims[d];
  const hsize_t rows_per_block = std::max<hsize_t>(1, kReadBlockBytes / std::max<std::size_t>(row, 1));
  std::string bytes;
  for (hsize_t first = 0; first < dims[0]; first += rows_per_block) {
    std::vector<hsize_t> start(dims.size(), 0), count = dims;
    start[0] = first;
    count[0] = std::min(rows_per_block, dims[0] - first);
    const Handle block = checked(H5Screate_simple(rank, count.data(), nullptr), H5Sclose, file, "create dataspace");
    check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), file,
          "select rows of " + name);
    bytes.resize(std::size_t(count[0]) * row);
    check(H5Dread(dataset, memory.get(), block.get(), space.get(), H5P_DEFAULT, bytes.data()), file, "read " + name);
    digest.add(bytes.data(), bytes.size());
  }
}

herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(std::string("/") + name);
  return 0;
}

// "/" and every object below it, by name.
std::vector<std::string> object_names(hid_t file_id, const std::string& file) {
  std::vector<std::string> names;
  check(H5Lvisit(file_id, H5_INDEX_NAME, H5_ITER_INC, collect_link, &names), file, "list objects");
  std::sort(names.begin(), names.end());
  names.insert(names.begin(), "/");
  return names;
}

// The checksum of object `name` as it is in the file now.
std::string object_checksum(hid_t object, const std::string& name, const std::vector<std::string>& all,
                            const std::string& file) {
  Digest digest;
  add_attributes(object, digest, file);
  if (H5Iget_type(object) == H5I_DATASET) add_values(object, digest, file, name);
  if (name == "/")
    for (const std::string& member : all) digest.add(member);
  return digest.hex();
}

std::string stored_checksum(hid_t object, const std::string& file) {
  const Handle attribute = checked(H5Aopen(object, kChecksum, H5P_DEFAULT), H5Aclose, file, "open checksum");
  const Handle type = checked(H5Aget_type(attribute.get()), H5Tclose, file, "get type of checksum");
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0)
    reject(file, "its checksum is not a fixed-length string");
  std::string text(H5Tget_size(type.get()), '\0');
  check(H5Aread(attribute.get(), type.get(), text.data()), file, "read checksum");
  return text.substr(0, text.find('\0'));
}

void write_checksum(hid_t object, const std::string& text, const std::string& file) {
  const htri_t exists = H5Aexists(object, kChecksum);
  if (exists < 0) fail(file, "look up checksum");
  if (exists > 0) check(H5Adelete(object, kChecksum), file, "delete checksum");
  const Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, file, "copy string type");
  check(H5Tset_size(type.get(), text.size()), file, "set string size");
  const Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, file, "create scalar dataspace");
  const Handle attribute = checked(H5Acreate2(object, kChecksum, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                                   H5Aclose, file, "create checksum");
  check(H5Awrite(attribute.get(), type.get(), text.data()), file, "write checksum");
}

Handle open_object(hid_t file_id, const std::string& name, const std::string& file) {
  return checked(H5Oopen(file_id, name.c_str(), H5P_DEFAULT), H5Oclose, file, "open " + name);
}

}  // namespace

void seal_checksums(hid_t file_id, const std::string& file) {
  const std::vector<std::string> names = object_names(file_id, file);
  for (const std::string& name : names) {
    const Handle object = open_object(file_id, name, file);
    write_checksum(object.get(), object_checksum(object.get(), name, names, file), file);
  }
  check(H5Fflush(file_id, H5F_SCOPE_GLOBAL), file, "flush");
}

std::string find_damage(hid_t file_id, const std::string& file) {
  std::vector<std::string> names;
  try {
    names = object_names(file_id, file);
  } catch (const std::exception& e) {
    return std::string("its list of objects cannot be read (") + e.what() + ")";
  }
  for (const std::string& name : names) {
    try {
      const Handle object = open_object(file_id, name, file);
      const htri_t sealed = H5Aexists(object.get(), kChecksum);
      if (sealed <= 0) return name + ": has no checksum (the file was not finished by this program)";
      if (stored_checksum(object.get(), file) != object_checksum(object.get(), name, names, file))
        return name + ": its checksum does not match (the file changed after it was written)";
    } catch (const std::exception& e) {
      return name + ": cannot be read (" + e.what() + ")";
    }
  }
  return "";
}

}  // namespace gyrify::hdf5
