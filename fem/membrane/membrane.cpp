#include "fem/membrane/membrane.h"

#include "fem/membrane/fem_error.h"
#include "fem/geometry/wedge_surface_mesh.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <sstream>

namespace fem {

using namespace dealii;

namespace {
/// The surface metric C_ab = f_a . f_b of the deformed tangents f_a = dx/dxi_a: the right
/// Cauchy-Green tensor restricted to the membrane's tangent plane.
SymmetricTensor<2, 2> surface_metric(const Tensor<1, 3> f[2]) {
  SymmetricTensor<2, 2> C;
  C[0][0] = f[0] * f[0];
  C[1][1] = f[1] * f[1];
  C[0][1] = f[0] * f[1];
  return C;
}

/// A node on an edge of the sleeve: its reference position and its x, y, z dofs.
struct EdgeNode {
  Point<3> position;
  global_dof_index dofs[3];
};

/// The nodes on the boundary edge `id`, each once.
std::vector<EdgeNode> edge_nodes(const DoFHandler<2, 3> &dof_handler, const std::vector<Point<3>> &support_points,
                                 types::boundary_id id) {
  const FiniteElement<2, 3> &fe = dof_handler.get_fe();
  std::vector<global_dof_index> face_dofs(fe.n_dofs_per_face());
  std::vector<EdgeNode> nodes;
  for (const auto &cell : dof_handler.active_cell_iterators())
    for (const unsigned int f : cell->face_indices()) {
      if (!cell->face(f)->at_boundary() || cell->face(f)->boundary_id() != id)
        continue;
      cell->face(f)->get_dof_indices(face_dofs);
      for (unsigned int k = 0; k < face_dofs.size(); ++k) {
        const unsigned int component = fe.face_system_to_component_index(k).first;
        const Point<3> &x = support_points[face_dofs[k]];
        EdgeNode *node = nullptr;
        for (EdgeNode &n : nodes)
          if (n.position.distance(x) < 1e-12 * (1.0 + x.norm()))
            node = &n;
        if (node == nullptr) {
          nodes.push_back({x, {numbers::invalid_dof_index, numbers::invalid_dof_index, numbers::invalid_dof_index}});
          node = &nodes.back();
        }
        node->dofs[component] = face_dofs[k];
      }
    }
  return nodes;
}

/// The indices of `items` (each with a .cell) ordered by cell, as CSR: begin[c] .. begin[c + 1]
/// index `order` for cell c (a counting sort: stable, so each cell's items keep their order).
template <typename Item>
void bucket_by_cell(const std::vector<Item> &items, unsigned int n_cells, std::vector<unsigned int> &order,
                    std::vector<unsigned int> &begin) {
  begin.assign(n_cells + 1, 0);
  for (const Item &item : items)
    ++begin[item.cell + 1];
  for (unsigned int c = 0; c < n_cells; ++c)
    begin[c + 1] += begin[c];
  order.resize(items.size());
  std::vector<unsigned int> next(begin.begin(), begin.end() - 1);
  for (unsigned int k = 0; k < items.size(); ++k)
    order[next[items[k].cell]++] = k;
}

Tensor<1, 3> unit(unsigned int j) {
  Tensor<1, 3> e;
  e[j] = 1.0;
  return e;
}
} // namespace

Membrane::Membrane(const MembraneParameters &parameters)
    : parameters_((parameters.validate(), parameters)), material_(make_material(parameters.material)),
      fe_(FE_Q<2, 3>(parameters.mesh.degree), 3), basis_(parameters.mesh.degree), dof_handler_(triangulation_) {
  make_grid();
  setup_system();
  setup_quadrature_data();
  setup_lumped_mass();
}

void Membrane::make_grid() {
  make_wedge_surface(parameters_.mesh, triangulation_);
  geometry_ = std::make_unique<SleeveGeometry>(triangulation_);
}

void Membrane::setup_system() {
  dof_handler_.distribute_dofs(fe_);
  nodes_per_cell_ = fe_.base_element(0).n_dofs_per_cell();
  local_index_.resize(fe_.n_dofs_per_cell());
  for (unsigned int i = 0; i < fe_.n_dofs_per_cell(); ++i) {
    const auto [component, node] = fe_.system_to_component_index(i);
    local_index_[node * 3 + component] = i;
  }
  cell_dofs_.resize(n_cells() * fe_.n_dofs_per_cell());
  std::vector<global_dof_index> local(fe_.n_dofs_per_cell());
  for (const auto &cell : dof_handler_.active_cell_iterators()) {
    cell->get_dof_indices(local);
    for (unsigned int k = 0; k < local.size(); ++k)
      cell_dofs_[cell->active_cell_index() * local.size() + k] = local[local_index_[k]];
  }
  support_points_.resize(n_dofs());
  const std::vector<Point<2>> &unit_nodes = fe_.base_element(0).get_unit_support_points();
  for (unsigned int c = 0; c < n_cells(); ++c)
    for (unsigned int b = 0; b < nodes_per_cell_; ++b)
      for (unsigned int i = 0; i < 3; ++i)
        support_points_[dof(c, b, i)] = geometry_->evaluate(c, unit_nodes[b]).X;

  make_constraints(0.0, 0.0, homogeneous_constraints_);
  cell_constrained_.assign(n_cells(), 0);
  for (unsigned int c = 0; c < n_cells(); ++c)
    for (unsigned int k = 0; k < 3 * nodes_per_cell_; ++k)
      if (homogeneous_constraints_.is_constrained(cell_dofs_[c * 3 * nodes_per_cell_ + k]))
        cell_constrained_[c] = 1;
  {
    // Each line's inhomogeneity as a function of the platens' displacements, from the
    // constraints at (1, 0) and (0, 1): rebuilding them at every exchange (the edge nodes
    // searched, the periodic pairs matched, close()) took 0.5% of the physical specimen's shear.
    AffineConstraints<double> bottom, top;
    make_constraints(1.0, 0.0, bottom);
    make_constraints(0.0, 1.0, top);
    for (const auto &line : bottom.get_lines()) {
      const double b = line.inhomogeneity, t = top.get_inhomogeneity(line.index);
      if (b != 0.0 || t != 0.0)
        platen_lines_.push_back({line.index, b, t});
    }
    constraints_.copy_from(bottom);
  }
  move_platens(loads_.bottom_displacement, loads_.top_displacement);

  // The sparsity of the condensed system: constrained columns are eliminated.
  DynamicSparsityPattern dsp(n_dofs(), n_dofs());
  DoFTools::make_sparsity_pattern(dof_handler_, dsp, homogeneous_constraints_, false);
  sparsity_pattern_.copy_from(dsp);

  displacement_.reinit(n_dofs());
  constraints_.distribute(displacement_);
  bucket_by_cell(loads_.point_forces, n_cells(), point_force_order_, point_forces_begin_);
  bucket_by_cell(loads_.springs, n_cells(), spring_order_, springs_begin_);
}

void Membrane::setup_quadrature_data() {
  // Total Lagrangian: everything about the reference configuration is computed once, on the
  // exact cylinder, and the assembly never re-evaluates it.  With the cell Jacobian
  // J = [dX/dxi_0, dX/dxi_1] (3x2) and metric G = J^T J, a shape function's surface gradient is
  // grad_S N = J G^-1 grad_xi N, and its frame components are dN/dA_a = A_a . grad_S N.
  const QGauss<2> quadrature(parameters_.mesh.degree + 1);
  n_q_ = quadrature.size();
  const FiniteElement<2, 3> &base = fe_.base_element(0);
  qp_data_.resize(n_cells() * n_q_);
  shape_value_.resize(n_cells() * n_q_ * nodes_per_cell_);
  shape_grad_.resize(n_cells() * n_q_ * nodes_per_cell_);
  for (unsigned int c = 0; c < n_cells(); ++c)
    for (unsigned int q = 0; q < n_q_; ++q) {
      const ReferencePoint g = geometry_->evaluate(c, quadrature.point(q));
      QuadraturePointData &d = qp_data_[c * n_q_ + q];
      const Tensor<1, 3> N = cross_product_3d(g.dX[0], g.dX[1]); // outward by construction
      d.X = g.X;
      d.JxW = N.norm() * quadrature.weight(q);
      d.A[0] = g.dX[0] / g.dX[0].norm();
      d.A[1] = cross_product_3d(N / N.norm(), d.A[0]);
      d.C = unit_symmetric_tensor<2>();
      const double G00 = g.dX[0] * g.dX[0], G01 = g.dX[0] * g.dX[1], G11 = g.dX[1] * g.dX[1];
      const double det = G00 * G11 - G01 * G01;
      for (unsigned int b = 0; b < nodes_per_cell_; ++b) {
        const std::size_t k = (c * n_q_ + q) * nodes_per_cell_ + b;
        const Tensor<1, 2> gx = base.shape_grad(b, quadrature.point(q));
        const double y0 = (G11 * gx[0] - G01 * gx[1]) / det, y1 = (G00 * gx[1] - G01 * gx[0]) / det;
        const Tensor<1, 3> grad_S = y0 * g.dX[0] + y1 * g.dX[1];
        shape_value_[k] = base.shape_value(b, quadrature.point(q));
        shape_grad_[k][0] = grad_S * d.A[0];
        shape_grad_[k][1] = grad_S * d.A[1];
      }
    }
}

void Membrane::make_constraints(double bottom_w, double top_w, AffineConstraints<double> &c) const {
  c.clear();
  // Rotational periodicity u(phi = theta) = R_z(theta) u(phi = 0), written node by node: the
  // node at theta constrained to its image at 0.  (deal.II 9.4's make_periodicity_constraints
  // with a rotation matrix produced wrong weights at one vertex of each face pair on this
  // codimension-one mesh, so the same constraint is entered here explicitly; the test
  // PeriodicConstraints checks u(theta) = R u(0) for every pair of edge nodes.)
  if (parameters_.mesh.n_wedges > 1) {
    const double theta = parameters_.mesh.wedge_angle();
    const double cs = std::cos(theta), sn = std::sin(theta);
    const double R[3][3] = {{cs, -sn, 0.0}, {sn, cs, 0.0}, {0.0, 0.0, 1.0}};
    const std::vector<EdgeNode> masters = edge_nodes(dof_handler_, support_points_, WedgeBoundary::phi_min);
    const std::vector<EdgeNode> slaves = edge_nodes(dof_handler_, support_points_, WedgeBoundary::phi_max);
    const double tol = 1e-9 * parameters_.mesh.radius;
    for (const EdgeNode &s : slaves) {
      // The image of the slave node rotated back by -theta.
      const Point<3> image(cs * s.position[0] + sn * s.position[1], -sn * s.position[0] + cs * s.position[1],
                           s.position[2]);
      const EdgeNode *m = nullptr;
      for (const EdgeNode &candidate : masters)
        if (candidate.position.distance(image) < tol)
          m = &candidate;
      if (m == nullptr)
        throw std::logic_error("periodic edge node without an image on the phi = 0 edge");
      for (unsigned int i = 0; i < 3; ++i) {
        c.add_line(s.dofs[i]);
        for (unsigned int j = 0; j < 3; ++j)
          if (std::abs(R[i][j]) > 1e-14)
            c.add_entry(s.dofs[i], m->dofs[j], R[i][j]);
      }
    }
  }
  add_edge_constraints(WedgeBoundary::bottom, parameters_.edges.bottom, bottom_w, c);
  add_edge_constraints(WedgeBoundary::top, parameters_.edges.top, top_w, c);
  c.close();
}

void Membrane::add_edge_constraints(types::boundary_id edge, EdgeCondition condition, double w,
                                    AffineConstraints<double> &c) const {
  if (condition == EdgeCondition::free)
    return;
  for (const EdgeNode &n : edge_nodes(dof_handler_, support_points_, edge)) {
    // Periodic images already follow their master node, whose constraint is rotation
    // invariant (u_r, u_phi, u_z conditions), so they are skipped.
    if (c.is_constrained(n.dofs[0]))
      continue;
    c.add_line(n.dofs[2]);
    c.set_inhomogeneity(n.dofs[2], w);
    if (condition == EdgeCondition::sealed) {
      c.add_line(n.dofs[0]);
      c.add_line(n.dofs[1]);
    } else {
      // u_phi = -sin(phi) u_x + cos(phi) u_y = 0, solved for the better conditioned component.
      const double phi = std::atan2(n.position[1], n.position[0]);
      const double cs = std::cos(phi), sn = std::sin(phi);
      const bool solve_for_y = std::abs(cs) >= std::abs(sn);
      const global_dof_index constrained = n.dofs[solve_for_y ? 1 : 0], master = n.dofs[solve_for_y ? 0 : 1];
      const double weight = solve_for_y ? sn / cs : cs / sn;
      c.add_line(constrained);
      if (std::abs(weight) > 1e-14)
        c.add_entry(constrained, master, weight);
    }
  }
}

void Membrane::setup_lumped_mass() {
  // m_I = rho t0 int N_I dA (row sum of the consistent mass; positive for FE_Q 1 and 2), then
  // condensed: M_eff = C^T M C.  For rotations and single-master constraints C^T M C stays
  // diagonal, with M_eff_i = m_i + sum_k m_k c_ki^2 over the constrained dofs k.
  const double rho_t0 = parameters_.material.density * parameters_.material.thickness;
  Vector<double> raw(n_dofs());
  for (unsigned int c = 0; c < n_cells(); ++c)
    for (unsigned int q = 0; q < n_q_; ++q)
      for (unsigned int b = 0; b < nodes_per_cell_; ++b) {
        const double m = rho_t0 * shape_value_[(c * n_q_ + q) * nodes_per_cell_ + b] * qp_data_[c * n_q_ + q].JxW;
        for (unsigned int i = 0; i < 3; ++i)
          raw[dof(c, b, i)] += m;
      }
  lumped_mass_.reinit(n_dofs());
  for (global_dof_index k = 0; k < n_dofs(); ++k) {
    if (!homogeneous_constraints_.is_constrained(k)) {
      lumped_mass_[k] += raw[k];
      continue;
    }
    for (const auto &[master, weight] : *homogeneous_constraints_.get_constraint_entries(k))
      lumped_mass_[master] += raw[k] * weight * weight;
  }
}

void Membrane::set_loads(const MembraneLoads &loads) {
  require(std::isfinite(loads.pressure), "membrane pressure", loads.pressure, "finite (Pa)");
  // The messages are built for a point out of range only: this runs for every contact spring at
  // every coupling exchange.
  const auto check_point = [&](unsigned int cell, const Point<2> &xi, const char *what) {
    if (cell >= n_cells())
      require(false, std::string(what) + " cell index", cell, "< " + std::to_string(n_cells()));
    for (unsigned int a = 0; a < 2; ++a)
      if (!(xi[a] >= 0.0 && xi[a] <= 1.0))
        require(false, std::string(what) + " reference coordinate xi", xi[a], "in [0, 1]");
  };
  for (const PointForce &f : loads.point_forces)
    check_point(f.cell, f.xi, "point force");
  for (const PointSpring &k : loads.springs)
    check_point(k.cell, k.xi, "point spring");
  require(loads.nodal_forces.size() == 0 || loads.nodal_forces.size() == n_dofs(), "nodal force vector size",
          loads.nodal_forces.size(), "0 or the number of dofs " + std::to_string(n_dofs()));
  const bool platens_moved = loads.bottom_displacement != loads_.bottom_displacement ||
                             loads.top_displacement != loads_.top_displacement;
  loads_ = loads;
  bucket_by_cell(loads_.point_forces, n_cells(), point_force_order_, point_forces_begin_);
  bucket_by_cell(loads_.springs, n_cells(), spring_order_, springs_begin_);
  if (platens_moved)
    move_platens(loads_.bottom_displacement, loads_.top_displacement);
}

void Membrane::move_platens(double bottom_w, double top_w) {
  for (const PlatenLine &l : platen_lines_)
    constraints_.set_inhomogeneity(l.dof, l.bottom * bottom_w + l.top * top_w);
}

void Membrane::deformed_tangents(unsigned int cell, unsigned int q, const Tensor<1, 3> *u_nodes,
                                 Tensor<1, 3> f[2]) const {
  const QuadraturePointData &d = qp_data_[cell * n_q_ + q];
  const Tensor<1, 2> *dN = &shape_grad_[(cell * n_q_ + q) * nodes_per_cell_];
  f[0] = d.A[0];
  f[1] = d.A[1];
  for (unsigned int b = 0; b < nodes_per_cell_; ++b) {
    f[0] += dN[b][0] * u_nodes[b];
    f[1] += dN[b][1] * u_nodes[b];
  }
}

void Membrane::assemble_residual(const Vector<double> &u, Vector<double> &residual) { assemble(u, nullptr, residual); }

void Membrane::assemble_system(const Vector<double> &u, SparseMatrix<double> &tangent, Vector<double> &residual) {
  assemble(u, &tangent, residual);
}

Membrane::AssemblyScratch::AssemblyScratch(unsigned int nb)
    : u_nodes(nb), dE(3 * nb), w(3 * nb), CdE(9 * nb), dn(9 * nb), geometric(nb) {}

void Membrane::set_threads(unsigned int threads) { threads_ = std::max(1u, threads); }

void Membrane::assemble(const Vector<double> &u, SparseMatrix<double> *K, Vector<double> &r) {
  const unsigned int nd = 3 * nodes_per_cell_;
  r.reinit(n_dofs());
  if (K != nullptr)
    *K = 0.0;
  std::vector<global_dof_index> local_dofs(nd);
  const auto distribute = [&](unsigned int c, const FullMatrix<double> &cell_K, const Vector<double> &cell_r) {
    std::copy(&cell_dofs_[c * nd], &cell_dofs_[c * nd] + nd, local_dofs.begin());
    if (!cell_constrained_[c]) {
      // No constraint to resolve: what distribute_local_to_global adds, entry by entry, without
      // its row sorting and constraint lookups (~60% of its time, perf: the physical specimen).
      if (K != nullptr)
        K->add(local_dofs, cell_K);
      for (unsigned int k = 0; k < nd; ++k)
        r(local_dofs[k]) += cell_r(k);
      return;
    }
    if (K != nullptr)
      homogeneous_constraints_.distribute_local_to_global(cell_K, cell_r, local_dofs, *K, r);
    else
      homogeneous_constraints_.distribute_local_to_global(cell_r, local_dofs, r);
  };
  // With the tangent and threads > 1 the threads compute the cells' matrices into per-cell
  // storage, which is then distributed in cell order: the same matrix and residual bit for bit
  // as on one thread.  (The residual alone, ~6x cheaper, is not worth waking a thread for.)
  // Of several cells that fail, the lowest one's error is thrown, as on one thread.
  if (threads_ > 1 && K != nullptr) {
    const int n = static_cast<int>(n_cells());
    cell_K_.resize(n_cells(), FullMatrix<double>(nd, nd));
    cell_r_.resize(n_cells(), Vector<double>(nd));
    std::exception_ptr failure;
    int failed = n;
#pragma omp parallel num_threads(threads_)
    {
      AssemblyScratch scratch(nodes_per_cell_);
#pragma omp for schedule(static)
      for (int c = 0; c < n; ++c) {
        try {
          assemble_cell(static_cast<unsigned int>(c), u, true, scratch, cell_K_[c], cell_r_[c]);
        } catch (...) {
#pragma omp critical(membrane_assembly_failure)
          if (c < failed)
            failed = c, failure = std::current_exception();
        }
      }
    }
    if (failure)
      std::rethrow_exception(failure);
    for (unsigned int c = 0; c < n_cells(); ++c)
      distribute(c, cell_K_[c], cell_r_[c]);
  } else {
    AssemblyScratch scratch(nodes_per_cell_);
    FullMatrix<double> cell_K(nd, nd);
    Vector<double> cell_r(nd);
    for (unsigned int c = 0; c < n_cells(); ++c) {
      assemble_cell(c, u, K != nullptr, scratch, cell_K, cell_r);
      distribute(c, cell_K, cell_r);
    }
  }

  if (loads_.nodal_forces.size() > 0) {
    // A constrained dof's force onto its masters; its own row, as every constrained row of r,
    // stays zero (what condense leaves there is set to zero explicitly).
    Vector<double> f(loads_.nodal_forces);
    homogeneous_constraints_.condense(f);
    for (global_dof_index k = 0; k < n_dofs(); ++k)
      if (homogeneous_constraints_.is_constrained(k))
        f[k] = 0.0;
    r -= f;
  }
}

void Membrane::assemble_cell(unsigned int c, const Vector<double> &u, bool tangent, AssemblyScratch &scratch,
                             FullMatrix<double> &cell_K, Vector<double> &cell_r) {
  const unsigned int nb = nodes_per_cell_, nd = 3 * nb;
  const double t0 = parameters_.material.thickness;
  const double p = loads_.pressure;
  const Tensor<1, 3> e[3] = {unit(0), unit(1), unit(2)};
  std::vector<Tensor<1, 3>> &u_nodes = scratch.u_nodes;
  std::vector<SymmetricTensor<2, 2>> &dE = scratch.dE;
  std::vector<std::array<double, 3>> &w = scratch.w;
  double *const CdE = scratch.CdE.data(), *const dn = scratch.dn.data();
  std::vector<double> &geometric = scratch.geometric;
  const global_dof_index *local_dofs = &cell_dofs_[c * nd];
  for (unsigned int b = 0; b < nb; ++b)
    for (unsigned int i = 0; i < 3; ++i)
      u_nodes[b][i] = u[local_dofs[b * 3 + i]];
  cell_r = 0.0;
  if (tangent)
    cell_K = 0.0;

  for (unsigned int q = 0; q < n_q_; ++q) {
    QuadraturePointData &d = qp_data_[c * n_q_ + q];
    const double *N = &shape_value_[(c * n_q_ + q) * nb];
    const Tensor<1, 2> *dN = &shape_grad_[(c * n_q_ + q) * nb];
    Tensor<1, 3> f[2];
    deformed_tangents(c, q, u_nodes.data(), f);
    const SymmetricTensor<2, 2> C = surface_metric(f);
    const MaterialResponse m = material_->evaluate(C);
    d.C = C;
    d.S = m.stress;
    const Tensor<1, 3> n_area = cross_product_3d(f[0], f[1]); // n da / dA

    for (unsigned int b = 0; b < nb; ++b)
      for (unsigned int i = 0; i < 3; ++i) {
        SymmetricTensor<2, 2> &v = dE[b * 3 + i];
        v[0][0] = f[0][i] * dN[b][0];
        v[1][1] = f[1][i] * dN[b][1];
        v[0][1] = 0.5 * (f[0][i] * dN[b][1] + f[1][i] * dN[b][0]);
        cell_r(b * 3 + i) += d.JxW * (t0 * (m.stress * v) + p * n_area[i] * N[b]);
      }
    if (!tangent)
      continue;

    // K_(bi)(dj) = JxW [t0 dE_(bi) : CC : dE_(dj) (material) + t0 (dN_b . S dN_d) delta_ij
    // (geometric) + p N_b (d(n da/dA)/du_dj)_i (the follower pressure)], in plain arrays so
    // that each row is one vectorised pass over the columns: a strain variation as
    // w = (dE_00, dE_11, 2 dE_01) and CC dE as (c_00, c_11, c_01), whose contraction is then
    // w . c (with the entry-by-entry loop over deal.II tensors the assembly's own code took
    // 3.3% of the physical specimen's run).
    const double scale = d.JxW * t0;
    double CC[3][3]; // CC_(rs)(cd) for rs, cd = 00, 11, 01
    for (unsigned int a = 0; a < 3; ++a)
      for (unsigned int b = 0; b < 3; ++b)
        CC[a][b] = scale * m.tangent[a == 2 ? 0 : a][a == 2 ? 1 : a][b == 2 ? 0 : b][b == 2 ? 1 : b];
    for (unsigned int k = 0; k < nd; ++k) {
      const SymmetricTensor<2, 2> &v = dE[k];
      w[k] = {v[0][0], v[1][1], 2.0 * v[0][1]};
      for (unsigned int a = 0; a < 3; ++a)
        CdE[a * nd + k] = CC[a][0] * w[k][0] + CC[a][1] * w[k][1] + CC[a][2] * w[k][2];
    }
    for (unsigned int b = 0; b < nb; ++b)
      for (unsigned int j = 0; j < 3; ++j) {
        const Tensor<1, 3> dn_bj =
            (d.JxW * p) * (dN[b][0] * cross_product_3d(e[j], f[1]) + dN[b][1] * cross_product_3d(f[0], e[j]));
        for (unsigned int i = 0; i < 3; ++i)
          dn[i * nd + b * 3 + j] = dn_bj[i];
      }
    const double *const C0 = CdE, *const C1 = CdE + nd, *const C2 = CdE + 2 * nd;
    for (unsigned int b = 0; b < nb; ++b) {
      const Tensor<1, 2> SdNb = m.stress * dN[b];
      for (unsigned int dd = 0; dd < nb; ++dd)
        geometric[dd] = scale * (SdNb * dN[dd]);
      for (unsigned int i = 0; i < 3; ++i) {
        double *row = &cell_K(b * 3 + i, 0);
        const std::array<double, 3> &wr = w[b * 3 + i];
        const double *const dn_i = dn + i * nd;
        for (unsigned int col = 0; col < nd; ++col)
          row[col] += wr[0] * C0[col] + wr[1] * C1[col] + wr[2] * C2[col] + N[b] * dn_i[col];
        for (unsigned int dd = 0; dd < nb; ++dd)
          row[dd * 3 + i] += geometric[dd];
      }
    }
  }
  add_point_loads(c, u_nodes.data(), tangent ? &cell_K : nullptr, cell_r);
}

void Membrane::add_point_loads(unsigned int c, const Tensor<1, 3> *u_nodes, FullMatrix<double> *cell_K,
                               Vector<double> &cell_r) const {
  const unsigned int nb = nodes_per_cell_;
  double N[9];
  const auto shape = [&](const Point<2> &xi) { basis_.values(xi, N); };
  // Point forces enter with a minus sign: r = f_int + f_pressure - f_ext.
  for (unsigned int k = point_forces_begin_[c]; k < point_forces_begin_[c + 1]; ++k) {
    const PointForce &pf = loads_.point_forces[point_force_order_[k]];
    shape(pf.xi);
    for (unsigned int b = 0; b < nb; ++b)
      for (unsigned int i = 0; i < 3; ++i)
        cell_r(b * 3 + i) -= N[b] * pf.force[i];
  }
  // A spring F = -K (u_h(xi) - a) is an external force: r_I -= N_I F, K_IJ += N_I N_J K.
  for (unsigned int k = springs_begin_[c]; k < springs_begin_[c + 1]; ++k) {
    const PointSpring &s = loads_.springs[spring_order_[k]];
    shape(s.xi);
    Tensor<1, 3> stretch = -s.anchor;
    for (unsigned int b = 0; b < nb; ++b)
      stretch += N[b] * u_nodes[b];
    const Tensor<1, 3> F = -(s.stiffness * stretch);
    for (unsigned int b = 0; b < nb; ++b)
      for (unsigned int i = 0; i < 3; ++i)
        cell_r(b * 3 + i) -= N[b] * F[i];
    if (cell_K != nullptr)
      for (unsigned int b = 0; b < nb; ++b)
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int dd = 0; dd < nb; ++dd)
            for (unsigned int j = 0; j < 3; ++j)
              (*cell_K)(b * 3 + i, dd * 3 + j) += N[b] * N[dd] * s.stiffness[i][j];
  }
}

