#include "coupling/turbulence_response.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "dynamics/frequency_response.hpp"
#include "dynamics/welch_psd.hpp"
#include "gustwb/error.hpp"
#include "io/atomic_file.hpp"
#include "io/history_table.hpp"

namespace gustwb {
namespace {

constexpr double kSettleFraction = 0.1;  // the start of the record left out
constexpr std::size_t kWelchSegments = 8;
constexpr int kFrequencyPoints = 20000;  // log-spaced over the band

// "dn [g]" -> {"dn", "g"}; "CL" -> {"CL", "-"}.
std::pair<std::string, std::string> splitUnit(const std::string& column) {
  const auto open = column.find(" [");
  if (open == std::string::npos || column.back() != ']') return {column, "-"};
  return {column.substr(0, open), column.substr(open + 2, column.size() - open - 3)};
}

std::string psdUnit(const std::string& unit) {
  return unit == "-" ? "1/Hz" : fmt::format("{}^2/Hz", unit);
}

// What a history column is, for the frequency domain: a load, a load factor or a coordinate.
struct Quantity {
  std::string column;
  enum class Kind { Dn, Cl, Cm, Theta, Q, Extra } kind;
  int mode = -1;
};

std::complex<double> transfer(const Quantity& y, const dynamics::HarmonicResponse& r, int pitch) {
  switch (y.kind) {
    case Quantity::Kind::Dn:
      return r.dn;
    case Quantity::Kind::Cl:
      return r.cl;
    case Quantity::Kind::Cm:
      return r.cm;
    case Quantity::Kind::Theta:
      return r.q(pitch) * (180.0 / std::numbers::pi);
    case Quantity::Kind::Q:
      return r.q(y.mode);
    case Quantity::Kind::Extra:
      break;
  }
  return 0.0;
}

double rms(std::span<const double> x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= double(x.size());
  double s = 0.0;
  for (double v : x) s += (v - mean) * (v - mean);
  return std::sqrt(s / double(x.size()));
}

}  // namespace

std::vector<TurbulenceStatistic> writeTurbulenceResponse(
    const Workflow& wf, const GustProfile& gust, const std::vector<Mode>& modes,
    const std::vector<TurbulenceRun>& runs, const std::filesystem::path& run_dir,
    const std::shared_ptr<spdlog::logger>& log) {
  const std::optional<GustSpectrum> spectrum = gust.spectrum();
  if (!spectrum) throw Error("writeTurbulenceResponse: the gust has no spectrum");
  const ReferenceCondition& ref = wf.reference;
  const double V = ref.velocity, c = ref.chord;
  const double sigma_w = spectrum->sigma * V;  // [m/s]
  // Phi_w per rad/s at omega [m^2/s^2 / (rad/s)]: Phi(omega) d omega = phi(k) V^2 dk, k = omega c /
  // V.
  auto Phi_omega = [&](double omega) { return spectrum->phi(omega * c / V) * V * c; };

  int plunge = -1, pitch = -1;
  std::vector<Quantity> quantities;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    if (modes[i].kind == ModeKind::Plunge && plunge < 0) plunge = int(i);
    if (modes[i].kind == ModeKind::Pitch && pitch < 0) pitch = int(i);
  }
  if (plunge >= 0) quantities.push_back({"dn [g]", Quantity::Kind::Dn});
  quantities.push_back({"CL", Quantity::Kind::Cl});
  quantities.push_back({"Cm", Quantity::Kind::Cm});
  if (pitch >= 0) quantities.push_back({"theta [deg]", Quantity::Kind::Theta});
  for (std::size_t i = 0; i < modes.size(); ++i)
    if (modes[i].kind == ModeKind::Elastic)
      quantities.push_back(
          {fmt::format("q{} [{}]", i + 1, modes[i].q_unit), Quantity::Kind::Q, int(i)});

