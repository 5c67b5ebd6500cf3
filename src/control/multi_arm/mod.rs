//! Cooperative multi-arm impedance control (Caccavale & Villani, "Impedance control for
//! multi-arm manipulation").
//!
//! N ≥ 2 arms (each its own URDF model with n ≥ 6 joints) rigidly hold one object. The object
//! impedance (eqs. 20-23) keeps the contact wrench with the environment limited, the
//! internal-force impedance (eqs. 26-27) keeps the internal wrench limited, and an inverse-dynamics
//! inner loop per arm (eqs. 8-11) tracks the resulting references. Modules:
//!
//! - [`orientation`]: unit quaternions of the appendix (eqs. 29-36), K' of eq. (16), eq. (17);
//! - [`grasp`]: grasp matrix W (eq. 4), load-distribution W†, V, V† (eqs. 5-6), mapping C (eq. 7);
//! - [`impedance`]: object and internal impedances, integrated to references (eqs. 20-28);
//! - [`inner_loop`]: resolved-acceleration inverse dynamics with a null-space posture task;
//! - [`ft_sensor`]: wrist wrench bias, low-pass filter and transport to the end-effector point;
//! - [`safety`]: torque and rate limits, input validation, the fault policy and status bits;
//! - [`trajectory`]: the built-in quintic object trajectory;
//! - [`config`]: the TOML configuration, validation and the tunable parameters;
//! - [`controller`]: [`MultiArmController`], `step` (`step_command`, then `diagnostics`),
//!   parameters at run time, state save/load.

pub mod config;
pub mod controller;
pub mod ft_sensor;
pub mod grasp;
pub mod impedance;
pub mod inner_loop;
pub mod kernel;
pub mod motion;
pub mod operating_point;
pub mod orientation;
pub mod safety;
pub mod trajectory;
pub mod tuning;

pub use config::{
    ConfigError, InternalCompensation, Matrix3Spec, Mode, MultiArmConfig, MultiArmParams,
};
pub use controller::{ArmInputs, ArmOutputs, Inputs, MultiArmController, Outputs, StepStatus};
pub use motion::Motion;
pub use operating_point::{ArmAtRest, OperatingPoint, operating_point};
pub use orientation::Quaternion;
pub use safety::{FaultPhase, FaultPolicy, status};
