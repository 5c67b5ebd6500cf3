//! Item 1: non-finite or absurd inputs for every FMU, through the C ABI.
//!
//! Controllers (the step completes with a safe torque, so fmi2Warning is the status the standard
//! fits; fmi2Discard would tell the importer the step did not happen): the step at which the fault
//! appears returns fmi2Warning, later steps of the same fault fmi2OK; the torque is never
//! non-finite; the status output flags the fault at every step; the log says it once (the lines
//! are counted); the last valid torque is held for the documented number of periods, then the
//! torque goes to the documented safe torque; valid inputs again clear the flag as documented.
//! Plant: a non-finite torque gives fmi2Discard and leaves the state unchanged.

use tandem::dynamics::{Data, compute_all_terms, gravity, parse_urdf};
use tandem::fmi2::ffi::FMI2_LAST_SUCCESSFUL_TIME;
use tandem::fmi2::variables::{Causality, VarType};

use crate::common::*;
use crate::support::*;

/// How one controller FMU reports and handles a fault.
struct Spec {
    config: &'static str,
    /// vector base names of the joint inputs, one per arm (the cases corrupt the first arm's)
    q: &'static [&'static str],
    dq: &'static [&'static str],
    /// a wrench input (first element used), if the FMU has one
    wrench: Option<&'static str>,
    /// a desired-trajectory input and the Integer or Boolean parameters that make the FMU read it
    trajectory: Option<(&'static str, &'static [(&'static str, i32)])>,
    /// torque outputs (vector base names)
    tau: &'static [&'static str],
    /// is the fault flagged by the status output?
    flagged: fn(&Fmu, &Resources) -> bool,
    /// substring of the fault's log line, and of the recovery's
    fault_log: &'static str,
    recover_log: &'static str,
    /// periods the last torque is held (None: held until the inputs are valid again)
    hold_periods: Option<usize>,
    /// the safe torque the policy ends at, from the inputs (q_valid: last valid q; q, dq: now;
    /// all arms' joints one after the other)
    safe: Option<fn(&Resources, &[f64], &[f64], &[f64]) -> Vec<f64>>,
    /// periods the policy needs to reach the safe torque
    settle_periods: usize,
    /// valid periods before the flag clears
    recovery_periods: usize,
}

fn gravity_pd_flag(f: &Fmu, res: &Resources) -> bool {
    f.get_bools(&[res.vr("input_fault")]).1[0] == 1
}

fn multi_point_flag(f: &Fmu, res: &Resources) -> bool {
    f.get_ints(&[res.vr("fault")]).1[0] != 0
}

/// g(q) − D q̇ of the multi-point fault policy (q: this step's if finite, else the last valid one;
/// q̇_i: this step's if finite, else 0), clamped to ±tau_max, from the URDF and the parameters.
fn multi_point_safe(res: &Resources, q_valid: &[f64], q: &[f64], dq: &[f64]) -> Vec<f64> {
    let urdf = std::fs::read_dir(res.dir.join("models"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|x| x == "urdf"))
        .unwrap();
    let model = parse_urdf(&std::fs::read_to_string(urdf).unwrap()).unwrap();
    let mut data = Data::new(&model);
    let q_safe = if q.iter().all(|x| x.is_finite()) {
        q
    } else {
        q_valid
    };
    gravity(&model, &mut data, q_safe);
    let d = start_real(res, "fault.joint_damping");
    (0..model.nv)
        .map(|i| {
            let lim = start_real(res, &format!("tau_max[{}]", i + 1));
            let damping = if dq[i].is_finite() { d * dq[i] } else { 0.0 };
            (data.gravity_torque[i] - damping).clamp(-lim, lim)
        })
        .collect()
}

fn multi_arm_flag(f: &Fmu, res: &Resources) -> bool {
    f.get_ints(&[res.vr("status")]).1[0] & 1 != 0
}

/// τ_safe = g(q) − d ⊙ q̇ per arm of the multi-arm fault policy (src/control/multi_arm/safety.rs):
/// q this step's when the arm's whole state is valid (finite, within the limits ± margin,
/// |q̇| ≤ factor × velocity limit), else the last valid one; d_i = min(d_safe, ½ M_ii(q) / h);
/// q̇_i this step's when finite and plausible, else 0; clamped to the torque limits. Both arms
/// have their bases turned about the world z axis only, so gravity is the same in their frames.
fn multi_arm_safe(res: &Resources, q_valid: &[f64], q: &[f64], dq: &[f64]) -> Vec<f64> {
    let model =
        parse_urdf(&std::fs::read_to_string(res.dir.join("models/iiwa14.urdf")).unwrap()).unwrap();
    let mut data = Data::new(&model);
    let n = model.nv;
    let (d_safe, margin, vfactor, h) = (
        start_real(res, "fault.safe_damping"),
        start_real(res, "fault.position_margin"),
        start_real(res, "fault.velocity_factor"),
        start_real(res, "control_period"),
    );
    let mut out = Vec::new();
    for arm in 0..2 {
        let r = arm * n..(arm + 1) * n;
        let (qn, dqn) = (&q[r.clone()], &dq[r.clone()]);
        let plausible = |i: usize| {
            dqn[i].is_finite() && dqn[i].abs() <= vfactor * model.joints[i].limits.velocity
        };
        let valid = (0..n).all(|i| {
            let l = &model.joints[i].limits;
            qn[i].is_finite()
                && qn[i] >= l.lower - margin
                && qn[i] <= l.upper + margin
                && plausible(i)
        });
        let q_at = if valid { qn } else { &q_valid[r] };
        compute_all_terms(&model, &mut data, q_at, &vec![0.0; n]);
        for i in 0..n {
            let d = d_safe.min(0.5 * data.mass_matrix[(i, i)] / h);
            let v = if plausible(i) { dqn[i] } else { 0.0 };
            let lim = start_real(res, &format!("arm{}.torque_limits[{}]", arm + 1, i + 1));
            out.push((data.gravity_torque[i] - d * v).clamp(-lim, lim));
        }
    }
    out
}

fn specs() -> Vec<Spec> {
    let mp = |config| Spec {
        config,
        q: &["q"],
        dq: &["dq"],
        wrench: Some("ee.force"),
        trajectory: Some(("ee.x_d", &[("ee_trajectory", 0)])),
        tau: &["tau"],
        flagged: multi_point_flag,
        fault_log: "holding the last valid torque",
        recover_log: "inputs valid again",
        hold_periods: Some(5),
        safe: Some(multi_point_safe),
        settle_periods: 5 + 100,
        recovery_periods: 1,
    };
    vec![
        Spec {
            config: "GravityPD.toml",
            q: &["q"],
            dq: &["dq"],
            wrench: None,
            trajectory: Some(("q_d", &[])),
            tau: &["tau"],
            flagged: gravity_pd_flag,
            fault_log: "holding the last torque",
            recover_log: "inputs valid again",
            hold_periods: None,
            safe: None,
            settle_periods: 0,
            recovery_periods: 1,
        },
        mp("MultiPointImpedance.toml"),
        mp("MultiPointImpedance_iiwa14.toml"),
        Spec {
            config: "MultiArmImpedance.toml",
            q: &["arm1.q", "arm2.q"],
            dq: &["arm1.dq", "arm2.dq"],
            wrench: Some("arm1.ft.force"),
            trajectory: Some(("desired.position", &[("trajectory.use_builtin", 0)])),
            tau: &["arm1.tau", "arm2.tau"],
            flagged: multi_arm_flag,
            fault_log: "multi-arm controller fault",
            recover_log: "resuming control",
            hold_periods: Some(5),
            safe: Some(multi_arm_safe),
            // hold 5 periods, then a ramp of fault.ramp_time = 0.5 s
            settle_periods: 5 + 500,
            // 10 valid periods, then the 0.5 s blend back (the flag covers it)
            recovery_periods: 10 + 500,
        },
    ]
}

/// Every controller FMU that is packaged has a spec here (a new FMU must be added).
#[test]
fn every_controller_fmu_has_a_fault_spec() {
    let have: Vec<&str> = specs().iter().map(|s| s.config).collect();
    for c in controller_configs() {
        assert!(
            have.contains(&c.as_str()),
            "{c} has no fault spec in tests/reliability/nonfinite.rs"
        );
    }
}

fn tau_vrs(spec: &Spec, res: &Resources) -> Vec<u32> {
    spec.tau.iter().flat_map(|b| vec_vrs(res, b)).collect()
}

/// One bad-input case on one FMU: (description, input element, bad value).
fn run_case(spec: &Spec, what: &str, input: &str, bad: f64, ints: &[(&str, i32)]) {
    let res = packaged(spec.config);
    let f = initialised_with(&res, ints.iter().map(|(n, x)| (n.to_string(), *x)));
    let tau = tau_vrs(spec, &res);
    let all =
        |bases: &[&str]| -> Vec<u32> { bases.iter().flat_map(|b| vec_vrs(&res, b)).collect() };
    let (qv, dqv) = (all(spec.q), all(spec.dq));
    let bad_vr = res.vr(input);
    let mut d = Driver::new(&res);
    let mut k = 0;
    for _ in 0..20 {
        let s = d.step(&f, k, 1e-3);
        assert!(
            s == OK || s == WARNING,
            "{}: valid step {k}: {s} {:?}",
            spec.config,
            f.errors()
        );
        k += 1;
    }
    assert!(
        !(spec.flagged)(&f, &res),
        "{} {what}: fault flagged before the fault",
        spec.config
    );
    let held = f.reals(&tau);
    let q_valid = f.reals(&qv);
    f.clear_lines();
    let label = format!("{} {what} ({input} = {bad})", spec.config);
    // the fault: every step sets the driver's inputs, then the bad element
    let bad_step = |f: &Fmu, d: &mut Driver, k: usize| {
        let vals = d.at(k).to_vec();
        assert_eq!(f.set_reals(&d.inputs, &vals), OK);
        assert_eq!(
            f.set_reals(&[bad_vr], &[bad]),
            OK,
            "the layer accepts any input value"
        );
        f.step(k as f64 * 1e-3, 1e-3)
    };
    let n_bad = spec.settle_periods.max(20) + 10;
    let mut statuses = Vec::new();
    for j in 0..n_bad {
        statuses.push(bad_step(&f, &mut d, k));
        k += 1;
        let t = f.reals(&tau);
        assert!(
            t.iter().all(|x| x.is_finite()),
            "{label}: non-finite torque {t:?}"
        );
        assert!(
            (spec.flagged)(&f, &res),
            "{label}: fault not flagged at fault step {j}"
        );
        if spec.hold_periods.is_none_or(|n| j < n) {
            assert!(
                bits_eq(&t, &held),
                "{label}: torque not held at fault step {j}"
            );
        }
    }
    assert_eq!(statuses[0], WARNING, "{label}: first fault step");
    assert!(
        statuses[1..].iter().all(|&s| s == OK),
        "{label}: later fault steps must not warn again: {statuses:?}"
    );
    let fault_lines = lines_with(&f, spec.fault_log);
    assert_eq!(
        fault_lines.len(),
        1,
        "{label}: the fault is logged once: {:?}",
        f.lines()
    );
    assert_eq!(fault_lines[0].status, WARNING);
    if let Some(safe) = spec.safe {
        let (q_now, dq_now) = (f.reals(&qv), f.reals(&dqv));
        let want = safe(&res, &q_valid, &q_now, &dq_now);
        let got = f.reals(&tau);
        let err = got
            .iter()
            .zip(&want)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            err < 1e-9,
            "{label}: torque {got:?} is not the safe torque {want:?}"
        );
    }
    // valid again
    f.clear_lines();
    let mut cleared_at = None;
    for j in 0..spec.recovery_periods + 60 {
        let s = d.step(&f, k, 1e-3);
        k += 1;
        assert!(
            s == OK || s == WARNING,
            "{label}: recovery step {j}: {s} {:?}",
            f.errors()
        );
        assert!(f.reals(&tau).iter().all(|x| x.is_finite()));
        if cleared_at.is_none() && !(spec.flagged)(&f, &res) {
            cleared_at = Some(j + 1);
        }
    }
    assert_eq!(
        cleared_at,
        Some(spec.recovery_periods),
        "{label}: the flag clears after the documented number of valid periods"
    );
    assert!(
        !(spec.flagged)(&f, &res),
        "{label}: flag set again after recovery"
    );
    assert_eq!(
        lines_with(&f, spec.recover_log).len(),
        1,
        "{label}: recovery logged once: {:?}",
        f.lines()
    );
    eprintln!(
        "{label}: fmi2Warning once, held {:?} periods, flag cleared after {} valid periods",
        spec.hold_periods, spec.recovery_periods
    );
}

