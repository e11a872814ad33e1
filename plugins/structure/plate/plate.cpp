// The plate structural model: the wing as an elastic plate over its planform (the paper's
// assumption 4 and Fig. 2), clamped along its root (the body carries the rigid modes) or free
// (on the plane of symmetry, or all round: its own rigid motions left out), its
// natural modes by DKT finite elements (plate_modes.hpp), behind the rigid plunge and pitch of
// the aircraft. The plate lies in the body frame's x-y plane (metres); a shape is w [m per unit
// q] with the rotations (dw/dy, -dw/dx, 0) [rad per unit q]; q is dimensionless and the shapes
// are mass-normalised over the plate (1 kg m^2).
//
// The plate is one wing; a point at y < 0 takes its mirror image's shape (below), so each mode
// is a symmetric mode of the whole aircraft, both wings moving, and its generalized mass is
// both wings': M_i = 2 kg m^2. That is the mass the forces are made against: the flow's
// generalized forces are the whole aircraft's (a half model's are doubled, cfd_model.cpp), as are
// the rigid modes' mass and inertia.
//
// Sections: `law: solid` (a plate of depth h: D = Q h^3 / 12, m = f rho h, rotary inertia
// f rho h^3 / 12) or `law: two_skin` (two skins of thickness t_s at +-h/2: D = Q t_s h^2 / 2,
// m = 2 f rho t_s, rotary inertia f rho t_s h^2 / 2), Q the material's plane-stress stiffness
// (isotropic: E / (1 - nu^2) [[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu) / 2]]; orthotropic:
// laminate theory's, turned into the body axes, dkt_element.hpp), f the
// mass factor for what the skins do not carry (ribs, spars, systems); the depth uniform or
// parabolic, h = 4 (t/c) c xi (1 - xi), xi the chordwise fraction.
//
// The shapes reach the aerodynamic surface and the volume grid through the surface spline of
// Harder and Desmarais (surface_spline.hpp) fitted to the plate's nodal deflections: smooth
// everywhere (a piecewise interpolation of the elements has kinks that fold the thin cells of a
// grid at the leading edge beyond the tip), its slopes the rotations. Points off the plate:
// those inboard of the root (the body) do not move; others take the shape of the plate's
// nearest point p0 (in the chordwise fraction and span) continued smoothly and boundedly,
//
//   w(p) = w(p0) + grad w(p0) . dr  l / (l + |dr|),   dr = p - p0,  l = the local chord at p0,
//
// once differentiable at the plate's edge and bounded far from it (the spline's own, or any
// linear, continuation grows with the distance: it halved cell volumes beyond the tip of a
// twisted wing); the rotations are those at p0. A point at y < 0 takes its mirror image's (the
// plate's modes are symmetric: the paper's symmetric motion).
#include <cmath>
#include <memory>
#include <numbers>
#include <span>
#include <sstream>

#include "gustwb/error.hpp"
#include "gustwb/plugin_abi.hpp"
#include "gustwb/structural_model.hpp"
#include "planform.hpp"
#include "plate_modes.hpp"
#include "rigid_freedoms.hpp"
#include "surface_spline.hpp"

