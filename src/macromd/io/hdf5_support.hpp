#pragma once
// What the two HDF5 files of io/ (h5md_file.cpp writes, h5md_reader.cpp reads) share: the
// reason HDF5 gives for a failure, and a handle closed when it goes out of scope. Included only
// by those two, so that <hdf5.h> stays out of every other translation unit.
#include <hdf5.h>

#include <string>

namespace macromd::hdf5 {

// The most specific message of HDF5's error stack (the system's reason, for a failed write),
// and the stack cleared.
[[nodiscard]] inline std::string reason() {
  std::string text;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
        if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
        return 0;
      },
      &text);
  H5Eclear2(H5E_DEFAULT);
  return text.empty() ? "HDF5 error" : text;
}

// Closes an HDF5 handle (file, dataset, attribute, space, property list) at the end of its scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

}  // namespace macromd::hdf5
