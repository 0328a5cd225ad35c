#include "dem/packing/packing_generator.h"

#include "common/error.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>

namespace dem {

namespace {
// Random sequential addition runs at this solid fraction: well below the 0.38 at which it jams
// for equal spheres, so that a random trial position is free often enough.
constexpr double addition_solid_fraction = 0.25;
// Trial positions per sphere before random sequential addition gives up.
constexpr int max_addition_attempts = 100000;
// Radius growth per step, s -> (1 + growth) s: the solid fraction grows by 1.1^3 = 1.33 a step,
// 0.25 -> 0.6 in five (the last one short).  Finer steps cost more sweeps in all, since every
// step must relax to the tolerance again.
constexpr double growth = 0.1;
// Heavy-ball momentum of the relaxation.  Jacobi alone needs O(L^2) sweeps for the
// long-wavelength rearrangements of a packing L diameters wide (the condition number of the
// contact network); momentum brings that to about its square root.  20,000 equal spheres in a
// box reach porosity 0.40 in 1,339 sweeps with it, and not within 30,000 without.
constexpr double momentum = 0.98;
// Sweeps without the largest overlap halving after which the relaxation counts as jammed and
// the overlapping spheres are kicked.  A relaxation that converges halves its largest overlap
// every few tens of sweeps (the physical specimen's mould: ~350 sweeps from 0.25 to 0.55 solid
// fraction in all); a jammed one holds it for good (0.12 r over 40,000 sweeps).
constexpr int stall_sweeps = 500;
// Neighbour-list skin / largest radius.  A sweep moves a sphere by about an overlap, 1e-3 to
// 1e-2 r, so a list lasts several sweeps while staying short (cut-off r_i + r_j + skin).
constexpr double skin_factor = 0.1;

double sphere_volume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

const PackingRegion &region_of(const PackingSpec &spec) {
  if (!spec.region)
    throw InputError("packing region is not set: assign PackingSpec::region (a BoxRegion or CylinderRegion)");
  return *spec.region;
}
} // namespace

PackingGenerator::PackingGenerator(PackingSpec spec)
    : spec_(std::move(spec)), region_(region_of(spec_)), rng_(spec_.seed) {
  require(spec_.target_porosity > 0.26 && spec_.target_porosity < 1.0, "target porosity",
          spec_.target_porosity,
          "in (0.26, 1): the densest packing of equal spheres (FCC) has 1 - pi/(3 sqrt 2) = 0.2595, random "
          "packings reach about 0.36");
  require(spec_.overlap_tolerance > 0.0 && spec_.overlap_tolerance <= 0.1,
          "overlap tolerance (fraction of the smaller radius)", spec_.overlap_tolerance, "in (0, 0.1]");
  require(spec_.max_iterations >= 1, "max relaxation iterations", spec_.max_iterations, ">= 1");
  require(spec_.threads >= 1, "threads", spec_.threads, ">= 1");
  draw_radii();
  const double r_max = *std::max_element(final_radius_.begin(), final_radius_.end());
  require(r_max <= region_.inscribed_radius(), "largest sphere radius (m)", r_max,
          "<= " + std::to_string(region_.inscribed_radius()) + " m, the inscribed radius of the region");
  skin_ = skin_factor * r_max;
  // Every pair of the list is closer than 2 r_max + skin, and an image matters if it can come
  // within r_i + r_j of a sphere inside the region before the next list build.
  reach_ = 2.0 * r_max + skin_;
  cells_.setup(region_.lower_corner(), region_.upper_corner(), reach_, 8 * std::size_t{n_} + 64);
}

void PackingGenerator::draw_radii() {
  const double n = spec_.target_porosity, solid = (1.0 - n) * region_.volume();
  constexpr double max_count = 2147483647.0; // indices are 32-bit, images included
  std::size_t count = spec_.n_particles;
  if (count == 0) {
    const double estimate = solid / spec_.sizes.mean_volume();
    require(estimate >= 0.5 && estimate < max_count, "number of particles (1 - n) V / E[v]", estimate,
            "in [0.5, 2^31): the region must hold at least one sphere");
    count = static_cast<std::size_t>(std::llround(estimate));
  }
  require(static_cast<double>(count) < max_count, "number of particles", static_cast<double>(count),
          "< 2^31");
  n_ = static_cast<std::uint32_t>(count);
  final_radius_ = spec_.sizes.sample_radii(n_, rng_);
  if (spec_.n_particles > 0) {
    // N and n both given: one common factor brings the solid volume to (1 - n) V.
    double sampled = 0.0;
    for (double r : final_radius_)
      sampled += sphere_volume(r);
    radius_scale_ = std::cbrt(solid / sampled);
    for (double &r : final_radius_)
      r *= radius_scale_;
  }
  solid_volume_ = 0.0;
  for (double r : final_radius_)
    solid_volume_ += sphere_volume(r);
}

double PackingGenerator::porosity_at(double scale) const {
  return 1.0 - scale * scale * scale * solid_volume_ / region_.volume();
}

void PackingGenerator::add_images(std::uint32_t owner) {
  new_images_.clear();
  region_.periodic_images(pos_[owner], reach_, new_images_);
  for (const PeriodicImage &image : new_images_) {
    image_owner_.push_back(owner);
    image_map_.push_back(image);
    pos_.push_back(image.rotation * pos_[owner] + image.translation);
    rad_.push_back(rad_[owner]);
  }
}

void PackingGenerator::place_by_random_addition(double scale) {
  pos_.assign(n_, Vec3::Zero());
  rad_.resize(n_);
  for (std::uint32_t i = 0; i < n_; ++i)
    rad_[i] = scale * final_radius_[i];
  image_owner_.clear();
  image_map_.clear();
  // Largest first: the big spheres still find room while the region is empty.
  std::vector<std::uint32_t> order(n_);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return final_radius_[a] > final_radius_[b]; });
  cells_.clear();
  for (std::size_t placed = 0; placed < order.size(); ++placed) {
    const std::uint32_t i = order[placed];
    const double r = rad_[i];
    bool free = false;
    Vec3 c;
    for (int attempt = 0; attempt < max_addition_attempts && !free; ++attempt) {
      c = region_.random_centre(r, rng_);
      free = true;
      cells_.for_each_near(c, [&](std::uint32_t k, const Vec3 &xk) {
        const double contact = r + rad_[k];
        free = free && (c - xk).squaredNorm() >= contact * contact;
      });
    }
    if (!free) {
      std::ostringstream s;
      s << "random sequential addition found no free position for sphere " << placed + 1 << " of " << n_
        << " (radius " << r << " m, scaled by " << scale << " to a solid fraction of "
        << addition_solid_fraction << ") in " << max_addition_attempts
        << " trials: the region is too small for the size distribution";
      throw InputError(s.str());
    }
    pos_[i] = c;
    cells_.insert(i, c);
    const std::size_t first_image = pos_.size();
    add_images(i);
    for (std::size_t k = first_image; k < pos_.size(); ++k)
      cells_.insert(static_cast<std::uint32_t>(k), pos_[k]);
  }
}

