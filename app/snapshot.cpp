#include "snapshot.h"

#include <algorithm>
#include <numeric>

namespace app {

namespace {
void push(std::vector<double> &out, const common::Vec3 &v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); }
} // namespace

Snapshot particle_snapshot(const dem::DemSystem &sys,
                           const std::function<int(std::size_t)> &surface_material) {
  Snapshot s;
  s.time = sys.time();
  s.step = sys.steps_done();
  const dem::ParticleStore &p = sys.particles();
  const dem::PeriodicWedge &wedge = sys.wedge();
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  for (const std::size_t i : order) {
    const common::Mat3 &q = wedge.rotation(wedge.turn_into(p.x[i]));
    s.id.push_back(p.id[i]);
    push(s.position, q * p.x[i]);
    s.radius.push_back(p.r[i]);
    push(s.velocity, q * p.v[i]);
    push(s.spin, q * p.w[i]);
    push(s.force, q * p.f[i]);
    push(s.rotation, q * p.rotation[i]);
  }

  const std::size_t walls = sys.n_walls();
  for (const dem::RecordedContact &c : sys.recorded_contacts()) {
    // Rows in [size(), n_rows()) are images: their owner's id, their own position.
    const common::Mat3 &q = wedge.rotation(wedge.turn_into(p.x[c.i]));
    const common::Vec3 n = c.normal, fn = c.force.dot(n) * n, ft = c.force - fn;
    const common::Vec3 point = p.x[c.i] - c.arm_i * n;
    s.contact_ids.insert(s.contact_ids.end(), {p.id[c.i], c.wall ? -1 : p.id[c.j]});
    // The platens are walls 0 and 1; the lateral boundary (the cylinder wall or the membrane,
    // an external boundary) follows the walls.
    s.surface.push_back(c.wall ? static_cast<std::int64_t>(std::min<std::size_t>(c.j, walls)) : -1);
    const int other = c.wall ? surface_material(c.j) : p.material[c.j];
    const double mu = sys.materials().pair(p.material[c.i], other).friction;
    s.sliding.push_back(mu > 0.0 && ft.norm() >= mu * fn.norm() * (1.0 - 1e-9) ? 1 : 0);
    push(s.point, q * point);
    push(s.normal, q * n);
    push(s.normal_force, q * fn);
    push(s.tangential_force, q * ft);
    push(s.branch, q * p.x[c.i]);
    push(s.branch, q * (c.wall ? point : common::Vec3(p.x[c.i] - (c.arm_i + c.arm_j) * n)));
  }
  return s;
}

} // namespace app
