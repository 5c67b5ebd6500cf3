//! The control laws of the two papers, independent of FMI.
//!
//! - [`multi_arm`]: cooperative impedance control of N arms rigidly grasping one object
//!   (Caccavale & Villani);
//! - [`multi_point`]: hierarchical impedance control of a redundant arm with virtual arms
//!   (Tsuji, Jazidie, Kaneko & Nagamachi);
//! - [`observer`]: the joint-space disturbance observer (d̂ of eq. 8) both controllers use;
//! - [`joint_torque`]: the end-effector wrench from measured joint torques (no wrist sensor).

pub mod envelope;
pub mod joint_torque;
pub mod multi_arm;
pub mod multi_point;
pub mod observer;
