#include "engine/io/OutputPath.hpp"

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <system_error>

#include "engine/files/SafeFiles.hpp"
#include "engine/io/ResultFile.hpp"
#include "engine/io/XdmfIndex.hpp"

namespace gyrify {

namespace fs = std::filesystem;

namespace {

const std::string kHdf5Signature("\x89HDF\r\n\x1a\n", 8);

// Why the program may not replace the existing `path`, or "": a regular file that holds what the
// program writes there (`signature`: HDF5 or XML; empty files, such as a run killed at once left,
// are its own too).
std::string not_ours(const fs::path& path, const std::string& signature) {
  std::error_code error;
  const fs::file_status s = fs::symlink_status(path, error);
  if (error || !fs::exists(s)) return "";
  if (fs::is_symlink(s)) return "is a symbolic link";
  if (fs::is_directory(s)) return "is a directory";
  if (!fs::is_regular_file(s)) return "is not a regular file (a device, pipe or socket)";
  if (fs::file_size(path, error) == 0 || file_starts_with(path.string(), signature)) return "";
  return signature == kHdf5Signature ? "is not an HDF5 file (not a result of this program)"
                                     : "is not an XDMF file (not an index of this program)";
}

bool same_file(const fs::path& a, const std::string& b) {
  std::error_code error;
  return !b.empty() && fs::equivalent(a, b, error) && !error;
}

}  // namespace

std::vector<std::string> output_companions(const std::string& output) {
  const std::string checkpoint = checkpoint_path_for(output), xdmf = xdmf_path_for(output);
  const std::string view = view_path_for(output);
  return {output, output + ".partial", checkpoint, checkpoint + ".tmp",
          view,   view + ".partial",   xdmf,       xdmf + ".partial"};
}

std::string prepare_output_path(const std::string& output, const std::vector<std::string>& inputs) {
  if (output.empty()) return "the output path is empty";
  const std::vector<std::string> paths = output_companions(output);
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const std::string& path = paths[k];
    for (const std::string& input : inputs)
      if (same_file(path, input)) return path + ": is the run's input " + input + "; give another -o";
    const bool xdmf = k >= 6;  // the index and its temporary (output_companions' order)
    const std::string why = not_ours(path, xdmf ? std::string("<?xml") : kHdf5Signature);
    if (!why.empty()) return path + ": " + why + "; a run replaces only files it wrote itself";
  }
  fs::path dir = fs::path(output).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) return output + ": cannot create its directory " + dir.string() + ": " + error.message();
  if (!fs::is_directory(dir, error)) return output + ": its directory " + dir.string() + " is not a directory";
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return output + ": cannot write its directory " + dir.string() + ": " + std::strerror(errno);
  return "";
}

void remove_own_temporary(const std::string& path) noexcept {
  std::error_code error;
  if (fs::is_regular_file(fs::symlink_status(path, error))) fs::remove(path, error);
}

}  // namespace gyrify
