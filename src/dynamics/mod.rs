//! Rigid-body dynamics of fixed-base arms: an immutable [`Model`] built from a URDF and a
//! preallocated [`Data`] workspace; the algorithms are free functions in the style of Pinocchio,
//! e.g. `rnea(&model, &mut data, q, v, a)`. No algorithm allocates after `Data::new`.

pub mod crba;
pub mod fixed;
pub mod fixed_lanes;
pub mod jacobian;
pub mod kinematics;
pub mod model;
pub mod rnea;
pub mod spatial;
pub mod trig;
pub mod urdf;

pub use crba::{compute_all_terms, crba, factor_mass_matrix, forward_dynamics};
pub use jacobian::{frame_jacobian, point_jacobian};
pub use kinematics::{
    forward_kinematics, forward_velocities, frame_bias_acceleration, frame_velocity,
    point_bias_acceleration, point_velocity, update_frame_poses,
};
pub use model::{Data, Frame, Inertia, Joint, JointKind, JointLimits, Model, ModelError};
pub use rnea::{gravity, nonlinear_effects, rnea};
pub use spatial::{Mat3, Pose, Vec3, Vec6};
pub use urdf::{load_urdf_file, parse_urdf};
