// The flow solver as an aerodynamic model ("cfd"), the paper's direct coupling (Eqs. 2 and 6):
//
//   initialize   the cruise: the steady solution (or one read from initial_solution), with its
//                convergence history, surface pressure and the solution itself (cruise.flow)
//                written to the run directory
//   beginStep    the BDF2 terms of the past (flow/unsteady_solver.hpp)
//   subiterate   the grid moves to the structural iterate (plunge and pitch as rigid motion,
//                elastic modes as a tapered deformation, plus any forced motion), the gust is
//                set on every face (field velocity), one LU-SGS subiteration of Eq. 2, and the
//                loads: coefficients, and generalized forces F_i = sum over wall faces of
//                phi_i . f minus their cruise values (Eq. 5, incremental as Eq. 3's delta p)
//   endStep      the new time level
//
// Units at this boundary: the workflow's grid is in `length_unit` per chord (1: already in
// chords); the flow is nondimensional (flow/flow_block.hpp); q and the mode shapes are SI (the
// structure's), turned into chords here; F_i leave in N per unit q_i. In 2D the forces are
// those of the section scaled to the reference area: F = rho V^2 S_ref f / S_grid, so that
// coefficients mean the same in both.
#pragma once

#include <cstdio>
#include <map>
#include <memory>

#include "flow/steady_solver.hpp"
#include "flow/surface_loads.hpp"
#include "flow/unsteady_solver.hpp"
#include "geometry/wing_surface.hpp"
#include "gustwb/aerodynamic_model.hpp"
#include "gustwb/modal_projection.hpp"
#include "gustwb/turbulence_model.hpp"
#include "io/flow_solution.hpp"
#include "mesh/mesh_motion.hpp"

namespace gustwb {

class CfdModel final : public AerodynamicModel {
 public:
  static ParamSchema schema();
  CfdModel(const ParamSet& params, const PluginContext& context);
  ~CfdModel() override;

  void bind(const StructuralModel& structure, const std::vector<Mode>& modes,
            const GustProfile& gust) override;
  void initialize() override;
  void beginStep(double t_next, double dt, double phi) override;
  void subiterate(const MotionState& state, AeroLoads& loads) override;
  void endStep() override;
  std::string saveState() const override;
  void restoreState(const std::string& bytes) override;

  const flow::FlowSolver& solver() const { return *solver_; }
  // For field output: a block's grid before any motion (the cruise's) [c], and the velocity
  // of its points over the last step, (x^n - x^(n-1)) / dt [V] (zero before the first step
  // and on a grid that does not move).
  const mesh::StructuredBlock& undeformedGrid(std::size_t block) const;
  std::vector<Eigen::Vector3d> gridVelocity(std::size_t block) const;
  const ReferenceCondition& reference() const { return reference_; }
  // Anything moves the grid (a structural mode or a forced motion), known from bind on.
  bool gridMoves() const { return moves_; }
  std::vector<std::string> extraLoadNames() const override;

 private:
  // The rigid motion of the grid for the state q at time t [c/V] (structure and forced).
  mesh::RigidMotion rigidMotion(std::span<const double> q, double t) const;
  void sampleModes();
  void logThreads() const;   // how the blocks are spread over parallel.threads
  void writeBlocks() const;  // blocks.csv: each block's cells, rank and thread
  // The steady solution from the free stream, or continued from a cruise a stop request ended
  // (from: its iterations so far, the state already set). Throws CruiseStopped
  // (coupling/stop_request.hpp) with the state to continue from when a stop request ends it.
  void steadyCruise(const flow::SteadyResult* from = nullptr);
  flow::SteadyResult solveSteady(std::FILE* convergence,
                                 const flow::SteadyResult& from);  // ... its iterations
  void afterCruise();  // the cruise's circulation, cruise.flow and finishCruise
  std::string unfinishedCruiseState(const flow::SteadyResult& r);  // bytes CruiseStopped holds
  void continueCruise(const std::string& bytes);                   // restoreState of those bytes
  void reportCruise(const flow::SteadyResult& result);             // ... its log lines
  void generalizedForces(std::vector<double>& F) const;  // Eq. 5 of the current wall loads [N]
  void finishCruise();  // the cruise's loads, forces and surface file
  // The far field's point vortex held at the cruise's circulation for the time steps.
  void holdCruiseCirculation();
  void writeSpanLoads() const;  // 3D with a wing: spanload.csv and sections.csv
  void threeDLoads(flow::Coefficients& k, AeroLoads& loads) const;  // CY, Cl, Cn, root moments
  std::unique_ptr<flow::UnsteadyFlow> makeUnsteady();  // the dual-time solver as configured
  // Refuses (at the grid's source key) a gust too short for the cells about the body, warns
  // below 20 cells a length (mesh/gust_resolution.hpp).
  void checkGustOnGrid(const GustExtent& gust) const;

