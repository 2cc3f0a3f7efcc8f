// Numbers in error messages: the shortest text that reads back as the same double.
#pragma once

#include <charconv>
#include <string>

namespace gimbalkit {

inline std::string formatDouble(double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, res.ptr);
}

}  // namespace gimbalkit
