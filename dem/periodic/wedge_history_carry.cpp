#include "dem/periodic/wedge_history_carry.h"

namespace dem {

WedgeHistoryCarry::Entry WedgeHistoryCarry::flipped(const Entry &e, const PeriodicWedge &wedge) {
  // The force on b's copy from a's image: Newton's third law, turned back into b's frame.
  return {{e.key.b, e.key.a, wedge.wrap_turn(-e.key.k)}, -(wedge.rotation(e.key.k).transpose() * e.history)};
}

WedgeHistoryCarry::Entry WedgeHistoryCarry::canonical(const Entry &e, const PeriodicWedge &wedge) {
  const bool flip = e.key.a > e.key.b || (e.key.a == e.key.b && 2 * e.key.k > wedge.sectors());
  return flip ? flipped(e, wedge) : e;
}

WedgeHistoryCarry::Key WedgeHistoryCarry::key_of(const ParticleStore &p, const WedgeImages &images,
                                                 std::uint32_t i, std::uint32_t j) const {
  const std::size_t first = p.size();
  return {p.id[i], p.id[j], j < first ? 0 : images.turn()[j - first]};
}

void WedgeHistoryCarry::save(const NeighbourList &list, const ParticleStore &p, const WedgeImages &images,
                             const PeriodicWedge &wedge) {
  saved_.clear();
  for (std::size_t i = 0; i + 1 < list.offsets.size(); ++i)
    for (std::uint32_t q = list.offsets[i]; q < list.offsets[i + 1]; ++q)
      if (!list.history[q].isZero(0.0))
        saved_.push_back(
            canonical({key_of(p, images, static_cast<std::uint32_t>(i), list.neighbours[q]), list.history[q]}, wedge));
  for (std::size_t q = 0; q < list.mirror_first.size(); ++q)
    if (!list.mirror_history[q].isZero(0.0))
      saved_.push_back(canonical(
          {key_of(p, images, list.mirror_first[q], list.mirror_second[q]), list.mirror_history[q]}, wedge));
}

void WedgeHistoryCarry::restore(NeighbourList &list, const ParticleStore &p, const WedgeImages &images,
                                const PeriodicWedge &wedge, const std::vector<int> &turn_of_id) {
  map_.clear();
  for (Entry e : saved_) {
    const int ma = turn_of_id[e.key.a], mb = turn_of_id[e.key.b];
    e.history = wedge.rotation(ma) * e.history;
    e.key.k = wedge.wrap_turn(e.key.k + ma - mb);
    e = canonical(e, wedge);
    map_[e.key] = e.history;
  }
  if (map_.empty())
    return;
  auto fetch = [&](std::uint32_t i, std::uint32_t j, Vec3 &h) {
    const Key key = key_of(p, images, i, j);
    const Entry c = canonical({key, Vec3::Zero()}, wedge);
    const auto it = map_.find(c.key);
    if (it == map_.end())
      return;
    // Stored for the canonical representation; bring it back to this one if they differ.
    h = c.key == key ? it->second : flipped({c.key, it->second}, wedge).history;
  };
  for (std::size_t i = 0; i + 1 < list.offsets.size(); ++i)
    for (std::uint32_t q = list.offsets[i]; q < list.offsets[i + 1]; ++q)
      fetch(static_cast<std::uint32_t>(i), list.neighbours[q], list.history[q]);
  for (std::size_t q = 0; q < list.mirror_first.size(); ++q)
    fetch(list.mirror_first[q], list.mirror_second[q], list.mirror_history[q]);
}

} // namespace dem
