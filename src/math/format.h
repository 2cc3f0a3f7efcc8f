// Numbers in error messages: the shortest text that reads back as the same double, and
// integer-ns instants as exact decimal seconds.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>

namespace gimbalkit {

inline std::string formatDouble(double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, res.ptr);
}

//! A value converted from the user's unit and back (rad -> deg): 12 significant digits, so that
//! 30 deg read as radians prints as 30, not 29.999999999999996.
inline std::string formatConverted(double x) {
  char buf[40];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x, std::chars_format::general, 12);
  return std::string(buf, res.ptr);
}

//! ns as exact decimal seconds without trailing zeros: 512300000000 -> "512.3".
inline std::string formatNanos(uint64_t ns) {
  std::string out = std::to_string(ns / 1000000000u);
  uint64_t frac = ns % 1000000000u;
  if (frac != 0) {
    std::string digits = std::to_string(frac);
    digits.insert(0, 9 - digits.size(), '0');
    digits.erase(digits.find_last_not_of('0') + 1);
    out += "." + digits;
  }
  return out;
}

}  // namespace gimbalkit
