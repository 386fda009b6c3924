// HDF5 (C API) implementation of the result file; the layout is documented in ResultFile.hpp.
// Every HDF5 failure becomes a std::runtime_error naming the file, the operation and HDF5's own
// innermost message; HDF5's automatic printing of its error stack is switched off.
#include "engine/io/ResultFile.hpp"
#include "engine/io/ResultSchema.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "engine/files/SafeFiles.hpp"
#include "engine/io/FileRoom.hpp"
#include "engine/io/Hdf5Arrays.hpp"
#include "engine/io/Hdf5Support.hpp"
#include "engine/io/OutputPath.hpp"
#include "engine/io/ResultChecksums.hpp"

namespace gyrify {

namespace dataset = schema::dataset;
namespace attribute = schema::attribute;
using schema::step_path;

using namespace hdf5;

namespace {

constexpr hsize_t kStepChunk = 256;
constexpr hsize_t kMaxNodesPerChunk = 65536;
// Room kept beyond the data of a write for HDF5's own records of it (chunk indices, object
// headers, heaps): a write is refused unless the file may grow by its data, a whole chunk for
// each series it starts a chunk of, kDatasetRoom for each dataset it creates, and this.
constexpr double kRecordRoom = 32768.0;
constexpr double kDatasetRoom = 4096.0;

// The bytes of the new chunks that `added` more rows start in a series of `rows` (kStepChunk
// values a chunk).
double new_chunk_bytes(std::size_t rows, std::size_t added) {
  const auto chunks = [](std::size_t r) { return (r + kStepChunk - 1) / kStepChunk; };
  return 8.0 * double(kStepChunk) * double(chunks(rows + added) - chunks(rows));
}

void check_name(const std::string& file, const std::string& kind, const std::string& name) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos) {
    reject(file, "invalid " + kind + " name '" + name + "'");
  }
}

// The stress fields of one value per cell (StressFields), by dataset.
using CellSeries = std::vector<double> StressFields::*;
const std::pair<const char*, CellSeries> kCellScalars[] = {{dataset::field_pressure, &StressFields::pressure},
                                                           {dataset::field_von_mises, &StressFields::von_mises},
                                                           {dataset::field_elastic_J, &StressFields::elastic_J},
                                                           {dataset::field_growth, &StressFields::growth}};
constexpr std::size_t kStressComponents = 4;  // sigma_xx, sigma_yy, sigma_xy, sigma_zz

const char* const kCheckpointAttributes[] = {attribute::checkpoint_theta, attribute::checkpoint_increment,
                                             attribute::checkpoint_steps, attribute::checkpoint_cuts,
                                             attribute::checkpoint_previous_theta};

}  // namespace

std::string checkpoint_path_for(const std::string& result_path) { return result_path + ".checkpoint"; }

// ---- ResultFile ------------------------------------------------------------------------------

struct ResultFile::Impl {
  std::string path;
  std::string partial;
  Handle file;
  std::vector<std::string> step_names;  // fixed by the first append_step
  std::size_t n_nodes = 0;              // fixed by write_mesh or the first append_field
  std::size_t n_modes = 0;              // spectrum length, fixed by the first append_field
  std::size_t n_cells = 0;              // fixed by write_mesh or the first append_field with stress
  bool has_stress = false;              // whether the fields carry stress, fixed by the first append_field

  // The run's lock of its .partial file (flock, exclusive), taken before the file is created or
  // replaced and held while this object lives, across HDF5's closing and reopening of the file
  // at checkpoints: a second run is refused before it could truncate the first one's file. HDF5's
  // own locking is off for this file (file_access()); readers' shared locks still conflict.
  int lock = -1;

