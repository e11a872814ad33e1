// gustwb::io::WriteError: a file gustwb writes could not be written (a full disk, a folder
// without permission, a rename that failed). A gustwb::Error of its own kind so that the command
// line can tell an I/O failure (exit 4) from bad input (1) and a numerical guard (2).
#pragma once

#include "gustwb/error.hpp"

namespace gustwb::io {

class WriteError : public Error {
 public:
  using Error::Error;
};

}  // namespace gustwb::io
