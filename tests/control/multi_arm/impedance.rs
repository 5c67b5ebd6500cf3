//! Integration of the impedances (eqs. 20-28) against analytic second-order solutions and a fine
//! reference integration; folding eq. (20)-(21) into the object dynamics gives eqs. (22)-(23).

use super::helpers::Rng;
use tandem::control::multi_arm::impedance::{
    DisplacementLimits, Impedance3, ObjectImpedance, ObjectImpedanceParams, SixDofImpedance,
    ZohDiscretisation,
};
use tandem::control::multi_arm::motion::Motion;
use tandem::control::multi_arm::orientation::{Quaternion, stiffness_from_principal};
use tandem::dynamics::spatial::{Mat3, Vec3, Vec6};

/// Step response x(t) of m ẍ + d ẋ + k x = u from rest (any damping ratio).
fn step_response(m: f64, d: f64, k: f64, u: f64, t: f64) -> f64 {
    let xs = u / k;
    let wn = (k / m).sqrt();
    let z = d / (2.0 * (k * m).sqrt());
    if (z - 1.0).abs() < 1e-9 {
        xs * (1.0 - (1.0 + wn * t) * (-wn * t).exp())
    } else if z < 1.0 {
        let wd = wn * (1.0 - z * z).sqrt();
        xs * (1.0
            - (-z * wn * t).exp() * ((wd * t).cos() + z / (1.0 - z * z).sqrt() * (wd * t).sin()))
    } else {
        let s = (z * z - 1.0).sqrt();
        let (r1, r2) = (-wn * (z - s), -wn * (z + s));
        xs * (1.0 + (r2 * (r1 * t).exp() - r1 * (r2 * t).exp()) / (r1 - r2))
    }
}

fn diag(a: f64, b: f64, c: f64) -> Mat3 {
    Mat3::from_diagonal(&Vec3::new(a, b, c))
}

/// Translation (eq. 26 form): exact ZOH against the analytic step response per axis, for an
/// underdamped, an overdamped and a critically damped axis; exact to roundoff.
#[test]
fn translational_step_response_is_exact() {
    let (m, d, k) = (
        diag(2.0, 1.0, 0.5),
        diag(8.0, 300.0, 20.0),
        diag(2000.0, 500.0, 200.0),
    );
    let dt = 1e-3;
    let rot = Impedance3 {
        mass: Mat3::identity(),
        damping: Mat3::identity(),
        stiffness: Mat3::identity(),
    };
    let mut imp = SixDofImpedance::new(
        Impedance3 {
            mass: m,
            damping: d,
            stiffness: k,
        },
        rot,
        dt,
    )
    .unwrap();
    let u = Vec3::new(10.0, -4.0, 3.0);
    let mut worst = 0.0f64;
    for n in 1..=2000 {
        imp.advance(&u, &Vec3::zeros());
        let t = n as f64 * dt;
        for i in 0..3 {
            let x = step_response(m[(i, i)], d[(i, i)], k[(i, i)], u[i], t);
            let e = (imp.state.dp[i] - x).abs() / (u[i] / k[(i, i)]).abs();
            worst = worst.max(e);
        }
    }
    let zetas: Vec<f64> = (0..3)
        .map(|i| d[(i, i)] / (2.0 * (k[(i, i)] * m[(i, i)]).sqrt()))
        .collect();
    println!(
        "translation ZOH vs analytic step response (zeta {zetas:.2?}, 2 s at 1 ms): max relative error {worst:.2e}"
    );
    assert!(worst < 1e-11, "{worst}");
    // the acceleration output satisfies the ODE at the new state
    let s = &imp.state;
    assert!((m * s.dp_ddot + d * s.dp_dot + k * s.dp - u).norm() < 1e-9);
}