namespace {

namespace plate = gustwb::plate;

class Plate final : public gustwb::StructuralModel {
 public:
  static gustwb::ParamSchema schema() {
    gustwb::ParamSchema s;
    gustwb::structure::RigidFreedoms::declare(s);
    s.choice("planform")
        .oneOf({"wing", "rectangle"})
        .required()
        .doc(
            "The plate's planform: the geometry section's wing outboard of root_y_m, or "
            "rectangle_m");
    s.real("root_y_m")
        .unit("m")
        .optional()
        .atLeast(0.0)
        .doc("planform wing: the clamped root's span station (default: the wing's first station)");
    s.realList("rectangle_m")
        .unit("m")
        .size(4)
        .optional()
        .doc("planform rectangle: [x of the leading edge, y of the clamped root, chord, span]");
    s.choice("law")
        .oneOf({"solid", "two_skin"})
        .required()
        .doc("Section law: a solid plate of the depth, or two skins at +-depth/2");
    s.choice("material")
        .oneOf({"isotropic", "orthotropic"})
        .byDefault("isotropic")
        .doc(
            "isotropic (youngs_modulus_pa, poisson_ratio) or orthotropic (e1_pa, e2_pa, g12_pa, "
            "nu12, fibre_angle_deg: laminate theory's plane-stress stiffness turned into the body "
            "axes)");
    s.real("youngs_modulus_pa")
        .unit("Pa")
        .optional()
        .above(0.0)
        .doc("material isotropic: Young's modulus E");
    s.real("poisson_ratio")
        .unit("-")
        .optional()
        .atLeast(0.0)
        .below(0.5)
        .doc("material isotropic: Poisson's ratio nu");
    s.real("e1_pa").unit("Pa").optional().above(0.0).doc(
        "material orthotropic: Young's modulus along the fibres");
    s.real("e2_pa").unit("Pa").optional().above(0.0).doc(
        "material orthotropic: Young's modulus across the fibres");
    s.real("g12_pa").unit("Pa").optional().above(0.0).doc(
        "material orthotropic: in-plane shear modulus");
    s.real("nu12").unit("-").optional().atLeast(0.0).below(1.0).doc(
        "material orthotropic: Poisson's ratio nu12 (nu21 = nu12 E2 / E1)");
    s.real("fibre_angle_deg")
        .unit("deg")
        .optional()
        .atLeast(-90.0)
        .atMost(90.0)
        .doc("material orthotropic: the fibres' angle from the body x axis towards +y");
    s.real("density_kg_m3").unit("kg/m^3").required().above(0.0).doc("Material density rho");
    s.real("mass_factor")
        .unit("-")
        .byDefault(1.0)
        .above(0.0)
        .doc("Factor on the material's mass for what it does not model (ribs, spars, systems)");
    s.choice("depth")
        .oneOf({"uniform", "parabolic"})
        .required()
        .doc(
            "Depth h: uniform (depth_m), or parabolic 4 (t/c) c xi (1 - xi) from the wing's "
            "thickness ratio (or thickness_ratio with rectangle_m)");
    s.real("depth_m").unit("m").optional().above(0.0).doc("depth uniform: h");
    s.real("thickness_ratio")
        .unit("-")
        .optional()
        .above(0.0)
        .below(1.0)
        .doc("depth parabolic with planform rectangle: t/c");
    s.real("skin_thickness_m").unit("m").optional().above(0.0).doc("law two_skin: t_s");
    s.realList("point_masses")
        .unit("m, m, kg")
        .optional()
        .doc("Point masses as triples x, y, mass (each lumped at the nearest node)");
    s.realList("line_masses")
        .unit("m, m, m, m, kg/m")
        .optional()
        .doc(
            "Masses spread evenly along straight lines, as quintuples x1, y1, x2, y2, mass per "
            "length (a spar's, a tank's; lumped in pieces a quarter of the cells' size)");
    s.choice("root")
        .oneOf({"clamped", "symmetry", "free"})
        .byDefault("clamped")
        .doc(
            "The root's support: clamped (the body carries the rigid modes), symmetry (a root on "
            "y = 0 moving symmetrically: free but for dw/dy = 0 there) or free (free all round); "
            "a free plate's rigid motions are left out of its modes");
    s.integer("modes").unit("-").required().atLeast(1).atMost(100).doc(
        "Elastic modes kept, lowest first");
    s.real("damping_ratio")
        .unit("-")
        .required()
        .atLeast(0.0)
        .below(1.0)
        .doc("Structural damping ratio zeta of every elastic mode");
    s.integer("chordwise_elements")
        .unit("-")
        .byDefault(12)
        .atLeast(2)
        .atMost(400)
        .doc("Plate cells along the chord (two triangles each)");
    s.integer("spanwise_elements")
        .unit("-")
        .byDefault(24)
        .atLeast(2)
        .atMost(1000)
        .doc("Plate cells along the span, shared among the planform's panels by their span");
    return s;
  }

