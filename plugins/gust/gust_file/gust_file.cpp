// A gust from a file (gust_table.hpp): a gridded u, v, w field, a turbulence box or a measured
// gust, frozen in the air, that the aircraft flies through. The table's x runs along the flight
// path (a larger x is met later), y along the span; the table's first x is at body-x
// start_chords from the reference point at t = 0:
//
//   x_table = x_0 + (s + x_f) c / L,   y_table = y c / L        (L: length_unit_m)
//
// bilinear between the grid's points, zero before its first x and after its last, and, along
// the span, the nearest edge's values beyond the table's y. Velocities are velocity_unit_m_s
// times the file's numbers, made nondimensional by V_inf.
//
//   gust: {plugin: gust_file, file: measured_gust.csv, length_unit_m: 1, start_chords: -2}
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "gust_table.hpp"
#include "gustwb/error.hpp"
#include "gustwb/gust_profile.hpp"
#include "gustwb/plugin_abi.hpp"

namespace {

namespace gf = gustwb::gust_file;

constexpr std::size_t kMaxPoints = std::size_t(1) << 22;

class GustFile final : public gustwb::GustProfile {
 public:
  static gustwb::ParamSchema schema() {
    gustwb::ParamSchema s;
    s.path("file").required().doc(
        "CSV table: a header of x, optionally y, and any of u, v, w; a row a grid point");
    s.real("length_unit_m")
        .unit("m")
        .byDefault(1.0)
        .above(0.0)
        .doc("Metres per length unit of the file's x and y");
    s.real("velocity_unit_m_s")
        .unit("m/s")
        .byDefault(1.0)
        .above(0.0)
        .doc("Metres per second per velocity unit of the file's u, v, w (true airspeed)");
    s.real("start_chords")
        .unit("c")
        .byDefault(0.0)
        .doc("Body-x position of the table's first x at t = 0 from the reference point (x aft)");
    return s;
  }

  GustFile(const gustwb::ParamSet& p, const gustwb::PluginContext& context)
      : c_(context.reference->chord), L_(p.real("length_unit_m")), x_f_(p.real("start_chords")) {
    try {
      table_ = gf::readGustTable(p.string("file"), kMaxPoints);
    } catch (const gustwb::Error& e) {
      p.fail("file", e.what());
    }
    const double scale = p.real("velocity_unit_m_s") / context.reference->velocity;
    for (auto& component : table_.values)
      for (double& v : component) v *= scale;
    const std::size_t nx = table_.x.size();
    bool ends_zero = true;
    for (const auto& component : table_.values)
      for (std::size_t j = 0; j < component.size() / std::max<std::size_t>(nx, 1); ++j)
        ends_zero = ends_zero && component[j * nx] == 0.0 && component[j * nx + nx - 1] == 0.0;
    continuous_ = ends_zero;
    for (double v : table_.values[2]) peak_ = std::max(peak_, std::abs(v));
    double dx_min = table_.x.back() - table_.x.front();
    for (std::size_t i = 1; i < nx; ++i) dx_min = std::min(dx_min, table_.x[i] - table_.x[i - 1]);
    feature_ = 4.0 * dx_min * L_ / c_;
  }

  void velocity(const gustwb::GustQuery& query, const gustwb::GustVelocity& out) const override {
    for (std::size_t k = 0; k < query.s.size(); ++k) {
      const double x = table_.x.front() + (query.s[k] + x_f_) * c_ / L_;
      const double y = query.y[k] * c_ / L_;
      out.u[k] = sample(table_.values[0], x, y);
      out.v[k] = sample(table_.values[1], x, y);
      out.w[k] = sample(table_.values[2], x, y);
    }
  }

  gustwb::GustExtent extent() const override {
    gustwb::GustExtent e;
    e.s_begin = -x_f_;
    e.s_end = -x_f_ + (table_.x.back() - table_.x.front()) * L_ / c_;
    e.peak = peak_;
    e.continuous = continuous_;
    e.feature_length = feature_;
    return e;
  }

 private:
  // Bilinear at (x, y) in the file's lengths; zero outside x, the edge's values outside y.
  double sample(const std::vector<double>& f, double x, double y) const {
    if (f.empty()) return 0.0;
    const auto& X = table_.x;
    const auto& Y = table_.y;
    if (!(x >= X.front() && x <= X.back())) return 0.0;
    const std::size_t nx = X.size();
    const auto i = std::min<std::size_t>(
        std::size_t(std::upper_bound(X.begin(), X.end(), x) - X.begin()), nx - 1);
    const std::size_t i0 = i - 1;
    const double tx = (x - X[i0]) / (X[i] - X[i0]);
    auto along = [&](std::size_t j) { return (1.0 - tx) * f[j * nx + i0] + tx * f[j * nx + i]; };
    if (Y.size() == 1 || y <= Y.front()) return along(0);
    if (y >= Y.back()) return along(Y.size() - 1);
    const auto j = std::size_t(std::upper_bound(Y.begin(), Y.end(), y) - Y.begin());
    const double ty = (y - Y[j - 1]) / (Y[j] - Y[j - 1]);
    return (1.0 - ty) * along(j - 1) + ty * along(j);
  }

  double c_, L_, x_f_;  // chord [m], length unit [m], the table's front at t = 0 [c]
  gf::GustTable table_;
  double peak_ = 0.0, feature_ = 0.0;  // [V_inf], [c]
  bool continuous_ = true;
};

void registerAll(gustwb::PluginRegistrar& r) {
  r.add<GustFile>("gust_file",
                  "A gridded u, v, w gust field from a CSV file (a turbulence box, a measured "
                  "gust), frozen in the air");
}

}  // namespace

GUSTWB_PLUGIN("gustwb-gust-gust_file", "0.1.0", registerAll)
