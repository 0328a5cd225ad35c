#pragma once
// The per-step contact loops: particle-particle pairs of the Verlet list and particle-wall
// candidates.  Templated on the contact law and the energy tally so that the inner loop has
// no virtual call, no branch on the model and no energy work unless asked for.
#include "contact_law.h"
#include "contact_parameters.h"
#include "contact_record.h"
#include "cylinder_wall.h"
#include "neighbour_list.h"
#include "overlap_watch.h"
#include "particle_store.h"
#include "plane_wall.h"

#include <algorithm>
#include <cmath>

namespace dem {

/// Kinematics of the contact of spheres i and j at separation d = x_i - x_j, |d|^2 = dist2 <
/// (r_i + r_j)^2.
inline ContactKinematics pair_kinematics(const Vec3 &d, double dist2, double ri, double rj, double mi, double mj,
                                         const Vec3 &vi, const Vec3 &vj, const Vec3 &wi, const Vec3 &wj) {
  const double rsum = ri + rj, dist = std::sqrt(dist2);
  // One division serves 1/dist, R* = r_i r_j / (r_i + r_j) and m* = m_i m_j / (m_i + m_j).
  const double msum = mi + mj, inv = 1.0 / (dist * rsum * msum);
  ContactKinematics kin;
  kin.normal = (inv * rsum * msum) * d;
  kin.overlap = rsum - dist;
  kin.R_eff = ri * rj * (dist * msum) * inv;
  kin.m_eff = mi * mj * (dist * rsum) * inv;
  // Velocity of i's contact point relative to j's: v_i - v_j - (r_i w_i + r_j w_j) x n.
  kin.v_rel = vi - vj - (ri * wi + rj * wj).cross(kin.normal);
  return kin;
}

/// Forces of the pairs of particles i in [i0, i1), added to F and T (which may be a thread's
/// private buffers), and appended to `record` unless it is null.  Pairs that no longer touch
/// lose their tangential history.
template <class Law, class Tally>
void pair_forces(const ParticleStore &p, const PairConstantsTable &pc, NeighbourList &list, std::size_t i0,
                 std::size_t i1, double dt, Vec3 *F, Vec3 *T, Tally &tally, OverlapWatch &watch,
                 ContactRecord *record) {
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
      const double rj = r[j];
      const ContactKinematics kin = pair_kinematics(d, dist2, ri, rj, mi, m[j], vi, v[j], wi, w[j]);
      const Vec3 &n = kin.normal;
      rotate_tangential_history(hist[k], n, 0.5 * dt * (wi + w[j]).dot(n));
      const Vec3 force = Law::force(pc(mati, mat[j]), kin, dt, hist[k], tally);
      fi += force;
      F[j] -= force;
      // The force acts at -r_i n from i and +r_j n from j.
      const Vec3 nxf = n.cross(force);
      ti -= ri * nxf;
      T[j] -= rj * nxf;
      watch.see(kin.overlap, std::min(ri, rj), i, j, false);
      if (record)
        record->push_back({static_cast<std::uint32_t>(i), j, false, force, n, ri - 0.5 * kin.overlap,
                           rj - 0.5 * kin.overlap});
    }
    F[i] += fi;
    T[i] += ti;
  }
}

/// Forces of the self-mirror pairs of a wedge (a particle and its own image at k = n/2, see
/// NeighbourList): the contact is computed in full (its history is the whole tangential force)
/// and half of it is applied to each side, energies booked at one half; recorded with the half.
template <class Law, class Tally>
void mirror_pair_forces(ParticleStore &p, const PairConstantsTable &pc, NeighbourList &list, double dt,
                        Tally &tally, OverlapWatch &watch, ContactRecord *record) {
  Tally own;
  for (std::size_t q = 0; q < list.mirror_first.size(); ++q) {
    const std::uint32_t i = list.mirror_first[q], j = list.mirror_second[q];
    const Vec3 d = p.x[i] - p.x[j];
    const double rsum = p.r[i] + p.r[j], dist2 = d.squaredNorm();
    Vec3 &h = list.mirror_history[q];
    if (dist2 >= rsum * rsum) {
      h.setZero();
      continue;
    }
    const ContactKinematics kin =
        pair_kinematics(d, dist2, p.r[i], p.r[j], p.m[i], p.m[j], p.v[i], p.v[j], p.w[i], p.w[j]);
    rotate_tangential_history(h, kin.normal, 0.5 * dt * (p.w[i] + p.w[j]).dot(kin.normal));
    const Vec3 half = 0.5 * Law::force(pc(p.material[i], p.material[j]), kin, dt, h, own);
    const Vec3 nxf = kin.normal.cross(half);
    p.f[i] += half;
    p.f[j] -= half;
    p.t[i] -= p.r[i] * nxf;
    p.t[j] -= p.r[j] * nxf;
    watch.see(kin.overlap, p.r[i], i, j, false);
    if (record)
      record->push_back({i, j, false, half, kin.normal, p.r[i] - 0.5 * kin.overlap, p.r[j] - 0.5 * kin.overlap});
  }
  own.scale(0.5);
  tally += own;
}

