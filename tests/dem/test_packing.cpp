// Sample generation: size distributions, packing regions, the random packing generator and the
// FCC lattice, checked against exact counts, analytic values and brute-force overlap checks.
#include "common/error.h"
#include "dem/packing/fcc_lattice.h"
#include "dem/packing/packing_generator.h"
#include "dem/packing/packing_region.h"
#include "dem/packing/size_distribution.h"

#include "expect_error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

using namespace dem;

namespace {

double sphere_volume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

/// Largest overlap over all pairs, relative to the smaller radius, by brute force (O(N^2)):
/// independent of the generator's cell grid and neighbour list.
double brute_force_max_overlap(const Packing &p) {
  double worst = 0.0;
  for (std::size_t i = 0; i < p.radii.size(); ++i)
    for (std::size_t j = i + 1; j < p.radii.size(); ++j) {
      const double overlap = p.radii[i] + p.radii[j] - (p.centres[i] - p.centres[j]).norm();
      worst = std::max(worst, overlap / std::min(p.radii[i], p.radii[j]));
    }
  return worst;
}

PackingSpec spec_for(std::shared_ptr<const PackingRegion> region, SizeDistribution sizes, double porosity) {
  PackingSpec s;
  s.region = std::move(region);
  s.sizes = std::move(sizes);
  s.target_porosity = porosity;
  s.seed = 42;
  return s;
}

/// 13 mm cube of 1 mm spheres at porosity 0.42: N = 0.58 * 13^3 / (pi/6) = 2434.  The box is
/// only 13 diameters wide, so its looser wall layers leave 0.42 about as dense as it gets
/// quickly; 20,000 spheres reach 0.40.
PackingSpec box_spec() {
  return spec_for(std::make_shared<BoxRegion>(Vec3::Zero(), Vec3::Constant(13e-3)),
                  SizeDistribution::by_number({1e-3}, {1.0}), 0.42);
}
} // namespace

// ---------------------------------------------------------------------------------------------
// Size distributions

TEST(SizeDistribution, MassFractionsBecomeNumberFractions) {
  // Equal mass in 1 mm and 2 mm spheres: eight times as many of the small ones.
  const SizeDistribution s = SizeDistribution::by_mass({1e-3, 2e-3}, {0.5, 0.5});
  ASSERT_EQ(s.number_fractions().size(), 2u);
  EXPECT_NEAR(s.number_fractions()[0], 8.0 / 9.0, 1e-15);
  EXPECT_NEAR(s.number_fractions()[1], 1.0 / 9.0, 1e-15);
  EXPECT_NEAR(s.mean_volume(), M_PI / 6.0 * (8.0 / 9.0 * 1e-9 + 1.0 / 9.0 * 8e-9), 1e-24);
}

TEST(SizeDistribution, SampledMassFractionsMatchTheSieveCurve) {
  const std::vector<double> d = {1e-3, 2e-3, 4e-3}, w = {0.2, 0.3, 0.5};
  const SizeDistribution s = SizeDistribution::by_mass(d, w);
  const std::vector<double> &p = s.number_fractions();
  const int m = 200000;
  std::mt19937_64 rng(7);
  std::vector<double> mass(3, 0.0);
  double total = 0.0;
  for (int k = 0; k < m; ++k) {
    const double dk = 2.0 * s.sample_radius(rng);
    const auto c = std::find(d.begin(), d.end(), dk) - d.begin();
    ASSERT_LT(c, 3) << "sampled diameter " << dk << " is not a class";
    mass[c] += dk * dk * dk;
    total += dk * dk * dk;
  }
  // Tolerance: the realised fraction w^_k = sum X / sum Y with X = d^3 [class k], Y = d^3 over
  // m independent draws has, by the delta method, variance Var(X - w_k Y) / (m E[Y]^2), where
  // E[(X - w_k Y)^2] = sum_j p_j d_j^6 (delta_jk - w_k)^2.  Five standard deviations: a false
  // failure has probability 6e-7 per class (and the seed is fixed).
  double ey = 0.0;
  for (int j = 0; j < 3; ++j)
    ey += p[j] * std::pow(d[j], 3);
  for (int k = 0; k < 3; ++k) {
    double var = 0.0;
    for (int j = 0; j < 3; ++j)
      var += p[j] * std::pow(d[j], 6) * std::pow((j == k ? 1.0 : 0.0) - w[k], 2);
    const double sigma = std::sqrt(var / m) / ey;
    EXPECT_NEAR(mass[k] / total, w[k], 5.0 * sigma) << "class " << k << ", sigma " << sigma;
    EXPECT_LT(sigma, 0.01); // the test can tell a wrong conversion from noise
  }
}

