//! Item 2: invalid parameters for every FMU, rejected when they are set (declared bounds, the
//! layer), at fmi2ExitInitializationMode (the model's validation), or when a tunable is set
//! during stepping (the model's `tunables_changed`), with a message that names the parameter,
//! its value and the bound; the values accepted before stay in force, which is checked by
//! GetReal, by comparing the instance's whole saved state with that of an instance that never saw
//! the call, and by continuing from the saved state.

use tandem::fmi2::state_machine::State;

use crate::common::*;
use crate::support::*;

/// Sets `sets` in Instantiated (they pass the layer's bounds), then initializes: fmi2Error at
/// fmi2ExitInitializationMode with every `expect` in the message; Reset then brings back the
/// start values and a normal initialization works.
pub fn rejected_at_init(
    config: &str,
    reals: &[(&str, f64)],
    ints: &[(&str, i32)],
    expect: &[&str],
) {
    let res = packaged(config);
    let f = Fmu::new(api(), &res);
    for (n, x) in reals {
        assert_eq!(
            f.set_reals(&[res.vr(n)], &[*x]),
            OK,
            "{config} {n} = {x}: {:?}",
            f.errors()
        );
    }
    for (n, x) in ints {
        assert_eq!(
            f.set_ints(&[res.vr(n)], &[*x]),
            OK,
            "{config} {n} = {x}: {:?}",
            f.errors()
        );
    }
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter(), OK);
    assert_eq!(f.exit(), ERROR, "{config}: {reals:?} {ints:?} accepted");
    let text = f.last_text();
    eprintln!("{config} {reals:?} {ints:?}: {text}");
    assert!(text.starts_with("fmi2ExitInitializationMode: "), "{text}");
    for e in expect {
        assert!(text.contains(e), "{config}: '{e}' missing in: {text}");
    }
    assert_eq!(
        f.step(0.0, 1e-3),
        ERROR,
        "no stepping after a failed initialization"
    );
    assert_eq!(f.reset(), OK);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter(), OK);
    for (n, _) in reals {
        assert_eq!(
            f.reals(&[res.vr(n)]),
            vec![start_real(&res, n)],
            "{n}: start value after Reset"
        )
    }
    assert_eq!(f.exit(), OK, "{:?}", f.errors());
    drive(&f, &res, 0, 5);
}

/// Sets one value that violates the variable's declared bound: fmi2Error at once, naming the
/// parameter, the value and the bound, and the store keeps the value accepted before.
pub fn rejected_when_set(config: &str, name: &str, value: f64, initialized: bool, expect: &[&str]) {
    let res = packaged(config);
    let vr = res.vr(name);
    let g = Fmu::new(api(), &res);
    let old = if initialized {
        g.init(0.0);
        drive(&g, &res, 0, 3);
        g.reals(&[vr])
    } else {
        vec![start_real(&res, name)]
    };
    assert_eq!(
        g.set_reals(&[vr], &[value]),
        ERROR,
        "{config}: {name} = {value} accepted"
    );
    let text = g.last_text();
    eprintln!("{config} {name} = {value}: {text}");
    for e in expect {
        assert!(text.contains(e), "{config}: '{e}' missing in: {text}");
    }
    let kept = g.reals(&[vr]);
    assert!(
        bits_eq(&kept, &old),
        "{config} {name}: {kept:?} after the rejected set, {old:?} before"
    );
}

