//! From the law's terms to the torque sent: eq. 8's d̂, the sub-task faded out near a rank loss of
//! J_c, and the torque limits taken from the sub-task before the end effector.
//!
//! τ = τ_task + s w τ_add, with τ_task = τ_effector + τ_comp + τ_cancel + d̂:
//! - with the `joint_torque` source d̂ is the torque sent less τ_J (the friction the link-side
//!   sensors do not see) and τ̂_ext's part no end-effector wrench explains is added
//!   ([`crate::control::joint_torque`]);
//! - d̂ comes from the shared [`DisturbanceObserver`] on the model's balance
//!   M q̈ + n + Jᵀh = τ − d (n = C q̇ + g). The inputs are forces *on* the robot (F_e, F_v), so
//!   Jᵀh = −(J_eᵀ F_e + Σ J_ptᵀ F_pt) = −τ_ext: the observer sees model error and friction, not the
//!   measured contact. It records the torque sent (after the clamp), so it never winds up.
//! - w = x²(3 − 2x), x = min(σ_min / σ₀, 1), σ_min the smallest singular value of the
//!   row-normalised J_c and σ₀ = `numerics.jc_sigma_threshold`: C¹, 1 away from the rank loss.
//!   The sub-task sent is w τ_add − (1 − w) N D q̇ (D = `numerics.jc_fade_damping`): scaling τ_add
//!   by w only raises the virtual inertia the null space shows (μ → μ/w), the damping keeps the
//!   released null space from swinging, and neither reaches the end effector (J M⁻¹ N = 0).
//! - s ∈ [0, 1] is the largest factor that keeps every |τᵢ| within its limit. When even s = 0
//!   exceeds a limit, τ is clamped joint by joint and the end-effector task cannot be met.
//!
//! Each condition is latched: on when it appears, off after [`EXIT_PERIODS`] clear periods, so
//! that a condition that flickers gives one entry and one exit line.

use super::controller::{ControllerEvent, Outputs, RunState, Terms};
use crate::control::joint_torque::JointTorqueWrench;
use crate::control::observer::DisturbanceObserver;

/// `Outputs::status` bit: Λ is damped near a singularity of J (`near_singular`).
pub const STATUS_NEAR_SINGULAR: u32 = 1;
/// some |τᵢ| reached its limit
pub const STATUS_SATURATED: u32 = 2;
/// the sub-task torque is scaled down (s w < 1) or given up (s w = 0)
pub const STATUS_SUBTASK_REDUCED: u32 = 4;
/// the torque limits bind with the sub-task given up: the end-effector impedance is not met
pub const STATUS_EFFECTOR_UNMET: u32 = 8;
/// σ_min(J_c) below its threshold: the sub-task fades out (w < 1)
pub const STATUS_JC_RANK_LOSS: u32 = 16;
/// a fault is active (the safe torque is sent)
pub const STATUS_FAULT: u32 = 32;

/// Clear periods before a latched condition is reported as left.
pub const EXIT_PERIODS: u32 = 50;

/// A condition with a delayed exit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Latch {
    pub on: bool,
    /// consecutive clear periods while on
    pub clear: u32,
}

impl Latch {
    /// Some(true) on entry, Some(false) on exit.
    fn update(&mut self, active: bool) -> Option<bool> {
        if active {
            self.clear = 0;
            if !self.on {
                self.on = true;
                return Some(true);
            }
        } else if self.on {
            self.clear += 1;
            if self.clear >= EXIT_PERIODS {
                *self = Latch::default();
                return Some(false);
            }
        }
        None
    }
}

/// The state `send` carries between periods (part of the saved state).
#[derive(Clone, Debug, PartialEq)]
pub struct ActuationState {
    pub observer: DisturbanceObserver,
    /// τ̂_ext of the `joint_torque` source (unused with a measured force)
    pub joint_torque: JointTorqueWrench,
    pub subtask: Latch,
    pub unmet: Latch,
    pub rank_loss: Latch,
}

