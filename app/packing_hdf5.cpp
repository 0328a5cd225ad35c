#include "packing_hdf5.h"

#include "common/error.h"
#include "dem/io/atomic_file.h"

#include <hdf5.h>

#include <stdexcept>
#include <vector>

namespace app {

namespace {

// Closes an HDF5 handle on scope exit with the matching H5*close.
class Handle {
public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle &) = delete;
  Handle &operator=(const Handle &) = delete;
  ~Handle() {
    if (id_ >= 0)
      close_(id_);
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// Reads the dataset `name` of `columns` doubles per row (1: a vector), row-major; an absent
// optional dataset gives an empty vector and present = false.
std::vector<double> read_dataset(hid_t file, const std::string &path, const char *name, int columns,
                                 bool required, bool &present) {
  present = H5Lexists(file, name, H5P_DEFAULT) > 0;
  if (!present) {
    if (required)
      throw common::InputError(path + ": dataset '/" + name + "' is missing");
    return {};
  }
  const Handle set(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  const Handle space(H5Dget_space(set.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  const int want_rank = columns == 1 ? 1 : 2;
  if (rank != want_rank || (columns > 1 && dims[1] != static_cast<hsize_t>(columns)))
    throw common::InputError(path + ": dataset '/" + name + "' must be " +
                             (columns == 1 ? std::string("N") : "N x " + std::to_string(columns)) +
                             " (has rank " + std::to_string(rank) + ")");
  std::vector<double> values(dims[0] * columns);
  if (!values.empty() &&
      H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    throw common::InputError(path + ": dataset '/" + name + "' cannot be read as double");
  return values;
}

std::vector<common::Vec3> rows_of_three(const std::vector<double> &v) {
  std::vector<common::Vec3> out(v.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = common::Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return out;
}

void write_dataset(hid_t file, const std::string &path, const char *name, const std::vector<double> &values,
                   int columns) {
  const hsize_t dims[2] = {values.size() / columns, static_cast<hsize_t>(columns)};
  const Handle space(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), H5Sclose);
  const Handle set(H5Dcreate2(file, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   H5Dclose);
  if (!set.valid() || (!values.empty() && H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL,
                                                   H5P_DEFAULT, values.data()) < 0))
    throw std::runtime_error("cannot write dataset '/" + std::string(name) + "' of '" + path + "'");
}

std::vector<double> flatten(const std::vector<common::Vec3> &v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const common::Vec3 &x : v)
    out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

} // namespace

dem::PackingData read_packing_hdf5(const std::string &path) {
  // Errors are reported by the exceptions below, not by HDF5's own printout to stderr.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw common::InputError("packing file '" + path + "' does not exist or is not an HDF5 file");
  const Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid())
    throw common::InputError("cannot open packing file '" + path + "'");
  bool present = false, has_velocities = false, has_spins = false;
  dem::PackingData p;
  p.positions = rows_of_three(read_dataset(file.get(), path, "positions", 3, true, present));
  p.radii = read_dataset(file.get(), path, "radii", 1, true, present);
  p.velocities = rows_of_three(read_dataset(file.get(), path, "velocities", 3, false, has_velocities));
  p.spins = rows_of_three(read_dataset(file.get(), path, "spins", 3, false, has_spins));
  if (has_velocities != has_spins)
    throw common::InputError(path + ": datasets '/velocities' and '/spins' must be given together");
  p.validate(path);
  return p;
}

void write_packing_hdf5(const std::string &path, const dem::PackingData &p) {
  p.validate(path);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  dem::write_atomically(path, [&](const std::string &temporary) {
    const Handle file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.valid())
      throw std::runtime_error("cannot create '" + temporary + "' (for '" + path + "')");
    write_dataset(file.get(), path, "positions", flatten(p.positions), 3);
    write_dataset(file.get(), path, "radii", p.radii, 1);
    if (p.has_motion()) {
      write_dataset(file.get(), path, "velocities", flatten(p.velocities), 3);
      write_dataset(file.get(), path, "spins", flatten(p.spins), 3);
    }
    if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0)
      throw std::runtime_error("cannot write '" + temporary + "' (for '" + path + "')");
  });
}

} // namespace app
