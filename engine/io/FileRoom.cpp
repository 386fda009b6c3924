#include "engine/io/FileRoom.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace gyrify {

FileRoom file_room(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path dir = fs::absolute(path, error).parent_path();
  const fs::space_info space = fs::space(dir, error);
  FileRoom room{error ? 0.0 : double(space.available), ENOSPC};
  rlimit limit{};
  if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const std::uintmax_t size = fs::file_size(path, error);
    const double left = double(limit.rlim_cur) - (error ? 0.0 : double(size));
    if (left < room.bytes) room = {std::max(left, 0.0), EFBIG};
  }
  return room;
}

void check_file_room(const std::string& path, double bytes, const std::string& what) {
  const FileRoom room = file_room(path);
  if (bytes <= room.bytes) return;
  char text[200];
  std::snprintf(text, sizeof text, " not written (%s: it needs about %.2f MB, there is room for %.2f MB)",
                std::strerror(room.error), bytes / 1e6, room.bytes / 1e6);
  throw std::runtime_error(path + ": " + what + text);
}

}  // namespace gyrify
