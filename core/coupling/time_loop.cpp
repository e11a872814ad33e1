#include "coupling/time_loop.hpp"

#include "io/byte_stream.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace gustwb {

CoupledTimeLoop::CoupledTimeLoop(AerodynamicModel& aero, ModalIntegrator& structure,
                                 const TimeSettings& time)
    : aero_(aero), structure_(structure), time_(time) {}

void CoupledTimeLoop::initialize() {
  aero_.initialize();
  cruiseLoads();
}

void CoupledTimeLoop::continueCruise(const std::string& state) {
  aero_.restoreState(state);
  cruiseLoads();
}

void CoupledTimeLoop::cruiseLoads() {
  aero_.beginStep(0.0, time_.dt, time_.phi);
  aero_.subiterate(MotionState{structure_.q(), structure_.qdot()}, loads_);
  aero_.endStep();
}

void CoupledTimeLoop::step() {
  const double t_next = t_ + time_.dt;
  structure_.beginStep();
  aero_.beginStep(t_next, time_.dt, time_.phi);
  subiterations_ = {};
  const long long most = time_.subiteration_orders > 0.0
                             ? std::max(time_.subiterations, time_.max_subiterations)
                             : time_.subiterations;
  for (long long p = 0; p < most; ++p) {
    const std::string where = "step " + std::to_string(step_ + 1) +
                              " (t = " + std::to_string(t_next) + " c/V), subiteration " +
                              std::to_string(p + 1) + ": ";
    try {
      aero_.subiterate(MotionState{structure_.q(), structure_.qdot()}, loads_);
    } catch (const Error& e) {
      // A guard of the flow (a density or pressure that is not positive, or not a number, in a
      // named block and cell): say when, and what to try.
      throw Error(where + e.what() +
                  "; the run stops here (a smaller time.dt, more subiterations or a smaller "
                  "disturbance may carry it through)");
    }
    if (!std::isfinite(loads_.residual))
      throw Error(where +
                  "the flow's subiteration residual is not finite (the subiterations "
                  "diverged; try a smaller time.dt)");
    for (double F : loads_.generalized_force)
      if (!std::isfinite(F)) throw Error(where + "a generalized force is not finite");
    structure_.subiterate(loads_.generalized_force);
    if (p == 0) subiterations_.first = loads_.residual;
    subiterations_.last = loads_.residual;
    subiterations_.count = p + 1;
    if (time_.subiteration_orders > 0.0 && p + 1 >= time_.subiterations &&
        subiterations_.first > 0.0 &&
        loads_.residual <= subiterations_.first * std::pow(10.0, -time_.subiteration_orders))
      break;
  }
  structure_.endStep();
  aero_.endStep();
  ++step_;
  t_ = t_next;
}

io::Checkpoint CoupledTimeLoop::save() const {
  io::Checkpoint c;
  c.step = step_;
  c.time = t_;
  io::ByteWriter loop;  // the step and time are the checkpoint's own
  loop.put<double>(loads_.cl);
  loop.put<double>(loads_.cd);
  loop.put<double>(loads_.cm);
  loop.put<double>(loads_.residual);
  loop.putDoubles(loads_.generalized_force);
  loop.putDoubles(loads_.extra);
  c.sections["loop"] = loop.bytes();
  const ModalIntegrator::Levels l = structure_.levels();
  io::ByteWriter s;
  for (const auto* v : {&l.q_old, &l.qdot_old, &l.q_now, &l.qdot_now, &l.q_iter, &l.qdot_iter})
    s.putDoubles(*v);
  c.sections["structure"] = s.bytes();
  c.sections["aerodynamics"] = aero_.saveState();
  return c;
}

void CoupledTimeLoop::restore(const io::Checkpoint& c) {
  for (const char* name : {"loop", "structure", "aerodynamics"})
    if (!c.sections.count(name))
      throw Error(std::string("the checkpoint has no '") + name + "' section");
  io::ByteReader loop(c.sections.at("loop"), "the time loop's checkpoint");
  step_ = c.step;
  t_ = c.time;
  loads_.cl = loop.get<double>();
  loads_.cd = loop.get<double>();
  loads_.cm = loop.get<double>();
  loads_.residual = loop.get<double>();
  loads_.generalized_force = loop.getDoubles();
  loads_.extra = loop.getDoubles();
  if (loads_.generalized_force.size() != structure_.size())
    loop.fail("forces for another number of modes");
  io::ByteReader s(c.sections.at("structure"), "the structure's checkpoint");
  ModalIntegrator::Levels l;
  for (auto* v : {&l.q_old, &l.qdot_old, &l.q_now, &l.qdot_now, &l.q_iter, &l.qdot_iter}) {
    *v = s.getDoubles();
    if (v->size() != structure_.size()) s.fail("levels for another number of modes");
  }
  structure_.setLevels(l);
  aero_.restoreState(c.sections.at("aerodynamics"));
}

std::vector<double> CoupledTimeLoop::qddot() const {
  std::vector<double> out(structure_.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = structure_.qddot(i, loads_.generalized_force.at(i));
  return out;
}

}  // namespace gustwb
