//! Closed loop on the dynamics core: the paper's Section 5 run under both modes and every
//! acceleration source, and the response to a constant end-effector force (eq. 2).

use super::common::*;
use nalgebra::DVector;
use tandem::control::multi_point::*;

/// Figures of one Section 5 run.
#[derive(Debug)]
pub struct PaperRun {
    pub ee_err_max: f64,
    pub ee_err_rms: f64,
    pub vp_y_dev_max: f64,
    pub vp_x_range: f64,
    pub eq2_rel_max: f64,
    pub eq18_rel_max: f64,
    pub classes: Vec<RankClass>,
    /// smallest singularity measure along the run
    pub min_measure: f64,
    pub max_tau: f64,
    pub stable: bool,
}

pub fn paper_run(cfg: &MultiPointConfig, steps: usize) -> PaperRun {
    let q0 = cfg.initial_posture.clone().unwrap();
    let mut sim = Sim::new(cfg, &q0);
    let (centre, radius) = match (&cfg.task, &cfg.trajectory.end_effector) {
        (TaskConfig::Polar { centre }, EndEffectorTrajectory::PaperCircle { radius, .. }) => {
            (*centre, *radius)
        }
        _ => panic!("paper configuration expected"),
    };
    let recs = sim.run(steps, &no_loads(1), &mut no_inputs());
    let y0 = recs[0].vp_pos[0].y;
    let mut errs = Vec::new();
    let mut classes = Vec::new();
    let (mut xmin, mut xmax) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut stable = true;
    for r in &recs {
        let (xd, _, _) = paper_circle(r.t, radius, 2.0, 0.0, 0.0);
        let target = [
            centre[0] + xd[1] * xd[0].cos(),
            centre[1] + xd[1] * xd[0].sin(),
        ];
        errs.push(((r.ee_pos.x - target[0]).powi(2) + (r.ee_pos.y - target[1]).powi(2)).sqrt());
        xmin = xmin.min(r.vp_pos[0].x);
        xmax = xmax.max(r.vp_pos[0].x);
        if !classes.contains(&r.rank_class) {
            classes.push(r.rank_class);
        }
        // an unstable sub-task no longer saturates: the limits cut it first (status bit 4)
        stable &= r.tau.iter().all(|t| t.is_finite())
            && !r.saturated
            && r.status & STATUS_SUBTASK_REDUCED == 0
            && r.fault == FaultCode::None;
    }
    PaperRun {
        ee_err_max: max_of(errs.iter().copied()),
        ee_err_rms: rms_of(errs.iter().copied()),
        vp_y_dev_max: max_of(recs.iter().map(|r| (r.vp_pos[0].y - y0).abs())),
        vp_x_range: xmax - xmin,
        eq2_rel_max: max_of(recs.iter().map(|r| r.eq2_residual))
            / max_of(recs.iter().map(|r| r.eq2_scale)).max(1e-300),
        eq18_rel_max: max_of(recs.iter().map(|r| r.eq18_residual))
            / max_of(recs.iter().map(|r| r.eq18_scale)).max(1e-300),
        min_measure: recs
            .iter()
            .map(|r| r.singularity_measure)
            .fold(f64::INFINITY, f64::min),
        classes,
        max_tau: max_of(
            recs.iter()
                .flat_map(|r| r.tau.iter().map(|t| t.abs()).collect::<Vec<_>>()),
        ),
        stable,
    }
}

fn paper_variant(mode: ControlMode, src: AccelerationSource) -> MultiPointConfig {
    let mut cfg = config("MultiPointImpedance.toml");
    cfg.mode = mode;
    cfg.acceleration_source = src;
    cfg
}

