#pragma once
// Writing HDF5 files with the HDF5 C library: a file, its groups, datasets of doubles, integers
// and strings (row-major, N or N x k), attributes and external links, every handle closed on
// scope exit.  Errors throw std::runtime_error naming the file and the object; HDF5's own
// printout to stderr is switched off (the messages say it instead).  Values are stored as
// IEEE doubles (little-endian) and 64-bit integers, so a reader gets the bits written.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace app {

/// An HDF5 handle closed with the matching H5*close on scope exit.
class Hdf5Handle {
public:
  Hdf5Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Hdf5Handle(const Hdf5Handle &) = delete;
  Hdf5Handle &operator=(const Hdf5Handle &) = delete;
  ~Hdf5Handle() {
    if (id_ >= 0)
      close_(id_);
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

class Hdf5Writer {
public:
  /// Creates (truncates) `path`; `name` is the file the messages speak of (the target of an
  /// atomic write, whose temporary `path` is).
  Hdf5Writer(const std::string &path, std::string name);
  /// Creates the group `path` ("/a/b": its parents must exist).
  void group(const std::string &path);
  /// A dataset of `values.size() / columns` rows of `columns` (1: a vector of N).
  void write(const std::string &path, const std::vector<double> &values, std::size_t columns = 1);
  void write(const std::string &path, const std::vector<std::int64_t> &values, std::size_t columns = 1);
  /// A vector of fixed-length strings (the longest's length, null-padded).
  void write(const std::string &path, const std::vector<std::string> &values);
  /// A string (variable-length UTF-8: h5py reads a str) or number attribute of the object
  /// `path` ("/" the file).
  void attribute(const std::string &path, const std::string &name, const std::string &value);
  void attribute(const std::string &path, const std::string &name, double value);
  void attribute(const std::string &path, const std::string &name, std::int64_t value);
  /// `path` links to the object `object` of the file `file` (a name relative to this file's folder).
  void external_link(const std::string &path, const std::string &file, const std::string &object);
  /// Flushes to disk; throws if it fails.
  void flush();

private:
  template <class T>
  void write_numbers(const std::string &path, const std::vector<T> &values, std::size_t columns,
                     hid_t file_type, hid_t memory_type);
  template <class T>
  void write_attribute(const std::string &path, const std::string &name, const T &value, hid_t file_type,
                       hid_t memory_type);
  [[noreturn]] void fail(const std::string &what) const;
  std::string name_;
  Hdf5Handle file_;
};

} // namespace app