  const GustExtent extent = gust.extent();
  std::vector<TurbulenceStatistic> statistics;
  std::vector<std::string> psd_columns;
  std::vector<std::vector<double>> psd_data;
  std::vector<double> frequencies;
  for (const TurbulenceRun& run : runs) {
    const io::HistoryTable h = io::HistoryTable::read(run.history);
    const auto t = h.column("t [c/V]");
    const auto t_s = h.column("t [s]");
    const double end = std::min(extent.s_end, t.empty() ? 0.0 : t.back());
    const double begin = extent.s_begin + kSettleFraction * (end - extent.s_begin);
    std::size_t r0 = 0, r1 = 0;
    while (r0 < t.size() && t[r0] < begin) ++r0;
    r1 = r0;
    while (r1 < t.size() && t[r1] <= end) ++r1;
    const std::size_t n = r1 - r0;
    const std::size_t segment = dynamics::welchSegment(n, kWelchSegments);
    if (n < 64 || segment == 0) {
      log->warn(
          "continuous turbulence: {} has {} steps inside the turbulence after its first {:.0f} "
          "%, too few for statistics (fly a longer record or more steps)",
          run.history.filename().string(), n, 100.0 * kSettleFraction);
      continue;
    }
    const double dt_s = (t_s[r1 - 1] - t_s[r0]) / double(n - 1);
    std::vector<Quantity> present = quantities;
    if (run.aerodynamics)
      for (const auto& name : run.aerodynamics->extraLoadNames())
        present.push_back({name, Quantity::Kind::Extra});
    // The frequency domain, for a model whose loads are linear in the motion and the gust.
    const auto* linear = dynamic_cast<const dynamics::LinearAerodynamics*>(run.aerodynamics);
    auto responseAt = [&](double omega) {
      return dynamics::harmonicResponse(modes, linear->harmonicLoads(omega), V, ref.g, plunge,
                                        omega);
    };
    std::vector<double> omegas;
    std::vector<dynamics::HarmonicResponse> responses;
    if (linear) {
      const double w0 = spectrum->k_min * V / c, w1 = spectrum->k_max * V / c;
      for (int k = 0; k < kFrequencyPoints; ++k) {
        omegas.push_back(w0 * std::pow(w1 / w0, double(k) / double(kFrequencyPoints - 1)));
        responses.push_back(responseAt(omegas.back()));
      }
    }
    // w_g first, against the spectrum.
    {
      const auto w = h.column("w_g [m/s]").subspan(r0, n);
      const auto psd = dynamics::welch(w, dt_s, segment);
      if (frequencies.empty()) {
        frequencies = psd.frequency;
        std::vector<double> target(psd.frequency.size()), k(psd.frequency.size());
        for (std::size_t m = 0; m < k.size(); ++m) {
          const double omega = 2.0 * std::numbers::pi * psd.frequency[m];
          k[m] = omega * c / V;
          const bool inside = k[m] >= spectrum->k_min && k[m] <= spectrum->k_max;
          target[m] = inside ? 2.0 * std::numbers::pi * Phi_omega(omega) : 0.0;
        }
        psd_columns.push_back("k [rad/c]");
        psd_data.push_back(k);
        psd_columns.push_back("w_g von Karman [m^2/s^2/Hz]");
        psd_data.push_back(target);
      }
      if (psd.frequency == frequencies) {
        psd_columns.push_back(fmt::format("{} w_g [m^2/s^2/Hz]", run.model));
        psd_data.push_back(psd.density);
      }
      statistics.push_back({run.model, "w_g [m/s]", rms(w), 0.0, sigma_w, std::nullopt});
    }
    // The frequency response at the PSD's frequencies inside the band, once for every quantity.
    std::vector<std::optional<dynamics::HarmonicResponse>> at_psd(frequencies.size());
    if (linear)
      for (std::size_t m = 0; m < frequencies.size(); ++m) {
        const double omega = 2.0 * std::numbers::pi * frequencies[m];
        const double k = omega * c / V;
        if (k >= spectrum->k_min && k <= spectrum->k_max) at_psd[m] = responseAt(omega);
      }
    for (const Quantity& y : present) {
      if (!h.has(y.column)) continue;
      const auto x = h.column(y.column).subspan(r0, n);
      TurbulenceStatistic s{run.model, y.column, rms(x), 0.0, std::nullopt, std::nullopt};
      const auto [name, unit] = splitUnit(y.column);
      const auto psd = dynamics::welch(x, dt_s, segment);
      // N0 from the PSD's moments: a finite difference of the history would take the top of
      // the band down (by sin(omega dt) / (omega dt)).
      double p0 = 0.0, p2 = 0.0;
      for (std::size_t m = 0; m < psd.frequency.size(); ++m) {
        p0 += psd.density[m];
        p2 += psd.frequency[m] * psd.frequency[m] * psd.density[m];
      }
      s.N0 = p0 > 0.0 ? std::sqrt(p2 / p0) : 0.0;
      if (psd.frequency == frequencies) {
        psd_columns.push_back(fmt::format("{} {} [{}]", run.model, name, psdUnit(unit)));
        psd_data.push_back(psd.density);
      }
      if (!responses.empty() && y.kind != Quantity::Kind::Extra) {
        // sigma^2 = int |H|^2 Phi d omega, trapezoids in omega over the band.
        double m0 = 0.0, m2 = 0.0;
        for (std::size_t k = 0; k + 1 < omegas.size(); ++k) {
          const double a = std::norm(transfer(y, responses[k], pitch)) * Phi_omega(omegas[k]);
          const double b =
              std::norm(transfer(y, responses[k + 1], pitch)) * Phi_omega(omegas[k + 1]);
          const double d = omegas[k + 1] - omegas[k];
          m0 += 0.5 * (a + b) * d;
          m2 += 0.5 * (a * omegas[k] * omegas[k] + b * omegas[k + 1] * omegas[k + 1]) * d;
        }
        s.sigma_frequency_domain = std::sqrt(m0);
        s.N0_frequency_domain = m0 > 0.0 ? std::sqrt(m2 / m0) / (2.0 * std::numbers::pi) : 0.0;
        if (psd.frequency == frequencies) {
          std::vector<double> fd(frequencies.size(), 0.0);
          for (std::size_t m = 0; m < fd.size(); ++m) {
            if (!at_psd[m]) continue;
            const double omega = 2.0 * std::numbers::pi * frequencies[m];
            fd[m] = std::norm(transfer(y, *at_psd[m], pitch)) * 2.0 * std::numbers::pi *
                    Phi_omega(omega);
          }
          psd_columns.push_back(
              fmt::format("{} {} frequency domain [{}]", run.model, name, psdUnit(unit)));
          psd_data.push_back(fd);
        }
      }
      statistics.push_back(s);
    }
    log->info(
        "continuous turbulence ({}): {} steps of {:.4g} s from t = {:.5g} c/V, Welch PSDs of {} "
        "segments of {}",
        run.model, n, dt_s, t[r0], (n / (segment / 2)) - 1, segment);
  }

