// Aerodynamic models: what turns the motion and the gust into loads inside the time loop.
//
// The core registers its own through the plugin registry (kind "aerodynamics"): the
// quasi-steady model of Eqs. 7-8 now, the flow solver next. The coupling scheme drives them
// (DESIGN.md "One time step"):
//
//   bind(...)  once;  initialize()  the cruise;  then each step:
//   beginStep(t*, dt*),  subiterate(state) P times (each returns the loads for the state),
//   endStep().
//
// Loads are returned as coefficients (total, about the reference moment point) and as the
// incremental generalized forces F_i (minus the cruise loads, Eq. 3 uses delta p), SI.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "gustwb/export.hpp"
#include "gustwb/gust_profile.hpp"
#include "gustwb/plugin.hpp"
#include "gustwb/structural_model.hpp"

namespace gustwb {

// The structural state at one subiteration, SI, one entry per mode.
struct MotionState {
  std::span<const double> q;     // q_i [q_unit]
  std::span<const double> qdot;  // dq_i/dt [q_unit / s]
};

struct AeroLoads {
  double cl = 0.0, cd = 0.0, cm = 0.0;    // total coefficients (cm about the moment point)
  std::vector<double> generalized_force;  // F_i [N per unit q_i], incremental
  // The flow's subiteration residual before this subiteration's update (RMS of the density
  // residual of Eq. 2 per volume, nondimensional); 0 for a model without one.
  double residual = 0.0;
  // The model's further loads, in the order and units of its extraLoadNames() (a wing's root
  // bending moment, say).
  std::vector<double> extra;
  // A pitch the model imposes itself at this time, on top of the structure's (a forced
  // oscillation about its own axis) [rad]: the history's theta and alpha include it.
  double prescribed_pitch = 0.0;
};

class GUSTWB_API AerodynamicModel : public PluginObject {
 public:
  static constexpr PluginKind kind = PluginKind::Aerodynamics;
  ~AerodynamicModel() override;

  virtual void bind(const StructuralModel& structure, const std::vector<Mode>& modes,
                    const GustProfile& gust) = 0;
  virtual void initialize() = 0;
  // The step to t_next [c/V] of size dt [c/V] begins; phi is the time scheme's (Eqs. 2 and 6:
  // 0.5 BDF2, 0 backward Euler). The loop calls it once with t_next = 0 for the cruise.
  virtual void beginStep(double t_next, double dt, double phi) = 0;
  virtual void subiterate(const MotionState& state, AeroLoads& loads) = 0;
  virtual void endStep() = 0;

  // Checkpoints: the model's state after endStep (or after initialize), as bytes only the model
  // reads back. restoreState replaces initialize() when a run resumes, so it must bring back
  // everything initialize() set up. A model with no state between steps keeps the defaults.
  virtual std::string saveState() const { return {}; }
  // Names (with units, as history.csv's columns: "root_bending [N m]") of the loads the model
  // adds to AeroLoads::extra; known after construction, the same at every step.
  virtual std::vector<std::string> extraLoadNames() const { return {}; }
  virtual void restoreState(const std::string& bytes) { (void)bytes; }
};

}  // namespace gustwb