void Membrane::add_point_force(const PointForce &pf, Vector<double> &f) const {
  double N[9];
  basis_.values(pf.xi, N);
  for (unsigned int b = 0; b < nodes_per_cell_; ++b)
    for (unsigned int i = 0; i < 3; ++i)
      f[dof(pf.cell, b, i)] += N[b] * pf.force[i];
}

double Membrane::strain_energy(const Vector<double> &u) const {
  const double t0 = parameters_.material.thickness;
  std::vector<Tensor<1, 3>> u_nodes(nodes_per_cell_);
  double energy = 0.0;
  for (unsigned int c = 0; c < n_cells(); ++c) {
    for (unsigned int b = 0; b < nodes_per_cell_; ++b)
      for (unsigned int i = 0; i < 3; ++i)
        u_nodes[b][i] = u[dof(c, b, i)];
    for (unsigned int q = 0; q < n_q_; ++q) {
      Tensor<1, 3> f[2];
      deformed_tangents(c, q, u_nodes.data(), f);
      energy += qp_data_[c * n_q_ + q].JxW * t0 * material_->energy_density(surface_metric(f));
    }
  }
  return energy;
}

double Membrane::edge_axial_force(const Vector<double> &u, bool top) const {
  // The edge's nodes lie at z = 0 or z = H in the reference; their internal forces are raw
  // (every node, the periodic images too: each is a node of the wedge's edge).
  const double t0 = parameters_.material.thickness, z_edge = top ? parameters_.mesh.height : 0.0;
  const double tol = 1e-9 * parameters_.mesh.height;
  const unsigned int nb = nodes_per_cell_;
  std::vector<Tensor<1, 3>> u_nodes(nb);
  double f_z = 0.0; // sum of the edge nodes' internal forces along +z (N)
  for (unsigned int c = 0; c < n_cells(); ++c) {
    bool on_edge = false;
    for (unsigned int b = 0; b < nb; ++b) {
      on_edge = on_edge || std::abs(support_points_[dof(c, b, 2)][2] - z_edge) < tol;
      for (unsigned int i = 0; i < 3; ++i)
        u_nodes[b][i] = u[dof(c, b, i)];
    }
    if (!on_edge)
      continue;
    for (unsigned int q = 0; q < n_q_; ++q) {
      const QuadraturePointData &d = qp_data_[c * n_q_ + q];
      const Tensor<1, 2> *dN = &shape_grad_[(c * n_q_ + q) * nb];
      Tensor<1, 3> f[2];
      deformed_tangents(c, q, u_nodes.data(), f);
      const SymmetricTensor<2, 2> S = material_->evaluate(surface_metric(f)).stress;
      for (unsigned int b = 0; b < nb; ++b) {
        if (std::abs(support_points_[dof(c, b, 2)][2] - z_edge) >= tol)
          continue;
        // dE/du_Iz : S with dE_ab = sym(f_a,z dN_b)
        const double dE00 = f[0][2] * dN[b][0], dE11 = f[1][2] * dN[b][1],
                     dE01 = 0.5 * (f[0][2] * dN[b][1] + f[1][2] * dN[b][0]);
        f_z += d.JxW * t0 * (S[0][0] * dE00 + S[1][1] * dE11 + 2.0 * S[0][1] * dE01);
      }
    }
  }
  // The platen holds the edge's nodes with f_ext = f_int (in balance) and takes -f_int from
  // them; compression positive is along +z at the top, -z at the bottom.
  return top ? -f_z : f_z;
}

} // namespace fem
