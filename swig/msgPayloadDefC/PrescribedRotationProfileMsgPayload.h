// gimbalkit's PrescribedRotationProfileMsgPayload (and its segment) as a Basilisk message type of
// the extension: the same fields, in the same order, as gimbalkit's
// PrescribedRotationSegmentPayload and PrescribedRotationProfileMsgPayload
// (src/framework/messages.h). The analytic rotation over [validFrom, validUntil] that
// ExactPrescribedMotionStateEffector evaluates at every integrator stage.
#ifndef GIMBALKIT_BSK_PRESCRIBED_ROTATION_PROFILE_MSG_PAYLOAD_H
#define GIMBALKIT_BSK_PRESCRIBED_ROTATION_PROFILE_MSG_PAYLOAD_H

#include <stdint.h>

#define GK_MAX_PROFILE_SEGMENTS 64  //!< [-] gimbalkit's kMaxProfileSegments

/*! @brief One rest-to-rest bang-bang rotation [P(t)M] = R(Phi(t), axis) [P0M] on [t0, tf] */
typedef struct {
    uint64_t t0;          //!< [ns] segment start
    uint64_t tf;          //!< [ns] segment end
    double sigma_P0M[3];  //!< [-] MRP of the attitude at t0 relative to M
    double axis_P[3];     //!< [-] unit rotation axis (same components in P0 and P)
    double phiRef;        //!< [rad] principal angle covered over the segment
    int joint;            //!< [-] joint (gimbal motor) driving the segment: 1 or 2; 0 none
    double jointAngle;    //!< [rad] joint angle covered (nonzero when joint != 0)
} PrescribedRotationSegmentPayload;

/*! @brief Analytic prescribed rotation over [validFrom, validUntil] (at rest outside segments) */
typedef struct {
    uint64_t validFrom;         //!< [ns] start of the window this description covers
    uint64_t validUntil;        //!< [ns] end of that window
    double sigma_PM_start[3];   //!< [-] attitude at validFrom when no segment is in progress there
    int numSegments;            //!< [-] number of valid entries in segments
    PrescribedRotationSegmentPayload segments[GK_MAX_PROFILE_SEGMENTS];  //!< the segments
} PrescribedRotationProfileMsgPayload;

#endif
