#pragma once
// The finite element model of the latex sleeve: mesh, vector FE_Q<2,3> displacement space,
// constraints (rotational periodicity of the radial edges, platen edges), reference geometry
// cached per quadrature point, and the one residual / tangent assembly shared by the
// quasi-static and the explicit dynamic steppers.
//
// Kinematics (total Lagrangian, membrane).  At each quadrature point an orthonormal frame
// A_0, A_1 of the reference tangent plane is fixed, with A_0 x A_1 = N the outward normal.
// The deformed tangent vectors f_a = dx/dA_a = A_a + sum_I u_I dN_I/dA_a (x = X + u, X the
// exact cylinder from the manifold) give the surface right Cauchy-Green tensor
// C_ab = f_a . f_b (2x2) and E = (C - I)/2.  The reference geometry comes from SleeveGeometry
// (exact cylinder); MappingManifold is used only to place DataOut's patches.  With S = S(C) from the material and t0 the
// reference thickness, the residual (N) at node I, component i is
//   r_Ii = int t0 S_ab f_a,i dN_I/dA_b dA  +  int p (f_0 x f_1)_i N_I dA  -  sum_k N_I(xi_k) F_k,i
// (f_0 x f_1 dA = n da: the follower pressure on the deformed area), and its consistent tangent
//   K = int t0 [dN_I . S . dN_J delta_ij + dE_Ii : CC : dE_Jj] dA
//     + int p N_I [dN_J/dA_0 (e_j x f_1) + dN_J/dA_1 (f_0 x e_j)]_i dA,
//   dE_Ii,ab = (f_a,i dN_I/dA_b + f_b,i dN_I/dA_a) / 2.
// The pressure part is not symmetric: the linear solver is a general LU (SparseLU).
#include "fem/geometry/lagrange_basis.h"
#include "fem/membrane/membrane_loads.h"
#include "fem/material/membrane_material.h"
#include "fem/membrane/membrane_parameters.h"
#include "fem/geometry/sleeve_geometry.h"

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_manifold.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <memory>
#include <vector>

namespace fem {

using dealii::Point;
using dealii::Tensor;
using dealii::types::global_dof_index;

/// Reference geometry and the last stress state at one quadrature point.
struct QuadraturePointData {
  Point<3> X;          ///< reference position (m)
  Tensor<1, 3> A[2];   ///< orthonormal reference tangent frame, A_0 x A_1 outward
  double JxW = 0.0;    ///< reference area weight (m^2)
  SymmetricTensor<2, 2> C; ///< cache: last surface right Cauchy-Green tensor (frame A)
  SymmetricTensor<2, 2> S; ///< cache: last 2nd Piola-Kirchhoff stress (Pa)
};

class Membrane {
public:
  explicit Membrane(const MembraneParameters &parameters);

  // --- loads and state -----------------------------------------------------------------
  /// Sets pressure, platen displacements and point forces; rebuilds the constraints if the
  /// platen displacements changed.  Validates cell indices and reference points.
  void set_loads(const MembraneLoads &loads);
  const MembraneLoads &loads() const { return loads_; }
  /// The displacement field u (m), nodal values; always satisfies constraints() after a step.
  dealii::Vector<double> &displacement() { return displacement_; }
  const dealii::Vector<double> &displacement() const { return displacement_; }

