#pragma once
// The image particles of a periodic wedge: rotated copies R^k x of owned particles that lie
// within reach of the wedge, stored as extra rows of the ParticleStore after the owned ones
// (rows n_owned + g), so that the force kernel treats them as ordinary neighbours.
//
// Protocol (DemSystem): create() at every neighbour rebuild, after the owned particles were
// mapped into the wedge and sorted; refresh() before every force evaluation (images follow
// their owners rigidly: x, v, w rotated); fold_forces() after it (the force and torque on an
// image are turned back, R^-k, and added to its owner).  A contact between i and image k of j
// is the contact between the copy of i in the wedge and the copy of j in the k-th neighbouring
// wedge; applying the reaction to j through the fold is Newton's third law across the period.
#include "dem/search/cell_grid.h"
#include "dem/particles/particle_store.h"
#include "dem/periodic/periodic_wedge.h"

#include <cstdint>
#include <vector>

namespace dem {

class WedgeImages {
public:
  /// Appends the images of every owned particle lying closer than reach (m) to the sector,
  /// sorted by the cells of `grid` (a copy of the owned particles' grid, re-sorted here over the
  /// images: its cell_start() then indexes image g at row n_owned + g).
  void create(ParticleStore &p, const PeriodicWedge &wedge, double reach, CellGrid &grid);
  /// Removes the image rows.
  void clear(ParticleStore &p);
  /// Sets position, velocity and spin of every image from its owner.
  void refresh(ParticleStore &p, const PeriodicWedge &wedge) const;
  /// Adds R^-k (force, torque) of every image to its owner.
  void fold_forces(ParticleStore &p, const PeriodicWedge &wedge) const;

  std::size_t size() const { return owner_.size(); }
  const std::vector<std::uint32_t> &owner() const { return owner_; } ///< owned row of image g
  const std::vector<int> &turn() const { return turn_; }             ///< k of image g, in [1, n)

private:
  std::vector<std::uint32_t> owner_;
  std::vector<int> turn_;
  std::vector<int> scratch_turns_;
  std::vector<Vec3> scratch_x_;
};

} // namespace dem
