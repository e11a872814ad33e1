// A workflow file, validated and resolved: the case name, the flight condition, the three
// models chosen by name with their validated parameters, the time and output settings.
//
// The whole file is checked before anything is built or run, and every error is reported in one
// go, each with file:line:column, the key, what was expected and what was found.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/geometry_section.hpp"
#include "gustwb/params.hpp"
#include "gustwb/reference.hpp"
#include "plugin/registry.hpp"

namespace gustwb {

struct PluginSelection {
  const PluginEntry* entry = nullptr;
  ParamSet params;
  // compare_with and sweep.confirm_with: the name of its history (history_<label>.csv) and its
  // legend entry; the model's name unless the entry's `label` gives another (the same model
  // twice, with two lift slopes).
  std::string label;
};

struct TimeSettings {
  double dt = 0.0;  // [c/V]
  long long steps = 0;
  long long subiterations = 3;       // P of Eqs. 2 and 6
  double phi = 0.5;                  // 0.5: BDF2, 0: backward Euler
  double subiteration_orders = 0.0;  // > 0: subiterate until the flow residual fell this much
  long long max_subiterations = 50;  // ... but at most this often
};

// Bounds on what a run may write, checked when the workflow is read.
inline constexpr long long kMaxHistoryRows = 10'000'000;
inline constexpr long long kMaxFieldOutputs = 10'000;

struct OutputSettings {
  long long history_every = 1;       // write a history row every N steps
  double progress_every_s = 2.0;     // wall-clock seconds between progress lines
  long long checkpoint_every = 100;  // steps; 0: only at the end and when stopped
  int checkpoints_kept = 3;
  long long fields_every = 0;        // steps; 0: the cruise and the last step only
  bool images = true;                // PNG images and plots (render/)
  std::string camera = "isometric";  // of 3D surface images
  double deformation_scale = 1.0;    // displacement magnification in deformation images
  std::optional<std::array<double, 2>> cp_range;  // pressure images' Cp; none: the first frame's
};

// A sweep: the workflow run once a value of one of its keys (the gust gradient, the altitude,
// a derivative), each case a run directory of its own, and per case the peak of a monitored
// history column and, optionally, the frequency and damping ratio of another (the matrix pencil):
// the search of the critical gust (CS-25.341(a)) and the flutter sweep over dynamic pressure.
struct SweepSettings {
  bool present = false;
  std::string key;             // a workflow path, as --set names it: "gust.gradient_chords"
  std::vector<double> values;  // one case each, in this order
  // History columns, each with its peak |x| a case and its own search for the critical value
  // ("dn [g]", "root_bending [N m]"); the first is the one the confirmation stage follows.
  std::vector<std::string> monitors;
  std::string damping_column;  // empty: none
  double damping_from = 0.0;   // [c/V]: the window of the damping fit starts here
  // Fitted modes of less than this fraction of the largest amplitude are the fit's noise, not
  // candidates for the least damped mode.
  double damping_floor = 1e-3;
  long long refine_cases = 0;  // golden-section cases after the scan, about its largest peak
  // The confirmation stage: the critical case and confirm_neighbours values either side of it
  // run again with each of these aerodynamic models (sweep.confirm_with) in place of the
  // workflow's (a ladder of fidelity: search cheap, confirm dear).
  std::vector<PluginSelection> confirm;
  long long confirm_neighbours = 1;
  // Further dimensions (sweep.also: key -> values, as --set writes them): the sweep runs its
  // scan and search over `key` once a combination of these (the last varying fastest), e.g. both
  // gust senses, several altitudes.
  struct Dimension {
    std::string key;
    std::vector<std::string> values;
  };
  std::vector<Dimension> also;
  // The flutter speed index V / (b_s omega_alpha sqrt(mu)) of each case (sweep.speed_index), with
  // the mass ratio mu = m / (rho V_a): the dimensionless speed of a flutter boundary (the AGARD
  // 445.6's, Yates), beside the swept key in sweep.csv, the crossing and the plots.
  struct SpeedIndex {
    bool present = false;
    double semichord_m = 0.0;    // b_s [m]
    long long torsion_mode = 0;  // the q_i (1-based) whose omega is omega_alpha
    double panel_mass_kg = 0.0;  // m [kg]
    double air_volume_m3 = 0.0;  // V_a [m^3]
  };
  SpeedIndex speed_index;
  // The combinations of also's values, in run order (one, empty, without also).
  std::vector<std::vector<std::string>> combinations() const;
};

struct Workflow {
  std::filesystem::path file;
  std::string case_name;
  ReferenceCondition reference;
  ParamSet reference_params;
  GeometrySection geometry;  // the aircraft (present false: none given)
  PluginSelection aerodynamics, structure, gust;
  std::vector<PluginSelection> comparisons;  // compare_with: other aerodynamic models, in order
  TimeSettings time;
  ParamSet time_params;
  OutputSettings output;
  ParamSet output_params;
  std::vector<std::filesystem::path> plugin_paths;
  SweepSettings sweep;
  ParamSet sweep_params;
  int threads = 1;  // parallel.threads
  ParamSet parallel_params;
};

ParamSchema referenceSchema();
ParamSchema timeSchema();
ParamSchema outputSchema();
ParamSchema sweepSchema();
ParamSchema speedIndexSchema();  // sweep.speed_index
ParamSchema parallelSchema();

// Loads the plugins the workflow can see (its plugins.paths, then the default search path)
// into registry, then validates the whole file. Throws gustwb::Error with every diagnostic.
//
// overrides: "PATH=VALUE" each (the command line's --set), applied to the file before it is
// validated: PATH names a key by its sections, "aerodynamics.grid.level", made where absent;
// VALUE is YAML ("coarse", "0.5", "[0.2, 0.4]"). Messages about an overridden value name
// "--set PATH" as its place; a relative path in VALUE is taken from the workflow's folder.
Workflow loadWorkflow(const std::filesystem::path& file, PluginRegistry& registry,
                      const std::vector<std::string>& overrides = {});

// The workflow with every default filled in, as YAML, with units and derived quantities in
// comments: what `gustwb check` prints and what a run directory keeps.
std::string resolvedYaml(const Workflow& workflow);
// A plugin section as one line of flow YAML, every parameter given ("{model: cfd, grid: {...},
// ...}"): for an override (--set aerodynamics=...) and a list item; with_label: the selection's
// label after its name where it differs from it (a compare_with or confirm_with entry as written).
std::string flowYaml(const PluginSelection& selection, const std::string& selector_key,
                     bool with_label = false);

}  // namespace gustwb
