//! The step's fast paths (eigenvalues-only test and Cholesky Λ while Ā is undamped; the low-rank
//! solve of H = C Cᵀ in the model acceleration source; warm-started singular values of J_c) against the general decompositions they
//! replace (`use_reference_kernels`: Jacobi of Ā and of the m x m H, cold one-sided Jacobi of J_c,
//! every step), over trajectories
//! through rank changes of J_c, singular J and the damped band of Λ.

use super::common::*;
use nalgebra::DVector;
use tandem::control::multi_point::*;

/// What the comparison saw along one trajectory.
#[derive(Default, Debug)]
struct Seen {
    steps: usize,
    classes: Vec<RankClass>,
    near: usize,
    far: usize,
    max_tau_rel: f64,
    /// largest |σ_fast − σ_ref|∞ / σ_max(J_c)
    max_sv_rel: f64,
    /// steps with σ_min/σ_max(J_c) below and at or above 10^-1.5 (where the 2- and 3-value
    /// shapes switch between Jacobi and the Gram matrix's closed form)
    sv_ratio_low: usize,
    sv_ratio_high: usize,
}

/// |a − b|∞ / (1 + |b|∞)
fn rel(a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    (a - b).amax() / (1.0 + b.amax())
}

/// Steps `fast` and `reference` on the same inputs and checks every output and the terms the
/// fast paths produce.
fn compare_step(
    fast: &mut MultiPointController,
    reference: &mut MultiPointController,
    inp: &Inputs,
    seen: &mut Seen,
) {
    let (mut of, mut or) = (Outputs::new(fast), Outputs::new(reference));
    fast.step(inp, &mut of);
    reference.step(inp, &mut or);
    let k = seen.steps;
    assert_eq!(of.fault, or.fault, "step {k}");
    assert_eq!(of.fault, FaultCode::None, "step {k}");
    assert_eq!(of.rank_class, or.rank_class, "step {k}");
    assert_eq!(
        (of.jc_rank, of.jc_rows),
        (or.jc_rank, or.jc_rows),
        "step {k}"
    );
    assert_eq!(
        of.near_singular, or.near_singular,
        "step {k}: measure {}",
        or.singularity_measure
    );
    assert_eq!(of.saturated, or.saturated, "step {k}");
    assert_eq!(
        of.events.iter().collect::<Vec<_>>().len(),
        or.events.len(),
        "step {k}"
    );
    let ds = (of.singularity_measure - or.singularity_measure).abs();
    assert!(
        ds <= 1e-12 * (1.0 + or.singularity_measure),
        "step {k}: measure {} vs {}",
        of.singularity_measure,
        or.singularity_measure
    );
    let d_tau = rel(&of.tau, &or.tau);
    assert!(
        d_tau < 1e-9,
        "step {k}: τ {} vs {} (rel {d_tau:.1e})",
        of.tau,
        or.tau
    );
    for (a, b, what) in [
        (&of.dx, &or.dx, "dx"),
        (&of.x_v, &or.x_v, "x_v"),
        (&of.dx_v, &or.dx_v, "dx_v"),
    ] {
        assert!(rel(a, b) < 1e-12, "step {k}: {what}");
    }
    let (tf, tr) = (fast.terms(), reference.terms());
    let lam = (&tf.lambda - &tr.lambda).amax() / tr.lambda.amax();
    assert!(lam < 1e-10, "step {k}: Λ rel {lam:.1e}");
    let acc = rel(&tf.acc_used, &tr.acc_used);
    assert!(acc < 1e-9, "step {k}: q̈ {} vs {}", tf.acc_used, tr.acc_used);
    assert!(rel(&tf.tau_add, &tr.tau_add) < 1e-9, "step {k}: τ_add");
    // singular values of J_c (warm-started sweeps against cold ones)
    let smax = tr.jc_singular_values.amax();
    let dsv = (&tf.jc_singular_values - &tr.jc_singular_values).amax();
    assert!(
        dsv <= 1e-13 * smax,
        "step {k}: σ(J_c) {} vs {}",
        tf.jc_singular_values,
        tr.jc_singular_values
    );
    // H's eigenvalues: the fast path lists them decreasing, Jacobi in its own order
    let mut nu_ref: Vec<f64> = tr.null_inertia_ratios.iter().copied().collect();
    nu_ref.sort_by(|a, b| b.total_cmp(a));
    let scale = 1.0 + nu_ref[0].abs();
    for (a, b) in tf.null_inertia_ratios.iter().zip(&nu_ref) {
        assert!(
            (a - b).abs() < 1e-12 * scale,
            "step {k}: ν {} vs {nu_ref:?}",
            tf.null_inertia_ratios
        );
    }
    seen.steps += 1;
    if !seen.classes.contains(&or.rank_class) {
        seen.classes.push(or.rank_class);
    }
    if or.near_singular {
        seen.near += 1;
    } else {
        seen.far += 1;
    }
    seen.max_tau_rel = seen.max_tau_rel.max(d_tau);
    seen.max_sv_rel = seen.max_sv_rel.max(dsv / smax);
    let k = or.jc_rows.min(reference.nv());
    if k > 0 && tr.jc_singular_values[k - 1] < 10f64.powf(-1.5) * smax {
        seen.sv_ratio_low += 1;
    } else {
        seen.sv_ratio_high += 1;
    }
}

