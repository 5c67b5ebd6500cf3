//! The full dual-arm control step of the `dual_iiwa14/both` case for the Pinocchio peers
//! (`bench/control_peer_full.cpp`, `bench/control_peer_full.py`): the configured parameters the
//! controller is built from (not derived matrices: the peers compute W, W†, the ZOH transitions,
//! the rotated gains themselves), then per step the inputs and our torques after
//! `MultiArmController::step`, from a cold start over one period.
//!
//! The writer supports the subset of the configuration the scenario uses and panics on anything
//! else the peers do not replicate: a mode other than `both`, wrench compensation off or without
//! the internal part, the built-in trajectory, explicit load shares, a control period of 0, the
//! fault path (any step not in phase Normal or with a fault bit). The peers implement the torque
//! limits and the rate limit; the dump ends with `limits_active` (the number of arm-steps where a
//! torque limit clipped, and where the rate limit clipped), so that one knows whether the
//! cross-check exercised them (the cold start of this scenario is rate-limited at a few steps).
//!
//! Format: one `key values...` line each; matrices 3x3 row-major; quaternions `η ε_x ε_y ε_z`.
//! Header: `arms`, `steps`, `dt`, `gravity` (world, 3), `gains` kp_pos kv_pos kp_ori kv_ori (4 x 9,
//! world frame), `singularity` (σ₀, λ²_max), `object_mass`, `object_inertia` (9, object frame),
//! `alpha` (α_p, α_ε), `object_damping_p`, `object_stiffness_p`, `object_damping_eps`,
//! `object_stiffness_eps` (9 each), `internal_p` and `internal_eps` (M, D, K: 27 each),
//! `torque_rate`, `validity` (position margin, velocity factor, max force, max moment); per arm
//! `arm k`, `urdf` (relative to the repository), `ee_frame`, `sensor_frame`, `base_xyz`, `base_rpy`, `grasp_rpy`, `stick`
//! (object frame), `share` (λ_k), `torque_limits`, `null_stiffness`, `null_damping` (n),
//! `posture` (`first_state` = the q of the first step, or n values), `sensor` (bias 6, cutoff Hz,
//! negate 0/1). Per step: `time`, `desired` (pos 3, quat 4, lin_vel 3, ang_vel 3, lin_acc 3,
//! ang_acc 3, world frame), then per arm `q`, `dq`, `wrench` (raw, sensor frame), `tau` (ours).
//! Diagnostics the peers may compare while debugging: `diag_object` (object reference pos 3 and
//! quat 4) per step and `diag_arm` (reference Σ_kr pos 3, quat 4; h_k world 6) per arm.

use super::scenarios::MultiArmScenario;
use std::fmt::Write as _;
use tandem::control::multi_arm::{FaultPhase, Mode, Motion, status};
use tandem::dynamics::spatial::Mat3;

/// [p; η; ε] of a motion's pose (7).
fn pose7(m: &Motion) -> Vec<f64> {
    vec![
        m.pos.x,
        m.pos.y,
        m.pos.z,
        m.quat.eta,
        m.quat.eps.x,
        m.quat.eps.y,
        m.quat.eps.z,
    ]
}

fn line(out: &mut String, key: &str, v: &[f64]) {
    out.push_str(key);
    for x in v {
        let _ = write!(out, " {x:.17e}");
    }
    out.push('\n');
}

fn mat(m: &Mat3) -> Vec<f64> {
    (0..9).map(|i| m[(i / 3, i % 3)]).collect()
}

