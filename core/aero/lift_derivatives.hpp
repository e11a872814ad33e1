// The stability derivatives the lower rungs of the ladder share (the quasi-steady and the
// indicial strip models): the lift-curve slope and the cruise's coefficients, the pitching
// moment's slope and damping about the moment point, nondimensional, per radian.
#pragma once

#include "gustwb/params.hpp"

namespace gustwb {

struct LiftDerivatives {
  double cl_alpha = 0.0;  // CL_alpha [1/rad]
  double cl_0 = 0.0;      // cruise CL [-]
  double cm_alpha = 0.0;  // Cm_alpha about the moment point [1/rad]
  double cm_q = 0.0;      // Cm_q per unit theta_dot c / (2 V) [1/rad]
  double cm_0 = 0.0;      // cruise Cm [-]
  double cd_0 = 0.0;      // cruise CD [-]

  // The keys, into a model's schema; the lift slope documented as the model uses it.
  static void addTo(ParamSchema& schema, const std::string& cl_alpha_doc);
  static LiftDerivatives from(const ParamSet& params);
};

}  // namespace gustwb
