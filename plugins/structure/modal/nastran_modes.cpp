#include "nastran_modes.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "gustwb/error.hpp"

namespace gustwb::modal {

namespace {

[[noreturn]] void fail(const std::string& label, std::size_t line, const std::string& message) {
  throw Error(label + ":" + std::to_string(line) + ": error: " + message);
}

std::string trim(std::string_view s) {
  constexpr const char* kSpace = " \t\r\n\v\f";  // what >> splits words at
  const auto a = s.find_first_not_of(kSpace);
  if (a == std::string_view::npos) return {};
  const auto b = s.find_last_not_of(kSpace);
  return std::string(s.substr(a, b - a + 1));
}

std::vector<std::string> words(std::string_view line) {
  std::istringstream in{std::string(line)};
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// A real as Nastran writes one: 1.5, -2.E3, 1.5D-3, and the exponent without its letter,
// 1.5-3 or 7.+2.
std::optional<double> nastranReal(std::string s) {
  s = trim(s);
  if (s.empty()) return std::nullopt;
  for (char& c : s)
    if (c == 'D' || c == 'd') c = 'E';
  if (s.find_first_of("Ee") == std::string::npos)
    for (std::size_t k = 1; k < s.size(); ++k)
      if ((s[k] == '+' || s[k] == '-') && s[k - 1] != 'E') {
        s.insert(k, "E");
        break;
      }
  if (s.front() == '+') s.erase(0, 1);
  double x = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

std::optional<long long> wholeNumber(const std::string& s) {
  const std::string t = trim(s);
  long long n = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), n);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size()) return std::nullopt;
  return n;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The GRID cards: id -> basic coordinates (model units).
std::map<long long, Eigen::Vector3d> gridPoints(const NastranText& bulk) {
  std::map<long long, Eigen::Vector3d> grids;
  const auto all = lines(bulk.text);
  for (std::size_t n = 0; n < all.size(); ++n) {
    const std::string& line = all[n];
    const std::size_t number = n + 1;
    const std::string head = trim(line.substr(0, std::min<std::size_t>(8, line.size())));
    std::string upper = head;
    std::transform(upper.begin(), upper.end(), upper.begin(), ::toupper);
    if (upper.rfind("INCLUDE", 0) == 0)
      fail(bulk.label, number,
           "INCLUDE is not followed: give the file that holds the GRID cards as bulk_data_file");
    std::vector<std::string> field;  // id, cp, x1, x2, x3, cd
    if (upper.rfind("GRID,", 0) == 0 ||
        (upper.rfind("GRID", 0) == 0 && line.find(',') != std::string::npos && upper != "GRID*")) {
      std::stringstream in(line);
      std::vector<std::string> f;
      for (std::string w; std::getline(in, w, ',');) f.push_back(w);
      f.erase(f.begin());
      field = f;
    } else if (upper == "GRID*") {
      const auto at = [&](const std::string& l, std::size_t a, std::size_t w) {
        return a < l.size() ? l.substr(a, w) : std::string();
      };
      if (n + 1 >= all.size() || all[n + 1].empty() || all[n + 1][0] != '*')
        fail(bulk.label, number, "a large-field GRID* needs its continuation line (starting '*')");
      const std::string& next = all[n + 1];
      field = {at(line, 8, 16),  at(line, 24, 16), at(line, 40, 16),
               at(line, 56, 16), at(next, 8, 16),  at(next, 24, 16)};
      ++n;
    } else if (upper == "GRID") {
      for (std::size_t a = 8; a < 56; a += 8)
        field.push_back(a < line.size() ? line.substr(a, 8) : std::string());
    } else {
      continue;
    }
    field.resize(6);
    const auto id = wholeNumber(field[0]);
    if (!id || *id <= 0)
      fail(bulk.label, number,
           "expected a GRID's id (a whole number > 0), found '" + trim(field[0]) + "'");
    for (const int k : {1, 5}) {
      const std::string system = trim(field[std::size_t(k)]);
      if (!system.empty() && wholeNumber(system) != 0LL)
        fail(bulk.label, number,
             "GRID " + std::to_string(*id) + ": " + (k == 1 ? "CP" : "CD") + " = " + system +
                 ": only the basic coordinate system (0 or blank) is read");
    }
    Eigen::Vector3d x;
    for (int k = 0; k < 3; ++k) {
      const std::string f = trim(field[std::size_t(2 + k)]);
      const auto v = f.empty() ? std::optional<double>(0.0) : nastranReal(f);
      if (!v)
        fail(bulk.label, number,
             "GRID " + std::to_string(*id) + ": expected X" + std::to_string(k + 1) +
                 " as a real number, found '" + f + "'");
      x[k] = *v;
    }
    if (!grids.emplace(*id, x).second)
      fail(bulk.label, number, "GRID " + std::to_string(*id) + " is given twice");
  }
  return grids;
}

struct PunchMode {
  long long number = 0;
  double lambda = 0.0;  // [rad^2/s^2]
  std::size_t line = 0;
  std::vector<long long> grids;
  std::vector<Eigen::Vector3d> translation;  // model units per unit q
};

std::vector<PunchMode> punchModes(const NastranText& punch) {
  std::vector<PunchMode> modes;
  bool expect_cont = false, after_scalar = false;  // after_scalar: its -CONT- may follow
  const auto all = lines(punch.text);
  for (std::size_t n = 0; n < all.size(); ++n) {
    const std::size_t number = n + 1;
    const std::string data = all[n].substr(0, std::min<std::size_t>(72, all[n].size()));
    const std::string t = trim(data);
    if (t.empty()) continue;
    if (t[0] == '$') {
      std::string upper = t;
      std::transform(upper.begin(), upper.end(), upper.begin(), ::toupper);
      if (upper.find("COMPLEX") != std::string::npos)
        fail(punch.label, number, "complex modes are not read (a SOL 103 punch has real ones)");
      if (upper.rfind("$EIGENVALUE", 0) == 0) {
        const auto eq = upper.find('='), mode = upper.find("MODE");
        const auto eq2 = mode == std::string::npos ? mode : upper.find('=', mode);
        const auto lambda = eq < mode ? nastranReal(t.substr(eq + 1, mode - eq - 1)) : std::nullopt;
        const auto k = eq2 != std::string::npos ? wholeNumber(words(t.substr(eq2 + 1)).empty()
                                                                  ? std::string()
                                                                  : words(t.substr(eq2 + 1))[0])
                                                : std::nullopt;
        if (!lambda || !k)
          fail(punch.label, number,
               "expected '$EIGENVALUE = <lambda> MODE = <k>', found '" + t + "'");
        if (expect_cont) fail(punch.label, number, "expected the -CONT- line of the grid above");
        modes.push_back({*k, *lambda, number, {}, {}});
      }
      continue;
    }
    const auto w = words(data);
    if (w[0] == "-CONT-") {
      if (!expect_cont && !after_scalar)
        fail(punch.label, number, "a -CONT- line without a grid line above it");
      expect_cont = after_scalar = false;
      continue;
    }
    if (expect_cont) fail(punch.label, number, "expected the -CONT- line of the grid above");
    after_scalar = false;
    if (w.size() >= 2 && w[1] == "S") {  // a scalar point: no place, no shape
      after_scalar = true;
      continue;
    }
    if (modes.empty())
      fail(punch.label, number, "a grid line before any '$EIGENVALUE = ... MODE = ...' header");
    if (w.size() < 5)
      fail(punch.label, number,
           "expected 'ID TYPE T1 T2 T3', found " + std::to_string(w.size()) + " fields");
    const auto id = wholeNumber(w[0]);
    if (!id || *id <= 0)
      fail(punch.label, number, "expected a grid id (a whole number > 0), found '" + w[0] + "'");
    if (w[1] != "G")
      fail(punch.label, number, "expected the point type G or S, found '" + w[1] + "'");
    Eigen::Vector3d d;
    for (int k = 0; k < 3; ++k) {
      const auto v = nastranReal(w[std::size_t(2 + k)]);
      if (!v)
        fail(punch.label, number,
             "expected T" + std::to_string(k + 1) + " as a real number, found '" +
                 w[std::size_t(2 + k)] + "'");
      d[k] = *v;
    }
    modes.back().grids.push_back(*id);
    modes.back().translation.push_back(d);
    expect_cont = true;
  }
  if (expect_cont)
    fail(punch.label, all.size(), "the file ends before the last grid's -CONT- line");
  return modes;
}

// The f06's REAL EIGENVALUES table: mode number -> (eigenvalue, generalized mass), with the line.
struct F06Row {
  double lambda = 0.0, generalized_mass = 0.0;
  std::size_t line = 0;
};
std::map<long long, F06Row> f06Eigenvalues(const NastranText& f06) {
  std::map<long long, F06Row> rows;
  const auto all = lines(f06.text);
  bool inside = false;
  for (std::size_t n = 0; n < all.size(); ++n) {
    if (all[n].find("R E A L   E I G E N V A L U E S") != std::string::npos) {
      inside = true;
      continue;
    }
    if (!inside) continue;
    const auto w = words(all[n]);
    if (w.size() != 7) {
      if (!rows.empty() && !w.empty() && !wholeNumber(w[0])) inside = false;
      continue;
    }
    const auto k = wholeNumber(w[0]);
    const auto lambda = nastranReal(w[2]), mass = nastranReal(w[5]);
    if (!k || !lambda || !mass) {
      if (!rows.empty()) inside = false;
      continue;
    }
    rows[*k] = {*lambda, *mass, n + 1};
  }
  if (rows.empty())
    throw Error(f06.label +
                ": error: no REAL EIGENVALUES table (rows 'MODE ORDER EIGENVALUE "
                "RADIANS CYCLES GENERALIZED-MASS GENERALIZED-STIFFNESS')");
  return rows;
}

}  // namespace

NastranModes parseNastranModes(const NastranText& punch, const NastranText& bulk,
                               const std::optional<NastranText>& f06, const NastranUnits& units,
                               double damping_ratio) {
  const auto grids = gridPoints(bulk);
  const auto modes = punchModes(punch);
  if (modes.empty())
    throw Error(punch.label +
                ": error: no mode (expected '$EIGENVALUE = <lambda> MODE = <k>' "
                "headers of a SOL 103 DISPLACEMENT(PUNCH))");
  if (modes.size() > kMaxModes)
    fail(punch.label, modes[kMaxModes].line, "more than " + std::to_string(kMaxModes) + " modes");
  NastranModes out;
  const PunchMode& first = modes.front();
  if (first.grids.size() < 3)
    fail(punch.label, first.line,
         "mode " + std::to_string(first.number) + " has " + std::to_string(first.grids.size()) +
             " grids; the spline needs at least three");
  if (first.grids.size() > kMaxPoints)
    fail(punch.label, first.line, "more than " + std::to_string(kMaxPoints) + " grids");
  for (std::size_t k = 0; k < first.grids.size(); ++k) {
    const auto g = grids.find(first.grids[k]);
    if (g == grids.end())
      fail(punch.label, first.line,
           "grid " + std::to_string(first.grids[k]) + " of mode " + std::to_string(first.number) +
               " has no GRID card in " + bulk.label);
    out.modes.points.push_back(units.length_m * g->second + units.shift_m);
  }
  std::map<long long, F06Row> table;
  if (f06)
    table = f06Eigenvalues(*f06);
  else
    out.notes.push_back(punch.label +
                        ": no f06 given: the shapes are taken as mass-normalised (Nastran's "
                        "default NORM = MASS), generalized mass 1 in the model's units");
  for (const PunchMode& m : modes) {
    if (m.grids != first.grids)
      fail(punch.label, m.line,
           "mode " + std::to_string(m.number) + " lists other grids (or another order) than mode " +
               std::to_string(first.number));
    double generalized_mass = 1.0;
    if (f06) {
      const auto row = table.find(m.number);
      if (row == table.end())
        throw Error(f06->label + ": error: mode " + std::to_string(m.number) + " of " +
                    punch.label + " is not in its REAL EIGENVALUES table");
      // The f06 prints 7 significant digits: the eigenvalues agree to 1e-5.
      if (std::abs(row->second.lambda - m.lambda) > 1e-5 * std::max(std::abs(m.lambda), 1e-12))
        fail(f06->label, row->second.line,
             "mode " + std::to_string(m.number) + ": eigenvalue " +
                 std::to_string(row->second.lambda) + " here, " + std::to_string(m.lambda) +
                 " in " + punch.label + " (another analysis?)");
      generalized_mass = row->second.generalized_mass;
      if (!(generalized_mass > 0.0))
        fail(f06->label, row->second.line,
             "mode " + std::to_string(m.number) + ": generalized mass must be > 0");
      if (std::abs(generalized_mass - 1.0) > 1e-4)
        out.notes.push_back(f06->label + ": mode " + std::to_string(m.number) +
                            " is not mass-normalised (generalized mass " +
                            std::to_string(generalized_mass) + "); that mass is used");
    }
    ElasticMode e;
    e.name = "nastran_" + std::to_string(m.number);
    e.frequency_hz = std::sqrt(std::max(m.lambda, 0.0)) / (2.0 * std::numbers::pi);
    if (e.frequency_hz < kRigidBelowHz) {
      out.notes.push_back(punch.label + ":" + std::to_string(m.line) + ": mode " +
                          std::to_string(m.number) + " (" + std::to_string(e.frequency_hz) +
                          " Hz) is a rigid-body mode and is left out: the rigid freedoms are "
                          "the plugin's own (rigid:)");
      continue;
    }
    e.damping_ratio = damping_ratio;
    e.generalized_mass = generalized_mass * units.mass_kg * units.length_m * units.length_m;
    for (const auto& d : m.translation) e.shape.push_back(units.length_m * d);
    out.modes.modes.push_back(std::move(e));
  }
  return out;
}

NastranModes readNastranModes(const std::filesystem::path& punch, const std::filesystem::path& bulk,
                              const std::optional<std::filesystem::path>& f06,
                              const NastranUnits& units, double damping_ratio) {
  const auto read = [](const std::filesystem::path& file) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    if (ec) throw Error(file.string() + ": error: cannot be read (" + ec.message() + ")");
    if (size > kMaxNastranBytes)
      throw Error(file.string() + ": error: " + std::to_string(size) + " bytes; at most " +
                  std::to_string(kMaxNastranBytes) + " are read");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(file.string() + ": error: cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    return NastranText{text.str(), file.string()};
  };
  std::optional<NastranText> f06_text;
  if (f06) f06_text = read(*f06);
  return parseNastranModes(read(punch), read(bulk), f06_text, units, damping_ratio);
}

}  // namespace gustwb::modal
