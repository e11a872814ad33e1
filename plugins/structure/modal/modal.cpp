// The modal structural model: the rigid modes of the aircraft (none, plunge, or plunge and
// pitch about the centre of gravity) plus elastic modes read from a mode file (mode_file.hpp):
// natural frequency, damping ratio, generalized mass and the shape at structural points, carried
// to any load point by the surface spline of Harder and Desmarais. The elastic shapes are
// displacements [m per unit q] (q dimensionless); their rotations come from the spline's slope:
// a plate deflection w gives rotations (dw/dy, -dw/dx, 0). The generalized masses are the whole
// aircraft's, the mass the flow's whole-aircraft generalized forces act on (see plate.cpp).
//
//   structure: {plugin: modal, rigid: plunge_pitch, mass_kg: 1950, iyy_kg_m2: 10632,
//               cg_m: [6.05266, 0, 0], mode_file: sst_modes.txt}
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>

#include "gustwb/plugin_abi.hpp"
#include "gustwb/structural_model.hpp"
#include "mode_file.hpp"
#include "nastran_modes.hpp"
#include "rigid_freedoms.hpp"
#include "surface_spline.hpp"

namespace {

using gustwb::modal::ModeFile;
using gustwb::structure::SurfaceSpline;

class Modal final : public gustwb::StructuralModel {
 public:
  static gustwb::ParamSchema schema() {
    gustwb::ParamSchema s;
    gustwb::structure::RigidFreedoms::declare(s);
    s.path("mode_file")
        .required()
        .doc(
            "Elastic modes: a gustwb mode file (frequencies, damping, masses, shapes), or with "
            "format: nastran the SOL 103 punch file. The generalized masses are the whole "
            "aircraft's, as the flow's generalized forces are (a half model's doubled): the "
            "symmetric modes of a half-aircraft structure have twice its generalized masses");
    s.choice("format")
        .oneOf({"gustwb", "nastran"})
        .byDefault("gustwb")
        .doc("mode_file's format: gustwb's own, or a Nastran punch file (nastran_modes.hpp)");
    s.path("bulk_data_file").optional().doc("format nastran: the bulk data with the GRID cards");
    s.path("f06_file")
        .optional()
        .doc(
            "format nastran: the f06 whose REAL EIGENVALUES table checks the eigenvalues and gives "
            "the generalized masses (without it the shapes are taken as mass-normalised)");
    s.real("length_unit_m")
        .unit("m")
        .byDefault(1.0)
        .above(0.0)
        .doc("format nastran: metres per model length unit (0.001 for mm, 0.0254 for in)");
    s.real("mass_unit_kg")
        .unit("kg")
        .byDefault(1.0)
        .above(0.0)
        .doc("format nastran: kilograms per model mass unit (1000 for t, 175.127 for lbf s^2/in)");
    s.realList("shift_m").unit("m").size(3).optional().doc(
        "format nastran: body frame = basic frame x length_unit_m + shift_m");
    s.real("damping_ratio")
        .unit("-")
        .optional()
        .atLeast(0.0)
        .below(1.0)
        .doc("format nastran (required): the structural damping ratio of every elastic mode");
    s.integer("elastic_modes")
        .unit("-")
        .optional()
        .atLeast(0)
        .doc("Use only the first N elastic modes of the file (default: all)");
    return s;
  }

  Modal(const gustwb::ParamSet& p, const gustwb::PluginContext& context)
      : rigid_(p), file_(read(p, context)), spline_(file_.points) {
    std::size_t used = file_.modes.size();
    if (p.has("elastic_modes")) {
      const auto n = static_cast<std::size_t>(p.integer("elastic_modes"));
      if (n > used)
        p.fail("elastic_modes", "asks for " + std::to_string(n) + " modes; " +
                                    p.string("mode_file") + " has " + std::to_string(used));
      used = n;
    }
    file_.modes.resize(used);
    const auto n_points = Eigen::Index(file_.points.size());
    for (const auto& mode : file_.modes) {
      std::array<Eigen::VectorXd, 3> fits;
      for (int c = 0; c < 3; ++c) {
        Eigen::VectorXd values(n_points);
        for (Eigen::Index k = 0; k < n_points; ++k) values[k] = mode.shape[std::size_t(k)][c];
        fits[std::size_t(c)] = spline_.fit(values);
      }
      coefficients_.push_back(std::move(fits));
    }
  }