  // --- the shared assembly -------------------------------------------------------------
  /// r(u) (N): internal + pressure - point forces, condensed with homogeneous_constraints()
  /// (rows of constrained dofs are zero).  Updates the per-quadrature-point stress cache.
  void assemble_residual(const dealii::Vector<double> &u, dealii::Vector<double> &residual);
  /// r(u) and its consistent tangent K = dr/du (N/m), condensed the same way.
  void assemble_system(const dealii::Vector<double> &u, dealii::SparseMatrix<double> &tangent,
                       dealii::Vector<double> &residual);
  /// The threads assemble_system's cell loop may use (default 1): the coupling gives the DEM's,
  /// which wait while the membrane is solved.  The results do not depend on it.
  void set_threads(unsigned int threads);
  /// The raw (uncondensed) nodal vector of one point force, f_I = N_I(xi) F, added to `f`.
  void add_point_force(const PointForce &force, dealii::Vector<double> &f) const;
  /// Row-sum lumped mass per dof (kg): m_I = rho t0 int N_I dA, condensed onto the
  /// unconstrained dofs (C^T M C, diagonal for our constraints); zero on constrained dofs.
  const dealii::Vector<double> &lumped_mass() const { return lumped_mass_; }
  /// Strain energy (J) of u, for checks.
  double strain_energy(const dealii::Vector<double> &u) const;
  /// The axial force (N) the membrane's own stress at u exerts on the top platen (top = true)
  /// or the bottom one, compression positive (a shortened membrane that carries compression
  /// pushes the platens apart): the internal nodal forces f_I = int t0 S : dE/du_I dA of its
  /// sealed edge's nodes, along the edge's outward axis.  What a load cell on the platen reads
  /// of the membrane besides the particles (ASTM D4767's membrane correction models it).
  double edge_axial_force(const dealii::Vector<double> &u, bool top) const;

  // --- the discretisation, for the steppers, the queries and the output -----------------
  const MembraneParameters &parameters() const { return parameters_; }
  const dealii::Triangulation<2, 3> &triangulation() const { return triangulation_; }
  const dealii::DoFHandler<2, 3> &dof_handler() const { return dof_handler_; }
  const dealii::FESystem<2, 3> &fe() const { return fe_; }
  /// The base FE_Q's shape functions as plain arithmetic, in its node numbering.
  const LagrangeBasis &basis() const { return basis_; }
  const dealii::MappingManifold<2, 3> &mapping() const { return mapping_; }
  const SleeveGeometry &geometry() const { return *geometry_; }
  const MembraneMaterial &material() const { return *material_; }
  /// Constraints with the current platen displacements (inhomogeneous).
  const dealii::AffineConstraints<double> &constraints() const { return constraints_; }
  /// The same constraints with zero inhomogeneities: for increments and residuals.
  const dealii::AffineConstraints<double> &homogeneous_constraints() const { return homogeneous_constraints_; }
  const dealii::SparsityPattern &sparsity_pattern() const { return sparsity_pattern_; }
  global_dof_index n_dofs() const { return dof_handler_.n_dofs(); }
  unsigned int n_cells() const { return triangulation_.n_active_cells(); }
  /// Scalar nodes per cell (the base FE_Q's dofs) and quadrature points per cell.
  unsigned int nodes_per_cell() const { return nodes_per_cell_; }
  unsigned int quadrature_points_per_cell() const { return n_q_; }
  /// Global dof of component c (0..2, Cartesian x, y, z) of scalar node b of a cell.
  global_dof_index dof(unsigned int cell, unsigned int node, unsigned int component) const {
    return cell_dofs_[(cell * nodes_per_cell_ + node) * 3 + component];
  }
  /// Reference (exact, manifold) position of every dof's node (m).
  const std::vector<Point<3>> &support_points() const { return support_points_; }
  const QuadraturePointData &quadrature_data(unsigned int cell, unsigned int q) const {
    return qp_data_[cell * n_q_ + q];
  }

private:
  void make_grid();
  void setup_system();
  void setup_quadrature_data();
  void make_constraints(double bottom_w, double top_w, dealii::AffineConstraints<double> &c) const;
  /// constraints_ for new platen displacements: only its inhomogeneities change (make_constraints
  /// is linear in them), so they are set from coefficients found once (platen_lines_).
  void move_platens(double bottom_w, double top_w);
  void add_edge_constraints(dealii::types::boundary_id edge, EdgeCondition condition, double w,
                            dealii::AffineConstraints<double> &c) const;
  void setup_lumped_mass();
  void assemble(const dealii::Vector<double> &u, dealii::SparseMatrix<double> *tangent,
                dealii::Vector<double> &residual);
  /// One cell's work arrays (per thread).
  struct AssemblyScratch {
    explicit AssemblyScratch(unsigned int nodes_per_cell);
    std::vector<Tensor<1, 3>> u_nodes;
    std::vector<dealii::SymmetricTensor<2, 2>> dE;
    std::vector<std::array<double, 3>> w; // the tangent's strain variations
    // By component, then column (the tangent's row loop runs over the columns, contiguous):
    // CC of the strain variations, CdE[a nd + k], and d(f_0 x f_1)_i/du_k times JxW p,
    // dn[i nd + k] (nd = 3 x nodes per cell).  (As arrays of 3-vectors per column, the loop
    // read them with a stride of 3 and ran scalar.)
    std::vector<double> CdE, dn;
    std::vector<double> geometric;
  };
  /// Cell c's residual and (with `tangent`) its tangent, its point loads included, at u; keeps
  /// its quadrature points' C and S.  Writes cell c's data only: the cells may be computed
  /// concurrently.
  void assemble_cell(unsigned int c, const dealii::Vector<double> &u, bool tangent, AssemblyScratch &scratch,
                     dealii::FullMatrix<double> &cell_K, dealii::Vector<double> &cell_r);
  /// The point forces and springs on cell c added to its residual and (if given) tangent.
  void add_point_loads(unsigned int c, const Tensor<1, 3> *u_nodes, dealii::FullMatrix<double> *cell_K,
                       dealii::Vector<double> &cell_r) const;
  /// Deformed tangent vectors f_a at quadrature point q of a cell, from nodal displacements.
  void deformed_tangents(unsigned int cell, unsigned int q, const Tensor<1, 3> *u_nodes, Tensor<1, 3> f[2]) const;

