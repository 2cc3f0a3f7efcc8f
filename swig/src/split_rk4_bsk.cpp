#include "split_rk4_bsk.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "architecture/utilities/avsEigenMRP.h"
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

// [s] The hub state names in a velocity-jump property's name (split_protocol.h).
struct HubStateNames {
  std::string velocity, omega, sigma;
};
std::optional<HubStateNames> hubStateNames(const std::string& key) {
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  for (;;) {
    const auto end = key.find(kVelocityJumpNameSeparator, start);
    parts.push_back(key.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (parts.size() != 4) return std::nullopt;  // prefix + id, velocity, omega, sigma
  return HubStateNames{parts[1], parts[2], parts[3]};
}

}  // namespace

void svIntegratorSplitRK4::applyVelocityJumps(double b) {
  const std::string prefix = kVelocityJumpPropertyPrefix;
  const double tol = gimbalkit::stageSnapTolerance(b);
  for (DynamicObject* dyn : dynPtrs) {
    auto& props = dyn->dynManager.dynProperties;
    for (auto it = props.lower_bound(prefix);
         it != props.end() && it->first.compare(0, prefix.size(), prefix) == 0; ++it) {
      Eigen::MatrixXd& p = it->second;
      for (Eigen::Index r = 0; r < p.rows(); ++r) {
        if (p(r, 1) != 1.0 || !(std::abs(p(r, 0) - b) <= tol)) continue;
        const std::optional<HubStateNames> names = hubStateNames(it->first);
        StateData* v = names ? dyn->dynManager.getStateObject(names->velocity) : nullptr;
        StateData* w = names ? dyn->dynManager.getStateObject(names->omega) : nullptr;
        StateData* s = names ? dyn->dynManager.getStateObject(names->sigma) : nullptr;
        if (!v || !w || !s) {
          throw std::runtime_error("svIntegratorSplitRK4: property \"" + it->first +
                                   "\" names no hub velocity, omega and sigma states");
        }
        Eigen::MRPd sigma_BN;
        sigma_BN = Eigen::Vector3d(s->getStateReference().col(0).head<3>());
        const Eigen::Matrix3d dcm_NB = sigma_BN.toRotationMatrix();  // Basilisk's: [NB]
        const Eigen::Vector3d dv_B = p.block<1, 3>(r, 2).transpose();
        const Eigen::Vector3d dw_B = p.block<1, 3>(r, 5).transpose();
        Eigen::MatrixXd vNew = v->getState();
        vNew.col(0).head<3>() += dcm_NB * dv_B;
        v->setState(vNew);
        Eigen::MatrixXd wNew = w->getState();
        wNew.col(0).head<3>() += dw_B;
        w->setState(wNew);
        p(r, 1) = 0.0;
        ++velocityJumps_;
      }
    }
  }
}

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
  // A velocity jump at a sub-step's end, t1 included, is applied right after it (the stage that
  // closed the sub-step there armed it), so the state the step returns goes with the motion
  // after every jump up to t1.
  auto subStep = [&](double b) {
    forEachJumpProperty(dynPtrs, [&](Eigen::MatrixXd& p) { p(0, 0) = a; });
    svIntegratorRK4::integrate(a, b - a);
    ++substeps_;
    if (applyVelocityJumps_) applyVelocityJumps(b);
    a = b;
  };
  for (double b : jumps_) subStep(b);
  if (jumps_.empty()) {
    svIntegratorRK4::integrate(currentTime, timeStep);  // exactly Basilisk's step
    ++substeps_;
    if (applyVelocityJumps_) applyVelocityJumps(t1);
  } else {
    subStep(t1);
  }
}

}  // namespace gkbsk