fn pair(cfg: &MultiPointConfig) -> (MultiPointController, MultiPointController) {
    let fast = controller(cfg);
    let mut reference = controller(cfg);
    reference.use_reference_kernels(true);
    (fast, reference)
}

/// Closed loop driven by the reference controller's torque; the fast one sees the same inputs.
fn closed_loop(
    cfg: &MultiPointConfig,
    q0: &[f64],
    steps: usize,
    loads: &dyn Fn(&DVector<f64>) -> Loads,
) -> Seen {
    let mut sim = Sim::new(cfg, q0);
    sim.ctrl.use_reference_kernels(true);
    let (mut fast, mut reference) = pair(cfg);
    let mut seen = Seen::default();
    for _ in 0..steps {
        sim.step(loads, &mut no_inputs());
        compare_step(&mut fast, &mut reference, &sim.inp, &mut seen);
    }
    seen
}

/// Prescribed joint motion from q_a to q_b at constant rate (no plant): sweeps through postures.
fn sweep(cfg: &MultiPointConfig, qa: &[f64], qb: &[f64], steps: usize) -> Seen {
    let (mut fast, mut reference) = pair(cfg);
    let mut inp = Inputs::new(&fast);
    let dt = cfg.control_period;
    let span = steps as f64 * dt;
    let mut seen = Seen::default();
    for i in 0..steps {
        // i = (steps − 1)/2 lands exactly on the midpoint posture
        let s = i as f64 / (steps - 1) as f64;
        inp.time = i as f64 * dt;
        for j in 0..qa.len() {
            inp.q[j] = qa[j] + (qb[j] - qa[j]) * s;
            inp.dq[j] = (qb[j] - qa[j]) / span;
        }
        for f in inp.virtual_forces.iter_mut() {
            *f = [0.3, -0.2, 0.1];
        }
        inp.ee_wrench = [0.4, -0.3, 0.2, 0.01, 0.02, -0.01];
        compare_step(&mut fast, &mut reference, &inp, &mut seen);
    }
    seen
}

fn planar6(points: &[(&str, &str, [f64; 3])], extra: &str) -> MultiPointConfig {
    let tables: Vec<String> = points
        .iter()
        .map(|(n, f, o)| planar_point(n, f, *o, 0.3, 6.0, 60.0))
        .collect();
    cartesian_config(
        "models/planar6.urdf",
        "tip",
        "\"x\", \"y\"",
        1.0,
        10.0,
        100.0,
        &tables,
        extra,
    )
}

/// The paper's arm on its circle (closed loop, model source), as in the benchmark.
#[test]
fn fast_paths_match_reference_on_the_paper_circle() {
    let cfg = config("MultiPointImpedance.toml");
    let q0 = cfg.initial_posture.clone().unwrap();
    assert!(
        controller(&cfg).uses_fixed_size_law(),
        "the paper's sizes (3, 2, 1 active row) have the fixed-size law"
    );
    let seen = closed_loop(&cfg, &q0, 2000, &no_loads(1));
    eprintln!("paper circle: {seen:?}");
    assert_eq!(seen.steps, 2000);
}

