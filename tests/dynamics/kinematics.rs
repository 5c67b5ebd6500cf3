//! Forward kinematics, frame poses, frame velocities and bias accelerations.

use crate::support::*;
use tandem::dynamics::*;

#[test]
fn planar3_tip_pose_matches_the_closed_form() {
    let model = load("planar3");
    let mut data = Data::new(&model);
    let tip = model.frame_id("tip").unwrap();
    let mut rng = Rng::new(1);
    for _ in 0..STATES {
        let q = rng.q(&model);
        let pose = frame_pose_at(&model, &mut data, tip, &q);
        let (a1, a2, a3) = (q[0], q[0] + q[1], q[0] + q[1] + q[2]);
        let x = 0.4 * (a1.cos() + a2.cos() + a3.cos());
        let y = 0.4 * (a1.sin() + a2.sin() + a3.sin());
        assert_close(pose.pos.as_slice(), &[x, y, 0.0], 1e-14, "tip position");
        let rz = nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), a3);
        assert_close(
            pose.rot.as_slice(),
            rz.matrix().as_slice(),
            1e-14,
            "tip rotation",
        );
    }
}

#[test]
fn iiwa14_at_zero_is_a_vertical_column() {
    let model = load("iiwa14");
    let mut data = Data::new(&model);
    let ee = model.frame_id("iiwa_link_ee").unwrap();
    let pose = frame_pose_at(&model, &mut data, ee, &[0.0; 7]);
    // sum of the published link offsets, 45 mm flange above joint 7
    let height = 0.1575 + 0.2025 + 0.2045 + 0.2155 + 0.1845 + 0.2155 + 0.081 + 0.045;
    assert_close(
        pose.pos.as_slice(),
        &[0.0, 0.0, height],
        1e-14,
        "flange position at q = 0",
    );
    assert_close(
        pose.rot.as_slice(),
        Mat3::identity().as_slice(),
        1e-14,
        "flange rotation at q = 0",
    );
    // every joint axis is vertical or horizontal at q = 0
    for s in &data.axis_world {
        assert!((s.norm() - 1.0).abs() < 1e-14);
        assert!(
            s.iter().filter(|c| c.abs() > 1e-12).count() == 1,
            "axis {s:?}"
        );
    }
}

#[test]
fn prismatic_joint_translates_along_its_axis() {
    let model = load("cartpole");
    let mut data = Data::new(&model);
    let cart = model.frame_id("cart").unwrap();
    let pole = model.frame_id("pole").unwrap();
    for x in [-1.0, 0.0, 0.37] {
        let pose = frame_pose_at(&model, &mut data, cart, &[x, 0.8]);
        assert_close(pose.pos.as_slice(), &[x, 0.0, 1.0], 1e-15, "cart position");
        assert_close(
            pose.rot.as_slice(),
            Mat3::identity().as_slice(),
            0.0,
            "cart does not rotate",
        );
        let pole_pose = data.frame_pose[pole];
        assert_close(
            pole_pose.pos.as_slice(),
            &[x, 0.0, 1.0],
            1e-15,
            "pivot rides on the cart",
        );
        let ry = nalgebra::Rotation3::from_axis_angle(&Vec3::y_axis(), 0.8);
        assert_close(
            pole_pose.rot.as_slice(),
            ry.matrix().as_slice(),
            1e-15,
            "pole rotation",
        );
    }
}

#[test]
fn merged_fixed_links_keep_their_frames() {
    // tree: tool = spinner ∘ tool_fixed origin; sensor = poker ∘ sensor_fixed origin
    let model = load("tree");
    let mut data = Data::new(&model);
    let mut rng = Rng::new(2);
    let q = rng.q(&model);
    forward_kinematics(&model, &mut data, &q);
    let id = |n: &str| model.frame_id(n).unwrap();
    for (child, parent, xyz, rpy) in [
        ("tool", "spinner", [0.1, 0.02, 0.0], [0.3, 0.2, 0.1]),
        ("sensor", "poker", [0.01, 0.0, 0.1], [0.0, -0.7, 0.2]),
    ] {
        let expected = data.frame_pose[id(parent)].compose(&Pose::from_xyz_rpy(xyz, rpy));
        let got = data.frame_pose[id(child)];
        assert_close(got.pos.as_slice(), expected.pos.as_slice(), 1e-15, child);
        assert_close(got.rot.as_slice(), expected.rot.as_slice(), 1e-15, child);
        assert_eq!(
            model.frames[id(child)].body,
            model.frames[id(parent)].body,
            "{child} rides on {parent}'s body"
        );
    }
    // the base frame never moves
    assert_eq!(data.frame_pose[id("base")], Pose::IDENTITY);
    assert_eq!(model.frames[id("base")].body, None);
}

