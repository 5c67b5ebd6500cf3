//! Integration tests of the rigid-body dynamics core (`src/dynamics/`), one module per source file.
//!
//! Every algorithm is checked against something it does not share code with: finite differences
//! of forward kinematics or of CRBA, a second algorithm (RNEA vs CRBA, Christoffel symbols, kinetic
//! and potential energy summed body by body), closed forms (planar arm, cart-pole, iiwa at q = 0)
//! or an independent library routine (nalgebra's matrix exponential, Euler angles, eigenvalues).
//! Models: the shipped iiwa14, ur5e, planar3 and planar6, and the test URDFs in `tests/dynamics/urdf/`
//! (a branched tree with prismatic and skewed joints, off-diagonal inertias, rpy inertial origins
//! and merged fixed links; a cart-pole), at seeded random states.

mod crba;
mod fixed;
mod fixed_lanes;
mod jacobian;
mod kinematics;
mod probe;
mod rnea;
mod spatial;
mod support;
mod urdf;
