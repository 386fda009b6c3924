// The generic HDF5 layer the files of engine/io are written and read with: fixed-size and
// extendible datasets of doubles (chunked, checksummed by HDF5's Fletcher32 filter), fixed-length
// UTF-8 strings, scalar attributes, groups, and their reading back with the shape checked. Knows
// no layout: engine/io/ResultFile.cpp is the run's result on top of it. Every HDF5 failure is a
// std::runtime_error naming the file, the operation and HDF5's message (Hdf5Support.hpp).
// Internal to engine/io.
#pragma once

#include <hdf5.h>

#include <algorithm>
#include <string>
#include <vector>

#include "engine/io/Hdf5Support.hpp"

namespace gyrify::hdf5 {

// Fixed-length, NUL-padded UTF-8 string type of the text's length (at least 1 byte).
Handle string_type(std::size_t length, const std::string& file);

// A fixed-length string type cannot hold zero bytes: the empty text is written as one NUL.
inline std::string padded(const std::string& text) { return text.empty() ? std::string(1, '\0') : text; }

// ---- writing

Handle open_or_create_group(hid_t file_id, const std::string& name, const std::string& file);

// (Re)writes a fixed-size dataset; an existing dataset of that name is replaced. One that holds
// values is a single chunk (or chunks of rows below 1 GiB), so that it is checksummed too.
void write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                   const std::vector<hsize_t>& dims, const void* data, const std::string& file);

// A scalar dataset holding `text` (a fixed-length string), replacing one of that name.
void write_string_dataset(hid_t loc, const std::string& name, const std::string& text, const std::string& file);

// A scalar attribute of `loc`, replacing one of that name.
void write_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, const void* data,
                     const std::string& file);

// Empty dataset of rows of shape `row` (row[0] is ignored) whose first dimension grows by
// append_row, stored in chunks of shape `chunk` (default: `row`; each dimension at most row's).
Handle create_extendible(hid_t loc, const std::string& name, std::vector<hsize_t> row, bool compress,
                         const std::string& file, std::vector<hsize_t> chunk = {});

// The current dimensions of an open dataset.
std::vector<hsize_t> extent(hid_t dataset, const std::string& file, const std::string& name);

// Appends one row (all dimensions but the first, `values` holding all of it) to `name`.
void append_row(hid_t loc, const std::string& name, const double* values, const std::string& file);

// ---- reading back

Handle open_dataset(hid_t file_id, const std::string& name, const std::string& file);

// The text of a NUL-padded fixed-length string.
std::string strip_padding(std::string bytes);

// Throws unless `type` (of a dataset or attribute) is a fixed-length string type.
void check_fixed_string(hid_t type, const std::string& file, const std::string& name);

std::string read_string_dataset(hid_t file_id, const std::string& name, const std::string& file);

Handle open_attribute(hid_t file_id, const std::string& name, const std::string& file);

// A scalar dataset of doubles (throws if it is not a scalar).
double read_scalar(hid_t loc, const std::string& name, const std::string& file);

// Row `index` of an extendible dataset (all dimensions but the first).
std::vector<double> read_row(hid_t file_id, const std::string& name, std::size_t index, const std::string& file);

// Names of the members of group `name` (sorted by name).
std::vector<std::string> member_names(hid_t loc, const std::string& name, const std::string& file);

// A numeric scalar attribute of `loc`, as a double.
double read_attribute(hid_t loc, const std::string& name, const std::string& file);

// Reads all of `name` (any numeric element type, converted to `mem_type`) after checking that
// its dimensions after the first are `trailing`.
template <typename T>
std::vector<T> read_table(hid_t file_id, const std::string& name, hid_t mem_type, const std::vector<hsize_t>& trailing,
                          const std::string& file) {
  const Handle dataset = open_dataset(file_id, name, file);
  const std::vector<hsize_t> dims = extent(dataset.get(), file, name);
  if (dims.size() != trailing.size() + 1 || !std::equal(trailing.begin(), trailing.end(), dims.begin() + 1)) {
    reject(file, name + " has an unexpected shape");
  }
  hsize_t count = 1;
  for (const hsize_t d : dims) count *= d;
  std::vector<T> values(count);
  if (count == 0) return values;
  check(H5Dread(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), file, "read dataset " + name);
  return values;
}

}  // namespace gyrify::hdf5