#[test]
fn added_frames_follow_their_link() {
    let mut model = load("iiwa14");
    let offset = Pose::from_xyz_rpy([0.01, -0.02, 0.03], [0.1, 0.2, 0.3]);
    let sensor = model
        .add_frame("ft_sensor", "iiwa_link_ee", offset)
        .unwrap();
    let tcp = model
        .add_frame(
            "tcp",
            "ft_sensor",
            Pose::from_xyz_rpy([0.0, 0.0, 0.1], [0.0; 3]),
        )
        .unwrap();
    let ee = model.frame_id("iiwa_link_ee").unwrap();
    let mut data = Data::new(&model);
    let q = Rng::new(3).q(&model);
    forward_kinematics(&model, &mut data, &q);
    let expected = data.frame_pose[ee].compose(&offset);
    assert_close(
        data.frame_pose[sensor].pos.as_slice(),
        expected.pos.as_slice(),
        1e-15,
        "sensor position",
    );
    assert_close(
        data.frame_pose[sensor].rot.as_slice(),
        expected.rot.as_slice(),
        1e-15,
        "sensor rotation",
    );
    let tcp_expected = expected.transform_point(&Vec3::new(0.0, 0.0, 0.1));
    assert_close(
        data.frame_pose[tcp].pos.as_slice(),
        tcp_expected.as_slice(),
        1e-15,
        "tcp position",
    );
    assert_eq!(model.frame_id("tcp"), Ok(tcp));
}

#[test]
fn frame_rotations_stay_orthonormal() {
    for (name, _) in MODELS {
        let model = load(name);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(4);
        for _ in 0..STATES {
            forward_kinematics(&model, &mut data, &rng.q(&model));
            for (f, pose) in data.frame_pose.iter().enumerate() {
                let r = pose.rot;
                let e = (r.transpose() * r - Mat3::identity()).amax();
                assert!(
                    e < 1e-14 && (r.determinant() - 1.0).abs() < 1e-14,
                    "{name} frame {f}: RᵀR − I = {e:e}"
                );
            }
        }
    }
}

#[test]
fn frame_velocity_is_the_derivative_of_the_pose() {
    // twist [ṗ; ω] against central differences along q(t) = q + t q̇: ṗ = (p₊ − p₋)/2h,
    // S(ω) = Ṙ Rᵀ so ω = log(R₊ R₋ᵀ)/2h
    let h = 1e-6;
    for (name, _) in MODELS {
        let model = load(name);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(5);
        for _ in 0..STATES {
            let (q, v, _) = rng.state(&model);
            forward_kinematics(&model, &mut data, &q);
            forward_velocities(&model, &mut data, &v);
            let twists: Vec<Vec6> = (0..model.frames.len())
                .map(|f| frame_velocity(&model, &data, f))
                .collect();
            for (f, twist) in twists.iter().enumerate() {
                let plus = frame_pose_at(&model, &mut data, f, &step(&q, &v, h));
                let minus = frame_pose_at(&model, &mut data, f, &step(&q, &v, -h));
                let lin = (plus.pos - minus.pos) / (2.0 * h);
                let ang = rotation_log(&(plus.rot * minus.rot.transpose())) / (2.0 * h);
                let fd = [lin.x, lin.y, lin.z, ang.x, ang.y, ang.z];
                assert_close(
                    twist.as_slice(),
                    &fd,
                    1e-8,
                    &format!("{name} frame {} twist", model.frames[f].name),
                );
            }
        }
    }
}

