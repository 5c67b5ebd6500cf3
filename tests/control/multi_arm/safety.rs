//! Torque and torque-rate limits (`safety::TorqueLimits`).

use nalgebra::DVector;
use tandem::control::multi_arm::safety::TorqueLimits;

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
