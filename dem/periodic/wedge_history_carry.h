#pragma once
// Tangential contact histories of a periodic wedge carried across a neighbour rebuild, during
// which particles are re-ordered, turned back into the wedge and their images re-created.
//
// A contact is keyed by the particle ids and the relative turn: (a, b, k) is the contact of
// particle a with image k of particle b (k = 0: b itself), its history the tangential force on
// a (global frame).  The same contact is also (b, a, n-k) with history -R^-k h; keys are kept in
// the canonical form a < b, or a = b and k <= n - k.  When the representation of a is turned by
// m_a and that of b by m_b (x -> R^m x), the contact becomes (a, b, k + m_a - m_b) with history
// R^(m_a) h: rotating a contact as a rigid body carries its force, so no force jumps.
#include "dem/search/neighbour_list.h"
#include "dem/particles/particle_store.h"
#include "dem/periodic/periodic_wedge.h"
#include "dem/periodic/wedge_images.h"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace dem {

class WedgeHistoryCarry {
public:
  /// Remembers the non-zero histories of `list` (owned rows of p, images of `images`).
  void save(const NeighbourList &list, const ParticleStore &p, const WedgeImages &images,
            const PeriodicWedge &wedge);
  /// Writes them into the rebuilt list, after particle id a was turned by turn_of_id[a].
  void restore(NeighbourList &list, const ParticleStore &p, const WedgeImages &images, const PeriodicWedge &wedge,
               const std::vector<int> &turn_of_id);

private:
  struct Key {
    std::int64_t a, b;
    int k;
    bool operator==(const Key &o) const { return a == o.a && b == o.b && k == o.k; }
  };
  struct KeyHash {
    std::size_t operator()(const Key &key) const {
      return std::hash<std::int64_t>()(key.a * 0x9E3779B97F4A7C15LL ^ (key.b << 8) ^ key.k);
    }
  };
  struct Entry {
    Key key;
    Vec3 history;
  };
  /// The other representation of the same contact: (b, a, n-k) with history -R^-k h.
  static Entry flipped(const Entry &e, const PeriodicWedge &wedge);
  /// Canonical form of (key, history).
  static Entry canonical(const Entry &e, const PeriodicWedge &wedge);
  Key key_of(const ParticleStore &p, const WedgeImages &images, std::uint32_t i, std::uint32_t j) const;

  std::vector<Entry> saved_;
  std::unordered_map<Key, Vec3, KeyHash> map_;
};

} // namespace dem
