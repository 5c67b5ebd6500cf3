//! RNEA, bias forces and gravity: consistency with CRBA, energies, Christoffel symbols and closed forms.

use crate::support::*;
use nalgebra::DMatrix;
use tandem::dynamics::*;

/// T = Σ ½ m |v_c|² + ½ ωᵀ I_w ω summed body by body from the body velocities (not from M).
fn kinetic_energy(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) -> f64 {
    forward_kinematics(model, data, q);
    forward_velocities(model, data, v);
    let mut t = 0.0;
    for (i, body) in model.inertias.iter().enumerate() {
        let r = data.body_pose[i].rot;
        let w = data.omega[i];
        let v_com = data.vel[i] + w.cross(&(r * body.com));
        t += 0.5 * body.mass * v_com.norm_squared()
            + 0.5 * w.dot(&(r * body.inertia * r.transpose() * w));
    }
    t
}

/// V = −Σ m gᵀ c_world, summed body by body.
fn potential_energy(model: &Model, data: &mut Data, q: &[f64]) -> f64 {
    forward_kinematics(model, data, q);
    let g = model.gravity;
    model
        .inertias
        .iter()
        .enumerate()
        .map(|(i, b)| -b.mass * g.dot(&data.body_pose[i].transform_point(&b.com)))
        .sum()
}

/// ∂M/∂q_k for every k by central differences of CRBA.
fn mass_derivatives(model: &Model, data: &mut Data, q: &[f64]) -> Vec<DMatrix<f64>> {
    let h = 1e-6;
    (0..model.nv)
        .map(|k| {
            let e = unit(model.nv, k);
            (mass_at(model, data, &step(q, &e, h)) - mass_at(model, data, &step(q, &e, -h)))
                / (2.0 * h)
        })
        .collect()
}

#[test]
fn rnea_equals_mass_matrix_times_acceleration_plus_bias() {
    for (name, _) in MODELS {
        let model = load(name);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(20);
        for _ in 0..STATES {
            let (q, v, a) = rng.state(&model);
            let tau = rnea(&model, &mut data, &q, &v, &a).clone();
            let m = mass_at(&model, &mut data, &q);
            let nle = nonlinear_effects(&model, &mut data, &q, &v).clone();
            assert_close(
                tau.as_slice(),
                (m * dvec(&a) + nle).as_slice(),
                1e-13,
                &format!("{name} RNEA = M q̈ + h"),
            );
        }
    }
}

#[test]
fn gravity_and_bias_are_rnea_with_zero_arguments() {
    for (name, _) in MODELS {
        let model = load(name);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(21);
        let zero = vec![0.0; model.nv];
        for _ in 0..STATES {
            let (q, v, _) = rng.state(&model);
            let g = gravity(&model, &mut data, &q).clone();
            assert_close(
                g.as_slice(),
                rnea(&model, &mut data, &q, &zero, &zero).as_slice(),
                1e-13,
                "g = RNEA(q, 0, 0)",
            );
            assert_close(
                g.as_slice(),
                nonlinear_effects(&model, &mut data, &q, &zero).as_slice(),
                1e-13,
                "g = h(q, 0)",
            );
            let nle = nonlinear_effects(&model, &mut data, &q, &v).clone();
            assert_close(
                nle.as_slice(),
                rnea(&model, &mut data, &q, &v, &zero).as_slice(),
                1e-14,
                "h = RNEA(q, v, 0)",
            );
        }
    }
}

#[test]
fn gravity_is_the_gradient_of_the_potential_energy() {
    let h = 1e-6;
    for (name, _) in MODELS {
        let mut model = load(name);
        model.gravity = Vec3::new(1.5, -2.0, -9.81); // a tilted gravity also loads the planar arms
        let mut data = Data::new(&model);
        let mut rng = Rng::new(22);
        for _ in 0..STATES {
            let q = rng.q(&model);
            let g = gravity(&model, &mut data, &q).clone();
            let fd: Vec<f64> = (0..model.nv)
                .map(|i| {
                    let e = unit(model.nv, i);
                    (potential_energy(&model, &mut data, &step(&q, &e, h))
                        - potential_energy(&model, &mut data, &step(&q, &e, -h)))
                        / (2.0 * h)
                })
                .collect();
            assert_close(g.as_slice(), &fd, 1e-8, &format!("{name} g = ∂V/∂q"));
        }
    }
}

