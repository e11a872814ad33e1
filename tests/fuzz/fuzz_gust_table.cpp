// libFuzzer target: the gust_file plugin's table reader (x, y, u, v, w in CSV) on arbitrary text.
// Any input must give a table or a gustwb::Error.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "gust_table.hpp"
#include "gustwb/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    // The plugin's own bound on the rows (gust_file.cpp), smaller here for the fuzzer's speed.
    gustwb::gust_file::parseGustTable(in, "fuzz.csv", 4096);
  } catch (const gustwb::Error&) {
  }
  return 0;
}
