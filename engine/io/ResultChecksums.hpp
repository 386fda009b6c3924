// Checksums of an HDF5 file of this program (a result, its view, a phase map, a checkpoint;
// docs/safety.md, Damaged files). Every group and dataset carries the attribute
// schema::attribute::checksum: 16 hex digits of the FNV-1a 64 hash of its other attributes (name,
// type size, bytes) and, for a dataset, of its values in native byte order; the root's also
// covers the names of every object in the file, so a removed dataset shows too. `seal` writes them
// once the file is complete, reading every value back from the file; `find_damage` recomputes and
// compares them. Chunked datasets carry HDF5's Fletcher32 filter besides, so that any reader
// (h5py too) sees a damaged chunk as a read error. Internal to engine/io.
#pragma once

#include <hdf5.h>

#include <string>

namespace gyrify::hdf5 {

// Writes the checksum of every object of the open file `file` (named `path` in messages).
void seal_checksums(hid_t file, const std::string& path);

// "" if every object's checksum matches, else what is damaged ("/steps/theta: its checksum does
// not match", "/fields/displacement: cannot be read (...)", "/: has no checksum").
std::string find_damage(hid_t file, const std::string& path);

}  // namespace gyrify::hdf5
