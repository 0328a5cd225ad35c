#pragma once
// The exact reference geometry of the sleeve: X(xi) and dX/dxi at any point xi of the unit
// cell, from the CylindricalManifold attached to the mesh.  As in MappingManifold, a cell's
// vertices are pulled back to the chart (r, phi, z), interpolated bilinearly in the chart and
// pushed forward, so X lies exactly on the cylinder.  The derivative is formed here, not taken
// from MappingManifold: deal.II 9.4's CylindricalManifold::push_forward_gradient lacks the
// factor r in its phi column (MappingManifold's Jacobians, and hence its JxW, are then wrong
// by 1/R; checked against differences of push_forward), so only the direction of that column
// is used, with the exact length |dX/dphi| = r.  The test SurfaceQueries.PositionsMatch...
// checks tangents against differences of positions and the total area against theta R H.
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/manifold.h>
#include <deal.II/grid/tria.h>

#include <array>
#include <vector>

namespace fem {

struct ReferencePoint {
  dealii::Point<3> X;        ///< position on the cylinder (m)
  dealii::Tensor<1, 3> dX[2]; ///< dX/dxi_a (m); dX_0 x dX_1 points away from the axis
};

class SleeveGeometry {
public:
  /// The triangulation must carry the sleeve's CylindricalManifold (make_wedge_surface).
  explicit SleeveGeometry(const dealii::Triangulation<2, 3> &tria);
  ReferencePoint evaluate(unsigned int cell, const dealii::Point<2> &xi) const;

private:
  const dealii::ChartManifold<2, 3, 3> &manifold_;
  std::vector<std::array<dealii::Point<3>, 4>> chart_; ///< (r, phi, z) of the vertices, phi unwrapped
};

} // namespace fem
