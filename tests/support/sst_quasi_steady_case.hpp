// The SST rigid aircraft with the quasi-steady model (workflows/sst_quasi_steady_1mcos_pitch),
// as a workflow file in a test's folder, with the gust, the structure and the time section
// given by the test.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

namespace gustwb::test {

inline std::filesystem::path writeSstQuasiSteadyCase(const std::filesystem::path& folder,
                                                     const std::string& structure,
                                                     const std::string& gust,
                                                     const std::string& time) {
  const auto file = folder / "sst_quasi_steady.yaml";
  std::ofstream(file) << fmt::format(
      "case: sst_quasi_steady\n"
      "reference: {{mach: 0.9, altitude_m: 9000, alpha_deg: 2.14, chord_m: 2.754, "
      "area_m2: 10.12, moment_point_m: [6.05266, 0, 0]}}\n"
      "aerodynamics: {{model: quasi_steady, cl_alpha_per_rad: 2.15, cl_0: 0.10841, "
      "cm_alpha_per_rad: -1.2, cm_q_per_rad: -2.0}}\n"
      "structure: {}\n"
      "gust: {}\n"
      "time: {}\n"
      "output: {{images: false}}\n",
      structure, gust, time);
  return file;
}

inline constexpr const char* kSstPlunge = "{plugin: rigid_plunge, mass_kg: 1950}";
inline constexpr const char* kSstPlungePitch =
    "{plugin: rigid_plunge_pitch, mass_kg: 1950, iyy_kg_m2: 10632, cg_m: [6.05266, 0, 0]}";

}  // namespace gustwb::test
