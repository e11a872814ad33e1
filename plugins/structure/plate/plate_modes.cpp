#include "plate_modes.hpp"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <Eigen/SparseCore>

#include "gustwb/error.hpp"

namespace gustwb::plate {

std::vector<PointMass> lineMassPoints(const LineMass& line, int pieces) {
  std::vector<PointMass> out;
  const double piece = (line.to - line.from).norm() * line.mass_per_length / pieces;  // [kg]
  for (int k = 0; k < pieces; ++k)
    out.push_back({line.from + (k + 0.5) / pieces * (line.to - line.from), piece});
  return out;
}

PlateModes plateModes(const PlateMesh& mesh, const SectionLaw& section,
                      std::span<const PointMass> point_masses, int n_modes, RootEdge root) {
  const int n_nodes = int(mesh.nodes.size());
  const int root_row = mesh.chordwise + 1;  // the root row: nodes 0 .. chordwise
  // Freedom numbers: the held ones -1 (the root row's three when clamped, its w_y on the plane
  // of symmetry), the rest in node order.
  std::vector<int> dof(std::size_t(3 * n_nodes), -1);
  int n_free = 0;
  for (int a = 0; a < n_nodes; ++a)
    for (int c = 0; c < 3; ++c) {
      const bool held =
          a < root_row && (root == RootEdge::Clamped || (root == RootEdge::Symmetry && c == 2));
      if (!held) dof[std::size_t(3 * a + c)] = n_free++;
    }
  // The rigid motions the supports leave: none, plunge and pitch, or those and roll.
  const int n_rigid = root == RootEdge::Clamped ? 0 : root == RootEdge::Symmetry ? 2 : 3;
  const int n_solved = n_modes + n_rigid;
  if (n_modes < 1 || n_solved + 1 >= n_free)
    throw Error("the plate mesh has " + std::to_string(n_free) + " freedoms; " +
                std::to_string(n_modes) + " modes need more (refine it)");

  std::vector<Eigen::Triplet<double>> k_entries;
  Eigen::VectorXd m_nodes = Eigen::VectorXd::Zero(3 * n_nodes);
  PlateModes out;
  for (std::size_t e = 0; e < mesh.triangles.size(); ++e) {
    const Triangle t = mesh.triangle(e);
    const ElementMatrix K =
        stiffness(t, [&](const Eigen::Vector2d& p) { return section(p).bending; });
    // Lumped mass: integral of m and j by the edge-midpoint rule, a third to each corner.
    const double A = area(t);
    double mass = 0.0, rotary = 0.0;
    for (int k = 0; k < 3; ++k) {
      const PlateSection s = section(0.5 * (t.xy[k] + t.xy[(k + 1) % 3]));
      mass += A / 3.0 * s.mass;
      rotary += A / 3.0 * s.rotary_inertia;
    }
    out.mass += mass;
    const auto& nodes = mesh.triangles[e];
    for (int a = 0; a < 3; ++a) {
      m_nodes[3 * nodes[a]] += mass / 3.0;
      m_nodes[3 * nodes[a] + 1] += rotary / 3.0;
      m_nodes[3 * nodes[a] + 2] += rotary / 3.0;
      for (int b = 0; b < 3; ++b)
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) {
            const int i = dof[std::size_t(3 * nodes[a] + r)],
                      j = dof[std::size_t(3 * nodes[b] + c)];
            if (i >= 0 && j >= 0) k_entries.emplace_back(i, j, K(3 * a + r, 3 * b + c));
          }
    }
  }
  for (const PointMass& pm : point_masses) {
    int nearest = 0;
    for (int a = 1; a < n_nodes; ++a)
      if ((mesh.nodes[std::size_t(a)] - pm.xy).squaredNorm() <
          (mesh.nodes[std::size_t(nearest)] - pm.xy).squaredNorm())
        nearest = a;
    m_nodes[3 * nearest] += pm.mass;
    out.mass += pm.mass;
  }