/// Writes the full-step dump of `s` (its controller is stepped from its current, cold state);
/// `resources` is the folder, relative to the repository, the controller resolved the URDFs in.
pub fn write(path: &std::path::Path, mut s: MultiArmScenario, resources: &std::path::Path) {
    let cfg = s.config.clone();
    let ctrl = &mut s.controller;
    assert_eq!(ctrl.steps(), 0, "the dump starts from a cold controller");
    assert_eq!(cfg.mode, Mode::Both, "the peers replicate mode both only");
    let p = ctrl.params().clone();
    assert!(
        p.wrench_compensation,
        "the peers replicate wrench compensation on only"
    );
    assert!(
        cfg.sensing.internal_compensation.applies(cfg.mode),
        "the peers replicate h = h_k in eq. 8 (internal part compensated) only"
    );
    assert!(cfg.control_period > 0.0);
    assert!(cfg.load_shares.is_none(), "the peers use equal load shares");
    assert!(
        s.inputs.iter().all(|i| !i.use_builtin_trajectory),
        "the peers take the desired motion as input"
    );
    let n_arms = ctrl.num_arms();
    let mut out = String::new();
    let _ = writeln!(out, "arms {n_arms}\nsteps {}", s.inputs.len());
    line(&mut out, "dt", &[cfg.control_period]);
    line(&mut out, "gravity", &cfg.gravity);
    let g = &p.gains;
    let mut gains = Vec::new();
    for m in [&g.kp_pos, &g.kv_pos, &g.kp_ori, &g.kv_ori] {
        gains.extend(mat(m));
    }
    line(&mut out, "gains", &gains);
    line(
        &mut out,
        "singularity",
        &[p.singularity.sigma_threshold, p.singularity.max_damping],
    );
    let o = &p.object;
    line(&mut out, "object_mass", &[o.mass]);
    line(&mut out, "object_inertia", &mat(&o.inertia));
    line(&mut out, "alpha", &[o.alpha_p, o.alpha_eps]);
    line(&mut out, "object_damping_p", &mat(&o.damping_p));
    line(&mut out, "object_stiffness_p", &mat(&o.stiffness_p));
    line(&mut out, "object_damping_eps", &mat(&o.damping_eps));
    line(&mut out, "object_stiffness_eps", &mat(&o.stiffness_eps));
    for (key, imp) in [
        ("internal_p", &p.internal_p),
        ("internal_eps", &p.internal_eps),
    ] {
        let mut v = mat(&imp.mass);
        v.extend(mat(&imp.damping));
        v.extend(mat(&imp.stiffness));
        line(&mut out, key, &v);
    }
    line(&mut out, "torque_rate", &[p.torque_rate]);
    let f = &p.fault;
    line(
        &mut out,
        "validity",
        &[
            f.position_margin,
            f.velocity_factor,
            f.max_force,
            f.max_moment,
        ],
    );
    for (k, a) in cfg.arms.iter().enumerate() {
        let ap = &p.arms[k];
        let _ = writeln!(out, "arm {k}\nurdf {}", resources.join(&a.urdf).display());
        let _ = writeln!(out, "ee_frame {}", a.ee_frame);
        let _ = writeln!(
            out,
            "sensor_frame {}",
            a.sensor_frame.as_deref().unwrap_or(&a.ee_frame)
        );
        line(&mut out, "base_xyz", &a.base_xyz);
        line(&mut out, "base_rpy", &a.base_rpy);
        line(&mut out, "grasp_rpy", &a.grasp_rpy);
        line(&mut out, "stick", &a.stick);
        line(&mut out, "share", &[ctrl.grasp().share(k)]);
        line(&mut out, "torque_limits", ap.torque_limits.as_slice());
        line(&mut out, "null_stiffness", ap.null_stiffness.as_slice());
        line(&mut out, "null_damping", ap.null_damping.as_slice());
        if a.posture.is_none() {
            out.push_str("posture first_state\n");
        } else {
            line(&mut out, "posture", ap.posture.as_slice());
        }
        let mut sensor: Vec<f64> = ap.sensor.bias.iter().copied().collect();
        sensor.push(ap.sensor.cutoff_hz);
        sensor.push(if ap.sensor.negate { 1.0 } else { 0.0 });
        line(&mut out, "sensor", &sensor);
    }
    let mut res = ctrl.new_outputs();
    let (mut worst_rate, mut worst_limit) = (0.0f64, f64::INFINITY);
    let mut prev: Option<Vec<Vec<f64>>> = None;
    let (mut n_saturated, mut n_rate_limited) = (0usize, 0usize);
    for (i, inp) in s.inputs.iter().enumerate() {
        ctrl.step(inp, &mut res);
        assert_eq!(
            res.phase,
            FaultPhase::Normal,
            "step {i}: the peers do not replicate the fault path"
        );
        assert_eq!(
            res.status & (status::FAULT_CAUSES | status::FAULT_ACTIVE),
            0,
            "step {i}: fault bits {:#x}",
            res.status
        );
        line(&mut out, "time", &[inp.time]);
        let d = &inp.desired;
        let mut dv = pose7(d);
        for v in [&d.lin_vel, &d.ang_vel, &d.lin_acc, &d.ang_acc] {
            dv.extend(v.iter());
        }
        line(&mut out, "desired", &dv);
        let r = &res.object_reference;
        line(&mut out, "diag_object", &pose7(r));
        for (k, (ai, ao)) in inp.arms.iter().zip(&res.arms).enumerate() {
            n_saturated += ao.saturated as usize;
            n_rate_limited += ao.rate_limited as usize;
            for (j, t) in ao.tau.iter().enumerate() {
                worst_limit = worst_limit.min(p.arms[k].torque_limits[j] - t.abs());
                if let Some(pv) = &prev {
                    worst_rate = worst_rate.max((t - pv[k][j]).abs());
                }
            }
            line(&mut out, "q", &ai.q);
            line(&mut out, "dq", &ai.dq);
            line(&mut out, "wrench", ai.wrench.as_slice());
            line(&mut out, "tau", &ao.tau);
            let rf = &ao.reference;
            let mut diag = pose7(rf);
            diag.extend(ao.wrench.iter());
            line(&mut out, "diag_arm", &diag);
        }
        prev = Some(res.arms.iter().map(|a| a.tau.clone()).collect());
    }
    let _ = writeln!(out, "limits_active {n_saturated} {n_rate_limited}");
    std::fs::write(path, out).unwrap();
    eprintln!(
        "full step: {n_saturated} saturated and {n_rate_limited} rate-limited arm-steps; smallest torque-limit \
         margin {worst_limit:.2} N.m, largest torque change {worst_rate:.3} N.m per period (limit {:.3})",
        p.torque_rate * cfg.control_period
    );
}
