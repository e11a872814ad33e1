// Key functions of the public interfaces: their vtables and typeinfo are emitted here, once,
// in libgustwb_core, so that dynamic_cast and catch agree across plugin libraries.
#include "gustwb/aerodynamic_model.hpp"
#include "gustwb/flux_scheme.hpp"
#include "gustwb/gust_profile.hpp"
#include "gustwb/plugin.hpp"
#include "gustwb/structural_model.hpp"
#include "gustwb/turbulence_model.hpp"

namespace gustwb {

PluginObject::~PluginObject() = default;
PluginRegistrar::~PluginRegistrar() = default;
GustProfile::~GustProfile() = default;
StructuralModel::~StructuralModel() = default;
FluxScheme::~FluxScheme() = default;
TurbulenceModel::~TurbulenceModel() = default;
AerodynamicModel::~AerodynamicModel() = default;

std::string_view toString(PluginKind kind) {
  switch (kind) {
    case PluginKind::Flux:
      return "flux";
    case PluginKind::Turbulence:
      return "turbulence";
    case PluginKind::Structure:
      return "structure";
    case PluginKind::Gust:
      return "gust";
    case PluginKind::Aerodynamics:
      return "aerodynamics";
  }
  return "unknown";
}

std::string_view toString(ModeKind kind) {
  switch (kind) {
    case ModeKind::Plunge:
      return "plunge";
    case ModeKind::Pitch:
      return "pitch";
    case ModeKind::Elastic:
      return "elastic";
  }
  return "unknown";
}

Eigen::Vector3d GustProfile::velocityAt(double s, double y, double t) const {
  double u = 0, v = 0, w = 0;
  const GustQuery query{{&s, 1}, {&y, 1}, t};
  velocity(query, GustVelocity{{&u, 1}, {&v, 1}, {&w, 1}});
  return {u, v, w};
}

}  // namespace gustwb