#[test]
fn coriolis_from_christoffel_symbols_matches_the_bias_and_mdot_minus_2c_is_skew() {
    // C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) q̇_k; check C q̇ = h − g and
    // Ṁ − 2C skew-symmetric, Ṁ = Σ_k ∂M/∂q_k q̇_k
    for (name, _) in MODELS {
        let model = load(name);
        let n = model.nv;
        let mut data = Data::new(&model);
        let mut rng = Rng::new(23);
        for _ in 0..10 {
            let (q, v, _) = rng.state(&model);
            let dm = mass_derivatives(&model, &mut data, &q);
            let c = DMatrix::<f64>::from_fn(n, n, |i, j| {
                (0..n)
                    .map(|k| 0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)]) * v[k])
                    .sum()
            });
            let mdot = (0..n).fold(DMatrix::<f64>::zeros(n, n), |acc, k| acc + &dm[k] * v[k]);
            let coriolis = nonlinear_effects(&model, &mut data, &q, &v).clone()
                - gravity(&model, &mut data, &q).clone();
            assert_close(
                (&c * dvec(&v)).as_slice(),
                coriolis.as_slice(),
                1e-8,
                &format!("{name} C q̇ = h − g"),
            );
            let n_mat = mdot - 2.0 * c;
            let sym = (&n_mat + n_mat.transpose()) * 0.5;
            assert!(
                sym.amax() < 1e-8,
                "{name}: Ṁ − 2C has a symmetric part of {:e}",
                sym.amax()
            );
            assert!(
                n_mat.amax() > 1e-6,
                "{name}: Ṁ − 2C vanishes, the skew test would be trivial"
            );
        }
    }
}

#[test]
fn power_balance_along_the_forward_dynamics() {
    // d/dt T = q̇ᵀ (τ − g) along q̈ = FD(q, q̇, τ); T from body velocities, time derivative by a
    // central difference along q(t) = q + t q̇ + ½ t² q̈, q̇(t) = q̇ + t q̈
    let h = 1e-5;
    for (name, _) in MODELS {
        let mut model = load(name);
        model.gravity = Vec3::new(0.5, -3.0, -9.81);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(24);
        for _ in 0..STATES {
            // τ producing accelerations of a few rad/s² (random τ would give 10⁴ rad/s² on the
            // light wrist joints and a finite difference dominated by truncation)
            let (q, v, a) = rng.state(&model);
            let tau = rnea(&model, &mut data, &q, &v, &a).clone();
            let qdd = forward_dynamics(&model, &mut data, &q, &v, tau.as_slice())
                .unwrap()
                .clone();
            let at = |d: &mut Data, t: f64| {
                let qt: Vec<f64> = (0..model.nv)
                    .map(|i| q[i] + t * v[i] + 0.5 * t * t * qdd[i])
                    .collect();
                kinetic_energy(&model, d, &qt, &step(&v, qdd.as_slice(), t))
            };
            let dt_kinetic = (at(&mut data, h) - at(&mut data, -h)) / (2.0 * h);
            let g = gravity(&model, &mut data, &q).clone();
            let power: f64 = (0..model.nv).map(|i| v[i] * (tau[i] - g[i])).sum();
            assert_close(
                &[dt_kinetic],
                &[power],
                1e-7,
                &format!("{name} dT/dt = q̇ᵀ(τ − g)"),
            );
        }
    }
}

#[test]
fn forward_dynamics_inverts_rnea() {
    for (name, _) in MODELS {
        let model = load(name);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(25);
        for _ in 0..STATES {
            let (q, v, a) = rng.state(&model);
            let tau = rnea(&model, &mut data, &q, &v, &a).clone();
            let qdd = forward_dynamics(&model, &mut data, &q, &v, tau.as_slice())
                .unwrap()
                .clone();
            assert_close(
                qdd.as_slice(),
                &a,
                1e-10,
                &format!("{name} FD(RNEA(a)) = a"),
            );
            let tau2 = rnea(&model, &mut data, &q, &v, qdd.as_slice()).clone();
            assert_close(
                tau2.as_slice(),
                tau.as_slice(),
                1e-11,
                &format!("{name} RNEA(FD(τ)) = τ"),
            );
        }
    }
}

#[test]
fn cartpole_matches_its_closed_form() {
    // M = [[m1 + m2, −m2 l cθ], [−m2 l cθ, m2 l² + I]], C q̇ = [m2 l sθ θ̇², 0], g = [0, m2 g l sθ]
    let (m1, m2, l, inertia, g0) = (2.0, 0.7, 0.5, 0.03, 9.81);
    let model = load("cartpole");
    let mut data = Data::new(&model);
    let mut rng = Rng::new(26);
    for _ in 0..STATES {
        let (q, v, _) = rng.state(&model);
        let (s, c) = q[1].sin_cos();
        let m = mass_at(&model, &mut data, &q);
        let expected = [m1 + m2, -m2 * l * c, -m2 * l * c, m2 * l * l + inertia];
        assert_close(flat(&m), &expected, 1e-14, "cart-pole M");
        let g = gravity(&model, &mut data, &q).clone();
        assert_close(g.as_slice(), &[0.0, m2 * g0 * l * s], 1e-14, "cart-pole g");
        let nle = nonlinear_effects(&model, &mut data, &q, &v).clone();
        assert_close(
            nle.as_slice(),
            &[m2 * l * s * v[1] * v[1], m2 * g0 * l * s],
            1e-14,
            "cart-pole C q̇ + g",
        );
    }
}

