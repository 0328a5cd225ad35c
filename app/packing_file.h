#pragma once
// A packing file by its ending: .csv (dem/io/packing_csv.h) or .h5 / .hdf5 (packing_hdf5.h).
#include "dem/io/packing_data.h"

#include <string>

namespace app {

enum class PackingFormat { csv, hdf5, unknown };

PackingFormat packing_format(const std::string &path);
/// Reads a .csv or .h5/.hdf5 packing; throws common::InputError for another ending or a bad file.
dem::PackingData read_packing_file(const std::string &path);
/// Writes a .csv or .h5/.hdf5 packing atomically; throws common::InputError for another ending.
void write_packing_file(const std::string &path, const dem::PackingData &packing);
/// Where particle i (0-based) is stored, for messages: "data line i+1" of a CSV file (the
/// header not counted), "row i of /positions" of an HDF5 file.
std::string packing_row(const std::string &path, std::size_t i);
/// The same as a rule, for messages that number the particles from 0: "data line i+1",
/// "row i of /positions".
std::string packing_row_rule(const std::string &path);

} // namespace app