#[test]
fn bias_acceleration_is_the_second_derivative_of_the_position() {
    // classical acceleration at q̈ = 0 along q(t) = q + t q̇: p̈ = (p₊ − 2p + p₋)/h²,
    // α = (ω₊ − ω₋)/2h with ω(t) = J(q(t)) q̇
    let h = 1e-4;
    for (name, frame) in MODELS {
        let model = load(name);
        let f = model.frame_id(frame).unwrap();
        let mut data = Data::new(&model);
        let mut rng = Rng::new(6);
        for _ in 0..STATES {
            let (q, v, _) = rng.state(&model);
            forward_kinematics(&model, &mut data, &q);
            forward_velocities(&model, &mut data, &v);
            let bias = frame_bias_acceleration(&model, &data, f);
            let p = |d: &mut Data, t: f64| frame_pose_at(&model, d, f, &step(&q, &v, t)).pos;
            let acc = (p(&mut data, h) - 2.0 * p(&mut data, 0.0) + p(&mut data, -h)) / (h * h);
            let w = |d: &mut Data, t: f64| {
                let qt = step(&q, &v, t);
                forward_kinematics(&model, d, &qt);
                forward_velocities(&model, d, &v);
                frame_velocity(&model, d, f).fixed_rows::<3>(3).into_owned()
            };
            let alpha = (w(&mut data, h) - w(&mut data, -h)) / (2.0 * h);
            let fd = [acc.x, acc.y, acc.z, alpha.x, alpha.y, alpha.z];
            assert_close(
                bias.as_slice(),
                &fd,
                1e-6,
                &format!("{name} {frame} J̇q̇ vs d²p/dt²"),
            );
        }
    }
}

#[test]
fn point_quantities_agree_with_a_frame_added_at_the_point() {
    let mut model = load("tree");
    let body = model.frames[model.frame_id("spinner").unwrap()].body;
    let local = Vec3::new(0.03, -0.05, 0.07);
    let probe = model
        .add_frame("probe", "spinner", Pose::new(Mat3::identity(), local))
        .unwrap();
    let mut data = Data::new(&model);
    let mut rng = Rng::new(7);
    for _ in 0..STATES {
        let (q, v, _) = rng.state(&model);
        forward_kinematics(&model, &mut data, &q);
        forward_velocities(&model, &mut data, &v);
        let point = data.body_pose[body.unwrap()].transform_point(&local);
        assert_close(
            point.as_slice(),
            data.frame_pose[probe].pos.as_slice(),
            1e-15,
            "point position",
        );
        let pv = point_velocity(&data, body, &point);
        assert_close(
            pv.as_slice(),
            frame_velocity(&model, &data, probe).as_slice(),
            1e-15,
            "point velocity",
        );
        let pa = point_bias_acceleration(&data, body, &point);
        assert_close(
            pa.as_slice(),
            frame_bias_acceleration(&model, &data, probe).as_slice(),
            1e-15,
            "point J̇q̇",
        );
    }
    // a point on the fixed base has no motion
    assert_eq!(
        point_velocity(&data, None, &Vec3::new(1.0, 2.0, 3.0)),
        Vec6::zeros()
    );
    assert_eq!(
        point_bias_acceleration(&data, None, &Vec3::new(1.0, 2.0, 3.0)),
        Vec6::zeros()
    );
}

#[test]
fn joint_placement_fast_paths_match_the_general_rotation() {
    // ±x, ±y, ±z axes take a shortcut; it must equal origin ∘ X_J(q) with Rodrigues' formula
    let origin = Pose::from_xyz_rpy([0.1, -0.2, 0.3], [0.4, -0.5, 0.6]);
    let mut axes: Vec<Vec3> = Vec::new();
    for k in 0..3 {
        for sign in [1.0, -1.0] {
            let mut a = Vec3::zeros();
            a[k] = sign;
            axes.push(a);
        }
    }
    axes.push(Vec3::new(0.3, -0.5, 0.8).normalize());
    axes.push(Vec3::new(0.0, 0.6, 0.8));
    for axis in axes {
        for kind in [JointKind::Revolute, JointKind::Prismatic] {
            let joint = Joint {
                name: "j".into(),
                kind,
                parent: None,
                origin,
                axis,
                limits: JointLimits::default(),
            };
            for q in [-2.5, -0.3, 0.0, 0.7, 3.0] {
                let fast = tandem::dynamics::kinematics::joint_placement(&joint, q);
                let reference =
                    origin.compose(&tandem::dynamics::kinematics::joint_motion(kind, &axis, q));
                assert_close(
                    fast.rot.as_slice(),
                    reference.rot.as_slice(),
                    1e-15,
                    &format!("{kind:?} {axis:?} {q}"),
                );
                assert_close(
                    fast.pos.as_slice(),
                    reference.pos.as_slice(),
                    1e-15,
                    &format!("{kind:?} {axis:?} {q}"),
                );
            }
        }
    }
}

#[test]
#[should_panic(expected = "create it with Data::new(&model) after the last add_frame")]
fn data_made_before_add_frame_is_refused_with_a_clear_message() {
    let mut model = load("planar3");
    let mut data = Data::new(&model);
    model.add_frame("late", "tip", Pose::IDENTITY).unwrap();
    forward_kinematics(&model, &mut data, &[0.0; 3]);
}