  Plate(const gustwb::ParamSet& p, const gustwb::PluginContext& context)
      : rigid_(p),
        planform_(planform(p, context)),
        mesh_(plate::meshPlanform(planform_, int(p.integer("chordwise_elements")),
                                  int(p.integer("spanwise_elements")))),
        zeta_(p.real("damping_ratio")) {
    const plate::SectionLaw law = sectionLaw(p);
    std::vector<plate::PointMass> masses;
    if (p.has("point_masses")) {
      const auto& v = p.realList("point_masses");
      if (v.size() % 3 != 0)
        p.fail("point_masses",
               "expected triples x, y, mass; found " + std::to_string(v.size()) + " numbers");
      for (std::size_t k = 0; k < v.size(); k += 3) {
        if (!(v[k + 2] > 0.0))
          p.fail("point_masses", "mass " + std::to_string(k / 3 + 1) + " must be > 0 kg");
        masses.push_back({Eigen::Vector2d(v[k], v[k + 1]), v[k + 2]});
      }
    }
    if (p.has("line_masses")) {
      const auto& v = p.realList("line_masses");
      if (v.size() % 5 != 0)
        p.fail("line_masses", "expected quintuples x1, y1, x2, y2, mass per length; found " +
                                  std::to_string(v.size()) + " numbers");
      // 4 (chordwise + spanwise) pieces: at least four a cell along any line across the plate.
      const int cells = int(p.integer("chordwise_elements") + p.integer("spanwise_elements"));
      for (std::size_t k = 0; k < v.size(); k += 5) {
        const plate::LineMass line{{v[k], v[k + 1]}, {v[k + 2], v[k + 3]}, v[k + 4]};
        if (!(line.mass_per_length > 0.0))
          p.fail("line_masses",
                 "line " + std::to_string(k / 5 + 1) + ": the mass per length must be > 0 kg/m");
        if (!((line.to - line.from).norm() > 0.0))
          p.fail("line_masses",
                 "line " + std::to_string(k / 5 + 1) + ": its ends are the same point");
        for (const plate::PointMass& pm : plate::lineMassPoints(line, 4 * cells))
          masses.push_back(pm);
      }
    }
    const std::string& root = p.string("root");
    const plate::RootEdge edge = root == "clamped"    ? plate::RootEdge::Clamped
                                 : root == "symmetry" ? plate::RootEdge::Symmetry
                                                      : plate::RootEdge::Free;
    if (edge == plate::RootEdge::Symmetry && planform_.rootY() != 0.0)
      p.fail("root",
             "symmetry needs the plate's root on the plane of symmetry y = 0; found it at y = " +
                 std::to_string(planform_.rootY()) + " m");
    modes_ = plate::plateModes(mesh_, law, masses, int(p.integer("modes")), edge);
    fitSpline();
    std::ostringstream hz;
    for (const double omega : modes_.omega) hz << ' ' << omega / (2.0 * std::numbers::pi);
    context.log->info(
        "plate: {} triangles, {} nodes, y {} to {} m, mass {:.6g} kg a wing; frequencies "
        "[Hz]:{}",
        mesh_.triangles.size(), mesh_.nodes.size(), planform_.rootY(), planform_.tipY(),
        modes_.mass, hz.str());
  }

  std::vector<gustwb::Mode> modes() const override {
    std::vector<gustwb::Mode> out = rigid_.modes();
    for (std::size_t m = 0; m < modes_.omega.size(); ++m)
      out.push_back({"plate_" + std::to_string(m + 1), gustwb::ModeKind::Elastic, kWingsPerAircraft,
                     "kg m^2", "-", modes_.omega[m], zeta_});
    return out;
  }

