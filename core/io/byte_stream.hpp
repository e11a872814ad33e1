// Bytes in and out, for checkpoints and solution files: fixed-size values in the machine's own
// representation (little-endian doubles and integers on every platform gustwb builds for),
// length-prefixed lists and strings. A reader never reads past its end: it throws gustwb::Error
// naming what it was reading.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "gustwb/error.hpp"

namespace gustwb::io {

class ByteWriter {
 public:
  template <class T>
  void put(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    out_.append(b, sizeof(T));
  }
  void putDoubles(std::span<const double> values) {
    put<std::uint64_t>(values.size());
    out_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  }
  void putString(std::string_view s) {
    put<std::uint64_t>(s.size());
    out_.append(s.data(), s.size());
  }
  const std::string& bytes() const { return out_; }
  // The bytes, moved out (the writer is empty after).
  std::string release() { return std::move(out_); }
  // Room for this many bytes in all (a writer that knows its size copies nothing as it grows).
  void reserve(std::size_t n) { out_.reserve(n); }

 private:
  std::string out_;
};

class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string what) : in_(bytes), what_(std::move(what)) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::vector<double> getDoubles() {
    const auto n = get<std::uint64_t>();
    if (n > (in_.size() - at_) / sizeof(double)) fail("a list longer than the data");
    std::vector<double> v(n);
    std::memcpy(v.data(), in_.data() + at_, n * sizeof(double));
    at_ += n * sizeof(double);
    return v;
  }
  std::string getString() {
    const auto n = get<std::uint64_t>();
    if (n > in_.size() - at_) fail("a string longer than the data");
    std::string s(in_.substr(at_, n));
    at_ += n;
    return s;
  }
  bool done() const { return at_ == in_.size(); }
  [[noreturn]] void fail(const std::string& why) const {
    throw Error(what_ + ": " + why + " (at byte " + std::to_string(at_) + ")");
  }

 private:
  void need(std::size_t n) const {
    if (n > in_.size() - at_) fail("truncated");
  }
  std::string_view in_;
  std::size_t at_ = 0;
  std::string what_;
};

// FNV-1a, 64 bits: the checksum of checkpoints and solution files; `h` the hash of the bytes
// before these (the offset basis to begin with), so that a file's pieces hash as one.
inline constexpr std::uint64_t kFnv1aBasis = 1469598103934665603ull;
inline std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = kFnv1aBasis) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace gustwb::io
