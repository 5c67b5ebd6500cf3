//! The inner-loop step of the dual-iiwa14 scenario, the part the Pinocchio peers replicate: per
//! arm, the fixed-size all-terms pass, Cholesky of M, the control frame's pose, J, twist and J̇q̇
//! (`ArmKernel::evaluate`) and τ = Jᵀ (Λ (a − J̇q̇ − J M⁻¹ τ₀) + h) + τ₀ + C q̇ + g with the damped Λ
//! and the σ_min estimate (`ArmKernel::torque`). Arm models, control frames, gravity, null-space
//! and singularity parameters are those the controller builds from configs/MultiArmImpedance.toml;
//! q, q̇ and h (the wrist wrench, taken as h at Σ_k) are the scenario's inputs; the task
//! acceleration a(t) is a smooth synthetic sequence (inside the controller it comes from the
//! object and internal impedances). `write` dumps the inputs and our torques for the peers.

use super::scenarios::MultiArmScenario;
use nalgebra::DVector;
use std::fmt::Write as _;
use tandem::control::multi_arm::inner_loop::{
    InnerLoop, InnerLoopGains, InnerLoopReport, NullSpaceParams, SingularityParams,
};
use tandem::control::multi_arm::kernel::ArmKernel;
use tandem::dynamics::spatial::{Mat3, Pose, Vec3, Vec6};
use tandem::dynamics::{Model, load_urdf_file};

pub struct InnerArm {
    pub model: Model,
    pub control_rel_flange: Pose,
    pub inner: InnerLoop,
    pub kernel: ArmKernel,
    pub tau: DVector<f64>,
}

/// (q, q̇, a, h) of one arm at one step
pub type ArmStepInput = (Vec<f64>, Vec<f64>, Vec6, Vec6);

pub struct InnerLoopCase {
    pub arms: Vec<InnerArm>,
    /// per step, per arm: (q, q̇, a, h)
    pub inputs: Vec<Vec<ArmStepInput>>,
    pub i: usize,
}

/// a(t) of arm k: centimetre-scale sinusoids, m/s² and rad/s² (6)
fn task_acceleration(k: usize, i: usize) -> Vec6 {
    let t = i as f64 * 1e-3;
    Vec6::from_fn(|r, _| {
        let w = 2.0 * std::f64::consts::PI * (1.0 + 0.3 * r as f64 + 0.1 * k as f64);
        (if r < 3 { 0.8 } else { 1.5 }) * (w * t + r as f64).sin()
    })
}

impl InnerLoopCase {
    pub fn new(s: &MultiArmScenario) -> Self {
        let cfg = &s.config;
        let g = Vec3::new(cfg.gravity[0], cfg.gravity[1], cfg.gravity[2]);
        let root = super::scenarios::repo();
        let arms = cfg
            .arms
            .iter()
            .enumerate()
            .map(|(k, a)| {
                let mut model =
                    load_urdf_file(&root.join("models").join(&a.urdf)).expect("arm model");
                let base = Pose::from_xyz_rpy(a.base_xyz, a.base_rpy);
                model.gravity = base.rot.transpose() * g;
                let placement = Pose::from_xyz_rpy([0.0; 3], a.grasp_rpy);
                let control = model.add_frame("control", &a.ee_frame, placement).unwrap();
                let sensor = model
                    .frame_id(a.sensor_frame.as_deref().unwrap_or(&a.ee_frame))
                    .unwrap();
                let n = model.nv;
                let gains = InnerLoopGains {
                    kp_pos: Mat3::zeros(),
                    kv_pos: Mat3::zeros(),
                    kp_ori: Mat3::zeros(),
                    kv_ori: Mat3::zeros(),
                };
                let ns = NullSpaceParams {
                    stiffness: DVector::from_element(n, cfg.null_space.stiffness),
                    damping: DVector::from_element(n, cfg.null_space.damping),
                    posture: DVector::from_column_slice(&s.q_grasp[k]),
                };
                let sp = SingularityParams {
                    sigma_threshold: cfg.singularity.sigma_threshold,
                    max_damping: cfg.singularity.max_damping,
                };
                let inner = InnerLoop::new(&model, control, gains, ns, sp);
                let kernel = ArmKernel::new(&model, control, sensor).expect("kernel");
                InnerArm {
                    tau: DVector::zeros(n),
                    model,
                    control_rel_flange: placement,
                    inner,
                    kernel,
                }
            })
            .collect();
        let inputs = s
            .inputs
            .iter()
            .enumerate()
            .map(|(i, inp)| {
                inp.arms
                    .iter()
                    .enumerate()
                    .map(|(k, a)| (a.q.clone(), a.dq.clone(), task_acceleration(k, i), a.wrench))
                    .collect()
            })
            .collect();
        InnerLoopCase { arms, inputs, i: 0 }
    }

