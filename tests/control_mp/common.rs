//! Shared harness: configurations, a plant built on the dynamics core's `forward_dynamics`
//! (RK4 with the torque held over the control period), and the instantaneous residuals of
//! eqs. 2, 14 and 18 computed with the plant's true acceleration.

#![allow(dead_code)]

use nalgebra::{DMatrix, DVector};
use std::path::PathBuf;
use tandem::control::multi_point::*;
use tandem::dynamics::*;

pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A shipped configuration with the disturbance observer off: these tests measure the law itself
/// (eq. 2 exact on the model's plant), which d̂ of the sampling error would blur.
pub fn config(name: &str) -> MultiPointConfig {
    let mut cfg =
        MultiPointConfig::from_file(&repo().join("configs").join(name)).expect("config parses");
    cfg.observer.bandwidth = 0.0;
    cfg
}

pub fn controller(cfg: &MultiPointConfig) -> MultiPointController {
    MultiPointController::new(cfg, &repo()).expect("controller builds")
}

/// External loads the plant applies: a wrench [f; μ] at the end-effector point and a force at
/// each virtual point, world frame.
#[derive(Clone, Debug, Default)]
pub struct Loads {
    pub ee_wrench: [f64; 6],
    pub virtual_forces: Vec<[f64; 3]>,
}

/// Rigid-body plant: the same URDF model, integrated by RK4 with zero-order-hold torque.
pub struct Plant {
    pub model: Model,
    pub data: Data,
    ee: (usize, Vec3),
    points: Vec<(usize, Vec3)>,
    j6: DMatrix<f64>,
}

impl Plant {
    pub fn new(ctrl: &MultiPointController) -> Plant {
        let cfg = ctrl.config();
        let model = ctrl.model().clone();
        let f =
            |name: &str, o: [f64; 3]| (model.frame_id(name).unwrap(), Vec3::new(o[0], o[1], o[2]));
        let ee = f(&cfg.end_effector.frame, cfg.end_effector.offset);
        let points = cfg
            .virtual_points
            .iter()
            .map(|v| f(&v.frame, v.offset))
            .collect();
        Plant {
            data: Data::new(&model),
            j6: DMatrix::zeros(6, model.nv),
            model,
            ee,
            points,
        }
    }

    /// World position of a frame point (after forward kinematics).
    fn point(&self, fr: usize, off: &Vec3) -> (Option<usize>, Vec3) {
        let p = &self.data.frame_pose[fr];
        (self.model.frames[fr].body, p.pos + p.rot * off)
    }

    /// World position of the end-effector point and of each virtual point at q.
    pub fn positions(&mut self, q: &DVector<f64>) -> (Vec3, Vec<Vec3>) {
        forward_kinematics(&self.model, &mut self.data, q.as_slice());
        let e = self.point(self.ee.0, &self.ee.1).1;
        let v = self
            .points
            .iter()
            .map(|(f, o)| self.point(*f, o).1)
            .collect();
        (e, v)
    }

    /// World rotation of the end-effector frame at q.
    pub fn ee_rotation(&mut self, q: &DVector<f64>) -> tandem::dynamics::Mat3 {
        forward_kinematics(&self.model, &mut self.data, q.as_slice());
        self.data.frame_pose[self.ee.0].rot
    }

    /// τ of the loads at q: J_eeᵀ h + Σ J_ptᵀ f.
    pub fn load_torque(&mut self, q: &DVector<f64>, loads: &Loads) -> DVector<f64> {
        forward_kinematics(&self.model, &mut self.data, q.as_slice());
        let mut tau = DVector::zeros(self.model.nv);
        let (b, p) = self.point(self.ee.0, &self.ee.1);
        point_jacobian(&self.model, &self.data, b, &p, &mut self.j6);
        tau += self.j6.transpose() * DVector::from_column_slice(&loads.ee_wrench);
        for (i, f) in loads.virtual_forces.iter().enumerate() {
            let (fr, off) = self.points[i];
            let (b, p) = self.point(fr, &off);
            point_jacobian(&self.model, &self.data, b, &p, &mut self.j6);
            tau += self.j6.rows(0, 3).transpose() * DVector::from_column_slice(f);
        }
        tau
    }

