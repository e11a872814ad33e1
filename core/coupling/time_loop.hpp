// The direct-coupling time loop (DESIGN.md "One time step", Eqs. 2 and 6): a serial implicit
// scheme with P subiterations per step. In each subiteration the aerodynamic model sees the
// current structural iterate and returns loads; the structure then takes one Eq. 6 step with
// those forces. Time is nondimensional here (t* = t V / c); the structure runs in seconds.
//
// A step takes time.subiterations subiterations, or with time.subiteration_orders > 0 at least
// that many and then more until the flow's residual has fallen that many orders from the
// step's first subiteration (at most time.max_subiterations).
#pragma once

#include <string>
#include <vector>

#include "case/workflow.hpp"
#include "dynamics/modal_integrator.hpp"
#include "gustwb/aerodynamic_model.hpp"
#include "io/checkpoint.hpp"

namespace gustwb {

class CoupledTimeLoop {
 public:
  // structure: built with dt [s] = time.dt [c/V] times c / V.
  CoupledTimeLoop(AerodynamicModel& aero, ModalIntegrator& structure, const TimeSettings& time);

  // The cruise (t = 0): the aerodynamic model's initial solution and its loads at rest. A stop
  // request may end the model's cruise early: then it throws CruiseStopped
  // (coupling/stop_request.hpp), whose state continueCruise takes to do the rest.
  void initialize();
  void continueCruise(const std::string& state);
  // Checkpoints: the loop's, the structure's and the aerodynamic model's state after a step (or
  // after initialize), as checkpoint sections; restore() replaces initialize() on a resume.
  io::Checkpoint save() const;
  void restore(const io::Checkpoint& checkpoint);
  // Advances one step, n -> n + 1.
  void step();

  // The subiterations of the last step: how many, and the flow residual of the first and the
  // last (0 for a model without one).
  struct Subiterations {
    long long count = 0;
    double first = 0.0, last = 0.0;
  };
  const Subiterations& lastSubiterations() const { return subiterations_; }

  long long stepIndex() const { return step_; }
  double time() const { return t_; }  // [c/V]
  const AeroLoads& loads() const { return loads_; }
  const ModalIntegrator& structure() const { return structure_; }
  // q'' of every mode at the current state, from its equation of motion [q_unit / s^2].
  std::vector<double> qddot() const;

 private:
  void cruiseLoads();  // the loads of the cruise, at rest
  AerodynamicModel& aero_;
  ModalIntegrator& structure_;
  TimeSettings time_;
  long long step_ = 0;
  double t_ = 0.0;
  AeroLoads loads_;
  Subiterations subiterations_;
};

}  // namespace gustwb