  MembraneParameters parameters_;
  std::unique_ptr<MembraneMaterial> material_;
  dealii::Triangulation<2, 3> triangulation_;
  dealii::FESystem<2, 3> fe_;
  LagrangeBasis basis_;
  dealii::DoFHandler<2, 3> dof_handler_;
  dealii::MappingManifold<2, 3> mapping_;
  std::unique_ptr<SleeveGeometry> geometry_;
  dealii::AffineConstraints<double> constraints_;
  dealii::AffineConstraints<double> homogeneous_constraints_;
  /// A line of constraints_ whose inhomogeneity is bottom w_b + top w_t (the platens').
  struct PlatenLine {
    dealii::types::global_dof_index dof;
    double bottom, top;
  };
  std::vector<PlatenLine> platen_lines_;
  dealii::SparsityPattern sparsity_pattern_;
  dealii::Vector<double> displacement_;
  dealii::Vector<double> lumped_mass_;
  MembraneLoads loads_;

  unsigned int nodes_per_cell_ = 0;
  unsigned int n_q_ = 0;
  std::vector<unsigned int> local_index_;        ///< (node * 3 + component) -> FESystem local dof
  std::vector<global_dof_index> cell_dofs_;      ///< per cell, ordered (node, component)
  std::vector<char> cell_constrained_;           ///< per cell: one of its dofs is (homogeneously) constrained
  std::vector<Point<3>> support_points_;
  std::vector<QuadraturePointData> qp_data_;     ///< per cell and quadrature point
  std::vector<double> shape_value_;              ///< N_b at (cell, q, b)
  std::vector<Tensor<1, 2>> shape_grad_;         ///< dN_b/dA_a at (cell, q, b)
  // The loads' point forces and springs by cell (set_loads): each cell's are added to its own
  // matrix before it is distributed, one distribute_local_to_global per cell in all.
  std::vector<unsigned int> point_force_order_, point_forces_begin_, spring_order_, springs_begin_;
  unsigned int threads_ = 1;
  std::vector<dealii::FullMatrix<double>> cell_K_; // per cell, the threaded assembly's matrices
  std::vector<dealii::Vector<double>> cell_r_;     // and residuals
};

} // namespace fem