/// Section 5: both modes track the circle; the multi-point law holds joint 3's y while joint 3
/// travels along x; conventional control lets it wander. Eq. 2 holds at every step in both.
#[test]
fn paper_section5_conventional_vs_multi_point() {
    let conv = paper_run(
        &paper_variant(ControlMode::Conventional, AccelerationSource::Model),
        3000,
    );
    let multi = paper_run(
        &paper_variant(ControlMode::MultiPoint, AccelerationSource::Model),
        3000,
    );
    eprintln!("conventional: {conv:?}\nmulti-point:  {multi:?}");
    assert!(conv.stable && multi.stable);
    // end-effector tracking: limited by the zero-order hold only (eq. 2 itself holds to 1e-12)
    assert!(conv.ee_err_max < 1.0e-3 && multi.ee_err_max < 1.0e-3);
    assert!(conv.eq2_rel_max < 1e-10 && multi.eq2_rel_max < 1e-10);
    // virtual point: held in y by the multi-point law, free in x
    assert!(
        multi.vp_y_dev_max < 1.0e-4,
        "multi-point y deviation {}",
        multi.vp_y_dev_max
    );
    assert!(
        conv.vp_y_dev_max > 0.1,
        "conventional y deviation {}",
        conv.vp_y_dev_max
    );
    assert!(
        multi.vp_x_range > 0.4,
        "joint 3 travels along x: {}",
        multi.vp_x_range
    );
    assert_eq!(multi.classes, vec![RankClass::NonSingular]);
    assert_eq!(conv.classes, vec![RankClass::NoSubTask]);
    assert!(
        multi.eq18_rel_max < 1e-10,
        "eq. 18 residual {}",
        multi.eq18_rel_max
    );
    assert!(
        multi.min_measure > 1.0e-3,
        "away from the damped band: {}",
        multi.min_measure
    );
    eprintln!(
        "ee error RMS: conventional {:.3e} m, multi-point {:.3e} m; max |τ| {:.1} / {:.1} N m (limit 200)",
        conv.ee_err_rms, multi.ee_err_rms, conv.max_tau, multi.max_tau
    );
    assert!(multi.ee_err_rms < multi.ee_err_max && conv.max_tau < 200.0 && multi.max_tau < 200.0);
}

/// The acceleration source of eq. 16: the model source realises eq. 18 exactly; the plant's
/// one-period-old q̈ leaves a residual of the size of the term it feeds (millimetres of y error),
/// stable here; filtered differentiation adds lag, and below a cutoff the inertia-shaping loop
/// goes unstable (the characteristic-polynomial bound in the module docs), while the end-effector
/// impedance stays exact in every case until the torque saturates.
#[test]
fn acceleration_source_effect_on_section5() {
    let runs: Vec<(&str, PaperRun)> = [
        ("model", AccelerationSource::Model),
        ("input (q̈ one period old)", AccelerationSource::Input),
        (
            "filtered 400 Hz",
            AccelerationSource::Filtered { cutoff_hz: 400.0 },
        ),
        (
            "filtered 100 Hz",
            AccelerationSource::Filtered { cutoff_hz: 100.0 },
        ),
        (
            "filtered 200 Hz",
            AccelerationSource::Filtered { cutoff_hz: 200.0 },
        ),
        (
            "filtered 250 Hz",
            AccelerationSource::Filtered { cutoff_hz: 250.0 },
        ),
    ]
    .into_iter()
    .map(|(n, src)| {
        (
            n,
            paper_run(&paper_variant(ControlMode::MultiPoint, src), 3000),
        )
    })
    .collect();
    for (n, r) in &runs {
        eprintln!(
            "{n}: y dev max {:.3e} m, ee err max {:.3e} m, eq.18 rel {:.2e}, eq.2 rel {:.2e}, stable {}",
            r.vp_y_dev_max, r.ee_err_max, r.eq18_rel_max, r.eq2_rel_max, r.stable
        );
    }
    let (model, input, f400, f100, f200, f250) = (
        &runs[0].1, &runs[1].1, &runs[2].1, &runs[3].1, &runs[4].1, &runs[5].1,
    );
    // measured stability limit of the filtered source between 200 and 250 Hz (module docs: the
    // one-mode continuous-time bound, with this arm's numbers ν = 0.036, b' = 3.6, k' = 90 in unit
    // null inertia, estimates ≈ 125 Hz; the discrete filter and hold lag more than T_f + Δt/2)
    assert!(
        f250.stable && !f200.stable,
        "filtered source: 250 Hz stable, 200 Hz not"
    );
    assert!(model.stable && input.stable && f400.stable);
    assert!(model.eq18_rel_max < 1e-10);
    assert!(
        input.eq18_rel_max > 1e-2,
        "delayed q̈ cannot realise eq. 18 exactly"
    );
    assert!(input.vp_y_dev_max > 10.0 * model.vp_y_dev_max && input.vp_y_dev_max < 1e-2);
    assert!(f400.vp_y_dev_max > input.vp_y_dev_max && f400.vp_y_dev_max < 0.05);
    assert!(!f100.stable, "100 Hz filtering: the predicted instability");
    for r in [model, input, f400] {
        assert!(r.eq2_rel_max < 1e-10);
    }
}

