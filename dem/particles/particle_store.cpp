#include "dem/particles/particle_store.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dem {

std::size_t ParticleStore::add(const Vec3 &position, double radius, double density, int material_id,
                               std::int64_t particle_id, const Vec3 &velocity, const Vec3 &spin) {
  if (n_rows() != n_owned_)
    throw std::logic_error("ParticleStore::add: owned particles are added before image rows");
  const double mass = 4.0 / 3.0 * M_PI * density * radius * radius * radius;
  x.push_back(position);
  v.push_back(velocity);
  w.push_back(spin);
  f.push_back(Vec3::Zero());
  t.push_back(Vec3::Zero());
  r.push_back(radius);
  m.push_back(mass);
  inv_m.push_back(1.0 / mass);
  inv_inertia.push_back(1.0 / (0.4 * mass * radius * radius));
  material.push_back(material_id);
  id.push_back(particle_id);
  rotation.push_back(Vec3::Zero());
  return n_owned_++;
}

void ParticleStore::append_image(std::size_t owner, const Mat3 &rotation) {
  x.push_back(rotation * x[owner]);
  v.push_back(rotation * v[owner]);
  w.push_back(rotation * w[owner]);
  f.push_back(Vec3::Zero());
  t.push_back(Vec3::Zero());
  r.push_back(r[owner]);
  m.push_back(m[owner]);
  inv_m.push_back(inv_m[owner]);
  inv_inertia.push_back(inv_inertia[owner]);
  material.push_back(material[owner]);
  id.push_back(id[owner]);
}

void ParticleStore::drop_images() {
  const std::size_t n = n_owned_;
  x.resize(n);
  v.resize(n);
  w.resize(n);
  f.resize(n);
  t.resize(n);
  r.resize(n);
  m.resize(n);
  inv_m.resize(n);
  inv_inertia.resize(n);
  material.resize(n);
  id.resize(n);
}

namespace {
template <class T> void apply_permutation(std::vector<T> &a, const std::vector<std::uint32_t> &perm) {
  std::vector<T> out(a.size());
  for (std::size_t k = 0; k < perm.size(); ++k)
    out[k] = a[perm[k]];
  a.swap(out);
}
} // namespace

void ParticleStore::reorder(const std::vector<std::uint32_t> &perm) {
  if (perm.size() != n_owned_ || n_rows() != n_owned_)
    throw std::logic_error(
        "ParticleStore::reorder: a permutation of the owned particles, without image rows");
  apply_permutation(x, perm);
  apply_permutation(v, perm);
  apply_permutation(w, perm);
  apply_permutation(f, perm);
  apply_permutation(t, perm);
  apply_permutation(r, perm);
  apply_permutation(m, perm);
  apply_permutation(inv_m, perm);
  apply_permutation(inv_inertia, perm);
  apply_permutation(material, perm);
  apply_permutation(id, perm);
  apply_permutation(rotation, perm);
}

std::ptrdiff_t ParticleStore::index_of(std::int64_t particle_id) const {
  const auto end = id.begin() + static_cast<std::ptrdiff_t>(n_owned_);
  const auto it = std::find(id.begin(), end, particle_id);
  return it == end ? -1 : it - id.begin();
}

double ParticleStore::max_radius() const {
  return n_owned_ == 0 ? 0.0
                       : *std::max_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(n_owned_));
}

void ParticleStore::reserve(std::size_t n) {
  x.reserve(n);
  v.reserve(n);
  w.reserve(n);
  f.reserve(n);
  t.reserve(n);
  r.reserve(n);
  m.reserve(n);
  inv_m.reserve(n);
  inv_inertia.reserve(n);
  material.reserve(n);
  id.reserve(n);
}

} // namespace dem
