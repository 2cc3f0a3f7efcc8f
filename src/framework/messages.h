// Message payloads: plain structs, units on every field. Basilisk's payloads keep Basilisk's
// names and field order (src/architecture/msgPayloadDefC); the others are gimbalkit's own.
#pragma once

#include <cstdint>

namespace gimbalkit {

// ---- Basilisk payloads ----------------------------------------------------------------------

struct MotorStepCommandMsgPayload {
  int stepsCommanded{0};  //!< [steps] signed number of steps to take (negative: backwards)
};

struct StepperMotorMsgPayload {
  double theta{0.0};      //!< [rad] motor angle
  double thetaDot{0.0};   //!< [rad/s] motor angle rate
  double thetaDDot{0.0};  //!< [rad/s^2] motor angular acceleration
  int stepsCommanded{0};  //!< [steps] steps of the command in progress
  int stepCount{0};       //!< [steps] steps of that command completed so far
};

struct PrescribedRotationMsgPayload {
  double omega_PM_P[3]{};       //!< [rad/s] angular velocity of P relative to M, P components
  double omegaPrime_PM_P[3]{};  //!< [rad/s^2] P-frame derivative of omega_PM_P
  double sigma_PM[3]{};         //!< [-] MRP of P relative to M
};

struct PrescribedTranslationMsgPayload {
  double r_PM_M[3]{};            //!< [m] position of P's origin relative to M's, M components
  double rPrime_PM_M[3]{};       //!< [m/s] M-frame derivative of r_PM_M
  double rPrimePrime_PM_M[3]{};  //!< [m/s^2] M-frame derivative of rPrime_PM_M
};

struct HingedRigidBodyMsgPayload {
  double theta{0.0};     //!< [rad] hinge angle
  double thetaDot{0.0};  //!< [rad/s] hinge angle rate
};

struct SCStatesMsgPayload {
  double r_BN_N[3]{};                      //!< [m] position of B, inertial components
  double v_BN_N[3]{};                      //!< [m/s] velocity of B, inertial components
  double r_CN_N[3]{};                      //!< [m] position of the system centre of mass
  double v_CN_N[3]{};                      //!< [m/s] velocity of the system centre of mass
  double sigma_BN[3]{};                    //!< [-] MRP of B relative to N
  double omega_BN_B[3]{};                  //!< [rad/s] angular velocity of B, B components
  double omegaDot_BN_B[3]{};               //!< [rad/s^2] angular acceleration of B
  double TotalAccumDVBdy[3]{};             //!< [m/s] accumulated DV of the CM, B components
  double TotalAccumDV_BN_B[3]{};           //!< [m/s] accumulated DV of B, B components
  double TotalAccumDV_CN_N[3]{};           //!< [m/s] accumulated DV of the CM, N components
  double nonConservativeAccelpntB_B[3]{};  //!< [m/s^2] non-conservative acceleration of B
  uint64_t MRPSwitchCount{0};              //!< [-] number of MRP shadow-set switches
};

// ---- gimbalkit payloads ---------------------------------------------------------------------

//! Cumulative position and analytic description of a stepper motor's motion, so that consumers
//! can evaluate the motor (and what it drives) at any time, not only at task times.
struct StepperMotorProfileMsgPayload {
  int64_t stepPosition{0};     //!< [steps] cumulative signed steps completed since Reset
  int moving{0};               //!< [-] 1 while a step is in progress at the write time, else 0
  uint64_t stepStartTime{0};   //!< [ns] start of the step in progress (or the last one ended)
  uint64_t stepDuration{0};    //!< [ns] duration of every step
  double thetaStepStart{0.0};  //!< [rad] angle at stepStartTime
  double stepAngle{0.0};       //!< [rad] signed angle of each step of the command in progress
  int stepsRemaining{0};  //!< [steps] steps from stepStartTime on, the one in progress included
  int stepsPending{0};    //!< [steps] signed steps of a command starting when those end
  //! [ns] earliest start of the pending steps: they start at max(end of the stepsRemaining
  //! steps, stepsPendingStart), resting in between; 0: right after them
  uint64_t stepsPendingStart{0};
};

//! Two-axis gimbal angles and their rates.
struct GimbalAnglesMsgPayload {
  double tip{0.0};      //!< [rad] first (tip) angle of the (i-j) sequence
  double tilt{0.0};     //!< [rad] second (tilt) angle
  double tipDot{0.0};   //!< [rad/s] tip rate
  double tiltDot{0.0};  //!< [rad/s] tilt rate
};

//! Tip/tilt reference command for the step controller.
struct GimbalTipTiltRefMsgPayload {
  double tipRef{0.0};   //!< [rad] reference tip angle
  double tiltRef{0.0};  //!< [rad] reference tilt angle
};

//! Step-count request for the step controller (per motor, whatever the order of motion).
struct MotorStepCountsMsgPayload {
  int motor1Steps{0};  //!< [steps] signed steps for motor 1
  int motor2Steps{0};  //!< [steps] signed steps for motor 2
};

//! Maximum number of rotation segments in a PrescribedRotationProfileMsgPayload.
constexpr int kMaxProfileSegments = 64;

//! One rest-to-rest bang-bang rotation: [P(t)M] = R(Phi(t), axis) [P0M] on [t0, tf], switching
//! at the midpoint (paper Eqs. 20-22 with ERRATA item 3).
struct PrescribedRotationSegmentPayload {
  uint64_t t0{0};                   //!< [ns] segment start
  uint64_t tf{0};                   //!< [ns] segment end
  double sigma_P0M[3]{};            //!< [-] MRP of the attitude at t0 relative to M
  double axis_P[3]{1.0, 0.0, 0.0};  //!< [-] unit rotation axis (same components in P0 and P)
  double phiRef{0.0};               //!< [rad] principal angle covered over the segment
  int joint{0};            //!< [-] joint (motor) driving the segment: 1 or 2; 0 none
  double jointAngle{0.0};  //!< [rad] joint angle covered (nonzero when joint != 0)
};

//! Analytic prescribed rotation over [validFrom, validUntil]: the attitude is sigma_PM_rest,
//! at rest, outside the listed segments (which are sorted and do not overlap). Consumers such
//! as the exactly coupled dynamics evaluate it at any time in that window.
struct PrescribedRotationProfileMsgPayload {
  uint64_t validFrom{0};       //!< [ns] start of the window this description covers
  uint64_t validUntil{0};      //!< [ns] end of that window
  double sigma_PM_start[3]{};  //!< [-] attitude at validFrom when no segment is in progress there
  int numSegments{0};          //!< [-] number of valid entries in segments
  PrescribedRotationSegmentPayload segments[kMaxProfileSegments]{};  //!< the segments
};

//! Analytic motion of the two-motor gimbal over [validFrom, validUntil]: both motors'
//! descriptions and the kinematic model; the lookup table itself is shared with the consumer
//! once (SpacecraftHubDynamics::Config::gimbalTable), identified here by its fingerprint. The
//! exactly coupled dynamics evaluates it at every RK4 stage (GimbalMotionPlan).
struct GimbalMotionProfileMsgPayload {
  uint64_t validFrom{0};                   //!< [ns] start of the window this description covers
  uint64_t validUntil{0};                  //!< [ns] end of that window
  int kinematics{0};                       //!< [-] 0 step geodesic, 1 table (GimbalKinematics)
  int clampToTable{0};                     //!< [-] 1: angles beyond the table hold its edge
  uint64_t tableFingerprint{0};            //!< [-] tableFingerprint of the profiler's table
  StepperMotorProfileMsgPayload motor1{};  //!< motor 1's description
  StepperMotorProfileMsgPayload motor2{};  //!< motor 2's description
};

//! Hub + prescribed-body dynamics outputs beyond SCStatesMsgPayload.
struct HubDynamicsMsgPayload {
  double P_N[3]{};               //!< [kg m/s] total linear momentum, N components
  double H_N[3]{};               //!< [kg m^2/s] total angular momentum about N's origin, N
  double H_C_N[3]{};             //!< [kg m^2/s] total angular momentum about the system CM, N
  double rotKineticEnergy{0.0};  //!< [J] kinetic energy of the motion relative to the CM
  double orbKineticEnergy{0.0};  //!< [J] orbital (translational) kinetic energy
  double potentialEnergy{0.0};   //!< [J] gravitational potential energy (0 without gravity)
  double actuatorWork{0.0};     //!< [J] work of every joint's actuators since Reset
  double thrustWork{0.0};       //!< [J] work of every thruster since Reset
  double externalWork{0.0};     //!< [J] work of extForceTorqueInMsg since Reset
  //! [J] (kinetic + potential energy change) - (actuatorWork + thrustWork + externalWork)
  double energyBalanceResidual{0.0};
  //! [J] work of the thrusters, input loads and gravity on the motion relative to the system CM
  double relativeLoadWork{0.0};
  //! [J] change of the kinetic energy relative to the system CM - (actuatorWork +
  //! relativeLoadWork): the balance that checks the joints in orbit (no orbital energy in it)
  double relativeEnergyBalanceResidual{0.0};
};

//! One prescribed body of the tree (SpacecraftHubDynamics): its attitude and rates, and the joint
//! reaction the parent exerts on the body's subtree through the joint.
struct PrescribedBodyStateMsgPayload {
  double sigma_PN[3]{};         //!< [-] MRP of P relative to N
  double omega_PN_P[3]{};       //!< [rad/s] angular velocity of P, P components
  double sigma_PM[3]{};         //!< [-] MRP of P relative to its mount M
  double omega_PM_P[3]{};       //!< [rad/s] angular velocity of P relative to M, P components
  double omegaPrime_PM_P[3]{};  //!< [rad/s^2] P-frame derivative of omega_PM_P
  double jointForce_M[3]{};     //!< [N] joint force on the subtree, M components
  double jointTorque_M[3]{};    //!< [N m] joint torque on the subtree about M, M components
  double jointTorquePntP_P[3]{};  //!< [N m] the same torque about P (the pivot), P components
  double mountForce_B[3]{};     //!< [N] the subtree's force on its parent, B components
  double mountTorque_B[3]{};    //!< [N m] the subtree's torque on its parent about B, B components
  //! [N m] jointAxis1_P . jointTorquePntP_P: the drive's torque (a gimbal's motor 1; a
  //! single-axis drive's hinge torque, the gear's output)
  double actuatorTorque{0.0};
  double actuatorTorque2{0.0};  //!< [N m] jointAxis2_P . jointTorquePntP_P (a gimbal's motor 2)
  double actuatorPower{0.0};    //!< [W] torque . omega_PM + force . rPrime_PM
  //! [W] actuatorTorque jointRate1 + actuatorTorque2 jointRate2 (a gimbal's motor power)
  double jointTorquePower{0.0};
  double jointPower{0.0};    //!< [W] jointTorquePntP_P . omega_PM_P (the rotation's power)
  double actuatorWork{0.0};  //!< [J] integral of actuatorPower since Reset
};

//! Maximum number of thrusters in THRArrayCmdForceMsgPayload (Basilisk's MAX_EFF_CNT).
inline constexpr int kMaxThrusters = 36;

//! Thruster force commands (Basilisk's THRArrayCmdForceMsgPayload): entry i is the force of
//! SpacecraftHubDynamics::Config::dynamics.thrusters[i].
struct THRArrayCmdForceMsgPayload {
  double thrForce[kMaxThrusters]{};  //!< [N] force of each thruster (>= 0)
};

//! External force and torque on the hub.
struct ExtForceTorqueMsgPayload {
  double forceRequestInertial[3]{};  //!< [N] force, N components
  double forceRequestBody[3]{};      //!< [N] force, B components
  double torqueRequestBody[3]{};     //!< [N m] torque about B, B components
};

}  // namespace gimbalkit
