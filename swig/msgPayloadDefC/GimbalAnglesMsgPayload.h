// gimbalkit's GimbalAnglesMsgPayload as a Basilisk message type of the extension: the same fields,
// in the same order, as gimbalkit::GimbalAnglesMsgPayload (src/framework/messages.h).
#ifndef GIMBALKIT_BSK_GIMBAL_ANGLES_MSG_PAYLOAD_H
#define GIMBALKIT_BSK_GIMBAL_ANGLES_MSG_PAYLOAD_H

/*! @brief Two-axis gimbal angles and their rates */
typedef struct {
    double tip;      //!< [rad] first (tip) angle of the (i-j) sequence
    double tilt;     //!< [rad] second (tilt) angle
    double tipDot;   //!< [rad/s] tip rate
    double tiltDot;  //!< [rad/s] tilt rate
} GimbalAnglesMsgPayload;

#endif
