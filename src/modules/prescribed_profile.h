// Analytic prescribed-rotation profiles carried by PrescribedRotationProfileMsgPayload: conversion
// to and from RotationSegment lists and evaluation at any time of the payload's window.
//
// Semantics of a payload (times in ns in the payload, seconds in the functions; ns -> s by the
// framework's nano2sec, s -> ns by sec2nano):
// - segments are sorted, each has tf > t0, and a segment starts no earlier than the previous one
//   ends (adjacent segments may share an end point);
// - inside a segment the attitude is evaluateSegment (bang-bang principal angle, ERRATA item 3);
// - between segments and after the last one the body rests at the end attitude of the previous
//   segment, R(phiRef, axis) [P0M]; before the first segment it rests at sigma_PM_start;
// - the description is valid on [validFrom, validUntil] only: evaluating outside it throws.
// At a shared segment end point Limit::kLeft takes the earlier segment's end (deceleration) and
// Limit::kRight the later one's start (acceleration); rates there are zero either way.
#pragma once

#include <cstdint>
#include <vector>

#include "framework/messages.h"
#include "math/bang_bang.h"

namespace gimbalkit {

//! |axis| of a payload segment must be 1 within this.
constexpr double kProfileAxisNormTol = 1e-9;
//! [s] evaluation times may exceed the window [validFrom, validUntil] by this much (rounding of
//! ns to seconds).
constexpr double kProfileWindowTol_s = 1e-9;

//! Throw std::invalid_argument (message starting with `name`) unless the payload is well formed:
//! 0 <= numSegments <= kMaxProfileSegments, validFrom <= validUntil, finite entries, unit axes,
//! segments sorted and not overlapping, each with tf > t0.
void validatePrescribedProfile(const PrescribedRotationProfileMsgPayload& profile,
                               const char* name = "prescribed rotation profile");

//! Segments of the payload with times in seconds (validated first).
std::vector<RotationSegment> profileSegments(const PrescribedRotationProfileMsgPayload& profile);

//! Payload from segments with times in seconds (sec2nano: nearest whole ns), the window
//! [validFrom_ns, validUntil_ns] and the rest attitude before the first segment. Throws if there
//! are more than kMaxProfileSegments segments or the result would not validate.
PrescribedRotationProfileMsgPayload makePrescribedProfile(const std::vector<RotationSegment>& segs,
                                                          uint64_t validFrom_ns,
                                                          uint64_t validUntil_ns,
                                                          const Mat3& dcm_PM_start);

//! Attitude, rate and acceleration of the profile at t_s (seconds); `limit` picks the side at an
//! acceleration jump. Throws outside [validFrom, validUntil] (+- kProfileWindowTol_s).
RotationState evaluatePrescribedProfile(const PrescribedRotationProfileMsgPayload& profile,
                                        double t_s, Limit limit = Limit::kRight);

//! Every instant strictly inside (t0_s, t1_s) where the profile's acceleration may jump (each
//! segment's start, switch and end time), sorted ascending, without duplicates.
std::vector<double> profileBreakpoints(const PrescribedRotationProfileMsgPayload& profile,
                                       double t0_s, double t1_s);

}  // namespace gimbalkit