/// Fig. 3's four classes on the six-joint arm (closed loop with pushes, null-space damping on).
#[test]
fn fast_paths_match_reference_in_the_fig3_cases() {
    let q0 = [0.4, 0.5, -0.4, 0.6, -0.5, 0.4];
    let cases: [(Vec<(&str, &str, [f64; 3])>, RankClass); 4] = [
        (vec![("j3", "link3", [0.0; 3])], RankClass::Redundant),
        (
            vec![("j3", "link3", [0.0; 3]), ("j5", "link5", [0.0; 3])],
            RankClass::NonSingular,
        ),
        (
            vec![
                ("j2", "link2", [0.0; 3]),
                ("j4", "link4", [0.0; 3]),
                ("j5", "link5", [0.0; 3]),
            ],
            RankClass::OverConstrained,
        ),
        (vec![("p6", "link6", [0.15, 0.0, 0.0])], RankClass::Singular),
    ];
    for (points, class) in cases {
        let n = points.len();
        let loads = move |_q: &DVector<f64>| {
            let mut v = vec![[0.0; 3]; n];
            v[0] = [1.0, -0.6, 0.0];
            Loads {
                ee_wrench: [0.5, 0.3, 0.0, 0.0, 0.0, 0.0],
                virtual_forces: v,
            }
        };
        let seen = closed_loop(
            &planar6(&points, "null_space_damping = 0.3"),
            &q0,
            400,
            &loads,
        );
        eprintln!("{class:?}: {seen:?}");
        assert_eq!(seen.classes, vec![class]);
    }
}

/// Sweeps through rank changes of J_c (links 4-6 aligned: Singular, then Redundant again) and
/// through the stretched arm (J singular: Λ damped, the Jacobi fallback) and back.
#[test]
fn fast_paths_match_reference_through_singular_postures() {
    // planar6, a joint-4 point: q5 = q6 = 0 half-way
    let cfg = planar6(&[("j4", "link4", [0.0; 3])], "null_space_damping = 0.3");
    let seen = sweep(
        &cfg,
        &[0.4, 0.5, -0.4, 0.0, -0.3, 0.3],
        &[0.4, 0.5, -0.4, 0.0, 0.3, -0.3],
        1001,
    );
    eprintln!("planar6 aligned links: {seen:?}");
    assert!(
        seen.classes.contains(&RankClass::Singular) && seen.classes.contains(&RankClass::Redundant)
    );
    // planar6 stretched (all joints 0 half-way): J itself singular
    let cfg = planar6(&[("j3", "link3", [0.0; 3]), ("j5", "link5", [0.0; 3])], "");
    let seen = sweep(
        &cfg,
        &[0.3, -0.3, 0.2, -0.2, 0.3, -0.3],
        &[-0.3, 0.3, -0.2, 0.2, -0.3, 0.3],
        1001,
    );
    eprintln!("planar6 stretched: {seen:?}");
    assert!(seen.near > 0 && seen.far > 0, "{seen:?}");
    // the paper's arm stretched out (q2 = q3 = 0 half-way), polar task
    let cfg = config("MultiPointImpedance.toml");
    let seen = sweep(&cfg, &[0.8, -0.4, 0.3], &[0.6, 0.4, -0.3], 1001);
    eprintln!("planar3 stretched: {seen:?}");
    assert!(seen.near > 0 && seen.far > 0, "{seen:?}");
    // J_c is 3 x 3 here: both the Gram closed form and the Jacobi fallback ran
    assert!(seen.sv_ratio_low > 0 && seen.sv_ratio_high > 0, "{seen:?}");
    // the iiwa14 pose task through the straight arm (q2 = q4 = q6 = 0 half-way)
    let cfg = config("MultiPointImpedance_iiwa14.toml");
    let seen = sweep(
        &cfg,
        &[0.2, 0.4, -0.1, -0.5, 0.2, 0.4, 0.1],
        &[0.3, -0.4, 0.1, 0.5, -0.2, -0.4, 0.2],
        1001,
    );
    eprintln!("iiwa14 straight: {seen:?}");
    assert!(seen.near > 0 && seen.far > 0, "{seen:?}");
    // the iiwa14 with a position task (redundant: three uncovered null directions, damped)
    let mut cfg = config("MultiPointImpedance_iiwa14.toml");
    cfg.task = TaskConfig::Cartesian {
        directions: vec![
            DirectionSpec::Axis("x".into()),
            DirectionSpec::Axis("y".into()),
            DirectionSpec::Axis("z".into()),
        ],
    };
    cfg.end_effector_impedance = ImpedanceConfig {
        inertia: MatrixSpec::Diagonal { diag: vec![2.0; 3] },
        damping: MatrixSpec::Diagonal {
            diag: vec![60.0; 3],
        },
        stiffness: MatrixSpec::Diagonal {
            diag: vec![600.0; 3],
        },
    };
    let seen = sweep(
        &cfg,
        &[0.2, 0.4, -0.1, -0.5, 0.2, 0.4, 0.1],
        &[0.3, -0.4, 0.1, 0.5, -0.2, -0.4, 0.2],
        1001,
    );
    eprintln!("iiwa14 position task: {seen:?}");
    assert!(seen.classes.contains(&RankClass::Redundant));
}

