// The mount's reaction on the hub reported by ExactPrescribedMotionStateEffector: the same two
// fields as gimbalkit's HubDynamicsMsgPayload.mountForce_B / mountTorque_B (src/framework/messages.h).
#ifndef GIMBALKIT_BSK_MOUNT_REACTION_MSG_PAYLOAD_H
#define GIMBALKIT_BSK_MOUNT_REACTION_MSG_PAYLOAD_H

/*! @brief Joint (mount) reaction force and torque on the hub */
typedef struct {
    double mountForce_B[3];   //!< [N] force the mount exerts on the hub, B components
    double mountTorque_B[3];  //!< [N m] torque of the mount on the hub about B, B components
} MountReactionMsgPayload;

#endif