/// Full (coupled) M, D, K: exact ZOH against a fine RK4 integration.
#[test]
fn translational_coupled_matrices_against_rk4() {
    let mut rng = Rng(26);
    let spd = |rng: &mut Rng, lo: f64, hi: f64| {
        stiffness_from_principal(
            &[
                rng.uniform(lo, hi),
                rng.uniform(lo, hi),
                rng.uniform(lo, hi),
            ],
            &rng.rotation(),
        )
        .unwrap()
    };
    let (m, d, k) = (
        spd(&mut rng, 0.5, 2.0),
        spd(&mut rng, 10.0, 80.0),
        spd(&mut rng, 300.0, 3000.0),
    );
    let dt = 1e-3;
    let mut imp = SixDofImpedance::new(
        Impedance3 {
            mass: m,
            damping: d,
            stiffness: k,
        },
        Impedance3 {
            mass: m,
            damping: d,
            stiffness: k,
        },
        dt,
    )
    .unwrap();
    let u = Vec3::new(3.0, -1.0, 2.0);
    let minv = m.try_inverse().unwrap();
    let f = |x: &Vec3, v: &Vec3| (*v, minv * (u - d * v - k * x));
    let (mut x, mut v) = (Vec3::zeros(), Vec3::zeros());
    let hf = 1e-5;
    let mut worst = 0.0f64;
    for n in 1..=1000 {
        imp.advance(&u, &Vec3::zeros());
        for _ in 0..100 {
            let (k1x, k1v) = f(&x, &v);
            let (k2x, k2v) = f(&(x + k1x * (hf / 2.0)), &(v + k1v * (hf / 2.0)));
            let (k3x, k3v) = f(&(x + k2x * (hf / 2.0)), &(v + k2v * (hf / 2.0)));
            let (k4x, k4v) = f(&(x + k3x * hf), &(v + k3v * hf));
            x += (k1x + k2x * 2.0 + k3x * 2.0 + k4x) * (hf / 6.0);
            v += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (hf / 6.0);
        }
        let _ = n;
        worst = worst.max((imp.state.dp - x).norm() / (k.try_inverse().unwrap() * u).norm());
    }
    println!("coupled translation ZOH vs RK4 (1 s): max relative error {worst:.2e}");
    assert!(worst < 1e-10);
}

/// Signed rotation angle of Q about `axis` (for rotations about a fixed axis).
fn angle_about(q: &Quaternion, axis: &Vec3) -> f64 {
    2.0 * q.eps.dot(axis).atan2(q.eta)
}

/// RK4 reference for the scalar m θ̈ + d θ̇ + γ sin θ = μ (eq. 18 about an eigen-axis).
fn pendulum(m: f64, d: f64, g: f64, mu: f64, t_end: f64, samples: usize) -> Vec<f64> {
    let f = |th: f64, w: f64| (w, (mu - d * w - g * th.sin()) / m);
    let (mut th, mut w) = (0.0, 0.0);
    let hf = 1e-6;
    let per = (t_end / samples as f64 / hf).round() as usize;
    let mut out = Vec::with_capacity(samples);
    for _ in 0..samples {
        for _ in 0..per {
            let (a1, b1) = f(th, w);
            let (a2, b2) = f(th + a1 * hf / 2.0, w + b1 * hf / 2.0);
            let (a3, b3) = f(th + a2 * hf / 2.0, w + b2 * hf / 2.0);
            let (a4, b4) = f(th + a3 * hf, w + b3 * hf);
            th += (a1 + 2.0 * a2 + 2.0 * a3 + a4) * hf / 6.0;
            w += (b1 + 2.0 * b2 + 2.0 * b3 + b4) * hf / 6.0;
        }
        out.push(th);
    }
    out
}

