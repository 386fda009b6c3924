#include "engine/io/Hdf5Support.hpp"

#include <stdexcept>

namespace gyrify::hdf5 {

void silence_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

namespace {

herr_t keep_innermost(unsigned n, const H5E_error2_t* error, void* text) {
  if (n == 0 && error->desc != nullptr) *static_cast<std::string*>(text) = error->desc;
  return 0;
}

}  // namespace

std::string error_text() {
  std::string text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &text);
  H5Eclear2(H5E_DEFAULT);
  return text;
}

[[noreturn]] void fail(const std::string& file, const std::string& operation) {
  std::string message = file + ": " + operation + " failed";
  const std::string detail = error_text();
  if (!detail.empty()) message += " (" + detail + ")";
  throw std::runtime_error(message);
}

[[noreturn]] void reject(const std::string& file, const std::string& reason) {
  throw std::runtime_error(file + ": " + reason);
}

void check(herr_t status, const std::string& file, const std::string& operation) {
  if (status < 0) fail(file, operation);
}

Handle checked(hid_t id, Handle::Closer closer, const std::string& file, const std::string& operation) {
  if (id < 0) fail(file, operation);
  return Handle(id, closer);
}

bool link_exists(hid_t loc, const std::string& name, const std::string& file) {
  const htri_t exists = H5Lexists(loc, name.c_str(), H5P_DEFAULT);
  if (exists < 0) fail(file, "look up " + name);
  return exists > 0;
}

}  // namespace gyrify::hdf5
