// After a run through continuous turbulence (a gust with a spectrum, gust_profile.hpp): the
// response statistics of CS-25.341(b) from the time history and, for a model whose loads are
// linear in the motion and the gust (quasi-steady, indicial strip: LinearAerodynamics), from the
// frequency domain, so that the two can be put side by side.
//
// For each quantity y of the history (dn, CL, Cm, theta, every elastic q_i, the model's extra
// loads): the rms sigma_y about its mean, A-bar = sigma_y / sigma_w (sigma_w the spectrum's
// target rms, m/s), and the characteristic frequency N0 = sigma_y' / (2 pi sigma_y) [Hz] (in
// the time domain from the moments of the history's Welch PSD, int f^2 P df / int P df). The
// time-domain record is the part of the history inside the turbulence, less its first 10 %
// (the start transient). The frequency domain integrates |H_y|^2 Phi_w over the band the
// realisation holds (GustSpectrum::k_min .. k_max), so that both see the same turbulence.
//
// With the gust's design condition (GustSpectrum::design_sigma), each row also has U_sigma and the
// limit increment U_sigma A-bar of CS-25.341(b)(1).
//
// Files: turbulence.csv (a row a model and quantity) and spectra.csv (Welch PSDs of the time
// histories [unit^2/Hz] against f [Hz], the spectrum's Phi_w, and the frequency-domain PSDs).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "case/workflow.hpp"
#include "gustwb/aerodynamic_model.hpp"

namespace gustwb {

struct TurbulenceStatistic {
  std::string model;     // the aerodynamic model's name ("quasi_steady")
  std::string quantity;  // the history column ("dn [g]")
  double sigma = 0.0;    // time domain [unit]
  double N0 = 0.0;       // time domain [Hz]
  std::optional<double> sigma_frequency_domain, N0_frequency_domain;
};

// One run of the case: the model it ran with and its history file.
struct TurbulenceRun {
  std::string model;
  const AerodynamicModel* aerodynamics = nullptr;
  std::filesystem::path history;
};

// Writes RUN_DIR/turbulence.csv and RUN_DIR/spectra.csv (one block of columns a run) and
// returns the statistics. gust: the run's, with a spectrum.
std::vector<TurbulenceStatistic> writeTurbulenceResponse(
    const Workflow& workflow, const GustProfile& gust, const std::vector<Mode>& modes,
    const std::vector<TurbulenceRun>& runs, const std::filesystem::path& run_dir,
    const std::shared_ptr<spdlog::logger>& log);

}  // namespace gustwb
