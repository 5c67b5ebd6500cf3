//! Grasp matrix W (eq. 4), the load-distribution W†, V and V† (eqs. 5-6), and the closed-chain
//! mapping C (eq. 7) against finite differences.

use super::helpers::Rng;
use nalgebra::DMatrix;
use tandem::control::multi_arm::grasp::Grasp;
use tandem::control::multi_arm::orientation::Quaternion;
use tandem::control::multi_arm::trajectory::QuinticSegment;
use tandem::dynamics::spatial::{Vec3, Vec6};

fn random_grasp(rng: &mut Rng, n: usize, shares: bool) -> Grasp {
    let sticks: Vec<Vec3> = (0..n).map(|_| rng.vec3(0.5)).collect();
    let s: Vec<f64> = (0..n).map(|_| rng.uniform(0.2, 1.0)).collect();
    let mut g = Grasp::new(&sticks, if shares { Some(&s) } else { None }).unwrap();
    g.update(&rng.rotation());
    g
}

fn dense(g: &Grasp) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let n = g.num_arms();
    let mut w = DMatrix::zeros(6, 6 * n);
    let mut wp = DMatrix::zeros(6 * n, 6);
    let mut v = DMatrix::zeros(6 * n, 6 * (n - 1));
    let mut vp = DMatrix::zeros(6 * (n - 1), 6 * n);
    g.fill_w(&mut w);
    g.fill_w_pinv(&mut wp);
    g.fill_v(&mut v);
    g.fill_v_pinv(&mut vp);
    (w, wp, v, vp)
}

fn stack(h: &[Vec6]) -> DMatrix<f64> {
    DMatrix::from_iterator(6 * h.len(), 1, h.iter().flat_map(|x| x.iter().copied()))
}

/// W W† = I, W V = 0, V† V = I, rank V = 6N − 6, W†W + V V† = I (eq. 5), and a pure object
/// wrench produces no internal wrench: V V† W† h_e = 0, for N = 2, 3, 4 and random sticks.
#[test]
fn pseudo_inverse_and_null_space_properties() {
    let mut rng = Rng(4);
    for n in 2..=4 {
        let mut worst = [0.0f64; 6];
        for trial in 0..50 {
            let g = random_grasp(&mut rng, n, trial % 2 == 1);
            let (w, wp, v, vp) = dense(&g);
            let i6 = DMatrix::<f64>::identity(6, 6);
            let i6n = DMatrix::<f64>::identity(6 * n, 6 * n);
            let e = [
                (&w * &wp - &i6).abs().max(),
                (&w * &v).abs().max(),
                (&vp * &v - DMatrix::identity(6 * (n - 1), 6 * (n - 1)))
                    .abs()
                    .max(),
                (&wp * &w + &v * &vp - &i6n).abs().max(),
                0.0,
                0.0,
            ];
            let sv = v.clone().singular_values();
            let rank = sv.iter().filter(|s| **s > 1e-9 * sv.max()).count();
            assert_eq!(rank, 6 * (n - 1), "rank V");
            // zero internal wrench from a pure object wrench, dense and in the step's O(N) form
            let h_e = DMatrix::from_column_slice(
                6,
                1,
                rng.vec3(50.0)
                    .iter()
                    .chain(rng.vec3(10.0).iter())
                    .copied()
                    .collect::<Vec<_>>()
                    .as_slice(),
            );
            let h_m = &wp * &h_e;
            let internal_dense = (&v * &vp * &h_m).abs().max();
            let h_m_vec: Vec<Vec6> = (0..n)
                .map(|k| Vec6::from_iterator(h_m.rows(6 * k, 6).iter().copied()))
                .collect();
            let mut h_i = vec![Vec6::zeros(); n];
            let back = g.internal_wrenches(&h_m_vec, &mut h_i);
            let internal_fast = h_i.iter().map(|x| x.abs().max()).fold(0.0, f64::max);
            let mut e = e;
            e[4] = internal_dense / h_e.abs().max();
            e[5] = internal_fast / h_e.abs().max();
            assert!((back - Vec6::from_column_slice(h_e.as_slice())).abs().max() < 1e-12);
            for (k, x) in e.iter().enumerate() {
                worst[k] = worst[k].max(*x);
                assert!(*x < 1e-12, "N = {n}, check {k}: {x}");
            }
            // the fast forms agree with the dense matrices for a random h
            let h: Vec<Vec6> = (0..n)
                .map(|_| {
                    Vec6::from_iterator(rng.vec3(30.0).iter().chain(rng.vec3(5.0).iter()).copied())
                })
                .collect();
            let hs = stack(&h);
            let he_dense = &w * &hs;
            assert!(
                (g.object_wrench(&h) - Vec6::from_column_slice(he_dense.as_slice()))
                    .abs()
                    .max()
                    < 1e-12
            );
            g.internal_wrenches(&h, &mut h_i);
            let hi_dense = &v * &vp * &hs;
            assert!((stack(&h_i) - hi_dense).abs().max() < 1e-11);
            let mut coords = vec![Vec6::zeros(); n - 1];
            g.internal_coordinates(&h, &mut coords);
            assert!((stack(&coords) - &vp * &hs).abs().max() < 1e-12);
        }
        println!(
            "N = {n}: max |WW†−I| {:.1e}, |WV| {:.1e}, |V†V−I| {:.1e}, |W†W+VV†−I| {:.1e}, |VV†W†h_e|/|h_e| {:.1e} (dense) {:.1e} (step form)",
            worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]
        );
    }
}

