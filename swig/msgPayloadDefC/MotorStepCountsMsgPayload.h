// gimbalkit's MotorStepCountsMsgPayload as a Basilisk message type of the extension: the same
// fields, in the same order, as gimbalkit::MotorStepCountsMsgPayload (src/framework/messages.h).
#ifndef GIMBALKIT_BSK_MOTOR_STEP_COUNTS_MSG_PAYLOAD_H
#define GIMBALKIT_BSK_MOTOR_STEP_COUNTS_MSG_PAYLOAD_H

/*! @brief Step-count request for the step controller (per motor) */
typedef struct {
    int motor1Steps;  //!< [steps] signed steps for motor 1
    int motor2Steps;  //!< [steps] signed steps for motor 2
} MotorStepCountsMsgPayload;

#endif
