// Packing CSV files: bit-exact round trips, atomic writes, and bad files named by line/column.
#include "dem/io/packing_csv.h"

#include "expect_error.h"
#include "random_packing.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace dem;

namespace {

std::string temp_path(const std::string &name) {
  return (std::filesystem::temp_directory_path() / ("wedge_csv_" + name)).string();
}

void write_text(const std::string &path, const std::string &text) { std::ofstream(path) << text; }


void expect_identical(const PackingData &a, const PackingData &b) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.velocities.size(), b.velocities.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(a.positions[i][d], b.positions[i][d]);
      if (a.has_motion()) {
        EXPECT_EQ(a.velocities[i][d], b.velocities[i][d]);
        EXPECT_EQ(a.spins[i][d], b.spins[i][d]);
      }
    }
    EXPECT_EQ(a.radii[i], b.radii[i]);
  }
}

} // namespace

TEST(PackingCsv, RoundTripIsBitExact) {
  const std::string path = temp_path("positions.csv");
  const PackingData p = random_packing(200, false, 7);
  write_packing_csv(path, p);
  expect_identical(p, read_packing_csv(path));
  std::remove(path.c_str());
}

TEST(PackingCsv, RoundTripWithVelocitiesAndSpinsIsBitExact) {
  const std::string path = temp_path("motion.csv");
  const PackingData p = random_packing(200, true, 7);
  write_packing_csv(path, p);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "x,y,z,r,vx,vy,vz,wx,wy,wz");
  expect_identical(p, read_packing_csv(path));
  std::remove(path.c_str());
}

TEST(PackingCsv, InvalidDataLeavesTheOldFileAndNoTemporary) {
  const std::string path = temp_path("atomic.csv");
  write_text(path, "x,y,z,r\n1,2,3,0.5\n");
  PackingData bad = random_packing(3, false, 7);
  bad.radii[2] = -1.0;
  expect_input_error([&] { write_packing_csv(path, bad); }, {path, "particle 2", "> 0"});
  EXPECT_EQ(read_packing_csv(path).size(), 1u);
  for (const auto &e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
    EXPECT_EQ(e.path().string().find(path + ".tmp"), std::string::npos) << e.path();
  std::remove(path.c_str());
}

TEST(PackingCsv, WriteIntoAMissingDirectoryFailsWithoutAFile) {
  const std::string path = temp_path("no_such_dir/p.csv");
  EXPECT_THROW(write_packing_csv(path, random_packing(2, false, 7)), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(PackingCsv, BadFilesNameFileLineAndColumn) {
  const std::string path = temp_path("bad.csv");
  const auto check = [&](const std::string &text, const std::vector<std::string> &fragments) {
    write_text(path, text);
    std::vector<std::string> all{path};
    all.insert(all.end(), fragments.begin(), fragments.end());
    expect_input_error([&] { read_packing_csv(path); }, all);
  };
  check("x,y,r\n1,2,3\n", {":1:", "header", "x,y,z,r"});
  check("x,y,z,r\n0,0,0,1\n1,2,3\n", {":3:", "3 columns", "header has 4"});
  check("x,y,z,r\n0,0,0,1\n0,nan,0,1\n", {":3:", "column 2 (y)", "not finite"});
  check("x,y,z,r\n0,0,0,1\n0,0,0,abc\n", {":3:", "column 4 (r)", "not a number"});
  check("x,y,z,r\n0,0,0,0\n", {":2:", "column 4 (r)", "= 0", "> 0"});
  check("x,y,z,r,vx,vy,vz,wx,wy,wz\n0,0,0,1,0,0,0,0,0,inf\n", {":2:", "column 10 (wz)", "not finite"});
  expect_input_error([&] { read_packing_csv(temp_path("missing.csv")); }, {"cannot open", "missing.csv"});
  std::remove(path.c_str());
}
