// gustwb damping RUN_DIR --column NAME [--from T] [--to T] [--order M]: the frequencies and
// damping ratios in one column of a run's history (dynamics/matrix_pencil.hpp), for the
// aeroelastic modes of a flutter run or the short period of a gust response. Time is the
// history's t [s]; the window [from, to] in c/V (the t [c/V] column), at most 1500 rows of it
// (a longer window is taken every k-th row, and the header says so). Prints one row a mode:
// frequency [Hz], reduced frequency f c / V, damping ratio, amplitude, and the fit's residual.
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "dynamics/matrix_pencil.hpp"
#include "gustwb/error.hpp"
#include "io/history_table.hpp"
#include "io/run_directory.hpp"

namespace gustwb::app {

namespace {
constexpr std::size_t kPencilRows = 1500;
}  // namespace

int damping(const DampingOptions& options) {
  try {
    const std::filesystem::path file = options.run_dir / kHistoryFile;
    if (!std::filesystem::exists(file))
      throw Error(fmt::format("{}: not a gustwb run directory (it has no {})",
                              options.run_dir.string(), kHistoryFile));
    const io::HistoryTable table = io::HistoryTable::read(file);
    const auto t_cv = table.column("t [c/V]");
    const auto t_s = table.column("t [s]");
    const auto y = table.column(options.column);
    std::vector<double> window;
    double first = 0.0, last = 0.0;
    for (std::size_t k = 0; k < table.rows(); ++k) {
      if (options.from && t_cv[k] < *options.from - 1e-12) continue;
      if (options.to && t_cv[k] > *options.to + 1e-12) continue;
      if (window.empty()) first = t_s[k];
      last = t_s[k];
      window.push_back(y[k]);
    }
    if (window.size() < 8)
      throw Error(fmt::format("{}: {} rows of '{}' in the window; at least 8 are needed",
                              file.string(), window.size(), options.column));
    const double dt = (last - first) / double(window.size() - 1);
    // The rows must be evenly spaced in time (history_every and dt constant).
    std::size_t k0 = 0;
    while (options.from && t_cv[k0] < *options.from - 1e-12) ++k0;
    for (std::size_t k = 1; k < window.size(); ++k)
      if (std::abs(t_s[k0 + k] - t_s[k0 + k - 1] - dt) > 1e-6 * dt)
        throw Error(
            fmt::format("{}: the rows are not evenly spaced in time near t = {} s (a "
                        "resumed run with another dt?)",
                        file.string(), t_s[k0 + k]));
    const double seconds_per_cv = (t_s.back() - t_s.front()) / (t_cv.back() - t_cv.front());
    // The pencil's SVD grows as N^3: a long record is taken every stride-th row (at most
    // kPencilRows), which the header says; content above the new Nyquist frequency would alias.
    const std::size_t stride = (window.size() + kPencilRows - 1) / kPencilRows;
    std::vector<double> taken;
    for (std::size_t k = 0; k < window.size(); k += stride) taken.push_back(window[k]);
    const auto fit = dynamics::matrixPencil(taken, dt * double(stride), options.order);
    std::cout << fmt::format(
        "{} of {}: {} rows{}, t = {:.6g} to {:.6g} s, {} poles, residual {:.3e}\n", options.column,
        file.string(), taken.size(),
        stride > 1 ? fmt::format(" (every {}th of {}; Nyquist {:.6g} Hz)", stride, window.size(),
                                 0.5 / (dt * double(stride)))
                   : std::string(),
        first, last, fit.order, fit.residual);
    std::cout << "mode  frequency [Hz]  f c/V        damping ratio  amplitude\n";
    for (std::size_t i = 0; i < fit.modes.size(); ++i) {
      const auto& m = fit.modes[i];
      std::cout << fmt::format("{:>4}  {:>14.6g}  {:>11.6g}  {:>13.6g}  {:.6g}\n", i + 1,
                               m.frequency, m.frequency * seconds_per_cv, m.damping, m.amplitude);
    }
    return kExitOk;
  } catch (const Error& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d << "\n";
    return kExitBadInput;
  }
}

}  // namespace gustwb::app
