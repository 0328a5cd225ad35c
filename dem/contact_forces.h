#pragma once
// The per-step contact loops: particle-particle pairs of the Verlet list and particle-wall
// candidates.  Templated on the contact law and the energy tally so that the inner loop has
// no virtual call, no branch on the model and no energy work unless asked for.
#include "contact_law.h"
#include "contact_parameters.h"
#include "neighbour_list.h"
#include "particle_store.h"
#include "plane_wall.h"

#include <algorithm>
#include <cmath>

namespace dem {

/// Largest overlap seen, relative to the smaller radius, and where (for the instability report).
struct OverlapWatch {
  double worst = 0.0;
  std::size_t i = 0, j = 0; ///< particle indices; j is a wall index when `wall`
  bool wall = false;
  /// Sees an overlap (m) relative to a radius (m); divides only for a new worst.
  void see(double overlap, double radius, std::size_t a, std::size_t b, bool is_wall) {
    if (overlap > worst * radius) {
      worst = overlap / radius;
      i = a;
      j = b;
      wall = is_wall;
    }
  }
};

/// Forces of the pairs of particles i in [i0, i1), added to F and T (which may be a thread's
/// private buffers).  Pairs that no longer touch lose their tangential history.
template <class Law, class Tally>
void pair_forces(const ParticleStore &p, const PairConstantsTable &pc, NeighbourList &list, std::size_t i0,
                 std::size_t i1, double dt, Vec3 *F, Vec3 *T, Tally &tally, OverlapWatch &watch) {
  const Vec3 *x = p.x.data(), *v = p.v.data(), *w = p.w.data();
  const double *r = p.r.data(), *m = p.m.data();
  const int *mat = p.material.data();
  const std::uint32_t *nb = list.neighbours.data(), *off = list.offsets.data();
  Vec3 *hist = list.history.data();
  for (std::size_t i = i0; i < i1; ++i) {
    const Vec3 xi = x[i], vi = v[i], wi = w[i];
    const double ri = r[i], mi = m[i];
    const int mati = mat[i];
    Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t j = nb[k];
      const Vec3 d = xi - x[j];
      const double rsum = ri + r[j];
      const double dist2 = d.squaredNorm();
      if (dist2 >= rsum * rsum) {
        if (!hist[k].isZero(0.0)) // written only when a contact ends: no store per idle pair
          hist[k].setZero();
        continue;
      }
      const double rj = r[j], mj = m[j];
      const double dist = std::sqrt(dist2);
      // One division serves 1/dist, R* = r_i r_j / (r_i + r_j) and m* = m_i m_j / (m_i + m_j).
      const double msum = mi + mj, inv = 1.0 / (dist * rsum * msum);
      const Vec3 n = (inv * rsum * msum) * d;
      ContactKinematics kin;
      kin.normal = n;
      kin.overlap = rsum - dist;
      kin.R_eff = ri * rj * (dist * msum) * inv;
      kin.m_eff = mi * mj * (dist * rsum) * inv;
      // Velocity of i's contact point relative to j's: v_i - v_j - (r_i w_i + r_j w_j) x n.
      kin.v_rel = vi - v[j] - (ri * wi + rj * w[j]).cross(n);
      rotate_tangential_history(hist[k], n, 0.5 * dt * (wi + w[j]).dot(n));
      const Vec3 force = Law::force(pc(mati, mat[j]), kin, dt, hist[k], tally);
      fi += force;
      F[j] -= force;
      // The force acts at -r_i n from i and +r_j n from j.
      const Vec3 nxf = n.cross(force);
      ti -= ri * nxf;
      T[j] -= rj * nxf;
      watch.see(kin.overlap, std::min(ri, rj), i, j, false);
    }
    F[i] += fi;
    T[i] += ti;
  }
}

/// Forces between the particles and one wall; records the force on the wall.
template <class Law, class Tally>
void wall_forces(ParticleStore &p, const PairConstantsTable &pc, PlaneWall &wall, std::size_t wall_index,
                 double dt, Tally &tally, OverlapWatch &watch) {
  const Vec3 n = wall.normal(), o = wall.point(), vw = wall.velocity();
  const int matw = wall.material();
  Vec3 on_wall = Vec3::Zero();
  for (std::size_t q = 0; q < wall.candidates.size(); ++q) {
    const std::uint32_t i = wall.candidates[q];
    const double ri = p.r[i];
    const double overlap = ri - (p.x[i] - o).dot(n);
    if (overlap <= 0.0) {
      if (!wall.history[q].isZero(0.0))
        wall.history[q].setZero();
      continue;
    }
    ContactKinematics kin;
    kin.normal = n;
    kin.overlap = overlap;
    kin.R_eff = ri;
    kin.m_eff = p.m[i];
    kin.v_rel = p.v[i] - ri * p.w[i].cross(n) - vw;
    rotate_tangential_history(wall.history[q], n, 0.5 * dt * p.w[i].dot(n));
    const Vec3 force = Law::force(pc(p.material[i], matw), kin, dt, wall.history[q], tally);
    p.f[i] += force;
    p.t[i] -= ri * n.cross(force);
    on_wall -= force;
    tally.wall(force.dot(vw) * dt);
    watch.see(overlap, ri, i, wall_index, true);
  }
  wall.set_force(on_wall);
}

} // namespace dem