#[test]
fn vertical_prismatic_joint_holds_the_weight_it_carries() {
    let urdf = r#"<robot name="lift">
      <link name="ground"/>
      <joint name="lift" type="prismatic"><parent link="ground"/><child link="carriage"/>
        <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="0" upper="1" effort="100" velocity="1"/></joint>
      <link name="carriage"><inertial><origin xyz="0.1 0.2 0.3" rpy="0.3 0.2 0.1"/><mass value="4.0"/>
        <inertia ixx="0.1" ixy="0.01" ixz="0" iyy="0.2" iyz="0" izz="0.3"/></inertial></link>
    </robot>"#;
    let model = parse_urdf(urdf).unwrap();
    let mut data = Data::new(&model);
    for z in [0.0, 0.5] {
        assert_close(
            gravity(&model, &mut data, &[z]).as_slice(),
            &[4.0 * 9.81],
            1e-14,
            "lift g",
        );
        assert_close(
            flat(&mass_at(&model, &mut data, &[z])),
            &[4.0],
            1e-14,
            "lift M",
        );
        assert_close(
            nonlinear_effects(&model, &mut data, &[z], &[3.0]).as_slice(),
            &[4.0 * 9.81],
            1e-14,
            "no Coriolis",
        );
    }
}

#[test]
fn gravity_vector_is_configurable() {
    let mut model = load("iiwa14");
    let mut data = Data::new(&model);
    let q = Rng::new(27).q(&model);
    let g_default = gravity(&model, &mut data, &q).clone();
    model.gravity = Vec3::new(0.0, 0.0, -2.0 * 9.81);
    let g_double = gravity(&model, &mut data, &q).clone();
    assert_close(
        g_double.as_slice(),
        (2.0 * &g_default).as_slice(),
        1e-14,
        "g is linear in the gravity vector",
    );
    model.gravity = Vec3::zeros();
    assert!(gravity(&model, &mut data, &q).iter().all(|&x| x == 0.0));
    let v = vec![0.3; 7];
    let nle = nonlinear_effects(&model, &mut data, &q, &v).clone();
    let zero = vec![0.0; 7];
    assert!(
        nonlinear_effects(&model, &mut data, &q, &zero)
            .iter()
            .all(|&x| x == 0.0)
    );
    assert!(nle.norm() > 1e-3, "Coriolis terms remain without gravity");
    // planar3 moves in the horizontal plane: no gravity torque with gravity along −z
    let planar = load("planar3");
    let mut pdata = Data::new(&planar);
    assert!(gravity(&planar, &mut pdata, &[0.3, -1.0, 2.0]).amax() < 1e-15);
}

#[test]
fn compute_all_terms_agrees_with_the_separate_algorithms() {
    for (name, frame) in MODELS {
        let model = load(name);
        let f = model.frame_id(frame).unwrap();
        let mut all = Data::new(&model);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(28);
        for _ in 0..STATES {
            let (q, v, _) = rng.state(&model);
            compute_all_terms(&model, &mut all, &q, &v);
            assert_close(
                flat(&all.mass_matrix),
                flat(&mass_at(&model, &mut data, &q)),
                1e-15,
                "M",
            );
            assert_close(
                all.nle.as_slice(),
                nonlinear_effects(&model, &mut data, &q, &v).as_slice(),
                1e-15,
                "h",
            );
            assert_close(
                all.gravity_torque.as_slice(),
                gravity(&model, &mut data, &q).as_slice(),
                1e-15,
                "g",
            );
            forward_kinematics(&model, &mut data, &q);
            forward_velocities(&model, &mut data, &v);
            for (a, b) in all.frame_pose.iter().zip(&data.frame_pose) {
                assert_eq!(a, b, "{name}: frame poses");
            }
            let (mut ja, mut jb) = (DMatrix::zeros(6, model.nv), DMatrix::zeros(6, model.nv));
            frame_jacobian(&model, &all, f, &mut ja);
            frame_jacobian(&model, &data, f, &mut jb);
            assert_eq!(ja, jb, "{name}: J");
            assert_eq!(
                frame_bias_acceleration(&model, &all, f),
                frame_bias_acceleration(&model, &data, f),
                "{name}: J̇q̇"
            );
        }
    }
}