    /// One inner-loop step of every arm on the inputs of step `self.i`.
    #[inline]
    pub fn run(&mut self) {
        for (arm, (q, dq, a, h)) in self.arms.iter_mut().zip(&self.inputs[self.i]) {
            let ee = arm
                .kernel
                .evaluate(&arm.inner, q, dq)
                .expect("M positive definite");
            let mut report = InnerLoopReport::default();
            arm.kernel
                .torque(
                    &mut arm.inner,
                    q,
                    dq,
                    a,
                    &ee.bias,
                    h,
                    &mut arm.tau,
                    &mut report,
                )
                .expect("inner-loop torque");
        }
        self.i += 1;
    }
}

impl super::Case for InnerLoopCase {
    fn step(&mut self) {
        self.run();
        std::hint::black_box(&self.arms[0].tau);
    }
    fn wrap(&mut self) {
        self.i = 0;
    }
    fn position(&self) -> usize {
        self.i
    }
    fn len(&self) -> usize {
        self.inputs.len()
    }
}

fn line(out: &mut String, key: &str, v: &[f64]) {
    out.push_str(key);
    for x in v {
        let _ = write!(out, " {x:.17e}");
    }
    out.push('\n');
}

/// Writes the inner-loop inputs of one period (from a cold start) and our torques:
/// `arms A`, `steps S`, per arm `nv`, `flange` name, `gravity` (3), `placement` (R row-major 9,
/// p 3: Σ_k in the flange frame), `stiffness`, `damping`, `posture` (nv), `singularity` (threshold,
/// max damping); then per step and arm `q`, `dq`, `a`, `h`, `tau`.
pub fn write(path: &std::path::Path, s: MultiArmScenario) {
    let mut c = InnerLoopCase::new(&s);
    let mut out = String::new();
    let _ = writeln!(out, "arms {}\nsteps {}", c.arms.len(), c.inputs.len());
    for (k, arm) in c.arms.iter().enumerate() {
        let ns = &arm.inner.null_space;
        let _ = writeln!(
            out,
            "nv {}\nflange {}",
            arm.model.nv, s.config.arms[k].ee_frame
        );
        line(&mut out, "gravity", arm.model.gravity.as_slice());
        let r = arm.control_rel_flange.rot;
        let mut pl: Vec<f64> = (0..9).map(|i| r[(i / 3, i % 3)]).collect();
        pl.extend(arm.control_rel_flange.pos.iter());
        line(&mut out, "placement", &pl);
        line(&mut out, "stiffness", ns.stiffness.as_slice());
        line(&mut out, "damping", ns.damping.as_slice());
        line(&mut out, "posture", ns.posture.as_slice());
        line(
            &mut out,
            "singularity",
            &[
                arm.inner.singularity.sigma_threshold,
                arm.inner.singularity.max_damping,
            ],
        );
    }
    for i in 0..c.inputs.len() {
        c.run();
        for (arm, (q, dq, a, h)) in c.arms.iter().zip(&c.inputs[i]) {
            line(&mut out, "q", q);
            line(&mut out, "dq", dq);
            line(&mut out, "a", a.as_slice());
            line(&mut out, "h", h.as_slice());
            line(&mut out, "tau", arm.tau.as_slice());
        }
    }
    std::fs::write(path, out).unwrap();
}
