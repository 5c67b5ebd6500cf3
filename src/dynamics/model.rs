//! The immutable kinematic tree of a fixed-base arm, and its preallocated workspace.
//!
//! Every movable joint has one degree of freedom and owns the body it moves, so body `i`,
//! joint `i` and velocity coordinate `i` coincide (nq = nv = `nv`). Bodies are stored in
//! topological order (a parent index is always smaller than its child's). Links joined by fixed
//! joints are merged into their parent body; their names survive as frames.

use super::spatial::{Mat3, Pose, Vec3};
use nalgebra::{DMatrix, DVector};
use thiserror::Error;

/// Why a robot description was rejected; every variant names the offending element.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ModelError {
    #[error("{file}: {error}")]
    InFile {
        file: String,
        error: Box<ModelError>,
    },
    #[error("URDF could not be parsed: {0}")]
    Parse(String),
    #[error("URDF rejected: {0}")]
    Unsafe(String),
    #[error("link '{link}' is part of a kinematic loop (it has more than one parent joint)")]
    KinematicLoop { link: String },
    #[error("joint '{joint}' refers to a missing {role} link '{link}'")]
    MissingLink {
        joint: String,
        role: &'static str,
        link: String,
    },
    #[error("the URDF has no root link (every link has a parent joint: the joints form a loop)")]
    NoRoot,
    #[error("the URDF defines no <link>")]
    NoLinks,
    #[error(
        "link '{link}' is not connected to the root link '{root}' (it hangs from a loop of joints detached from the tree)"
    )]
    Detached { link: String, root: String },
    #[error("the URDF has several root links: '{0}' and '{1}'")]
    SeveralRoots(String, String),
    #[error("link '{link}' has a negative mass {mass} kg")]
    NegativeMass { link: String, mass: f64 },
    #[error(
        "link '{link}' has an inertia that is not positive definite (eigenvalues {eigenvalues:?} kg.m2)"
    )]
    InertiaNotPositiveDefinite { link: String, eigenvalues: [f64; 3] },
    #[error(
        "link '{link}' has an inertia that violates the triangle inequality (principal moments {moments:?} kg.m2)"
    )]
    InertiaTriangleInequality { link: String, moments: [f64; 3] },
    #[error(
        "joint '{joint}' has unsupported type '{kind}' (supported: revolute, continuous, prismatic, fixed)"
    )]
    UnsupportedJointType { joint: String, kind: String },
    #[error(
        "joint '{joint}' mimics joint '{mimics}': mimic joints are not supported (tandem would treat it as an independent joint)"
    )]
    MimicJoint { joint: String, mimics: String },
    #[error("joint '{joint}' has a zero-length axis")]
    ZeroAxis { joint: String },
    #[error("joint '{joint}' has an invalid limit: {reason}")]
    InvalidLimit { joint: String, reason: String },
    #[error("element '{element}' has a non-finite value")]
    NonFinite { element: String },
    #[error("name '{0}' is used by more than one link, joint or frame")]
    DuplicateName(String),
    #[error("frame '{0}' does not exist")]
    UnknownFrame(String),
    #[error("the model has no movable joint")]
    NoJoints,
    #[error("the model has {0} movable joints, more than the supported {1}")]
    TooManyJoints(usize, usize),
}

/// The kind of a one-degree-of-freedom joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// rotation about `axis`; continuous joints are revolute joints with infinite position limits
    Revolute,
    /// translation along `axis`
    Prismatic,
}

/// Position, velocity and effort limits of one joint (infinite where not given).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// lower position limit, rad or m
    pub lower: f64,
    /// upper position limit, rad or m
    pub upper: f64,
    /// velocity limit, rad/s or m/s
    pub velocity: f64,
    /// effort limit, N.m or N
    pub effort: f64,
}

impl Default for JointLimits {
    fn default() -> Self {
        Self {
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            velocity: f64::INFINITY,
            effort: f64::INFINITY,
        }
    }
}

/// A movable joint and the body it carries.
#[derive(Clone, Debug)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    /// parent body index, `None` for the fixed base
    pub parent: Option<usize>,
    /// joint frame in the parent body frame at q = 0, (R, p)
    pub origin: Pose,
    /// unit joint axis in the joint (= child body) frame, (3)
    pub axis: Vec3,
    pub limits: JointLimits,
}

/// Inertial parameters of a body, in its own frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// mass, kg
    pub mass: f64,
    /// centre of mass in the body frame, m (3)
    pub com: Vec3,
    /// rotational inertia about the centre of mass, in body axes, kg.m2 (3x3)
    pub inertia: Mat3,
}

