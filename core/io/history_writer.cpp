#include "io/history_writer.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

#include "gustwb/error.hpp"
#include "io/write_error.hpp"

namespace gustwb {

HistoryWriter::HistoryWriter(const std::filesystem::path& file, std::vector<std::string> columns,
                             std::optional<long long> resume_after)
    : file_(file), columns_(std::move(columns)) {
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i];
  header += '\n';
  if (resume_after) {
    // Keep the header and the rows up to the step resumed from; the run writes the rest again.
    std::string kept;
    if (std::FILE* in = std::fopen(file.c_str(), "r")) {
      char buffer[65536];
      std::string line;
      bool first = true;
      while (std::fgets(buffer, sizeof buffer, in)) {
        line += buffer;
        if (line.empty() || line.back() != '\n') continue;
        if (first) {
          if (line != header)
            throw Error(file.string() + ": its columns are not this run's; cannot resume into it");
          first = false;
        } else if (std::atoll(line.c_str()) > *resume_after) {
          break;
        }
        kept += line;
        line.clear();
      }
      std::fclose(in);
    }
    if (kept.empty()) kept = header;
    out_ = std::fopen(file.c_str(), "w");
    if (!out_)
      throw io::WriteError(file.string() +
                           ": cannot be written: " + std::string(std::strerror(errno)));
    if (std::fputs(kept.c_str(), out_) < 0 || std::fflush(out_) != 0)
      throw io::WriteError(file.string() + ": write failed: " + std::string(std::strerror(errno)));
    return;
  }
  out_ = std::fopen(file.c_str(), "w");
  if (!out_)
    throw io::WriteError(file.string() +
                         ": cannot be written: " + std::string(std::strerror(errno)));
  if (std::fputs(header.c_str(), out_) < 0 || std::fflush(out_) != 0)
    throw io::WriteError(file.string() + ": write failed: " + std::string(std::strerror(errno)));
}

HistoryWriter::~HistoryWriter() {
  if (out_) std::fclose(out_);
}

void HistoryWriter::write(std::span<const double> row) {
  if (row.size() != columns_.size())
    throw Error(file_.string() + ": a row of " + std::to_string(row.size()) + " values for " +
                std::to_string(columns_.size()) + " columns");
  std::string line;
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i) line += ',';
    line += fmt::format("{:.12g}", row[i]);
  }
  line += '\n';
  if (std::fputs(line.c_str(), out_) < 0 || std::fflush(out_) != 0)
    throw io::WriteError(file_.string() + ": write failed: " + std::string(std::strerror(errno)));
}

}  // namespace gustwb
