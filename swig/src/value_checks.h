// Helpers of the adapters' setters: value checks (std::invalid_argument, which the extension's
// SWIG wrappers raise as ValueError) and table loading. Everything else is validated by the
// gimbalkit module's own Reset.
#pragma once

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "math/format.h"
#include "profiles/lookup_table.h"

namespace gkbsk {

using gimbalkit::formatDouble;

//! The lookup table in a CSV file, for the adapters' setTableFile, interpolated by
//! `interpolation`: "slerp" (sigma_rad must be 0) or "cubic" (sigma_rad > 0: smoothing spline).
inline std::shared_ptr<const gimbalkit::LookupTable> loadTable(const std::string& path, int eulerI,
                                                               int eulerJ, bool clamp,
                                                               const std::string& interpolation,
                                                               double sigma_rad) {
  if (interpolation != "slerp" && interpolation != "cubic") {
    throw std::invalid_argument("setTableFile: interpolation must be \"slerp\" or \"cubic\", got \"" +
                                interpolation + "\"");
  }
  gimbalkit::LookupTableOptions options;
  options.eulerI = eulerI;
  options.eulerJ = eulerJ;
  options.clamp = clamp;
  const gimbalkit::LookupTable table = gimbalkit::LookupTable::fromFile(path, options);
  if (interpolation == "slerp" && sigma_rad == 0.0) {
    return std::make_shared<const gimbalkit::LookupTable>(table);
  }
  return std::make_shared<const gimbalkit::LookupTable>(table.withInterpolation(
      interpolation == "cubic" ? gimbalkit::TableInterpolation::kCubic
                               : gimbalkit::TableInterpolation::kSlerp,
      sigma_rad));
}

inline double requireFinite(const char* name, double v) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument(std::string(name) + " must be finite, got " + formatDouble(v));
  }
  return v;
}

inline double requirePositive(const char* name, double v) {
  if (!std::isfinite(v) || !(v > 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be finite and > 0, got " +
                                formatDouble(v));
  }
  return v;
}

}  // namespace gkbsk
