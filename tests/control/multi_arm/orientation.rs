//! Unit quaternions of the appendix and the rotational stiffness of eqs. (16)-(18).

use super::helpers::Rng;
use tandem::control::multi_arm::orientation::{
    Quaternion, atan_over_arg, e_matrix, elastic_moment, equivalent_stiffness, propagation_rate,
    stiffness_from_principal,
};
use tandem::dynamics::spatial::{Mat3, Vec3, rotation_about_axis, skew};

fn max_abs(m: &Mat3) -> f64 {
    m.abs().max()
}

/// Eq. (18): a rotation ϑ about the i-th eigen-axis gives K'ε = γᵢ sin ϑ uᵢ, at large angles too.
#[test]
fn eq18_elastic_moment_about_eigen_axes_at_large_angles() {
    let mut rng = Rng(18);
    let mut worst = 0.0f64;
    for _ in 0..20 {
        let u = rng.rotation();
        let gammas = [
            rng.uniform(1.0, 50.0),
            rng.uniform(50.0, 200.0),
            rng.uniform(200.0, 1000.0),
        ];
        let k = stiffness_from_principal(&gammas, &u).unwrap();
        for i in 0..3 {
            let axis: Vec3 = u.column(i).into();
            for &theta in &[1e-3, 0.3, 1.0, 1.5, 2.0, 2.5, 3.0, -1.2, -2.9] {
                let q_dr = Quaternion::from_axis_angle(&axis, theta);
                let moment = elastic_moment(&q_dr, &k);
                let expected = axis * (gammas[i] * f64::sin(theta));
                let err = (moment - expected).norm() / gammas[i];
                worst = worst.max(err);
                assert!(
                    err < 1e-13,
                    "axis {i}, theta {theta}: K'eps = {moment:?}, expected {expected:?}"
                );
                // the moment is about the same axis (eq. 18's "elastic moment about u_i")
                assert!(moment.cross(&axis).norm() < 1e-12 * gammas[i]);
            }
        }
    }
    println!(
        "eq. 18: max |K'eps - gamma sin(theta) u| / gamma = {worst:.2e} over 20 random K, 9 angles up to 3 rad"
    );
}

/// Eq. (16) against finite differences. K' = 2(ηI + S(ε))K is the secant stiffness of the
/// elastic moment m = K'ε: (i) m is the gradient of the potential U = 2εᵀKε under a small rotation
/// δ of the displacement, Q(δ) = exp(δ) * Q_dr (central differences, so the sign and the
/// placement of S(ε) are checked, not retyped); (ii) the tangent ∂m/∂ε by central differences is
/// K' itself at the identity; (iii) K' applied to ε is the moment of eq. (18), at random
/// orientations, both signs of η, and anisotropic K.
#[test]
fn eq16_equivalent_stiffness_against_finite_differences() {
    let mut rng = Rng(16);
    let h = 1e-5;
    let potential = |q: &Quaternion, k: &Mat3| 2.0 * q.eps.dot(&(k * q.eps));
    let (mut worst_grad, mut worst_tangent) = (0.0f64, 0.0f64);
    for _ in 0..50 {
        let k = stiffness_from_principal(
            &[
                rng.uniform(1.0, 9.0),
                rng.uniform(10.0, 90.0),
                rng.uniform(100.0, 900.0),
            ],
            &rng.rotation(),
        )
        .unwrap();
        let q = rng.quaternion();
        let kp = equivalent_stiffness(&q, &k);
        let m = elastic_moment(&q, &k);
        assert!((kp * q.eps - m).norm() <= 1e-13 * m.norm());
        // (i) m_i = ∂U/∂δ_i, central differences
        let grad = Vec3::from_fn(|i, _| {
            let d = Vec3::ith(i, h);
            let up = potential(&Quaternion::from_rotation_vector(&d).mul(&q), &k);
            let down = potential(&Quaternion::from_rotation_vector(&-d).mul(&q), &k);
            (up - down) / (2.0 * h)
        });
        worst_grad = worst_grad.max((grad - m).norm() / m.norm());
        // (ii) at the identity, ∂m/∂ε from rotations by ±h about each axis (ε = sin(h/2) eᵢ)
        let id_k = equivalent_stiffness(&Quaternion::IDENTITY, &k);
        for i in 0..3 {
            let (up, down) = (
                elastic_moment(&Quaternion::from_rotation_vector(&Vec3::ith(i, h)), &k),
                elastic_moment(&Quaternion::from_rotation_vector(&Vec3::ith(i, -h)), &k),
            );
            let column = (up - down) / (2.0 * (0.5 * h).sin());
            worst_tangent =
                worst_tangent.max((column - id_k.column(i)).norm() / id_k.column(i).norm());
        }
    }
    println!(
        "eq. 16 vs central differences: moment vs potential gradient {worst_grad:.1e}, tangent at identity {worst_tangent:.1e} (relative)"
    );
    assert!(worst_grad < 1e-6 && worst_tangent < 1e-6);
}

