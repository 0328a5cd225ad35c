#include "fem/geometry/wedge_surface_mesh.h"

#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_description.h>
#include <deal.II/grid/tria_iterator.h>

#include <cmath>

namespace fem {

using namespace dealii;

void make_wedge_surface(const MeshParameters &p, Triangulation<2, 3> &tria) {
  p.validate();
  const unsigned int n_phi = p.n_phi();
  const unsigned int n_z = p.n_z();
  const double theta = p.wedge_angle();
  const bool closed = p.n_wedges == 1;
  // A closed sleeve reuses column 0 as column n_phi.
  const unsigned int columns = closed ? n_phi : n_phi + 1;

  std::vector<Point<3>> vertices;
  vertices.reserve(columns * (n_z + 1));
  for (unsigned int j = 0; j <= n_z; ++j)
    for (unsigned int i = 0; i < columns; ++i) {
      const double phi = theta * i / n_phi;
      vertices.emplace_back(p.radius * std::cos(phi), p.radius * std::sin(phi), p.height * j / n_z);
    }

  std::vector<CellData<2>> cells(n_phi * n_z);
  for (unsigned int j = 0; j < n_z; ++j)
    for (unsigned int i = 0; i < n_phi; ++i) {
      const unsigned int i1 = closed ? (i + 1) % n_phi : i + 1;
      CellData<2> &c = cells[j * n_phi + i];
      c.vertices = {j * columns + i, j * columns + i1, (j + 1) * columns + i, (j + 1) * columns + i1};
      c.manifold_id = sleeve_manifold_id;
    }
  tria.create_triangulation(vertices, cells, SubCellData());

  // Boundary ids from the reference geometry of each boundary line: phi from atan2 (theta <=
  // 180 degrees for n >= 2, so the angles of both radial edges are unambiguous) and z.
  const double tol = 1e-9;
  for (const auto &cell : tria.active_cell_iterators())
    for (const unsigned int f : cell->face_indices()) {
      if (!cell->face(f)->at_boundary())
        continue;
      const Point<3> a = cell->face(f)->vertex(0), b = cell->face(f)->vertex(1);
      if (std::abs(a[2]) < tol * p.height && std::abs(b[2]) < tol * p.height)
        cell->face(f)->set_boundary_id(WedgeBoundary::bottom);
      else if (std::abs(a[2] - p.height) < tol * p.height && std::abs(b[2] - p.height) < tol * p.height)
        cell->face(f)->set_boundary_id(WedgeBoundary::top);
      else if (std::abs(std::atan2(a[1], a[0])) < tol)
        cell->face(f)->set_boundary_id(WedgeBoundary::phi_min);
      else
        cell->face(f)->set_boundary_id(WedgeBoundary::phi_max);
    }
  tria.set_all_manifold_ids(sleeve_manifold_id);
  tria.set_manifold(sleeve_manifold_id, CylindricalManifold<2, 3>(2));
}

} // namespace fem
