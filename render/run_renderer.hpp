// What a run writes besides its histories: the field outputs (VTK), their images and the
// time-history plots, in the run directory:
//
//   fields/   volume_<step>.vtm (+ volume_<step>/), wall_<step>.vtp, volume.pvd, wall.pvd
//   images/   pressure_<step>.png, mach_<step>.png (transonic), cp_<step>.png (2D),
//             deformation_<step>.png (a moving grid), grid_000000.png (3D),
//             mode_<i>_<name>.png (each elastic mode on the geometry's wing)
//   plots/    <quantity>.png: CL, CD, Cm, dn, z, theta, w_g, every q_i and F_i; CL_alpha.png and
//             Cm_alpha.png (a moving alpha); cf.png (a flat plate: friction_plots.hpp)
//
// Only a flow solver has fields; every run has plots. When no image can be drawn (no display
// and no Xvfb, or the drawing fails), the run goes on, writes its VTK and CSV files, and says
// once why there are no images.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <spdlog/logger.h>

#include "case/workflow.hpp"
#include "coupling/coupled_run.hpp"
#include "coupling/sweep.hpp"
#include "render/headless_display.hpp"
#include "render/image_settings.hpp"
#include "render/sweep_plots.hpp"

namespace gustwb::render {

struct FieldSnapshot;
class FieldSeries;

class RunRenderer {
 public:
  RunRenderer(const Workflow& workflow, const std::filesystem::path& run_dir,
              std::shared_ptr<spdlog::logger> log, std::optional<long long> resume_after);
  ~RunRenderer();

  // A field output of the running solver (RunControl::on_fields).
  void onFields(const OutputFrame& frame);
  // The images of a field output read back from its files (gustwb render).
  void drawImages(const FieldSnapshot& snapshot);
  // The structure's elastic modes as images of the wing (mode_images.hpp), once, at the start.
  void drawModes(const Workflow& workflow, const StructuralModel& structure);
  // A sweep's plots (sweep_plots.hpp), at its end.
  void drawSweep(const SweepSettings& sweep, const std::vector<SweepRow>& rows,
                 const std::vector<SweepHistory>& critical = {});
  // The plots of every history of the run; at the end of a run, or again later.
  void drawPlots(const std::string& main_label);
  // One log line: what was written, and what it cost per field output.
  void report() const;

  ImageSettings& settings() { return settings_; }

 private:
  bool displayReady();  // starts the display on first use; false (said once) when none
  void imagesFailed(const std::string& why);
  // The cruise's frame (step 0) from the run's files, or the snapshot itself when it is the
  // cruise or the files have none.
  FieldSnapshot cruiseOr(const FieldSnapshot& snapshot) const;

  std::string case_name_;
  std::filesystem::path run_dir_;
  std::shared_ptr<spdlog::logger> log_;
  ImageSettings settings_;
  bool images_ = true;
  std::unique_ptr<FieldSeries> series_;
  std::optional<long long> resume_after_;
  std::optional<double> plate_reynolds_;  // Re_c of a flat-plate run: its cf plot
  std::unique_ptr<HeadlessDisplay> display_;
  bool display_tried_ = false;
  long outputs_ = 0, frames_drawn_ = 0, images_written_ = 0, plots_written_ = 0;
  double vtk_seconds_ = 0.0, image_seconds_ = 0.0, plot_seconds_ = 0.0;
};

// A field output's part of a rank other than 0 under mpirun: the .vts of its blocks, in the run
// directory rank 0 chose (RunRenderer::onFields on rank 0, at the same output, writes the rest).
class RankFieldPieces {
 public:
  RankFieldPieces(const std::filesystem::path& run_dir, std::string case_name);
  ~RankFieldPieces();
  void onFields(const OutputFrame& frame);

 private:
  std::string case_name_;
  std::unique_ptr<FieldSeries> series_;
};

// The label of a run's main history in plots: "cfd (direct coupling)", "quasi_steady".
std::string runLabel(const Workflow& workflow);

// `gustwb render RUN_DIR`: the images of every field output and the plots again, from the
// files of a finished (or stopped) run.
void renderRunDirectory(const std::filesystem::path& run_dir, const Workflow& workflow,
                        const ImageSettings& settings, bool images_of_fields,
                        const std::shared_ptr<spdlog::logger>& log);

}  // namespace gustwb::render
