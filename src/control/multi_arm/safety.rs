//! Torque limits, torque-rate limit, input validation and the fault policy.
//!
//! **Fault policy** (non-finite or absurd inputs, see `FaultPolicy`). A step whose inputs are
//! invalid (NaN/Inf in q, q̇, a wrench, the time or the desired trajectory; a joint angle more
//! than `position_margin` outside its limits; |q̇| above `velocity_factor` × the velocity limit; a
//! force or moment above `max_force`/`max_moment`; a desired quaternion of norm outside
//! [0.5, 2]; a desired object motion beyond the arms' envelope, `desired_beyond`) puts the controller in fault for *all* arms (they hold one object together):
//! 1. **Hold**: the last torque output before the fault is held for `hold_periods` periods;
//! 2. **Ramp**: the torque moves linearly over `ramp_time` to the safe torque;
//! 3. **Safe**: τ_safe = g(q) − d ⊙ q̇: gravity compensation of the arm (not of the object) at the
//!    current state when q, q̇ of that arm are valid, else at the last valid state; joint damping
//!    d_i = min(d_safe, ½ M_ii / h) (explicit damping sampled at h is unstable above 2 M_ii / h,
//!    which a light wrist joint reaches with a few N.m.s/rad at 1 kHz), applied to the current
//!    q̇_i when it is finite and plausible and omitted otherwise (a stale velocity would make a
//!    constant torque, not damping). A held object therefore sinks slowly, braked by the damping.
//!
//! Recovery: after `recovery_periods` consecutive valid steps the control law runs again and
//! the output blends linearly from the torque at that moment to the control torque over
//! `ramp_time` (**Recovering**), then **Normal**. The impedance integrators are frozen while in
//! fault; on recovery (and at the first control step) their displacements restart so that the
//! references coincide with the measured poses, and the impedances then pull them back to the
//! desired motion with their own dynamics (bumpless transfer; in positional mode only the blend
//! softens the return). Torque limits and the rate limit apply in every phase, and a non-finite
//! torque is never output.
//! A numerical failure the input checks did not foresee gets one retry: if it recurs while
//! blending back, the episode goes on without a new log line (ramp from the present torque to
//! the safe torque) and is latched (status bit `LATCHED`): no further recovery until reset, so
//! a persistent failure converges to the safe torque instead of cycling hold-ramp-resume.
//! Each fault entry and each recovery produces one log message; warnings (near singular,
//! saturated, sensor frozen) are logged once per arm for the lifetime of the controller.

use super::motion::Motion;
use crate::control::envelope::{Envelope, norm};
use crate::dynamics::spatial::Vec3;
use core::fmt;
use nalgebra::DVector;

/// Status bits of `Outputs::status` (an FMI integer).
pub mod status {
    /// the fault policy is active (hold, ramp, safe or recovering)
    pub const FAULT_ACTIVE: u32 = 1 << 0;
    /// a joint position or velocity is NaN or infinite
    pub const NONFINITE_STATE: u32 = 1 << 1;
    /// a joint position is far outside its limits or a velocity is absurd
    pub const STATE_OUT_OF_RANGE: u32 = 1 << 2;
    /// a wrench measurement is non-finite or absurd
    pub const INVALID_WRENCH: u32 = 1 << 3;
    /// the desired trajectory or the time is non-finite, or the quaternion is degenerate
    pub const INVALID_TRAJECTORY: u32 = 1 << 4;
    /// an arm is near a singularity (damped least squares active)
    pub const NEAR_SINGULAR: u32 = 1 << 5;
    /// a torque limit clipped the command
    pub const TORQUE_SATURATED: u32 = 1 << 6;
    /// the torque-rate limit clipped the command
    pub const RATE_LIMITED: u32 = 1 << 7;
    /// a wrench sensor has returned bit-identical values for too many periods
    pub const SENSOR_FROZEN: u32 = 1 << 8;
    /// a numerical failure (mass matrix or operational inertia not positive definite, or a
    /// non-finite torque was computed)
    pub const NUMERICAL: u32 = 1 << 9;
    /// the output is blending back from the safe torque to the control torque
    pub const RECOVERING: u32 = 1 << 10;