impl ActuationState {
    pub fn new(m: usize, bandwidth: f64, joint_torque: JointTorqueWrench) -> Self {
        Self {
            observer: DisturbanceObserver::new(m, bandwidth),
            joint_torque,
            subtask: Latch::default(),
            unmet: Latch::default(),
            rank_loss: Latch::default(),
        }
    }
}

/// The fixed inputs of `send`.
pub(crate) struct Limits<'a> {
    /// |τᵢ| bound, N.m (m)
    pub torque: &'a [f64],
    pub period: f64,
    /// σ₀ of the fade, and whether a sub-task exists (multi-point mode with an active row)
    pub sigma0: f64,
    pub subtask: bool,
    /// joint damping D that replaces the faded sub-task, N.m.s/rad
    pub fade_damping: f64,
    /// τ_J of the `joint_torque` source, N.m (m): d̂ is then the torque sent less τ_J (the
    /// friction), and τ̂_ext's part no end-effector wrench explains is added
    pub joint_torque: Option<&'a [f64]>,
}

/// w(σ_min / σ₀) of the module docs.
pub(crate) fn fade(sigma_min: f64, sigma0: f64) -> f64 {
    if sigma0 <= 0.0 {
        return 1.0;
    }
    let x = (sigma_min / sigma0).clamp(0.0, 1.0);
    if x.is_nan() {
        0.0
    } else {
        x * x * (3.0 - 2.0 * x)
    }
}

/// Largest s ∈ [0, 1] with |aᵢ + s bᵢ| ≤ limᵢ for all i, or None when some |aᵢ| > limᵢ.
pub(crate) fn subtask_scale(a: &[f64], b: &[f64], lim: &[f64]) -> Option<f64> {
    let mut s = 1.0f64;
    for ((&a, &b), &l) in a.iter().zip(b).zip(lim) {
        if a.abs() > l {
            return None;
        }
        let top = a + b;
        if top > l {
            s = s.min((l - a) / b);
        } else if top < -l {
            s = s.min((-l - a) / b);
        }
    }
    Some(s.clamp(0.0, 1.0))
}

/// The torque of one valid period into `out.tau` (and d̂, s w, the flags, the events); `q`, `dq`
/// are this period's q and q̇. Writes `t.tau_unclamped` (τ_task + w τ_add), `t.subtask_sent` (s w τ_add)
/// and `t.observed_balance`.
pub(crate) fn send(
    t: &mut Terms,
    st: &mut RunState,
    out: &mut Outputs,
    q: &[f64],
    dq: &[f64],
    lim: &Limits,
) {
    let m = dq.len();
    let a = &mut st.actuation;
    let mass = &t.mass_matrix;
    match lim.joint_torque {
        Some(tau_j) => a.observer.update(lim.period, q, dq, lim.torque, |_, y| {
            y.copy_from_slice(tau_j)
        }),
        None => a.observer.update(lim.period, q, dq, lim.torque, |x, y| {
            for (i, yi) in y.iter_mut().enumerate() {
                *yi = (0..m).map(|j| mass[(i, j)] * x[j]).sum();
            }
        }),
    }
    let d = a.observer.estimate.as_slice();
    let residual = a.joint_torque.residual.as_slice();
    let sensed = lim.joint_torque.is_some();
    let sigma_min = if lim.subtask && out.jc_rows > 0 {
        t.jc_singular_values[out.jc_rows.min(m) - 1]
    } else {
        f64::INFINITY
    };
    let w = if lim.subtask {
        fade(sigma_min, lim.sigma0)
    } else {
        1.0
    };
    let tau = out.tau.as_mut_slice();
    let sub = t.subtask_sent.as_mut_slice();
    for i in 0..m {
        tau[i] = t.tau_effector[i] + t.tau_comp[i] + t.tau_cancel[i] + d[i];
        if sensed {
            tau[i] += residual[i];
        }
        // what the sub-task gives up becomes null-space damping −N D q̇ (the null space stays damped)
        let damp: f64 = (0..m).map(|j| t.projector[(i, j)] * dq[j]).sum();
        sub[i] = w * t.tau_add[i] - (1.0 - w) * lim.fade_damping * damp;
        t.tau_unclamped[i] = tau[i] + sub[i];
    }
    let scale = subtask_scale(tau, sub, lim.torque);
    let s = scale.unwrap_or(0.0);
    let mut sat = false;
    for i in 0..m {
        sub[i] *= s;
        let v = tau[i] + sub[i];
        let c = v.clamp(-lim.torque[i], lim.torque[i]);
        sat |= c != v;
        tau[i] = c;
        t.observed_balance[i] = if sensed {
            c
        } else {
            c - t.tau_comp[i] + t.tau_external[i]
        };
    }
    a.observer.record(q, dq, t.observed_balance.as_slice());
    out.saturated = sat;
    out.subtask_scale = s * w;
    out.disturbance
        .as_mut_slice()
        .copy_from_slice(a.observer.estimate.as_slice());
    if let Some(on) = a.subtask.update(lim.subtask && s * w < 1.0) {
        out.events.push(ControllerEvent::SubtaskReduced {
            entered: on,
            scale: s * w,
        });
    }
    if let Some(on) = a.unmet.update(scale.is_none()) {
        out.events
            .push(ControllerEvent::EffectorUnmet { entered: on });
    }
    if let Some(on) = a.rank_loss.update(lim.subtask && sigma_min < lim.sigma0) {
        out.events.push(ControllerEvent::JcRankLoss {
            entered: on,
            sigma_min,
        });
    }
    out.status = status_bits(out, a);
}

