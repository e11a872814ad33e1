#include "aero/indicial_strip.hpp"

#include <cmath>

#include <fmt/format.h>

#include "aero/indicial_functions.hpp"
#include "aero/reference_point_modes.hpp"
#include "io/byte_stream.hpp"

namespace gustwb {

ParamSchema IndicialStrip::schema() {
  ParamSchema s;
  LiftDerivatives::addTo(
      s, "Lift-curve slope CL_alpha of the flow (the steady lift the indicial lift tends to)");
  s.real("leading_edge_x_m")
      .unit("m")
      .optional()
      .doc(
          "Body-x of the reference chord's leading edge, where a gust's entry starts Kuessner's "
          "function (default: a quarter chord ahead of the moment point)");
  s.choice("compressibility")
      .oneOf({"prandtl_glauert", "none"})
      .byDefault("prandtl_glauert")
      .doc(
          "prandtl_glauert: time in the indicial functions scaled by beta^2 = 1 - M^2; none: "
          "the incompressible functions");
  return s;
}

IndicialStrip::IndicialStrip(const ParamSet& p, const PluginContext& context)
    : reference_(*context.reference), d_(LiftDerivatives::from(p)) {
  const double M = reference_.mach;
  if (M >= 1.0)
    p.fail("compressibility",
           fmt::format("the indicial strip model is subsonic, the case is at M {:.4g}: use "
                       "quasi_steady or cfd",
                       M));
  if (p.string("compressibility") == "prandtl_glauert") beta2_ = 1.0 - M * M;
  const double c = reference_.chord;
  const double x_le =
      p.has("leading_edge_x_m") ? p.real("leading_edge_x_m") : reference_.moment_point.x() - c / 4;
  lead_ = (reference_.moment_point.x() - x_le) / c;
}

void IndicialStrip::bind(const StructuralModel& structure, const std::vector<Mode>& modes,
                         const GustProfile& gust) {
  const Eigen::Vector3d point = reference_.moment_point;
  projection_ = ModalProjection(structure, modes.size(), {&point, 1});
  gust_ = &gust;
  frozen_gust_ = gust.extent().frozen;
}

void IndicialStrip::initialize() {
  motion_ = motion_next_ = {};
  gust_lag_ = gust_next_ = {};
}

void IndicialStrip::beginStep(double t_next, double dt, double) {
  t_next_ = t_next;
  ds_ = 2.0 * beta2_ * dt;  // scaled semichords
  // The cruise (the loop's call at t = 0) is the equilibrium before any gust or motion: the
  // inputs are zero there, and whatever they are at the first step rises over that step.
  cruise_ = t_next == 0.0;
}

double IndicialStrip::advance(const Lag& lag, double input, const std::array<double, 2>& A,
                              const std::array<double, 2>& b, std::array<double, 2>& x_next) const {
  // x_j(s + ds) = e^{-b ds} x_j(s) + A_j (d input / ds) int_0^ds e^{-b (ds - u)} du, the input
  // linear over the step.
  double lagged = 0.0;
  for (int j = 0; j < 2; ++j) {
    const double e = std::exp(-b[j] * ds_);
    const double gain = ds_ > 0.0 ? (1.0 - e) / (b[j] * ds_) : 1.0;
    x_next[j] = e * lag.x[j] + A[j] * (input - lag.input) * gain;
    lagged += x_next[j];
  }
  return lagged;
}

void IndicialStrip::subiterate(const MotionState& state, AeroLoads& loads) {
  const double V = reference_.velocity, c = reference_.chord;
  const double qS = reference_.dynamicPressure() * reference_.area;  // [N]
  const double z_dot = projection_.displacement(0, state.qdot).z();  // [m/s]
  const double theta = projection_.rotation(0, state.q).y();         // [rad], nose up
  const double theta_dot = projection_.rotation(0, state.qdot).y();  // [rad/s]
  double alpha_m = theta - z_dot / V;                                // [rad]
  double w_le = 0.0;                                                 // [V_inf]
  if (cruise_) {
    motion_next_ = motion_;
    gust_next_ = gust_lag_;
    loads.generalized_force.assign(projection_.modes(), 0.0);
    loads.cl = d_.cl_0;
    loads.cm = d_.cm_0;
    loads.cd = d_.cd_0;
    return;
  }
  if (frozen_gust_)
    w_le = gust_->velocityAt(t_next_ + lead_).z();  // s at the leading edge: lead_ c ahead
  else
    alpha_m += gust_->velocityAt(t_next_).z();  // the whole field at once: an angle of attack
  motion_next_.input = alpha_m;
  gust_next_.input = w_le;
  const double lag_m = advance(motion_, alpha_m, aero::kWagner.A, aero::kWagner.b, motion_next_.x);
  const double lag_g = advance(gust_lag_, w_le, aero::kKuessner.A, aero::kKuessner.b, gust_next_.x);
  const double d_cl = d_.cl_alpha * (alpha_m - lag_m + w_le - lag_g);
  // The moment keeps the quasi-steady derivatives (the gust at the moment point).
  const double w_ref = frozen_gust_ ? gust_->velocityAt(t_next_).z() : 0.0;  // [V_inf]
  const double d_cm = d_.cm_alpha * (alpha_m + w_ref) + d_.cm_q * theta_dot * c / (2.0 * V);
  const Eigen::Vector3d force(0.0, 0.0, qS * d_cl);       // [N]
  const Eigen::Vector3d moment(0.0, qS * c * d_cm, 0.0);  // [N m]
  loads.generalized_force.resize(projection_.modes());
  projection_.project({&force, 1}, {&moment, 1}, loads.generalized_force);
  loads.cl = d_.cl_0 + d_cl;
  loads.cm = d_.cm_0 + d_cm;
  loads.cd = d_.cd_0;
}

void IndicialStrip::endStep() {
  motion_ = motion_next_;
  gust_lag_ = gust_next_;
}

std::string IndicialStrip::saveState() const {
  io::ByteWriter out;
  for (const Lag* lag : {&motion_, &gust_lag_}) {
    out.put<double>(lag->input);
    out.putDoubles(lag->x);
  }
  return out.bytes();
}

void IndicialStrip::restoreState(const std::string& bytes) {
  io::ByteReader in(bytes, "the indicial strip model's checkpoint");
  for (Lag* lag : {&motion_, &gust_lag_}) {
    lag->input = in.get<double>();
    const std::vector<double> x = in.getDoubles();
    if (x.size() != lag->x.size()) in.fail("another number of lag states");
    lag->x = {x[0], x[1]};
  }
  motion_next_ = motion_;
  gust_next_ = gust_lag_;
}

dynamics::HarmonicLoads IndicialStrip::harmonicLoads(double omega) const {
  // At omega: d/ds = i kappa, kappa = omega c / (2 beta^2 V); the gust at the leading edge
  // leads the moment point's by lead_ c: e^{i omega lead_ c / V}.
  using C = std::complex<double>;
  const double V = reference_.velocity, c = reference_.chord;
  const double qS = reference_.dynamicPressure() * reference_.area;
  const double kappa = omega * c / (2.0 * beta2_ * V);
  const C wagner = aero::kWagner.transfer(kappa), kuessner = aero::kKuessner.transfer(kappa);
  const C i_omega(0.0, omega);
  const auto [P_z, P_theta] = referencePointModes(projection_);
  const Eigen::RowVectorXcd alpha_q =
      P_theta.transpose().cast<C>() - i_omega * P_z.transpose().cast<C>() / V;
  dynamics::HarmonicLoads h;
  // A gust not frozen is an angle of attack: Wagner's function, no delay.
  const C gust = frozen_gust_ ? kuessner * std::exp(C(0.0, omega * lead_ * c / V)) : wagner;
  h.cl_q = d_.cl_alpha * wagner * alpha_q;
  h.cl_w = d_.cl_alpha * gust;
  h.cm_q =
      d_.cm_alpha * alpha_q + d_.cm_q * c / (2.0 * V) * i_omega * P_theta.transpose().cast<C>();
  h.cm_w = d_.cm_alpha;  // quasi-steady, the gust at the moment point
  h.A = qS * (P_z.cast<C>() * h.cl_q + c * P_theta.cast<C>() * h.cm_q);
  h.b = qS * (P_z.cast<C>() * h.cl_w + c * P_theta.cast<C>() * h.cm_w);
  return h;
}

}  // namespace gustwb
