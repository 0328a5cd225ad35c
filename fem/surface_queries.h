#pragma once
// Geometry of the deformed membrane for the coupling: positions and tangents at any
// (cell, reference point), the closest point of the surface to a point in space with the
// outward normal, a bounding-box hierarchy over cells (refitted, not rebuilt, when the
// membrane moves), and the volume enclosed by the membrane, the two radial planes and the
// platens.
//
// The surface is x(xi) = X(xi) + u_h(xi): X the exact cylinder (SleeveGeometry, the same
// reference geometry as the assembly's), u_h the FE displacement.
//
// Enclosed volume by the divergence theorem with the field w = (x, y, 0)/2, div w = 1:
//   V = closed-surface integral of w . n da.  On the platens n = +-e_z, so w . n = 0; on a
// radial plane (it contains the z axis and (x, y)), (x, y, 0) . n = 0.  Hence only the
// membrane contributes: V = 1/2 int (x n_x + y n_y) da, whatever the membrane's shape, as long
// as its edges stay on the (horizontal) platens.  For the undeformed wedge V = theta/2 R^2 H.
#include "cell_box_tree.h"
#include "membrane.h"

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <vector>

namespace fem {

struct SurfacePoint {
  Point<3> position;        ///< x (m)
  Tensor<1, 3> tangent[2];  ///< dx/dxi_a (m)
  Tensor<1, 3> normal;      ///< unit outward normal of the deformed surface
};

struct ClosestPoint {
  unsigned int cell = 0;
  Point<2> xi;                  ///< reference point in the cell
  Point<3> point;               ///< closest point of the deformed surface (m)
  Tensor<1, 3> normal;          ///< unit outward normal there
  double distance = 0.0;        ///< |p - point| (m)
  double signed_distance = 0.0; ///< (p - point) . normal (m): > 0 outside the membrane
};

class SurfaceQueries {
public:
  /// Builds the per-cell charts and the box hierarchy at the membrane's current displacement.
  explicit SurfaceQueries(const Membrane &membrane);

  /// Re-reads the membrane's displacement and refits the boxes (O(n_cells), no rebuild).
  void update();

  SurfacePoint evaluate(unsigned int cell, const Point<2> &xi) const;
  Point<3> position(unsigned int cell, const Point<2> &xi) const { return evaluate(cell, xi).position; }
  /// The closest point of one cell to p (projected Gauss-Newton from the best of 3x3 samples).
  ClosestPoint closest_point_in_cell(unsigned int cell, const Point<3> &p) const;
  /// The closest point of the whole surface (branch and bound over the box hierarchy).
  ClosestPoint closest_point(const Point<3> &p) const;
  /// Cells whose bounding box lies within `radius` of p (the coupling's broad phase).
  std::vector<unsigned int> cells_near(const Point<3> &p, double radius) const;
  /// Volume enclosed by the membrane, the radial planes and the platens (m^3).
  double enclosed_volume() const;

private:
  Box cell_box(unsigned int cell) const;

  const Membrane &membrane_;
  const dealii::FiniteElement<2, 3> &base_fe_;
  std::vector<Tensor<1, 3>> nodal_u_;           ///< displacement of (cell, node)
  std::vector<Box> boxes_;
  CellBoxTree tree_;
};

} // namespace fem