    /// q̈ = M⁻¹(τ + τ_loads − C q̇ − g).
    pub fn acceleration(
        &mut self,
        q: &DVector<f64>,
        dq: &DVector<f64>,
        tau: &DVector<f64>,
        loads: &dyn Fn(&DVector<f64>) -> Loads,
    ) -> DVector<f64> {
        let total = tau + self.load_torque(q, &loads(q));
        forward_dynamics(
            &self.model,
            &mut self.data,
            q.as_slice(),
            dq.as_slice(),
            total.as_slice(),
        )
        .expect("M positive definite")
        .clone()
    }

    /// One RK4 step of length dt with τ held.
    pub fn rk4(
        &mut self,
        q: &mut DVector<f64>,
        dq: &mut DVector<f64>,
        tau: &DVector<f64>,
        loads: &dyn Fn(&DVector<f64>) -> Loads,
        dt: f64,
    ) {
        let a1 = self.acceleration(q, dq, tau, loads);
        let (q2, v2) = (&*q + &*dq * (dt / 2.0), &*dq + &a1 * (dt / 2.0));
        let a2 = self.acceleration(&q2, &v2, tau, loads);
        let (q3, v3) = (&*q + &v2 * (dt / 2.0), &*dq + &a2 * (dt / 2.0));
        let a3 = self.acceleration(&q3, &v3, tau, loads);
        let (q4, v4) = (&*q + &v3 * dt, &*dq + &a3 * dt);
        let a4 = self.acceleration(&q4, &v4, tau, loads);
        *q += (&*dq + &v2 * 2.0 + &v3 * 2.0 + &v4) * (dt / 6.0);
        *dq += (&a1 + &a2 * 2.0 + &a3 * 2.0 + &a4) * (dt / 6.0);
    }
}

/// What one closed-loop step measured.
#[derive(Clone, Debug)]
pub struct Record {
    pub t: f64,
    pub q: DVector<f64>,
    pub tau: DVector<f64>,
    pub x: DVector<f64>,
    pub dx: DVector<f64>,
    pub x_v: DVector<f64>,
    pub dx_v: DVector<f64>,
    /// |M_e dẌ + B_e dẊ + K_e dX − F_e| and the size of its terms
    pub eq2_residual: f64,
    pub eq2_scale: f64,
    /// |M_v dẌ_v + B_v dẊ_v + K_v dX_v − F_v| (active rows) and the size of its terms
    pub eq14_residual: f64,
    pub eq14_scale: f64,
    /// |N J_vᵀ (eq. 14 residual)| with N recomputed by nalgebra's inverse, and its scale
    pub eq18_residual: f64,
    pub eq18_scale: f64,
    pub rank_class: RankClass,
    pub near_singular: bool,
    pub singularity_measure: f64,
    pub saturated: bool,
    /// `STATUS_*` bits
    pub status: u32,
    pub fault: FaultCode,
    pub events: Vec<ControllerEvent>,
    /// Cartesian end-effector and virtual-point positions
    pub ee_pos: Vec3,
    pub vp_pos: Vec<Vec3>,
}

/// A controller closed around the plant.
pub struct Sim {
    pub ctrl: MultiPointController,
    pub plant: Plant,
    pub inp: Inputs,
    pub out: Outputs,
    pub q: DVector<f64>,
    pub dq: DVector<f64>,
    /// the plant's acceleration at the previous sample (what a co-simulated plant reports)
    pub ddq_prev: DVector<f64>,
    pub t: f64,
    pub dt: f64,
}

impl Sim {
    pub fn new(cfg: &MultiPointConfig, q0: &[f64]) -> Sim {
        let ctrl = controller(cfg);
        let plant = Plant::new(&ctrl);
        let inp = Inputs::new(&ctrl);
        let out = Outputs::new(&ctrl);
        let m = ctrl.nv();
        Sim {
            dt: cfg.control_period,
            ctrl,
            plant,
            inp,
            out,
            q: DVector::from_column_slice(q0),
            dq: DVector::zeros(m),
            ddq_prev: DVector::zeros(m),
            t: 0.0,
        }
    }

