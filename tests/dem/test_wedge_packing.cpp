// The wedge packing generator (WedgeRegion): the target porosity over the wedge's volume
// theta/2 R^2 H, and no overlap above the tolerance across the periodic boundaries, checked by
// brute force against every rotated copy of every sphere, independent of the generator's own
// image search.
#include "dem/packing/packing_generator.h"
#include "dem/packing/wedge_region.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace dem;

namespace {

class WedgePacking : public ::testing::TestWithParam<int> {};

// Radii 0.8-1 mm in the wedge of angle 360/n degrees, R = 12 mm, H = 10 mm, porosity 0.45 (a
// few hundred spheres; looser than the 0.42 a box of this size reaches, so that it converges in
// every wedge).
TEST_P(WedgePacking, MeetsPorosityWithoutOverlapAcrossThePeriod) {
  const int n = GetParam();
  const double R = 12e-3, H = 10e-3;
  auto region = std::make_shared<WedgeRegion>(R, 0.0, H, n);
  const PeriodicWedge &w = region->wedge();
  PackingSpec spec;
  spec.region = region;
  spec.sizes = SizeDistribution::uniform(1.6e-3, 2.0e-3);
  spec.target_porosity = 0.45;
  spec.seed = 5;
  const Packing p = PackingGenerator(spec).run();
  const std::size_t N = p.radii.size();

  double solid = 0.0;
  for (double r : p.radii)
    solid += 4.0 / 3.0 * M_PI * r * r * r;
  const double porosity = 1.0 - solid / (0.5 * w.angle() * R * R * H);
  EXPECT_NEAR(p.porosity, porosity, 1e-14);
  EXPECT_NEAR(porosity, 0.45, 0.002);

  // Copy k = 0 is the sphere itself (pairs i < j); k >= 1 are its rotated images, including a
  // sphere's own (j = i), which near the axis lie within a diameter.
  double worst = 0.0;
  std::size_t across = 0; // touching pairs whose contact crosses a periodic boundary
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i; j < N; ++j)
      for (int k = i == j ? 1 : 0; k < n; ++k) {
        const double overlap = p.radii[i] + p.radii[j] - (p.centres[i] - w.rotation(k) * p.centres[j]).norm();
        worst = std::max(worst, overlap / std::min(p.radii[i], p.radii[j]));
        // "Touching": within 1% of the smaller radius, the scale of the relaxation's gaps.
        across += k > 0 && overlap > -0.01 * std::min(p.radii[i], p.radii[j]);
      }
  EXPECT_LE(worst, spec.overlap_tolerance);
  // The generator's figure also covers the walls: no pair across the period escaped its check.
  EXPECT_GE(p.max_overlap, worst - 1e-12);
  EXPECT_GT(worst, 0.5 * spec.overlap_tolerance); // it is dense: the spheres do touch
  // A generator that left the periodic planes as walls would pack no contact across them; a
  // packing continuous across them has about as many per unit area as inside: tens here.
  EXPECT_GT(across, 20u);
  std::printf("n = %d: %zu spheres, porosity %.5f, worst overlap %.2e r, %zu contacts across the period\n", n, N,
              porosity, worst, across);

  // Inside the wedge and the walls (centres on the first boundary plane belong to the wedge).
  for (std::size_t i = 0; i < N; ++i) {
    const Vec3 &c = p.centres[i];
    EXPECT_EQ(w.turn_into(c), 0) << "sphere " << i << " outside the wedge";
    EXPECT_LE(std::hypot(c.x(), c.y()) + p.radii[i], R * (1.0 + 1e-14));
    EXPECT_GE(c.z() - p.radii[i], -1e-15);
    EXPECT_LE(c.z() + p.radii[i], H + 1e-15);
  }
}

INSTANTIATE_TEST_SUITE_P(Wedge, WedgePacking, ::testing::Values(4, 8));

// The default example's mould (a 90 degree wedge of R = 50.5 mm, 221.8 mm high, 5 mm spheres)
// at porosity 0.45 is generated for every one of ten seeds.  Without the kick of a jammed
// relaxation two of them (seeds 5 and 8) failed: a ring of spheres crowded into the corner of
// the lateral wall and the top held an overlap of 0.12 r (0.23 r) for all 10,000 sweeps.  With
// it they take 780 and 1,062 sweeps, the others 285-1,358 (a converging relaxation is never
// kicked); the worst seed reaches 0.44 in this mould (bench/packing_density).
TEST(WedgePackingGenerator, TheDefaultExamplesMouldForEverySeed) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    PackingSpec spec;
    spec.region = std::make_shared<WedgeRegion>(50.5e-3, 0.0, 0.2 * (1 - 0.39) / (1 - 0.45), 4);
    spec.sizes = SizeDistribution::by_number({5e-3}, {1.0});
    spec.target_porosity = 0.45;
    spec.seed = seed;
    spec.threads = 2;
    Packing p;
    ASSERT_NO_THROW(p = PackingGenerator(spec).run()) << "seed " << seed;
    EXPECT_LE(p.max_overlap, spec.overlap_tolerance) << "seed " << seed;
    EXPECT_NEAR(p.porosity, 0.45, 1e-4) << "seed " << seed; // N rounded: half a sphere of 3,734
  }
}

} // namespace