/// The iiwa14 benchmark scenario (pose hold, joint-torque disturbance) in closed loop.
#[test]
fn fast_paths_match_reference_on_the_iiwa14_hold() {
    let cfg = config("MultiPointImpedance_iiwa14.toml");
    assert!(
        controller(&cfg).uses_fixed_size_law(),
        "the iiwa14 sizes (7, 6, 1) have the fixed-size law"
    );
    let q0 = cfg.initial_posture.clone().unwrap();
    // pushes at the flange and the elbow keep it moving (without them it rests at g(q))
    let loads = |q: &DVector<f64>| Loads {
        ee_wrench: [4.0 * (3.0 * q[0]).cos(), -3.0, 2.0, 0.3, -0.2, 0.1],
        virtual_forces: vec![[1.0, 6.0 * (2.0 * q[3]).sin(), -1.0]],
    };
    let seen = closed_loop(&cfg, &q0, 1000, &loads);
    eprintln!("iiwa14 hold: {seen:?}");
    assert!(
        seen.max_tau_rel > 0.0,
        "the two paths are different computations"
    );
    assert_eq!(seen.classes, vec![RankClass::NonSingular]);
}

/// Impedances replaced at run time reach the fixed-size law's copies: after the change the two
/// paths still agree (the paper's arm swept through its stretched posture).
#[test]
fn fast_paths_match_reference_after_impedance_changes() {
    let cfg = config("MultiPointImpedance.toml");
    let (mut fast, mut reference) = pair(&cfg);
    assert!(fast.uses_fixed_size_law() && !reference.uses_fixed_size_law());
    let mut inp = Inputs::new(&fast);
    let (qa, qb) = ([0.8, -0.4, 0.3], [0.6, 0.4, -0.3]);
    let steps = 600;
    let dt = cfg.control_period;
    let mut seen = Seen::default();
    let ee = Impedance {
        inertia: nalgebra::DMatrix::from_row_slice(2, 2, &[0.02, 0.001, 0.001, 0.3]),
        damping: nalgebra::DMatrix::from_diagonal(&DVector::from_vec(vec![2.0, 3.0])),
        stiffness: nalgebra::DMatrix::from_diagonal(&DVector::from_vec(vec![40.0, 8.0])),
    };
    // the x row gets an impedance too: J_c goes from 3 to 4 rows
    let vp = Impedance {
        inertia: nalgebra::DMatrix::from_diagonal(&DVector::from_vec(vec![0.1, 0.3])),
        damping: nalgebra::DMatrix::from_diagonal(&DVector::from_vec(vec![10.0, 25.0])),
        stiffness: nalgebra::DMatrix::from_diagonal(&DVector::from_vec(vec![200.0, 600.0])),
    };
    for i in 0..steps {
        if i == 200 {
            fast.set_end_effector_impedance(&ee).unwrap();
            reference.set_end_effector_impedance(&ee).unwrap();
        }
        if i == 400 {
            fast.set_virtual_impedance(0, &vp).unwrap();
            reference.set_virtual_impedance(0, &vp).unwrap();
        }
        let s = i as f64 / (steps - 1) as f64;
        inp.time = i as f64 * dt;
        for j in 0..3 {
            inp.q[j] = qa[j] + (qb[j] - qa[j]) * s;
            inp.dq[j] = (qb[j] - qa[j]) / (steps as f64 * dt);
        }
        inp.virtual_forces[0] = [0.3, -0.2, 0.1];
        inp.ee_wrench = [0.4, -0.3, 0.2, 0.01, 0.02, -0.01];
        compare_step(&mut fast, &mut reference, &inp, &mut seen);
    }
    eprintln!("impedance changes: {seen:?}");
    assert!(seen.near > 0 && seen.far > 0, "{seen:?}");
    assert!(
        seen.classes.contains(&RankClass::OverConstrained),
        "{seen:?}"
    );
}