/// The force on particle i from a rigid wall touching it with unit normal n (from the wall to
/// i) and overlap delta > 0, the wall surface moving at v_wall; the wall is flat at the
/// contact (R* = r_i) and infinitely heavy (m* = m_i).  Adds force and torque to i, and the
/// contact's elastic normal force and stiffness to `servo` (what a stress servo acts on: the
/// viscous part follows the wall's own speed and would turn its feedback into chatter).
template <class Law, class Tally>
Vec3 wall_contact(ParticleStore &p, const PairConstantsTable &pc, std::uint32_t i, const Vec3 &n, double overlap,
                  const Vec3 &v_wall, int wall_material, double dt, Vec3 &history, Tally &tally,
                  ServoFeedback &servo) {
  const double ri = p.r[i];
  ContactKinematics kin;
  kin.normal = n;
  kin.overlap = overlap;
  kin.R_eff = ri;
  kin.m_eff = p.m[i];
  kin.v_rel = p.v[i] - ri * p.w[i].cross(n) - v_wall;
  rotate_tangential_history(history, n, 0.5 * dt * p.w[i].dot(n));
  const PairConstants &c = pc(p.material[i], wall_material);
  const Vec3 force = Law::force(c, kin, dt, history, tally);
  const NormalResponse elastic = Law::elastic_normal(c, overlap, ri);
  servo.force += elastic.force;
  servo.stiffness += elastic.stiffness;
  p.f[i] += force;
  p.t[i] -= ri * n.cross(force);
  return force;
}

/// Forces between the particles and one wall; records the force on the wall (and each contact
/// in `record` unless it is null).
template <class Law, class Tally>
void wall_forces(ParticleStore &p, const PairConstantsTable &pc, PlaneWall &wall, std::size_t wall_index,
                 double dt, Tally &tally, OverlapWatch &watch, ContactRecord *record) {
  const Vec3 n = wall.normal(), o = wall.point(), vw = wall.velocity();
  const int matw = wall.material();
  Vec3 on_wall = Vec3::Zero();
  ServoFeedback servo;
  for (std::size_t q = 0; q < wall.candidates.size(); ++q) {
    const std::uint32_t i = wall.candidates[q];
    const double ri = p.r[i];
    const double overlap = ri - (p.x[i] - o).dot(n);
    if (overlap <= 0.0) {
      if (!wall.history[q].isZero(0.0))
        wall.history[q].setZero();
      continue;
    }
    const Vec3 force = wall_contact<Law>(p, pc, i, n, overlap, vw, matw, dt, wall.history[q], tally, servo);
    on_wall -= force;
    tally.wall(force.dot(vw) * dt);
    watch.see(overlap, ri, i, wall_index, true);
    if (record)
      record->push_back({i, static_cast<std::uint32_t>(wall_index), true, force, n, ri - 0.5 * overlap, 0.0});
  }
  wall.set_force(on_wall, servo);
}

/// Forces between the particles and the cylindrical lateral wall; records its radial force
/// (and each contact in `record` unless it is null).
template <class Law, class Tally>
void cylinder_wall_forces(ParticleStore &p, const PairConstantsTable &pc, CylinderWall &wall, double dt,
                          Tally &tally, OverlapWatch &watch, std::size_t wall_index, ContactRecord *record) {
  const double R = wall.radius(), speed = wall.radial_speed();
  double radial = 0.0;
  ServoFeedback servo;
  for (std::size_t q = 0; q < wall.candidates.size(); ++q) {
    const std::uint32_t i = wall.candidates[q];
    const double rho = std::hypot(p.x[i].x(), p.x[i].y()), overlap = rho + p.r[i] - R;
    if (overlap <= 0.0) {
      if (!wall.history[q].isZero(0.0))
        wall.history[q].setZero();
      continue;
    }
    const Vec3 n(-p.x[i].x() / rho, -p.x[i].y() / rho, 0.0);
    const Vec3 v_wall = -speed * n; // the surface moves radially at dR/dt
    const Vec3 force =
        wall_contact<Law>(p, pc, i, n, overlap, v_wall, wall.material(), dt, wall.history[q], tally, servo);
    radial += force.dot(n);
    tally.wall(force.dot(v_wall) * dt);
    watch.see(overlap, p.r[i], i, wall_index, true);
    if (record)
      record->push_back(
          {i, static_cast<std::uint32_t>(wall_index), true, force, n, p.r[i] - 0.5 * overlap, 0.0});
  }
  wall.set_radial_force(radial, servo);
}

} // namespace dem