TEST(SizeDistribution, StratifiedSamplesHitTheClassCounts) {
  const SizeDistribution s = SizeDistribution::by_number({1e-3, 1.5e-3, 2e-3}, {0.5, 0.3, 0.2});
  std::mt19937_64 rng(3);
  const std::size_t n = 1001;
  const std::vector<double> r = s.sample_radii(n, rng);
  ASSERT_EQ(r.size(), n);
  for (std::size_t k = 0; k < 3; ++k) {
    const double radius = 0.5 * s.diameters()[k];
    const auto count = std::count(r.begin(), r.end(), radius);
    EXPECT_LT(std::abs(count - static_cast<double>(n) * s.number_fractions()[k]), 1.0) << "class " << k;
  }
}

TEST(SizeDistribution, UniformRange) {
  const SizeDistribution s = SizeDistribution::uniform(1e-3, 3e-3);
  // E[d^3] over U(1, 3) mm: (3^4 - 1^4) / (4 * 2) = 10 mm^3.
  EXPECT_NEAR(s.mean_volume(), M_PI / 6.0 * 10e-9, 1e-22);
  EXPECT_EQ(s.min_diameter(), 1e-3);
  EXPECT_EQ(s.max_diameter(), 3e-3);
  EXPECT_EQ(s.diameter_quantile(0.25), 1.5e-3);
  std::mt19937_64 rng(1);
  for (double r : s.sample_radii(1000, rng)) {
    EXPECT_GE(r, 0.5e-3);
    EXPECT_LE(r, 1.5e-3);
  }
}

TEST(SizeDistribution, ClassesWithoutParticlesAreNeverDrawn) {
  const SizeDistribution s = SizeDistribution::by_number({0.5e-3, 1e-3, 2e-3, 3e-3}, {0.0, 0.6, 0.4, 0.0});
  EXPECT_EQ(s.min_diameter(), 1e-3);
  EXPECT_EQ(s.max_diameter(), 2e-3);
  EXPECT_EQ(s.diameter_quantile(0.0), 1e-3);
  EXPECT_EQ(s.diameter_quantile(1.0), 2e-3);
}

TEST(SizeDistribution, InvalidInput) {
  expect_input_error(
      [] {
        SizeDistribution::by_number({1e-3, -2e-3}, {0.5, 0.5});
      },
      {"diameter[1] (m)", "-0.002", "> 0"});
  expect_input_error(
      [] {
        SizeDistribution::by_mass({1e-3, 2e-3}, {0.5, 0.4});
      },
      {"sum of the mass fractions", "0.9", "1 within 1e-9"});
  expect_input_error(
      [] {
        SizeDistribution::by_number({1e-3, 2e-3}, {1.1, -0.1});
      },
      {"number fraction[1]", "-0.1", ">= 0"});
  expect_input_error(
      [] {
        SizeDistribution::by_number({1e-3, 2e-3}, {1.0});
      },
      {"number of number fractions", "1", "equal to the number of diameters (2)"});
  expect_input_error([] { SizeDistribution::uniform(2e-3, 1e-3); }, {"maximum diameter (m)", "0.001"});
  expect_input_error([] { SizeDistribution().mean_volume(); }, {"size distribution is empty"});
}

// ---------------------------------------------------------------------------------------------
// Regions