  PluginContext context_;
  ReferenceCondition reference_;
  std::unique_ptr<FluxScheme> flux_;
  std::unique_ptr<TurbulenceModel> turbulence_;  // a viscous flow's (outlives the solver)
  std::unique_ptr<flow::FlowSolver> solver_;
  flow::SteadySettings steady_;
  double reference_area_ = 1.0;  // [c^2]
  bool half_model_ = false;      // 3D, y >= 0 with a symmetry plane: forces are doubled
  bool three_d_ = false;
  std::string quality_report_;  // the grid's (mesh/grid_quality.hpp)
  ParamSet grid_params_;        // the workflow's grid section, for messages placed at its keys
  std::map<std::string, std::string> patch_component_;  // "block/face" -> its walls' component
  // The wing's walls, for the span loads, root moments and cuts: the faces of the component
  // "wing" when the grid names one (a wing-body's body left out), else every wall.
  flow::WallSelection wing_walls_;
  // The flight condition of this case's flow, stored with and checked against a flow solution.
  io::FlowCondition flowCondition() const;
  // The forced pitch oscillation's angle at t [c/V] (0 without one) [rad].
  double forcedPitch(double t) const;
  // 2D: sections.csv (and sections_measured.csv) of the section's wall Cp, plotted as plots/cp.png.
  void writeSectionCp2d() const;
  // sections_measured.csv: the experiment's zones, one a station at these eta.
  void writeMeasuredCp(const std::vector<double>& etas) const;
  std::unique_ptr<geometry::WingSurface> wing_;           // the geometry section's wing, or null
  Eigen::Vector3d root_point_ = Eigen::Vector3d::Zero();  // root moments' axes [c]
  std::vector<double> section_eta_{0.2, 0.4, 0.6, 0.8, 0.9, 0.95};
  // Monitor stations (loads.monitor_eta): eta, and the local quarter chord their bending and
  // torsion are taken about [c].
  std::vector<double> monitor_eta_;
  std::vector<Eigen::Vector3d> monitor_points_;
  int span_strips_ = 0;
  std::vector<std::vector<std::array<double, 3>>>
      measured_cp_;               // per station: x/c, z/c, Cp  // 0: the grid's own rows
  Eigen::Vector3d moment_point_;  // [c]
  flow::Coefficients cruise_;

  // Coupling.
  const StructuralModel* structure_ = nullptr;
  const GustProfile* gust_ = nullptr;
  bool gusty_ = false;  // the gust is not zero everywhere
  std::vector<Mode> modes_;
  std::vector<std::size_t> plunge_, pitch_, elastic_;       // mode indices by kind
  std::vector<Eigen::Vector3d> plunge_direction_;           // per plunge mode [c per unit q]
  Eigen::Vector3d pitch_centre_ = Eigen::Vector3d::Zero();  // [c]
  std::vector<double> pitch_rate_;                          // rotation per unit q [rad]
  ModalProjection projection_;                              // the modes at the wall face centres
  std::vector<double> cruise_force_;                        // F_i of the cruise [N per unit q_i]
  double force_scale_ = 1.0;                                // [N] per rho_inf V_inf^2 c^2 of force
  // Forced motion (a wind-tunnel oscillation): theta = A [sin(omega t + phase) - sin(phase)].
  double forced_amplitude_ = 0.0, forced_omega_ = 0.0, forced_phase_ = 0.0;  // [rad], [V/c]
  Eigen::Vector3d forced_axis_ = Eigen::Vector3d::Zero();                    // [c]
  double pseudo_cfl_ = 0.0;                 // 0: none (Newton-like subiteration)
  bool frozen_flow_ = false;                // the flow keeps the cruise's state in the steps
  std::filesystem::path initial_solution_;  // the cruise from a file, when given
  double subiteration_damping_ = 1.0;       // multigrid correction fraction in the subiterations
  int subiteration_cycle_index_ = 2;        // 1 V, 2 W
  double taper_inner_ = 1.0, taper_outer_ = 10.0;  // [c]
  std::unique_ptr<mesh::GridMotion> motion_;
  std::unique_ptr<flow::UnsteadyFlow> unsteady_;
  std::vector<mesh::StructuredBlock> grids_;
  std::vector<double> q_elastic_;
  bool stepping_ = false;
  bool placed_ = false;  // the grid stands where placed_rigid_ and q_elastic_ put it
  mesh::RigidMotion placed_rigid_;
  double gust_t_ = -1.0;  // the time the gust was last set for
  bool moves_ = false;    // anything moves the grid
  double t_next_ = 0.0;
};

}  // namespace gustwb
