// The small kit the HDF5 writers and readers of engine/io share: an owning handle, and checks
// that turn every HDF5 failure into a std::runtime_error naming the file, the operation and
// HDF5's own innermost message (HDF5's automatic printing of its error stack is switched off).
// Internal to engine/io.
#pragma once

#include <hdf5.h>

#include <string>
#include <utility>

namespace gyrify::hdf5 {

// Owns one HDF5 identifier and closes it with the matching H5*close function.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);

  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Handle() { close(); }
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      close();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  bool is_open() const { return id_ >= 0; }
  // Closes now; returns the status of the H5*close call (0 if nothing was open).
  herr_t close() {
    const herr_t status = id_ >= 0 ? closer_(id_) : 0;
    id_ = H5I_INVALID_HID;
    return status;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

void silence_errors();
// The most specific message on HDF5's error stack (which is cleared).
std::string error_text();
[[noreturn]] void fail(const std::string& file, const std::string& operation);
[[noreturn]] void reject(const std::string& file, const std::string& reason);
void check(herr_t status, const std::string& file, const std::string& operation);
Handle checked(hid_t id, Handle::Closer closer, const std::string& file, const std::string& operation);
bool link_exists(hid_t loc, const std::string& name, const std::string& file);

}  // namespace gyrify::hdf5