  // The columns: turbulence_response.hpp. With the gust's design condition, the limit
  // turbulence intensity U_sigma [m/s TAS] and each load's limit increment U_sigma A-bar
  // (CS-25.341(b)(1), A-bar of the time domain) close each row; empty without.
  const double U_sigma = spectrum->design_sigma * V;  // [m/s]
  auto limit = [&](const TurbulenceStatistic& s) {
    if (!(U_sigma > 0.0)) return std::string(",,\n");
    if (s.quantity == "w_g [m/s]") return fmt::format(",{:.9g},\n", U_sigma);
    return fmt::format(",{:.9g},{:.9g}\n", U_sigma, U_sigma * s.sigma / sigma_w);
  };
  if (U_sigma > 0.0)
    log->info("  limit loads P_1g +- U_sigma A-bar with U_sigma = {:.5g} m/s TAS (CS-25.341(b))",
              U_sigma);
  std::string table =
      "model,quantity,sigma,A_bar,N0 [Hz],sigma frequency domain,A_bar frequency domain,"
      "N0 frequency domain [Hz],difference [%],U_sigma [m/s],U_sigma A_bar\n";
  for (const auto& s : statistics) {
    const auto [name, unit] = splitUnit(s.quantity);
    if (s.quantity == "w_g [m/s]") {
      table += fmt::format("{},{},{:.9g},{:.9g},,{:.9g},1,,{:.4g}", s.model, s.quantity, s.sigma,
                           s.sigma / sigma_w, sigma_w, 100.0 * (s.sigma / sigma_w - 1.0)) +
               limit(s);
      log->info("  w_g: sigma = {:.5g} m/s (the spectrum's {:.5g} m/s)", s.sigma, sigma_w);
      continue;
    }
    if (s.sigma_frequency_domain) {
      const double diff = 100.0 * (s.sigma / *s.sigma_frequency_domain - 1.0);
      table += fmt::format("{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.4g}", s.model,
                           s.quantity, s.sigma, s.sigma / sigma_w, s.N0, *s.sigma_frequency_domain,
                           *s.sigma_frequency_domain / sigma_w, *s.N0_frequency_domain, diff) +
               limit(s);
      log->info(
          "  {}: sigma = {:.5g} {}, A-bar = {:.5g} per m/s, N0 = {:.4g} Hz; frequency domain "
          "{:.5g} ({:+.2f} %), N0 {:.4g} Hz",
          name, s.sigma, unit, s.sigma / sigma_w, s.N0, *s.sigma_frequency_domain, diff,
          *s.N0_frequency_domain);
    } else {
      table += fmt::format("{},{},{:.9g},{:.9g},{:.9g},,,,", s.model, s.quantity, s.sigma,
                           s.sigma / sigma_w, s.N0) +
               limit(s);
      log->info("  {}: sigma = {:.5g} {}, A-bar = {:.5g} per m/s, N0 = {:.4g} Hz", name, s.sigma,
                unit, s.sigma / sigma_w, s.N0);
    }
  }
  io::writeFileAtomically(run_dir / "turbulence.csv", table, "the turbulence statistics");
  if (!frequencies.empty()) {
    std::string psd = "f [Hz]";
    for (const auto& col : psd_columns) psd += "," + col;
    psd += "\n";
    for (std::size_t m = 1; m < frequencies.size(); ++m) {
      psd += fmt::format("{:.9g}", frequencies[m]);
      for (const auto& col : psd_data) psd += fmt::format(",{:.9g}", col[m]);
      psd += "\n";
    }
    io::writeFileAtomically(run_dir / "spectra.csv", psd, "the turbulence spectra");
  }
  return statistics;
}

}  // namespace gustwb
