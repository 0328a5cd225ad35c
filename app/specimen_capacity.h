#pragma once
// Whether the specimen can be made at all, checked before any work.  Unchecked, a wedge too
// narrow for the largest sphere would fail deep inside the packing generator, blaming the
// porosity, and a huge specimen (R = H = 10 m of d = 5 mm balls: ~7e9 spheres) would start
// generating.
//
// A sphere of radius r in the wedge of angle theta (n = 360/theta sectors, n >= 2) lies at
// distance 2 rho sin(theta/2) from its own periodic image, rho its distance from the axis; clear
// of it needs rho >= r / sin(theta/2), and inside the cylinder rho <= R - r, so
//   R >= r (1 + 1 / sin(theta/2))        (n = 1: R >= r)
// (for a wedge this also gives the width at R, 2 R sin(theta/2) >= 2 r).  The platens need
// H >= 2 r.  The number of spheres of a generated (or FCC lattice) specimen is about
//   N = (1 - porosity) (theta/2) R^2 H / E[pi d^3 / 6]
// and is refused above max_spheres.
#include "triaxial_parameters.h"

namespace app {

/// 1e7 spheres: ~8 GB (about 0.8 kB per sphere, README "Performance") and ~1 s per step at
/// ~1e7 particle-steps/s, i.e. days for a test of 1e5 steps.
constexpr double max_spheres = 1e7;

/// Throws EntryError naming the Geometry entry (and the Particles entries in the message)
/// when the specimen cannot hold a sphere of the largest diameter, or would take more than
/// max_spheres.  Source = file is checked sphere by sphere when the file is read.
void check_specimen_capacity(const TriaxialParameters &prm);

} // namespace app
