#include "dem/periodic/wedge_images.h"

namespace dem {

void WedgeImages::create(ParticleStore &p, const PeriodicWedge &wedge, double reach, CellGrid &grid) {
  clear(p);
  const std::size_t n = p.size();
  std::vector<std::uint32_t> owner;
  std::vector<int> turn;
  scratch_x_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    scratch_turns_.clear();
    wedge.image_turns(p.x[i], reach, scratch_turns_);
    for (int k : scratch_turns_) {
      owner.push_back(static_cast<std::uint32_t>(i));
      turn.push_back(k);
      scratch_x_.push_back(wedge.rotation(k) * p.x[i]);
    }
  }
  const std::vector<std::uint32_t> perm = grid.sort(scratch_x_);
  owner_.resize(perm.size());
  turn_.resize(perm.size());
  p.reserve(n + perm.size());
  for (std::size_t g = 0; g < perm.size(); ++g) {
    owner_[g] = owner[perm[g]];
    turn_[g] = turn[perm[g]];
    p.append_image(owner_[g], wedge.rotation(turn_[g]));
  }
}

void WedgeImages::clear(ParticleStore &p) {
  p.drop_images();
  owner_.clear();
  turn_.clear();
}

void WedgeImages::refresh(ParticleStore &p, const PeriodicWedge &wedge) const {
  const std::size_t first = p.size();
  for (std::size_t g = 0; g < owner_.size(); ++g) {
    const Mat3 &R = wedge.rotation(turn_[g]);
    const std::uint32_t o = owner_[g];
    p.x[first + g] = R * p.x[o];
    p.v[first + g] = R * p.v[o];
    p.w[first + g] = R * p.w[o];
  }
}

void WedgeImages::fold_forces(ParticleStore &p, const PeriodicWedge &wedge) const {
  const std::size_t first = p.size();
  for (std::size_t g = 0; g < owner_.size(); ++g) {
    const Mat3 &R = wedge.rotation(turn_[g]);
    const std::uint32_t o = owner_[g];
    p.f[o] += R.transpose() * p.f[first + g];
    p.t[o] += R.transpose() * p.t[first + g];
  }
}

} // namespace dem