  ~Impl() {
    if (lock >= 0) ::close(lock);
  }
  hid_t id() const {
    if (!file.is_open()) reject(partial, "result file already finished");
    return file.get();
  }
  void lock_partial() {
    lock = ::open(partial.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (lock < 0) reject(partial, std::string("cannot open: ") + std::strerror(errno));
    if (::flock(lock, LOCK_EX | LOCK_NB) != 0) {
      ::close(lock);
      lock = -1;
      reject(partial, "another process holds this file (a run writing it, or a program reading it)");
    }
  }
  Handle file_access() const {
    Handle fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, partial, "create file access list");
    check(H5Pset_file_locking(fapl.get(), false, true), partial, "leave the locking to the run");
    return fapl;
  }
  Handle open_partial() const {
    return checked(H5Fopen(partial.c_str(), H5F_ACC_RDWR, file_access().get()), H5Fclose, partial, "open file");
  }
  // Whether the .partial path still names the file this run locked (its folder not moved away).
  bool still_at_its_path() const {
    struct stat here {
    }, locked{};
    return ::stat(partial.c_str(), &here) == 0 && ::fstat(lock, &locked) == 0 && here.st_dev == locked.st_dev &&
           here.st_ino == locked.st_ino;
  }
  void flush() const { check(H5Fflush(id(), H5F_SCOPE_GLOBAL), partial, "flush"); }
  // Refuses, before HDF5 starts it, a write of about `bytes` of data that the disk or the
  // file-size limit has no room for (engine/io/FileRoom.hpp): the file stays as it was flushed.
  void ensure_room(double bytes, const std::string& what) const {
    check_file_room(lock, partial, bytes + kRecordRoom, what);  // the file itself, wherever it is now
  }
  // Rows of the extendible dataset `name` (its group exists) so far, 0 if there is none yet.
  std::size_t rows(const std::string& name) const {
    if (!link_exists(id(), name, partial)) return 0;
    const Handle dataset = open_dataset(id(), name, partial);
    return extent(dataset.get(), partial, name)[0];
  }
  void fix_node_count(std::size_t n) {
    if (n_nodes != 0 && n != n_nodes) {
      reject(partial, std::to_string(n) + " nodes given, the file has " + std::to_string(n_nodes));
    }
    n_nodes = n;
  }
  void check_step_names(const std::map<std::string, double>& values) const {
    const bool same = values.size() == step_names.size() &&
                      std::equal(step_names.begin(), step_names.end(), values.begin(),
                                 [](const std::string& a, const auto& b) { return a == b.first; });
    if (!same) reject(partial, "append_step with a different set of series names");
  }
  void create_step_series(const std::map<std::string, double>& values) {
    for (const auto& entry : values) check_name(partial, "step series", entry.first);
    const Handle group = open_or_create_group(id(), dataset::steps, partial);
    for (const auto& entry : values) {
      create_extendible(group.get(), entry.first, {kStepChunk}, false, partial);
      step_names.push_back(entry.first);
    }
  }
  void create_fields() {
    const Handle group = open_or_create_group(id(), dataset::fields, partial);
    create_extendible(group.get(), dataset::field_theta, {kStepChunk}, false, partial);
    const hsize_t nodes_per_chunk = std::min<hsize_t>(n_nodes, kMaxNodesPerChunk);
    create_extendible(group.get(), dataset::field_displacement, {1, n_nodes, 2}, true, partial,
                      {1, nodes_per_chunk, 2});
    if (n_modes > 0) create_extendible(group.get(), dataset::field_spectrum, {1, n_modes}, true, partial);
    if (!has_stress) return;
    const hsize_t cells_per_chunk = std::min<hsize_t>(n_cells, kMaxNodesPerChunk);
    create_extendible(group.get(), dataset::field_cauchy_stress, {1, n_cells, kStressComponents}, true, partial,
                      {1, cells_per_chunk, kStressComponents});
    for (const auto& [name, series] : kCellScalars)
      create_extendible(group.get(), name, {1, n_cells}, true, partial, {1, cells_per_chunk});
  }
  // The stress fields of one call agree with the mesh (or the first call) and with the file.
  void check_stress(const StressFields& stress, bool first) {
    if (first) {
      has_stress = !stress.empty();
      if (n_cells == 0) n_cells = stress.cauchy_stress.size() / kStressComponents;
    }
    if (stress.empty() != !has_stress) reject(partial, "append_field with stress fields at some calls only");
    if (!has_stress) return;
    bool sizes = stress.cauchy_stress.size() == kStressComponents * n_cells;
    for (const auto& [name, series] : kCellScalars) sizes = sizes && (stress.*series).size() == n_cells;
    if (!sizes)
      reject(partial, "append_field with stress fields of another cell count than " + std::to_string(n_cells));
  }
};