  Eigen::SparseMatrix<double> K(n_free, n_free), M(n_free, n_free);
  K.setFromTriplets(k_entries.begin(), k_entries.end());
  std::vector<Eigen::Triplet<double>> m_entries;
  for (int a = 0; a < 3 * n_nodes; ++a)
    if (dof[std::size_t(a)] >= 0)
      m_entries.emplace_back(dof[std::size_t(a)], dof[std::size_t(a)], m_nodes[a]);
  M.setFromTriplets(m_entries.begin(), m_entries.end());

  using OpType = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
  using BOpType = Spectra::SparseSymMatProd<double>;
  // The shift: 0 for a clamped plate; for a free one just below the rigid motions' 0, so that
  // K - sigma M is positive definite and, inverted, the rigid (1 / |sigma|) and the elastic
  // eigenvalues lie far apart. Its size: a hundredth of an estimate of the first elastic
  // omega^2, the softest freedom's K_ii / M_ii (a node's own bending, ~ D / (m h^4)) times
  // (h / L)^4 ~ 1 / nodes^2 (L the plate's size, h a cell's).
  double sigma = 0.0;
  if (n_rigid > 0) {
    double softest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n_free; ++i)
      if (M.coeff(i, i) > 0.0) softest = std::min(softest, K.coeff(i, i) / M.coeff(i, i));
    sigma = -0.01 * softest / (double(n_nodes) * double(n_nodes));
  }
  OpType op(K, M);
  BOpType Bop(M);
  const int ncv = std::min(n_free, std::max(2 * n_solved + 1, 20));
  Spectra::SymGEigsShiftSolver<OpType, BOpType, Spectra::GEigsMode::ShiftInvert> solver(
      op, Bop, n_solved, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12, Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw Error("the plate's eigensolver did not converge on " + std::to_string(n_solved) +
                " modes of " + std::to_string(n_free) + " freedoms");
  const Eigen::VectorXd lambda = solver.eigenvalues();
  const Eigen::MatrixXd phi = solver.eigenvectors();

  std::vector<int> order(std::size_t(lambda.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lambda[a] < lambda[b]; });
  // A free plate's lowest are its rigid motions, at omega^2 = 0 to the solver's rounding: a
  // millionth of the first elastic one's is far above it and far below any elastic mode.
  if (n_rigid > 0) {
    const double first_elastic = lambda[order[std::size_t(n_rigid)]];
    for (int m = 0; m < n_rigid; ++m)
      if (!(std::abs(lambda[order[std::size_t(m)]]) < 1e-6 * first_elastic))
        throw Error("the free plate's mode " + std::to_string(m + 1) +
                    " has omega^2 = " + std::to_string(lambda[order[std::size_t(m)]]) +
                    " (rad/s)^2, expected a rigid motion's 0 (the first elastic one's is " +
                    std::to_string(first_elastic) + ")");
  }
  out.shapes = Eigen::MatrixXd::Zero(3 * n_nodes, n_modes);
  for (int m = 0; m < n_modes; ++m) {
    const int src = order[std::size_t(m + n_rigid)];
    out.omega.push_back(std::sqrt(std::max(lambda[src], 0.0)));
    Eigen::VectorXd v = phi.col(src);
    v /= std::sqrt(v.dot(M * v));  // phi^T M phi = 1 kg m^2
    // A sign for every run alike: the largest deflection is upward.
    Eigen::Index top = 0;
    double largest = 0.0;
    for (int a = 0; a < n_nodes; ++a) {
      if (dof[std::size_t(3 * a)] < 0) continue;
      const double w = v[dof[std::size_t(3 * a)]];
      if (std::abs(w) > largest + 1e-12 * std::abs(w)) {
        largest = std::abs(w);
        top = dof[std::size_t(3 * a)];
      }
    }
    if (v[top] < 0.0) v = -v;
    for (int a = 0; a < 3 * n_nodes; ++a)
      if (dof[std::size_t(a)] >= 0) out.shapes(a, m) = v[dof[std::size_t(a)]];
  }
  return out;
}

}  // namespace gustwb::plate