    /// One control period: inputs from the plant (loads measured exactly), controller step,
    /// residuals with the plant's acceleration at this instant, RK4 over the period.
    pub fn step(
        &mut self,
        loads: &dyn Fn(&DVector<f64>) -> Loads,
        set_inputs: &mut dyn FnMut(f64, &mut Inputs),
    ) -> Record {
        let now = loads(&self.q);
        self.inp.time = self.t;
        self.inp.q.copy_from(&self.q);
        self.inp.dq.copy_from(&self.dq);
        self.inp.ddq.copy_from(&self.ddq_prev);
        self.inp.ee_wrench = now.ee_wrench;
        for (i, f) in now.virtual_forces.iter().enumerate() {
            self.inp.virtual_forces[i] = *f;
        }
        set_inputs(self.t, &mut self.inp);
        self.ctrl.step(&self.inp, &mut self.out);
        let tau = self.out.tau.clone();
        let ddq = self.plant.acceleration(&self.q, &self.dq, &tau, loads);
        let rec = self.record(&ddq);
        self.ddq_prev = ddq;
        let (mut q, mut dq) = (self.q.clone(), self.dq.clone());
        self.plant.rk4(&mut q, &mut dq, &tau, loads, self.dt);
        self.q = q;
        self.dq = dq;
        self.t += self.dt;
        rec
    }

    fn record(&mut self, ddq: &DVector<f64>) -> Record {
        let tm = self.ctrl.terms();
        let ee = self.ctrl.end_effector_impedance();
        let dxdd = &tm.jacobian * ddq + &tm.jdot_qdot - &tm.ddx_d;
        let dxd = &tm.x_dot - &tm.dx_d;
        let (a, b, c) = (
            &ee.inertia * &dxdd,
            &ee.damping * &dxd,
            &ee.stiffness * &self.out.dx,
        );
        let eq2 = &a + &b + &c - &tm.f_task;
        let eq2_scale = a.norm() + b.norm() + c.norm() + tm.f_task.norm();
        // eq. 14 on the virtual rows
        let nr = self.ctrl.virtual_rows();
        let mut r14 = DVector::zeros(nr);
        let mut eq14_scale = 0.0;
        if nr > 0 && self.ctrl.config().mode == ControlMode::MultiPoint {
            let dxvdd = &tm.jv * ddq + &tm.jv_dot_qdot - &tm.ddxv_d;
            let dxvd = &tm.xv_dot - &tm.dxv_d;
            for (k, vp) in self.ctrl.virtual_points().iter().enumerate() {
                let imp = self.ctrl.virtual_impedance(k).unwrap();
                let rows = vp.row..vp.row + vp.rows;
                let sl =
                    |v: &DVector<f64>| DVector::from_iterator(vp.rows, rows.clone().map(|r| v[r]));
                let (a, b, c) = (
                    &imp.inertia * sl(&dxvdd),
                    &imp.damping * sl(&dxvd),
                    &imp.stiffness * sl(&self.out.dx_v),
                );
                let r = &a + &b + &c - sl(&tm.f_v);
                eq14_scale += a.norm() + b.norm() + c.norm() + sl(&tm.f_v).norm();
                for (i, row) in rows.enumerate() {
                    r14[row] = r[i];
                }
            }
        }
        // eq. 18 with an independent N: Λ = (J M⁻¹ Jᵀ)⁻¹ by LU inverses
        let minv = tm.mass_matrix.clone().try_inverse().unwrap();
        let j = &tm.jacobian;
        let lambda = (j * &minv * j.transpose()).try_inverse().unwrap();
        let jbar = &minv * j.transpose() * &lambda;
        let n = DMatrix::identity(j.ncols(), j.ncols()) - j.transpose() * jbar.transpose();
        let (eq18, eq18_scale) = if nr > 0 {
            let njv = &n * tm.jv.transpose();
            ((&njv * &r14).norm(), njv.norm() * eq14_scale)
        } else {
            (0.0, 0.0)
        };
        let (ee_pos, vp_pos) = self.plant.positions(&self.q);
        Record {
            t: self.t,
            q: self.q.clone(),
            tau: self.out.tau.clone(),
            x: self.out.x.clone(),
            dx: self.out.dx.clone(),
            x_v: self.out.x_v.clone(),
            dx_v: self.out.dx_v.clone(),
            eq2_residual: eq2.norm(),
            eq2_scale,
            eq14_residual: r14.norm(),
            eq14_scale,
            eq18_residual: eq18,
            eq18_scale,
            rank_class: self.out.rank_class,
            near_singular: self.out.near_singular,
            singularity_measure: self.out.singularity_measure,
            saturated: self.out.saturated,
            status: self.out.status,
            fault: self.out.fault,
            events: self.out.events.iter().copied().collect(),
            ee_pos,
            vp_pos,
        }
    }

