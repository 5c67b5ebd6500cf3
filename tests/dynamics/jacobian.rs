//! Frame and point Jacobians, and J̇q̇ against finite differences of the Jacobian.

use crate::support::*;
use nalgebra::DMatrix;
use tandem::dynamics::*;

#[test]
fn frame_jacobian_matches_central_differences_of_forward_kinematics() {
    // column i: [(p(q + h eᵢ) − p(q − h eᵢ))/2h; log(R(q + h eᵢ) R(q − h eᵢ)ᵀ)/2h], every frame
    let h = 1e-6;
    for (name, _) in MODELS {
        let model = load(name);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(10);
        for _ in 0..STATES {
            let q = rng.q(&model);
            for f in 0..model.frames.len() {
                let jac = jacobian_at(&model, &mut data, f, &q);
                let mut fd = DMatrix::zeros(6, model.nv);
                for i in 0..model.nv {
                    let e = unit(model.nv, i);
                    let plus = frame_pose_at(&model, &mut data, f, &step(&q, &e, h));
                    let minus = frame_pose_at(&model, &mut data, f, &step(&q, &e, -h));
                    let lin = (plus.pos - minus.pos) / (2.0 * h);
                    let ang = rotation_log(&(plus.rot * minus.rot.transpose())) / (2.0 * h);
                    fd.fixed_view_mut::<3, 1>(0, i).copy_from(&lin);
                    fd.fixed_view_mut::<3, 1>(3, i).copy_from(&ang);
                }
                assert_close(
                    flat(&jac),
                    flat(&fd),
                    1e-8,
                    &format!("{name} J of frame {}", model.frames[f].name),
                );
            }
        }
    }
}

#[test]
fn jacobian_maps_joint_velocities_to_the_frame_twist() {
    for (name, frame) in MODELS {
        let model = load(name);
        let f = model.frame_id(frame).unwrap();
        let mut data = Data::new(&model);
        let mut rng = Rng::new(11);
        for _ in 0..STATES {
            let (q, v, _) = rng.state(&model);
            let jac = jacobian_at(&model, &mut data, f, &q);
            forward_velocities(&model, &mut data, &v);
            let twist = frame_velocity(&model, &data, f);
            assert_close(
                (jac * dvec(&v)).as_slice(),
                twist.as_slice(),
                1e-14,
                &format!("{name} J q̇"),
            );
        }
    }
}

#[test]
fn bias_acceleration_matches_the_derivative_of_the_jacobian_along_the_velocity() {
    // J̇q̇ = d/dt J(q + t q̇) q̇ at t = 0, central difference
    let h = 1e-6;
    for (name, _) in MODELS {
        let model = load(name);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(12);
        for _ in 0..STATES {
            let (q, v, _) = rng.state(&model);
            forward_kinematics(&model, &mut data, &q);
            forward_velocities(&model, &mut data, &v);
            let biases: Vec<Vec6> = (0..model.frames.len())
                .map(|f| frame_bias_acceleration(&model, &data, f))
                .collect();
            for (f, bias) in biases.iter().enumerate() {
                let plus = jacobian_at(&model, &mut data, f, &step(&q, &v, h));
                let minus = jacobian_at(&model, &mut data, f, &step(&q, &v, -h));
                let fd = (plus - minus) / (2.0 * h) * dvec(&v);
                assert_close(
                    bias.as_slice(),
                    fd.as_slice(),
                    1e-8,
                    &format!("{name} J̇q̇ of {}", model.frames[f].name),
                );
            }
        }
    }
}

#[test]
fn point_jacobian_is_the_frame_jacobian_shifted_to_the_point() {
    // J_p = [I −S(p − o); 0 I] J_o for a point p on the body of a frame at o
    let model = load("tree");
    let f = model.frame_id("tool").unwrap();
    let body = model.frames[f].body;
    let mut data = Data::new(&model);
    let mut rng = Rng::new(13);
    for _ in 0..STATES {
        let q = rng.q(&model);
        let jf = jacobian_at(&model, &mut data, f, &q);
        let point = data.frame_pose[f].transform_point(&Vec3::new(0.2, -0.1, 0.05));
        let mut jp = DMatrix::zeros(6, model.nv);
        point_jacobian(&model, &data, body, &point, &mut jp);
        let r = point - data.frame_pose[f].pos;
        for i in 0..model.nv {
            let col = jf.column(i);
            let shifted = tandem::dynamics::spatial::shift_twist(
                &Vec6::from_iterator(col.iter().copied()),
                &r,
            );
            assert_close(
                jp.column(i).as_slice(),
                shifted.as_slice(),
                1e-15,
                "shifted column",
            );
        }
    }
}

#[test]
fn columns_of_joints_that_do_not_carry_the_frame_are_zero() {
    let model = load("tree");
    let mut data = Data::new(&model);
    let q = Rng::new(14).q(&model);
    let joint = |n: &str| model.joint_id(n).unwrap();
    for (frame, unrelated) in [
        ("tool", ["j_elbow", "j_poke"]),
        ("sensor", ["j_slide", "j_spin"]),
    ] {
        let jac = jacobian_at(&model, &mut data, model.frame_id(frame).unwrap(), &q);
        for j in unrelated {
            assert!(
                jac.column(joint(j)).iter().all(|&x| x == 0.0),
                "{frame}: column of {j} must be 0"
            );
        }
        assert!(
            jac.column(joint("j_root")).norm() > 0.1,
            "{frame}: the root joint moves it"
        );
    }
    // prismatic columns have no angular part and are the world axis
    let jac = jacobian_at(&model, &mut data, model.frame_id("tool").unwrap(), &q);
    let slide = joint("j_slide");
    assert!(jac.fixed_view::<3, 1>(3, slide).iter().all(|&x| x == 0.0));
    assert_close(
        jac.fixed_view::<3, 1>(0, slide).as_slice(),
        data.axis_world[slide].as_slice(),
        0.0,
        "prismatic column",
    );
    // the base frame does not move at all
    let base = jacobian_at(&model, &mut data, model.frame_id("base").unwrap(), &q);
    assert!(base.iter().all(|&x| x == 0.0));
}
