#include "packing_hdf5.h"

#include "hdf5_file.h"

#include "common/error.h"
#include "dem/io/atomic_file.h"

#include <stdexcept>
#include <vector>

namespace app {

namespace {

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
  const Hdf5Handle set(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  const Hdf5Handle space(H5Dget_space(set.get()), H5Sclose);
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
  const Hdf5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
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
  dem::write_atomically(path, [&](const std::string &temporary) {
    Hdf5Writer file(temporary, path);
    file.write("positions", flatten(p.positions), 3);
    file.write("radii", p.radii);
    if (p.has_motion()) {
      file.write("velocities", flatten(p.velocities), 3);
      file.write("spins", flatten(p.spins), 3);
    }
    file.flush();
  });
}

} // namespace app
