#include "split_rk4_bsk.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "modules/profile_stage_motion.h"
#include "split_protocol.h"

namespace gkbsk {

namespace {

template <typename Fn>
void forEachJumpProperty(const std::vector<DynamicObject*>& dyns, Fn&& fn) {
  const std::string prefix = kJumpPropertyPrefix;
  for (DynamicObject* dyn : dyns) {
    auto& props = dyn->dynManager.dynProperties;
    for (auto it = props.lower_bound(prefix);
         it != props.end() && it->first.compare(0, prefix.size(), prefix) == 0; ++it) {
      fn(it->second);
    }
  }
}

}  // namespace

svIntegratorSplitRK4::svIntegratorSplitRK4(DynamicObject* dyn) : svIntegratorRK4(dyn) {
  if (dyn == nullptr) {
    throw std::invalid_argument("svIntegratorSplitRK4: the DynamicObject must not be None");
  }
}

void svIntegratorSplitRK4::integrate(double currentTime, double timeStep) {
  const double t1 = currentTime + timeStep;
  jumps_.clear();
  forEachJumpProperty(dynPtrs, [&](const Eigen::MatrixXd& p) {
    for (Eigen::Index r = 1; r < p.rows(); ++r) {
      const double t = p(r, 0);
      const double tol = gimbalkit::stageSnapTolerance(t);
      if (t - currentTime > tol && t1 - t > tol) jumps_.push_back(t);
    }
  });
  std::sort(jumps_.begin(), jumps_.end());
  // Two effectors' copies of one instant (or instants closer than the tolerance) are one split.
  jumps_.erase(
      std::unique(jumps_.begin(), jumps_.end(),
                  [](double a, double b) { return b - a <= gimbalkit::stageSnapTolerance(b); }),
      jumps_.end());
  if (!jumps_.empty()) ++splitSteps_;
  double a = currentTime;
  auto subStep = [&](double b) {
    forEachJumpProperty(dynPtrs, [&](Eigen::MatrixXd& p) { p(0, 0) = a; });
    svIntegratorRK4::integrate(a, b - a);
    ++substeps_;
    a = b;
  };
  for (double b : jumps_) subStep(b);
  if (jumps_.empty()) {
    svIntegratorRK4::integrate(currentTime, timeStep);  // exactly Basilisk's step
    ++substeps_;
  } else {
    subStep(t1);
  }
}

}  // namespace gkbsk