namespace {

// True if another process holds the lock of `path` (a run writing it: ResultFile::Impl::lock).
bool locked_by_another_process(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;  // absent (or unreadable: H5Fcreate reports that)
  const bool busy = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return busy;
}

}  // namespace

bool result_being_written(const std::string& result_path) {
  return locked_by_another_process(result_path + ".partial");
}

ResultFile::ResultFile(const std::string& path) : impl_(std::make_unique<Impl>()) {
  silence_errors();
  impl_->path = path;
  impl_->partial = path + ".partial";
  impl_->lock_partial();
  impl_->file = checked(H5Fcreate(impl_->partial.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, impl_->file_access().get()),
                        H5Fclose, impl_->partial, "create file");
}

ResultFile::ResultFile(const std::string& path, Resume) : impl_(std::make_unique<Impl>()) {
  silence_errors();
  impl_->path = path;
  impl_->partial = path + ".partial";
  const std::string checkpoint = checkpoint_path_for(path);
  impl_->lock_partial();
  std::error_code error;
  std::filesystem::copy_file(checkpoint, impl_->partial, std::filesystem::copy_options::overwrite_existing, error);
  if (error) reject(checkpoint, "cannot copy to " + impl_->partial + ": " + error.message());
  impl_->file = impl_->open_partial();
  const hid_t id = impl_->file.get();
  const std::string& file = impl_->partial;
  for (const char* name : kCheckpointAttributes) check(H5Adelete(id, name), file, std::string("delete ") + name);
  check(H5Ldelete(id, dataset::checkpoint, H5P_DEFAULT), file, "delete /checkpoint");
  // What the appends need to know about the file so far.
  if (link_exists(id, dataset::steps, file)) impl_->step_names = member_names(id, dataset::steps, file);
  if (link_exists(id, dataset::mesh, file)) {
    const Handle nodes = open_dataset(id, dataset::mesh_nodes, file);
    impl_->n_nodes = extent(nodes.get(), file, dataset::mesh_nodes)[0];
    const Handle cells = open_dataset(id, dataset::mesh_cells, file);
    impl_->n_cells = extent(cells.get(), file, dataset::mesh_cells)[0];
  }
  if (link_exists(id, dataset::fields, file) && link_exists(id, dataset::field_spectrum, file)) {
    const Handle spectrum = open_dataset(id, dataset::field_spectrum, file);
    impl_->n_modes = extent(spectrum.get(), file, dataset::field_spectrum)[1];
  }
  impl_->has_stress = link_exists(id, dataset::fields, file) && link_exists(id, dataset::field_cauchy_stress, file);
  impl_->flush();
}

ResultFile::~ResultFile() = default;