/// `short_way` picks η ≥ 0 and gives bitwise the same quaternion for Q and −Q, also at η = ±0.
#[test]
fn short_way_is_sign_independent() {
    let mut rng = Rng(161);
    for n in 0..200 {
        let mut q = rng.quaternion();
        if n % 4 == 0 {
            q = Quaternion::new(if n % 8 == 0 { 0.0 } else { -0.0 }, rng.unit_vec3());
        }
        if n % 16 == 0 {
            q = Quaternion::new(0.0, Vec3::new(0.0, -0.6, 0.8));
        }
        let (a, b) = (q.short_way(), q.negated().short_way());
        let bits = |q: &Quaternion| [q.eta, q.eps.x, q.eps.y, q.eps.z].map(f64::to_bits);
        assert_eq!(bits(&a), bits(&b), "{q:?}");
        assert!(a.eta >= 0.0 && (a == q || a == q.negated()));
    }
}

#[test]
fn principal_axes_are_validated() {
    let ok = stiffness_from_principal(&[1.0, 2.0, 3.0], &Mat3::identity()).unwrap();
    assert_eq!(ok, Mat3::from_diagonal(&Vec3::new(1.0, 2.0, 3.0)));
    let skewed = Mat3::new(1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    let e = stiffness_from_principal(&[1.0, 2.0, 3.0], &skewed).unwrap_err();
    assert!(e.contains("not orthonormal"), "{e}");
    let e = stiffness_from_principal(&[1.0, 0.0, 3.0], &Mat3::identity()).unwrap_err();
    assert!(e.contains("principal value 1 = 0"), "{e}");
    let e = stiffness_from_principal(&[1.0, f64::NAN, 3.0], &Mat3::identity()).unwrap_err();
    assert!(e.contains("principal value 1"), "{e}");
}

#[test]
fn quaternion_product_algebra() {
    let mut rng = Rng(1);
    let mut worst_assoc = 0.0f64;
    for _ in 0..200 {
        let (a, b, c) = (rng.quaternion(), rng.quaternion(), rng.quaternion());
        // associativity
        let l = a.mul(&b).mul(&c);
        let r = a.mul(&b.mul(&c));
        let d = (l.eta - r.eta).abs().max((l.eps - r.eps).abs().max());
        worst_assoc = worst_assoc.max(d);
        assert!(d < 1e-15 * 8.0);
        // R(a*b) = R(a) R(b): the product composes rotations
        assert!(
            max_abs(
                &(a.mul(&b).to_rotation_matrix() - a.to_rotation_matrix() * b.to_rotation_matrix())
            ) < 1e-14
        );
        // inverse
        let i = a.mul(&a.inverse());
        assert!((i.eta - 1.0).abs() < 1e-15 && i.eps.norm() < 1e-15);
        // eqs. (34)-(35): Q21 = Q1^-1 * Q2, and it describes R1ᵀ R2 (eq. 33)
        let q21 = a.relative_to_self(&b);
        let via_product = a.inverse().mul(&b);
        assert!(
            (q21.eta - via_product.eta).abs() < 1e-15 && (q21.eps - via_product.eps).norm() < 1e-15
        );
        assert!(
            max_abs(
                &(q21.to_rotation_matrix()
                    - a.to_rotation_matrix().transpose() * b.to_rotation_matrix())
            ) < 1e-14
        );
        // ¹ε₂₁ = ²ε₂₁: the vector part is the same in both frames (it is the rotation axis)
        assert!((q21.to_rotation_matrix() * q21.eps - q21.eps).norm() < 1e-15);
    }
    println!("associativity: max deviation {worst_assoc:.1e}");
}

/// Eq. (30) and its robust inverse, also next to 180° where η → 0.
#[test]
fn rotation_matrix_round_trip() {
    let mut rng = Rng(30);
    let mut worst = 0.0f64;
    for i in 0..2000 {
        let q = if i % 4 == 0 {
            // near 180°
            Quaternion::from_axis_angle(
                &rng.unit_vec3(),
                std::f64::consts::PI - rng.uniform(0.0, 1e-6),
            )
        } else {
            rng.quaternion()
        };
        let r = q.to_rotation_matrix();
        assert!(max_abs(&(r.transpose() * r - Mat3::identity())) < 1e-14);
        assert!((r.determinant() - 1.0).abs() < 1e-14);
        let back = Quaternion::from_rotation_matrix(&r);
        assert!(back.eta >= 0.0);
        let back = back.aligned_with(&q);
        let d = (back.eta - q.eta).abs().max((back.eps - q.eps).abs().max());
        worst = worst.max(d);
        assert!(d < 1e-14, "{q:?} -> {back:?}");
        // agrees with Rodrigues' formula of the dynamics module
        let phi = q.to_rotation_vector();
        let angle = phi.norm();
        if angle > 1e-9 {
            assert!(max_abs(&(rotation_about_axis(&(phi / angle), angle) - r)) < 1e-14);
        }
    }
    println!(
        "R -> Q -> R round trip: max quaternion error {worst:.1e} (2000 rotations, 500 within 1e-6 rad of 180 deg)"
    );
}

/// Eqs. (31)-(32): the time derivative of Q(t) equals ½ [−εᵀω; E(η, ε) ω] for a base-frame ω.
#[test]
fn propagation_rule_matches_the_derivative() {
    let mut rng = Rng(31);
    for _ in 0..100 {
        let q0 = rng.quaternion();
        let omega = rng.vec3(2.0);
        // Q(t) = exp(ω t) * Q0 has the constant base-frame angular velocity ω
        let h = 1e-6;
        let qp = q0.integrate_world(&omega, h);
        let qm = q0.integrate_world(&omega, -h);
        let fd_eta = (qp.eta - qm.eta) / (2.0 * h);
        let fd_eps = (qp.eps - qm.eps) / (2.0 * h);
        let rate = propagation_rate(&q0, &omega);
        assert!((fd_eta - rate.eta).abs() < 1e-9, "{fd_eta} vs {}", rate.eta);
        assert!((fd_eps - rate.eps).norm() < 1e-9);
        assert!((e_matrix(&q0) - (Mat3::identity() * q0.eta - skew(&q0.eps))).norm() == 0.0);
        // and Ṙ = S(ω) R (appendix)
        let r_dot = (qp.to_rotation_matrix() - qm.to_rotation_matrix()) / (2.0 * h);
        assert!(max_abs(&(r_dot - skew(&omega) * q0.to_rotation_matrix())) < 1e-8);
        // body-frame integration is the same motion with ᵇω = Rᵀ ω
        let wb = q0.to_rotation_matrix().transpose() * omega;
        let qb = q0.integrate_body(&wb, 0.37);
        let qw = q0.integrate_world(&omega, 0.37);
        assert!((qb.eta - qw.eta).abs() < 1e-14 && (qb.eps - qw.eps).norm() < 1e-14);
    }
}

/// Eq. (31) integrated step by step with the exponential map follows a rotation matrix
/// integrated by RK4 from Ṙ = S(ω(t)) R with a time-varying ω(t).
#[test]
fn propagation_against_numerically_integrated_rotation() {
    let omega = |t: f64| {
        Vec3::new(
            1.5 * (2.0 * t).sin(),
            0.8 + 0.5 * t.cos(),
            -1.2 * (0.7 * t).cos(),
        )
    };
    let q0 = Quaternion::from_rpy([0.3, -0.4, 1.1]);
    let t_end = 5.0;
    // reference: RK4 on R with a fine step
    let mut r = q0.to_rotation_matrix();
    let hf = 1e-4;
    let f = |t: f64, r: &Mat3| skew(&omega(t)) * r;
    let steps = (t_end / hf) as usize;
    for i in 0..steps {
        let t = i as f64 * hf;
        let k1 = f(t, &r);
        let k2 = f(t + hf / 2.0, &(r + k1 * (hf / 2.0)));
        let k3 = f(t + hf / 2.0, &(r + k2 * (hf / 2.0)));
        let k4 = f(t + hf, &(r + k3 * hf));
        r += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (hf / 6.0);
    }
    // quaternion: exact exponential over each step with the midpoint ω, renormalised
    let mut errors = Vec::new();
    for &h in &[1e-2, 1e-3] {
        let mut q = q0;
        let n = (t_end / h).round() as usize;
        for i in 0..n {
            q = q.integrate_world(&omega((i as f64 + 0.5) * h), h);
        }
        let e = max_abs(&(q.to_rotation_matrix() - r));
        assert!((q.norm() - 1.0).abs() < 1e-14);
        errors.push(e);
    }
    println!(
        "propagation vs RK4 rotation after 5 s: max |R_q - R_rk4| = {:.2e} (h=10 ms), {:.2e} (h=1 ms)",
        errors[0], errors[1]
    );
    assert!(errors[1] < 1e-6, "{errors:?}");
    // second order: 10x smaller step, ~100x smaller error
    assert!(errors[0] / errors[1] > 50.0, "{errors:?}");
}

/// Sign continuity: a rotation sampled from 0 to 300° through rotation matrices (whose inverse
/// returns η ≥ 0 and so flips at 180°) stays continuous once aligned with the previous sample.
#[test]
fn sign_continuity_through_180_degrees() {
    let axis = Vec3::new(1.0, -2.0, 0.5).normalize();
    let mut prev = Quaternion::IDENTITY;
    let mut flips_raw = 0;
    let mut prev_raw = Quaternion::IDENTITY;
    let n = 3000;
    for i in 1..=n {
        let theta = 300f64.to_radians() * i as f64 / n as f64;
        let raw = Quaternion::from_rotation_matrix(&rotation_about_axis(&axis, theta));
        if raw.dot(&prev_raw) < 0.0 {
            flips_raw += 1;
        }
        prev_raw = raw;
        let q = raw.aligned_with(&prev);
        assert!(q.dot(&prev) > 0.99, "jump at {theta}");
        // equals the continuous exp(θ/2 u) exactly (same sign as the start)
        let exact = Quaternion::from_axis_angle(&axis, theta);
        assert!(
            (q.eta - exact.eta).abs() < 1e-12 && (q.eps - exact.eps).norm() < 1e-12,
            "at {theta}"
        );
        prev = q;
    }
    assert_eq!(
        flips_raw, 1,
        "the raw extraction flips once, at 180 degrees"
    );
    assert!(
        prev.eta < 0.0,
        "past 180 degrees the continuous quaternion has η < 0"
    );
}

#[test]
fn exponential_and_logarithm() {
    let mut rng = Rng(7);
    for _ in 0..500 {
        let phi = rng.unit_vec3() * rng.uniform(0.0, 3.1);
        let q = Quaternion::from_rotation_vector(&phi);
        assert!((q.norm() - 1.0).abs() < 1e-15);
        assert!((q.to_rotation_vector() - phi).norm() < 1e-13);
    }
    // tiny angles use the series without loss
    let phi = Vec3::new(1e-9, -2e-9, 3e-10);
    assert!((Quaternion::from_rotation_vector(&phi).to_rotation_vector() - phi).norm() < 1e-24);
    // η < 0 keeps the long way round (no folding), as the impedance integration requires
    let q = Quaternion::from_axis_angle(&Vec3::z(), 4.0);
    assert!((q.to_rotation_vector() - Vec3::z() * 4.0).norm() < 1e-13);
    assert!((q.angle() - (2.0 * std::f64::consts::PI - 4.0)).abs() < 1e-13);
}

/// The small-angle series of the logarithm and of the angle (|ε| ≤ η/16) agree with the atan2
/// forms to a few ulps, on both sides of the switch, for unit and non-unit quaternions and both
/// signs; the series itself against `f64::atan` up to its bound.
#[test]
fn small_angle_logarithm_series_matches_atan2() {
    let ulp = f64::EPSILON;
    let mut worst_t = 0.0f64;
    for i in 0..=2000 {
        let x = (1.0 / 16.0) * i as f64 / 2000.0;
        if x == 0.0 {
            assert_eq!(atan_over_arg(0.0), 1.0);
            continue;
        }
        let rel = (atan_over_arg(x * x) - x.atan() / x).abs();
        worst_t = worst_t.max(rel);
        assert!(rel <= 2.0 * ulp, "x = {x}: series off by {rel:e}");
    }
    let mut rng = Rng(29);
    let (mut worst_v, mut worst_a) = (0.0f64, 0.0f64);
    for i in 0..4000 {
        // half angles from 1e-12 to twice the switch (tan(ϑ/2) = 1/16 at ϑ ≈ 0.1247 rad)
        let theta = if i % 4 == 0 {
            10f64.powf(rng.uniform(-12.0, -1.0))
        } else {
            rng.uniform(0.0, 0.25)
        };
        let scale = if i % 3 == 0 {
            rng.uniform(0.5, 2.0)
        } else {
            1.0
        };
        // η < 0 only where |ε| ≥ 1e-8 (below, the logarithm keeps its η → −1 limit 2ε/η)
        let sign = if i % 5 == 0 && theta > 1e-6 {
            -1.0
        } else {
            1.0
        };
        let q0 = Quaternion::from_axis_angle(&rng.unit_vec3(), theta);
        let q = Quaternion::new(q0.eta * scale * sign, q0.eps * scale * sign);
        let s = q.eps.norm();
        let v_ref = q.eps * (2.0 * s.atan2(q.eta) / s);
        let dv = (q.to_rotation_vector() - v_ref).norm() / v_ref.norm();
        worst_v = worst_v.max(dv);
        assert!(
            dv <= 4.0 * ulp,
            "theta {theta}, scale {scale}, sign {sign}: log off by {dv:e}"
        );
        let a_ref = 2.0 * s.atan2(q.eta.abs());
        let da = (q.angle() - a_ref).abs() / a_ref;
        worst_a = worst_a.max(da);
        assert!(da <= 4.0 * ulp, "theta {theta}: angle off by {da:e}");
    }
    println!(
        "atan series: worst {worst_t:.1e} (atan(x)/x), {worst_v:.1e} (log), {worst_a:.1e} (angle), relative"
    );
}

/// `renormalized` (one Newton step for 1/|Q| within 1e-8 of unit norm) agrees with `normalized`
/// to an ulp near unit norm and is `normalized` further away (zero and non-finite included).
#[test]
fn renormalized_agrees_with_normalized() {
    let mut rng = Rng(0x5eed_0004);
    let mut worst: f64 = 0.0;
    for _ in 0..2000 {
        let q = rng.quaternion();
        for d in [0.0f64, 1e-16, -3e-16, 1e-12, -1e-10, 4e-9] {
            let s = (1.0 + d).sqrt();
            let p = Quaternion::new(q.eta * s, q.eps * s);
            let (a, b) = (p.renormalized(), p.normalized());
            let err = (a.eta - b.eta).abs().max((a.eps - b.eps).abs().max());
            worst = worst.max(err);
            assert!(
                (a.norm() - 1.0).abs() < 4e-16,
                "|Q| = {} after renormalising",
                a.norm()
            );
        }
        // far from unit norm: the exact quotient
        let p = Quaternion::new(q.eta * 1.5, q.eps * 1.5);
        assert_eq!(p.renormalized(), p.normalized());
    }
    assert!(
        worst <= 3.0 * f64::EPSILON,
        "largest difference from normalized {worst:e}"
    );
    assert_eq!(
        Quaternion::new(0.0, Vec3::zeros()).renormalized(),
        Quaternion::IDENTITY
    );
    assert_eq!(
        Quaternion::new(f64::NAN, Vec3::zeros()).renormalized(),
        Quaternion::IDENTITY
    );
}
