// gimbalkit's GimbalMotionProfileMsgPayload as a Basilisk message type of the extension: the same
// fields, in the same order, as gimbalkit::GimbalMotionProfileMsgPayload (src/framework/messages.h).
// Both motors' analytic descriptions, the kinematic model and the fingerprint of the table they
// move through, valid on [validFrom, validUntil]: what ExactPrescribedMotionStateEffector evaluates
// at every integrator stage (with the profiler's table, shared through setGimbalTable).
#ifndef GIMBALKIT_BSK_GIMBAL_MOTION_PROFILE_MSG_PAYLOAD_H
#define GIMBALKIT_BSK_GIMBAL_MOTION_PROFILE_MSG_PAYLOAD_H

#include <stdint.h>

#include "StepperMotorProfileMsgPayload.h"

/*! @brief Both gimbal motors' motion and the gimbal's kinematic model over a window */
typedef struct {
    uint64_t validFrom;                    //!< [ns] start of the window this description covers
    uint64_t validUntil;                   //!< [ns] end of that window
    int kinematics;                        //!< [-] 0 step geodesic, 1 table (GimbalKinematics)
    int clampToTable;                      //!< [-] 1: angles beyond the table hold its edge
    uint64_t tableFingerprint;             //!< [-] tableFingerprint of the profiler's table
    StepperMotorProfileMsgPayload motor1;  //!< motor 1's description
    StepperMotorProfileMsgPayload motor2;  //!< motor 2's description
} GimbalMotionProfileMsgPayload;

#endif
