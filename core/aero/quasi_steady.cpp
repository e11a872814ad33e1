#include "aero/quasi_steady.hpp"

namespace gustwb {

ParamSchema QuasiSteady::schema() {
  ParamSchema s;
  s.real("cl_alpha_per_rad")
      .unit("1/rad")
      .required()
      .above(0.0)
      .doc("Lift-curve slope CL_alpha (Eq. 7), from a steady computation or the wind tunnel");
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
      "Cruise drag coefficient (reported; the quasi-steady model has no drag increment)");
  return s;
}

QuasiSteady::QuasiSteady(const ParamSet& p, const PluginContext& context)
    : reference_(*context.reference),
      cl_alpha_(p.real("cl_alpha_per_rad")),
      cl_0_(p.real("cl_0")),
      cm_alpha_(p.real("cm_alpha_per_rad")),
      cm_q_(p.real("cm_q_per_rad")),
      cm_0_(p.real("cm_0")),
      cd_0_(p.real("cd_0")) {}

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
  const double d_cl = cl_alpha_ * d_alpha;
  const double d_cm = cm_alpha_ * d_alpha + cm_q_ * theta_dot * c / (2.0 * V);
  const Eigen::Vector3d force(0.0, 0.0, qS * d_cl);       // lift, along +z [N]
  const Eigen::Vector3d moment(0.0, qS * c * d_cm, 0.0);  // nose-up about +y [N m]
  loads.generalized_force.resize(projection_.modes());
  projection_.project({&force, 1}, {&moment, 1}, loads.generalized_force);
  loads.cl = cl_0_ + d_cl;
  loads.cm = cm_0_ + d_cm;
  loads.cd = cd_0_;
}

dynamics::LinearLoads QuasiSteady::linearize() const {
  // d_alpha = P_theta . q + w_g / V - P_z . q' / V (P_z, P_theta: the modes' plunge and pitch
  // at the moment point); f_z = qS dCL, m_y = qS c dCm; F = P_z f_z + P_theta m_y.
  const std::size_t n = projection_.modes();
  const double V = reference_.velocity, c = reference_.chord;
  const double qS = reference_.dynamicPressure() * reference_.area;  // [N]
  Eigen::VectorXd P_z(n), P_theta(n);
  std::vector<double> unit(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    unit[i] = 1.0;
    P_z(Eigen::Index(i)) = projection_.displacement(0, unit).z();
    P_theta(Eigen::Index(i)) = projection_.rotation(0, unit).y();
    unit[i] = 0.0;
  }
  const Eigen::RowVectorXd alpha_q = P_theta.transpose(), alpha_qdot = -P_z.transpose() / V;
  const Eigen::RowVectorXd theta_dot_term = cm_q_ * c / (2.0 * V) * P_theta.transpose();
  dynamics::LinearLoads L;
  L.cl_q = cl_alpha_ * alpha_q;
  L.cl_qdot = cl_alpha_ * alpha_qdot;
  L.cl_w = cl_alpha_;
  L.cm_q = cm_alpha_ * alpha_q;
  L.cm_qdot = cm_alpha_ * alpha_qdot + theta_dot_term;
  L.cm_w = cm_alpha_;
  L.A_q = qS * (P_z * L.cl_q + c * P_theta * L.cm_q);
  L.A_qdot = qS * (P_z * L.cl_qdot + c * P_theta * L.cm_qdot);
  L.b = qS * (P_z * L.cl_w + c * P_theta * L.cm_w);
  return L;
}

}  // namespace gustwb
