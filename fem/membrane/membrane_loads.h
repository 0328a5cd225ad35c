#pragma once
// What acts on the membrane: the pressure difference across it, the platen displacements its
// edges follow, and point forces (the contact forces of particles).
//
// Sign convention: `pressure` p = p_outside - p_inside (Pa).  p > 0 (the vacuum inside a
// triaxial specimen) pushes the membrane inward, towards the axis; an inflation test uses
// p < 0.  The pressure is a follower load: it acts along the normal of the *deformed* surface,
// on the deformed area (force -p n da on the outer face).
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <vector>

namespace fem {

/// A force (N) applied at the point `xi` (unit-cell coordinates) of active cell `cell`,
/// distributed to the nodes with the shape functions, f_I = N_I(xi) F.
struct PointForce {
  unsigned int cell = 0;
  dealii::Point<2> xi;
  dealii::Tensor<1, 3> force;
};

/// An elastic support at the point `xi` of cell `cell`: it pulls the membrane there with
/// F = -K (u_h(xi) - anchor) (N), K (N/m) symmetric positive semi-definite.  The coupling's
/// linearised contacts: a particle held still pushes back with its contact stiffness when the
/// membrane moves (the stabilised staggered scheme puts them into the Newton tangent).
struct PointSpring {
  unsigned int cell = 0;
  dealii::Point<2> xi;
  dealii::Tensor<2, 3> stiffness;
  dealii::Tensor<1, 3> anchor; ///< the displacement u_h(xi) at which the spring is relaxed (m)
};

struct MembraneLoads {
  double pressure = 0.0;            ///< p = p_outside - p_inside (Pa), > 0 pushes inward
  double bottom_displacement = 0.0; ///< vertical displacement of the bottom platen (m)
  double top_displacement = 0.0;    ///< vertical displacement of the top platen (m)
  std::vector<PointForce> point_forces;
  /// Forces on the nodes (N), one entry per dof before the constraints are applied (a load on
  /// a periodic image node reaches its master turned): the particles' contact reactions,
  /// already distributed with the shape functions.  Empty: none.
  dealii::Vector<double> nodal_forces;
  std::vector<PointSpring> springs;

  /// The loads a fraction s in [0, 1] of the way from `from` to `to`: pressure, platen
  /// displacements and nodal forces linearly, point forces as (1 - s) F_from and s F_to; the
  /// springs are those of `to`.
  static MembraneLoads interpolate(const MembraneLoads &from, const MembraneLoads &to, double s) {
    MembraneLoads m;
    m.pressure = (1.0 - s) * from.pressure + s * to.pressure;
    m.bottom_displacement = (1.0 - s) * from.bottom_displacement + s * to.bottom_displacement;
    m.top_displacement = (1.0 - s) * from.top_displacement + s * to.top_displacement;
    if (s < 1.0)
      for (PointForce f : from.point_forces) {
        f.force *= 1.0 - s;
        m.point_forces.push_back(f);
      }
    if (s > 0.0)
      for (PointForce f : to.point_forces) {
        f.force *= s;
        m.point_forces.push_back(f);
      }
    if (from.nodal_forces.size() > 0 || to.nodal_forces.size() > 0) {
      m.nodal_forces.reinit(std::max(from.nodal_forces.size(), to.nodal_forces.size()));
      if (from.nodal_forces.size() > 0)
        m.nodal_forces.add(1.0 - s, from.nodal_forces);
      if (to.nodal_forces.size() > 0)
        m.nodal_forces.add(s, to.nodal_forces);
    }
    m.springs = to.springs;
    return m;
  }
};

} // namespace fem
