#include "dem/search/neighbour_list.h"

#include <algorithm>

namespace dem {

void NeighbourList::build(const CellGrid &grid, const std::vector<Vec3> &x, const std::vector<double> &r,
                          double skin, const std::vector<std::uint32_t> &new_index, const ImageRows *images) {
  old_offsets_.swap(offsets);
  old_neighbours_.swap(neighbours);
  old_history_.swap(history);

  const std::size_t n = grid.sorted_cells().size(); // owned particles; image rows follow
  const auto &start = grid.cell_start();
  const auto &cells = grid.sorted_cells();
  const int nx = grid.nx(), ny = grid.ny(), nz = grid.nz();
  offsets.resize(n + 1);
  neighbours.clear();
  neighbours.reserve(old_neighbours_.size() + old_neighbours_.size() / 8 + 16);
  mirror_first.clear();
  mirror_second.clear();
  offsets[0] = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t ci = cells[i];
    const int cx = static_cast<int>(ci % nx), cy = static_cast<int>((ci / nx) % ny),
              cz = static_cast<int>(ci / (static_cast<std::uint32_t>(nx) * ny));
    const Vec3 xi = x[i];
    const double ri = r[i];
    // Half stencil by linear cell index: cells after ci, and later particles of ci itself.
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= nz)
        continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= ny)
          continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = cx + dx;
          if (xx < 0 || xx >= nx)
            continue;
          const std::uint32_t c = static_cast<std::uint32_t>((z * ny + y) * nx + xx);
          if (c < ci)
            continue;
          const std::uint32_t jbegin = c == ci ? static_cast<std::uint32_t>(i + 1) : start[c];
          for (std::uint32_t j = jbegin; j < start[c + 1]; ++j) {
            const double cut = ri + r[j] + skin;
            if ((xi - x[j]).squaredNorm() < cut * cut)
              neighbours.push_back(j);
          }
        }
      }
    }
    if (images)
      add_image_pairs(*images, static_cast<std::uint32_t>(i), cx, cy, cz, x, r, skin);
    offsets[i + 1] = static_cast<std::uint32_t>(neighbours.size());
  }
  history.assign(neighbours.size(), Vec3::Zero());
  mirror_history.assign(mirror_first.size(), Vec3::Zero());

  // Carry the contact histories over: old pair (i, j) is now (a, b); the stored force is the
  // force on the first particle of the pair, so it changes sign when the order flips.
  if (new_index.empty())
    return;
  for (std::size_t i = 0; i + 1 < old_offsets_.size(); ++i)
    for (std::uint32_t k = old_offsets_[i]; k < old_offsets_[i + 1]; ++k) {
      const Vec3 &h = old_history_[k];
      if (h.isZero(0.0))
        continue;
      std::uint32_t a = new_index[i], b = new_index[old_neighbours_[k]];
      Vec3 hv = h;
      if (a > b) {
        std::swap(a, b);
        hv = -hv;
      }
      for (std::uint32_t q = offsets[a]; q < offsets[a + 1]; ++q)
        if (neighbours[q] == b) {
          history[q] = hv;
          break;
        }
    }
}

void NeighbourList::add_image_pairs(const ImageRows &im, std::uint32_t i, int cx, int cy, int cz,
                                    const std::vector<Vec3> &x, const std::vector<double> &r, double skin) {
  // The image grid has the geometry of the owned one, so the images within reach of i lie in
  // the 27 cells around i's cell (all of them: image pairs have no half stencil).
  const auto &start = im.grid->cell_start();
  const int nx = im.grid->nx(), ny = im.grid->ny(), nz = im.grid->nz();
  const Vec3 xi = x[i];
  const double ri = r[i];
  for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, nz - 1); ++z)
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny - 1); ++y)
      for (int xx = std::max(cx - 1, 0); xx <= std::min(cx + 1, nx - 1); ++xx) {
        const std::uint32_t c = static_cast<std::uint32_t>((z * ny + y) * nx + xx);
        for (std::uint32_t g = start[c]; g < start[c + 1]; ++g) {
          const std::uint32_t o = im.owner[g], j = im.first + g;
          const int k = im.turn[g];
          // One representation per physical contact (see the header).
          const bool mirror = o == i && 2 * k == im.sectors;
          if (o < i || (o == i && 2 * k > im.sectors))
            continue;
          const double cut = ri + r[j] + skin;
          if ((xi - x[j]).squaredNorm() >= cut * cut)
            continue;
          if (mirror) {
            mirror_first.push_back(i);
            mirror_second.push_back(j);
          } else {
            neighbours.push_back(j);
          }
        }
      }
}

} // namespace dem