void ResultFile::write_checkpoint(const RunCheckpoint& state) {
  const std::string checkpoint = checkpoint_path_for(impl_->path);
  const std::string temporary = checkpoint + ".tmp";
  try {
    write_checkpoint_copy(state, temporary);
  } catch (...) {
    remove_own_temporary(temporary);  // no truncated checkpoint is left; the last one stays
    throw;
  }
  if (std::rename(temporary.c_str(), checkpoint.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    remove_own_temporary(temporary);
    reject(temporary, "rename to " + checkpoint + " failed: " + why);
  }
}

void ResultFile::write_checkpoint_copy(const RunCheckpoint& state, const std::string& temporary) {
  const std::string& file = impl_->partial;
  // A closed file is a consistent file: close, copy, reopen.
  check(impl_->file.close(), file, "close file");
  std::error_code error;
  std::filesystem::copy_file(file, temporary, std::filesystem::copy_options::overwrite_existing, error);
  impl_->file = impl_->open_partial();
  if (error) reject(temporary, "cannot write the checkpoint: " + error.message());
  {
    const Handle copy =
        checked(H5Fopen(temporary.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, temporary, "open file");
    const double values[] = {state.last_theta, state.next_increment, double(state.steps), double(state.total_cuts),
                             state.previous_theta};
    for (std::size_t k = 0; k < std::size(values); ++k)
      write_attribute(copy.get(), kCheckpointAttributes[k], H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &values[k], temporary);
    const Handle group = open_or_create_group(copy.get(), dataset::checkpoint, temporary);
    write_dataset(group.get(), dataset::checkpoint_displacement, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                  {state.displacement.size()}, state.displacement.data(), temporary);
    write_dataset(group.get(), dataset::checkpoint_spectrum, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {state.spectrum.size()},
                  state.spectrum.data(), temporary);
    write_dataset(group.get(), dataset::checkpoint_previous_displacement, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                  {state.previous_displacement.size()}, state.previous_displacement.data(), temporary);
    seal_checksums(copy.get(), temporary);
  }
}

void ResultFile::write_scene(const std::string& yaml_text) {
  impl_->ensure_room(double(yaml_text.size()), dataset::scene);
  write_string_dataset(impl_->id(), dataset::scene, yaml_text, impl_->partial);
}

void ResultFile::write_provenance(const std::map<std::string, std::string>& attributes) {
  double bytes = 0.0;
  for (const auto& [name, text] : attributes) bytes += double(name.size() + text.size());
  impl_->ensure_room(bytes, "the provenance");
  for (const auto& [name, text] : attributes) {
    check_name(impl_->partial, "attribute", name);
    const std::string bytes = padded(text);
    const Handle type = string_type(bytes.size(), impl_->partial);
    write_attribute(impl_->id(), name, type.get(), type.get(), bytes.data(), impl_->partial);
  }
}

void ResultFile::set_attribute(const std::string& name, const std::string& text) { write_provenance({{name, text}}); }

void ResultFile::set_attribute(const std::string& name, double value) {
  check_name(impl_->partial, "attribute", name);
  impl_->ensure_room(8.0, "attribute " + name);
  write_attribute(impl_->id(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, impl_->partial);
}

void ResultFile::write_mesh(const MeshArrays& mesh) {
  const std::string& file = impl_->partial;
  const std::size_t per_cell = std::size_t(mesh.nodes_per_cell);
  if (per_cell != 4 && per_cell != 9) reject(file, "write_mesh with cells of neither 4 nor 9 nodes");
  const std::size_t n_cells = mesh.cells.size() / per_cell;
  if (mesh.nodes.empty() || mesh.nodes.size() % 2 != 0 || mesh.cells.size() % per_cell != 0 ||
      mesh.region.size() != n_cells) {
    reject(file, "write_mesh with inconsistent array sizes");
  }
  impl_->fix_node_count(mesh.nodes.size() / 2);
  impl_->ensure_room(8.0 * double(mesh.nodes.size() + mesh.cells.size()) + 4.0 * double(n_cells) + 3.0 * kDatasetRoom,
                     dataset::mesh);
  impl_->n_cells = n_cells;
  const Handle group = open_or_create_group(impl_->id(), dataset::mesh, file);
  write_dataset(group.get(), dataset::mesh_nodes, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {mesh.nodes.size() / 2, 2},
                mesh.nodes.data(), file);
  write_dataset(group.get(), dataset::mesh_cells, H5T_STD_I64LE, H5T_NATIVE_INT64, {n_cells, per_cell},
                mesh.cells.data(), file);
  write_dataset(group.get(), dataset::mesh_region, H5T_STD_I32LE, H5T_NATIVE_INT32, {n_cells}, mesh.region.data(),
                file);
  impl_->flush();
}

void ResultFile::append_step(const std::map<std::string, double>& values) {
  if (values.empty()) reject(impl_->partial, "append_step without values");
  const bool create = impl_->step_names.empty();
  const std::size_t rows = create ? 0 : impl_->rows(step_path(impl_->step_names.front()));
  impl_->ensure_room(double(values.size()) * (new_chunk_bytes(rows, 1) + (create ? kDatasetRoom : 0.0)),
                     dataset::steps);
  if (create) {
    impl_->create_step_series(values);
  } else {
    impl_->check_step_names(values);
  }
  const Handle group =
      checked(H5Gopen2(impl_->id(), dataset::steps, H5P_DEFAULT), H5Gclose, impl_->partial, "open group /steps");
  for (const auto& [name, value] : values) {
    append_row(group.get(), name, &value, impl_->partial);
  }
  impl_->flush();
}

void ResultFile::append_field(double theta, const std::vector<double>& displacement,
                              const std::vector<double>& spectrum, const StressFields& stress) {
  if (displacement.empty() || displacement.size() % 2 != 0) {
    reject(impl_->partial, "append_field needs 2 values per node");
  }
  impl_->fix_node_count(displacement.size() / 2);
  const bool first = !link_exists(impl_->id(), dataset::fields, impl_->partial);
  impl_->check_stress(stress, first);
  const double values = double(displacement.size() + spectrum.size() + stress.cauchy_stress.size()) +
                        double(std::size(kCellScalars) * stress.pressure.size());
  const double datasets = first ? 3.0 + double(std::size(kCellScalars)) : 0.0;
  const std::size_t rows = first ? 0 : impl_->rows(dataset::field_theta);
  impl_->ensure_room(new_chunk_bytes(rows, 1) + 8.0 * values + datasets * kDatasetRoom, dataset::fields);
  if (first) {
    impl_->n_modes = spectrum.size();
    impl_->create_fields();
  } else if (spectrum.size() != impl_->n_modes) {
    reject(impl_->partial, "append_field with " + std::to_string(spectrum.size()) + " spectrum values, the file has " +
                               std::to_string(impl_->n_modes));
  }
  append_row(impl_->id(), dataset::field_theta, &theta, impl_->partial);
  append_row(impl_->id(), dataset::field_displacement, displacement.data(), impl_->partial);
  if (!spectrum.empty()) append_row(impl_->id(), dataset::field_spectrum, spectrum.data(), impl_->partial);
  if (!stress.empty()) {
    append_row(impl_->id(), dataset::field_cauchy_stress, stress.cauchy_stress.data(), impl_->partial);
    for (const auto& [name, series] : kCellScalars)
      append_row(impl_->id(), name, (stress.*series).data(), impl_->partial);
  }
  impl_->flush();
}

void ResultFile::write_view_mesh(const std::vector<std::int64_t>& cells, const std::vector<std::int32_t>& region) {
  const std::string& file = impl_->partial;
  const std::size_t per_cell = region.empty() ? 0 : cells.size() / region.size();
  if ((per_cell != 4 && per_cell != 9) || cells.size() != per_cell * region.size())
    reject(file, "write_view_mesh with inconsistent sizes");
  impl_->ensure_room(36.0 * double(region.size()), dataset::view);
  const Handle group = open_or_create_group(impl_->id(), dataset::view, file);
  write_dataset(impl_->id(), dataset::view_cells, H5T_STD_I64LE, H5T_NATIVE_INT64, {region.size(), per_cell},
                cells.data(), file);
  write_dataset(impl_->id(), dataset::view_region, H5T_STD_I32LE, H5T_NATIVE_INT32, {region.size()}, region.data(),
                file);
  impl_->flush();
}

void ResultFile::write_timings(const std::map<std::string, double>& seconds) {
  impl_->ensure_room(8.0 * double(seconds.size()), dataset::timings);
  const Handle group = open_or_create_group(impl_->id(), dataset::timings, impl_->partial);
  for (const auto& [phase, value] : seconds) {
    check_name(impl_->partial, "timing phase", phase);
    write_dataset(group.get(), phase, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, &value, impl_->partial);
  }
  impl_->flush();
}

void ResultFile::append_newton_history(int step, const std::vector<double>& residuals) {
  const bool create = !link_exists(impl_->id(), dataset::newton, impl_->partial);
  const std::size_t rows = create ? 0 : impl_->rows(dataset::newton_step);
  impl_->ensure_room(3.0 * (new_chunk_bytes(rows, residuals.size()) + (create ? kDatasetRoom : 0.0)), dataset::newton);
  if (create) {
    const Handle group = open_or_create_group(impl_->id(), dataset::newton, impl_->partial);
    for (const char* name : {dataset::newton_step, dataset::newton_iteration, dataset::newton_residual})
      create_extendible(group.get(), name, {kStepChunk}, false, impl_->partial);
  }
  for (std::size_t k = 0; k < residuals.size(); ++k) {
    const double step_value = step, iteration = double(k);
    append_row(impl_->id(), dataset::newton_step, &step_value, impl_->partial);
    append_row(impl_->id(), dataset::newton_iteration, &iteration, impl_->partial);
    append_row(impl_->id(), dataset::newton_residual, &residuals[k], impl_->partial);
  }
  impl_->flush();
}

void ResultFile::write_array(const std::string& path, const std::vector<double>& values) {
  write_matrix(path, 0, values.size(), values);
}

void ResultFile::write_matrix(const std::string& path, std::size_t rows, std::size_t cols,
                              const std::vector<double>& values) {
  write_array(path, rows == 0 ? std::vector<std::size_t>{cols} : std::vector<std::size_t>{rows, cols}, values);
}

void ResultFile::write_array(const std::string& path, const std::vector<std::size_t>& dims,
                             const std::vector<double>& values) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos || path[0] != '/')
    reject(impl_->partial, "write_array needs a path /name or /group/name (got '" + path + "')");
  std::size_t count = 1;
  for (const std::size_t d : dims) count *= d;
  if (values.size() != count)
    reject(impl_->partial, "write_array: " + std::to_string(values.size()) + " values for " + path);
  check_name(impl_->partial, "array", path.substr(slash + 1));
  impl_->ensure_room(8.0 * double(count), path);
  Handle group;
  hid_t loc = impl_->id();
  if (slash > 0) {
    group = open_or_create_group(impl_->id(), path.substr(0, slash), impl_->partial);
    loc = group.get();
  }
  write_dataset(loc, path.substr(slash + 1), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                std::vector<hsize_t>(dims.begin(), dims.end()), values.data(), impl_->partial);
  impl_->flush();
}

void ResultFile::set_status(const std::string& status) {
  impl_->ensure_room(double(status.size()), dataset::status);
  write_string_dataset(impl_->id(), dataset::status, status, impl_->partial);
  impl_->flush();
}

void ResultFile::finish() {
  const std::string& file = impl_->partial;
  impl_->flush();
  if (!impl_->still_at_its_path()) {  // the folder was moved or removed: the open file is elsewhere
    const std::string why = "its folder was moved or removed while the run wrote it";
    set_status(std::string(schema::status::failed_to_finish) + ": " + why);
    check(impl_->file.close(), file, "close file");
    reject(file, "cannot finish the result: " + why);
  }
  check(impl_->file.close(), file, "close file");
  // Sealed from what the file holds, read back: a result that does not read back is not finished.
  try {
    Handle reopened = impl_->open_partial();
    seal_checksums(reopened.get(), file);
    check(reopened.close(), file, "close file");
  } catch (const std::exception& e) {
    reject(file, std::string("the result does not read back, so it is not finished: ") + e.what());
  }
  // A rerun replaces an earlier result (a regular file, prepare_output_path): rename does so
  // atomically, and fails where the path became a directory meanwhile.
  if (std::rename(file.c_str(), impl_->path.c_str()) != 0) {
    reject(file, "rename to " + impl_->path + " failed: " + std::strerror(errno));
  }
  ::close(std::exchange(impl_->lock, -1));  // finished: readers may open it
  std::remove(checkpoint_path_for(impl_->path).c_str());
}

const std::string& ResultFile::path() const { return impl_->path; }

std::string result_file_damage(const std::string& path) {
  silence_errors();
  if (const std::string why = not_a_regular_file(path); !why.empty()) return why;
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) return "cannot be opened (" + error_text() + ")";
  const Handle file(id, H5Fclose);
  return find_damage(file.get(), path);
}

