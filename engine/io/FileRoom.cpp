#include "engine/io/FileRoom.hpp"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace gyrify {

namespace {

// `available` bytes on the file system, less what a file-size limit leaves a file of `size` bytes.
FileRoom room_within_limit(double available, double size) {
  FileRoom room{available, ENOSPC};
  rlimit limit{};
  if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const double left = double(limit.rlim_cur) - size;
    if (left < room.bytes) room = {std::max(left, 0.0), EFBIG};
  }
  return room;
}

[[noreturn]] void refuse(const FileRoom& room, const std::string& path, double bytes, const std::string& what) {
  char text[200];
  std::snprintf(text, sizeof text, " not written (%s: it needs about %.2f MB, there is room for %.2f MB)",
                std::strerror(room.error), bytes / 1e6, room.bytes / 1e6);
  throw std::runtime_error(path + ": " + what + text);
}

}  // namespace

FileRoom file_room(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path dir = fs::absolute(path, error).parent_path();
  const fs::space_info space = fs::space(dir, error);
  const double available = error ? 0.0 : double(space.available);
  const std::uintmax_t size = fs::file_size(path, error);
  return room_within_limit(available, error ? 0.0 : double(size));
}

FileRoom file_room(int fd) {
  struct statvfs fs_info {};
  struct stat file_info {};
  const double available = ::fstatvfs(fd, &fs_info) == 0 ? double(fs_info.f_bavail) * double(fs_info.f_frsize) : 0.0;
  return room_within_limit(available, ::fstat(fd, &file_info) == 0 ? double(file_info.st_size) : 0.0);
}

void check_file_room(const std::string& path, double bytes, const std::string& what) {
  const FileRoom room = file_room(path);
  if (bytes > room.bytes) refuse(room, path, bytes, what);
}

void check_file_room(int fd, const std::string& path, double bytes, const std::string& what) {
  const FileRoom room = file_room(fd);
  if (bytes > room.bytes) refuse(room, path, bytes, what);
}

}  // namespace gyrify
