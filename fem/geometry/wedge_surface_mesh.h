#pragma once
// The lateral surface of the wedge 0 <= phi <= theta, 0 <= z <= H of a cylinder of radius R
// about the z axis, as a Triangulation<2,3> of n_phi x n_z cells with the CylindricalManifold.
// Cell (i_phi, i_z) has local x along +phi and local y along +z, so that the cell's
// (d/dxi_0 x d/dxi_1) points away from the axis: the outward normal.  For n = 1 the sleeve is
// closed (the last column shares its vertices with the first) and has no phi boundaries.
#include "fem/membrane/membrane_parameters.h"

#include <deal.II/grid/tria.h>

namespace fem {

/// Boundary ids of the edges of the sleeve.
struct WedgeBoundary {
  static constexpr dealii::types::boundary_id phi_min = 0; ///< phi = 0 (the x axis side)
  static constexpr dealii::types::boundary_id phi_max = 1; ///< phi = theta
  static constexpr dealii::types::boundary_id bottom = 2;  ///< z = 0
  static constexpr dealii::types::boundary_id top = 3;     ///< z = H
};

/// Manifold id carried by every cell (the CylindricalManifold about z).
constexpr dealii::types::manifold_id sleeve_manifold_id = 0;

/// Builds the (validated) mesh into `tria`, which must be empty.
void make_wedge_surface(const MeshParameters &parameters, dealii::Triangulation<2, 3> &tria);

} // namespace fem
