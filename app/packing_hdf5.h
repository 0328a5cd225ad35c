#pragma once
// Packings as HDF5 files (the HDF5 C library): datasets
//   /positions  N x 3 double (m)      /radii   N double (m)
//   /velocities N x 3 double (m/s)    /spins   N x 3 double (rad/s)   (optional, both or none)
// Values are stored as IEEE doubles, so a round trip is bit-exact.
#include "dem/io/packing_data.h"

#include <string>

namespace app {

/// Reads a packing; throws common::InputError naming the file and the dataset of the first
/// problem: a missing dataset, wrong dimensions, non-finite values, r <= 0.
dem::PackingData read_packing_hdf5(const std::string &path);
/// Writes a packing atomically (dem::write_atomically); invalid data throws common::InputError
/// before anything is written.
void write_packing_hdf5(const std::string &path, const dem::PackingData &packing);

} // namespace app