    /// Runs `steps` periods and returns every record.
    pub fn run(
        &mut self,
        steps: usize,
        loads: &dyn Fn(&DVector<f64>) -> Loads,
        set_inputs: &mut dyn FnMut(f64, &mut Inputs),
    ) -> Vec<Record> {
        (0..steps).map(|_| self.step(loads, set_inputs)).collect()
    }
}

pub fn no_loads(n_points: usize) -> impl Fn(&DVector<f64>) -> Loads {
    move |_q: &DVector<f64>| Loads {
        ee_wrench: [0.0; 6],
        virtual_forces: vec![[0.0; 3]; n_points],
    }
}

pub fn no_inputs() -> impl FnMut(f64, &mut Inputs) {
    |_t: f64, _i: &mut Inputs| {}
}

pub fn max_of(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, f64::max)
}

pub fn rms_of(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x * x, n + 1));
    (s / n.max(1) as f64).sqrt()
}

/// Deterministic pseudo-random numbers (xorshift64*), uniform in [lo, hi).
pub struct Rng(pub u64);

impl Rng {
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let r = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        lo + (hi - lo) * ((r >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// A Cartesian-task configuration for `urdf` with diagonal impedances and the given virtual
/// points (TOML snippets of `[[virtual_points]]` tables).
pub fn cartesian_config(
    urdf: &str,
    frame: &str,
    dirs: &str,
    me: f64,
    be: f64,
    ke: f64,
    points: &[String],
    extra: &str,
) -> MultiPointConfig {
    let n = dirs.split(',').count();
    let d = |v: f64| format!("{{ diag = [{}] }}", vec![v.to_string(); n].join(", "));
    let text = format!(
        r#"urdf = "{urdf}"
mode = "multi_point"
control_period = 0.001
{extra}
[end_effector]
frame = "{frame}"
[task]
coordinates = "cartesian"
directions = [{dirs}]
[end_effector_impedance]
inertia = {}
damping = {}
stiffness = {}
[acceleration_source]
kind = "model"
[trajectory]
end_effector = {{ kind = "hold" }}
virtual_points = {{ kind = "hold" }}
{}
"#,
        d(me),
        d(be),
        d(ke),
        points.join("\n")
    );
    MultiPointConfig::from_toml_str(&text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// A `[[virtual_points]]` table with diagonal impedances in the planar directions x, y.
pub fn planar_point(
    name: &str,
    frame: &str,
    offset: [f64; 3],
    mv: f64,
    bv: f64,
    kv: f64,
) -> String {
    format!(
        r#"[[virtual_points]]
name = "{name}"
frame = "{frame}"
offset = [{}, {}, {}]
directions = ["x", "y"]
impedance = {{ inertia = {{ diag = [{mv}, {mv}] }}, damping = {{ diag = [{bv}, {bv}] }}, stiffness = {{ diag = [{kv}, {kv}] }} }}
"#,
        offset[0], offset[1], offset[2]
    )
}
