// Checks of the values given to the adapters' setters (std::invalid_argument, which the
// extension's SWIG wrappers raise as ValueError). Everything else is validated by the gimbalkit
// module's own Reset.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gkbsk {

inline std::string numText(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

inline double requireFinite(const char* name, double v) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument(std::string(name) + " must be finite, got " + numText(v));
  }
  return v;
}

inline double requirePositive(const char* name, double v) {
  if (!std::isfinite(v) || !(v > 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be finite and > 0, got " + numText(v));
  }
  return v;
}

}  // namespace gkbsk