void PackingGenerator::sort_into_cell_order() {
  // Neighbours in space become neighbours in memory, which keeps the sweeps in cache.
  const std::vector<Vec3> centres(pos_.begin(), pos_.begin() + n_);
  CellGrid grid;
  grid.setup(centres, reach_, 8 * std::size_t{n_} + 64);
  const std::vector<std::uint32_t> perm = grid.sort(centres);
  std::vector<double> radius(n_);
  for (std::uint32_t k = 0; k < n_; ++k) {
    pos_[k] = centres[perm[k]];
    radius[k] = final_radius_[perm[k]];
  }
  final_radius_.swap(radius);
}

void PackingGenerator::set_radius_scale(double scale) {
  for (std::uint32_t i = 0; i < n_; ++i)
    rad_[i] = scale * final_radius_[i];
  // New radii, new overlaps: the momentum of the last step no longer points anywhere useful.
  velocity_.assign(n_, Vec3::Zero());
  build_neighbour_list();
}

void PackingGenerator::build_neighbour_list() {
  pos_.resize(n_);
  rad_.resize(n_);
  image_owner_.clear();
  image_map_.clear();
  for (std::uint32_t i = 0; i < n_; ++i)
    add_images(i);
  cells_.clear();
  for (std::size_t k = 0; k < pos_.size(); ++k)
    cells_.insert(static_cast<std::uint32_t>(k), pos_[k]);

  // Each thread lists the pairs of one contiguous block of spheres; concatenated in block
  // order they are the serial list, whatever the number of threads.
  offsets_.assign(n_ + 1, 0);
  thread_neighbours_.resize(spec_.threads);
#pragma omp parallel num_threads(spec_.threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    std::vector<std::uint32_t> &list = thread_neighbours_[t];
    list.clear();
    const std::uint32_t begin = static_cast<std::uint32_t>(std::uint64_t{n_} * t / nt),
                        end = static_cast<std::uint32_t>(std::uint64_t{n_} * (t + 1) / nt);
    for (std::uint32_t i = begin; i < end; ++i) {
      const Vec3 xi = pos_[i];
      const double ri = rad_[i];
      const std::size_t before = list.size();
      cells_.for_each_near(xi, [&](std::uint32_t k, const Vec3 &xk) {
        const double cut = ri + rad_[k] + skin_;
        if (k != i && (xi - xk).squaredNorm() < cut * cut)
          list.push_back(k);
      });
      offsets_[i + 1] = static_cast<std::uint32_t>(list.size() - before);
    }
  }
  std::partial_sum(offsets_.begin(), offsets_.end(), offsets_.begin());
  neighbours_.clear();
  for (const auto &list : thread_neighbours_)
    neighbours_.insert(neighbours_.end(), list.begin(), list.end());
  pos_at_build_.assign(pos_.begin(), pos_.begin() + n_);
}