impl Inertia {
    pub const ZERO: Inertia = Inertia {
        mass: 0.0,
        com: Vec3::new(0.0, 0.0, 0.0),
        inertia: Mat3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// Sum of two bodies rigidly joined, `other` given by its pose in this body's frame
    /// (parallel-axis theorem about the combined centre of mass).
    pub fn merged(&self, other: &Inertia, placement: &Pose) -> Inertia {
        let m = self.mass + other.mass;
        let c_other = placement.transform_point(&other.com);
        // two massless bodies: no centre of mass, but their rotational inertias still add
        let com = if m > 0.0 {
            (self.com * self.mass + c_other * other.mass) / m
        } else {
            self.com
        };
        let shift = |mass: f64, c: &Vec3| {
            let d = c - com;
            (Mat3::identity() * d.dot(&d) - d * d.transpose()) * mass
        };
        let i_other = placement.rot * other.inertia * placement.rot.transpose();
        let inertia =
            self.inertia + shift(self.mass, &self.com) + i_other + shift(other.mass, &c_other);
        Inertia {
            mass: m,
            com,
            inertia: (inertia + inertia.transpose()) * 0.5,
        }
    }
}

/// A named frame rigidly attached to a body (or to the base).
#[derive(Clone, Debug)]
pub struct Frame {
    pub name: String,
    /// body index, `None` for the fixed base
    pub body: Option<usize>,
    /// frame pose in the body frame, (R, p)
    pub placement: Pose,
}

/// Largest number of movable joints a model may have (bounds memory for hostile input).
pub const MAX_JOINTS: usize = 64;

/// Immutable description of a fixed-base kinematic tree with its inertial parameters.
#[derive(Clone, Debug)]
pub struct Model {
    /// robot name from the description
    pub name: String,
    /// number of degrees of freedom (= movable joints = bodies)
    pub nv: usize,
    /// movable joints in topological order, (nv)
    pub joints: Vec<Joint>,
    /// inertial parameters of each body in its own frame, (nv)
    pub inertias: Vec<Inertia>,
    /// named frames: every URDF link, plus frames added by `add_frame`
    pub frames: Vec<Frame>,
    /// gravity acceleration in the base frame, m/s2 (3)
    pub gravity: Vec3,
}

impl Model {
    /// Builds a model from joints and inertias that are already in topological order.
    pub fn new(
        name: &str,
        joints: Vec<Joint>,
        inertias: Vec<Inertia>,
        frames: Vec<Frame>,
    ) -> Result<Model, ModelError> {
        assert_eq!(joints.len(), inertias.len(), "one inertia per joint");
        if joints.is_empty() {
            return Err(ModelError::NoJoints);
        }
        if joints.len() > MAX_JOINTS {
            return Err(ModelError::TooManyJoints(joints.len(), MAX_JOINTS));
        }
        for (i, j) in joints.iter().enumerate() {
            assert!(
                j.parent.is_none_or(|p| p < i),
                "joints must be in topological order"
            );
        }
        Ok(Model {
            name: name.to_string(),
            nv: joints.len(),
            joints,
            inertias,
            frames,
            gravity: Vec3::new(0.0, 0.0, -9.81),
        })
    }

    /// Index of the frame called `name`.
    pub fn frame_id(&self, name: &str) -> Result<usize, ModelError> {
        self.frames
            .iter()
            .position(|f| f.name == name)
            .ok_or_else(|| ModelError::UnknownFrame(name.to_string()))
    }