/// The physical meaning of the chosen W†: a pure moment is carried by moments only and a pure
/// force by parallel forces in the load shares; the Moore–Penrose inverse instead produces
/// opposite forces (an internal load by this decomposition).
#[test]
fn load_distribution_is_non_squeezing_and_moore_penrose_is_not() {
    let sticks = [Vec3::new(0.3, 0.0, 0.0), Vec3::new(-0.3, 0.0, 0.0)];
    let g = Grasp::new(&sticks, None).unwrap();
    let mut h_m = [Vec6::zeros(); 2];
    let moment = Vec6::new(0.0, 0.0, 0.0, 0.0, 0.0, 4.0);
    g.motion_wrenches(&moment, &mut h_m);
    for h in &h_m {
        assert_eq!(
            h.fixed_rows::<3>(0).norm(),
            0.0,
            "no grasp force from a pure moment"
        );
        assert!((h[5] - 2.0).abs() < 1e-15);
    }
    let force = Vec6::new(0.0, 0.0, 19.62, 0.0, 0.0, 0.0);
    g.motion_wrenches(&force, &mut h_m);
    for h in &h_m {
        assert!((h.fixed_rows::<3>(0) - force.fixed_rows::<3>(0) * 0.5).norm() < 1e-15);
        assert_eq!(
            h.fixed_rows::<3>(3).norm(),
            0.0,
            "a force through the grasp centroid needs no wrist moment"
        );
    }
    // an asymmetric grasp with unequal shares: forces stay parallel and in the shares, and a
    // force through the object origin needs the moment −c × f split in the shares
    let ga = Grasp::new(
        &[
            Vec3::new(0.4, 0.1, 0.0),
            Vec3::new(-0.2, 0.0, 0.1),
            Vec3::new(0.0, -0.3, 0.0),
        ],
        Some(&[1.0, 2.0, 1.0]),
    )
    .unwrap();
    let mut h3 = [Vec6::zeros(); 3];
    ga.motion_wrenches(&force, &mut h3);
    let c = ga.centroid_world();
    for (k, h) in h3.iter().enumerate() {
        let share = ga.share(k);
        assert!((h.fixed_rows::<3>(0) - force.fixed_rows::<3>(0) * share).norm() < 1e-14);
        assert!(
            (h.fixed_rows::<3>(3) - (-c.cross(&force.fixed_rows::<3>(0).into_owned())) * share)
                .norm()
                < 1e-14
        );
    }
    assert!((ga.object_wrench(&h3) - force).norm() < 1e-13);
    // Moore–Penrose W⁺ = Wᵀ(WWᵀ)⁻¹ for the same pure moment
    let mut w = DMatrix::zeros(6, 12);
    g.fill_w(&mut w);
    let mp = w.transpose() * (&w * w.transpose()).try_inverse().unwrap();
    let h = &mp * DMatrix::from_column_slice(6, 1, moment.as_slice());
    let f1 = Vec3::new(h[0], h[1], h[2]);
    let f2 = Vec3::new(h[6], h[7], h[8]);
    assert!(
        f1.norm() > 0.1 && (f1 + f2).norm() < 1e-12,
        "MP carries the moment partly by a force couple: {f1:?}, {f2:?}"
    );
    let hv = [
        Vec6::from_iterator(h.rows(0, 6).iter().copied()),
        Vec6::from_iterator(h.rows(6, 6).iter().copied()),
    ];
    let mut h_i = [Vec6::zeros(); 2];
    g.internal_wrenches(&hv, &mut h_i);
    let internal = h_i[0].fixed_rows::<3>(0).norm();
    println!(
        "pure 4 N.m moment, sticks ±0.3 m: Moore–Penrose grasp force {:.3} N each (internal), load distribution 0 N",
        f1.norm()
    );
    assert!(internal > 0.1);
    // a beam held symmetrically by vertical forces only (the compliant equilibrium under its
    // weight) is free of internal load
    let hold = [
        Vec6::new(0.0, 0.0, 9.81, 0.0, 0.0, 0.0),
        Vec6::new(0.0, 0.0, 9.81, 0.0, 0.0, 0.0),
    ];
    g.internal_wrenches(&hold, &mut h_i);
    assert!(h_i[0].norm() < 1e-15 && h_i[1].norm() < 1e-15);
    // a pure squeeze along the sticks is entirely internal
    let squeeze = [
        Vec6::new(-10.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        Vec6::new(10.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    ];
    let h_e = g.internal_wrenches(&squeeze, &mut h_i);
    assert!(h_e.norm() < 1e-15);
    assert!((h_i[0] - squeeze[0]).norm() < 1e-15 && (h_i[1] - squeeze[1]).norm() < 1e-15);
}

#[test]
fn grasp_rejects_bad_sticks_and_shares() {
    assert!(
        Grasp::new(&[Vec3::zeros()], None)
            .unwrap_err()
            .contains("must be >= 2")
    );
    let e = Grasp::new(&[Vec3::zeros(), Vec3::new(f64::NAN, 0.0, 0.0)], None).unwrap_err();
    assert!(e.contains("arms[1].stick"), "{e}");
    let e = Grasp::new(&[Vec3::zeros(), Vec3::x()], Some(&[1.0, -1.0])).unwrap_err();
    assert!(e.contains("load_shares[1] = -1"), "{e}");
    // W of eq. (4) has an identity block per arm: full rank even for coincident sticks
    let g = Grasp::new(&[Vec3::zeros(), Vec3::zeros(), Vec3::zeros()], None).unwrap();
    assert!(g.rank_ratio() > 0.1);
}

/// C (eq. 7) against central finite differences of the mapped pose along a smooth object motion.
#[test]
fn closed_chain_mapping_against_finite_differences() {
    let mut rng = Rng(7);
    let sticks: Vec<Vec3> = (0..3).map(|_| rng.vec3(0.4)).collect();
    let g = Grasp::new(&sticks, None).unwrap();
    let seg = QuinticSegment::new(
        Vec3::new(0.5, 0.1, 0.4),
        Quaternion::from_rpy([0.2, -0.3, 0.4]),
        Vec3::new(0.7, -0.2, 0.6),
        Quaternion::from_rpy([1.0, 0.5, -1.0]),
        2.0,
    );
    let map = |k: usize, t: f64| {
        let m = seg.evaluate(t);
        g.closed_chain(k, &m, &m.quat.to_rotation_matrix())
    };
    let h = 1e-5;
    let mut worst = [0.0f64; 4];
    for k in 0..3 {
        for i in 1..20 {
            let t = 0.1 * i as f64;
            let (m0, mp, mm) = (map(k, t), map(k, t + h), map(k, t - h));
            let obj = seg.evaluate(t);
            // pose: p_k = p_e − R_e ᵉs_k, R_k = R_e
            let pk = obj.pos - obj.quat.to_rotation_matrix() * sticks[k];
            assert!((m0.pos - pk).norm() < 1e-15);
            let v_fd = (mp.pos - mm.pos) / (2.0 * h);
            let a_fd = (mp.pos - m0.pos * 2.0 + mm.pos) / (h * h);
            let w_fd = {
                let dr = mp.quat.to_rotation_matrix() * mm.quat.to_rotation_matrix().transpose();
                Quaternion::from_rotation_matrix(&dr).to_rotation_vector() / (2.0 * h)
            };
            let dw_fd = (mp.ang_vel - mm.ang_vel) / (2.0 * h);
            let e = [
                (v_fd - m0.lin_vel).norm(),
                (a_fd - m0.lin_acc).norm(),
                (w_fd - m0.ang_vel).norm(),
                (dw_fd - m0.ang_acc).norm(),
            ];
            for j in 0..4 {
                worst[j] = worst[j].max(e[j]);
            }
        }
    }
    println!(
        "C vs finite differences: |ṗ| {:.1e}, |p̈| {:.1e}, |ω| {:.1e}, |ω̇| {:.1e}",
        worst[0], worst[1], worst[2], worst[3]
    );
    assert!(worst[0] < 1e-8 && worst[2] < 1e-8 && worst[3] < 1e-7);
    assert!(
        worst[1] < 2e-4,
        "second difference is roundoff-limited at h = 1e-5"
    );
}
