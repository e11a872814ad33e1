// libFuzzer target: the modal plugin's Nastran reader on arbitrary text. The input is the punch
// file, the bulk data and (optionally) the f06, separated by NUL bytes. Any input must give
// modes or a gustwb::Error.
#include <cstddef>
#include <cstdint>
#include <string>

#include "gustwb/error.hpp"
#include "nastran_modes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  const auto a = all.find('\0');
  const auto b = a == std::string::npos ? a : all.find('\0', a + 1);
  const std::string punch = all.substr(0, a);
  const std::string bulk = a == std::string::npos ? std::string() : all.substr(a + 1, b - a - 1);
  std::optional<gustwb::modal::NastranText> f06;
  if (b != std::string::npos) f06 = gustwb::modal::NastranText{all.substr(b + 1), "fuzz.f06"};
  try {
    gustwb::modal::parseNastranModes({punch, "fuzz.pch"}, {bulk, "fuzz.bdf"}, f06,
                                     gustwb::modal::NastranUnits{}, 0.02);
  } catch (const gustwb::Error&) {
  }
  return 0;
}
