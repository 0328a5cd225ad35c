// The Verlet/cell list against brute force, on polydisperse samples, across many rebuilds.
#include "scenes.h"

#include <gtest/gtest.h>

using namespace dem;

namespace {
std::vector<std::pair<std::int64_t, std::int64_t>> brute_force_contacts(const ParticleStore &p) {
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double rs = p.r[i] + p.r[j];
      if ((p.x[i] - p.x[j]).squaredNorm() < rs * rs)
        out.emplace_back(std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j]));
    }
  std::sort(out.begin(), out.end());
  return out;
}
} // namespace

// Radii uniform in [0.8, 3] mm (size ratio 3.75) start on a loose lattice with fast random
// motion in a closed box and are thrown to the floor by a strong gravity (2e3 m/s^2, so that the
// pile forms within the test's 40,000 steps): a dilute, a collapsing and a dense phase.  The
// contact set of the list equals the brute-force set at every check, through dozens of
// rebuilds (and re-orderings of the particles).
TEST(NeighbourList, SameContactsAsBruteForcePolydisperse) {
  for (unsigned seed : {1u, 2u, 3u}) {
    DemSettings s;
    s.skin = 0.4e-3;
    s.gravity = Vec3(0, 0, -2e3);
    DemSystem sys(scenes::one_material(scenes::steel(), 0.2, 0.5), s);
    const double rmax = 3e-3, spacing = 6.2e-3;
    scenes::add_lattice(sys, 9, rmax, spacing, Vec3::Zero(), 3.0, seed, 0.8e-3);
    scenes::add_box_walls(sys, Vec3::Zero(), Vec3::Constant(9 * spacing), 0);
    sys.initialize();
    std::size_t checked_contacts = 0;
    for (int check = 0; check < 40; ++check) {
      sys.run(1000);
      const auto expected = brute_force_contacts(sys.particles());
      ASSERT_EQ(sys.contact_pairs(), expected) << "seed " << seed << ", step " << sys.steps_done();
      checked_contacts += expected.size();
    }
    EXPECT_GT(sys.neighbour_rebuilds(), 30u) << "seed " << seed;
    EXPECT_GT(checked_contacts, 2000u) << "seed " << seed; // the comparison was not vacuous
  }
}
