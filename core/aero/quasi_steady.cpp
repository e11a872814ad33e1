#include "aero/quasi_steady.hpp"

#include "aero/reference_point_modes.hpp"

namespace gustwb {

ParamSchema QuasiSteady::schema() {
  ParamSchema s;
  LiftDerivatives::addTo(
      s, "Lift-curve slope CL_alpha (Eq. 7), from a steady computation or the wind tunnel");
  return s;
}

QuasiSteady::QuasiSteady(const ParamSet& p, const PluginContext& context)
    : reference_(*context.reference), d_(LiftDerivatives::from(p)) {}

void QuasiSteady::bind(const StructuralModel& structure, const std::vector<Mode>& modes,
                       const GustProfile& gust) {
  const Eigen::Vector3d point = reference_.moment_point;
  projection_ = ModalProjection(structure, modes.size(), {&point, 1});
  gust_ = &gust;
}

void QuasiSteady::beginStep(double t_next, double, double) {
  t_next_ = t_next;
}

void QuasiSteady::subiterate(const MotionState& state, AeroLoads& loads) {
  const double V = reference_.velocity;
  const double c = reference_.chord;
  const double qS = reference_.dynamicPressure() * reference_.area;  // [N]
  // At the reference point s = t* (gust_profile.hpp); w_g in units of V.
  const double w_g = gust_->velocityAt(t_next_).z();
  const double z_dot = projection_.displacement(0, state.qdot).z();  // [m/s]
  const double theta = projection_.rotation(0, state.q).y();         // [rad], nose up
  const double theta_dot = projection_.rotation(0, state.qdot).y();  // [rad/s]
  const double d_alpha = theta + w_g - z_dot / V;                    // [rad]
  const double d_cl = d_.cl_alpha * d_alpha;
  const double d_cm = d_.cm_alpha * d_alpha + d_.cm_q * theta_dot * c / (2.0 * V);
  const Eigen::Vector3d force(0.0, 0.0, qS * d_cl);       // lift, along +z [N]
  const Eigen::Vector3d moment(0.0, qS * c * d_cm, 0.0);  // nose-up about +y [N m]
  loads.generalized_force.resize(projection_.modes());
  projection_.project({&force, 1}, {&moment, 1}, loads.generalized_force);
  loads.cl = d_.cl_0 + d_cl;
  loads.cm = d_.cm_0 + d_cm;
  loads.cd = d_.cd_0;
}

dynamics::LinearLoads QuasiSteady::linearize() const {
  // d_alpha = P_theta . q + w_g / V - P_z . q' / V (P_z, P_theta: the modes' plunge and pitch
  // at the moment point); f_z = qS dCL, m_y = qS c dCm; F = P_z f_z + P_theta m_y.
  const double V = reference_.velocity, c = reference_.chord;
  const double qS = reference_.dynamicPressure() * reference_.area;  // [N]
  const auto [P_z, P_theta] = referencePointModes(projection_);
  const Eigen::RowVectorXd alpha_q = P_theta.transpose(), alpha_qdot = -P_z.transpose() / V;
  const Eigen::RowVectorXd theta_dot_term = d_.cm_q * c / (2.0 * V) * P_theta.transpose();
  dynamics::LinearLoads L;
  L.cl_q = d_.cl_alpha * alpha_q;
  L.cl_qdot = d_.cl_alpha * alpha_qdot;
  L.cl_w = d_.cl_alpha;
  L.cm_q = d_.cm_alpha * alpha_q;
  L.cm_qdot = d_.cm_alpha * alpha_qdot + theta_dot_term;
  L.cm_w = d_.cm_alpha;
  L.A_q = qS * (P_z * L.cl_q + c * P_theta * L.cm_q);
  L.A_qdot = qS * (P_z * L.cl_qdot + c * P_theta * L.cm_qdot);
  L.b = qS * (P_z * L.cl_w + c * P_theta * L.cm_w);
  return L;
}

}  // namespace gustwb
