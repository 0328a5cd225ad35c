// Packing HDF5 files: bit-exact round trips, atomic writes and bad files.
#include "packing_hdf5.h"

#include "dem/expect_error.h"
#include "dem/random_packing.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>

using dem::PackingData;
using common::Vec3;

namespace {

std::string temp_path(const std::string &name) {
  return (std::filesystem::temp_directory_path() / ("wedge_h5_" + name)).string();
}


// A file with one dataset `name` of the given shape filled with `value`.
void write_raw(const std::string &path, const char *name, std::vector<hsize_t> dims, double value) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t s = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t d = H5Dcreate2(f, name, H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  hsize_t n = 1;
  for (const hsize_t k : dims)
    n *= k;
  std::vector<double> v(n, value);
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Sclose(s);
  H5Fclose(f);
}

} // namespace

TEST(PackingHdf5, RoundTripIsBitExact) {
  for (const bool motion : {false, true}) {
    const std::string path = temp_path("round.h5");
    const PackingData p = random_packing(300, motion, 11);
    app::write_packing_hdf5(path, p);
    const PackingData q = app::read_packing_hdf5(path);
    ASSERT_EQ(q.size(), p.size());
    ASSERT_EQ(q.has_motion(), motion);
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_EQ(q.radii[i], p.radii[i]);
      for (int d = 0; d < 3; ++d) {
        EXPECT_EQ(q.positions[i][d], p.positions[i][d]);
        if (motion) {
          EXPECT_EQ(q.velocities[i][d], p.velocities[i][d]);
          EXPECT_EQ(q.spins[i][d], p.spins[i][d]);
        }
      }
    }
    std::remove(path.c_str());
  }
}

TEST(PackingHdf5, InvalidDataLeavesTheOldFile) {
  const std::string path = temp_path("atomic.h5");
  app::write_packing_hdf5(path, random_packing(5, false, 11));
  PackingData bad = random_packing(4, false, 11);
  bad.positions[1].y() = std::nan("");
  expect_input_error([&] { app::write_packing_hdf5(path, bad); }, {path, "particle 1", "non-finite"});
  EXPECT_EQ(app::read_packing_hdf5(path).size(), 5u);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp" + std::to_string(::getpid())));
  std::remove(path.c_str());
}

TEST(PackingHdf5, BadFilesAreNamed) {
  const std::string path = temp_path("bad.h5");
  write_raw(path, "positions", {4, 3}, 0.0);
  expect_input_error([&] { app::read_packing_hdf5(path); }, {path, "'/radii' is missing"});
  write_raw(path, "positions", {4, 2}, 0.0);
  expect_input_error([&] { app::read_packing_hdf5(path); }, {path, "'/positions' must be N x 3"});
  {
    PackingData p = random_packing(3, false, 11);
    app::write_packing_hdf5(path, p);
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, "radii", H5P_DEFAULT);
    const double r[3] = {1e-3, -2e-3, 1e-3};
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, r);
    H5Dclose(d);
    H5Fclose(f);
  }
  expect_input_error([&] { app::read_packing_hdf5(path); }, {path, "radius of particle 1", "> 0"});
  std::FILE *text = std::fopen(path.c_str(), "w");
  std::fputs("x,y,z,r\n", text);
  std::fclose(text);
  expect_input_error([&] { app::read_packing_hdf5(path); }, {path, "not an HDF5 file"});
  std::remove(path.c_str());
}