    /// the inputs have the wrong number of arms or joints
    pub const BAD_INPUT_SHAPE: u32 = 1 << 11;
    /// an impedance's displacement or its rate reached its bound (`impedance_limits`)
    pub const IMPEDANCE_LIMITED: u32 = 1 << 12;
    /// a numerical failure recurred when control resumed: the safe torque stays until reset
    pub const LATCHED: u32 = 1 << 13;

    /// Bits that are faults (they trigger the fault policy); the others are warnings.
    pub const FAULT_CAUSES: u32 = NONFINITE_STATE
        | STATE_OUT_OF_RANGE
        | INVALID_WRENCH
        | INVALID_TRAJECTORY
        | NUMERICAL
        | BAD_INPUT_SHAPE;
    /// Bits that are warnings (reported, the control law keeps running).
    pub const WARNINGS: u32 = NEAR_SINGULAR | TORQUE_SATURATED | SENSOR_FROZEN | IMPEDANCE_LIMITED;
}

/// How the controller reacts to invalid inputs, and what counts as invalid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FaultPolicy {
    /// periods the last valid torque is held after a fault, ≥ 0
    pub hold_periods: u32,
    /// duration of the ramp to the safe torque, and of the blend back on recovery, s (≥ 0)
    pub ramp_time: f64,
    /// consecutive valid periods needed to recover, ≥ 1
    pub recovery_periods: u32,
    /// joint damping of the safe torque, N.m.s/rad (≥ 0)
    pub safe_damping: f64,
    /// a joint angle further than this outside its limits is absurd, rad or m (> 0)
    pub position_margin: f64,
    /// |q̇| above this multiple of the URDF velocity limit is absurd (> 0)
    pub velocity_factor: f64,
    /// a measured force above this norm is absurd, N (> 0)
    pub max_force: f64,
    /// a measured moment above this norm is absurd, N.m (> 0)
    pub max_moment: f64,
    /// periods of bit-identical wrench readings after which a sensor counts as frozen (0 = off)
    pub frozen_periods: u32,
}

impl Default for FaultPolicy {
    fn default() -> Self {
        Self {
            hold_periods: 5,
            ramp_time: 0.5,
            recovery_periods: 10,
            safe_damping: 5.0,
            position_margin: 0.5,
            velocity_factor: 5.0,
            max_force: 1e5,
            max_moment: 1e4,
            frozen_periods: 100,
        }
    }
}

/// Phase of the fault policy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaultPhase {
    Normal = 0,
    Hold = 1,
    Ramp = 2,
    Safe = 3,
    Recovering = 4,
}

impl FaultPhase {
    pub fn from_u8(x: u8) -> Option<Self> {
        Some(match x {
            0 => Self::Normal,
            1 => Self::Hold,
            2 => Self::Ramp,
            3 => Self::Safe,
            4 => Self::Recovering,
            _ => return None,
        })
    }
}

/// What happened to the fault state machine in one step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaultEvent {
    None,
    /// inputs became invalid: log once, hold the last torque
    Entered,
    /// inputs valid for `recovery_periods`: start blending back
    Recovered,
}

/// The fault state machine (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FaultState {
    pub phase: FaultPhase,
    /// periods spent in the current phase
    pub periods: u64,
    /// consecutive valid periods
    pub valid_streak: u64,
    /// status bits of the cause of the current (or last) fault
    pub cause: u32,
}

impl Default for FaultState {
    fn default() -> Self {
        Self {
            phase: FaultPhase::Normal,
            periods: 0,
            valid_streak: 0,
            cause: 0,
        }
    }
}