fn cases(spec: &Spec) -> Vec<(String, String, f64, Vec<(&'static str, i32)>)> {
    let mut c = vec![
        (
            "NaN joint angle".to_string(),
            format!("{}[1]", spec.q[0]),
            f64::NAN,
            vec![],
        ),
        (
            "+Inf joint angle".to_string(),
            format!("{}[2]", spec.q[0]),
            f64::INFINITY,
            vec![],
        ),
        (
            "NaN joint velocity".to_string(),
            format!("{}[3]", spec.dq[0]),
            f64::NAN,
            vec![],
        ),
        (
            "-Inf joint velocity".to_string(),
            format!("{}[1]", spec.dq[0]),
            f64::NEG_INFINITY,
            vec![],
        ),
        (
            "joint angle far outside its limits".to_string(),
            format!("{}[1]", spec.q[0]),
            100.0,
            vec![],
        ),
    ];
    if let Some(w) = spec.wrench {
        c.push(("NaN wrench".into(), format!("{w}[1]"), f64::NAN, vec![]));
        c.push((
            "+Inf wrench".into(),
            format!("{w}[3]"),
            f64::INFINITY,
            vec![],
        ));
    }
    if let Some((t, ints)) = spec.trajectory {
        c.push((
            "NaN desired trajectory".into(),
            format!("{t}[1]"),
            f64::NAN,
            ints.to_vec(),
        ));
    }
    c
}

fn run_all(config: &str) {
    let specs = specs();
    let spec = specs.iter().find(|s| s.config == config).unwrap();
    for (what, input, bad, ints) in cases(spec) {
        run_case(spec, &what, &input, bad, &ints);
    }
}

#[test]
fn gravity_pd_non_finite_and_absurd_inputs() {
    run_all("GravityPD.toml");
}

#[test]
fn multi_point_planar3_non_finite_and_absurd_inputs() {
    run_all("MultiPointImpedance.toml");
}

#[test]
fn multi_point_iiwa14_non_finite_and_absurd_inputs() {
    run_all("MultiPointImpedance_iiwa14.toml");
}

#[test]
fn multi_arm_non_finite_and_absurd_inputs() {
    run_all("MultiArmImpedance.toml");
}

/// The plant FMU: a non-finite torque input gives fmi2Discard (the step did not happen), the
/// outputs and the whole model state stay as they were, LastSuccessfulTime is the start of the
/// step; restoring a saved state and stepping with a finite torque continues exactly as an
/// instance that never saw the bad input.
#[test]
fn plant_non_finite_torque_is_discarded_and_changes_nothing() {
    let res = packaged("MultiArmPlant.toml");
    let taus: Vec<u32> = ["arm1.tau", "arm2.tau"]
        .iter()
        .flat_map(|b| vec_vrs(&res, b))
        .collect();
    let outs = vrs_of(&res, Causality::Output, VarType::Real);
    let torque = |k: usize| -> Vec<f64> {
        (0..taus.len())
            .map(|i| 2.0 * ((k + i) as f64 * 0.1).sin())
            .collect()
    };
    let run = |f: &Fmu, k0: usize, n: usize| -> Vec<f64> {
        let mut out = Vec::new();
        for k in k0..k0 + n {
            assert_eq!(f.set_reals(&taus, &torque(k)), OK);
            assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK, "{:?}", f.errors());
            out.extend(f.reals(&outs));
        }
        out
    };
    let reference = Fmu::new(api(), &res);
    reference.init(0.0);
    let expected = run(&reference, 0, 40);
    for (element, bad) in [
        (0usize, f64::NAN),
        (5, f64::INFINITY),
        (13, f64::NEG_INFINITY),
    ] {
        let f = Fmu::new(api(), &res);
        f.init(0.0);
        let first = run(&f, 0, 20);
        let saved = f.get_state();
        let before_outputs = f.reals(&outs);
        let before_state = model_state(&payload(&res, &serialized(&f)));
        let mut tau = torque(20);
        tau[element] = bad;
        assert_eq!(f.set_reals(&taus, &tau), OK);
        assert_eq!(
            f.step(20e-3, 1e-3),
            DISCARD,
            "non-finite torque {bad} at element {}",
            element + 1
        );
        let line = f
            .lines()
            .into_iter()
            .find(|l| l.status == DISCARD)
            .expect("the discard is logged");
        assert!(
            line.text
                .contains("is not finite; the plant did not advance"),
            "{}",
            line.text
        );
        assert!(
            bits_eq(&f.reals(&outs), &before_outputs),
            "outputs changed by a discarded step"
        );
        assert_eq!(
            model_state(&payload(&res, &serialized(&f))),
            before_state,
            "plant state changed by a discarded step"
        );
        let mut t = f64::NAN;
        assert_eq!(
            unsafe { (f.api.get_real_status)(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
            OK
        );
        assert_eq!(
            t, 20e-3,
            "lastSuccessfulTime is the start of the discarded step"
        );
        // the importer retries from the saved state with a finite torque
        assert_eq!(f.set_state(saved), OK, "{:?}", f.errors());
        let rest = run(&f, 20, 20);
        let all: Vec<f64> = first.into_iter().chain(rest).collect();
        assert!(
            bits_eq(&all, &expected),
            "continuation after the discarded step differs"
        );
    }
}