/// The stack-array pipeline's input-trajectory branches (end effector and virtual rows from the
/// inputs) against the reference path: the paper's arm swept through its stretched posture.
#[test]
fn fast_paths_match_reference_with_input_trajectories() {
    let mut cfg = config("MultiPointImpedance.toml");
    cfg.trajectory.end_effector = EndEffectorTrajectory::Input;
    cfg.trajectory.virtual_points = VirtualTrajectory::Input;
    let (mut fast, mut reference) = pair(&cfg);
    assert!(fast.uses_fixed_size_law());
    let mut inp = Inputs::new(&fast);
    // the same arm with the hold trajectories, for the posture's own task coordinates
    let mut probe = controller(&config("MultiPointImpedance.toml"));
    let mut probe_out = Outputs::new(&probe);
    let (qa, qb) = ([0.8, -0.4, 0.3], [0.6, 0.4, -0.3]);
    let steps = 801;
    let dt = cfg.control_period;
    let mut seen = Seen::default();
    for i in 0..steps {
        let s = i as f64 / (steps - 1) as f64;
        let time = i as f64 * dt;
        inp.time = time;
        for j in 0..3 {
            inp.q[j] = qa[j] + (qb[j] - qa[j]) * s;
            inp.dq[j] = (qb[j] - qa[j]) / (steps as f64 * dt);
        }
        inp.virtual_forces[0] = [0.3, -0.2, 0.1];
        inp.ee_wrench = [0.4, -0.3, 0.2, 0.01, 0.02, -0.01];
        // desired (φ, r) and joint-3 (x, y) a few mm / mrad off the posture's own, moving
        probe.step(&inp, &mut probe_out);
        let wobble = (3.0 * time).sin();
        inp.x_d[0] = probe_out.x[0] + 0.01 * wobble;
        inp.x_d[1] = probe_out.x[1] - 0.004;
        inp.dx_d[0] = 0.03 * (3.0 * time).cos();
        inp.dx_d[1] = 0.01;
        inp.ddx_d[0] = -0.09 * wobble;
        inp.xv_d[0] = probe_out.x_v[0] + 0.003;
        inp.xv_d[1] = probe_out.x_v[1] - 0.002 * wobble;
        inp.dxv_d[0] = 0.02;
        inp.dxv_d[1] = -0.01;
        inp.ddxv_d[1] = 0.1;
        compare_step(&mut fast, &mut reference, &inp, &mut seen);
    }
    eprintln!("input trajectories: {seen:?}");
    assert!(seen.near > 0 && seen.far > 0, "{seen:?}");
    assert!(
        seen.max_tau_rel > 0.0,
        "the two paths are different computations (no saturation)"
    );
}

/// Faults on the pipeline's configuration: bad inputs mid-run give the same fault, message,
/// torque and recovery as the reference path (hold, ramp, resume with the same unwrapped φ).
#[test]
fn fast_paths_match_reference_through_faults() {
    let cfg = config("MultiPointImpedance.toml");
    let (mut fast, mut reference) = pair(&cfg);
    let mut inp = Inputs::new(&fast);
    let q0 = cfg.initial_posture.clone().unwrap();
    let (mut of, mut or) = (Outputs::new(&fast), Outputs::new(&reference));
    let mut faults = 0;
    for i in 0..300 {
        let time = i as f64 * cfg.control_period;
        inp.time = time;
        for j in 0..3 {
            inp.q[j] = q0[j] + 0.05 * (time * (j + 1) as f64).sin();
            inp.dq[j] = 0.05 * (j + 1) as f64 * (time * (j + 1) as f64).cos();
        }
        inp.virtual_forces[0] = [0.3, -0.2, 0.1];
        match i {
            50..=59 => inp.q[1] = f64::NAN,
            120..=129 => inp.dq[2] = 1e6,
            200..=209 => inp.virtual_forces[0][1] = f64::INFINITY,
            _ => {}
        }
        fast.step(&inp, &mut of);
        reference.step(&inp, &mut or);
        assert_eq!(of.fault, or.fault, "step {i}");
        let fe: Vec<_> = of.events.iter().copied().collect();
        let re: Vec<_> = or.events.iter().copied().collect();
        assert_eq!(format!("{fe:?}"), format!("{re:?}"), "step {i}");
        assert!(of.tau.iter().all(|t| t.is_finite()), "step {i}");
        let d = (&of.tau - &or.tau).amax() / (1.0 + or.tau.amax());
        assert!(d < 1e-9, "step {i}: τ {} vs {}", of.tau, or.tau);
        assert!((of.x[0] - or.x[0]).abs() < 1e-12, "step {i}: φ");
        if of.fault != FaultCode::None {
            faults += 1;
        }
    }
    assert_eq!(faults, 30);
}
