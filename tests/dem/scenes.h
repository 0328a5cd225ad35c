#pragma once
// Small scenes shared by the DEM tests.
#include "dem/system/dem_system.h"

#include <random>

namespace scenes {

/// Chrome steel, as in the seed paper's validation tests (G = E / 2(1+nu) = 82 GPa).
inline dem::Material steel() { return {"steel", 7800.0, 210e9, 0.28}; }

/// A table with one material and the given pair properties.
inline dem::MaterialTable one_material(const dem::Material &m, double friction, double restitution) {
  dem::PairProperties p;
  p.friction = friction;
  p.restitution = restitution;
  return dem::MaterialTable::single(m, p);
}

/// Six fixed walls of material `mat` around the box [lo, hi].
inline void add_box_walls(dem::DemSystem &s, const common::Vec3 &lo, const common::Vec3 &hi, int mat) {
  for (int d = 0; d < 3; ++d) {
    common::Vec3 n = common::Vec3::Zero();
    n[d] = 1.0;
    s.add_wall(dem::PlaneWall::fixed(lo, n, mat));
    s.add_wall(dem::PlaneWall::fixed(hi, -n, mat));
  }
}

/// Fixed side walls at x, y = lo and hi and a floor at z = lo (an open box); returns the floor.
inline std::size_t add_open_box(dem::DemSystem &s, const common::Vec3 &lo, const common::Vec3 &hi, int mat) {
  for (int d = 0; d < 2; ++d) {
    common::Vec3 n = common::Vec3::Zero();
    n[d] = 1.0;
    s.add_wall(dem::PlaneWall::fixed(lo, n, mat));
    s.add_wall(dem::PlaneWall::fixed(hi, -n, mat));
  }
  return s.add_wall(dem::PlaneWall::fixed(lo, common::Vec3::UnitZ(), mat));
}

/// n^3 spheres of radius r on a cubic lattice of spacing `spacing` starting at `origin`, with
/// random velocities of magnitude up to vmax (seeded) and optionally random radii in
/// [r_min, r] when r_min < r.
inline void add_lattice(dem::DemSystem &s, int n, double r, double spacing, const common::Vec3 &origin, double vmax,
                        unsigned seed, double r_min = -1.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), ur(r_min > 0 ? r_min : r, r);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const common::Vec3 x = origin + spacing * common::Vec3(i + 0.5, j + 0.5, k + 0.5);
        const common::Vec3 v(u(rng), u(rng), u(rng));
        s.add_particle(x, r_min > 0 ? ur(rng) : r, 0, vmax * v / std::sqrt(3.0));
      }
}

} // namespace scenes
