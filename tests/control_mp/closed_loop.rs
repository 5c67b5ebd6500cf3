//! Closed loop on the dynamics core: the paper's Section 5 run under both modes and every
//! acceleration source, and the response to a constant end-effector force (eq. 2).

use super::common::*;
use nalgebra::DVector;
use std::f64::consts::PI;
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
    pub max_tau: f64,
    pub stable: bool,
}

pub fn paper_run(cfg: &MultiPointConfig, steps: usize) -> PaperRun {
    let q0 = cfg.initial_posture.clone().unwrap();
    let mut sim = Sim::new(cfg, &q0);
    let (centre, radius) = match (&cfg.task, &cfg.trajectory.end_effector) {
        (TaskConfig::Polar { centre }, EndEffectorTrajectory::PaperCircle { radius, .. }) => (*centre, *radius),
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
        let target = [centre[0] + xd[1] * xd[0].cos(), centre[1] + xd[1] * xd[0].sin()];
        errs.push(((r.ee_pos.x - target[0]).powi(2) + (r.ee_pos.y - target[1]).powi(2)).sqrt());
        xmin = xmin.min(r.vp_pos[0].x);
        xmax = xmax.max(r.vp_pos[0].x);
        if !classes.contains(&r.rank_class) {
            classes.push(r.rank_class);
        }
        stable &= r.tau.iter().all(|t| t.is_finite()) && !r.saturated && r.fault == FaultCode::None;
    }
    PaperRun {
        ee_err_max: max_of(errs.iter().copied()),
        ee_err_rms: rms_of(errs.iter().copied()),
        vp_y_dev_max: max_of(recs.iter().map(|r| (r.vp_pos[0].y - y0).abs())),
        vp_x_range: xmax - xmin,
        eq2_rel_max: max_of(recs.iter().map(|r| r.eq2_residual / r.eq2_scale.max(1e-12))),
        eq18_rel_max: max_of(recs.iter().map(|r| r.eq18_residual / r.eq18_scale.max(1e-12))),
        classes,
        max_tau: max_of(recs.iter().flat_map(|r| r.tau.iter().map(|t| t.abs()).collect::<Vec<_>>())),
        stable,
    }
}

#[test]
fn explore_paper_run() {
    let base = config("MultiPointImpedance.toml");
    for (name, mode, src) in [
        ("conventional", ControlMode::Conventional, AccelerationSource::Model),
        ("multi/model", ControlMode::MultiPoint, AccelerationSource::Model),
        ("multi/input", ControlMode::MultiPoint, AccelerationSource::Input),
        ("multi/filt100", ControlMode::MultiPoint, AccelerationSource::Filtered { cutoff_hz: 100.0 }),
        ("multi/filt30", ControlMode::MultiPoint, AccelerationSource::Filtered { cutoff_hz: 30.0 }),
    ] {
        let mut cfg = base.clone();
        cfg.mode = mode;
        cfg.acceleration_source = src;
        let r = paper_run(&cfg, 3000);
        eprintln!("{name}: {r:?}");
    }
    let _ = (PI, DVector::<f64>::zeros(1));
}

#[test]
fn explore_eq18() {
    let cfg = config("MultiPointImpedance.toml");
    let q0 = cfg.initial_posture.clone().unwrap();
    let mut sim = Sim::new(&cfg, &q0);
    let recs = sim.run(3000, &no_loads(1), &mut no_inputs());
    let mut worst = (0.0, 0usize);
    for (i, r) in recs.iter().enumerate() {
        let rel = r.eq18_residual / r.eq18_scale.max(1e-12);
        if rel > worst.0 { worst = (rel, i); }
    }
    let r = &recs[worst.1];
    eprintln!("worst step {} rel {} abs {} scale {} eq14 {} {}", worst.1, worst.0, r.eq18_residual, r.eq18_scale, r.eq14_residual, r.eq14_scale);
    eprintln!("null ratios {:?}", sim.ctrl.terms().null_inertia_ratios.as_slice());
    for i in [0usize, 1, 2, 10, 100, 1000, 2000] { let r=&recs[i]; eprintln!("{i}: {} {} {} {}", r.eq18_residual, r.eq18_scale, r.eq14_residual, r.eq14_scale); }
}
