//! The four virtual-arm cases of the paper's Fig. 3 on the six-joint planar arm (m = 6, l = 2):
//! Theorem 1's classification and the behaviour it predicts, measured through the residuals of
//! eq. 2 (end effector), eq. 14 (virtual impedance) and eq. 18 (what the law imposes).

use super::common::*;
use nalgebra::{DMatrix, DVector};
use tandem::control::multi_point::*;

const Q0: [f64; 6] = [0.4, 0.5, -0.4, 0.6, -0.5, 0.4];

fn case(points: &[(&str, &str, [f64; 3])]) -> MultiPointConfig {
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
        "",
    )
}

struct CaseResult {
    classes: Vec<RankClass>,
    eq2: f64,
    eq14: f64,
    eq18: f64,
    theorem1_full_column_rank: bool,
    stable: bool,
}

fn run_case(cfg: &MultiPointConfig, n_points: usize) -> CaseResult {
    let mut sim = Sim::new(cfg, &Q0);
    // a constant push on the first virtual point and on the end effector
    let loads = move |_q: &DVector<f64>| {
        let mut v = vec![[0.0; 3]; n_points];
        v[0] = [1.0, -0.6, 0.0];
        Loads {
            ee_wrench: [0.5, 0.3, 0.0, 0.0, 0.0, 0.0],
            virtual_forces: v,
        }
    };
    let recs = sim.run(600, &loads, &mut no_inputs());
    let mut classes = vec![];
    for r in &recs {
        if !classes.contains(&r.rank_class) {
            classes.push(r.rank_class);
        }
    }
    // Theorem 1 independently: column rank of (I − Jᵀ J̄ᵀ) J_vᵀ (nalgebra SVD, N from LU inverses)
    let t = sim.ctrl.terms();
    let minv = t.mass_matrix.clone().try_inverse().unwrap();
    let j = &t.jacobian;
    let lam = (j * &minv * j.transpose()).try_inverse().unwrap();
    let n = DMatrix::identity(6, 6) - j.transpose() * (&minv * j.transpose() * lam).transpose();
    let njv = n * t.jv.transpose();
    let sv = njv.clone().svd(false, false).singular_values;
    let full = sv.iter().filter(|s| **s > 1e-9 * sv.max()).count() == njv.ncols();
    let rel = |f: &dyn Fn(&Record) -> (f64, f64)| {
        max_of(recs.iter().map(|r| f(r).0)) / max_of(recs.iter().map(|r| f(r).1)).max(1e-300)
    };
    CaseResult {
        classes,
        eq2: rel(&|r| (r.eq2_residual, r.eq2_scale)),
        eq14: rel(&|r| (r.eq14_residual, r.eq14_scale)),
        eq18: rel(&|r| (r.eq18_residual, r.eq18_scale)),
        theorem1_full_column_rank: full,
        stable: recs
            .iter()
            .all(|r| !r.saturated && r.fault == FaultCode::None)
            && sim.dq.amax() < 1.0,
    }
}

#[test]
fn fig3_four_cases() {
    let cases: [(&str, Vec<(&str, &str, [f64; 3])>, RankClass, bool); 4] = [
        (
            "(a) redundant: joint 3",
            vec![("j3", "link3", [0.0; 3])],
            RankClass::Redundant,
            true,
        ),
        (
            "(b) non-singular: joints 3, 5",
            vec![("j3", "link3", [0.0; 3]), ("j5", "link5", [0.0; 3])],
            RankClass::NonSingular,
            true,
        ),
        (
            "(c) over-constrained: joints 2, 4, 5",
            vec![
                ("j2", "link2", [0.0; 3]),
                ("j4", "link4", [0.0; 3]),
                ("j5", "link5", [0.0; 3]),
            ],
            RankClass::OverConstrained,
            false,
        ),
        (
            "(d) singular: a point on link 6 (the end effector's link)",
            vec![("p6", "link6", [0.15, 0.0, 0.0])],
            RankClass::Singular,
            false,
        ),
    ];
    for (name, points, class, exact) in cases {
        let r = run_case(&case(&points), points.len());
        eprintln!(
            "{name}: classes {:?}, eq. 2 rel {:.1e}, eq. 14 rel {:.1e}, eq. 18 rel {:.1e}, (I−JᵀJ̄ᵀ)J_vᵀ full column rank {}, stable {}",
            r.classes, r.eq2, r.eq14, r.eq18, r.theorem1_full_column_rank, r.stable
        );
        assert_eq!(r.classes, vec![class], "{name}");
        assert!(r.stable, "{name}");
        // end-effector impedance exact in all four cases
        assert!(r.eq2 < 1e-10, "{name}: eq. 2 residual {}", r.eq2);
        // the law imposes eq. 18 in all four cases
        assert!(r.eq18 < 1e-9, "{name}: eq. 18 residual {}", r.eq18);
        // Theorem 1: full column rank of N J_vᵀ iff J_c full row rank
        assert_eq!(r.theorem1_full_column_rank, exact, "{name}");
        if exact {
            assert!(
                r.eq14 < 1e-9,
                "{name}: virtual impedance should be exact, residual {}",
                r.eq14
            );
        } else {
            assert!(
                r.eq14 > 1e-3,
                "{name}: virtual impedance cannot be exact, residual {}",
                r.eq14
            );
        }
    }
}

