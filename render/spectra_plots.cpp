#include "render/spectra_plots.hpp"

#include <cctype>
#include <map>

#include "io/history_table.hpp"
#include "render/line_plot.hpp"

namespace gustwb::render {
namespace {

// "quasi_steady dn frequency domain [g^2/Hz]" -> quantity "dn", legend "quasi_steady frequency
// domain", unit "g^2/Hz"; "w_g von Karman [m^2/s^2/Hz]" -> "w_g", "von Karman".
struct Column {
  std::string quantity, legend, unit;
};

Column parse(const std::string& name) {
  Column c;
  std::string body = name;
  if (const auto open = name.rfind(" ["); open != std::string::npos && name.back() == ']') {
    c.unit = name.substr(open + 2, name.size() - open - 3);
    body = name.substr(0, open);
  }
  if (body.rfind("w_g ", 0) == 0) {
    c.quantity = "w_g";
    c.legend = body.substr(4);
    return c;
  }
  const auto space = body.find(' ');
  const std::string model = body.substr(0, space);
  std::string rest = space == std::string::npos ? "" : body.substr(space + 1);
  const std::string fd = " frequency domain";
  const bool is_fd =
      rest.size() > fd.size() && rest.compare(rest.size() - fd.size(), fd.size(), fd) == 0;
  if (is_fd) rest.resize(rest.size() - fd.size());
  c.quantity = rest;
  c.legend = model + (is_fd ? fd : " time domain");
  return c;
}

}  // namespace

std::vector<std::filesystem::path> writeSpectraPlots(const std::filesystem::path& run_dir,
                                                     const std::string& case_name) {
  const auto file = run_dir / "spectra.csv";
  std::vector<std::filesystem::path> written;
  if (!std::filesystem::exists(file)) return written;
  const io::HistoryTable table = io::HistoryTable::read(file);
  const auto f = table.column("f [Hz]");
  std::map<std::string, LinePlot> plots;
  std::vector<std::string> order;
  for (const std::string& name : table.columns()) {
    if (name == "f [Hz]" || name == "k [rad/c]") continue;
    const Column c = parse(name);
    if (c.quantity.empty()) continue;
    auto [it, fresh] = plots.try_emplace(c.quantity);
    LinePlot& p = it->second;
    if (fresh) {
      order.push_back(c.quantity);
      p.title = case_name + ": PSD of " + c.quantity + " in continuous turbulence";
      p.x_label = "f [Hz]";
      p.y_label = "PSD of " + c.quantity + " [" + c.unit + "]";
      p.log_x = p.log_y = true;
    }
    Series s;
    s.name = c.legend;
    s.colour = seriesColour(p.series.size());
    const auto y = table.column(name);
    s.x.assign(f.begin(), f.end());
    s.y.assign(y.begin(), y.end());
    p.series.push_back(std::move(s));
  }
  std::filesystem::create_directories(run_dir / "plots");
  for (const std::string& q : order) {
    std::string stem = q;
    for (char& ch : stem)
      if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    const auto png = run_dir / "plots" / ("spectra_" + stem + ".png");
    writeLinePlot(plots[q], png);
    written.push_back(png);
  }
  return written;
}

}  // namespace gustwb::render
