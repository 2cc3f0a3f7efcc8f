// gimbalkit's StepperMotorProfileMsgPayload as a Basilisk message type of the extension: the same
// fields, in the same order, as gimbalkit::StepperMotorProfileMsgPayload (src/framework/messages.h).
#ifndef GIMBALKIT_BSK_STEPPER_MOTOR_PROFILE_MSG_PAYLOAD_H
#define GIMBALKIT_BSK_STEPPER_MOTOR_PROFILE_MSG_PAYLOAD_H

#include <stdint.h>

/*! @brief Cumulative position and analytic description of a stepper motor's motion */
typedef struct {
    int64_t stepPosition;    //!< [steps] cumulative signed steps completed since Reset
    int moving;              //!< [-] 1 while a step is in progress at the write time, else 0
    uint64_t stepStartTime;  //!< [ns] start of the step in progress (or the last one ended)
    uint64_t stepDuration;   //!< [ns] duration of every step
    double thetaStepStart;   //!< [rad] angle at stepStartTime
    double stepAngle;        //!< [rad] signed angle of each step of the command in progress
    int stepsRemaining;      //!< [steps] steps from stepStartTime on, the one in progress included
    int stepsPending;        //!< [steps] signed steps of a command starting when those end
    uint64_t stepsPendingStart;  //!< [ns] earliest start of the pending steps (0: right after)
} StepperMotorProfileMsgPayload;

#endif
