// Whether the time steps can see the gust: a step that strides over a discrete gust ran to the
// end with dn = 0 and no word (issue 21). For a continuous gust whose shortest rise and fall
// (GustExtent::feature_length: a 1-cos pulse, a harmonic's or a turbulence's shortest
// wavelength; else its whole extent) is L [c], crossed in L / dt steps (dt [c/V]):
//
//   fewer than 4 steps    refused: its peak falls between steps
//   fewer than 20 steps   a warning: its peak is underestimated (1-cos sampled at 20 points a
//                         length misses its peak by at most 1 - cos(pi / 20) / 2 ~ 0.6 %)
//
// and a gust that begins after the run's last step is a warning. Sharp-edged gusts, and endless
// ones that state no feature length, are not checked.
#pragma once

#include <memory>
#include <string>

#include <spdlog/logger.h>

#include "case/workflow.hpp"
#include "gustwb/gust_profile.hpp"

namespace gustwb {

inline constexpr double kGustStepsRefused = 4.0;
inline constexpr double kGustStepsWarned = 20.0;

// Throws gustwb::Error placed at time.dt; warns in log.
void checkGustInTime(const GustExtent& gust, const std::string& gust_name, const Workflow& wf,
                     const std::shared_ptr<spdlog::logger>& log);

}  // namespace gustwb