TEST(PackingRegion, RandomCentresAndProjectionStayInside) {
  const BoxRegion box(Vec3(-1, 0, 2), Vec3(3, 1, 4));
  const CylinderRegion cylinder(2.0, -1.0, 3.0);
  EXPECT_DOUBLE_EQ(box.volume(), 8.0);
  EXPECT_DOUBLE_EQ(cylinder.volume(), M_PI * 4.0 * 3.0);
  EXPECT_DOUBLE_EQ(box.inscribed_radius(), 0.5);
  EXPECT_DOUBLE_EQ(cylinder.inscribed_radius(), 1.5);
  std::mt19937_64 rng(5);
  for (const PackingRegion *region :
       {static_cast<const PackingRegion *>(&box), static_cast<const PackingRegion *>(&cylinder)}) {
    for (int k = 0; k < 1000; ++k) {
      const Vec3 c = region->random_centre(0.3, rng);
      EXPECT_GE(region->gap(c, 0.3), 0.0);
      // A centre far outside comes back to touch the boundary from inside.
      const Vec3 far = c + 10.0 * Vec3(std::cos(k), std::sin(k), 0.5);
      EXPECT_NEAR(region->gap(region->project_inside(far, 0.3), 0.3), 0.0, 1e-12);
      EXPECT_EQ(region->project_inside(c, 0.3), c);
    }
  }
  EXPECT_NEAR(cylinder.gap(Vec3(1.0, 0.0, 0.0), 0.25), 0.75, 1e-15);
  EXPECT_NEAR(box.gap(Vec3(3.5, 0.5, 3.0), 0.25), -0.75, 1e-15);
  expect_input_error([&] { box.random_centre(0.6, rng); }, {"sphere radius (m)", "0.6"});
  expect_input_error([] { CylinderRegion(1.0, 0.0, -2.0); }, {"cylinder height (m)", "-2"});
  expect_input_error([] { BoxRegion(Vec3::Zero(), Vec3(1, 0, 1)); }, {"box extent along y (m)", "0"});
}

// ---------------------------------------------------------------------------------------------
// Random packings

TEST(PackingGenerator, BoxMeetsPorosityWithoutOverlap) {
  const PackingSpec spec = box_spec();
  const Packing p = PackingGenerator(spec).run();
  const double volume = std::pow(13e-3, 3);
  EXPECT_EQ(p.radii.size(), static_cast<std::size_t>(std::llround(0.58 * volume / spec.sizes.mean_volume())));
  EXPECT_EQ(p.radii.size(), 2434u);
  EXPECT_NEAR(p.porosity, 0.42, 0.002);
  double solid = 0.0;
  for (double r : p.radii) {
    EXPECT_EQ(r, 0.5e-3); // the sizes are exactly as given
    solid += sphere_volume(r);
  }
  EXPECT_NEAR(p.porosity, 1.0 - solid / volume, 1e-14);
  EXPECT_EQ(p.radius_scale, 1.0);
  const double worst = brute_force_max_overlap(p);
  EXPECT_LE(worst, spec.overlap_tolerance);
  EXPECT_LE(p.max_overlap, spec.overlap_tolerance);
  EXPECT_NEAR(p.max_overlap, worst, 1e-12);       // no pair escaped the generator's own check
  EXPECT_GT(worst, 0.5 * spec.overlap_tolerance); // it is dense: the spheres do touch
  for (std::size_t i = 0; i < p.radii.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(p.centres[i][d] - p.radii[i], -1e-15);
      EXPECT_LE(p.centres[i][d] + p.radii[i], 13e-3 + 1e-15);
    }
  EXPECT_GT(p.iterations, 0);
  EXPECT_LT(p.iterations, spec.max_iterations);
}

TEST(PackingGenerator, CylinderWithUniformSizesMeetsPorosity) {
  const double radius = 8e-3, z0 = -2e-3, height = 16e-3;
  PackingSpec spec = spec_for(std::make_shared<CylinderRegion>(radius, z0, height),
                              SizeDistribution::uniform(0.8e-3, 1.2e-3), 0.42);
  const Packing p = PackingGenerator(spec).run();
  const double volume = M_PI * radius * radius * height;
  EXPECT_EQ(p.radii.size(), static_cast<std::size_t>(std::llround(0.58 * volume / spec.sizes.mean_volume())));
  EXPECT_NEAR(p.porosity, 0.42, 0.002);
  EXPECT_LE(brute_force_max_overlap(p), spec.overlap_tolerance);
  EXPECT_LE(p.max_overlap, spec.overlap_tolerance);
  const auto [r_min, r_max] = std::minmax_element(p.radii.begin(), p.radii.end());
  EXPECT_GE(*r_min, 0.4e-3);
  EXPECT_LE(*r_max, 0.6e-3);
  EXPECT_GT(*r_max - *r_min, 0.19e-3); // the whole range is sampled
  for (std::size_t i = 0; i < p.radii.size(); ++i) {
    const Vec3 &c = p.centres[i];
    EXPECT_LE(std::hypot(c.x(), c.y()) + p.radii[i], radius * (1.0 + 1e-14));
    EXPECT_GE(c.z() - p.radii[i], z0 - 1e-15);
    EXPECT_LE(c.z() + p.radii[i], z0 + height + 1e-15);
  }
}

