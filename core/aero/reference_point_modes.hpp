// Each mode's plunge and pitch at the moment point, per unit q_i: the rows that turn the modal
// state into the angle of attack of the quasi-steady and strip models (theta = P_theta . q,
// z' = P_z . q').
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gustwb/modal_projection.hpp"

namespace gustwb {

struct ReferencePointModes {
  Eigen::VectorXd P_z;      // displacement along z [m per unit q_i]
  Eigen::VectorXd P_theta;  // rotation about y, nose up [rad per unit q_i]
};

// projection: of the modes at one point, the moment point (its point 0).
inline ReferencePointModes referencePointModes(const ModalProjection& projection) {
  const std::size_t n = projection.modes();
  ReferencePointModes r{Eigen::VectorXd(n), Eigen::VectorXd(n)};
  std::vector<double> unit(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    unit[i] = 1.0;
    r.P_z(Eigen::Index(i)) = projection.displacement(0, unit).z();
    r.P_theta(Eigen::Index(i)) = projection.rotation(0, unit).y();
    unit[i] = 0.0;
  }
  return r;
}

}  // namespace gustwb
