#pragma once
// The per-step contact loops: particle-particle pairs of the Verlet list, the candidates of
// each surface, and the contacts of external boundaries.  Templated on the contact law and the energy tally so that the inner loop has
// no virtual call, no branch on the model and no energy work unless asked for.
#include "dem/contact/contact_law.h"
#include "dem/contact/contact_parameters.h"
#include "dem/contact/contact_record.h"
#include "dem/boundaries/cylinder_wall.h"
#include "dem/boundaries/external_boundary.h"
#include "dem/search/neighbour_list.h"
#include "dem/contact/overlap_watch.h"
#include "dem/particles/particle_store.h"
#include "dem/boundaries/plane_wall.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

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
  kin.r_i = ri;
  kin.r_j = rj;
  return kin;
}

/// The rolling kinematics of a pair, for a law with a rolling part only (Law::has_rolling):
/// w_rel = w_i - w_j and the reduced moment of inertia I* = I_i I_j / (I_i + I_j), from the
/// inverse inertias 1/I (1/(kg m^2)).
inline void add_rolling_kinematics(ContactKinematics &kin, const Vec3 &wi, const Vec3 &wj, double inv_Ii,
                                   double inv_Ij) {
  kin.w_rel = wi - wj;
  kin.I_eff = 1.0 / (inv_Ii + inv_Ij);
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
      ContactKinematics kin = pair_kinematics(d, dist2, ri, rj, mi, m[j], vi, v[j], wi, w[j]);
      if constexpr (Law::has_rolling)
        add_rolling_kinematics(kin, wi, w[j], p.inv_inertia[i], p.inv_inertia[j]);
      const Vec3 &n = kin.normal;
      rotate_tangential_history(hist[k], n, 0.5 * dt * (wi + w[j]).dot(n));
      const ContactResult res = Law::force(pc(mati, mat[j]), kin, dt, hist[k], tally);
      const Vec3 &force = res.force;
      fi += force;
      F[j] -= force;
      ti += res.torque_i;
      T[j] += res.torque_j;
      if constexpr (Law::has_rolling) {
        ti += res.couple;
        T[j] -= res.couple;
      }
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
    ContactKinematics kin =
        pair_kinematics(d, dist2, p.r[i], p.r[j], p.m[i], p.m[j], p.v[i], p.v[j], p.w[i], p.w[j]);
    if constexpr (Law::has_rolling)
      add_rolling_kinematics(kin, p.w[i], p.w[j], p.inv_inertia[i], p.inv_inertia[j]);
    rotate_tangential_history(h, kin.normal, 0.5 * dt * (p.w[i] + p.w[j]).dot(kin.normal));
    const ContactResult res = Law::force(pc(p.material[i], p.material[j]), kin, dt, h, own);
    const Vec3 half = 0.5 * res.force;
    p.f[i] += half;
    p.f[j] -= half;
    p.t[i] += 0.5 * res.torque_i;
    p.t[j] += 0.5 * res.torque_j;
    if constexpr (Law::has_rolling) {
      p.t[i] += 0.5 * res.couple;
      p.t[j] -= 0.5 * res.couple;
    }
    watch.see(kin.overlap, p.r[i], i, j, false);
    if (record)
      record->push_back({i, j, false, half, kin.normal, p.r[i] - 0.5 * kin.overlap, p.r[j] - 0.5 * kin.overlap});
  }
  own.scale(0.5);
  tally += own;
}

/// The law's answer for particle row i touching a rigid surface (SurfaceContact: normal from
/// the surface to i, overlap > 0, surface velocity at the contact point); the surface is flat at
/// the contact (R* = r_i) and infinitely heavy (m* = m_i).  Updates the tangential history.
template <class Law, class Tally>
DEM_CONTACT_INLINE ContactResult surface_contact_result(const ParticleStore &p, const PairConstants &c,
                                                        std::uint32_t i, const SurfaceContact &sc, double dt,
                                                        Vec3 &history, Tally &tally) {
  const double ri = p.r[i];
  const Vec3 &n = sc.normal;
  ContactKinematics kin;
  kin.normal = n;
  kin.overlap = sc.overlap;
  kin.R_eff = ri;
  kin.m_eff = p.m[i];
  kin.v_rel = p.v[i] - ri * p.w[i].cross(n) - sc.velocity;
  kin.r_i = ri;
  kin.r_j = 0.0; // the surface's torque is not needed
  if constexpr (Law::has_rolling) {
    kin.w_rel = p.w[i]; // a surface does not spin
    kin.I_eff = 1.0 / p.inv_inertia[i];
  }
  rotate_tangential_history(history, n, 0.5 * dt * p.w[i].dot(n));
  return Law::force(c, kin, dt, history, tally);
}

/// The force on particle row i from a rigid surface touching it (surface_contact_result).
/// Adds force and torque to row i and the contact's reaction to `reaction` (the force on the
/// surface, its compressive normal part, and the elastic part with its stiffness, which a
/// stress servo acts on: the viscous part follows the wall's own speed and would turn its
/// feedback into chatter).
template <class Law, class Tally>
Vec3 surface_contact(ParticleStore &p, const PairConstantsTable &pc, std::uint32_t i, const SurfaceContact &sc,
                     int surface_material, double dt, Vec3 &history, Tally &tally, SurfaceReaction &reaction) {
  const PairConstants &c = pc(p.material[i], surface_material);
  const ContactResult res = surface_contact_result<Law>(p, c, i, sc, dt, history, tally);
  const Vec3 &force = res.force;
  const NormalResponse elastic = Law::elastic_normal(c, sc.overlap, p.r[i]);
  reaction.force -= force;
  reaction.normal_force += force.dot(sc.normal);
  reaction.elastic_force += elastic.force;
  reaction.stiffness += elastic.stiffness;
  p.f[i] += force;
  p.t[i] += res.torque_i;
  if constexpr (Law::has_rolling)
    p.t[i] += res.couple;
  return force;
}