// ---- ResultReader ----------------------------------------------------------------------------

struct ResultReader::Impl {
  std::string path;
  Handle file;
};

ResultReader::ResultReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  silence_errors();
  impl_->path = path;
  if (const std::string why = not_a_regular_file(path); !why.empty()) reject(path, why);  // HDF5 would block on a FIFO
  impl_->file = checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, path, "open file");
}

ResultReader::~ResultReader() = default;

std::string ResultReader::scene() const { return read_string_dataset(impl_->file.get(), dataset::scene, impl_->path); }

std::string ResultReader::status() const {
  return read_string_dataset(impl_->file.get(), dataset::status, impl_->path);
}

std::string ResultReader::string_attribute(const std::string& name) const {
  const std::string& file = impl_->path;
  const Handle attribute = open_attribute(impl_->file.get(), name, file);
  const Handle type = checked(H5Aget_type(attribute.get()), H5Tclose, file, "get type of attribute " + name);
  check_fixed_string(type.get(), file, "attribute " + name);
  std::string bytes(H5Tget_size(type.get()), '\0');
  check(H5Aread(attribute.get(), type.get(), bytes.data()), file, "read attribute " + name);
  return strip_padding(bytes);
}

double ResultReader::numeric_attribute(const std::string& name) const {
  const std::string& file = impl_->path;
  const Handle attribute = open_attribute(impl_->file.get(), name, file);
  const Handle space = checked(H5Aget_space(attribute.get()), H5Sclose, file, "get dataspace of attribute " + name);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    reject(file, "attribute " + name + " is not a single value");
  }
  double value = 0.0;
  check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value), file, "read attribute " + name);
  return value;
}