impl FaultState {
    /// Advances the machine with this step's validity (`cause` = 0 when valid).
    pub fn update(&mut self, cause: u32, policy: &FaultPolicy, dt: f64) -> FaultEvent {
        let valid = cause == 0;
        self.valid_streak = if valid { self.valid_streak + 1 } else { 0 };
        // the ramp length only where a phase counts towards it (not in Normal)
        let ramp = || ramp_periods(policy.ramp_time, dt);
        match self.phase {
            FaultPhase::Normal => {
                if !valid {
                    self.enter(policy, cause);
                    return FaultEvent::Entered;
                }
            }
            FaultPhase::Recovering => {
                if !valid {
                    self.enter(policy, cause);
                    return FaultEvent::Entered;
                }
                self.periods += 1;
                if self.periods >= ramp() {
                    self.phase = FaultPhase::Normal;
                    self.periods = 0;
                }
            }
            FaultPhase::Hold | FaultPhase::Ramp | FaultPhase::Safe => {
                if !valid {
                    self.cause |= cause;
                }
                let latched = self.cause & status::LATCHED != 0;
                if !latched && self.valid_streak >= policy.recovery_periods.max(1) as u64 {
                    self.phase = FaultPhase::Recovering;
                    self.periods = 0;
                    return FaultEvent::Recovered;
                }
                self.periods += 1;
                if self.phase == FaultPhase::Hold && self.periods >= policy.hold_periods as u64 {
                    self.phase = FaultPhase::Ramp;
                    self.periods = 1;
                }
                if self.phase == FaultPhase::Ramp && self.periods >= ramp() {
                    self.phase = FaultPhase::Safe;
                    self.periods = 0;
                }
            }
        }
        FaultEvent::None
    }

    /// Forces a fault from the control law itself (e.g. a numerical failure found after `update`).
    /// Returns true for a new episode (log it); false when the failure recurred while blending
    /// back from one: the episode goes on, ramping from the present torque, latched.
    pub fn trip(&mut self, cause: u32, policy: &FaultPolicy) -> bool {
        self.valid_streak = 0;
        if self.phase == FaultPhase::Recovering {
            self.cause |= cause | status::LATCHED;
            self.phase = FaultPhase::Ramp;
            self.periods = 1;
            return false;
        }
        self.enter(policy, cause);
        true
    }

    fn enter(&mut self, policy: &FaultPolicy, cause: u32) {
        self.cause = cause;
        if policy.hold_periods == 0 {
            self.phase = FaultPhase::Ramp;
            self.periods = 1;
        } else {
            self.phase = FaultPhase::Hold;
            self.periods = 0;
        }
    }

    /// Fraction s ∈ [0, 1] of the ramp (Ramp: towards the safe torque; Recovering: towards the
    /// control torque).
    pub fn blend(&self, policy: &FaultPolicy, dt: f64) -> f64 {
        match self.phase {
            FaultPhase::Ramp | FaultPhase::Recovering => {
                (self.periods as f64 / ramp_periods(policy.ramp_time, dt) as f64).clamp(0.0, 1.0)
            }
            FaultPhase::Safe => 1.0,
            _ => 0.0,
        }
    }
}

/// The first part of a finite desired object motion beyond the arms' envelopes, as (name, value,
/// bound): the position farther from an arm's base than its envelope, a speed or acceleration
/// above the smallest arm's bound (the object moves with every arm). `arms`: base position and
/// envelope (reach including the grasp stick) of each arm.
pub fn desired_beyond<'a>(
    d: &Motion,
    arms: impl Iterator<Item = (&'a Vec3, &'a Envelope)>,
) -> Option<(&'static str, f64, f64)> {
    let mut lowest: Option<Envelope> = None;
    for (base, e) in arms {
        let r = norm((d.pos - base).as_slice());
        if !(r <= e.position) {
            return Some(("|position - arm base|", r, e.position));
        }
        let l = lowest.get_or_insert(*e);
        l.speed = l.speed.min(e.speed);
        l.angular_speed = l.angular_speed.min(e.angular_speed);
        l.acceleration = l.acceleration.min(e.acceleration);
        l.angular_acceleration = l.angular_acceleration.min(e.angular_acceleration);
    }
    let e = lowest?;
    [
        ("|velocity|", &d.lin_vel, e.speed),
        ("|omega|", &d.ang_vel, e.angular_speed),
        ("|acceleration|", &d.lin_acc, e.acceleration),
        ("|angular_acceleration|", &d.ang_acc, e.angular_acceleration),
    ]
    .into_iter()
    .map(|(name, v, bound)| (name, norm(v.as_slice()), bound))
    .find(|&(_, x, bound)| !(x <= bound))
}