/// Numerically integrated target response M ẍ + B ẋ + K x = F(t) (diagonal, per axis), fine RK4.
fn target_response(
    m: f64,
    b: f64,
    k: f64,
    force: &dyn Fn(f64) -> f64,
    t_end: f64,
    dt: f64,
) -> Vec<f64> {
    let sub = 20;
    let h = dt / sub as f64;
    let (mut x, mut v, mut t) = (0.0f64, 0.0f64, 0.0f64);
    let acc = |t: f64, x: f64, v: f64| (force(t) - b * v - k * x) / m;
    let mut out = vec![0.0];
    while t < t_end - 1e-12 {
        for _ in 0..sub {
            let (k1x, k1v) = (v, acc(t, x, v));
            let (k2x, k2v) = (
                v + 0.5 * h * k1v,
                acc(t + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v),
            );
            let (k3x, k3v) = (
                v + 0.5 * h * k2v,
                acc(t + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v),
            );
            let (k4x, k4v) = (v + h * k3v, acc(t + h, x + h * k3x, v + h * k3v));
            x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            t += h;
        }
        out.push(x);
    }
    out
}

/// Largest deviation error against the target response, relative to the peak deviation.
fn compare(recs: &[Record], targets: &[Vec<f64>]) -> (f64, f64) {
    let mut err = 0.0f64;
    let mut peak = 0.0f64;
    for (i, r) in recs.iter().enumerate() {
        for (a, tgt) in targets.iter().enumerate() {
            err = err.max((r.dx[a] - tgt[i]).abs());
            peak = peak.max(tgt[i].abs());
        }
    }
    (err / peak, peak)
}