bool ResultReader::has(const std::string& dataset_path) const {
  // H5Lexists needs every intermediate group to exist, so check the path one level at a time.
  std::string prefix;
  std::size_t begin = 0;
  while (begin < dataset_path.size()) {
    std::size_t end = dataset_path.find('/', begin);
    if (end == std::string::npos) end = dataset_path.size();
    if (end > begin) {
      prefix += "/" + dataset_path.substr(begin, end - begin);
      if (!link_exists(impl_->file.get(), prefix, impl_->path)) return false;
    }
    begin = end + 1;
  }
  return true;
}

MeshArrays ResultReader::mesh() const {
  const hid_t id = impl_->file.get();
  const std::string& file = impl_->path;
  MeshArrays mesh;
  mesh.nodes = read_table<double>(id, dataset::mesh_nodes, H5T_NATIVE_DOUBLE, {2}, file);
  const std::vector<hsize_t> shape =
      extent(open_dataset(id, dataset::mesh_cells, file).get(), file, dataset::mesh_cells);
  mesh.nodes_per_cell = shape.size() == 2 && shape[1] == 9 ? 9 : 4;  // read_table refuses any other shape
  mesh.cells =
      read_table<std::int64_t>(id, dataset::mesh_cells, H5T_NATIVE_INT64, {hsize_t(mesh.nodes_per_cell)}, file);
  mesh.region = read_table<std::int32_t>(id, dataset::mesh_region, H5T_NATIVE_INT32, {}, file);
  if (mesh.region.size() * std::size_t(mesh.nodes_per_cell) != mesh.cells.size()) {
    reject(file, "/mesh/region and /mesh/cells differ in length");
  }
  return mesh;
}

