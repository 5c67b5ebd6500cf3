//! Torque and torque-rate limits (`safety::TorqueLimits`); the fault state machine.

use nalgebra::DVector;
use tandem::control::multi_arm::safety::{
    FaultEvent, FaultPhase, FaultPolicy, FaultState, TorqueLimits, status,
};

fn limits() -> TorqueLimits {
    TorqueLimits {
        limits: DVector::from_column_slice(&[10.0, 20.0, 5.0, 1.0]),
        rate: 1000.0,
    }
}

/// Without a previous output: clamped to ±limits, the first clipped joint reported, a
/// non-finite command becomes 0, values inside pass bit for bit.
#[test]
fn clamps_without_previous() {
    let mut out = [f64::NAN; 4];
    let cmd = [3.3, -25.0, f64::NAN, 7.0];
    let r = limits().apply_into(&cmd, &mut out, false, 1e-3);
    assert_eq!(out, [3.3, -20.0, 0.0, 1.0]);
    assert_eq!(r.saturated_joint, Some(1));
    assert!(!r.rate_limited);
}

/// With the previous output in `out`: each change is bounded by rate·dt (the bound itself is
/// p ± rate·dt), a non-finite command keeps the previous value, unclipped values are unchanged.
#[test]
fn rate_limits_from_the_previous_output() {
    let lim = limits();
    let dt = 1e-3;
    let prev = [1.0, -2.0, 4.0, 0.25];
    let mut out = prev;
    let cmd = [3.0, -2.0 - 0.3, f64::INFINITY, -1.0];
    let r = lim.apply_into(&cmd, &mut out, true, dt);
    let step = lim.rate * dt;
    assert_eq!(out, [1.0 + step, -2.0 - 0.3, 4.0, 0.25 - step]);
    assert_eq!(step, 1.0);
    assert_eq!(r.saturated_joint, None);
    assert!(r.rate_limited);
    // a command past the torque limit is clamped first, then rate-limited from the previous value
    let mut out = [9.5, 0.0, 0.0, 0.0];
    let r = lim.apply_into(&[50.0, 0.1, -0.2, 0.3], &mut out, true, dt);
    assert_eq!(out, [10.0, 0.1, -0.2, 0.3]);
    assert_eq!(r.saturated_joint, Some(0));
    assert!(!r.rate_limited);
    // the rate limit off (infinite rate) passes any change inside the limits
    let off = TorqueLimits {
        rate: f64::INFINITY,
        ..limits()
    };
    let mut out = [-10.0, 20.0, 5.0, -1.0];
    let r = off.apply_into(&[10.0, -20.0, -5.0, 1.0], &mut out, true, dt);
    assert_eq!(out, [10.0, -20.0, -5.0, 1.0]);
    assert!(!r.rate_limited && r.saturated_joint.is_none());
}

/// A numerical failure the input checks pass (cause 0 every period) that recurs on the retry:
/// one episode, one `trip` that asks to be logged, then the recurrence continues it silently and
/// latches it; the machine reaches Safe and stays there for 3000 periods (before: hold 5,
/// resume after 10 valid periods, fail again, 300 times in 3000 periods).
#[test]
fn recurring_numerical_failure_latches_the_safe_phase() {
    let (policy, dt) = (FaultPolicy::default(), 1e-3);
    let mut f = FaultState::default();
    assert_eq!(f.update(0, &policy, dt), FaultEvent::None);
    assert!(
        f.trip(status::NUMERICAL, &policy),
        "the first failure starts an episode"
    );
    let (mut new_episodes, mut recoveries) = (1, 0);
    let mut phases = Vec::new();
    for _ in 0..3000 {
        match f.update(0, &policy, dt) {
            FaultEvent::Recovered => recoveries += 1,
            FaultEvent::Entered => new_episodes += 1,
            FaultEvent::None => {}
        }
        // the control law runs (and fails again) in the phases that run it
        if matches!(f.phase, FaultPhase::Normal | FaultPhase::Recovering)
            && f.trip(status::NUMERICAL, &policy)
        {
            new_episodes += 1;
        }
        phases.push(f.phase);
    }
    assert_eq!(new_episodes, 1, "one episode");
    assert_eq!(recoveries, 1, "one retry");
    assert!(f.cause & status::LATCHED != 0 && f.cause & status::NUMERICAL != 0);
    let first_safe = phases
        .iter()
        .position(|&p| p == FaultPhase::Safe)
        .expect("reaches Safe");
    assert!(
        phases[first_safe..].iter().all(|&p| p == FaultPhase::Safe),
        "stays in Safe"
    );
    assert!(
        first_safe <= 5 + 10 + 500,
        "Safe after the retry's ramp: {first_safe}"
    );
    // a reset (a fresh state) ends the latch
    let mut g = FaultState::default();
    assert!(g.trip(status::NUMERICAL, &policy));
    for _ in 0..10 {
        g.update(0, &policy, dt);
    }
    assert_eq!(
        g.phase,
        FaultPhase::Recovering,
        "without a recurrence the retry succeeds"
    );
}