/// Rotation (eq. 27 form) about an eigen-axis of an anisotropic K: small angles follow the
/// linear analytic step response; large angles follow the nonlinear γ sin ϑ dynamics (RK4).
#[test]
fn rotational_step_response_small_and_large_angles() {
    let mut rng = Rng(27);
    let u_axes = rng.rotation();
    // moderate anisotropy: with strongly different γᵢ (e.g. 120 vs 15) the quaternion spring K'ε
    // is circulatory enough at large angles to make the on-axis equilibrium unstable off-axis
    // (a property of eq. 16, reproduced by the integrator), and the scalar reference is moot
    let gammas = [40.0, 60.0, 30.0];
    let k = stiffness_from_principal(&gammas, &u_axes).unwrap();
    let (mi, di) = ([0.02, 0.05, 0.01], [0.4, 4.0, 0.25]);
    let m = u_axes * diag(mi[0], mi[1], mi[2]) * u_axes.transpose();
    let d = u_axes * diag(di[0], di[1], di[2]) * u_axes.transpose();
    let dt = 1e-3;
    let trans = Impedance3 {
        mass: Mat3::identity(),
        damping: Mat3::identity(),
        stiffness: Mat3::identity(),
    };
    let mut report = Vec::new();
    for i in 0..3 {
        let axis: Vec3 = u_axes.column(i).into();
        for &(theta_ss, tol) in &[(0.005, 5e-5), (0.9f64.asin(), 1e-3)] {
            let mu = gammas[i] * theta_ss.sin();
            let mut imp = SixDofImpedance::new(
                trans,
                Impedance3 {
                    mass: m,
                    damping: d,
                    stiffness: k,
                },
                dt,
            )
            .unwrap();
            let n = 1500;
            let reference = pendulum(mi[i], di[i], gammas[i], mu, n as f64 * dt, n);
            let mut worst_lin = 0.0f64;
            let mut worst_nl = 0.0f64;
            let mut off_axis = 0.0f64;
            for step in 1..=n {
                imp.advance(&Vec3::zeros(), &(axis * mu));
                let th = angle_about(&imp.state.q_dr, &axis);
                // stays on the axis
                off_axis = off_axis.max(imp.state.q_dr.eps.cross(&axis).norm());
                let lin = step_response(mi[i], di[i], gammas[i], mu, step as f64 * dt);
                worst_lin = worst_lin.max((th - lin).abs() / theta_ss);
                worst_nl = worst_nl.max((th - reference[step - 1]).abs() / theta_ss);
            }
            let zeta = di[i] / (2.0 * (gammas[i] * mi[i]).sqrt());
            report.push(format!("axis {i} (zeta {zeta:.2}), theta_ss {:.1} deg: vs linear {worst_lin:.1e}, vs RK4 {worst_nl:.1e}, off-axis {off_axis:.0e}", theta_ss.to_degrees()));
            // roundoff seeds off-axis motion that the circulatory part of K'ε can amplify slowly
            assert!(
                off_axis < 1e-6,
                "axis {i}: leaves the eigen-axis by {off_axis}"
            );
            if theta_ss < 0.01 {
                assert!(worst_lin < tol, "small angle, axis {i}: {worst_lin}");
            }
            assert!(worst_nl < tol, "axis {i}, theta {theta_ss}: {worst_nl}");
        }
    }
    println!(
        "rotation, relative max error over 1.5 s at 1 ms:\n  {}",
        report.join("\n  ")
    );
}

fn object_params() -> ObjectImpedanceParams {
    ObjectImpedanceParams {
        mass: 2.0,
        inertia: diag(0.0075, 0.0104, 0.0125),
        alpha_p: 1.5,
        alpha_eps: 1.5,
        damping_p: diag(150.0, 100.0, 200.0),
        stiffness_p: diag(1500.0, 800.0, 2500.0),
        damping_eps: diag(1.5, 1.0, 2.0),
        stiffness_eps: diag(30.0, 20.0, 40.0),
    }
}