/// A change of class is returned as an event, once: zeroing a point's impedance at run time
/// removes its rows from J_c, restoring it brings them back; an instantaneous singular posture
/// (links 4-6 aligned, a joint-4 point held in x, y) is classified singular.
#[test]
fn rank_class_changes_are_reported() {
    let cfg = case(&[("j3", "link3", [0.0; 3]), ("j5", "link5", [0.0; 3])]);
    let mut ctrl = controller(&cfg);
    let mut inp = Inputs::new(&ctrl);
    let mut out = Outputs::new(&ctrl);
    inp.q.copy_from_slice(&Q0);
    let mut seen = vec![];
    let step = |ctrl: &mut MultiPointController,
                inp: &Inputs,
                out: &mut Outputs,
                seen: &mut Vec<ControllerEvent>| {
        ctrl.step(inp, out);
        seen.extend(out.events.iter().copied());
        out.rank_class
    };
    assert_eq!(
        step(&mut ctrl, &inp, &mut out, &mut seen),
        RankClass::NonSingular
    );
    assert_eq!(
        step(&mut ctrl, &inp, &mut out, &mut seen),
        RankClass::NonSingular
    );
    let old = ctrl.virtual_impedance(1).unwrap().clone();
    let zero = Impedance {
        inertia: DMatrix::zeros(2, 2),
        damping: DMatrix::zeros(2, 2),
        stiffness: DMatrix::zeros(2, 2),
    };
    ctrl.set_virtual_impedance(1, &zero).unwrap();
    assert_eq!(
        step(&mut ctrl, &inp, &mut out, &mut seen),
        RankClass::Redundant
    );
    assert_eq!(
        step(&mut ctrl, &inp, &mut out, &mut seen),
        RankClass::Redundant
    );
    ctrl.set_virtual_impedance(1, &old).unwrap();
    assert_eq!(
        step(&mut ctrl, &inp, &mut out, &mut seen),
        RankClass::NonSingular
    );
    assert_eq!(
        seen,
        vec![
            ControllerEvent::RankClassChanged {
                from: RankClass::NonSingular,
                to: RankClass::Redundant
            },
            ControllerEvent::RankClassChanged {
                from: RankClass::Redundant,
                to: RankClass::NonSingular
            },
        ]
    );
    // links 4, 5, 6 aligned (q5 = q6 = 0): the tip's velocity along that line equals joint 4's, so the rows of a
    // joint-4 point and of J are dependent
    let cfg = case(&[("j4", "link4", [0.0; 3])]);
    let mut ctrl = controller(&cfg);
    let mut inp = Inputs::new(&ctrl);
    let mut out = Outputs::new(&ctrl);
    inp.q.copy_from_slice(&[0.4, 0.5, -0.4, 0.0, 0.0, 0.0]);
    ctrl.step(&inp, &mut out);
    let sv = ctrl.terms().jc_singular_values.clone();
    eprintln!(
        "aligned links 4-6: class {:?}, rank {} of {} rows, σ {:?}",
        out.rank_class,
        out.jc_rank,
        out.jc_rows,
        &sv.as_slice()[..4]
    );
    assert_eq!(out.rank_class, RankClass::Singular);
    inp.q.copy_from_slice(&[0.4, 0.5, -0.4, 0.0, 0.3, 0.0]);
    ctrl.step(&inp, &mut out);
    assert_eq!(out.rank_class, RankClass::Redundant);
    assert!(out.events.iter().any(|e| *e
        == ControllerEvent::RankClassChanged {
            from: RankClass::Singular,
            to: RankClass::Redundant
        }));
}
