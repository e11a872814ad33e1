// history.csv: one row a time step, a header of names with units in brackets. Each row is
// flushed as it is written, so a run that is stopped keeps every step it finished.
#pragma once

#include <cstdio>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace gustwb {

class HistoryWriter {
 public:
  // resume_after: continue a stopped run's file, keeping the rows of steps up to that one (the
  // file must have these columns); otherwise the file starts anew.
  HistoryWriter(const std::filesystem::path& file, std::vector<std::string> columns,
                std::optional<long long> resume_after = std::nullopt);
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;

  const std::vector<std::string>& columns() const { return columns_; }
  const std::filesystem::path& file() const { return file_; }
  void write(std::span<const double> row);

 private:
  std::filesystem::path file_;
  std::vector<std::string> columns_;
  std::FILE* out_ = nullptr;
};

}  // namespace gustwb