/// A tunable set during stepping that the model rejects: fmi2Error naming parameter, value and
/// bound; GetReal gives the old values; the instance's saved state equals that of an instance
/// that never saw the call; the state saved after the rejection (machine state Error, made
/// StepComplete) continues in a fresh instance exactly like the untouched one.
pub fn tunable_rejected(config: &str, sets: &[(&str, f64)], expect: &[&str]) {
    let res = packaged(config);
    let (a, b) = (Fmu::new(api(), &res), Fmu::new(api(), &res));
    a.init(0.0);
    b.init(0.0);
    drive(&a, &res, 0, 30);
    drive(&b, &res, 0, 30);
    let vrs: Vec<u32> = sets.iter().map(|(n, _)| res.vr(n)).collect();
    let xs: Vec<f64> = sets.iter().map(|(_, x)| *x).collect();
    let old = a.reals(&vrs);
    assert_eq!(a.set_reals(&vrs, &xs), ERROR, "{config}: {sets:?} accepted");
    let text = a.last_text();
    eprintln!("{config} {sets:?}: {text}");
    for e in expect {
        assert!(text.contains(e), "{config}: '{e}' missing in: {text}");
    }
    assert!(
        bits_eq(&a.reals(&vrs), &old),
        "{config}: GetReal after the rejected set differs"
    );
    assert_eq!(
        payload_without_machine_state(&res, &a),
        payload_without_machine_state(&res, &b),
        "{config}: instance state differs from one that never saw {sets:?}"
    );
    let saved = with_machine_state(&res, &serialized(&a), State::StepComplete);
    let c = Fmu::new(api(), &res);
    let (st, s) = c.deserialize(&saved);
    assert_eq!(st, OK, "{:?}", c.errors());
    assert_eq!(c.set_state(s), OK, "{:?}", c.errors());
    let (yb, yc) = (drive(&b, &res, 30, 30), drive(&c, &res, 30, 30));
    assert!(
        bits_eq(&yb, &yc),
        "{config}: continuing from the state saved after the rejection differs"
    );
}

#[test]
fn gravity_pd_invalid_parameters() {
    let c = "GravityPD.toml";
    // declared bounds: checked by the layer when the value is set
    rejected_when_set(
        c,
        "Kp[1]",
        -1.0,
        true,
        &["parameter 'Kp[1]' = -1 is below its minimum 0"],
    );
    rejected_when_set(
        c,
        "Kd[7]",
        -0.5,
        true,
        &["parameter 'Kd[7]' = -0.5 is below its minimum 0"],
    );
    rejected_when_set(
        c,
        "Kp[3]",
        f64::NAN,
        true,
        &["parameter 'Kp[3]' = NaN rejected"],
    );
    rejected_when_set(
        c,
        "Ts",
        0.0,
        false,
        &["parameter 'Ts' = 0 is below its minimum 0.000001"],
    );
    rejected_when_set(
        c,
        "Ts",
        -1e-3,
        false,
        &["parameter 'Ts' = -0.001 is below its minimum"],
    );
    rejected_when_set(
        c,
        "tau_max[2]",
        -1.0,
        false,
        &["parameter 'tau_max[2]' = -1 is below its minimum 0"],
    );
    // infinite or absurd gains, limits and gravity are beyond the declared (physical) ranges
    rejected_when_set(
        c,
        "Kp[2]",
        f64::INFINITY,
        true,
        &["parameter 'Kp[2]' = inf is above its maximum 100000000"],
    );
    rejected_when_set(
        c,
        "Kd[4]",
        1e308,
        true,
        &["parameter 'Kd[4]' = 1e308 is above its maximum 1000000"],
    );
    rejected_when_set(
        c,
        "tau_max[1]",
        f64::INFINITY,
        false,
        &["parameter 'tau_max[1]' = inf is above its maximum"],
    );
    rejected_when_set(
        c,
        "gravity[3]",
        -1e308,
        false,
        &["parameter 'gravity[3]' = -1e308 is below its minimum -100"],
    );
    rejected_when_set(
        c,
        "gravity[1]",
        101.0,
        false,
        &["parameter 'gravity[1]' = 101 is above its maximum 100"],
    );
}

