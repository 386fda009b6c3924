// How much a file may still grow: the room on its file system and, under a file-size limit
// (`ulimit -f`), what the limit leaves it. Asked before a write, so that a write the disk has no
// room for is refused before HDF5 starts it: a write that fails half-way leaves an HDF5 file that
// no longer opens (its superblock already counts the space that never reached the disk), and
// HDF5 in a state in which even its shutdown crashes. A best effort on a disk that other
// processes fill at the same time.
#pragma once

#include <string>

namespace gyrify {

struct FileRoom {
  double bytes = 0.0;  // the file at `path` may grow by this much
  int error = 0;       // what a write past it would meet: EFBIG (the file-size limit) or ENOSPC
};

// The room of the file at `path` (or of a new file there: its folder's).
FileRoom file_room(const std::string& path);
// The room of the open file `fd`, wherever it is now (its folder may have been moved).
FileRoom file_room(int fd);

// Throws std::runtime_error("<path>: <what> not written (<strerror>: it needs about X MB, there is
// room for Y MB)") unless the file at `path` may grow by `bytes`.
void check_file_room(const std::string& path, double bytes, const std::string& what);
// The same for the open file `fd`, named `path` in the message.
void check_file_room(int fd, const std::string& path, double bytes, const std::string& what);

}  // namespace gyrify
