#include "engine/files/SafeFiles.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace gyrify {

namespace fs = std::filesystem;

namespace {

// Closes a descriptor at the end of a scope.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
  return "is not a regular file";
}

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += std::size_t(n);
  }
  return true;
}

}  // namespace

FileText read_regular_file(const std::string& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO would otherwise wait for a writer; a regular file ignores it.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) return {"", std::string("cannot open: ") + std::strerror(errno)};
  struct stat s {};
  if (::fstat(file.fd, &s) != 0) return {"", std::string("cannot read: ") + std::strerror(errno)};
  if (!S_ISREG(s.st_mode)) return {"", kind_of(s.st_mode)};
  if (std::size_t(s.st_size) > max_bytes)
    return {"", std::to_string(s.st_size) + " bytes: at most " + std::to_string(max_bytes) + " bytes are read"};
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return {"", std::string("cannot read: ") + std::strerror(errno)};
    if (n == 0) break;
    text.append(buffer, std::size_t(n));
    if (text.size() > max_bytes) return {"", "grew beyond " + std::to_string(max_bytes) + " bytes while read"};
  }
  return {text, ""};
}

std::string not_a_regular_file(const std::string& path) {
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  struct stat s {};
  if (file.fd < 0 || ::fstat(file.fd, &s) != 0 || S_ISREG(s.st_mode)) return "";
  return kind_of(s.st_mode);
}

bool file_starts_with(const std::string& path, const std::string& prefix) {
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  std::string head(prefix.size(), '\0');
  std::size_t got = 0;
  while (file.fd >= 0 && got < head.size()) {
    const ssize_t n = ::read(file.fd, head.data() + got, head.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += std::size_t(n);
  }
  return got == head.size() && head == prefix;
}

std::string symbolic_link_below(const std::string& root, const std::string& path) {
  const fs::path relative = fs::path(path).lexically_relative(root);
  fs::path level = root;
  auto check = [](const fs::path& p) -> std::string {
    struct stat s {};
    if (::lstat(p.c_str(), &s) == 0 && S_ISLNK(s.st_mode)) return p.string() + ": is a symbolic link";
    return "";
  };
  if (relative.empty() || *relative.begin() == "..") return check(path);  // not inside root: itself only
  for (const fs::path& part : relative) {
    if (part == ".") continue;
    level /= part;
    if (std::string why = check(level); !why.empty()) return why;
  }
  return "";
}

void write_file_replacing(const std::string& path, const std::string& text, mode_t mode) {
  const std::string temporary = path + ".tmp";
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
  };
  {
    const Descriptor out{::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, mode)};
    if (out.fd < 0) fail("cannot create " + temporary);
    struct stat s {};
    if (::fstat(out.fd, &s) != 0 || !S_ISREG(s.st_mode)) fail(temporary + " is not a regular file");
    if (!write_all(out.fd, text)) {
      const int saved = errno;
      ::unlink(temporary.c_str());
      errno = saved;
      fail("cannot write " + temporary);
    }
    if (::fchmod(out.fd, mode) != 0) fail("cannot set the permissions of " + temporary);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    ::unlink(temporary.c_str());
    errno = saved;
    fail("cannot rename " + temporary + " to it");
  }
}

int open_for_append(const std::string& path) {
  return ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW | O_CLOEXEC, 0644);
}

}  // namespace gyrify
