#pragma once
// Seeded random packings of spheres filling a region at a target porosity: random sequential
// addition at a low solid fraction, then radius expansion with geometric overlap relaxation.
//
//  1. Draw N radii (stratified sampling, SizeDistribution::sample_radii).  N = round((1 - n) V /
//     E[v]) unless given; a given N instead scales all radii by one factor (Packing::radius_scale)
//     so that the solid volume is (1 - n) V.
//  2. Shrink all radii by s0 so that the solid fraction is 0.25 (random sequential addition of
//     equal spheres jams at 0.38) and place the spheres one by one, largest first, at random
//     positions free of overlap (a trial position is redrawn until it is free).
//  3. Grow the radii in steps s -> 1.1 s, each followed by relaxation sweeps until the largest
//     overlap, relative to the smaller radius of the pair (to the sphere's radius at the
//     boundary), is <= tolerance.  A sweep is a Jacobi step: every overlapping pair asks each of
//     its spheres to move apart by half the overlap along the normal; a sphere moves by the mean
//     of its contacts' requests (the under-relaxation that keeps a sphere with many contacts from
//     overshooting), plus momentum (heavy ball, reset whenever it works against the requests),
//     and is projected back inside the region.
//     A relaxation that stalls (the largest overlap not halved in `stall_sweeps` sweeps) is
//     jammed, not slow: e.g. a ring of spheres crowded into the corner of the lateral wall and
//     an end, every pair's request pointing into the walls, holds its overlaps for good.  Each
//     sphere still overlapping beyond the tolerance is then kicked by its largest overlap in a
//     random direction (the seeded generator's, drawn serially), which breaks the jam.
//  4. The packing at s = 1 within tolerance is the result.  If max_iterations sweeps are spent
//     first, the target porosity is too low (too dense) for the region and distribution:
//     InputError, stating the densest porosity that was reached within tolerance.
// The result depends only on the spec, not on the number of OpenMP threads: the same seed gives
// a bit-identical packing.
#include "dem/search/cell_bins.h"
#include "dem/packing/packing_region.h"
#include "dem/packing/size_distribution.h"
#include "common/vec3.h"

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace dem {

struct PackingSpec {
  std::shared_ptr<const PackingRegion> region; ///< BoxRegion, CylinderRegion, ...
  SizeDistribution sizes;
  /// Target porosity n = 1 - solid volume / V, in (0.26, 1).  The densest packing of equal
  /// spheres (FCC) has n = 1 - pi/(3 sqrt 2) = 0.2595; random packings of equal spheres reach
  /// about 0.36 in the bulk, but the layer along a wall is looser, so a region a few tens of
  /// diameters wide reaches less: 20,000 equal spheres in a cube reach 0.39 (0.37 inside),
  /// 2,000 about 0.42.  A target too dense to reach ends in InputError.
  double target_porosity = 0.0;
  std::size_t n_particles = 0; ///< 0: N = round((1 - n) V / E[v]); > 0: radii scaled to fit n
  std::uint64_t seed = 0;
  double overlap_tolerance = 1e-3; ///< largest overlap / smaller radius accepted, in (0, 0.1]
  int max_iterations = 10000;      ///< relaxation sweeps in all, growth included, >= 1
  int threads = 1;                 ///< OpenMP threads of the relaxation, >= 1 (same result for any)
};

struct Packing {
  std::vector<Vec3> centres; ///< m
  std::vector<double> radii; ///< m
  double porosity = 0.0;     ///< 1 - sum(4/3 pi r^3) / V of the returned spheres
  /// Largest overlap relative to the smaller radius of the pair (to the sphere's radius at the
  /// boundary), over all pairs and the boundary; <= the tolerance.
  double max_overlap = 0.0;
  int iterations = 0; ///< relaxation sweeps used
  /// Factor applied to the sampled radii so that a given n_particles meets the target porosity;
  /// 1 when N is derived from the porosity (the radii are then exactly as sampled).
  double radius_scale = 1.0;
};

class PackingGenerator {
public:
  /// Validates the spec and draws the radii; every bad input throws InputError here.
  explicit PackingGenerator(PackingSpec spec);
  /// Places, grows and relaxes the spheres; throws InputError if the target is too dense.
  Packing run();

private:
  void draw_radii();
  void place_by_random_addition(double scale);
  void sort_into_cell_order();
  void set_radius_scale(double scale);
  void add_images(std::uint32_t owner);
  void build_neighbour_list();
  bool relax();
  double sweep();
  double move();
  void kick_overlapping();
  double porosity_at(double scale) const;
  double largest_scale_within_tolerance(double scale) const;
  [[noreturn]] void throw_too_dense(double densest_scale, double failed_scale) const;

  PackingSpec spec_;
  const PackingRegion &region_;
  std::mt19937_64 rng_;
  std::uint32_t n_ = 0;              // real spheres; entries from n_ on in pos_ and rad_ are images
  std::vector<double> final_radius_; // m
  double solid_volume_ = 0.0;        // of the final radii (m^3)
  double radius_scale_ = 1.0;
  double skin_ = 0.0, reach_ = 0.0; // m
  std::vector<Vec3> pos_;           // centres of the spheres, then of their images (m)
  std::vector<double> rad_;         // current radii of the spheres, then of their images (m)
  std::vector<std::uint32_t> image_owner_;
  std::vector<PeriodicImage> image_map_, new_images_;
  std::vector<Vec3> pos_at_build_, request_, velocity_;
  std::vector<double> worst_of_; // each sphere's largest overlap in the last sweep (m)
  std::vector<std::uint32_t> offsets_, neighbours_; // full list: pairs of i in both directions
  std::vector<std::vector<std::uint32_t>> thread_neighbours_;
  CellBins cells_;
  int iterations_ = 0;
  double last_overlap_ = 0.0;
};

} // namespace dem