TEST(PackingGenerator, GivenCountScalesTheRadii) {
  PackingSpec spec = box_spec();
  spec.n_particles = 1500;
  spec.target_porosity = 0.5;
  const Packing p = PackingGenerator(spec).run();
  ASSERT_EQ(p.radii.size(), 1500u);
  // (4/3) pi (s 0.5 mm)^3 * 1500 = 0.5 * (13 mm)^3.
  const double expected = std::cbrt(0.5 * std::pow(13e-3, 3) / (1500 * sphere_volume(0.5e-3)));
  EXPECT_NEAR(p.radius_scale, expected, 1e-14);
  EXPECT_NEAR(p.radii[0], 0.5e-3 * expected, 1e-17);
  EXPECT_NEAR(p.porosity, 0.5, 1e-12);
  EXPECT_LE(brute_force_max_overlap(p), spec.overlap_tolerance);
}

TEST(PackingGenerator, SameSeedSamePackingOtherSeedOther) {
  PackingSpec spec = box_spec();
  spec.target_porosity = 0.5; // looser: three quick runs
  const Packing a = PackingGenerator(spec).run();
  spec.threads = 2; // the threads share the work, not the result
  const Packing b = PackingGenerator(spec).run();
  EXPECT_EQ(a.centres, b.centres);
  EXPECT_EQ(a.radii, b.radii);
  EXPECT_EQ(a.iterations, b.iterations);
  spec.seed = 43;
  const Packing c = PackingGenerator(spec).run();
  ASSERT_EQ(c.centres.size(), a.centres.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.centres.size(); ++i)
    differ += (a.centres[i] - c.centres[i]).norm() > 1e-4;
  EXPECT_GT(differ, a.centres.size() / 2);
}

TEST(PackingGenerator, TooDenseTargetIsAnError) {
  PackingSpec spec = spec_for(std::make_shared<BoxRegion>(Vec3::Zero(), Vec3::Constant(8e-3)),
                              SizeDistribution::by_number({1e-3}, {1.0}), 0.30);
  spec.max_iterations = 300;
  expect_input_error(
      [&] { PackingGenerator(spec).run(); },
      {"target porosity = 0.3", "too low (too dense)", "densest state reached", "after all 300 relaxation sweeps"});
}

TEST(PackingGenerator, InvalidInput) {
  PackingSpec spec = box_spec();
  spec.target_porosity = 0.2;
  expect_input_error([&] { PackingGenerator{spec}; }, {"target porosity", "0.2", "(0.26, 1)"});
  spec = box_spec();
  spec.overlap_tolerance = 0.0;
  expect_input_error([&] { PackingGenerator{spec}; }, {"overlap tolerance", "(0, 0.1]"});
  spec = box_spec();
  spec.region = nullptr;
  expect_input_error([&] { PackingGenerator{spec}; }, {"packing region is not set"});
  spec = box_spec();
  spec.sizes = SizeDistribution();
  expect_input_error([&] { PackingGenerator{spec}; }, {"size distribution is empty"});
  spec = box_spec();
  spec.sizes = SizeDistribution::by_number({1e-3, 14e-3}, {0.999, 0.001});
  expect_input_error([&] { PackingGenerator{spec}; },
                     {"largest sphere radius (m)", "0.007", "inscribed radius"});
}

