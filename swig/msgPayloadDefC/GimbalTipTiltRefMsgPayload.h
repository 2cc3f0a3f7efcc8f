// gimbalkit's GimbalTipTiltRefMsgPayload as a Basilisk message type of the extension: the same
// fields, in the same order, as gimbalkit::GimbalTipTiltRefMsgPayload (src/framework/messages.h).
#ifndef GIMBALKIT_BSK_GIMBAL_TIP_TILT_REF_MSG_PAYLOAD_H
#define GIMBALKIT_BSK_GIMBAL_TIP_TILT_REF_MSG_PAYLOAD_H

/*! @brief Tip/tilt reference command for the step controller */
typedef struct {
    double tipRef;   //!< [rad] reference tip angle
    double tiltRef;  //!< [rad] reference tilt angle
} GimbalTipTiltRefMsgPayload;

#endif
