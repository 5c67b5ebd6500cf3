//! The end-effector force from the arm's joint torque sensors (`end_effector.sensor.source =
//! "joint_torque"`), before the law runs: τ̂_ext from the measured link-side τ_J
//! ([`crate::control::joint_torque`]) and, with τ̂_ext = τ_J − M q̈ − n = −J_eᵀ F_e for a force
//! F_e on the robot, F_e = −(J_e J_eᵀ + λ² I)⁻¹ J_e τ̂_ext. The law then reads F_e as it reads a
//! measured `ee_wrench`; the part of τ̂_ext that J_eᵀ cannot explain is added to the torque
//! (`actuation`). All of τ̂_ext is taken as the end effector's: a contact on a link would be read
//! as a force there, so the virtual points keep measured forces.

use nalgebra::{DMatrix, DVector};

use super::controller::{FaultCode, FaultInfo, Inputs, PointRef};
use crate::control::joint_torque::{JointTorqueWrench, wrench_from_joint_torque};
use crate::dynamics::{Data, Model, compute_all_terms, point_jacobian};

/// Workspace of the stage (allocated once).
#[derive(Clone, Debug)]
pub(crate) struct JointTorqueStage {
    data: Data,
    /// J_e of the end-effector point, world axes (6 x m)
    j6: DMatrix<f64>,
    /// the step's inputs with `ee_wrench` = F_e from the joint torques
    pub inputs: Inputs,
    /// bound on |τ̂_ext,i|: twice the joint's torque limit, N.m (m)
    bound: DVector<f64>,
    /// J_eᵀ h, N.m (m)
    explained: DVector<f64>,
}

impl JointTorqueStage {
    pub fn new(model: &Model, inputs: Inputs, torque_limit: &DVector<f64>) -> Self {
        let m = model.nv;
        Self {
            data: Data::new(model),
            j6: DMatrix::zeros(6, m),
            inputs,
            bound: torque_limit * 2.0,
            explained: DVector::zeros(m),
        }
    }

    /// τ̂_ext from this period's τ_J (`inp.joint_torque`), then `self.inputs` = `inp` with F_e
    /// estimated. The first period seeds the estimate with no contact (and starts the tare).
    pub fn sense(
        &mut self,
        model: &Model,
        ee: &PointRef,
        period: f64,
        inp: &Inputs,
        jt: &mut JointTorqueWrench,
    ) -> Result<(), FaultInfo> {
        let (q, dq) = (inp.q.as_slice(), inp.dq.as_slice());
        compute_all_terms(model, &mut self.data, q, dq);
        let data = &self.data;
        jt.update(
            period,
            q,
            dq,
            inp.joint_torque.as_slice(),
            self.bound.as_slice(),
            |x, y| {
                for (i, yi) in y.iter_mut().enumerate() {
                    *yi = (0..x.len()).map(|j| data.mass_matrix[(i, j)] * x[j]).sum();
                }
            },
            |t, out| {
                for (i, o) in out.iter_mut().enumerate() {
                    *o = t[i] - data.nle[i];
                }
            },
        );
        if !jt.seeded {
            self.explained.fill(0.0);
            jt.expect(self.explained.as_slice());
        }
        let point = match ee.body {
            Some(b) => data.body_pose[b].transform_point(&ee.body_offset),
            None => ee.body_offset,
        };
        point_jacobian(model, data, ee.body, &point, &mut self.j6);
        let j6 = &self.j6;
        let h = wrench_from_joint_torque(|r, i| j6[(r, i)], model.nv, jt.external.as_slice())
            .ok_or(FaultInfo {
                code: FaultCode::NumericalFailure,
                input: "joint_torque",
                index: 0,
            })?;
        for i in 0..model.nv {
            self.explained[i] = (0..6).map(|r| j6[(r, i)] * h[r]).sum();
        }
        jt.set_explained(self.explained.as_slice());
        copy_inputs(&mut self.inputs, inp);
        for (w, x) in self.inputs.ee_wrench.iter_mut().zip(h) {
            *w = -x;
        }
        Ok(())
    }
}

/// dst = src without allocating (equal sizes).
fn copy_inputs(dst: &mut Inputs, src: &Inputs) {
    dst.time = src.time;
    dst.ee_wrench = src.ee_wrench;
    dst.virtual_forces.copy_from_slice(&src.virtual_forces);
    for (d, s) in [
        (&mut dst.q, &src.q),
        (&mut dst.dq, &src.dq),
        (&mut dst.ddq, &src.ddq),
        (&mut dst.joint_torque, &src.joint_torque),
        (&mut dst.x_d, &src.x_d),
        (&mut dst.dx_d, &src.dx_d),
        (&mut dst.ddx_d, &src.ddx_d),
        (&mut dst.xv_d, &src.xv_d),
        (&mut dst.dxv_d, &src.dxv_d),
        (&mut dst.ddxv_d, &src.ddxv_d),
    ] {
        d.copy_from(s);
    }
}
