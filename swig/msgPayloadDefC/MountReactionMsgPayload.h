// The mount's reaction reported by ExactPrescribedMotionStateEffector for each of its bodies (the
// body's subtree on its parent: the hub, or the body it hangs on), and the body's motor torques:
// gimbalkit's PrescribedBodyStateMsgPayload (src/framework/messages.h) under the names of its
// first version (mountTorquePntP_P = jointTorquePntP_P, motor1Torque = actuatorTorque,
// motor2Torque = actuatorTorque2, motorPower = jointTorquePower), then jointForce_M,
// jointTorque_M and actuatorPower. The motor fields are zero for a body whose profile names no
// joint (a body at rest).
#ifndef GIMBALKIT_BSK_MOUNT_REACTION_MSG_PAYLOAD_H
#define GIMBALKIT_BSK_MOUNT_REACTION_MSG_PAYLOAD_H

/*! @brief Joint (mount) reaction of a body's subtree on its parent, and its motors' torques */
typedef struct {
    double mountForce_B[3];       //!< [N] force of the subtree on its parent, hub (B) components
    double mountTorque_B[3];      //!< [N m] its torque on the parent about B, B components
    double mountTorquePntP_P[3];  //!< [N m] the joint's torque on the subtree about P, P components
    double motor1Torque;          //!< [N m] torque motor 1 supplies, J1 . mountTorquePntP_P
    double motor2Torque;          //!< [N m] torque motor 2 supplies, J2 . mountTorquePntP_P
    double motorPower;            //!< [W] motor1Torque thetaDot1 + motor2Torque thetaDot2
    double jointPower;            //!< [W] mountTorquePntP_P . omega_PM_P
    double jointForce_M[3];       //!< [N] the joint's force on the body's subtree, M components
    double jointTorque_M[3];      //!< [N m] the joint's torque on the subtree about M, M components
    double actuatorPower;         //!< [W] mountTorquePntP_P . omega_PM_P + jointForce_M . rPrime_PM_M
} MountReactionMsgPayload;

#endif
