// gustwb damping RUN_DIR --column NAME [--from T] [--to T] [--order M]: the frequencies and
// damping ratios in one column of a run's history (dynamics/history_damping.hpp), for the
// aeroelastic modes of a flutter run or the short period of a gust response. Time is the
// history's t [s]; the window [from, to] in c/V (the t [c/V] column), at most 1500 rows of it
// (a longer window is taken every k-th row, and the header says so). Prints one row a mode:
// frequency [Hz], reduced frequency f c / V, damping ratio, amplitude, and the fit's residual.
#include <iostream>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "dynamics/history_damping.hpp"
#include "gustwb/error.hpp"
#include "io/run_directory.hpp"

namespace gustwb::app {

int damping(const DampingOptions& options) {
  try {
    const std::filesystem::path file = options.run_dir / kHistoryFile;
    if (!std::filesystem::exists(file))
      throw Error(fmt::format("{}: not a gustwb run directory (it has no {})",
                              options.run_dir.string(), kHistoryFile));
    const auto d = dynamics::historyDamping(io::HistoryTable::read(file), options.column,
                                            options.from, options.to, options.order);
    std::cout << fmt::format(
        "{} of {}: {} rows{}, t = {:.6g} to {:.6g} s, {} poles, residual {:.3e}\n", options.column,
        file.string(), d.rows,
        d.stride > 1
            ? fmt::format(" (every {}th of {}; Nyquist {:.6g} Hz)", d.stride, d.window, 0.5 / d.dt)
            : std::string(),
        d.t_first, d.t_last, d.fit.order, d.fit.residual);
    std::cout << "mode  frequency [Hz]  f c/V        damping ratio  amplitude\n";
    for (std::size_t i = 0; i < d.fit.modes.size(); ++i) {
      const auto& m = d.fit.modes[i];
      std::cout << fmt::format("{:>4}  {:>14.6g}  {:>11.6g}  {:>13.6g}  {:.6g}\n", i + 1,
                               m.frequency, m.frequency * d.seconds_per_cv, m.damping, m.amplitude);
    }
    return kExitOk;
  } catch (const Error& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d << "\n";
    return kExitBadInput;
  }
}

}  // namespace gustwb::app
