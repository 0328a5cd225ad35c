// Reproducibility: the same input gives bit-identical trajectories, single- and multi-threaded.
#include "scenes.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace dem;

namespace {
struct Snapshot {
  std::vector<std::int64_t> id;
  std::vector<Vec3> x, v, w;
};

// Gravity, friction, damping, Cundall damping, a moving platen, polydisperse random radii:
// every code path that could make a run depend on anything but its input.
Snapshot run(int threads, unsigned seed) {
  DemSettings s;
  s.gravity = Vec3(0, 0, -9.81);
  s.local_damping = 0.1;
  s.threads = threads;
  DemSystem sys(scenes::one_material(scenes::steel(), 0.3, 0.5), s);
  const double spacing = 5.3e-3, L = 10 * spacing;
  scenes::add_lattice(sys, 10, 2.5e-3, spacing, Vec3::Zero(), 0.5, seed, 1.5e-3);
  scenes::add_open_box(sys, Vec3::Zero(), Vec3::Constant(L), 0);
  sys.add_wall(PlaneWall::moving(Vec3(0, 0, L), -Vec3::UnitZ(), 0, Vec3(0, 0, -0.2)));
  sys.run(5000);
  // Sort by id: the memory order is an implementation detail.
  const ParticleStore &p = sys.particles();
  Snapshot out;
  for (std::int64_t id = 0; id < static_cast<std::int64_t>(p.size()); ++id) {
    const auto i = p.index_of(id);
    out.id.push_back(id);
    out.x.push_back(p.x[i]);
    out.v.push_back(p.v[i]);
    out.w.push_back(p.w[i]);
  }
  return out;
}

bool bit_identical(const std::vector<Vec3> &a, const std::vector<Vec3> &b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}
} // namespace

TEST(Determinism, SameInputSameTrajectorySingleThread) {
  const Snapshot a = run(1, 11), b = run(1, 11);
  EXPECT_TRUE(bit_identical(a.x, b.x));
  EXPECT_TRUE(bit_identical(a.v, b.v));
  EXPECT_TRUE(bit_identical(a.w, b.w));
  // A different seed is a different run (the comparison can fail).
  const Snapshot c = run(1, 12);
  EXPECT_FALSE(bit_identical(a.x, c.x));
}

TEST(Determinism, SameThreadCountSameTrajectory) {
  const Snapshot a = run(2, 11), b = run(2, 11);
  EXPECT_TRUE(bit_identical(a.x, b.x));
  EXPECT_TRUE(bit_identical(a.v, b.v));
  // Two threads sum the forces in another order: the same physics to round-off growth over
  // 5,000 chaotic steps, checked loosely (1% of the box) on every particle.
  const Snapshot c = run(1, 11);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.x.size(); ++i)
    worst = std::max(worst, (a.x[i] - c.x[i]).norm());
  EXPECT_LT(worst, 0.01 * 10 * 5.3e-3);
}