double PackingGenerator::sweep() {
  request_.resize(n_);
  worst_of_.resize(n_);
  double worst = 0.0;
  const std::int64_t n = n_;
#pragma omp parallel for num_threads(spec_.threads) schedule(static) reduction(max : worst)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3 xi = pos_[i];
    const double ri = rad_[i];
    Vec3 sum = Vec3::Zero();
    int contacts = 0;
    double deepest = 0.0;
    for (std::uint32_t q = offsets_[i]; q < offsets_[i + 1]; ++q) {
      const std::uint32_t k = neighbours_[q];
      const Vec3 v = xi - pos_[k];
      const double contact = ri + rad_[k], dist2 = v.squaredNorm();
      // Coinciding centres have no normal; their other contacts separate them.
      if (dist2 >= contact * contact || dist2 == 0.0)
        continue;
      const double dist = std::sqrt(dist2), overlap = contact - dist;
      worst = std::max(worst, overlap / std::min(ri, rad_[k]));
      if (overlap > spec_.overlap_tolerance * std::min(ri, rad_[k]))
        deepest = std::max(deepest, overlap);
      // Half the overlap for i; k asks for the other half in its own row of the full list.
      sum += (0.5 * overlap / dist) * v;
      ++contacts;
    }
    const double gap = region_.gap(xi, ri);
    if (gap < 0.0)
      worst = std::max(worst, -gap / ri);
    worst_of_[i] = deepest;
    request_[i] = contacts > 0 ? sum / static_cast<double>(contacts) : sum;
  }
  return worst;
}

double PackingGenerator::move() {
  // Momentum is dropped for a sweep when it works against the requests (power < 0): an
  // overshoot is stopped at once.  The power is summed serially, so that the decision does not
  // depend on the number of threads.
  double power = 0.0;
  for (std::uint32_t i = 0; i < n_; ++i)
    power += request_[i].dot(velocity_[i]);
  const double beta = power < 0.0 ? 0.0 : momentum;
  double moved2 = 0.0;
  const std::int64_t n = n_;
#pragma omp parallel for num_threads(spec_.threads) schedule(static) reduction(max : moved2)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3 x = region_.project_inside(pos_[i] + beta * velocity_[i] + request_[i], rad_[i]);
    velocity_[i] = x - pos_[i];
    pos_[i] = x;
    moved2 = std::max(moved2, (x - pos_at_build_[i]).squaredNorm());
  }
  for (std::size_t g = 0; g < image_owner_.size(); ++g)
    pos_[n_ + g] = image_map_[g].rotation * pos_[image_owner_[g]] + image_map_[g].translation;
  return moved2;
}