#[test]
fn multi_point_invalid_parameters() {
    for c in [
        "MultiPointImpedance.toml",
        "MultiPointImpedance_iiwa14.toml",
    ] {
        // stiffness and damping: not symmetric, not positive (semi-)definite; inertia not PD
        tunable_rejected(
            c,
            &[("ee.stiffness[1,2]", 3.0)],
            &["parameter 'ee.stiffness'", "symmetric"],
        );
        tunable_rejected(
            c,
            &[("ee.damping[2,2]", -1.0)],
            &["parameter 'ee.damping'", "-1", "positive semi-definite"],
        );
        tunable_rejected(
            c,
            &[("ee.inertia[1,1]", 0.0)],
            &["parameter 'ee.inertia'", "positive definite"],
        );
        tunable_rejected(
            c,
            &[("ee.inertia[2,2]", -0.1)],
            &["parameter 'ee.inertia'", "-0.1", "positive definite"],
        );
        // a symmetric pair set together that is indefinite: k12 = k21 > sqrt(k11 k22)
        let k11 = start_real(&packaged(c), "ee.stiffness[1,1]");
        let k22 = start_real(&packaged(c), "ee.stiffness[2,2]");
        let big = 2.0 * (k11 * k22).sqrt();
        tunable_rejected(
            c,
            &[("ee.stiffness[1,2]", big), ("ee.stiffness[2,1]", big)],
            &["parameter 'ee.stiffness'", "positive semi-definite"],
        );
        rejected_at_init(
            c,
            &[("ee.damping[1,2]", 1.0)],
            &[],
            &["parameter 'ee.damping'", "symmetric"],
        );
        rejected_when_set(
            c,
            "control_period",
            5e-324,
            false,
            &["parameter 'control_period' = 5e-324 is below its minimum 0.000001"],
        );
        rejected_when_set(
            c,
            "control_period",
            -1e-3,
            false,
            &["parameter 'control_period' = -0.001 is below its minimum 0.000001"],
        );
        rejected_at_init(
            c,
            &[("tau_max[1]", 0.0)],
            &[],
            &["parameter 'tau_max[1]' = 0", "> 0"],
        );
    }
    let c = "MultiPointImpedance.toml";
    rejected_when_set(
        c,
        "ee.centre[1]",
        1e308,
        false,
        &["parameter 'ee.centre[1]' = 1e308 is above its maximum 1000"],
    );
    tunable_rejected(
        c,
        &[("vp.joint3.stiffness[2,2]", -5.0)],
        &["parameter 'vp.joint3.stiffness'", "-5", "semi-definite"],
    );
    rejected_when_set(
        c,
        "vp.joint3.inertia[2,2]",
        f64::INFINITY,
        true,
        &["parameter 'vp.joint3.inertia[2,2]' = inf is above its maximum"],
    );
}

#[test]
fn plant_invalid_parameters() {
    let c = "MultiArmPlant.toml";
    rejected_when_set(
        c,
        "object.mass",
        0.0,
        false,
        &["parameter 'object.mass' = 0 is below its minimum 0.001"],
    );
    rejected_when_set(
        c,
        "object.mass",
        -2.0,
        false,
        &["parameter 'object.mass' = -2 is below its minimum 0.001"],
    );
    rejected_when_set(
        c,
        "grasp.stiffness",
        -1.0,
        false,
        &["parameter 'grasp.stiffness' = -1 is below its minimum 1"],
    );
    rejected_when_set(
        c,
        "max_substep",
        0.0,
        false,
        &["parameter 'max_substep' = 0 is below its minimum"],
    );
    rejected_when_set(
        c,
        "max_substep",
        0.5,
        false,
        &["parameter 'max_substep' = 0.5 is above its maximum 0.01"],
    );
    rejected_when_set(
        c,
        "gravity[2]",
        f64::INFINITY,
        false,
        &["parameter 'gravity[2]' = inf is above its maximum 100"],
    );
    rejected_when_set(
        c,
        "grasp.stiffness",
        f64::INFINITY,
        false,
        &["parameter 'grasp.stiffness' = inf is above its maximum"],
    );
    rejected_when_set(
        c,
        "arm1.q0[1]",
        10.0,
        false,
        &["parameter 'arm1.q0[1]' = 10 is above its maximum"],
    );
}

