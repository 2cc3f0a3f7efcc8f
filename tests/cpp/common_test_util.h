// Shared by the C++ suites: the text of an expected exception, and modules run in a fixed order
// as a task would.
#pragma once

#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>

namespace gimbalkit::test {

//! What f() throws as an E, or "no throw" (an exception of another type propagates).
template <class E = std::invalid_argument, class F>
std::string thrownMessage(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "no throw";
}

//! What module.Reset(0) throws, or "no throw".
template <class Module>
std::string resetError(Module& module) {
  return thrownMessage<std::exception>([&module] { module.Reset(0); });
}

//! modules[0].Reset(t), modules[1].Reset(t), ... in that order.
template <class... Modules>
void resetInOrder(uint64_t t, Modules&... modules) {
  (modules.Reset(t), ...);
}

//! modules[0].UpdateState(t), modules[1].UpdateState(t), ... in that order.
template <class... Modules>
void updateInOrder(uint64_t t, Modules&... modules) {
  (modules.UpdateState(t), ...);
}

}  // namespace gimbalkit::test