  std::vector<gustwb::Mode> modes() const override {
    std::vector<gustwb::Mode> out = rigid_.modes();
    for (const auto& m : file_.modes)
      out.push_back({m.name, gustwb::ModeKind::Elastic, m.generalized_mass, "kg m^2", "-",
                     2.0 * std::numbers::pi * m.frequency_hz, m.damping_ratio});
    return out;
  }

  void shapes(std::span<const Eigen::Vector3d> points,
              std::span<gustwb::ModeSample> out) const override {
    const std::size_t n = points.size();
    rigid_.shapes(points, out);
    std::size_t i = rigid_.count();
    for (const auto& fits : coefficients_) {
      for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Vector3d& p = points[k];
        const Eigen::Vector3d d(spline_.value(fits[0], p), spline_.value(fits[1], p),
                                spline_.value(fits[2], p));
        const Eigen::Vector2d slope = spline_.gradient(fits[2], p);  // of w = d_z
        out[i * n + k] = {d, Eigen::Vector3d(slope.y(), -slope.x(), 0.0)};
      }
      ++i;
    }
  }

 private:
  // The workflow names the mode file: a missing one is reported against its key; what is wrong
  // inside it, against its own line.
  static ModeFile read(const gustwb::ParamSet& p, const gustwb::PluginContext& context) {
    const auto existing = [&](const char* key) {
      const std::filesystem::path file = p.string(key);
      std::error_code ec;
      if (!std::filesystem::is_regular_file(file, ec))
        p.fail(key, "no such file: " + file.string());
      return file;
    };
    const std::filesystem::path file = existing("mode_file");
    const bool nastran = p.string("format") == "nastran";
    if (!nastran) {
      for (const char* key : {"bulk_data_file", "f06_file", "shift_m", "damping_ratio"})
        if (p.has(key))
          p.fail(key, "is read with format: nastran only (a gustwb mode file carries its own)");
      for (const char* key : {"length_unit_m", "mass_unit_kg"})
        if (!p.isDefault(key))
          p.fail(key, "is read with format: nastran only (a gustwb mode file is in SI)");
      return gustwb::modal::readModeFile(file);
    }
    if (!p.has("bulk_data_file"))
      p.fail("bulk_data_file", "missing required key with format: nastran");
    if (!p.has("damping_ratio"))
      p.fail("damping_ratio", "missing required key with format: nastran");
    gustwb::modal::NastranUnits units;
    units.length_m = p.real("length_unit_m");
    units.mass_kg = p.real("mass_unit_kg");
    if (p.has("shift_m")) {
      const auto& s = p.realList("shift_m");
      units.shift_m = Eigen::Vector3d(s[0], s[1], s[2]);
    }
    std::optional<std::filesystem::path> f06;
    if (p.has("f06_file")) f06 = existing("f06_file");
    auto read = gustwb::modal::readNastranModes(file, existing("bulk_data_file"), f06, units,
                                                p.real("damping_ratio"));
    for (const auto& note : read.notes) context.log->warn("{}", note);
    if (read.modes.modes.empty())
      p.fail("mode_file", "the punch file has no elastic mode (only rigid-body ones)");
    return std::move(read.modes);
  }

  gustwb::structure::RigidFreedoms rigid_;
  ModeFile file_;
  SurfaceSpline spline_;
  std::vector<std::array<Eigen::VectorXd, 3>> coefficients_;  // per elastic mode, per component
};

void registerAll(gustwb::PluginRegistrar& r) {
  r.add<Modal>("modal", "Rigid modes plus elastic modes from a mode file (Eqs. 4-5)");
}

}  // namespace

GUSTWB_PLUGIN("gustwb-structure-modal", "0.1.0", registerAll)
