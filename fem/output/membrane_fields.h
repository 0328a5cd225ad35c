#pragma once
// The membrane as plain arrays for output (HDF5 / XDMF, the VTU's contact pressure): its
// nodes, its cells as quadrilaterals, and the fields on them.
//
// Nodes: the scalar nodes of the FE_Q space (one per x dof), the periodic seam's two copies
// apart (each carries the loads of its own side).  Quads: a degree-1 cell is one quadrilateral
// of its corners; a degree-2 cell is split into its 2 x 2 sub-quadrilaterals of the 9 nodes.
// Corners in counter-clockwise order seen from outside (VTK's and XDMF's quadrilateral).
//
// contact_pressure (Pa) at node I, compression positive: the uniform pressure p_I over the
// node's support whose consistent nodal force p_I n_I, n_I = int N_I N dA (N the reference
// outward normal), has the normal component of the particles' contact force f_I on the node
// (outward: the specimen presses on the membrane; the coupling's averaged nodal loads of the
// last interval): p_I = (f_I . n_I) / (n_I . n_I).  A membrane pressed with a uniform pressure
// reads it at every node, however coarse its curved cells (with the normal averaged instead,
// |n_I| / a_I, 30 degree cells read 2% low).

#include "fem/membrane/membrane.h"

#include <array>
#include <vector>

namespace fem {

struct MembraneFields {
  std::vector<Point<3>> position;                 ///< deformed node positions X + u (m)
  std::vector<Tensor<1, 3>> displacement;         ///< u (m)
  std::vector<double> contact_pressure;           ///< p_I (Pa)
  std::vector<double> area;                       ///< a_I (m^2)
  std::vector<std::array<unsigned int, 4>> quads; ///< node indices
  std::vector<unsigned int> quad_cell;            ///< the membrane cell of each quad
  std::vector<double> stretch_1, stretch_2;       ///< principal stretches, per quad (its cell's mean)
  /// The node index of each x dof (raw numbering; other dofs: ~0u).
  std::vector<unsigned int> node_of_dof;
};

/// The fields at the membrane's current displacement; `contact_forces` per raw dof (N), or
/// empty (contact pressure 0).  Refreshes the stress cache (one residual assembly).
MembraneFields membrane_fields(Membrane &membrane, const dealii::Vector<double> &contact_forces);

} // namespace fem
