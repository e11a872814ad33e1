// The indicial strip model: the lift of the aircraft's reference section builds up as the
// indicial functions say (indicial_functions.hpp), in place of the quasi-steady model's at once:
//
//   dCL(s) = CL_alpha [ int phi(s - sigma) d alpha_m(sigma) + int psi(s - sigma) d(w_LE/V)(sigma) ]
//   alpha_m = theta - z'/V           (the motion's angle of attack, Wagner's phi)
//   w_LE = w_g at the leading edge    (a gust frozen in the air entering, Kuessner's psi)
//   dCm = Cm_alpha (alpha_m + w_g / V) + Cm_q theta' c / (2 V)   (quasi-steady, as Eq. 8)
//
// s = 2 beta^2 V t / c (Prandtl-Glauert's time scaling; beta^2 = 1 at `compressibility: none`).
// A gust that is not frozen (an indicial step over the whole field) is an angle of attack and
// goes through Wagner's function. Each exponential is a state, advanced exactly for an input
// linear over the step (Leishman, J. Aircraft 25(10), 1988). The lift acts at the moment point,
// the moment about it, as in the quasi-steady model (quasi_steady.hpp), whose derivatives it
// takes. The moment stays quasi-steady: Cm_alpha and Cm_q are the whole aircraft's about its
// centre of gravity, the tail's share included, whose lag the wing's indicial functions do not
// describe (lagging the SST's Cm_alpha = -1.2 by Wagner's function stretched by beta^2 = 0.19
// at M 0.9 undamps its short period: the lag's out-of-phase part outweighs Cm_q = -2).
// Circulatory lift only: the apparent mass is pi rho b^2 a span, 1/mu_g of an aircraft's.
// Subsonic (M < 1) only.
#pragma once

#include <array>

#include "aero/lift_derivatives.hpp"
#include "dynamics/frequency_response.hpp"
#include "gustwb/aerodynamic_model.hpp"
#include "gustwb/modal_projection.hpp"

namespace gustwb {

class IndicialStrip final : public AerodynamicModel, public dynamics::LinearAerodynamics {
 public:
  static ParamSchema schema();
  IndicialStrip(const ParamSet& params, const PluginContext& context);

  void bind(const StructuralModel& structure, const std::vector<Mode>& modes,
            const GustProfile& gust) override;
  void initialize() override;
  void beginStep(double t_next, double dt, double phi) override;
  void subiterate(const MotionState& state, AeroLoads& loads) override;
  void endStep() override;
  std::string saveState() const override;
  void restoreState(const std::string& bytes) override;

  double liftSlope() const override { return d_.cl_alpha; }
  dynamics::HarmonicLoads harmonicLoads(double omega) const override;

 private:
  // The lag states of one input through one indicial function.
  struct Lag {
    double input = 0.0;         // the input at t^n [rad]
    std::array<double, 2> x{};  // the exponentials' states at t^n
  };
  double advance(const Lag& lag, double input, const std::array<double, 2>& A,
                 const std::array<double, 2>& b, std::array<double, 2>& x_next) const;

  ReferenceCondition reference_;
  LiftDerivatives d_;
  double beta2_ = 1.0;  // the time scaling [-]
  double lead_ = 0.0;   // how far the leading edge is ahead of the moment point [c]
  ModalProjection projection_;
  const GustProfile* gust_ = nullptr;
  bool frozen_gust_ = true;
  double t_next_ = 0.0, ds_ = 0.0;  // [c/V], the step in scaled semichords
  bool cruise_ = false;             // the loop's call at t = 0
  Lag motion_, gust_lag_;           // committed at t^n
  Lag motion_next_, gust_next_;     // the current subiteration's, for t^(n+1)
};

}  // namespace gustwb
