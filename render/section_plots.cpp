#include "render/section_plots.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "gustwb/error.hpp"
#include "render/line_plot.hpp"

namespace gustwb::render {

namespace {

// Per station (eta as written), per side: (x/c, Cp). Columns named in the header; the side is the
// last column ("upper" or "lower").
using Cuts = std::map<std::string,
                      std::map<std::string, std::pair<std::vector<double>, std::vector<double>>>>;

Cuts readCuts(const std::filesystem::path& file) {
  Cuts out;
  std::ifstream in(file);
  if (!in) return out;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  }
  auto column = [&](const std::string& name) {
    for (std::size_t n = 0; n < header.size(); ++n)
      if (header[n] == name) return n;
    throw Error(fmt::format("{}: no column '{}' in its header", file.string(), name));
  };
  const std::size_t eta = column("eta"), x = column("x/c"), cp = column("Cp"),
                    side = column("side");
  for (long number = 2; std::getline(in, line); ++number) {
    std::vector<std::string> f;
    std::istringstream r(line);
    for (std::string c; std::getline(r, c, ',');) f.push_back(c);
    if (f.size() != header.size())
      throw Error(fmt::format("{}:{}: expected {} columns, found {}", file.string(), number,
                              header.size(), f.size()));
    auto& s = out[f[eta]][f[side]];
    s.first.push_back(std::stod(f[x]));
    s.second.push_back(std::stod(f[cp]));
  }
  return out;
}

}  // namespace

std::vector<std::filesystem::path> writeSectionPlots(const std::filesystem::path& run_dir,
                                                     const std::string& case_name) {
  std::vector<std::filesystem::path> written;
  const Cuts computed = readCuts(run_dir / "sections.csv");
  if (computed.empty()) return written;
  const Cuts measured = readCuts(run_dir / "sections_measured.csv");
  const std::filesystem::path folder = run_dir / "plots";
  std::filesystem::create_directories(folder);
  for (const auto& [eta, sides] : computed) {
    LinePlot plot;
    plot.title = fmt::format("{}: Cp at eta = {}", case_name, eta);
    plot.x_label = "x/c";
    plot.y_label = "Cp";
    plot.reverse_y = true;
    std::size_t colour = 0;
    for (const char* side : {"upper", "lower"}) {
      const auto it = sides.find(side);
      if (it == sides.end()) continue;
      Series s;
      s.name = fmt::format("computed, {} surface", side);
      s.x = it->second.first;
      s.y = it->second.second;
      s.colour = seriesColour(colour++);
      plot.series.push_back(std::move(s));
    }
    if (const auto m = measured.find(eta); m != measured.end())
      for (const char* side : {"upper", "lower"}) {
        const auto it = m->second.find(side);
        if (it == m->second.end()) continue;
        Series s;
        s.name = fmt::format("measured, {} surface", side);
        s.x = it->second.first;
        s.y = it->second.second;
        s.colour = seriesColour(colour++);
        s.markers = true;
        plot.series.push_back(std::move(s));
      }
    // A 2D section has its one station at eta 0: plots/cp.png.
    const bool section_2d = computed.size() == 1 && eta == "0.0000";
    if (section_2d) plot.title = fmt::format("{}: Cp", case_name);
    const auto png =
        folder / (section_2d ? std::string("cp.png") : fmt::format("cp_eta_{}.png", eta));
    writeLinePlot(plot, png);
    written.push_back(png);
  }
  return written;
}

}  // namespace gustwb::render
