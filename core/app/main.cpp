// gustwb: the command line (CLI11).
//
//   gustwb run FILE [--output RUN_DIR] [--force] [--resume RUN_DIR] [--set PATH=VALUE ...]
//   mpirun -np N gustwb run FILE ...   (the blocks over N ranks; the same files)
//   gustwb render RUN_DIR [--camera top|side|front|isometric] [--deformation-scale K]
//                 [--plots-only]
//   gustwb check FILE [--set PATH=VALUE ...]
//   gustwb plugins [KIND [NAME [SECTION]]]
//   gustwb damping RUN_DIR --column NAME [--from T] [--to T] [--order M]
//   gustwb overlay RUN_DIR RUN_DIR ... --output DIR [--label NAME ...] [--title T] [--compared]
//   gustwb --version
#include <cmath>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "parallel/ranks.hpp"

int main(int argc, char** argv) {
  // Under mpirun (or another MPI launcher) every rank runs this program: MPI for its lifetime.
  gustwb::parallel::MpiSession mpi(argc, argv);
  CLI::App cli{"gustwb: time-domain gust response of rigid and flexible aircraft"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", gustwb::app::versionText());

  gustwb::app::RunOptions run_options;
  std::string output;
  auto* run = cli.add_subcommand("run", "Run a workflow and write its run directory");
  run->add_option("FILE", run_options.workflow, "Workflow file (YAML)")->required();
  run->add_option("--output,-o", output, "Run directory (default: runs/<case>/)");
  run->add_flag("--force", run_options.force, "Replace an existing run directory");
  std::string resume;
  run->add_option("--resume", resume,
                  "Continue the run in RUN_DIR from its newest valid checkpoint");
  run->add_option("--set", run_options.overrides,
                  "Change one key of the workflow, PATH=VALUE (aerodynamics.grid.level=coarse); "
                  "repeatable");

  gustwb::app::RenderOptions render_options;
  std::string camera;
  double deformation_scale = 0.0;
  auto* render = cli.add_subcommand(
      "render", "Draw the images and plots of a run again from its files (no solver)");
  render->add_option("RUN_DIR", render_options.run_dir, "A run directory")->required();
  render->add_option("--camera", camera, "Camera of 3D surface images (default: the run's)")
      ->check(CLI::IsMember({"top", "side", "front", "isometric"}));
  render
      ->add_option("--deformation-scale", deformation_scale,
                   "Magnification of the displacement (default: the run's)")
      ->check(CLI::PositiveNumber);
  render->add_flag("--plots-only", render_options.plots_only,
                   "Only the time-history plots, not the images of the field outputs");

  std::filesystem::path check_file;
  auto* check = cli.add_subcommand("check", "Validate a workflow and print it resolved");
  check->add_option("FILE", check_file, "Workflow file (YAML)")->required();
  std::vector<std::string> check_overrides;
  check->add_option("--set", check_overrides, "Change one key of the workflow, PATH=VALUE");

  std::string kind, name, section;
  auto* plugins = cli.add_subcommand("plugins", "List plugins, or show one's parameters");
  plugins->add_option("KIND", kind, "aerodynamics, flux, gust, structure or turbulence");
  plugins->add_option("NAME", name, "A plugin's name: show its parameters, nested ones too");
  plugins->add_option("SECTION", section,
                      "One nested section of its parameters (grid, viscous, loads.x ...)");

  gustwb::app::DampingOptions damping_options;
  double from = std::nan(""), to = std::nan("");
  auto* damping = cli.add_subcommand(
      "damping", "Frequencies and damping ratios in a history column (matrix pencil)");
  damping->add_option("RUN_DIR", damping_options.run_dir, "A run directory")->required();
  damping->add_option("--column", damping_options.column, "A column of history.csv: \"q2 [-]\"")
      ->required();
  damping->add_option("--from", from, "Window start, t [c/V]");
  damping->add_option("--to", to, "Window end, t [c/V]");
  damping->add_option("--order", damping_options.order, "Poles to fit (default: from the data)")
      ->check(CLI::NonNegativeNumber);

  gustwb::app::OverlayOptions overlay_options;
  auto* overlay = cli.add_subcommand(
      "overlay", "Several runs' histories in one set of plots, and their peaks (peaks.csv)");
  overlay->add_option("RUN_DIR", overlay_options.run_dirs, "Run directories, in legend order")
      ->required();
  overlay->add_option("--output,-o", overlay_options.output, "Folder for plots/ and peaks.csv")
      ->required();
  overlay->add_option("--label", overlay_options.labels,
                      "A run's legend entry, one for each run directory (default: case names)");
  overlay->add_option("--title", overlay_options.title, "The plots' title");
  overlay->add_flag("--compared", overlay_options.compared,
                    "Each run's compare_with histories too (history_<model>.csv)");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : gustwb::app::kExitBadInput;
  }
  if (*run) {
    if (!output.empty()) run_options.output = output;
    if (!resume.empty()) run_options.resume = resume;
    return gustwb::app::run(run_options);
  }
  if (*render) {
    if (!camera.empty()) render_options.camera = camera;
    if (deformation_scale > 0.0) render_options.deformation_scale = deformation_scale;
    return gustwb::app::render(render_options);
  }
  if (*check) return gustwb::app::check(check_file, check_overrides);
  if (*plugins) return gustwb::app::plugins(kind, name, section);
  if (*damping) {
    if (!std::isnan(from)) damping_options.from = from;
    if (!std::isnan(to)) damping_options.to = to;
    return gustwb::app::damping(damping_options);
  }
  if (*overlay) return gustwb::app::overlay(overlay_options);
  return gustwb::app::kExitBadInput;
}
