//! # tandem
//!
//! Impedance controllers for robots that manipulate together, shipped as FMI 2.0 co-simulation
//! FMUs. The crate has three layers:
//!
//! - [`dynamics`]: rigid-body kinematics and dynamics of fixed-base arms (URDF in, M(q),
//!   C(q,q̇)q̇ + g(q), Jacobians, J̇q̇ out), allocation-free after setup;
//! - [`control`]: the control laws of the two papers the product implements;
//! - [`fmi2`]: a generic FMI 2.0 co-simulation layer (C ABI, state machine, variable table,
//!   model description, FMU state), into which the models of [`fmus`] plug.

pub mod control;
pub mod dynamics;
pub mod fmi2;
pub mod fmus;
pub mod linalg;
pub mod plant;
pub mod uri;