    /// Index of the movable joint called `name`.
    pub fn joint_id(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// Adds a frame at `placement` relative to the existing frame `relative_to`; returns its index.
    pub fn add_frame(
        &mut self,
        name: &str,
        relative_to: &str,
        placement: Pose,
    ) -> Result<usize, ModelError> {
        if self.frames.iter().any(|f| f.name == name) {
            return Err(ModelError::DuplicateName(name.to_string()));
        }
        let base = &self.frames[self.frame_id(relative_to)?];
        let frame = Frame {
            name: name.to_string(),
            body: base.body,
            placement: base.placement.compose(&placement),
        };
        self.frames.push(frame);
        Ok(self.frames.len() - 1)
    }

    /// Is body `a` equal to `b` or one of its ancestors?
    #[inline]
    pub fn supports(&self, a: usize, mut b: usize) -> bool {
        loop {
            if a == b {
                return true;
            }
            if a > b {
                return false;
            }
            match self.joints[b].parent {
                Some(p) => b = p,
                None => return false,
            }
        }
    }

    /// Effort limits of all joints, (nv).
    pub fn effort_limits(&self) -> DVector<f64> {
        DVector::from_iterator(self.nv, self.joints.iter().map(|j| j.limits.effort))
    }
}

/// Composite rigid-body inertia about the base origin, in base axes (10 numbers).
#[derive(Clone, Copy, Debug, Default)]
pub struct CompositeInertia {
    /// total mass, kg
    pub mass: f64,
    /// first moment Σ m c, kg.m (3)
    pub first_moment: Vec3,
    /// rotational inertia about the base origin, kg.m2 (3x3)
    pub inertia: Mat3,
}

/// Preallocated workspace for the algorithms on one `Model`; every buffer is sized once here.
#[derive(Clone, Debug)]
pub struct Data {
    /// world pose of each body (joint) frame, (nv)
    pub body_pose: Vec<Pose>,
    /// world pose of each named frame, (nframes)
    pub frame_pose: Vec<Pose>,
    /// joint axis in world coordinates, (nv x 3)
    pub axis_world: Vec<Vec3>,
    /// angular velocity ω of each body, world coordinates, rad/s (nv x 3)
    pub omega: Vec<Vec3>,
    /// linear velocity of each body origin, world coordinates, m/s (nv x 3)
    pub vel: Vec<Vec3>,
    /// angular acceleration of each body at q̈ = 0, no gravity (velocity-product bias), (nv x 3)
    pub alpha_bias: Vec<Vec3>,
    /// linear acceleration of each body origin at q̈ = 0, no gravity, (nv x 3)
    pub acc_bias: Vec<Vec3>,
    /// angular acceleration of each body in the last RNEA pass (gravity as base acceleration), (nv x 3)
    pub(crate) alpha: Vec<Vec3>,
    /// linear acceleration of each body origin in the last RNEA pass, (nv x 3)
    pub(crate) acc: Vec<Vec3>,
    /// rotational inertia of each body about its centre of mass, world axes, kg.m2 (nv x 3x3)
    pub(crate) inertia_world: Vec<Mat3>,
    /// centre of mass of each body minus its origin, world axes, m (nv x 3)
    pub(crate) com_offset: Vec<Vec3>,
    /// RNEA force on each body, accumulated over its subtree, world coordinates, N (nv x 3)
    pub(crate) force: Vec<Vec3>,
    /// RNEA moment on each body about its origin, accumulated over its subtree, N.m (nv x 3)
    pub(crate) moment: Vec<Vec3>,
    /// linear part of each joint's motion subspace about the world origin (p × s, or s), (nv x 3)
    pub(crate) subspace_lin: Vec<Vec3>,
    /// composite inertias of each subtree, (nv)
    pub(crate) composite: Vec<CompositeInertia>,
    /// joint torques from the last RNEA call, (nv)
    pub tau: DVector<f64>,
    /// joint-space inertia M(q), (nv x nv)
    pub mass_matrix: DMatrix<f64>,
    /// bias forces C(q, q̇) q̇ + g(q), (nv)
    pub nle: DVector<f64>,
    /// gravity torques g(q), (nv)
    pub gravity_torque: DVector<f64>,
    /// lower Cholesky factor L of M = L Lᵀ, (nv x nv)
    pub mass_chol: DMatrix<f64>,
    /// joint accelerations from forward dynamics, (nv)
    pub ddq: DVector<f64>,
    /// scratch Jacobian, (6 x nv)
    pub jacobian: DMatrix<f64>,
}

impl Data {
    /// Allocates every buffer the algorithms need for `model`.
    pub fn new(model: &Model) -> Data {
        let n = model.nv;
        let z = Vec3::zeros();
        Data {
            body_pose: vec![Pose::IDENTITY; n],
            frame_pose: vec![Pose::IDENTITY; model.frames.len()],
            axis_world: vec![z; n],
            omega: vec![z; n],
            vel: vec![z; n],
            alpha_bias: vec![z; n],
            acc_bias: vec![z; n],
            alpha: vec![z; n],
            acc: vec![z; n],
            inertia_world: vec![Mat3::zeros(); n],
            com_offset: vec![z; n],
            force: vec![z; n],
            moment: vec![z; n],
            subspace_lin: vec![z; n],
            composite: vec![CompositeInertia::default(); n],
            tau: DVector::zeros(n),
            mass_matrix: DMatrix::zeros(n, n),
            nle: DVector::zeros(n),
            gravity_torque: DVector::zeros(n),
            mass_chol: DMatrix::zeros(n, n),
            ddq: DVector::zeros(n),
            jacobian: DMatrix::zeros(6, n),
        }
    }
}
