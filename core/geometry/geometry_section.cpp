#include "geometry/geometry_section.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "mesh/section_table.hpp"

namespace gustwb {

ParamSchema geometrySchema() {
  ParamSchema s;
  s.choice("model")
      .oneOf({"half", "full"})
      .byDefault("half")
      .doc(
          "half: the aircraft at y >= 0 with a symmetry plane at y = 0 (symmetric motion, the "
          "paper's); full: both sides");
  return s;
}

ParamSchema wingSchema() {
  ParamSchema s;
  s.choice("tip")
      .oneOf({"flat", "rounded"})
      .byDefault("flat")
      .doc(
          "flat: the tip section closed over the first grid plane beyond it; rounded: the "
          "thickness falls as a quarter ellipse over the tip section's half thickness (the "
          "wing_c_h grid needs two span cells inside it: see its tip_spacing)");
  return s;
}

ParamSchema stationSchema() {
  ParamSchema s;
  s.realList("leading_edge_m")
      .unit("m")
      .size(3)
      .required()
      .doc("The leading-edge point, body frame (x aft, y to port, z up)");
  s.real("chord_m").unit("m").required().above(0.0).doc("Local chord, streamwise");
  s.real("twist_deg")
      .unit("deg")
      .byDefault(0.0)
      .atLeast(-20.0)
      .atMost(20.0)
      .doc("Nose-up twist about the spanwise axis through the leading edge");
  s.choice("section")
      .oneOf({"naca4", "biconvex", "table"})
      .byDefault("naca4")
      .doc(
          "The thickness form: naca4 (NACA 4-digit, closed trailing edge), biconvex (circular "
          "arcs), table (section_file)");
  s.real("thickness")
      .unit("-")
      .optional()
      .above(0.0)
      .atMost(0.3)
      .doc("Thickness ratio t / c (required for naca4 and biconvex; a table's is scaled to it)");
  s.path("section_file")
      .optional()
      .doc("table: the section's coordinates, Selig's format, in chords (share/airfoils/*.dat)");
  return s;
}

ParamSchema bodySchema() {
  ParamSchema s;
  s.choice("shape")
      .oneOf({"sears_haack", "table"})
      .required()
      .doc("sears_haack: R = R_max [4 xi (1 - xi)]^(3/4), xi = x / L; table: radius_table_m");
  s.realList("nose_m")
      .unit("m")
      .size(3)
      .byDefault(std::vector<double>{0.0, 0.0, 0.0})
      .doc("The nose point; the axis is parallel to x");
  s.real("length_m").unit("m").required().above(0.0).doc("Body length L");
  s.real("max_radius_m").unit("m").optional().above(0.0).doc("sears_haack: R_max");
  s.realList("radius_table_m")
      .unit("m")
      .optional()
      .doc("table: x0, r0, x1, r1, ... from the nose, x increasing, linear between the points");
  return s;
}

namespace {

std::string stationPath(std::size_t n) {
  return fmt::format("geometry.wing.stations[{}]", n + 1);
}

WingStation readStation(const ParamSet& p, const std::string& path, Diagnostics& diagnostics) {
  WingStation s;
  const auto& le = p.realList("leading_edge_m");
  s.leading_edge = Eigen::Vector3d(le[0], le[1], le[2]);
  s.chord = p.real("chord_m");
  s.twist = p.real("twist_deg") * std::numbers::pi / 180.0;
  const std::string& shape = p.string("section");
  s.shape = shape == "naca4"      ? SectionShape::Naca4
            : shape == "biconvex" ? SectionShape::Biconvex
                                  : SectionShape::Table;
  if (p.has("thickness")) s.thickness = p.real("thickness");
  if (s.shape != SectionShape::Table && !p.has("thickness"))
    diagnostics.error(p.where("section"), path + ".thickness",
                      "missing required key: the thickness ratio t / c of a " + shape +
                          " section (a real number > 0, <= 0.3)");
  if (s.shape == SectionShape::Table) {
    if (!p.has("section_file")) {
      diagnostics.error(p.where("section"), path + ".section_file",
                        "missing required key: a table section needs its coordinates (a "
                        "Selig-format file, as share/airfoils/rae2822.dat)");
    } else {
      s.section_file = p.string("section_file");
      try {
        (void)mesh::SectionTable::read(s.section_file);
      } catch (const Error& e) {
        diagnostics.error(p.where("section_file"), path + ".section_file", e.what());
      }
    }
  } else if (p.has("section_file")) {
    diagnostics.error(p.where("section_file"), path + ".section_file",
                      "section_file is for section: table, found section: " + shape);
  }
  return s;
}

BodyGeometry readBody(const ParamSet& p, Diagnostics& diagnostics) {
  BodyGeometry b;
  const auto& nose = p.realList("nose_m");
  b.nose = Eigen::Vector3d(nose[0], nose[1], nose[2]);
  b.length = p.real("length_m");
  if (p.string("shape") == "sears_haack") {
    b.shape = BodyShape::SearsHaack;
    if (!p.has("max_radius_m"))
      diagnostics.error(p.where("shape"), "geometry.body.max_radius_m",
                        "missing required key: a Sears-Haack body needs its largest radius "
                        "(a real number > 0 [m])");
    else
      b.max_radius = p.real("max_radius_m");
    if (p.has("radius_table_m"))
      diagnostics.error(p.where("radius_table_m"), "geometry.body.radius_table_m",
                        "radius_table_m is for shape: table, found shape: sears_haack");
    return b;
  }
  b.shape = BodyShape::Table;
  if (p.has("max_radius_m"))
    diagnostics.error(p.where("max_radius_m"), "geometry.body.max_radius_m",
                      "max_radius_m is for shape: sears_haack, found shape: table (its radii are "
                      "radius_table_m's)");
  if (!p.has("radius_table_m")) {
    diagnostics.error(p.where("shape"), "geometry.body.radius_table_m",
                      "missing required key: a table body needs x0, r0, x1, r1, ... [m]");
    return b;
  }
  const auto& t = p.realList("radius_table_m");
  const SourceLocation& at = p.where("radius_table_m");
  if (t.size() < 4 || t.size() % 2 != 0) {
    diagnostics.error(at, "geometry.body.radius_table_m",
                      fmt::format("expected pairs x, r (an even count, at least 2 pairs), found "
                                  "{} numbers",
                                  t.size()));
    return b;
  }
  for (std::size_t n = 0; n < t.size(); n += 2) {
    const double x = t[n], r = t[n + 1];
    if (n > 0 && !(x > t[n - 2])) {
      diagnostics.error(
          at, "geometry.body.radius_table_m",
          fmt::format("x must increase: pair {} has x = {} after x = {}", n / 2 + 1, x, t[n - 2]));
      return b;
    }
    if (r < 0.0) {
      diagnostics.error(
          at, "geometry.body.radius_table_m",
          fmt::format("a radius must not be negative: pair {} has r = {}", n / 2 + 1, r));
      return b;
    }
    if (x < 0.0 || x > b.length) {
      diagnostics.error(at, "geometry.body.radius_table_m",
                        fmt::format("x must lie on the body, 0 <= x <= length_m = {}: pair {} has "
                                    "x = {}",
                                    b.length, n / 2 + 1, x));
      return b;
    }
    b.table_x.push_back(x);
    b.table_r.push_back(r);
  }
  return b;
}

}  // namespace

GeometrySection readGeometry(const io::YamlNode* node, const std::filesystem::path& base_dir,
                             Diagnostics& diagnostics) {
  GeometrySection out;
  if (!node) return out;
  out.present = true;
  const std::size_t errors_before = diagnostics.messages.size();
  out.params = validateSection(geometrySchema(), node, SectionRef{"geometry", "", node->where},
                               base_dir, diagnostics, {"wing", "body"});
  if (!node->isMap()) return out;
  const io::YamlNode* wing = node->find("wing");
  if (!wing) {
    diagnostics.error(node->where, "geometry.wing",
                      "missing required section: the wing (tip, stations: a list of "
                      "{leading_edge_m, chord_m, thickness, section, ...})");
  } else {
    out.wing = validateSection(wingSchema(), wing, SectionRef{"geometry.wing", "", wing->where},
                               base_dir, diagnostics, {"stations"});
    const io::YamlNode* stations = wing->isMap() ? wing->find("stations") : nullptr;
    if (wing->isMap() && !stations) {
      diagnostics.error(wing->where, "geometry.wing.stations",
                        "missing required key: a list of at least two span stations, root first");
    } else if (stations && stations->kind != io::YamlNode::Kind::Sequence) {
      diagnostics.error(
          stations->where, "geometry.wing.stations",
          "expected a list of span stations (mappings), found " + stations->describe());
    } else if (stations) {
      if (stations->items.size() < 2)
        diagnostics.error(stations->where, "geometry.wing.stations",
                          fmt::format("expected at least two span stations (root and tip), found "
                                      "{}",
                                      stations->items.size()));
      for (std::size_t n = 0; n < stations->items.size(); ++n) {
        const io::YamlNode& item = stations->items[n];
        const std::size_t before = diagnostics.messages.size();
        out.stations.push_back(validateSection(stationSchema(), &item,
                                               SectionRef{stationPath(n), "", item.where}, base_dir,
                                               diagnostics));
        if (diagnostics.messages.size() != before || !item.isMap()) continue;
        out.geometry.wing.stations.push_back(
            readStation(out.stations.back(), stationPath(n), diagnostics));
        // Root first, y strictly increasing (the straight lines between stations are in y).
        const auto& all = out.geometry.wing.stations;
        if (all.size() >= 2 && n > 0) {
          const double y0 = all[all.size() - 2].leading_edge.y(), y1 = all.back().leading_edge.y();
          if (!(y1 > y0))
            diagnostics.error(out.stations.back().where("leading_edge_m"),
                              stationPath(n) + ".leading_edge_m",
                              fmt::format("the stations' y must increase from root to tip: y = "
                                          "{} m follows y = {} m of the station before",
                                          y1, y0));
        }
      }
      if (!out.geometry.wing.stations.empty() &&
          out.geometry.wing.stations.front().leading_edge.y() < 0.0)
        diagnostics.error(out.stations.front().where("leading_edge_m"),
                          stationPath(0) + ".leading_edge_m",
                          fmt::format("the root station must lie at y >= 0 (the starboard side "
                                      "is the port side mirrored), found y = {} m",
                                      out.geometry.wing.stations.front().leading_edge.y()));
    }
    if (out.wing.has("tip"))
      out.geometry.wing.tip = out.wing.string("tip") == "flat" ? WingTip::Flat : WingTip::Rounded;
  }
  if (const io::YamlNode* body = node->find("body")) {
    const std::size_t before = diagnostics.messages.size();
    out.body = validateSection(bodySchema(), body, SectionRef{"geometry.body", "", body->where},
                               base_dir, diagnostics);
    if (diagnostics.messages.size() == before) out.geometry.body = readBody(out.body, diagnostics);
  }
  if (out.params.has("model")) out.geometry.half_model = out.params.string("model") == "half";
  if (diagnostics.messages.size() != errors_before) out.geometry = AircraftGeometry{};
  return out;
}

namespace {

void writeParams(std::ostringstream& out, const std::string& indent, const ParamSchema& schema,
                 const ParamSet& params, bool first_dash = false) {
  bool first = true;
  for (const auto& spec : schema.specs()) {
    if (!params.has(spec.name())) continue;
    std::string comment = spec.unit().empty() || spec.unit() == "-" ? "" : "[" + spec.unit() + "]";
    if (params.isDefault(spec.name())) comment += comment.empty() ? "default" : ", default";
    const std::string lead =
        first_dash && first ? indent.substr(0, indent.size() - 2) + "- " : indent;
    out << lead << spec.name() << ": " << formatValue(params.value(spec.name()));
    if (!comment.empty()) out << "  # " << comment;
    out << "\n";
    first = false;
  }
}

}  // namespace

std::string geometryYaml(const GeometrySection& g) {
  if (!g.present) return "";
  std::ostringstream out;
  out << "geometry:\n";
  writeParams(out, "  ", geometrySchema(), g.params);
  out << "  wing:\n";
  writeParams(out, "    ", wingSchema(), g.wing);
  out << "    stations:\n";
  for (const auto& s : g.stations) writeParams(out, "        ", stationSchema(), s, true);
  if (!g.body.entries().empty()) {
    out << "  body:\n";
    writeParams(out, "    ", bodySchema(), g.body);
  }
  const AircraftGeometry& a = g.geometry;
  if (!a.stations().empty())
    out << fmt::format("  # semispan {:.6g} m, {} stations, {} model\n", a.semispan(),
                       a.stations().size(), a.half_model ? "half" : "full");
  return out.str();
}

}  // namespace gustwb