  void shapes(std::span<const Eigen::Vector3d> points,
              std::span<gustwb::ModeSample> out) const override {
    const std::size_t n = points.size();
    rigid_.shapes(points, out);
    const std::size_t first = rigid_.count();
    const auto n_modes = std::size_t(modes_.shapes.cols());
    for (std::size_t k = 0; k < n; ++k) {
      const double side = points[k].y() < 0.0 ? -1.0 : 1.0;
      const Eigen::Vector2d q(points[k].x(), std::abs(points[k].y()));
      if (q.y() < planform_.rootY()) {
        for (std::size_t m = 0; m < n_modes; ++m) out[(first + m) * n + k] = {};
        continue;
      }
      const Eigen::Vector2d p0 = plate::nearestPoint(planform_, q);
      const Eigen::Vector2d dr = q - p0;
      const double chord = planform_.at(p0.y()).chord;
      const Eigen::Vector2d lever = dr * (chord / (chord + dr.norm()));
      const Eigen::MatrixXd at = spline_->basis({p0.x(), p0.y(), 0.0}) * coefficients_;
      for (std::size_t m = 0; m < n_modes; ++m) {
        const auto c = Eigen::Index(m);
        const Eigen::Vector2d slope(at(1, c), at(2, c));
        out[(first + m) * n + k] = {Eigen::Vector3d(0.0, 0.0, at(0, c) + slope.dot(lever)),
                                    Eigen::Vector3d(side * slope.y(), -slope.x(), 0.0)};
      }
    }
  }

 private:
  static plate::Planform planform(const gustwb::ParamSet& p, const gustwb::PluginContext& context) {
    if (p.string("planform") == "rectangle") {
      if (!p.has("rectangle_m"))
        p.fail("rectangle_m", "missing required key with planform: rectangle");
      const auto& r = p.realList("rectangle_m");
      if (!(r[2] > 0.0 && r[3] > 0.0)) p.fail("rectangle_m", "chord and span must be > 0 m");
      const double tc = p.has("thickness_ratio") ? p.real("thickness_ratio") : 0.0;
      return plate::Planform({{r[1], r[0], r[2], tc}, {r[1] + r[3], r[0], r[2], tc}});
    }
    if (!context.geometry || context.geometry->stations().size() < 2)
      p.fail("planform", "wing needs the workflow's geometry section with a wing");
    std::vector<plate::PlanformStation> stations;
    for (const auto& s : context.geometry->stations())
      stations.push_back({s.leading_edge.y(), s.leading_edge.x(), s.chord, s.thickness});
    const plate::Planform wing(std::move(stations));
    const double root = p.has("root_y_m") ? p.real("root_y_m") : wing.rootY();
    if (!(root >= wing.rootY() && root < wing.tipY())) {
      std::ostringstream m;
      m << "expected a span station on the wing (" << wing.rootY() << " <= y < " << wing.tipY()
        << " m); found " << root;
      p.fail("root_y_m", m.str());
    }
    return wing.outboardOf(root);
  }

  // The material's plane-stress stiffness in the body axes [Pa]: isotropic (E, nu), or
  // orthotropic (E1, E2, G12, nu12, the fibres at an angle from x towards +y).
  static Eigen::Matrix3d stiffness(const gustwb::ParamSet& p) {
    const auto need = [&](const char* key) {
      if (!p.has(key)) p.fail(key, "missing required key with material: " + p.string("material"));
      return p.real(key);
    };
    const char* isotropic[] = {"youngs_modulus_pa", "poisson_ratio"};
    const char* orthotropic[] = {"e1_pa", "e2_pa", "g12_pa", "nu12", "fibre_angle_deg"};
    const bool iso = p.string("material") == "isotropic";
    for (const char* key :
         iso ? std::span<const char* const>(orthotropic) : std::span<const char* const>(isotropic))
      if (p.has(key)) p.fail(key, "is not read with material: " + p.string("material"));
    if (iso) {
      const double E = need("youngs_modulus_pa"), nu = need("poisson_ratio");
      return plate::bendingRigidity(E / (1.0 - nu * nu), nu);
    }
    const double E1 = need("e1_pa"), E2 = need("e2_pa"), nu12 = need("nu12");
    if (!(nu12 * nu12 * E2 / E1 < 1.0))
      p.fail("nu12", "nu12^2 E2 / E1 must be < 1 (a positive-definite material)");
    return plate::orthotropicRigidity(E1, E2, nu12, need("g12_pa"),
                                      need("fibre_angle_deg") * std::numbers::pi / 180.0, 1.0);
  }