/// The overlap watch and the record (surface `index`: see RecordedContact) of one surface
/// contact.
inline void note_surface_contact(std::uint32_t i, double ri, const SurfaceContact &sc, const Vec3 &force,
                                 std::size_t index, OverlapWatch &watch, ContactRecord *record) {
  watch.see(sc.overlap, ri, i, index, true);
  if (record)
    record->push_back({i, static_cast<std::uint32_t>(index), true, force, sc.normal, ri - 0.5 * sc.overlap, 0.0});
}

/// The bookkeeping of one surface contact: the moving surface's work, the overlap watch, the
/// record.
template <class Tally>
void see_surface_contact(std::uint32_t i, double ri, const SurfaceContact &sc, const Vec3 &force, std::size_t index,
                         double dt, Tally &tally, OverlapWatch &watch, ContactRecord *record) {
  tally.wall(force.dot(sc.velocity) * dt);
  note_surface_contact(i, ri, sc, force, index, watch, record);
}

/// Forces between the particles and one built-in surface (a PlaneWall, the CylinderWall: any
/// class with material(), contact(x, r), candidates, history and set_reaction(), see
/// surface.h); records its reaction, and each contact in `record` unless it is null.
template <class Law, class Surface, class Tally>
void surface_forces(ParticleStore &p, const PairConstantsTable &pc, Surface &surface, std::size_t index, double dt,
                    Tally &tally, OverlapWatch &watch, ContactRecord *record) {
  const int material = surface.material();
  SurfaceReaction reaction;
  for (std::size_t q = 0; q < surface.candidates.size(); ++q) {
    const std::uint32_t i = surface.candidates[q];
    const SurfaceContact sc = surface.contact(p.x[i], p.r[i]);
    if (sc.overlap <= 0.0) {
      if (!surface.history[q].isZero(0.0))
        surface.history[q].setZero();
      continue;
    }
    const Vec3 force = surface_contact<Law>(p, pc, i, sc, material, dt, surface.history[q], tally, reaction);
    see_surface_contact(i, p.r[i], sc, force, index, dt, tally, watch, record);
  }
  surface.set_reaction(reaction);
}

/// The force of one external contact (ExternalBoundary::find_contacts, on an owned or an
/// image row) and its linearisation, its energy tallied apart (the moving body's work
/// included).
template <class Law, class Tally>
void evaluate_external_contact(const ParticleStore &p, const PairConstantsTable &pc, const ExternalContact &c,
                               int material, double dt, ExternalEvaluation &out) {
  const PairConstants &k = pc(p.material[c.row], material);
  Tally tally;
  const ContactResult res = surface_contact_result<Law>(p, k, c.row, c.contact, dt, *c.history, tally);
  ExternalReaction &x = out.reaction;
  x.force = res.force;
  x.normal_stiffness = res.normal_stiffness;
  x.tangential_stiffness = res.tangential_stiffness;
  x.normal_damping = res.normal_damping;
  out.torque = res.torque_i;
  if constexpr (Law::has_rolling)
    out.couple = res.couple;
  tally.wall(res.force.dot(c.contact.velocity) * dt);
  if constexpr (std::is_same_v<Tally, EnergyTally>)
    out.energy = tally;
}

/// The run's law lent to the external bodies (ParticleView::law).
template <class Law, class Tally> class RunExternalLaw final : public ExternalForceLaw {
public:
  RunExternalLaw(const ParticleStore &p, const PairConstantsTable &pc, double dt) : p_(p), pc_(pc), dt_(dt) {}
  void evaluate(const ExternalContact &contact, int material, ExternalEvaluation &out) const override {
    evaluate_external_contact<Law, Tally>(p_, pc_, contact, material, dt_, out);
  }

private:
  const ParticleStore &p_;
  const PairConstantsTable &pc_;
  double dt_;
};

/// The forces of the contacts an external boundary found, added to their rows and booked in
/// the contacts' order: each contact's evaluation by the body (ExternalContact::evaluated), or
/// else by `law` here; the force on the particle of each contact and its stiffnesses go to
/// `reactions`.
template <class Tally>
void external_forces(ParticleStore &p, const std::vector<const ExternalContact *> &contacts, const ExternalForceLaw &law,
                     int material, std::size_t index, std::vector<ExternalReaction> &reactions, Tally &tally,
                     OverlapWatch &watch, ContactRecord *record) {
  reactions.resize(contacts.size());
  ExternalEvaluation here;
  for (std::size_t q = 0; q < contacts.size(); ++q) {
    const ExternalContact &c = *contacts[q];
    const ExternalEvaluation *e = c.evaluated;
    if (!e) {
      law.evaluate(c, material, here);
      e = &here;
    }
    p.f[c.row] += e->reaction.force;
    p.t[c.row] += e->torque;
    p.t[c.row] += e->couple;
    if constexpr (std::is_same_v<Tally, EnergyTally>)
      tally += e->energy;
    reactions[q] = e->reaction;
    note_surface_contact(c.row, p.r[c.row], c.contact, e->reaction.force, index, watch, record);
  }
}

} // namespace dem