namespace {
/// A box periodic along x, only for this test: it drives the generator's periodic-image path
/// (the one the wedge will use) with translations instead of rotations.
class PeriodicXBox final : public PackingRegion {
public:
  PeriodicXBox(const Vec3 &lo, const Vec3 &hi) : lo_(lo), hi_(hi), period_(hi.x() - lo.x()) {}
  double volume() const override { return (hi_ - lo_).prod(); }
  double inscribed_radius() const override { return 0.5 * std::min(hi_.y() - lo_.y(), hi_.z() - lo_.z()); }
  Vec3 lower_corner() const override { return lo_; }
  Vec3 upper_corner() const override { return hi_; }
  Vec3 random_centre(double r, std::mt19937_64 &rng) const override {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    return {lo_.x() + u(rng) * period_, lo_.y() + r + u(rng) * (hi_.y() - lo_.y() - 2 * r),
            lo_.z() + r + u(rng) * (hi_.z() - lo_.z() - 2 * r)};
  }
  Vec3 project_inside(const Vec3 &c, double r) const override {
    Vec3 p = c;
    p.x() = lo_.x() + (p.x() - lo_.x()) - period_ * std::floor((p.x() - lo_.x()) / period_);
    for (int d = 1; d < 3; ++d)
      p[d] = std::clamp(p[d], lo_[d] + r, hi_[d] - r);
    return p;
  }
  double gap(const Vec3 &c, double r) const override {
    return std::min({c.y() - lo_.y(), hi_.y() - c.y(), c.z() - lo_.z(), hi_.z() - c.z()}) - r;
  }
  void periodic_images(const Vec3 &c, double reach, std::vector<PeriodicImage> &images) const override {
    PeriodicImage image;
    if (c.x() - lo_.x() < reach) { // the image one period up lies within reach of hi
      image.translation = Vec3(period_, 0, 0);
      images.push_back(image);
    }
    if (hi_.x() - c.x() < reach) {
      image.translation = Vec3(-period_, 0, 0);
      images.push_back(image);
    }
  }

private:
  Vec3 lo_, hi_;
  double period_;
};
} // namespace

TEST(PackingGenerator, PeriodicImagesKeepSpheresApartAcrossThePeriod) {
  const double length = 12e-3;
  PackingSpec spec = spec_for(std::make_shared<PeriodicXBox>(Vec3::Zero(), Vec3(length, 10e-3, 10e-3)),
                              SizeDistribution::by_number({1e-3}, {1.0}), 0.45);
  const Packing p = PackingGenerator(spec).run();
  EXPECT_NEAR(p.porosity, 0.45, 0.002);
  double worst = 0.0;
  std::size_t across = 0; // touching pairs whose contact crosses the periodic boundary
  for (std::size_t i = 0; i < p.radii.size(); ++i) {
    EXPECT_GE(p.centres[i].x(), 0.0);
    EXPECT_LT(p.centres[i].x(), length);
    for (std::size_t j = i + 1; j < p.radii.size(); ++j) {
      Vec3 v = p.centres[i] - p.centres[j];
      const bool wrapped = std::abs(v.x()) > 0.5 * length;
      v.x() -= length * std::round(v.x() / length); // minimum image
      const double overlap = p.radii[i] + p.radii[j] - v.norm();
      worst = std::max(worst, overlap / std::min(p.radii[i], p.radii[j]));
      across += wrapped && overlap > -1e-5;
    }
  }
  EXPECT_LE(worst, spec.overlap_tolerance);
  EXPECT_NEAR(p.max_overlap, worst, 1e-12);
  EXPECT_GT(across, 20u); // the spheres pack across the period instead of leaving a gap there
}

// ---------------------------------------------------------------------------------------------
// FCC lattice

namespace {
std::vector<double> distances_from(const std::vector<Vec3> &c, std::size_t i) {
  std::vector<double> d;
  for (std::size_t j = 0; j < c.size(); ++j)
    if (j != i)
      d.push_back((c[j] - c[i]).norm());
  std::sort(d.begin(), d.end());
  return d;
}
} // namespace