/// Number of periods of a ramp of `time` seconds (at least 1).
pub fn ramp_periods(time: f64, dt: f64) -> u64 {
    if time > 0.0 && dt > 0.0 {
        ((time / dt).round() as u64).max(1)
    } else {
        1
    }
}

/// Torque limits of one arm: |τᵢ| ≤ limitᵢ and |τᵢ − τᵢ,prev| ≤ rate · dt.
#[derive(Clone, Debug, PartialEq)]
pub struct TorqueLimits {
    /// per-joint torque limit, N.m (n), > 0 (URDF effort limits by default)
    pub limits: DVector<f64>,
    /// torque-rate limit, N.m/s (> 0; infinite = off)
    pub rate: f64,
}

/// Result of limiting one arm's torque.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LimitReport {
    /// first joint whose command exceeded its torque limit
    pub saturated_joint: Option<usize>,
    /// a joint's change was clipped by the rate limit
    pub rate_limited: bool,
}

impl TorqueLimits {
    /// Clamps `cmd` to ±limits, then limits its change from the previous output to rate·dt, into
    /// `out`, which holds that previous output on entry when `has_previous` (each element is read
    /// before it is overwritten; without one the rate limit is skipped). Non-finite entries become
    /// the previous value (or 0).
    pub fn apply_into(
        &self,
        cmd: &[f64],
        out: &mut [f64],
        has_previous: bool,
        dt: f64,
    ) -> LimitReport {
        let n = cmd.len();
        let (limits, out) = (&self.limits.as_slice()[..n], &mut out[..n]);
        let mut saturated = None;
        let mut rate_limited = false;
        if has_previous {
            let max_step = self.rate * dt;
            for (i, ((&c, &lim), o)) in cmd.iter().zip(limits).zip(out.iter_mut()).enumerate() {
                let p = *o;
                let t = if c.is_finite() { c } else { p };
                let t = clip(t, lim, &mut saturated, i);
                let d = t - p;
                // the step is rebuilt only when it is clipped (p + d need not equal t)
                *o = if d > max_step {
                    rate_limited = true;
                    p + max_step
                } else if d < -max_step {
                    rate_limited = true;
                    p - max_step
                } else {
                    t
                };
            }
        } else {
            for (i, ((&c, &lim), o)) in cmd.iter().zip(limits).zip(out.iter_mut()).enumerate() {
                let t = if c.is_finite() { c } else { 0.0 };
                *o = clip(t, lim, &mut saturated, i);
            }
        }
        LimitReport {
            saturated_joint: saturated,
            rate_limited,
        }
    }
}

/// t clamped to [−lim, lim]; the first clipped index goes to `first`.
#[inline(always)]
fn clip(t: f64, lim: f64, first: &mut Option<usize>, i: usize) -> f64 {
    if t > lim {
        *first = first.or(Some(i));
        lim
    } else if t < -lim {
        *first = first.or(Some(i));
        -lim
    } else {
        t
    }
}

/// A fixed-capacity text buffer for log messages; writing never allocates (excess is cut).
#[derive(Clone)]
pub struct MessageBuffer {
    buf: Box<[u8]>,
    len: usize,
}

impl fmt::Debug for MessageBuffer {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl MessageBuffer {
    pub fn with_capacity(capacity: usize) -> Self {
        Self {
            buf: vec![0u8; capacity].into_boxed_slice(),
            len: 0,
        }
    }

    pub fn clear(&mut self) {
        self.len = 0;
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn as_str(&self) -> &str {
        // only whole UTF-8 characters are ever copied in (see write_str)
        core::str::from_utf8(&self.buf[..self.len]).unwrap_or("")
    }

    /// Starts a new line if the buffer is not empty.
    pub fn new_line(&mut self) {
        if self.len > 0 {
            let _ = fmt::Write::write_str(self, "\n");
        }
    }
}

impl fmt::Write for MessageBuffer {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let room = self.buf.len() - self.len;
        let mut take = s.len().min(room);
        while take > 0 && !s.is_char_boundary(take) {
            take -= 1;
        }
        self.buf[self.len..self.len + take].copy_from_slice(&s.as_bytes()[..take]);
        self.len += take;
        Ok(())
    }
}
