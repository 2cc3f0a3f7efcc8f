// The mount's reaction on the hub reported by ExactPrescribedMotionStateEffector, and the gimbal
// motors' torques: the fields of gimbalkit's HubDynamicsMsgPayload of the same names
// (mountForce_B, mountTorque_B, mountTorquePntP_P, motor1Torque, motor2Torque, motorPower,
// jointPower; src/framework/messages.h). The motor fields are zero without a gimbal motion profile.
#ifndef GIMBALKIT_BSK_MOUNT_REACTION_MSG_PAYLOAD_H
#define GIMBALKIT_BSK_MOUNT_REACTION_MSG_PAYLOAD_H

/*! @brief Joint (mount) reaction force and torque on the hub, and the gimbal motors' torques */
typedef struct {
    double mountForce_B[3];       //!< [N] force the mount exerts on the hub, B components
    double mountTorque_B[3];      //!< [N m] torque of the mount on the hub about B, B components
    double mountTorquePntP_P[3];  //!< [N m] torque of the mount on the platform about P, P components
    double motor1Torque;          //!< [N m] torque motor 1 supplies, J1 . mountTorquePntP_P
    double motor2Torque;          //!< [N m] torque motor 2 supplies, J2 . mountTorquePntP_P
    double motorPower;            //!< [W] motor1Torque thetaDot1 + motor2Torque thetaDot2
    double jointPower;            //!< [W] mountTorquePntP_P . omega_PM_P
} MountReactionMsgPayload;

#endif
