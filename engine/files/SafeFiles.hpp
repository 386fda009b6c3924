// Reading inputs and writing outputs without being led elsewhere by what is already at a path
// (docs/safety.md). An input must be a regular file: it is opened without blocking and checked
// on the open descriptor, so a FIFO or a device given as a scene is refused at once instead of
// waiting for a writer. An output is written to "<path>.tmp" (never through a symbolic link) and
// renamed over the path, which replaces a link there instead of writing into its target; below
// a folder the program owns (a sweep's output), no level may be a symbolic link. No HDF5, no
// MPI: plain POSIX calls.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>

namespace gyrify {

struct FileText {
  std::string text;
  std::string problem;  // "" when `text` holds the whole file; else why not, without the path
};

// The whole regular file `path`, at most `max_bytes` long.
FileText read_regular_file(const std::string& path, std::size_t max_bytes);

// Why `path`, which exists, is not a regular file ("is a FIFO (named pipe), not a regular file"),
// or "" (a regular file, or nothing there: the opener reports that). Found without blocking, for
// a file a library is about to open (HDF5's open of a FIFO would wait for a writer).
std::string not_a_regular_file(const std::string& path);

// Whether the file at `path` begins with `prefix` (false if it cannot be read).
bool file_starts_with(const std::string& path, const std::string& prefix);

// Why some existing level of `path` at or below the folder `root` is a symbolic link
// ("<level>: is a symbolic link"), or "". `path` is `root` or a path inside it, spelled from
// `root` (root / "points" / "0001.h5"). Levels that do not exist yet are fine.
std::string symbolic_link_below(const std::string& root, const std::string& path);

// Writes `text` to "<path>.tmp" (a symbolic link there is refused, not followed) and renames it
// to `path`; throws std::runtime_error naming the path. `mode`: the new file's permissions.
void write_file_replacing(const std::string& path, const std::string& text, mode_t mode = 0644);

// Opens `path` for appending, created if missing; a symbolic link there is refused (ELOOP).
// Returns the descriptor, or -1 with errno set.
int open_for_append(const std::string& path);

}  // namespace gyrify
