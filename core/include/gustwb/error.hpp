// gustwb::Error: the one exception type the core throws and plugins may throw across the
// plugin boundary. Every user-facing failure (bad input, a plugin that cannot load, a numerical
// guard) is reported through it with a message that names where, what, what was expected and
// what was found.
#pragma once

#include <string>
#include <vector>

#include "gustwb/export.hpp"

namespace gustwb {

// A place in an input file. line and column are 1-based; 0 means unknown.
struct GUSTWB_API SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  bool known() const { return line > 0; }
  // "file:line:column" (or just "file", or "" when nothing is known).
  std::string str() const;
};

class GUSTWB_API Error : public std::exception {
 public:
  explicit Error(std::string message);
  // Several diagnostics reported at once (e.g. every schema error of a workflow file).
  explicit Error(std::vector<std::string> diagnostics);
  ~Error() override;  // key function: vtable and typeinfo live in libgustwb_core only

  const char* what() const noexcept override { return what_.c_str(); }
  const std::vector<std::string>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<std::string> diagnostics_;
  std::string what_;
};

// A mistake in the input placed at its key (ParamSet::fail), wherever it is found: when a check
// can only be made once the models are bound (a gust against the grid's cells), the run stops
// with it as bad input (exit 1), not as a numerical stop.
class GUSTWB_API InputError : public Error {
 public:
  using Error::Error;
  ~InputError() override;
};

}  // namespace gustwb