/// A constant force at the end effector from t = 0: the deviation follows eq. 2, with and without
/// the sub-task. Cartesian (x, y) on planar3 with ζ = 0.5, and the paper's polar impedance with
/// a constant polar force (moment about the centre and radial force, applied as F = J_pᵀ F_polar).
/// Tolerance: the torque is held over each 1 ms period (zero-order hold); for a mode of natural
/// frequency ω this shifts the response by ≈ ω Δt / 2 of its amplitude (≤ 2.5 % at ω = 49 rad/s);
/// we allow 3 %.
#[test]
fn constant_end_effector_force_follows_eq2() {
    let q0 = config("MultiPointImpedance.toml").initial_posture.unwrap();
    let steps = 1500;
    // Cartesian
    let (me, be, ke) = (1.0, 10.0, 100.0);
    let f = [2.0, -1.5];
    for mode in [ControlMode::Conventional, ControlMode::MultiPoint] {
        let mut cfg = cartesian_config(
            "models/planar3.urdf",
            "tip",
            "\"x\", \"y\"",
            me,
            be,
            ke,
            &[format!(
                "[[virtual_points]]\nname = \"joint3\"\nframe = \"link3\"\ndirections = [\"y\"]\nimpedance = {{ inertia = {{ diag = [0.2] }}, damping = {{ diag = [20.0] }}, stiffness = {{ diag = [500.0] }} }}\n"
            )],
            "",
        );
        cfg.mode = mode;
        let mut sim = Sim::new(&cfg, &q0);
        let loads = move |_q: &DVector<f64>| Loads {
            ee_wrench: [f[0], f[1], 0.0, 0.0, 0.0, 0.0],
            virtual_forces: vec![[0.0; 3]],
        };
        let recs = sim.run(steps, &loads, &mut no_inputs());
        let tgt: Vec<Vec<f64>> = (0..2)
            .map(|a| target_response(me, be, ke, &|_t| f[a], steps as f64 * 1e-3, 1e-3))
            .collect();
        let (rel, peak) = compare(&recs, &tgt);
        let eq2 =
            max_of(recs.iter().map(|r| r.eq2_residual)) / max_of(recs.iter().map(|r| r.eq2_scale));
        let y3 = max_of(
            recs.iter()
                .map(|r| (r.vp_pos[0].y - recs[0].vp_pos[0].y).abs()),
        );
        eprintln!(
            "cartesian {mode:?}: peak deviation {peak:.4} m, max error vs eq. 2 {:.2} % of peak, eq. 2 residual rel {eq2:.1e}, joint-3 y excursion {y3:.2e} m",
            rel * 100.0
        );
        assert!(rel < 0.03, "{mode:?}: {rel}");
        assert!(eq2 < 1e-10);
    }
    // polar, the paper's impedance
    let base = config("MultiPointImpedance.toml");
    let centre = [0.70, 0.30];
    let fp = [0.05, 0.4]; // N.m about the centre, N radial
    for mode in [ControlMode::Conventional, ControlMode::MultiPoint] {
        let mut cfg = base.clone();
        cfg.mode = mode;
        cfg.trajectory.end_effector = EndEffectorTrajectory::Hold;
        let mut sim = Sim::new(&cfg, &q0);
        let plant = std::cell::RefCell::new(Plant::new(&sim.ctrl));
        let loads = move |q: &DVector<f64>| {
            let (e, _) = plant_positions(&mut plant.borrow_mut(), q);
            let (dx, dy) = (e.x - centre[0], e.y - centre[1]);
            let r2 = dx * dx + dy * dy;
            let r = r2.sqrt();
            // F_cart = J_pᵀ F_polar
            let fx = -dy / r2 * fp[0] + dx / r * fp[1];
            let fy = dx / r2 * fp[0] + dy / r * fp[1];
            Loads {
                ee_wrench: [fx, fy, 0.0, 0.0, 0.0, 0.0],
                virtual_forces: vec![[0.0; 3]],
            }
        };
        let recs = sim.run(steps, &loads, &mut no_inputs());
        let imp = sim.ctrl.end_effector_impedance().clone();
        let tgt: Vec<Vec<f64>> = (0..2)
            .map(|a| {
                target_response(
                    imp.inertia[(a, a)],
                    imp.damping[(a, a)],
                    imp.stiffness[(a, a)],
                    &|_t| fp[a],
                    steps as f64 * 1e-3,
                    1e-3,
                )
            })
            .collect();
        // compare each axis relative to its own peak
        let mut rels = [0.0; 2];
        for a in 0..2 {
            let (r, _) = compare_axis(&recs, &tgt[a], a);
            rels[a] = r;
        }
        let eq2 =
            max_of(recs.iter().map(|r| r.eq2_residual)) / max_of(recs.iter().map(|r| r.eq2_scale));
        eprintln!(
            "polar {mode:?}: max error vs eq. 2: φ {:.2} %, r {:.2} % of peak (peaks {:.4} rad, {:.4} m); eq. 2 residual rel {eq2:.1e}",
            rels[0] * 100.0,
            rels[1] * 100.0,
            max_of(tgt[0].iter().map(|x| x.abs())),
            max_of(tgt[1].iter().map(|x| x.abs()))
        );
        assert!(rels[0] < 0.03 && rels[1] < 0.03, "{mode:?}: {rels:?}");
        assert!(eq2 < 1e-10);
    }
}

fn plant_positions(
    plant: &mut Plant,
    q: &DVector<f64>,
) -> (tandem::dynamics::Vec3, Vec<tandem::dynamics::Vec3>) {
    plant.positions(q)
}

fn compare_axis(recs: &[Record], tgt: &[f64], a: usize) -> (f64, f64) {
    let err = max_of(
        recs.iter()
            .enumerate()
            .map(|(i, r)| (r.dx[a] - tgt[i]).abs()),
    );
    let peak = max_of(tgt.iter().map(|x| x.abs()));
    (err / peak, peak)
}

/// The remaining end-effector tracking error of Section 5 comes from the zero-order hold of the
/// torque, not from the law: halving the control period halves it (first order).
#[test]
fn tracking_error_is_zero_order_hold() {
    let mut cfg = config("MultiPointImpedance.toml");
    let e1 = paper_run(&cfg, 3000);
    cfg.control_period = 0.0005;
    let e2 = paper_run(&cfg, 6000);
    eprintln!(
        "ee error max: Δt = 1 ms {:.3e} m, Δt = 0.5 ms {:.3e} m (ratio {:.2}); y-dev {:.2e} → {:.2e} m",
        e1.ee_err_max,
        e2.ee_err_max,
        e2.ee_err_max / e1.ee_err_max,
        e1.vp_y_dev_max,
        e2.vp_y_dev_max
    );
    assert!((0.4..0.6).contains(&(e2.ee_err_max / e1.ee_err_max)));
    assert!((0.4..0.6).contains(&(e2.vp_y_dev_max / e1.vp_y_dev_max)));
}
