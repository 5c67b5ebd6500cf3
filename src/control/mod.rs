//! The control laws of the two papers, independent of FMI.
//!
//! - [`multi_arm`]: cooperative impedance control of N arms rigidly grasping one object
//!   (Caccavale & Villani);
//! - [`multi_point`]: hierarchical impedance control of a redundant arm with virtual arms
//!   (Tsuji, Jazidie, Kaneko & Nagamachi).

pub mod multi_arm;
pub mod multi_point;