/// Eqs. (20)-(21) folded into the object dynamics (2)-(3) under perfect tracking (Σ_e = Σ_er)
/// give the impedance (22)-(23): the displacement under an environment wrench is the step
/// response of mass α_p m_e, damping D_pe, stiffness K_pe (and α_ε J_e, D_εe, K_εe, small angle).
#[test]
fn object_impedance_folds_into_eqs_22_23() {
    let p = object_params();
    let g = Vec3::new(0.0, 0.0, -9.81);
    let dt = 1e-4;
    let mut obj = ObjectImpedance::new(p, dt).unwrap();
    let desired = Motion::at_rest(
        Vec3::new(0.6, 0.0, 0.5),
        Quaternion::from_rpy([0.2, 0.1, -0.3]),
    );
    let f_env = Vec3::new(10.0, -5.0, 8.0);
    let r_d = desired.quat.to_rotation_matrix();
    // environment moment about the object x axis (an eigen-axis of J, D, K here), small angle
    let mu_env_body = Vec3::new(0.1, 0.0, 0.0);
    let mut reference = desired;
    let n = 10000;
    let mut worst_p = 0.0f64;
    let mut worst_r = 0.0f64;
    for step in 1..=n {
        // perfect tracking: the object moves with the reference of the previous step
        let r_r = reference.quat.to_rotation_matrix();
        let w_b = r_r.transpose() * reference.ang_vel;
        let dw_b = r_r.transpose() * reference.ang_acc;
        let f_e = reference.lin_acc * p.mass - g * p.mass + f_env;
        let mu_e_body = p.inertia * dw_b
            + w_b.cross(&(p.inertia * w_b))
            + r_r.transpose() * (r_d * mu_env_body);
        let mu_e = r_r * mu_e_body;
        let h_e = Vec6::new(f_e.x, f_e.y, f_e.z, mu_e.x, mu_e.y, mu_e.z);
        reference = obj.update(&desired, &h_e, &g, true).0;
        let t = step as f64 * dt;
        let dp = desired.pos - reference.pos;
        for i in 0..3 {
            let x = step_response(
                p.alpha_p * p.mass,
                p.damping_p[(i, i)],
                p.stiffness_p[(i, i)],
                f_env[i],
                t,
            );
            worst_p = worst_p.max((dp[i] - x).abs() / (f_env[i] / p.stiffness_p[(i, i)]).abs());
        }
        let q_dr = reference.quat.relative_to_self(&desired.quat);
        let th = angle_about(&q_dr, &Vec3::x());
        let lin = step_response(
            p.alpha_eps * p.inertia[(0, 0)],
            p.damping_eps[(0, 0)],
            p.stiffness_eps[(0, 0)],
            mu_env_body.x,
            t,
        );
        worst_r = worst_r.max((th - lin).abs() / (mu_env_body.x / p.stiffness_eps[(0, 0)]));
    }
    println!(
        "eqs. 20-21 folded into the object dynamics vs eqs. 22-23 step responses (1 s, dt 0.1 ms, one-step lag of the measured wrench): translation {worst_p:.2e}, rotation {worst_r:.2e} relative"
    );
    assert!(worst_p < 1e-2, "{worst_p}");
    assert!(worst_r < 2e-2, "{worst_r}");
    let dp = desired.pos - reference.pos;
    for i in 0..3 {
        assert!(
            (dp[i] - f_env[i] / p.stiffness_p[(i, i)]).abs()
                < 1e-4 * (f_env[i] / p.stiffness_p[(i, i)]).abs().max(1e-3)
        );
    }
}

/// With a fast anisotropic desired rotation about a skew axis and no environment, the object
/// dynamics under perfect tracking need exactly the wrench the arms apply: the reference stays on
/// the desired trajectory (the frame and gyroscopic terms of eq. 21 cancel).
#[test]
fn object_impedance_tracks_a_free_rotation_without_displacement() {
    let p = object_params();
    let g = Vec3::new(0.0, 0.0, -9.81);
    let dt = 1e-4;
    let mut obj = ObjectImpedance::new(p, dt).unwrap();
    let axis = Vec3::new(0.3, -0.5, 0.8).normalize();
    let q0 = Quaternion::from_rpy([0.4, -0.2, 0.1]);
    let desired_at = |t: f64| {
        // θ(t) = 2 sin(1.5 t) about a fixed world axis, p(t) on a circle
        let (th, dth, ddth) = (
            2.0 * (1.5 * t).sin(),
            3.0 * (1.5 * t).cos(),
            -4.5 * (1.5 * t).sin(),
        );
        Motion {
            pos: Vec3::new(0.6 + 0.1 * t.cos(), 0.1 * t.sin(), 0.5),
            quat: Quaternion::from_axis_angle(&axis, th).mul(&q0),
            lin_vel: Vec3::new(-0.1 * t.sin(), 0.1 * t.cos(), 0.0),
            ang_vel: axis * dth,
            lin_acc: Vec3::new(-0.1 * t.cos(), -0.1 * t.sin(), 0.0),
            ang_acc: axis * ddth,
        }
    };
    let mut reference = desired_at(0.0);
    let mut worst_p = 0.0f64;
    let mut worst_r = 0.0f64;
    for step in 1..=20000 {
        let t = step as f64 * dt;
        let r_r = reference.quat.to_rotation_matrix();
        let w_b = r_r.transpose() * reference.ang_vel;
        let dw_b = r_r.transpose() * reference.ang_acc;
        let f_e = reference.lin_acc * p.mass - g * p.mass;
        let mu_e = r_r * (p.inertia * dw_b + w_b.cross(&(p.inertia * w_b)));
        let d = desired_at(t);
        reference = obj
            .update(
                &d,
                &Vec6::new(f_e.x, f_e.y, f_e.z, mu_e.x, mu_e.y, mu_e.z),
                &g,
                true,
            )
            .0;
        worst_p = worst_p.max((d.pos - reference.pos).norm());
        worst_r = worst_r.max(reference.quat.relative_to_self(&d.quat).angle());
    }
    println!(
        "free motion (|ω| up to 3 rad/s, anisotropic J), perfect tracking: max reference displacement {worst_p:.2e} m, {:.2e} deg",
        worst_r.to_degrees()
    );
    assert!(worst_p < 1e-5 && worst_r < 1e-3, "{worst_p} {worst_r}");
}

