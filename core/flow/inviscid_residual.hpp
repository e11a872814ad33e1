// The inviscid residual of a block, R_i = sum over the cell's faces of F . S (the net flux out),
// computed a batch of faces at a time: the face states of a batch are reconstructed (MUSCL) into
// structure-of-arrays buffers and handed to the flux plugin in one call. A batch runs along the
// direction contiguous in memory (i, or j where i is thin): that direction's faces a grid line at
// a time, the others' a row along it at a time. Directions marked thin (2D) carry no flux.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "flow/flow_block.hpp"
#include "flow/muscl.hpp"
#include "gustwb/flux_scheme.hpp"

namespace gustwb::flow {

class InviscidResidual {
 public:
  InviscidResidual(const FluxScheme& flux, GasModel gas, Reconstruction reconstruction);
  // Tells the flux scheme whether the flow has viscous terms (GasModel::viscous).
  void setViscous(bool viscous) { gas_.viscous = viscous; }

  // R of every interior cell of b (the halos' R is zeroed); W must hold valid halos.
  void compute(FlowBlock& b);

 private:
  static constexpr long kRowBatch = 64;  // faces in a batch across rows (computeAcrossRows)
  void resize(std::size_t faces);
  // The faces normal to a, the contiguous direction, a grid line along a at a time (the first
  // pass: it sets R, the others add to it); those normal to d, a row along a at a time.
  void computeAlongLines(FlowBlock& b, int a, const std::array<std::vector<double>, 3>& unit);
  void computeAcrossRows(FlowBlock& b, int d, int a,
                         const std::array<std::vector<double>, 3>& unit);
  // The reconstructed states of a batch of faces, first order where they are not admissible;
  // face f lies between cells left_of_face0 + f and right_of_face0 + f.
  void fallBackToFirstOrder(const FlowBlock& b, long faces, long left_of_face0,
                            long right_of_face0);
  // The flux plugin over the first `faces` states, geometry = nx, ny, nz, area, vn_grid, and
  // the faces' sheet flags (FaceStates::sheet; null: none).
  void callFlux(std::size_t faces, const double* const geometry[5], const std::uint8_t* sheet);
  // The unit normals of b's faces, per direction (nx, ny, nz; the areas are the metrics'),
  // computed once a metrics (a moving grid makes new metrics, and with them new unit faces).
  const std::array<std::array<std::vector<double>, 3>, 3>& unitFaces(const FlowBlock& b);

  struct UnitFaces {
    const FlowBlock* block = nullptr;
    std::uint64_t metrics_id = 0;
    std::array<std::array<std::vector<double>, 3>, 3> faces;
  };
  std::vector<UnitFaces> unit_faces_;

  const FluxScheme& flux_;
  GasModel gas_;
  Reconstruction reconstruction_;
  std::array<std::vector<double>, 10> states_;  // rho_l, u_l, v_l, w_l, p_l, then right
  std::vector<double> vn_grid_;                 // the batch's face normal speeds [V_inf]
  std::array<std::vector<double>, 5> fluxes_;
  std::array<std::vector<double>, 5> fluxes_below_;  // across rows: the face row below's fluxes
  std::array<std::vector<double>, 5> next_left_;     // across rows: the next face row's left states
};

}  // namespace gustwb::flow
