// SWIG interface of gimbalkit_bsk.stepController (a bsk-sdk extension module; see docs/basilisk.md).
%module stepController

%{
#include "step_controller_bsk.h"
%}

%pythoncode %{
from Basilisk.architecture.swig_common_model import *
%}

%include "std_string.i"
%include "swig_conly_data.i"
%include "sys_model.i"

// Errors of the calls made from Python (after sys_model.i, which sets its own default):
// std::invalid_argument -> ValueError, any other std::exception -> RuntimeError.
%include "architecture/utilities/bskException.swg"
%default_bsk_exception(
    catch (const std::invalid_argument& e) { SWIG_exception(SWIG_ValueError, e.what()); }
    catch (const std::exception& e) { SWIG_exception(SWIG_RuntimeError, e.what()); });

%include "step_controller_bsk.h"

// Basilisk's payloads (message types shared with Basilisk.architecture.messaging).
%include "architecture/msgPayloadDefC/MotorStepCommandMsgPayload.h"
struct MotorStepCommandMsg_C;

// The extension's payloads (message types of gimbalkit_bsk.messaging).
%include "msgPayloadDefC/StepperMotorProfileMsgPayload.h"
%include "msgPayloadDefC/MotorStepCountsMsgPayload.h"
%include "msgPayloadDefC/GimbalTipTiltRefMsgPayload.h"

// setMotorOrder / getMotorOrder in the TOML key's form ([motors] order): "simultaneous", [1, 2]
// or [2, 1]; the C++ methods take and give "simultaneous", "1,2", "2,1".
%pythoncode %{
_cxx_setMotorOrder = StepController.setMotorOrder
_cxx_getMotorOrder = StepController.getMotorOrder


def _setMotorOrder(self, order):
    """The motors' order: "simultaneous" (both at each request; the gimbal profiler needs
    setKinematics("table")), [1, 2] or [2, 1] (sequential, that motor first; also "1,2", "2,1")."""
    if isinstance(order, (list, tuple)):
        if (len(order) == 2 and all(type(k) is int for k in order)
                and sorted(order) == [1, 2]):
            order = f"{order[0]},{order[1]}"
        else:
            raise ValueError('StepController.motorOrder must be "simultaneous", [1, 2] or '
                             f'[2, 1], got {order!r}')
    elif not isinstance(order, str):
        raise ValueError('StepController.motorOrder must be "simultaneous", [1, 2] or [2, 1], '
                         f'got {order!r}')
    _cxx_setMotorOrder(self, order)


def _getMotorOrder(self):
    """"simultaneous", [1, 2] or [2, 1]."""
    order = _cxx_getMotorOrder(self)
    return order if order == "simultaneous" else [int(k) for k in order.split(",")]


StepController.setMotorOrder = _setMotorOrder
StepController.getMotorOrder = _getMotorOrder
%}

%pythoncode %{
import sys
protectAllClasses(sys.modules[__name__])
%}
