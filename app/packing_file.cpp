#include "packing_file.h"

#include "packing_hdf5.h"

#include "common/error.h"
#include "dem/io/packing_csv.h"

namespace app {

namespace {
bool ends_with(const std::string &s, const std::string &end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}
void refuse(const std::string &path) {
  throw common::InputError("packing file '" + path + "': must end in .csv, .h5 or .hdf5");
}
} // namespace

PackingFormat packing_format(const std::string &path) {
  if (ends_with(path, ".csv"))
    return PackingFormat::csv;
  if (ends_with(path, ".h5") || ends_with(path, ".hdf5"))
    return PackingFormat::hdf5;
  return PackingFormat::unknown;
}

dem::PackingData read_packing_file(const std::string &path) {
  switch (packing_format(path)) {
  case PackingFormat::csv:
    return dem::read_packing_csv(path);
  case PackingFormat::hdf5:
    return read_packing_hdf5(path);
  case PackingFormat::unknown:
    break;
  }
  refuse(path);
  return {};
}

void write_packing_file(const std::string &path, const dem::PackingData &packing) {
  switch (packing_format(path)) {
  case PackingFormat::csv:
    return dem::write_packing_csv(path, packing);
  case PackingFormat::hdf5:
    return write_packing_hdf5(path, packing);
  case PackingFormat::unknown:
    break;
  }
  refuse(path);
}

std::string packing_row_rule(const std::string &path) {
  return packing_format(path) == PackingFormat::hdf5 ? "row i of /positions" : "data line i+1";
}

std::string packing_row(const std::string &path, std::size_t i) {
  return packing_format(path) == PackingFormat::hdf5 ? "row " + std::to_string(i) + " of /positions"
                                                     : "data line " + std::to_string(i + 1);
}

} // namespace app