/// A large rotation about a skew (non-eigen) axis with anisotropic M, D, K: the integrator
/// against RK4 on the full quaternion dynamics Q̇ = ½ [0; Δω] * Q, M Δω̇ = u − D Δω − K'ε.
#[test]
fn rotational_large_skew_rotation_against_rk4() {
    let mut rng = Rng(36);
    let u_axes = rng.rotation();
    let k = stiffness_from_principal(&[40.0, 60.0, 30.0], &u_axes).unwrap();
    let m = stiffness_from_principal(&[0.02, 0.03, 0.015], &rng.rotation()).unwrap();
    let d = stiffness_from_principal(&[0.8, 1.2, 0.6], &rng.rotation()).unwrap();
    let mu = Vec3::new(20.0, -15.0, 25.0);
    let dt = 1e-3;
    let trans = Impedance3 {
        mass: Mat3::identity(),
        damping: Mat3::identity(),
        stiffness: Mat3::identity(),
    };
    let mut imp = SixDofImpedance::new(
        trans,
        Impedance3 {
            mass: m,
            damping: d,
            stiffness: k,
        },
        dt,
    )
    .unwrap();
    let minv = m.try_inverse().unwrap();
    let rhs = |q: &Quaternion, w: &Vec3| -> (Quaternion, Vec3) {
        let qd = Quaternion::new(0.0, *w).mul(q);
        (
            Quaternion::new(0.5 * qd.eta, qd.eps * 0.5),
            minv * (mu - d * w - tandem::control::multi_arm::orientation::elastic_moment(q, &k)),
        )
    };
    let add = |q: &Quaternion, dq: &Quaternion, h: f64| {
        Quaternion::new(q.eta + dq.eta * h, q.eps + dq.eps * h)
    };
    let (mut q, mut w) = (Quaternion::IDENTITY, Vec3::zeros());
    let hf = 1e-5;
    let mut worst = 0.0f64;
    let mut max_angle = 0.0f64;
    for _ in 0..1000 {
        imp.advance(&Vec3::zeros(), &mu);
        for _ in 0..100 {
            let (a1, b1) = rhs(&q, &w);
            let (a2, b2) = rhs(&add(&q, &a1, hf / 2.0), &(w + b1 * (hf / 2.0)));
            let (a3, b3) = rhs(&add(&q, &a2, hf / 2.0), &(w + b2 * (hf / 2.0)));
            let (a4, b4) = rhs(&add(&q, &a3, hf), &(w + b3 * hf));
            q = Quaternion::new(
                q.eta + (a1.eta + 2.0 * a2.eta + 2.0 * a3.eta + a4.eta) * hf / 6.0,
                q.eps + (a1.eps + a2.eps * 2.0 + a3.eps * 2.0 + a4.eps) * (hf / 6.0),
            )
            .normalized();
            w += (b1 + b2 * 2.0 + b3 * 2.0 + b4) * (hf / 6.0);
        }
        max_angle = max_angle.max(q.angle());
        worst = worst.max(imp.state.q_dr.relative_to_self(&q).angle());
    }
    println!(
        "large skew rotation (up to {:.0} deg, anisotropic M, D, K), 1 s at 1 ms vs RK4: max orientation error {:.2e} deg",
        max_angle.to_degrees(),
        worst.to_degrees()
    );
    assert!(max_angle.to_degrees() > 40.0);
    assert!(worst.to_degrees() < 0.05, "{worst}");
}

