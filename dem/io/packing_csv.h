#pragma once
// Packings as CSV text: a header line `x,y,z,r` or `x,y,z,r,vx,vy,vz,wx,wy,wz`, then one line
// per particle (SI units: m, m/s, rad/s).  Values are written with 17 significant digits, so
// that reading them back gives the same doubles bit for bit.
#include "dem/io/packing_data.h"

#include <string>

namespace dem {

/// Reads a packing; throws InputError naming the file, the line and the column of the first
/// problem: a wrong header, a wrong number of columns, a value that is not a finite number,
/// r <= 0.
PackingData read_packing_csv(const std::string &path);
/// Writes a packing atomically (write_atomically); with velocities if it has them.  Invalid
/// data throws InputError before anything is written.
void write_packing_csv(const std::string &path, const PackingData &packing);

} // namespace dem
