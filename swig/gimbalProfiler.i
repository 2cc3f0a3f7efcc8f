// SWIG interface of gimbalkit_bsk.gimbalProfiler (a bsk-sdk extension module; see docs/basilisk.md).
// GimbalProfiler: setMotorInput("profile" | "state") chooses the inputs that drive it,
// setKinematics("step_geodesic" | "table") the kinematic model; getTable() shares its table.
%module gimbalProfiler

%{
#include "gimbal_profiler_bsk.h"
%}

%pythoncode %{
from Basilisk.architecture.swig_common_model import *
%}

%include "std_string.i"
%include "stdint.i"
%include "swig_conly_data.i"
%include "sys_model.i"

// Errors of the calls made from Python (after sys_model.i, which sets its own default):
// std::invalid_argument -> ValueError, any other std::exception -> RuntimeError.
%include "architecture/utilities/bskException.swg"
%default_bsk_exception(
    catch (const std::invalid_argument& e) { SWIG_exception(SWIG_ValueError, e.what()); }
    catch (const std::exception& e) { SWIG_exception(SWIG_RuntimeError, e.what()); });

%include "gimbal_table.h"
%include "gimbal_profiler_bsk.h"

// Basilisk's payloads (message types shared with Basilisk.architecture.messaging).
%include "architecture/msgPayloadDefC/StepperMotorMsgPayload.h"
struct StepperMotorMsg_C;
%include "architecture/msgPayloadDefC/PrescribedRotationMsgPayload.h"
struct PrescribedRotationMsg_C;
%include "architecture/msgPayloadDefC/PrescribedTranslationMsgPayload.h"
struct PrescribedTranslationMsg_C;

// The extension's payloads (message types of gimbalkit_bsk.messaging).
%include "msgPayloadDefC/StepperMotorProfileMsgPayload.h"
%include "msgPayloadDefC/GimbalAnglesMsgPayload.h"
%include "msgPayloadDefC/PrescribedRotationProfileMsgPayload.h"
%include "msgPayloadDefC/GimbalMotionProfileMsgPayload.h"

%pythoncode %{
import sys
protectAllClasses(sys.modules[__name__])
%}
