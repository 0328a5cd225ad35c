#include "packing_overlaps.h"

#include "packing_file.h"

#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace app {

namespace {
// A cell (i, j, k) as one 64-bit key, 21 bits per index (offset so that negative indices fit):
// ample for any specimen the capacity check lets through.
std::uint64_t cell_key(std::int64_t i, std::int64_t j, std::int64_t k) {
  constexpr std::int64_t offset = 1 << 20, mask = (1 << 21) - 1;
  return (static_cast<std::uint64_t>((i + offset) & mask) << 42) |
         (static_cast<std::uint64_t>((j + offset) & mask) << 21) |
         static_cast<std::uint64_t>((k + offset) & mask);
}
} // namespace

void check_packing_overlaps(const std::string &path, const dem::PackingData &p, double limit) {
  if (p.size() < 2)
    return;
  const double cell = 2.0 * *std::max_element(p.radii.begin(), p.radii.end());
  const auto index = [&](double x) { return static_cast<std::int64_t>(std::floor(x / cell)); };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const common::Vec3 &x = p.positions[i];
    const std::int64_t ci = index(x.x()), cj = index(x.y()), ck = index(x.z());
    // Every earlier sphere within 2 r_max lies in one of the 27 cells around this one.
    for (std::int64_t a = ci - 1; a <= ci + 1; ++a)
      for (std::int64_t b = cj - 1; b <= cj + 1; ++b)
        for (std::int64_t c = ck - 1; c <= ck + 1; ++c) {
          const auto it = cells.find(cell_key(a, b, c));
          if (it == cells.end())
            continue;
          for (const std::size_t j : it->second) {
            const double distance = (x - p.positions[j]).norm();
            const double smaller = std::min(p.radii[i], p.radii[j]);
            const double overlap = p.radii[i] + p.radii[j] - distance;
            if (overlap <= limit * smaller)
              continue;
            std::ostringstream s;
            s.precision(4);
            s << path << ": particles " << j << " (" << packing_row(path, j) << ") and " << i << " ("
              << packing_row(path, i) << ") at (" << x.x() << ", " << x.y() << ", " << x.z() << ") m "
              << (distance == 0.0 ? "have the same centre" : "overlap") << ": overlap "
              << 100.0 * overlap / smaller << "% of the smaller radius, above the " << 100.0 * limit
              << "% an input packing may have; remove the duplicate or move them apart";
            throw common::InputError(s.str());
          }
        }
    cells[cell_key(ci, cj, ck)].push_back(i);
  }
}

} // namespace app
