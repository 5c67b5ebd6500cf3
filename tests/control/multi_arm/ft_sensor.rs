//! Wrist sensing: bias, sign, the exact first-order filter, frozen detection, and the move of
//! the wrench to the end-effector point in the base frame.

use super::helpers::Rng;
use tandem::control::multi_arm::ft_sensor::{
    FtSensor, FtSensorParams, filter_gain, state_fingerprint, wrench_at_end_effector,
};
use tandem::dynamics::spatial::{Pose, Vec3, Vec6, shift_wrench};

/// The discrete filter's step response equals the continuous 1 − e^{−2π f_c t} at every sample.
#[test]
fn low_pass_filter_is_exact_at_the_samples() {
    let (fc, dt) = (20.0, 1e-3);
    let bias = Vec6::new(1.0, -2.0, 0.5, 0.1, 0.0, -0.2);
    let mut s = FtSensor::new(
        FtSensorParams {
            bias,
            cutoff_hz: fc,
            negate: false,
        },
        dt,
    );
    // start at rest at zero (first sample initialises the filter)
    s.filter(&bias);
    let u = Vec6::new(10.0, 0.0, -5.0, 1.0, 2.0, 0.0);
    let mut worst = 0.0f64;
    for n in 1..=200 {
        let y = s.filter(&(u + bias));
        let expect = u * (1.0 - (-2.0 * std::f64::consts::PI * fc * n as f64 * dt).exp());
        worst = worst.max((y - expect).amax());
    }
    assert!(worst < 1e-12, "{worst}");
    // off for cutoff ≤ 0 or infinite
    assert_eq!(filter_gain(0.0, dt), 1.0);
    assert_eq!(filter_gain(-1.0, dt), 1.0);
    assert_eq!(filter_gain(f64::INFINITY, dt), 1.0);
    let mut pass = FtSensor::new(
        FtSensorParams {
            bias,
            cutoff_hz: 0.0,
            negate: true,
        },
        dt,
    );
    pass.filter(&Vec6::zeros());
    assert_eq!(
        pass.filter(&(u + bias)),
        -u,
        "negate flips the sign after the bias"
    );
}

#[test]
fn frozen_readings_are_counted_bitwise_while_the_arm_moves() {
    let mut s = FtSensor::new(FtSensorParams::default(), 1e-3);
    let w = Vec6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
    let state = |i: usize| state_fingerprint(&[0.1 + 1e-9 * i as f64, 0.2], &[0.0, 0.0]);
    for i in 0..51 {
        s.observe_raw(&w, state(i));
    }
    // the first reading has nothing to compare with: 50 identical repeats after it
    assert!(s.is_frozen(50) && !s.is_frozen(51) && !s.is_frozen(0));
    let mut w2 = w;
    w2[3] = f64::from_bits(w[3].to_bits() + 1); // one ulp
    s.observe_raw(&w2, state(51));
    assert_eq!(s.identical_count, 0);
}

/// A master that holds every input (joint state and reading bit-identical) neither freezes the
/// sensor nor clears a freeze it has seen; a reading that repeats while q moves does.
#[test]
fn frozen_counter_holds_while_the_joint_state_is_held() {
    let mut s = FtSensor::new(FtSensorParams::default(), 1e-3);
    let w = Vec6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
    let held = state_fingerprint(&[0.3, -0.4], &[0.0, 0.0]);
    for _ in 0..1000 {
        s.observe_raw(&w, held);
    }
    assert_eq!(s.identical_count, 0, "held inputs are not a frozen sensor");
    for i in 0..10 {
        s.observe_raw(
            &w,
            state_fingerprint(&[0.3 + 1e-6 * (i + 1) as f64, -0.4], &[0.0, 0.0]),
        );
    }
    assert_eq!(s.identical_count, 10);
    let last = state_fingerprint(&[0.3 + 1e-5, -0.4], &[0.0, 0.0]);
    for _ in 0..100 {
        s.observe_raw(&w, last);
    }
    assert_eq!(
        s.identical_count, 10,
        "a held state neither counts nor resets"
    );
    // one ulp of one velocity is a change of state
    assert_ne!(
        state_fingerprint(&[0.1], &[0.0]),
        state_fingerprint(&[0.1], &[f64::from_bits(1)])
    );
    assert_ne!(
        state_fingerprint(&[0.1, 0.2], &[]),
        state_fingerprint(&[0.2, 0.1], &[]),
        "order matters"
    );
}

/// f = R_s ˢf, μ = R_s ˢμ + (p_s − p_ee) × f: the same as moving the base-frame wrench with
/// `shift_wrench`, and it preserves the power on any rigid twist.
#[test]
fn wrench_moved_to_the_end_effector_point() {
    let mut rng = Rng(3);
    for _ in 0..100 {
        let sensor = Pose {
            rot: rng.rotation(),
            pos: rng.vec3(1.0),
        };
        let ee = rng.vec3(1.0);
        let ws = Vec6::from_iterator(rng.vec3(50.0).iter().chain(rng.vec3(5.0).iter()).copied());
        let h = wrench_at_end_effector(&sensor, &ee, &ws);
        let f = sensor.rot * Vec3::new(ws[0], ws[1], ws[2]);
        let m = sensor.rot * Vec3::new(ws[3], ws[4], ws[5]);
        let base = Vec6::new(f.x, f.y, f.z, m.x, m.y, m.z);
        assert!((h - shift_wrench(&base, &(ee - sensor.pos))).amax() < 1e-12);
        // power on a rigid twist (v at the sensor origin vs at the end-effector point)
        let w = rng.vec3(1.0);
        let v_s = rng.vec3(1.0);
        let v_e = v_s + w.cross(&(ee - sensor.pos));
        let p_s = f.dot(&v_s) + m.dot(&w);
        let p_e = h[0] * v_e.x + h[1] * v_e.y + h[2] * v_e.z + h[3] * w.x + h[4] * w.y + h[5] * w.z;
        assert!((p_s - p_e).abs() < 1e-10);
    }
}