/// The cooperative controller. Its grasp matrix W = [W_1 W_2], W_k = [[I, 0], [S(r_k), I]], has
/// rank 6 for any sticks r_k (each block is invertible), so no stick makes it rank-deficient:
/// the sticks are only required to be within their declared range (checked below).
#[test]
fn multi_arm_invalid_parameters() {
    let c = "MultiArmImpedance.toml";
    // alpha <= 1 (eq. 22: the impedance mass alpha m_e must exceed the object's)
    tunable_rejected(
        c,
        &[("object_impedance.alpha_p", 1.0)],
        &["object_impedance.alpha_p", "1", "> 1"],
    );
    tunable_rejected(
        c,
        &[("object_impedance.alpha_eps", 0.5)],
        &["object_impedance.alpha_eps", "0.5", "> 1"],
    );
    // stiffness: a principal stiffness <= 0 (not positive definite), axes not orthonormal
    tunable_rejected(
        c,
        &[("object_impedance.stiffness_p.principal[2]", -5.0)],
        &["object_impedance.stiffness_p", "-5"],
    );
    tunable_rejected(
        c,
        &[("internal_impedance.stiffness_eps.axes[2,1]", 0.4)],
        &["internal_impedance.stiffness_eps", "orthonormal"],
    );
    // damping: not symmetric, not positive definite
    tunable_rejected(
        c,
        &[("object_impedance.damping_eps[1,3]", 7.0)],
        &["object_impedance.damping_eps", "symmetric"],
    );
    tunable_rejected(
        c,
        &[("internal_impedance.damping_p[3,3]", -1.0)],
        &["internal_impedance.damping_p", "positive definite"],
    );
    // mass and inertia: zero or negative
    tunable_rejected(c, &[("object.mass", -2.0)], &["object.mass", "-2", "> 0"]);
    tunable_rejected(
        c,
        &[("object.inertia[2,2]", 0.0)],
        &["object.inertia", "positive definite"],
    );
    tunable_rejected(
        c,
        &[("internal_impedance.mass_p[1,1]", -10.0)],
        &["internal_impedance.mass_p", "positive definite"],
    );
    // control period: zero or negative (declared minimum 1e-6 s)
    rejected_when_set(
        c,
        "control_period",
        0.0,
        false,
        &["parameter 'control_period' = 0 is below its minimum 0.000001"],
    );
    rejected_when_set(
        c,
        "control_period",
        -1e-3,
        false,
        &["parameter 'control_period' = -0.001 is below its minimum"],
    );
    // sticks: non-finite (fixed parameters: checked at fmi2ExitInitializationMode)
    rejected_when_set(
        c,
        "arm1.stick[2]",
        f64::NAN,
        false,
        &["parameter 'arm1.stick[2]' = NaN rejected"],
    );
    rejected_when_set(
        c,
        "arm2.stick[3]",
        f64::INFINITY,
        false,
        &["parameter 'arm2.stick[3]' = inf is above its maximum 1000"],
    );
    // finite but absurd: sensor bias and gravity (before: accepted, then fmi2Error at DoStep)
    rejected_when_set(
        c,
        "arm1.sensor.bias_force[1]",
        1e308,
        true,
        &["parameter 'arm1.sensor.bias_force[1]' = 1e308 is above its maximum 1000000"],
    );
    rejected_when_set(
        c,
        "arm2.sensor.bias_torque[3]",
        -1e308,
        true,
        &["parameter 'arm2.sensor.bias_torque[3]' = -1e308 is below its minimum -1000000"],
    );
    rejected_when_set(
        c,
        "gravity[3]",
        -1e308,
        false,
        &["parameter 'gravity[3]' = -1e308 is below its minimum -100"],
    );
}
