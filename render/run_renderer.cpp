#include "render/run_renderer.hpp"

#include <exception>

#include <fmt/format.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>

#include "aero/cfd_model.hpp"
#include "gustwb/error.hpp"
#include "parallel/ranks.hpp"
#include "render/convergence_plots.hpp"
#include "render/field_images.hpp"
#include "render/field_series.hpp"
#include "render/friction_plots.hpp"
#include "render/history_plots.hpp"
#include "render/mode_images.hpp"
#include "render/section_plots.hpp"
#include "render/spectra_plots.hpp"
#include "render/sweep_plots.hpp"

namespace gustwb::render {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// VTK's warnings go to the run's log, not to stderr in the middle of the progress lines.
class LogOutputWindow : public vtkOutputWindow {
 public:
  static LogOutputWindow* New() { return new LogOutputWindow; }
  void DisplayText(const char* text) override {
    if (log_) log_->debug("VTK: {}", text);
  }
  void DisplayErrorText(const char* text) override { DisplayText(text); }
  void DisplayWarningText(const char* text) override { DisplayText(text); }
  void DisplayGenericWarningText(const char* text) override { DisplayText(text); }
  void DisplayDebugText(const char* text) override { DisplayText(text); }
  static void route(std::shared_ptr<spdlog::logger> log) {
    log_ = std::move(log);
    vtkNew<LogOutputWindow> window;
    vtkOutputWindow::SetInstance(window);
  }

 private:
  static inline std::shared_ptr<spdlog::logger> log_;
};

}  // namespace

std::string runLabel(const Workflow& wf) {
  const std::string name = wf.aerodynamics.entry ? wf.aerodynamics.entry->name : "this run";
  return name == "cfd" ? "cfd (direct coupling)" : name;
}

RunRenderer::RunRenderer(const Workflow& wf, const std::filesystem::path& run_dir,
                         std::shared_ptr<spdlog::logger> log, std::optional<long long> resume_after)
    : case_name_(wf.case_name),
      run_dir_(run_dir),
      log_(std::move(log)),
      images_(wf.output.images),
      resume_after_(resume_after) {
  settings_.camera = wf.output.camera;
  settings_.deformation_scale = wf.output.deformation_scale;
  settings_.cp_range = wf.output.cp_range;
  // A flat plate's skin friction is drawn against its correlations (friction_plots.hpp).
  const ParamSet& aero = wf.aerodynamics.params;
  if (aero.has("grid") && aero.section("grid").has("generator") &&
      aero.section("grid").string("generator") == "flat_plate")
    plate_reynolds_ = wf.reference.reynolds();
  LogOutputWindow::route(log_);
}

RunRenderer::~RunRenderer() = default;

bool RunRenderer::displayReady() {
  if (!images_) return false;
  if (!display_tried_) {
    display_tried_ = true;
    display_ = std::make_unique<HeadlessDisplay>();
    if (display_->available()) {
      log_->info("images drawn on {}", display_->how());
    } else {
      log_->warn("{}; the VTK and CSV files are written all the same", display_->reason());
      images_ = false;
    }
  }
  return images_;
}

void RunRenderer::imagesFailed(const std::string& why) {
  log_->warn("no more images in this run: {}; the VTK and CSV files are written all the same", why);
  images_ = false;
}

namespace {

FrameInfo frameInfo(const OutputFrame& frame, const CfdModel& cfd, const std::string& case_name) {
  FrameInfo info;
  info.case_name = case_name;
  info.step = frame.step;
  info.t = frame.t;
  info.t_s = frame.t_s;
  info.cl = frame.loads ? frame.loads->cl : 0.0;
  info.chord_m = cfd.reference().chord;
  info.moving = cfd.gridMoves();
  return info;
}

// Whether any block of the volume is held by another rank (null here).
bool partial(vtkMultiBlockDataSet* volume) {
  for (unsigned b = 0; b < volume->GetNumberOfBlocks(); ++b)
    if (!volume->GetBlock(b)) return true;
  return false;
}

}  // namespace

void RunRenderer::onFields(const OutputFrame& frame) {
  const auto* cfd = dynamic_cast<const CfdModel*>(frame.aerodynamics);
  if (!cfd) return;  // no flow, no fields
  const auto t0 = Clock::now();
  FieldSnapshot snapshot = takeSnapshot(*cfd, frameInfo(frame, *cfd, case_name_));
  if (!series_)
    series_ =
        std::make_unique<FieldSeries>(run_dir_ / "fields", resume_after_, parallel::Ranks::world());
  series_->write(snapshot);
  vtk_seconds_ += since(t0);
  ++outputs_;
  // Under mpirun this rank holds its own blocks only: the images that draw the volume (a
  // section's field, the 3D grid at the cruise) read it back from the files just written.
  if (partial(snapshot.volume) && (snapshot.info.section_2d || snapshot.info.step == 0) &&
      displayReady())
    snapshot.volume = readVolume(run_dir_ / "fields", snapshot.info.step);
  drawImages(snapshot);
}

RankFieldPieces::RankFieldPieces(const std::filesystem::path& run_dir, std::string case_name)
    : case_name_(std::move(case_name)),
      series_(std::make_unique<FieldSeries>(run_dir / "fields", std::nullopt,
                                            parallel::Ranks::world())) {}

RankFieldPieces::~RankFieldPieces() = default;

void RankFieldPieces::onFields(const OutputFrame& frame) {
  const auto* cfd = dynamic_cast<const CfdModel*>(frame.aerodynamics);
  if (!cfd) return;
  series_->write(takeSnapshot(*cfd, frameInfo(frame, *cfd, case_name_)));
}