void PackingGenerator::kick_overlapping() {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::uint32_t i = 0; i < n_; ++i) {
    if (worst_of_[i] == 0.0)
      continue;
    Vec3 direction;
    do
      direction = Vec3(unit(rng_), unit(rng_), unit(rng_));
    while (direction.squaredNorm() > 1.0 || direction.squaredNorm() < 1e-6);
    pos_[i] = region_.project_inside(pos_[i] + worst_of_[i] * direction.normalized(), rad_[i]);
  }
  velocity_.assign(n_, Vec3::Zero());
  build_neighbour_list(); // the images follow their owners
}

bool PackingGenerator::relax() {
  double reference = std::numeric_limits<double>::infinity();
  int since = 0; // sweeps since the largest overlap last halved
  while (iterations_ < spec_.max_iterations) {
    ++iterations_;
    last_overlap_ = sweep();
    if (last_overlap_ <= spec_.overlap_tolerance)
      return true; // the state just measured is the result: it is left unchanged
    if (last_overlap_ <= 0.5 * reference) {
      reference = last_overlap_;
      since = 0;
    } else if (++since >= stall_sweeps) {
      kick_overlapping(); // in place of this sweep's move
      reference = last_overlap_;
      since = 0;
      continue;
    }
    // A pair outside the list can only touch once a sphere has moved by half the skin.
    if (move() > 0.25 * skin_ * skin_)
      build_neighbour_list();
  }
  return false;
}

double PackingGenerator::largest_scale_within_tolerance(double scale) const {
  // Shrinking all radii by f leaves the relative overlap of a pair within tolerance if
  // f (r_i + r_j - tol min(r_i, r_j)) <= |x_i - x_j|; a smaller sphere at the same centre only
  // gains clearance to the boundary, and pairs off the list are apart for any f <= 1.
  const double tol = spec_.overlap_tolerance;
  double f = 1.0;
  for (std::uint32_t i = 0; i < n_; ++i)
    for (std::uint32_t q = offsets_[i]; q < offsets_[i + 1]; ++q) {
      const std::uint32_t k = neighbours_[q];
      const double reach = rad_[i] + rad_[k] - tol * std::min(rad_[i], rad_[k]);
      f = std::min(f, (pos_[i] - pos_[k]).norm() / reach);
    }
  return f * scale;
}

void PackingGenerator::throw_too_dense(double densest_scale, double failed_scale) const {
  std::ostringstream s;
  s.precision(4);
  s << "target porosity = " << spec_.target_porosity << " is too low (too dense) for this region and size "
    << "distribution: the densest state reached within the overlap tolerance has porosity "
    << porosity_at(densest_scale) << " (at porosity " << porosity_at(failed_scale)
    << " the largest overlap stayed at " << last_overlap_ << " > tolerance " << spec_.overlap_tolerance
    << " after all " << spec_.max_iterations
    << " relaxation sweeps allowed were spent); choose a higher target porosity";
  throw InputError(s.str());
}

Packing PackingGenerator::run() {
  const double solid_fraction = solid_volume_ / region_.volume();
  double scale = std::min(1.0, std::cbrt(addition_solid_fraction / solid_fraction));
  place_by_random_addition(scale);
  sort_into_cell_order();
  // At least one relaxation at the final radii, so that the reported overlap is measured.
  do {
    const double next = std::min(1.0, (1.0 + growth) * scale);
    set_radius_scale(next);
    if (!relax())
      throw_too_dense(std::max(scale, largest_scale_within_tolerance(next)), next);
    scale = next;
  } while (scale < 1.0);

  Packing p;
  p.centres.assign(pos_.begin(), pos_.begin() + n_);
  p.radii.assign(rad_.begin(), rad_.begin() + n_);
  double solid = 0.0;
  for (double r : p.radii)
    solid += sphere_volume(r);
  p.porosity = 1.0 - solid / region_.volume();
  p.max_overlap = last_overlap_;
  p.iterations = iterations_;
  p.radius_scale = radius_scale_;
  return p;
}

} // namespace dem
