// The log of a command: the console from the start; the run's log file joins the same
// distributing sink once the run directory exists, so the loggers handed to plugins before then
// write to it too.
#pragma once

#include <filesystem>
#include <memory>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/dist_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace gustwb::app {

struct RunLog {
  std::shared_ptr<spdlog::sinks::dist_sink_mt> sinks =
      std::make_shared<spdlog::sinks::dist_sink_mt>();
  std::shared_ptr<spdlog::logger> log;

  RunLog() {
    auto console = std::make_shared<spdlog::sinks::stdout_color_sink_mt>();
    console->set_level(spdlog::level::info);
    console->set_pattern("%^%l%$ %v");
    sinks->add_sink(console);
    log = std::make_shared<spdlog::logger>("gustwb", sinks);
    log->set_level(spdlog::level::debug);
    log->flush_on(spdlog::level::info);
  }
  // A rank but the first of an MPI run: only its errors reach the console, marked with the rank
  // (rank 0 writes the log).
  void quietRank(int rank) {
    auto& console = sinks->sinks().front();
    console->set_level(spdlog::level::err);
    console->set_pattern("%^%l%$ rank " + std::to_string(rank) + ": %v");
  }
  // A rank but the first, of a command whose every message rank 0 gives (a sweep's): nothing on
  // the console (its cases' runs say their errors themselves).
  void silentRank() { sinks->sinks().front()->set_level(spdlog::level::off); }
  // truncate: a new run's log; a resumed run appends to the first part's.
  void addFile(const std::filesystem::path& file, bool truncate = true) {
    auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(file.string(), truncate);
    sink->set_level(spdlog::level::debug);
    sink->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%n] [%l] %v");
    sinks->add_sink(sink);
  }
};

}  // namespace gustwb::app
