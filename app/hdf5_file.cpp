#include "hdf5_file.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace app {

Hdf5Writer::Hdf5Writer(const std::string &path, std::string name)
    : name_(std::move(name)), file_((H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr),
                                     H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)),
                                    H5Fclose) {
  if (!file_.valid())
    throw std::runtime_error("cannot create '" + path + "' (for '" + name_ + "')");
}

void Hdf5Writer::fail(const std::string &what) const {
  throw std::runtime_error("cannot write " + what + " of '" + name_ + "'");
}

void Hdf5Writer::group(const std::string &path) {
  const Hdf5Handle g(H5Gcreate2(file_.get(), path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!g.valid())
    fail("group '" + path + "'");
}

template <class T>
void Hdf5Writer::write_numbers(const std::string &path, const std::vector<T> &values, std::size_t columns,
                               hid_t file_type, hid_t memory_type) {
  const hsize_t dims[2] = {values.size() / columns, static_cast<hsize_t>(columns)};
  const Hdf5Handle space(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), H5Sclose);
  const Hdf5Handle set(
      H5Dcreate2(file_.get(), path.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose);
  if (!set.valid() ||
      (!values.empty() && H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0))
    fail("dataset '" + path + "'");
}

void Hdf5Writer::write(const std::string &path, const std::vector<double> &values, std::size_t columns) {
  write_numbers(path, values, columns, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}

void Hdf5Writer::write(const std::string &path, const std::vector<std::int64_t> &values,
                       std::size_t columns) {
  write_numbers(path, values, columns, H5T_STD_I64LE, H5T_NATIVE_INT64);
}

void Hdf5Writer::write(const std::string &path, const std::vector<std::string> &values) {
  std::size_t length = 1;
  for (const std::string &v : values)
    length = std::max(length, v.size());
  std::vector<char> text(values.size() * length, '\0');
  for (std::size_t i = 0; i < values.size(); ++i)
    std::memcpy(text.data() + i * length, values[i].data(), values[i].size());
  const Hdf5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), length);
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  const hsize_t n = values.size();
  const Hdf5Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  const Hdf5Handle set(
      H5Dcreate2(file_.get(), path.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose);
  if (!set.valid() ||
      (n > 0 && H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()) < 0))
    fail("dataset '" + path + "'");
}

void Hdf5Writer::attribute(const std::string &path, const std::string &name, const std::string &value) {
  const Hdf5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  const Hdf5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const Hdf5Handle a(H5Acreate_by_name(file_.get(), path.c_str(), name.c_str(), type.get(), space.get(),
                                       H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     H5Aclose);
  const char *text = value.c_str();
  if (!a.valid() || H5Awrite(a.get(), type.get(), &text) < 0)
    fail("attribute '" + name + "' of '" + path + "'");
}

template <class T>
void Hdf5Writer::write_attribute(const std::string &path, const std::string &name, const T &value,
                                 hid_t file_type, hid_t memory_type) {
  const Hdf5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const Hdf5Handle a(H5Acreate_by_name(file_.get(), path.c_str(), name.c_str(), file_type, space.get(),
                                       H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     H5Aclose);
  if (!a.valid() || H5Awrite(a.get(), memory_type, &value) < 0)
    fail("attribute '" + name + "' of '" + path + "'");
}

void Hdf5Writer::attribute(const std::string &path, const std::string &name, double value) {
  write_attribute(path, name, value, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}

void Hdf5Writer::attribute(const std::string &path, const std::string &name, std::int64_t value) {
  write_attribute(path, name, value, H5T_STD_I64LE, H5T_NATIVE_INT64);
}

void Hdf5Writer::external_link(const std::string &path, const std::string &file, const std::string &object) {
  if (H5Lcreate_external(file.c_str(), object.c_str(), file_.get(), path.c_str(), H5P_DEFAULT, H5P_DEFAULT) <
      0)
    fail("link '" + path + "'");
}

void Hdf5Writer::flush() {
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0)
    fail("the file");
}

} // namespace app