/// The per-axis products of a diagonal M, D, K (Φ and Γ couple only xᵢ, ẋᵢ and uᵢ) give exactly
/// the full 6 x 6 and 3 x 3 products' values, for random states and inputs; a coupled stiffness
/// keeps the full products.
#[test]
fn zoh_per_axis_products_equal_the_full_products() {
    let dt = 1e-3;
    let diagonal = Impedance3 {
        mass: diag(2.0, 1.0, 0.5),
        damping: diag(8.0, 300.0, 20.0),
        stiffness: diag(2000.0, 500.0, 200.0),
    };
    let axis = ZohDiscretisation::new(&diagonal, dt).unwrap();
    assert!(axis.is_decoupled());
    let full = axis.with_full_products();
    assert!(!full.is_decoupled());
    let mut rng = Rng(11);
    for _ in 0..1000 {
        let (x, dx, u, s) = (rng.vec3(1.0), rng.vec3(5.0), rng.vec3(50.0), rng.vec3(20.0));
        let (fa, ff) = (axis.free(&x, &dx), full.free(&x, &dx));
        assert_eq!(fa, ff);
        assert_eq!(axis.forced(&fa, &u), full.forced(&ff, &u));
        assert_eq!(axis.forced_position(&fa, &u), full.forced_position(&ff, &u));
        assert_eq!(axis.step(&x, &dx, &u), full.step(&x, &dx, &u));
        assert_eq!(
            axis.acceleration(&x, &dx, &u),
            full.acceleration(&x, &dx, &u)
        );
        assert_eq!(
            axis.acceleration_with_spring(&dx, &s, &u),
            full.acceleration_with_spring(&dx, &s, &u)
        );
    }
    let mut coupled = diagonal;
    coupled.stiffness[(0, 1)] = 50.0;
    coupled.stiffness[(1, 0)] = 50.0;
    assert!(!ZohDiscretisation::new(&coupled, dt).unwrap().is_decoupled());
}

/// A constant input that would displace the reference 0.2 m and 1.6 rad (a sensor tare error
/// against the stiffness): with the bounds, |Δp| and the rotation angle stop at them, the rates
/// never exceed theirs, `limited` is set; without, the displacement reaches u/K. Both signs of
/// the state's quaternion (Q and −Q are one rotation) give the same bounded rotation.
#[test]
fn displacement_limits_bound_the_reference() {
    let t = Impedance3 {
        mass: Mat3::identity() * 2.0,
        damping: Mat3::identity() * 40.0,
        stiffness: Mat3::identity() * 100.0,
    };
    let r = Impedance3 {
        mass: Mat3::identity() * 0.1,
        damping: Mat3::identity() * 2.0,
        stiffness: Mat3::identity() * 10.0,
    };
    let limits = DisplacementLimits {
        position: 0.1,
        velocity: 0.3,
        angle: 0.5,
        angular_velocity: 1.5,
    };
    let (u_p, u_eps) = (Vec3::new(12.0, 16.0, 0.0), Vec3::new(0.0, 0.0, 8.0));
    let free = {
        let mut imp = SixDofImpedance::new(t, r, 1e-3).unwrap();
        for _ in 0..4000 {
            imp.advance(&u_p, &u_eps);
        }
        imp
    };
    assert!(
        (free.state.dp.norm() - 0.2).abs() < 1e-4 && !free.limited,
        "{:?}",
        free.state.dp
    );
    for flipped in [false, true] {
        let mut imp = SixDofImpedance::new(t, r, 1e-3).unwrap();
        imp.limits = limits;
        if flipped {
            imp.state.q_dr = imp.state.q_dr.negated();
        }
        let (mut peak_v, mut peak_w, mut acted) = (0.0f64, 0.0f64, false);
        for _ in 0..4000 {
            imp.advance(&u_p, &u_eps);
            peak_v = peak_v.max(imp.state.dp_dot.norm());
            peak_w = peak_w.max(imp.state.dw.norm());
            acted |= imp.limited;
        }
        let s = &imp.state;
        let angle = 2.0 * s.q_dr.eps.norm().atan2(s.q_dr.eta.abs());
        assert!(acted && imp.limited, "flipped {flipped}");
        assert!((s.dp.norm() - 0.1).abs() < 1e-12, "{:?}", s.dp);
        // the displacement stays along the input's direction
        assert!(
            (s.dp.normalize() - u_p.normalize()).norm() < 1e-9,
            "{:?}",
            s.dp
        );
        assert!((angle - 0.5).abs() < 1e-12, "flipped {flipped}: {angle}");
        assert!(
            peak_v <= 0.3 + 1e-12 && peak_w <= 1.5 + 1e-12,
            "{peak_v} {peak_w}"
        );
    }
}