std::vector<double> ResultReader::step_series(const std::string& name) const {
  return read_table<double>(impl_->file.get(), step_path(name), H5T_NATIVE_DOUBLE, {}, impl_->path);
}

std::vector<double> ResultReader::array(const std::string& path) const {
  const Handle dataset = open_dataset(impl_->file.get(), path, impl_->path);
  hsize_t size = 1;
  for (hsize_t d : extent(dataset.get(), impl_->path, path)) size *= d;
  std::vector<double> values(size);
  if (size > 0)
    check(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), impl_->path,
          "read " + path);
  return values;
}

std::vector<double> ResultReader::field_thetas() const {
  if (!has(dataset::field_theta)) return {};
  return read_table<double>(impl_->file.get(), dataset::field_theta, H5T_NATIVE_DOUBLE, {}, impl_->path);
}

std::vector<double> ResultReader::displacement(std::size_t stored_index) const {
  const std::string name = dataset::field_displacement;
  const Handle dataset = open_dataset(impl_->file.get(), name, impl_->path);
  const std::vector<hsize_t> dims = extent(dataset.get(), impl_->path, name);
  if (dims.size() != 3 || dims[2] != 2) reject(impl_->path, name + " has an unexpected shape");
  return read_row(impl_->file.get(), name, stored_index, impl_->path);
}

