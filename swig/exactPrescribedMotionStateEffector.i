// SWIG interface of gimbalkit_bsk.exactPrescribedMotionStateEffector (a bsk-sdk extension module;
// see docs/basilisk.md): a Basilisk StateEffector evaluating the analytic profile at every stage.
%module exactPrescribedMotionStateEffector

%{
#include "exact_prescribed_effector_bsk.h"
%}

%pythoncode %{
from Basilisk.architecture.swig_common_model import *
%}

%include "std_string.i"
%include "stdint.i"
%include "swig_conly_data.i"
%include "swig_eigen.i"
%include "sys_model.i"

%include "architecture/utilities/bskException.swg"
%default_bsk_exception(
    catch (const std::invalid_argument& e) { SWIG_exception(SWIG_ValueError, e.what()); }
    catch (const std::exception& e) { SWIG_exception(SWIG_RuntimeError, e.what()); });

// Basilisk's StateEffector, so that Spacecraft.addStateEffector accepts the class.
%include "simulation/dynamics/_GeneralModuleFiles/stateEffector.h"
%include "gimbal_table.h"
%include "exact_prescribed_effector_bsk.h"

// Basilisk's payloads (message types shared with Basilisk.architecture.messaging).
%include "architecture/msgPayloadDefC/PrescribedRotationMsgPayload.h"
struct PrescribedRotationMsg_C;
%include "architecture/msgPayloadDefC/PrescribedTranslationMsgPayload.h"
struct PrescribedTranslationMsg_C;
%include "architecture/msgPayloadDefC/SCStatesMsgPayload.h"
struct SCStatesMsg_C;

// The extension's payloads (message types of gimbalkit_bsk.messaging).
%include "msgPayloadDefC/PrescribedRotationProfileMsgPayload.h"
%include "msgPayloadDefC/MountReactionMsgPayload.h"
%include "msgPayloadDefC/StepperMotorProfileMsgPayload.h"
%include "msgPayloadDefC/GimbalMotionProfileMsgPayload.h"

// A payload's segments array is not indexable from Python: these read and write one entry.
%inline %{
namespace gkbsk {
inline void checkSegmentIndex(int k) {
  if (k < 0 || k >= GK_MAX_PROFILE_SEGMENTS) {
    throw std::invalid_argument("segment index k must be in [0, " +
                                std::to_string(GK_MAX_PROFILE_SEGMENTS - 1) + "], got " +
                                std::to_string(k));
  }
}
//! profile.segments[k] = segment (numSegments is not changed).
void setProfileSegment(PrescribedRotationProfileMsgPayload& profile, int k,
                       const PrescribedRotationSegmentPayload& segment) {
  checkSegmentIndex(k);
  profile.segments[k] = segment;
}
//! A copy of profile.segments[k].
PrescribedRotationSegmentPayload getProfileSegment(const PrescribedRotationProfileMsgPayload& profile,
                                                   int k) {
  checkSegmentIndex(k);
  return profile.segments[k];
}
}  // namespace gkbsk
%}

%pythoncode %{
import sys
protectAllClasses(sys.modules[__name__])
%}
