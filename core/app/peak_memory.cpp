#include "app/peak_memory.hpp"

#include <fstream>
#include <sstream>
#include <string>

namespace gustwb {

std::size_t peakResidentBytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) != 0) continue;
    std::istringstream in(line.substr(6));
    std::size_t kib = 0;
    in >> kib;  // "VmHWM:   123456 kB"
    return kib * 1024;
  }
  return 0;
}

}  // namespace gustwb
