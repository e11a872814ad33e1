#include "aero/lift_derivatives.hpp"

namespace gustwb {

void LiftDerivatives::addTo(ParamSchema& s, const std::string& cl_alpha_doc) {
  s.real("cl_alpha_per_rad").unit("1/rad").required().above(0.0).doc(cl_alpha_doc);
  s.real("cl_0").unit("-").required().doc(
      "Cruise lift coefficient; added to the reported CL, the forces are incremental");
  s.real("cm_alpha_per_rad")
      .unit("1/rad")
      .byDefault(0.0)
      .doc("Pitching-moment slope about the moment point, Cm_alpha");
  s.real("cm_q_per_rad")
      .unit("1/rad")
      .byDefault(0.0)
      .doc("Pitch-damping derivative Cm_q, per unit pitch rate theta_dot c / (2 V)");
  s.real("cm_0").unit("-").byDefault(0.0).doc("Cruise pitching-moment coefficient (reported)");
  s.real("cd_0").unit("-").byDefault(0.0).doc(
      "Cruise drag coefficient (reported; these models have no drag increment)");
}

LiftDerivatives LiftDerivatives::from(const ParamSet& p) {
  return {p.real("cl_alpha_per_rad"), p.real("cl_0"), p.real("cm_alpha_per_rad"),
          p.real("cm_q_per_rad"),     p.real("cm_0"), p.real("cd_0")};
}

}  // namespace gustwb