  plate::SectionLaw sectionLaw(const gustwb::ParamSet& p) const {
    const Eigen::Matrix3d Q = stiffness(p);  // plane stress, body axes [Pa]
    const double rho = p.real("density_kg_m3") * p.real("mass_factor");
    const bool parabolic = p.string("depth") == "parabolic";
    double h0 = 0.0;
    if (!parabolic) {
      if (!p.has("depth_m")) p.fail("depth_m", "missing required key with depth: uniform");
      h0 = p.real("depth_m");
    } else {
      if (p.string("planform") == "rectangle" && !p.has("thickness_ratio"))
        p.fail("thickness_ratio", "missing required key with depth: parabolic and a rectangle");
      for (const auto& s : planform_.stations())
        if (!(s.thickness > 0.0))
          p.fail("depth", "depth: parabolic needs the wing's thickness ratio; the station at y = " +
                              std::to_string(s.y) + " m has none (a section file's own)");
    }
    const plate::Planform& wing = planform_;
    const auto depth = [=, &wing](const Eigen::Vector2d& x) {
      if (!parabolic) return h0;
      const plate::PlanformStation s = wing.at(x.y());
      const double xi = std::clamp((x.x() - s.x_le) / s.chord, 0.0, 1.0);
      return 4.0 * s.thickness * s.chord * xi * (1.0 - xi);
    };
    if (p.string("law") == "solid")
      return [=](const Eigen::Vector2d& x) {
        const double h = depth(x);
        return plate::PlateSection{Q * (h * h * h / 12.0), rho * h, rho * h * h * h / 12.0};
      };
    if (!p.has("skin_thickness_m"))
      p.fail("skin_thickness_m", "missing required key with law: two_skin");
    const double ts = p.real("skin_thickness_m");
    return [=](const Eigen::Vector2d& x) {
      const double h = depth(x);
      return plate::PlateSection{Q * (ts * h * h / 2.0), 2.0 * rho * ts, rho * ts * h * h / 2.0};
    };
  }

  // The spline through the plate's nodes (every node up to kSplineNodes, else every s-th row and
  // column, the edges kept), its coefficients a mode a column.
  void fitSpline() {
    const int columns = mesh_.chordwise + 1, rows = int(mesh_.rows.size());
    int stride = 1;
    while (((columns - 1) / stride + 2) * ((rows - 1) / stride + 2) > kSplineNodes) ++stride;
    const auto picked = [&](int n, int count) { return n % stride == 0 || n == count - 1; };
    std::vector<Eigen::Vector3d> nodes;
    std::vector<int> index;
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < columns; ++i)
        if (picked(i, columns) && picked(j, rows)) {
          const Eigen::Vector2d& x = mesh_.nodes[std::size_t(mesh_.node(i, j))];
          nodes.emplace_back(x.x(), x.y(), 0.0);
          index.push_back(mesh_.node(i, j));
        }
    spline_ = std::make_unique<gustwb::structure::SurfaceSpline>(nodes);
    Eigen::MatrixXd w(Eigen::Index(nodes.size()), modes_.shapes.cols());
    for (std::size_t k = 0; k < index.size(); ++k)
      w.row(Eigen::Index(k)) = modes_.shapes.row(3 * index[k]);
    coefficients_ = spline_->fitColumns(w);
  }

  static constexpr int kSplineNodes = 1500;
  // The plate and its mirror image: a mode's generalized mass is both wings' (see the top).
  static constexpr double kWingsPerAircraft = 2.0;
  gustwb::structure::RigidFreedoms rigid_;
  plate::Planform planform_;
  plate::PlateMesh mesh_;
  double zeta_;
  plate::PlateModes modes_;
  std::unique_ptr<gustwb::structure::SurfaceSpline> spline_;
  Eigen::MatrixXd coefficients_;
};

void registerAll(gustwb::PluginRegistrar& r) {
  r.add<Plate>(
      "plate",
      "Rigid modes plus the natural modes of the wing as an elastic plate, clamped or free");
}

}  // namespace

GUSTWB_PLUGIN("gustwb-structure-plate", "0.1.0", registerAll)