void RunRenderer::drawImages(const FieldSnapshot& snapshot) {
  if (!displayReady()) return;
  const auto t0 = Clock::now();
  const std::filesystem::path folder = run_dir_ / "images";
  const std::string tag = fmt::format("{:06d}", snapshot.info.step);
  ++frames_drawn_;
  try {
    std::filesystem::create_directories(folder);
    // One Cp range over the series (issue 21): the workflow's, or the cruise's, read back from
    // its files when this run resumes past it.
    if (!settings_.cp_range) settings_.cp_range = cpRange(cruiseOr(snapshot));
    writePressureImage(snapshot, settings_, folder / ("pressure_" + tag + ".png"));
    ++images_written_;
    if (transonic(snapshot)) {
      writeMachImage(snapshot, settings_, folder / ("mach_" + tag + ".png"));
      ++images_written_;
    }
    if (snapshot.info.section_2d) {
      writePressureChart(snapshot, folder / ("cp_" + tag + ".png"));
      ++images_written_;
    } else if (snapshot.info.step == 0) {
      writeGridImage(snapshot, settings_, folder / ("grid_" + tag + ".png"));
      ++images_written_;
    }
    // A grid that never moves has no deformation to draw (issue 21: an empty image a frame).
    if (snapshot.info.moving) {
      writeDeformationImage(snapshot, settings_, folder / ("deformation_" + tag + ".png"));
      ++images_written_;
    }
  } catch (const Error& e) {
    imagesFailed(e.what());
  } catch (const std::exception& e) {
    imagesFailed(e.what());
  }
  image_seconds_ += since(t0);
}

FieldSnapshot RunRenderer::cruiseOr(const FieldSnapshot& snapshot) const {
  const auto fields = run_dir_ / "fields";
  if (snapshot.info.step == 0 || !std::filesystem::exists(fields / "wall_000000.vtp"))
    return snapshot;
  return readSnapshot(fields, "wall_000000.vtp");
}

void RunRenderer::drawModes(const Workflow& wf, const StructuralModel& structure) {
  if (!wf.geometry.present || !displayReady()) return;
  const auto t0 = Clock::now();
  try {
    images_written_ += long(writeModeImages(wf.geometry.geometry, structure, wf.reference,
                                            case_name_, settings_, run_dir_ / "images")
                                .size());
  } catch (const Error& e) {
    imagesFailed(e.what());
  } catch (const std::exception& e) {
    imagesFailed(e.what());
  }
  image_seconds_ += since(t0);
}

void RunRenderer::drawSweep(const SweepSettings& sweep, const std::vector<SweepRow>& rows,
                            const std::vector<SweepHistory>& critical) {
  if (!displayReady()) return;
  const auto t0 = Clock::now();
  try {
    plots_written_ +=
        long(writeSweepPlots(sweep, rows, case_name_, run_dir_ / "plots", critical).size());
  } catch (const Error& e) {
    imagesFailed(e.what());
  } catch (const std::exception& e) {
    imagesFailed(e.what());
  }
  plot_seconds_ += since(t0);
}

void RunRenderer::drawPlots(const std::string& main_label) {
  if (!displayReady()) return;
  const auto t0 = Clock::now();
  try {
    const auto runs = findHistories(run_dir_, main_label);
    plots_written_ += long(writeHistoryPlots(runs, case_name_, run_dir_ / "plots").size());
    plots_written_ += long(writeSectionPlots(run_dir_, case_name_).size());
    plots_written_ += long(writeConvergencePlots(run_dir_, case_name_).size());
    plots_written_ += long(writeSpectraPlots(run_dir_, case_name_).size());
    if (plate_reynolds_)
      plots_written_ += writeFrictionPlot(run_dir_, case_name_, *plate_reynolds_) ? 1 : 0;
  } catch (const Error& e) {
    imagesFailed(e.what());
  } catch (const std::exception& e) {
    imagesFailed(e.what());
  }
  plot_seconds_ += since(t0);
}

void RunRenderer::report() const {
  if (outputs_ > 0)
    log_->info("wrote {} field outputs to {} ({:.0f} ms VTK a output)", outputs_,
               (run_dir_ / "fields").string(), 1e3 * vtk_seconds_ / double(outputs_));
  if (images_written_ > 0)
    log_->info("drew {} images into {} ({:.0f} ms a field output)", images_written_,
               (run_dir_ / "images").string(),
               1e3 * image_seconds_ / double(std::max(frames_drawn_, 1L)));
  if (plots_written_ > 0)
    log_->info("drew {} plots into {} ({:.2f} s)", plots_written_, (run_dir_ / "plots").string(),
               plot_seconds_);
}

void renderRunDirectory(const std::filesystem::path& run_dir, const Workflow& wf,
                        const ImageSettings& settings, bool images_of_fields,
                        const std::shared_ptr<spdlog::logger>& log) {
  Workflow drawing = wf;
  drawing.output.images = true;
  RunRenderer renderer(drawing, run_dir, log, std::nullopt);
  renderer.settings() = settings;
  const std::filesystem::path fields = run_dir / "fields";
  if (images_of_fields && std::filesystem::exists(fields / "wall.pvd")) {
    const auto walls = readPvd(fields / "wall.pvd");
    for (std::size_t n = 0; n < walls.size(); ++n) {
      const FieldSnapshot snapshot = readSnapshot(fields, walls[n].file);
      renderer.drawImages(snapshot);
    }
  }
  renderer.drawPlots(runLabel(wf));
  renderer.report();
}

}  // namespace gustwb::render
