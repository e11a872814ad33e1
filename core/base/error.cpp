#include "gustwb/error.hpp"

namespace gustwb {

std::string SourceLocation::str() const {
  if (file.empty() && !known()) return {};
  std::string out = file;
  if (known()) {
    out.append(1, ':').append(std::to_string(line));
    if (column > 0) out.append(1, ':').append(std::to_string(column));
  }
  return out;
}

Error::Error(std::string message) : diagnostics_{message}, what_(std::move(message)) {}

Error::Error(std::vector<std::string> diagnostics) : diagnostics_(std::move(diagnostics)) {
  for (std::size_t i = 0; i < diagnostics_.size(); ++i) {
    if (i > 0) what_ += '\n';
    what_ += diagnostics_[i];
  }
}

Error::~Error() = default;

InputError::~InputError() = default;

}  // namespace gustwb