std::vector<double> ResultReader::spectrum(std::size_t stored_index) const {
  return read_row(impl_->file.get(), dataset::field_spectrum, stored_index, impl_->path);
}

StressFields ResultReader::stress(std::size_t stored_index) const {
  StressFields stress;
  if (!has(dataset::field_cauchy_stress)) return stress;
  const hid_t id = impl_->file.get();
  stress.cauchy_stress = read_row(id, dataset::field_cauchy_stress, stored_index, impl_->path);
  for (const auto& [name, series] : kCellScalars) stress.*series = read_row(id, name, stored_index, impl_->path);
  return stress;
}

RunCheckpoint ResultReader::checkpoint() const {
  const hid_t id = impl_->file.get();
  const std::string& file = impl_->path;
  RunCheckpoint state;
  state.last_theta = read_attribute(id, attribute::checkpoint_theta, file);
  state.next_increment = read_attribute(id, attribute::checkpoint_increment, file);
  state.steps = int(read_attribute(id, attribute::checkpoint_steps, file));
  state.total_cuts = int(read_attribute(id, attribute::checkpoint_cuts, file));
  state.previous_theta = read_attribute(id, attribute::checkpoint_previous_theta, file);
  state.displacement = read_table<double>(id, dataset::checkpoint_displacement, H5T_NATIVE_DOUBLE, {}, file);
  state.spectrum = read_table<double>(id, dataset::checkpoint_spectrum, H5T_NATIVE_DOUBLE, {}, file);
  state.previous_displacement =
      read_table<double>(id, dataset::checkpoint_previous_displacement, H5T_NATIVE_DOUBLE, {}, file);
  return state;
}

std::map<std::string, double> ResultReader::timings() const {
  std::map<std::string, double> seconds;
  if (!has(dataset::timings)) return seconds;
  const std::string& file = impl_->path;
  const Handle group =
      checked(H5Gopen2(impl_->file.get(), dataset::timings, H5P_DEFAULT), H5Gclose, file, "open group /timings");
  for (const std::string& name : member_names(impl_->file.get(), dataset::timings, file))
    seconds[name] = read_scalar(group.get(), name, file);
  return seconds;
}

}  // namespace gyrify
