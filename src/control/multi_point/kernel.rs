//! The step's dynamics with compile-time sizes: the all-terms pass of [`FixedArm`] (3, 6 or 7
//! joints) in place of `compute_all_terms` + `factor_mass_matrix`, writing the same quantities
//! the law reads from `Data` (M, L, C q̇ + g, g) and giving the point kinematics from body poses.

use nalgebra::DMatrix;

use crate::dynamics::fixed::FixedArm;
use crate::dynamics::{
    Data, Model, Pose, Vec3, Vec6, compute_all_terms, factor_mass_matrix, point_bias_acceleration,
    point_jacobian, point_velocity,
};

/// The fixed-size pass for the joint counts it is built for; `Generic` otherwise.
#[derive(Clone, Debug)]
pub(crate) enum DynamicsKernel {
    Generic,
    Arm3(Box<FixedArm<3>>),
    Arm6(Box<FixedArm<6>>),
    Arm7(Box<FixedArm<7>>),
}

/// World position, twist [ṗ; ω] and J̇q̇ = [a; α] of a point, and the world pose of its frame.
pub(crate) struct PointKinematics {
    pub pos: Vec3,
    pub twist: Vec6,
    pub bias: Vec6,
    pub frame_pose: Pose,
}

impl DynamicsKernel {
    /// The fixed-size pass when the model has 3, 6 or 7 joints.
    pub fn new(model: &Model) -> Self {
        let kernel = match model.nv {
            3 => FixedArm::<3>::new(model).ok().map(DynamicsKernel::Arm3),
            6 => FixedArm::<6>::new(model).ok().map(DynamicsKernel::Arm6),
            7 => FixedArm::<7>::new(model).ok().map(DynamicsKernel::Arm7),
            _ => None,
        };
        kernel.unwrap_or(DynamicsKernel::Generic)
    }

    /// M (both triangles), L (M = L Lᵀ, zero upper part), C q̇ + g and g into `data`; with
    /// `generic` (or no fixed size) by `compute_all_terms` + `factor_mass_matrix`. False when M
    /// is not positive definite.
    pub fn compute(
        &mut self,
        model: &Model,
        data: &mut Data,
        q: &[f64],
        v: &[f64],
        generic: bool,
    ) -> bool {
        match self {
            DynamicsKernel::Arm3(a) if !generic => fixed_terms(a, data, q, v),
            DynamicsKernel::Arm6(a) if !generic => fixed_terms(a, data, q, v),
            DynamicsKernel::Arm7(a) if !generic => fixed_terms(a, data, q, v),
            _ => {
                compute_all_terms(model, data, q, v);
                factor_mass_matrix(data).is_ok()
            }
        }
    }

    /// Kinematics of `offset` (frame axes) from the origin of `frame` on `body`, its Jacobian into
    /// `j6` (6 x m); reads the pass `compute` ran (`generic` as there).
    #[allow(clippy::too_many_arguments)]
    pub fn point(
        &self,
        model: &Model,
        data: &Data,
        frame: usize,
        body: Option<usize>,
        offset: &Vec3,
        j6: &mut DMatrix<f64>,
        generic: bool,
    ) -> PointKinematics {
        match (self, body, generic) {
            (DynamicsKernel::Arm3(a), Some(b), false) => {
                fixed_point(a, model, frame, b, offset, j6)
            }
            (DynamicsKernel::Arm6(a), Some(b), false) => {
                fixed_point(a, model, frame, b, offset, j6)
            }
            (DynamicsKernel::Arm7(a), Some(b), false) => {
                fixed_point(a, model, frame, b, offset, j6)
            }
            (
                DynamicsKernel::Arm3(_) | DynamicsKernel::Arm6(_) | DynamicsKernel::Arm7(_),
                None,
                false,
            ) => {
                // a frame on the base: placement in the base frame, no motion
                let fp = model.frames[frame].placement;
                j6.fill(0.0);
                PointKinematics {
                    pos: fp.pos + fp.rot * offset,
                    twist: Vec6::zeros(),
                    bias: Vec6::zeros(),
                    frame_pose: fp,
                }
            }
            _ => {
                let fp = data.frame_pose[frame];
                let p = fp.pos + fp.rot * offset;
                point_jacobian(model, data, body, &p, j6);
                PointKinematics {
                    pos: p,
                    twist: point_velocity(data, body, &p),
                    bias: point_bias_acceleration(data, body, &p),
                    frame_pose: fp,
                }
            }
        }
    }
}

/// One pass of `arm` and its factor, copied into the `Data` fields the law reads.
#[inline(always)]
fn fixed_terms<const N: usize>(
    arm: &mut FixedArm<N>,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
) -> bool {
    arm.compute(q, v);
    if arm.factor().is_err() {
        return false;
    }
    for i in 0..N {
        for j in 0..=i {
            let mij = arm.mass[i][j];
            data.mass_matrix[(i, j)] = mij;
            data.mass_matrix[(j, i)] = mij;
            data.mass_chol[(i, j)] = arm.chol[i][j];
            if j < i {
                data.mass_chol[(j, i)] = 0.0;
            }
        }
        data.nle[i] = arm.nle[i];
        data.gravity_torque[i] = arm.gravity_torque[i];
    }
    true
}

/// Frame pose = body pose ∘ placement, the point, its twist, J̇q̇ and Jacobian from `arm`.
#[inline(always)]
fn fixed_point<const N: usize>(
    arm: &FixedArm<N>,
    model: &Model,
    frame: usize,
    body: usize,
    offset: &Vec3,
    j6: &mut DMatrix<f64>,
) -> PointKinematics {
    let fp = arm.body_pose(body).compose(&model.frames[frame].placement);
    let p = fp.pos + fp.rot * offset;
    let mut jac = [[0.0; N]; 6];
    arm.point_jacobian(body, &p, &mut jac);
    for (k, row) in jac.iter().enumerate() {
        for (j, x) in row.iter().enumerate() {
            j6[(k, j)] = *x;
        }
    }
    PointKinematics {
        pos: p,
        twist: arm.point_velocity(body, &p),
        bias: arm.point_bias_acceleration(body, &p),
        frame_pose: fp,
    }
}
