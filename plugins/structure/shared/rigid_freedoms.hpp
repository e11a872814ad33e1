// The rigid-body freedoms a structural plugin with elastic modes puts ahead of them (Eq. 5,
// i = 1, 2): none, plunge (q_1 = z of the centre of gravity [m], M_1 = the aircraft's mass), or
// plunge and pitch about the centre of gravity (q_2 = theta [rad], M_2 = I_yy), with their keys
// and the checks between them. Header-only: each plugin compiles its own copy.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gustwb/params.hpp"
#include "gustwb/structural_model.hpp"

namespace gustwb::structure {

class RigidFreedoms {
 public:
  static void declare(ParamSchema& s) {
    s.choice("rigid")
        .oneOf({"none", "plunge", "plunge_pitch"})
        .required()
        .doc("Rigid-body freedoms ahead of the elastic modes");
    s.real("mass_kg").unit("kg").optional().above(0.0).doc(
        "Aircraft mass (required with rigid: plunge or plunge_pitch)");
    s.real("iyy_kg_m2")
        .unit("kg m^2")
        .optional()
        .above(0.0)
        .doc("Pitching moment of inertia about the centre of gravity (required with plunge_pitch)");
    s.realList("cg_m").unit("m").size(3).optional().doc(
        "Centre of gravity, body frame (required with plunge_pitch)");
  }

  explicit RigidFreedoms(const ParamSet& p) {
    const std::string& rigid = p.string("rigid");
    if (rigid != "none") {
      if (!p.has("mass_kg")) p.fail("mass_kg", "missing required key with rigid: " + rigid);
      modes_.push_back({"plunge", ModeKind::Plunge, p.real("mass_kg"), "kg", "m", 0, 0});
    }
    if (rigid == "plunge_pitch") {
      if (!p.has("iyy_kg_m2")) p.fail("iyy_kg_m2", "missing required key with rigid: " + rigid);
      if (!p.has("cg_m")) p.fail("cg_m", "missing required key with rigid: " + rigid);
      modes_.push_back({"pitch", ModeKind::Pitch, p.real("iyy_kg_m2"), "kg m^2", "rad", 0, 0});
      const auto& cg = p.realList("cg_m");
      cg_ = Eigen::Vector3d(cg[0], cg[1], cg[2]);
    }
  }

  const std::vector<Mode>& modes() const { return modes_; }
  std::size_t count() const { return modes_.size(); }

  // The rigid modes' rows of a shapes() answer: out[i * points.size() + k], i < count().
  void shapes(std::span<const Eigen::Vector3d> points, std::span<ModeSample> out) const {
    const std::size_t n = points.size();
    if (count() > 0)
      for (std::size_t k = 0; k < n; ++k) out[k] = rigidPlungeShape();
    if (count() > 1)
      for (std::size_t k = 0; k < n; ++k) out[n + k] = rigidPitchShape(points[k], cg_);
  }

 private:
  std::vector<Mode> modes_;
  Eigen::Vector3d cg_ = Eigen::Vector3d::Zero();
};

}  // namespace gustwb::structure