TEST(FccLattice, NeighboursCoordinationAndSolidFraction) {
  const double r = 1e-3;
  const FccLattice fcc(r);
  const double a = fcc.cube_edge();
  EXPECT_DOUBLE_EQ(a, 2.0 * std::sqrt(2.0) * r);
  const Vec3 lo = Vec3::Zero(), hi = Vec3::Constant(2 * r + 4 * a);
  const std::vector<Vec3> c = fcc.fill_box(lo, hi);
  // Sites r + m a/2 (m = 0..8) along each axis with m_x + m_y + m_z even: (9^3 + 1) / 2.
  ASSERT_EQ(c.size(), 365u);
  std::size_t interior = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_TRUE(((c[i].array() - r).array() >= lo.array() - 1e-15).all());
    EXPECT_TRUE(((c[i].array() + r).array() <= hi.array() + 1e-15).all());
    const std::vector<double> d = distances_from(c, i);
    EXPECT_NEAR(d.front(), 2 * r, 1e-15) << "sphere " << i;
    // Interior: all twelve neighbours, at offsets with components <= a/2, lie in the box.
    if (((c[i].array() - lo.array()) > r + 0.5 * a + 1e-9).all() &&
        ((hi.array() - c[i].array()) > r + 0.5 * a + 1e-9).all()) {
      ++interior;
      const auto touching =
          std::count_if(d.begin(), d.end(), [&](double x) { return x < 2 * r * (1 + 1e-9); });
      EXPECT_EQ(touching, 12) << "sphere " << i;
      EXPECT_NEAR(d[12], a, 1e-15); // the next shell: the cube edge
    }
  }
  EXPECT_EQ(interior, 63u); // m = 2..6 on every axis, m_x + m_y + m_z even: (5^3 + 1) / 2
  // A block of 3^3 cubes, offset by a/4 so that no site lies on its faces: 4 * 27 spheres.
  const Vec3 from = lo + Vec3::Constant(r + 0.25 * a), to = from + Vec3::Constant(3 * a);
  const auto inside = std::count_if(c.begin(), c.end(), [&](const Vec3 &x) {
    return (x.array() >= from.array()).all() && (x.array() < to.array()).all();
  });
  EXPECT_EQ(inside, 108);
  EXPECT_NEAR(inside * sphere_volume(r) / std::pow(3 * a, 3), M_PI / (3 * std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(M_PI / (3 * std::sqrt(2.0)), 0.7405, 5e-5);
}

TEST(FccLattice, FortyFiveDegreesPutsFaceDiagonalsAlongXAndY) {
  const double r = 1e-3;
  const FccLattice fcc(r, M_PI / 4);
  const Vec3 lo = Vec3::Zero(), hi = Vec3::Constant(20e-3);
  const std::vector<Vec3> c = fcc.fill_box(lo, hi, Vec3::Constant(10e-3));
  auto has_site = [&](const Vec3 &x) {
    return std::any_of(c.begin(), c.end(), [&](const Vec3 &y) { return (x - y).norm() < 1e-12; });
  };
  const Vec3 centre = Vec3::Constant(10e-3);
  ASSERT_TRUE(has_site(centre));
  for (const Vec3 &axis : {Vec3(Vec3::UnitX()), Vec3(Vec3::UnitY())}) {
    EXPECT_TRUE(has_site(centre + 2 * r * axis)); // touching neighbours along x and y
    EXPECT_TRUE(has_site(centre - 2 * r * axis));
    EXPECT_FALSE(has_site(centre + fcc.cube_edge() * axis));
  }
  EXPECT_TRUE(has_site(centre + fcc.cube_edge() * Vec3::UnitZ())); // the cube axis stays vertical
  EXPECT_FALSE(has_site(centre + 2 * r * Vec3::UnitZ()));
  for (const Vec3 &x : c) {
    EXPECT_TRUE(((x.array() - r) >= lo.array() - 1e-9 * r).all());
    EXPECT_TRUE(((x.array() + r) <= hi.array() + 1e-9 * r).all());
  }
  const std::vector<double> d = distances_from(c, std::find_if(c.begin(), c.end(), [&](const Vec3 &y) {
                                                    return (y - centre).norm() < 1e-12;
                                                  }) - c.begin());
  EXPECT_NEAR(d.front(), 2 * r, 1e-15);
  EXPECT_NEAR(d[11], 2 * r, 1e-15);
  EXPECT_GT(d[12], 2.5 * r);
}

TEST(FccLattice, SpacingFactor) {
  const FccLattice loose(1e-3, 0.0, 1.01);
  EXPECT_DOUBLE_EQ(loose.neighbour_distance(), 2.02e-3);
  const std::vector<Vec3> c = loose.fill_box(Vec3::Zero(), Vec3::Constant(10e-3));
  EXPECT_NEAR(distances_from(c, 0).front(), 2.02e-3, 1e-15);
  expect_input_error([] { FccLattice(1e-3, 0.0, 1.5); }, {"FCC spacing factor", "1.5", "[0.9, 1.1]"});
  expect_input_error([] { FccLattice(-1e-3); }, {"FCC sphere radius (m)", "-0.001"});
}
