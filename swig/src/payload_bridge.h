// Field-by-field conversions between Basilisk's payloads (global namespace: Basilisk's own
// headers, and the extension's headers in swig/msgPayloadDefC) and gimbalkit's payloads
// (namespace gimbalkit, src/framework/messages.h), plus the helpers the adapters use to mirror a
// Basilisk input into a gimbalkit message and a gimbalkit output into a Basilisk message.
#pragma once

#include <cstdint>
#include <memory>

#include "architecture/messaging/messaging.h"
#include "architecture/msgPayloadDefC/MotorStepCommandMsgPayload.h"
#include "architecture/msgPayloadDefC/PrescribedRotationMsgPayload.h"
#include "architecture/msgPayloadDefC/PrescribedTranslationMsgPayload.h"
#include "architecture/msgPayloadDefC/StepperMotorMsgPayload.h"
#include "msgPayloadDefC/GimbalAnglesMsgPayload.h"
#include "msgPayloadDefC/GimbalMotionProfileMsgPayload.h"
#include "msgPayloadDefC/GimbalTipTiltRefMsgPayload.h"
#include "msgPayloadDefC/MotorStepCountsMsgPayload.h"
#include "msgPayloadDefC/PrescribedRotationProfileMsgPayload.h"
#include "msgPayloadDefC/StepperMotorProfileMsgPayload.h"

#include "framework/message.h"
#include "framework/messages.h"

