//! The nominal operating point of a cell: every arm at its home posture, at rest, holding the
//! object still. It gives the FMUs their start values (a stock master that leaves the inputs at
//! their defaults then steps a controller that holds the object, not one that sees it fall) and
//! the plant its holding torques.
//!
//! At rest the arms apply h_e = −m_e g to the object (about its origin), distributed without an
//! internal part: h_k = W† h_e (eq. 5). Arm k then needs τ_k = g_k(q) + J_kᵀ h_k (eq. 1 with
//! q̇ = q̈ = 0), and its wrist sensor reads h_k moved to the sensor frame, with the sensor's sign
//! convention and bias.

use super::config::{ConfigError, MultiArmConfig, invalid};
use super::ft_sensor::wrench_at_sensor;
use super::grasp::Grasp;
use super::orientation::Quaternion;
use crate::dynamics::spatial::{Mat3, Pose, Vec3, Vec6, rotate6};
use crate::dynamics::{Data, Model, forward_kinematics, frame_jacobian, gravity};
use nalgebra::{DMatrix, DVector};

/// What one arm sees and does at the operating point.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmAtRest {
    /// h_k: the wrench the arm applies to the object at its end-effector point, world frame (6)
    pub wrench_world: Vec6,
    /// the raw sensor reading: h_k in the sensor frame (moment about the sensor origin), with the
    /// sensor's sign convention and bias, N and N.m (6)
    pub reading: Vec6,
    /// τ_k = g_k(q) + J_kᵀ h_k, the joint torques that hold the object at rest, N.m (n)
    pub torque: DVector<f64>,
}

/// The object pose and every arm's wrench, reading and torque at the operating point.
#[derive(Clone, Debug, PartialEq)]
pub struct OperatingPoint {
    /// object origin, the average over the arms of p_k + R_k ᵉs_k (as the controller measures it), world, m
    pub object_position: Vec3,
    /// object orientation from arm 0's control frame (eq. 7: the control frames are aligned with the object)
    pub object_quaternion: Quaternion,
    /// per arm (N)
    pub arms: Vec<ArmAtRest>,
}

/// The operating point at joint positions `q[k]` of the arms of `config` (`models[k]` parsed from
/// `config.arms[k].urdf`). Fails on a wrong number of joint values or a frame the model lacks.
pub fn operating_point(
    config: &MultiArmConfig,
    models: &[Model],
    q: &[Vec<f64>],
) -> Result<OperatingPoint, ConfigError> {
    if models.len() != config.arms.len() || q.len() != config.arms.len() {
        return Err(invalid(
            "arms",
            q.len(),
            format!("one model and one posture per arm ({})", config.arms.len()),
        ));
    }
    let g_world = Vec3::from(config.gravity);
    let mut sticks = Vec::with_capacity(models.len());
    // per arm: base pose, control-frame pose (world), sensor pose (base), ee position (base), J (base)
    let mut frames = Vec::with_capacity(models.len());
    for (k, ((a, model), qk)) in config.arms.iter().zip(models).zip(q).enumerate() {
        if qk.len() != model.nv || qk.iter().any(|x| !x.is_finite()) {
            return Err(invalid(
                format!("arms[{k}].q0"),
                qk,
                format!("{} finite entries (one per joint)", model.nv),
            ));
        }
        let frame = |name: &str, what: &str| {
            model.frame_id(name).map_err(|e| ConfigError::Model {
                parameter: format!("arms[{k}].{what}"),
                value: name.to_string(),
                message: e.to_string(),
            })
        };
        let ee = frame(&a.ee_frame, "ee_frame")?;
        let sensor = frame(
            a.sensor_frame.as_deref().unwrap_or(&a.ee_frame),
            "sensor_frame",
        )?;
        let base = Pose::from_xyz_rpy(a.base_xyz, a.base_rpy);
        let mut model = model.clone();
        model.gravity = base.rot.transpose() * g_world;
        let mut data = Data::new(&model);
        forward_kinematics(&model, &mut data, qk);
        let ee_base = data.frame_pose[ee];
        let sensor_base = data.frame_pose[sensor];
        let mut jac = DMatrix::zeros(6, model.nv);
        frame_jacobian(&model, &data, ee, &mut jac);
        let tau_g = gravity(&model, &mut data, qk).clone();
        let control_world = base
            .compose(&ee_base)
            .compose(&Pose::from_xyz_rpy([0.0; 3], a.grasp_rpy));
        sticks.push(Vec3::from(a.stick));
        frames.push((base, control_world, sensor_base, ee_base.pos, jac, tau_g));
    }
    let mut grasp = Grasp::new(&sticks, config.load_shares.as_deref()).map_err(|m| {
        invalid(
            "arms[*].stick",
            config.arms.iter().map(|a| a.stick).collect::<Vec<_>>(),
            m,
        )
    })?;
    let r_e: Mat3 = frames[0].1.rot;
    grasp.update(&r_e);
    let object_position = frames
        .iter()
        .zip(&sticks)
        .map(|(f, s)| f.1.pos + f.1.rot * s)
        .sum::<Vec3>()
        / frames.len() as f64;
    let weight = -g_world * config.object.mass;
    let mut wrenches = vec![Vec6::zeros(); frames.len()];
    grasp.motion_wrenches(
        &Vec6::new(weight.x, weight.y, weight.z, 0.0, 0.0, 0.0),
        &mut wrenches,
    );
    let arms = frames
        .iter()
        .zip(&wrenches)
        .zip(&config.arms)
        .map(|(((base, _, sensor, ee_pos, jac, tau_g), h_world), a)| {
            let h_base = rotate6(&base.rot.transpose(), h_world);
            let at_sensor = wrench_at_sensor(sensor, ee_pos, &h_base);
            let signed = if a.sensor.negate {
                -at_sensor
            } else {
                at_sensor
            };
            ArmAtRest {
                wrench_world: *h_world,
                reading: signed + Vec6::from_column_slice(&a.sensor.bias),
                torque: tau_g + jac.transpose() * h_base,
            }
        })
        .collect();
    Ok(OperatingPoint {
        object_position,
        object_quaternion: Quaternion::from_rotation_matrix(&r_e),
        arms,
    })
}
