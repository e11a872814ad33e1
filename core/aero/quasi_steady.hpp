// The quasi-steady aerodynamic model (Eqs. 7-8): the lift follows the angle of attack at once,
// with no lag in its build-up. At the reference (moment) point:
//
//   d_alpha = theta + (w_g - z_dot) / V        (pitch angle, gust, plunge rate)
//   dCL = CL_alpha d_alpha,   dCm = Cm_alpha d_alpha + Cm_q (theta_dot c / 2V)
//
// The incremental lift q S dCL acts at the reference point, the moment q S c dCm about it; the
// generalized forces are their projection on the modes (F_i = phi_i . f + r_i . m). With
// plunge alone this is Eq. 7: M z'' = q S CL_alpha (w - z') / V.
#pragma once

#include "aero/lift_derivatives.hpp"
#include "dynamics/frequency_response.hpp"
#include "gustwb/aerodynamic_model.hpp"
#include "gustwb/modal_projection.hpp"

namespace gustwb {

class QuasiSteady final : public AerodynamicModel, public dynamics::LinearAerodynamics {
 public:
  static ParamSchema schema();
  QuasiSteady(const ParamSet& params, const PluginContext& context);

  void bind(const StructuralModel& structure, const std::vector<Mode>& modes,
            const GustProfile& gust) override;
  void initialize() override {}
  void beginStep(double t_next, double dt, double phi) override;
  void subiterate(const MotionState& state, AeroLoads& loads) override;
  void endStep() override {}

  // The loads as linear functions of q, q' and w_g (frequency_response.hpp), after bind: the
  // same model, for the frequency domain.
  dynamics::LinearLoads linearize() const;
  double liftSlope() const override { return d_.cl_alpha; }
  dynamics::HarmonicLoads harmonicLoads(double omega) const override {
    return dynamics::atFrequency(linearize(), omega);
  }

 private:
  ReferenceCondition reference_;
  LiftDerivatives d_;
  ModalProjection projection_;
  const GustProfile* gust_ = nullptr;
  double t_next_ = 0.0;  // [c/V]
};

}  // namespace gustwb