namespace gkbsk {

// A field added on one side only changes the size: caught here rather than copied silently.
static_assert(sizeof(::MotorStepCommandMsgPayload) ==
              sizeof(gimbalkit::MotorStepCommandMsgPayload));
static_assert(sizeof(::StepperMotorMsgPayload) == sizeof(gimbalkit::StepperMotorMsgPayload));
static_assert(sizeof(::PrescribedRotationMsgPayload) ==
              sizeof(gimbalkit::PrescribedRotationMsgPayload));
static_assert(sizeof(::PrescribedTranslationMsgPayload) ==
              sizeof(gimbalkit::PrescribedTranslationMsgPayload));
static_assert(sizeof(::StepperMotorProfileMsgPayload) ==
              sizeof(gimbalkit::StepperMotorProfileMsgPayload));
static_assert(sizeof(::GimbalAnglesMsgPayload) == sizeof(gimbalkit::GimbalAnglesMsgPayload));
static_assert(sizeof(::MotorStepCountsMsgPayload) == sizeof(gimbalkit::MotorStepCountsMsgPayload));
static_assert(sizeof(::GimbalTipTiltRefMsgPayload) ==
              sizeof(gimbalkit::GimbalTipTiltRefMsgPayload));
static_assert(sizeof(::PrescribedRotationSegmentPayload) ==
              sizeof(gimbalkit::PrescribedRotationSegmentPayload));
static_assert(sizeof(::PrescribedRotationProfileMsgPayload) ==
              sizeof(gimbalkit::PrescribedRotationProfileMsgPayload));
static_assert(GK_MAX_PROFILE_SEGMENTS == gimbalkit::kMaxProfileSegments);
static_assert(sizeof(::GimbalMotionProfileMsgPayload) ==
              sizeof(gimbalkit::GimbalMotionProfileMsgPayload));

inline void copy3(const double (&from)[3], double (&to)[3]) {
  to[0] = from[0];
  to[1] = from[1];
  to[2] = from[2];
}

// ---- Basilisk -> gimbalkit --------------------------------------------------------------------

inline gimbalkit::MotorStepCommandMsgPayload toGk(const ::MotorStepCommandMsgPayload& b) {
  gimbalkit::MotorStepCommandMsgPayload g;
  g.stepsCommanded = b.stepsCommanded;
  return g;
}

inline gimbalkit::StepperMotorMsgPayload toGk(const ::StepperMotorMsgPayload& b) {
  gimbalkit::StepperMotorMsgPayload g;
  g.theta = b.theta;
  g.thetaDot = b.thetaDot;
  g.thetaDDot = b.thetaDDot;
  g.stepsCommanded = b.stepsCommanded;
  g.stepCount = b.stepCount;
  return g;
}

inline gimbalkit::StepperMotorProfileMsgPayload toGk(const ::StepperMotorProfileMsgPayload& b) {
  gimbalkit::StepperMotorProfileMsgPayload g;
  g.stepPosition = b.stepPosition;
  g.moving = b.moving;
  g.stepStartTime = b.stepStartTime;
  g.stepDuration = b.stepDuration;
  g.thetaStepStart = b.thetaStepStart;
  g.stepAngle = b.stepAngle;
  g.stepsRemaining = b.stepsRemaining;
  g.stepsPending = b.stepsPending;
  g.stepsPendingStart = b.stepsPendingStart;
  return g;
}

inline gimbalkit::MotorStepCountsMsgPayload toGk(const ::MotorStepCountsMsgPayload& b) {
  gimbalkit::MotorStepCountsMsgPayload g;
  g.motor1Steps = b.motor1Steps;
  g.motor2Steps = b.motor2Steps;
  return g;
}

inline gimbalkit::GimbalTipTiltRefMsgPayload toGk(const ::GimbalTipTiltRefMsgPayload& b) {
  gimbalkit::GimbalTipTiltRefMsgPayload g;
  g.tipRef = b.tipRef;
  g.tiltRef = b.tiltRef;
  return g;
}

inline gimbalkit::PrescribedTranslationMsgPayload toGk(const ::PrescribedTranslationMsgPayload& b) {
  gimbalkit::PrescribedTranslationMsgPayload g;
  copy3(b.r_PM_M, g.r_PM_M);
  copy3(b.rPrime_PM_M, g.rPrime_PM_M);
  copy3(b.rPrimePrime_PM_M, g.rPrimePrime_PM_M);
  return g;
}

inline gimbalkit::PrescribedRotationProfileMsgPayload toGk(
    const ::PrescribedRotationProfileMsgPayload& b) {
  gimbalkit::PrescribedRotationProfileMsgPayload g;
  g.validFrom = b.validFrom;
  g.validUntil = b.validUntil;
  copy3(b.sigma_PM_start, g.sigma_PM_start);
  g.numSegments = b.numSegments;
  for (int k = 0; k < GK_MAX_PROFILE_SEGMENTS; ++k) {
    g.segments[k].t0 = b.segments[k].t0;
    g.segments[k].tf = b.segments[k].tf;
    copy3(b.segments[k].sigma_P0M, g.segments[k].sigma_P0M);
    copy3(b.segments[k].axis_P, g.segments[k].axis_P);
    g.segments[k].phiRef = b.segments[k].phiRef;
    g.segments[k].joint = b.segments[k].joint;
    g.segments[k].jointAngle = b.segments[k].jointAngle;
  }
  return g;
}

inline gimbalkit::GimbalMotionProfileMsgPayload toGk(const ::GimbalMotionProfileMsgPayload& b) {
  gimbalkit::GimbalMotionProfileMsgPayload g;
  g.validFrom = b.validFrom;
  g.validUntil = b.validUntil;
  g.kinematics = b.kinematics;
  g.clampToTable = b.clampToTable;
  g.tableFingerprint = b.tableFingerprint;
  g.motor1 = toGk(b.motor1);
  g.motor2 = toGk(b.motor2);
  return g;
}

// ---- gimbalkit -> Basilisk --------------------------------------------------------------------

inline ::MotorStepCommandMsgPayload toBsk(const gimbalkit::MotorStepCommandMsgPayload& g) {
  ::MotorStepCommandMsgPayload b{};
  b.stepsCommanded = g.stepsCommanded;
  return b;
}

inline ::StepperMotorMsgPayload toBsk(const gimbalkit::StepperMotorMsgPayload& g) {
  ::StepperMotorMsgPayload b{};
  b.theta = g.theta;
  b.thetaDot = g.thetaDot;
  b.thetaDDot = g.thetaDDot;
  b.stepsCommanded = g.stepsCommanded;
  b.stepCount = g.stepCount;
  return b;
}

inline ::StepperMotorProfileMsgPayload toBsk(const gimbalkit::StepperMotorProfileMsgPayload& g) {
  ::StepperMotorProfileMsgPayload b{};
  b.stepPosition = g.stepPosition;
  b.moving = g.moving;
  b.stepStartTime = g.stepStartTime;
  b.stepDuration = g.stepDuration;
  b.thetaStepStart = g.thetaStepStart;
  b.stepAngle = g.stepAngle;
  b.stepsRemaining = g.stepsRemaining;
  b.stepsPending = g.stepsPending;
  b.stepsPendingStart = g.stepsPendingStart;
  return b;
}

inline ::PrescribedRotationMsgPayload toBsk(const gimbalkit::PrescribedRotationMsgPayload& g) {
  ::PrescribedRotationMsgPayload b{};
  copy3(g.omega_PM_P, b.omega_PM_P);
  copy3(g.omegaPrime_PM_P, b.omegaPrime_PM_P);
  copy3(g.sigma_PM, b.sigma_PM);
  return b;
}

inline ::PrescribedTranslationMsgPayload toBsk(
    const gimbalkit::PrescribedTranslationMsgPayload& g) {
  ::PrescribedTranslationMsgPayload b{};
  copy3(g.r_PM_M, b.r_PM_M);
  copy3(g.rPrime_PM_M, b.rPrime_PM_M);
  copy3(g.rPrimePrime_PM_M, b.rPrimePrime_PM_M);
  return b;
}

inline ::PrescribedRotationProfileMsgPayload toBsk(
    const gimbalkit::PrescribedRotationProfileMsgPayload& g) {
  ::PrescribedRotationProfileMsgPayload b{};
  b.validFrom = g.validFrom;
  b.validUntil = g.validUntil;
  copy3(g.sigma_PM_start, b.sigma_PM_start);
  b.numSegments = g.numSegments;
  for (int k = 0; k < GK_MAX_PROFILE_SEGMENTS; ++k) {
    b.segments[k].t0 = g.segments[k].t0;
    b.segments[k].tf = g.segments[k].tf;
    copy3(g.segments[k].sigma_P0M, b.segments[k].sigma_P0M);
    copy3(g.segments[k].axis_P, b.segments[k].axis_P);
    b.segments[k].phiRef = g.segments[k].phiRef;
    b.segments[k].joint = g.segments[k].joint;
    b.segments[k].jointAngle = g.segments[k].jointAngle;
  }
  return b;
}

inline ::GimbalMotionProfileMsgPayload toBsk(const gimbalkit::GimbalMotionProfileMsgPayload& g) {
  ::GimbalMotionProfileMsgPayload b{};
  b.validFrom = g.validFrom;
  b.validUntil = g.validUntil;
  b.kinematics = g.kinematics;
  b.clampToTable = g.clampToTable;
  b.tableFingerprint = g.tableFingerprint;
  b.motor1 = toBsk(g.motor1);
  b.motor2 = toBsk(g.motor2);
  return b;
}

inline ::GimbalAnglesMsgPayload toBsk(const gimbalkit::GimbalAnglesMsgPayload& g) {
  ::GimbalAnglesMsgPayload b{};
  b.tip = g.tip;
  b.tilt = g.tilt;
  b.tipDot = g.tipDot;
  b.tiltDot = g.tiltDot;
  return b;
}

// ---- mirrors ----------------------------------------------------------------------------------

//! Copy a linked, written Basilisk input into the gimbalkit message a core module reads, with
//! the writer's time: the core then sees exactly the writes the Basilisk input saw (a command is
//! new when its timeWritten changes). Returns whether there was something to copy.
template <typename B, typename G>
bool mirrorInput(ReadFunctor<B>& in, gimbalkit::Message<G>& mirror) {
  if (!in.isLinked() || !in.isWritten()) return false;
  mirror.write(toGk(in()), in.moduleID(), in.timeWritten());
  return true;
}

//! Write a core module's output (when it has been written) to the Basilisk output at `nanos`.
template <typename G, typename B>
void publishOutput(const gimbalkit::Message<G>& from, Message<B>& out, int64_t moduleID,
                   uint64_t nanos) {
  if (!from.isWritten()) return;
  B payload = toBsk(from.read());
  out.write(&payload, moduleID, nanos);
}

//! At Reset: subscribe the core input to a fresh mirror when the Basilisk input is linked, and
//! leave it unconnected otherwise (the core then names the port itself if it is required).
//! A fresh mirror holds nothing written before the Reset.
template <typename B, typename G>
std::unique_ptr<gimbalkit::Message<G>> linkMirror(ReadFunctor<B>& bskIn,
                                                  gimbalkit::ReadFunctor<G>& coreIn) {
  if (!bskIn.isLinked()) {
    coreIn.unsubscribe();
    return nullptr;
  }
  auto mirror = std::make_unique<gimbalkit::Message<G>>();
  coreIn.subscribeTo(mirror.get());
  return mirror;
}

//! mirrorInput for an input that may be unconnected (null mirror).
template <typename B, typename G>
void mirrorIfLinked(ReadFunctor<B>& in, const std::unique_ptr<gimbalkit::Message<G>>& mirror) {
  if (mirror) mirrorInput(in, *mirror);
}

}  // namespace gkbsk