/// `Outputs::status` of a period from the flags and the latches.
pub(crate) fn status_bits(out: &Outputs, a: &ActuationState) -> u32 {
    let mut b = 0;
    for (on, bit) in [
        (out.near_singular, STATUS_NEAR_SINGULAR),
        (out.saturated, STATUS_SATURATED),
        (a.subtask.on, STATUS_SUBTASK_REDUCED),
        (a.unmet.on, STATUS_EFFECTOR_UNMET),
        (a.rank_loss.on, STATUS_JC_RANK_LOSS),
        (out.fault as i32 != 0, STATUS_FAULT),
    ] {
        if on {
            b |= bit;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_keeps_every_joint_within_its_limit() {
        // joint 0 binds at s = 0.5, joint 1 at s = 0.25 (from below)
        let s = subtask_scale(&[1.0, -1.0], &[2.0, -12.0], &[2.0, 4.0]).unwrap();
        assert!((s - 0.25).abs() < 1e-15, "{s}");
        assert_eq!(
            subtask_scale(&[1.0, 0.0], &[0.5, 0.0], &[2.0, 1.0]),
            Some(1.0)
        );
        // the task alone exceeds joint 1's limit
        assert_eq!(subtask_scale(&[1.0, 5.0], &[0.0, 0.0], &[2.0, 4.0]), None);
    }

    #[test]
    fn fade_is_c1_and_one_above_the_threshold() {
        let s0 = 0.05;
        assert_eq!(fade(0.06, s0), 1.0);
        assert_eq!(fade(0.0, s0), 0.0);
        assert!((fade(0.025, s0) - 0.5).abs() < 1e-15);
        // slope → 0 at both ends (finite differences)
        let h = 1e-7;
        assert!(((fade(s0, s0) - fade(s0 - h, s0)) / h).abs() < 1e-3);
        assert!((fade(h, s0) / h).abs() < 1e-3);
        assert_eq!(fade(0.0, 0.0), 1.0, "threshold 0: no fade");
    }

    #[test]
    fn latch_reports_one_entry_and_one_exit_for_a_flickering_condition() {
        let mut l = Latch::default();
        let mut events = vec![];
        for k in 0..200 {
            let active = k < 100 && k % 2 == 0;
            if let Some(e) = l.update(active) {
                events.push((k, e));
            }
        }
        assert_eq!(events, vec![(0, true), (98 + EXIT_PERIODS as usize, false)]);
    }
}
