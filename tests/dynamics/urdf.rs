//! The URDF loader: what it accepts (and how it reads it) and what it rejects, by name.

use crate::support::*;
use nalgebra::Rotation3;
use tandem::dynamics::*;

/// A one-link robot around `body` (the link element's content) and `joint` (the joint's content).
fn one_link(joint_type: &str, joint_extra: &str, body: &str) -> String {
    format!(
        r#"<robot name="r"><link name="base"/>
        <joint name="j1" type="{joint_type}"><parent link="base"/><child link="l1"/>
          <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>{joint_extra}</joint>
        <link name="l1">{body}</link></robot>"#
    )
}

const GOOD_INERTIAL: &str = r#"<inertial><origin xyz="0 0 0.1"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#;

fn error_of(urdf: &str) -> ModelError {
    match parse_urdf(urdf) {
        Ok(_) => panic!("accepted:\n{urdf}"),
        Err(e) => e,
    }
}

#[track_caller]
fn assert_names(err: &ModelError, words: &[&str]) {
    let text = err.to_string();
    for w in words {
        assert!(text.contains(w), "error '{text}' does not name '{w}'");
    }
}

#[test]
fn inertial_with_rpy_origin_and_off_diagonal_terms_is_rotated_into_the_link_frame() {
    // the loader must give the same body as a URDF with the inertia pre-rotated by hand,
    // R = Rz(yaw) Ry(pitch) Rx(roll) computed here with nalgebra's Euler angles
    let (roll, pitch, yaw) = (0.4, -0.3, 0.7);
    let inertia = Mat3::new(0.06, 0.004, -0.003, 0.004, 0.05, 0.002, -0.003, 0.002, 0.02);
    let r = *Rotation3::from_euler_angles(roll, pitch, yaw).matrix();
    let rotated = r * inertia * r.transpose();
    let inertial = |rpy: [f64; 3], i: &Mat3| {
        format!(
            r#"<inertial><origin xyz="0.02 0.01 0.15" rpy="{} {} {}"/><mass value="4"/>
            <inertia ixx="{:.17e}" ixy="{:.17e}" ixz="{:.17e}" iyy="{:.17e}" iyz="{:.17e}" izz="{:.17e}"/></inertial>"#,
            rpy[0],
            rpy[1],
            rpy[2],
            i[(0, 0)],
            i[(0, 1)],
            i[(0, 2)],
            i[(1, 1)],
            i[(1, 2)],
            i[(2, 2)]
        )
    };
    let with_rpy = parse_urdf(&one_link(
        "revolute",
        "",
        &inertial([roll, pitch, yaw], &inertia),
    ))
    .unwrap();
    let by_hand = parse_urdf(&one_link("revolute", "", &inertial([0.0; 3], &rotated))).unwrap();
    let (a, b) = (with_rpy.inertias[0], by_hand.inertias[0]);
    assert_close(
        a.inertia.as_slice(),
        b.inertia.as_slice(),
        1e-16,
        "rotated inertia",
    );
    assert_close(a.com.as_slice(), &[0.02, 0.01, 0.15], 0.0, "centre of mass");
    assert_eq!(a.mass, 4.0);
    assert!(
        a.inertia[(0, 1)] != 0.0 && a.inertia[(1, 2)] != 0.0,
        "off-diagonal terms kept"
    );
}

#[test]
fn fixed_links_merge_into_their_parent_body() {
    // link with a fixed child: the loaded body equals one link with the combined inertia,
    // computed here by the parallel-axis theorem
    let (m1, c1) = (2.0, Vec3::new(0.1, 0.0, 0.05));
    let (m2, offset, c2) = (0.5, Vec3::new(0.3, 0.0, 0.0), Vec3::new(0.0, 0.02, 0.0));
    let (i1, i2) = (
        Mat3::from_diagonal(&Vec3::new(0.01, 0.02, 0.03)),
        Mat3::from_diagonal(&Vec3::new(0.004, 0.005, 0.006)),
    );
    let urdf = r#"<robot name="r"><link name="base"/>
        <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
          <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
        <link name="l1"><inertial><origin xyz="0.1 0 0.05"/><mass value="2"/>
          <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link>
        <joint name="weld" type="fixed"><parent link="l1"/><child link="l2"/><origin xyz="0.3 0 0" rpy="0 0 0"/></joint>
        <link name="l2"><inertial><origin xyz="0 0.02 0"/><mass value="0.5"/>
          <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.006"/></inertial></link></robot>"#;
    let model = parse_urdf(urdf).unwrap();
    assert_eq!(model.nv, 1);
    let m = m1 + m2;
    let c2w = offset + c2;
    let com = (c1 * m1 + c2w * m2) / m;
    let steiner =
        |mass: f64, d: Vec3| (Mat3::identity() * d.norm_squared() - d * d.transpose()) * mass;
    let inertia = i1 + steiner(m1, c1 - com) + i2 + steiner(m2, c2w - com);
    let body = model.inertias[0];
    assert!((body.mass - m).abs() < 1e-15);
    assert_close(
        body.com.as_slice(),
        com.as_slice(),
        1e-15,
        "merged centre of mass",
    );
    assert_close(
        body.inertia.as_slice(),
        inertia.as_slice(),
        1e-15,
        "merged inertia",
    );
    // and the welded link survives as a frame of the same body
    let l2 = model.frame_id("l2").unwrap();
    assert_eq!(model.frames[l2].body, Some(0));
    assert_close(
        model.frames[l2].placement.pos.as_slice(),
        offset.as_slice(),
        0.0,
        "frame placement",
    );
}

#[test]
fn joint_types_axes_and_limits_are_read() {
    let model = load("tree");
    let j = |n: &str| &model.joints[model.joint_id(n).unwrap()];
    assert_eq!(j("j_slide").kind, JointKind::Prismatic);
    assert_eq!(j("j_spin").kind, JointKind::Revolute);
    assert_eq!(
        j("j_spin").limits.lower,
        f64::NEG_INFINITY,
        "continuous joints are unlimited"
    );
    assert_eq!(
        j("j_spin").limits.effort,
        f64::INFINITY,
        "no effort limit given"
    );
    let s = 0.5f64.sqrt();
    assert_close(
        j("j_slide").axis.as_slice(),
        &[s, s, 0.0],
        1e-15,
        "axis normalised",
    );
    assert_close(
        j("j_elbow").axis.as_slice(),
        &[0.0, 1.0, 0.0],
        0.0,
        "axis normalised",
    );
    let root = j("j_root");
    assert_close(
        root.axis.as_slice(),
        (Vec3::new(0.3, -0.5, 0.8) / 0.98f64.sqrt()).as_slice(),
        1e-15,
        "skewed axis",
    );
    assert_eq!(
        (
            root.limits.lower,
            root.limits.upper,
            root.limits.velocity,
            root.limits.effort
        ),
        (-2.5, 2.5, 3.0, 150.0)
    );
    assert_eq!(model.nv, 5);
    assert_eq!(model.frames.len(), 8, "every link is a frame");
    // parents precede children; branches hang off the trunk
    assert_eq!(j("j_elbow").parent, model.joint_id("j_root"));
    assert_eq!(j("j_slide").parent, model.joint_id("j_root"));
    let iiwa = load("iiwa14");
    assert_eq!(
        iiwa.effort_limits().as_slice(),
        &[320.0, 320.0, 176.0, 176.0, 110.0, 40.0, 40.0]
    );
    assert_eq!(iiwa.joints[0].limits.upper, 2.96705972839);
    assert_eq!(iiwa.joints[6].limits.velocity, 2.356194490192345);
    assert_eq!(iiwa.nv, 7);
    assert_eq!(
        iiwa.inertias.iter().map(|i| i.mass).sum::<f64>(),
        5.76 + 6.35 + 3.5 * 3.0 + 1.8 + 1.2,
        "link 0 stays on the base"
    );
}

#[test]
fn joint_origin_rpy_follows_the_urdf_convention() {
    // frame of l1 at q = 0 is Rz(yaw) Ry(pitch) Rx(roll), translated by xyz
    let urdf = r#"<robot name="r"><link name="base"/>
        <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
          <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.4 1.1"/><axis xyz="1 0 0"/></joint><link name="l1"/></robot>"#;
    let model = parse_urdf(urdf).unwrap();
    let mut data = Data::new(&model);
    forward_kinematics(&model, &mut data, &[0.0]);
    let expected = Rotation3::from_euler_angles(0.3, -0.4, 1.1);
    assert_close(
        data.body_pose[0].rot.as_slice(),
        expected.matrix().as_slice(),
        1e-15,
        "joint origin rpy",
    );
    assert_close(
        data.body_pose[0].pos.as_slice(),
        &[0.1, 0.2, 0.3],
        0.0,
        "joint origin xyz",
    );
    // the joint rotates about its axis expressed in the child frame
    forward_kinematics(&model, &mut data, &[0.5]);
    let expected = expected * Rotation3::from_axis_angle(&Vec3::x_axis(), 0.5);
    assert_close(
        data.body_pose[0].rot.as_slice(),
        expected.matrix().as_slice(),
        1e-15,
        "rotation about the axis",
    );
}

#[test]
fn mesh_paths_inside_the_folder_are_accepted() {
    let body = format!(
        r#"{GOOD_INERTIAL}<visual><geometry><mesh filename="meshes/l1.stl"/></geometry></visual>"#
    );
    assert!(parse_urdf(&one_link("revolute", "", &body)).is_ok());
}

#[test]
fn rejects_a_kinematic_loop() {
    let urdf = r#"<robot name="r"><link name="base"/><link name="a"/><link name="b"/>
        <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
        <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
        <joint name="j3" type="revolute"><parent link="b"/><child link="a"/><axis xyz="0 0 1"/></joint></robot>"#;
    let err = error_of(urdf);
    assert!(
        matches!(&err, ModelError::KinematicLoop { link } if link == "a"),
        "{err:?}"
    );
    assert_names(&err, &["'a'", "loop"]);
    // a loop detached from the root
    let urdf = r#"<robot name="r"><link name="base"/><link name="a"/><link name="b"/><link name="c"/>
        <joint name="j1" type="revolute"><parent link="base"/><child link="c"/><axis xyz="0 0 1"/></joint>
        <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
        <joint name="j3" type="revolute"><parent link="b"/><child link="a"/><axis xyz="0 0 1"/></joint></robot>"#;
    let err = error_of(urdf);
    assert_eq!(
        err,
        ModelError::Detached {
            link: "a".into(),
            root: "base".into()
        }
    );
    assert_names(
        &err,
        &["'a'", "not connected to the root link 'base'", "detached"],
    );
    // a joint that is its own parent
    let urdf = r#"<robot name="r"><link name="base"/><link name="a"/>
        <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
        <joint name="j2" type="revolute"><parent link="a"/><child link="a"/><axis xyz="0 0 1"/></joint></robot>"#;
    assert_names(&error_of(urdf), &["'a'", "loop"]);
}

#[test]
fn rejects_a_missing_parent_or_child_link() {
    let urdf = one_link("revolute", "", GOOD_INERTIAL)
        .replace(r#"<parent link="base"/>"#, r#"<parent link="bsae"/>"#);
    let err = error_of(&urdf);
    assert_eq!(
        err,
        ModelError::MissingLink {
            joint: "j1".into(),
            role: "parent",
            link: "bsae".into()
        }
    );
    assert_names(&err, &["'j1'", "parent", "'bsae'"]);
    let urdf = one_link("revolute", "", GOOD_INERTIAL)
        .replace(r#"<child link="l1"/>"#, r#"<child link="l9"/>"#);
    assert_names(&error_of(&urdf), &["'j1'", "child", "'l9'"]);
}

#[test]
fn rejects_a_negative_mass() {
    let body = GOOD_INERTIAL.replace(r#"<mass value="1"/>"#, r#"<mass value="-0.5"/>"#);
    let err = error_of(&one_link("revolute", "", &body));
    assert_eq!(
        err,
        ModelError::NegativeMass {
            link: "l1".into(),
            mass: -0.5
        }
    );
    assert_names(&err, &["'l1'", "-0.5"]);
}

#[test]
fn rejects_an_inertia_that_is_not_positive_definite() {
    let body = GOOD_INERTIAL.replace(r#"ixx="0.01""#, r#"ixx="-0.01""#);
    let err = error_of(&one_link("revolute", "", &body));
    assert!(
        matches!(&err, ModelError::InertiaNotPositiveDefinite { link, .. } if link == "l1"),
        "{err:?}"
    );
    assert_names(&err, &["'l1'", "positive definite"]);
    // positive diagonal but an indefinite matrix
    let body = GOOD_INERTIAL.replace(r#"ixy="0""#, r#"ixy="0.02""#);
    assert!(matches!(
        error_of(&one_link("revolute", "", &body)),
        ModelError::InertiaNotPositiveDefinite { .. }
    ));
    // positive definite but physically impossible (Ixx + Iyy < Izz)
    let body = GOOD_INERTIAL.replace(r#"izz="0.01""#, r#"izz="0.05""#);
    assert_names(
        &error_of(&one_link("revolute", "", &body)),
        &["'l1'", "triangle"],
    );
}

#[test]
fn rejects_an_unknown_joint_type() {
    let err = error_of(&one_link("ball", "", GOOD_INERTIAL));
    assert_eq!(
        err,
        ModelError::UnsupportedJointType {
            joint: "j1".into(),
            kind: "ball".into()
        }
    );
    assert_names(&err, &["'j1'", "'ball'"]);
}

#[test]
fn rejects_floating_planar_and_spherical_joints() {
    for kind in ["floating", "planar", "spherical"] {
        let err = error_of(&one_link(kind, "", GOOD_INERTIAL));
        assert_eq!(
            err,
            ModelError::UnsupportedJointType {
                joint: "j1".into(),
                kind: kind.into()
            },
            "{kind}"
        );
        assert_names(&err, &["'j1'", kind, "unsupported"]);
    }
}

#[test]
fn unknown_frames_are_reported_by_name() {
    let mut model = load("iiwa14");
    let err = model.frame_id("iiwa_link_eee").unwrap_err();
    assert_eq!(err, ModelError::UnknownFrame("iiwa_link_eee".into()));
    assert_names(&err, &["'iiwa_link_eee'", "does not exist"]);
    let err = model
        .add_frame("tcp", "no_such_link", Pose::IDENTITY)
        .unwrap_err();
    assert_names(&err, &["'no_such_link'"]);
    let err = model
        .add_frame("iiwa_link_3", "iiwa_link_ee", Pose::IDENTITY)
        .unwrap_err();
    assert_eq!(err, ModelError::DuplicateName("iiwa_link_3".into()));
}

#[test]
fn rejects_document_type_declarations_and_entities() {
    let doctype = format!(
        r#"<?xml version="1.0"?><!DOCTYPE robot [<!ENTITY m "1">]>{}"#,
        one_link("revolute", "", GOOD_INERTIAL)
    );
    let err = error_of(&doctype);
    assert!(matches!(err, ModelError::Unsafe(_)), "{err:?}");
    assert_names(&err, &["document type", "entities"]);
    let entity = one_link("revolute", "", GOOD_INERTIAL).replacen(
        "<robot",
        "<!ENTITY lol \"lol\"><robot",
        1,
    );
    assert!(matches!(error_of(&entity), ModelError::Unsafe(_)));
}

#[test]
fn rejects_mesh_paths_outside_the_folder() {
    for (file, cause) in [
        ("../../etc/passwd.stl", "outside the resources folder"),
        (
            "/etc/passwd",
            "outside the resources folder (absolute path or drive)",
        ),
        ("meshes/../../x.stl", "outside the resources folder"),
        (
            "C:\\x.stl",
            "outside the resources folder (absolute path or drive)",
        ),
        ("http://host/x.stl", "unsupported URI scheme"),
        (
            "package://ur_description/../../etc/x.stl",
            "outside its package",
        ),
        ("package:///x.stl", "without a package name"),
        ("package://ur_description", "without a package name"),
        // every percent-decoded form is checked as the plain one
        (
            "file://%2e%2e/%2e%2e/%2e%2e/etc/passwd",
            "with '..' in a file:// URI (percent-decoded: 'file://../../../etc/passwd')",
        ),
        ("file://../../etc/passwd", "with '..' in a file:// URI"),
        (
            "file:///opt/ros/../../etc/passwd",
            "with '..' in a file:// URI",
        ),
        (
            "%2Fetc/passwd",
            "outside the resources folder (absolute path or drive) (percent-decoded: '/etc/passwd')",
        ),
        (
            "%2e%2e/%2e%2e/etc/passwd.stl",
            "('..' climbs above it) (percent-decoded: '../../etc/passwd.stl')",
        ),
        (
            "meshes/%2E%2E/%2e%2E/x.stl",
            "outside the resources folder ('..' climbs above it)",
        ),
        (
            "..%2F..%2Fx.stl",
            "outside the resources folder ('..' climbs above it)",
        ),
        (
            "..%5C..%5Cx.stl",
            "outside the resources folder ('..' climbs above it)",
        ),
        ("%252e%252e/x.stl", "(percent-decoded: '../x.stl')"),
        ("C%3A%5Cx.stl", "absolute path or drive"),
        (
            "package://ur_description/%2e%2e/%2e%2e/x.stl",
            "outside its package",
        ),
        ("http%3A//host/x.stl", "unsupported URI scheme"),
        ("meshes/a%00.stl", "NUL"),
    ] {
        let body = format!(
            r#"{GOOD_INERTIAL}<collision><geometry><mesh filename="{file}"/></geometry></collision>"#
        );
        let err = error_of(&one_link("revolute", "", &body));
        assert!(matches!(err, ModelError::Unsafe(_)), "{file}: {err:?}");
        assert_names(&err, &["link 'l1'", &format!("mesh '{file}'"), cause]);
    }
}

#[test]
fn package_and_file_mesh_uris_are_accepted_as_names() {
    // ROS visualisers resolve them; the loader never opens a mesh (the hostile-resources test
    // traces the file system calls)
    for file in [
        "package://ur_description/meshes/ur5e/visual/base.dae",
        "package://ur_description/meshes/../meshes/ur5e/collision/base.stl",
        "file:///opt/ros/share/ur_description/meshes/base.stl",
        "file://meshes/base.stl",
        "file:///opt/ros/share/ur%20description/meshes/base.stl",
        "meshes/a%20b.stl",
        "meshes/100%.stl",
    ] {
        let body = format!(
            r#"{GOOD_INERTIAL}<visual><geometry><mesh filename="{file}"/></geometry></visual>
            <collision><geometry><mesh filename="{file}" scale="0.001 0.001 0.001"/></geometry></collision>"#
        );
        let model =
            parse_urdf(&one_link("revolute", "", &body)).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert_eq!((model.nv, model.inertias[0].mass), (1, 1.0), "{file}");
    }
}

#[test]
fn rejects_other_malformed_input_by_name() {
    let err = error_of(
        &one_link("revolute", "", GOOD_INERTIAL)
            .replace(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 0 0"/>"#),
    );
    assert_eq!(err, ModelError::ZeroAxis { joint: "j1".into() });
    let err = error_of(&one_link(
        "revolute",
        r#"<limit lower="1" upper="-1" effort="1" velocity="1"/>"#,
        GOOD_INERTIAL,
    ));
    assert_names(&err, &["'j1'", "lower 1", "upper -1"]);
    let err = error_of(&one_link(
        "revolute",
        r#"<limit lower="-1" upper="1" effort="-5" velocity="1"/>"#,
        GOOD_INERTIAL,
    ));
    assert_names(&err, &["'j1'", "effort -5"]);
    let err = error_of(&one_link(
        "revolute",
        "",
        &GOOD_INERTIAL.replace(r#"<mass value="1"/>"#, r#"<mass value="NaN"/>"#),
    ));
    assert_names(&err, &["'l1'", "mass"]);
    let err = error_of(&one_link("revolute", "", GOOD_INERTIAL).replace(
        r#"xyz="0 0 0.1" rpy="0 0 0""#,
        r#"xyz="0 inf 0.1" rpy="0 0 0""#,
    ));
    assert_names(&err, &["joint 'j1' origin"]);
    let err = error_of(&one_link("fixed", "", GOOD_INERTIAL));
    assert_eq!(err, ModelError::NoJoints);
    assert!(
        matches!(error_of("<robot name='r'><link name='a'/><link name='a'/></robot>"), ModelError::DuplicateName(n) if n == "a")
    );
    assert!(matches!(
        error_of("<robot name='r'><link name='a'/><link name='b'/></robot>"),
        ModelError::SeveralRoots(..)
    ));
    assert!(matches!(
        error_of("<robot name='r'><link name='a'"),
        ModelError::Parse(_)
    ));
    // a joint definition without a type
    let untyped = one_link("revolute", "", GOOD_INERTIAL).replace(r#" type="revolute""#, "");
    assert!(matches!(error_of(&untyped), ModelError::Parse(_)));
}

#[test]
fn rejects_oversized_input() {
    let mut text = one_link("revolute", "", GOOD_INERTIAL);
    text.push_str(&" ".repeat(tandem::dynamics::urdf::MAX_URDF_BYTES));
    assert!(matches!(error_of(&text), ModelError::Unsafe(m) if m.contains("bytes")));
}

/// ROS blocks that hold `<joint>` elements which are not joint definitions (all at once).
const ROS_BLOCKS: &str = r#"
    <transmission name="t1"><type>transmission_interface/SimpleTransmission</type>
      <joint name="j1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
      <actuator name="m1"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
    <ros2_control name="r" type="system"><hardware><plugin>mock_components/GenericSystem</plugin></hardware>
      <joint name="j1"><command_interface name="effort"><param name="min">-10</param><param name="max">10</param></command_interface>
        <state_interface name="position"><param name="initial_value">0.0</param></state_interface>
        <state_interface name="velocity"/></joint></ros2_control>
    <gazebo reference="l1"><material>Gazebo/Orange</material><selfCollide>true</selfCollide></gazebo>
    <gazebo><plugin name="gazebo_ros2_control" filename="libgazebo_ros2_control.so">
      <parameters>controllers.yaml</parameters></plugin>
      <joint name="sdf_ball" type="ball"><parent>base</parent><child>l1</child><pose>0 0 0.1 0 0 0</pose>
        <axis><xyz>0 0 1</xyz><limit><lower>-1</lower><upper>1</upper></limit></axis></joint>
      <link name="sdf_link"><pose>0 0 0 0 0 0</pose></link></gazebo>"#;

/// The parts of two models that the blocks above could disturb.
#[track_caller]
fn assert_same_model(a: &Model, b: &Model) {
    assert_eq!((a.nv, a.frames.len()), (b.nv, b.frames.len()));
    for (x, y) in a.joints.iter().zip(&b.joints) {
        assert_eq!(
            (&x.name, x.kind, x.parent, x.axis, x.limits),
            (&y.name, y.kind, y.parent, y.axis, y.limits)
        );
    }
    assert_eq!(a.inertias, b.inertias);
}

#[test]
fn transmission_ros2_control_and_gazebo_blocks_are_ignored() {
    let plain = one_link(
        "revolute",
        r#"<limit lower="-1" upper="1" effort="10" velocity="2"/>"#,
        GOOD_INERTIAL,
    );
    let ros = plain.replace("</robot>", &format!("{ROS_BLOCKS}</robot>"));
    // urdf-rs itself keeps only the <robot>'s own links and joints
    let robot = urdf_rs::read_from_string(&ros).unwrap_or_else(|e| panic!("urdf-rs: {e}"));
    let names = |v: &[String]| v.join(",");
    assert_eq!(
        names(
            &robot
                .links
                .iter()
                .map(|l| l.name.clone())
                .collect::<Vec<_>>()
        ),
        "base,l1"
    );
    assert_eq!(
        names(
            &robot
                .joints
                .iter()
                .map(|j| j.name.clone())
                .collect::<Vec<_>>()
        ),
        "j1"
    );
    // and the loader builds the same model as without the blocks, before or after the links
    let before = plain.replacen("<link", &format!("{ROS_BLOCKS}<link"), 1);
    for text in [&ros, &before] {
        let model = parse_urdf(text).unwrap_or_else(|e| panic!("{e}"));
        assert_same_model(&model, &parse_urdf(&plain).unwrap());
    }
}

#[test]
fn commented_out_and_cdata_joints_are_not_definitions() {
    let hidden = r#"<!-- an old ball joint, kept for reference:
        <joint name="j_old" type="ball"><parent link="base"/><child link="l1"/></joint> -->
        <![CDATA[<joint name="j_cdata" type="planar"/>]]>"#;
    let plain = one_link("revolute", "", GOOD_INERTIAL);
    let model = parse_urdf(&plain.replace("</robot>", &format!("{hidden}</robot>")))
        .unwrap_or_else(|e| panic!("{e}"));
    assert_same_model(&model, &parse_urdf(&plain).unwrap());
    // a comment inside the joint itself, too
    let inside = one_link(
        "revolute",
        r#"<!-- <joint name="x" type="ball"/> -->"#,
        GOOD_INERTIAL,
    );
    assert_eq!(parse_urdf(&inside).unwrap().nv, 1);
}

#[test]
fn mimic_joints_are_refused_by_name() {
    let urdf = r#"<robot name="gripper"><link name="base"/>
        <joint name="finger_left" type="prismatic"><parent link="base"/><child link="l"/><axis xyz="0 1 0"/>
          <limit lower="0" upper="0.04" effort="20" velocity="0.1"/></joint>
        <link name="l"/>
        <joint name="finger_right" type="prismatic"><parent link="base"/><child link="r"/><axis xyz="0 -1 0"/>
          <limit lower="0" upper="0.04" effort="20" velocity="0.1"/><mimic joint="finger_left" multiplier="1" offset="0"/></joint>
        <link name="r"/></robot>"#;
    let err = error_of(urdf);
    assert_eq!(
        err,
        ModelError::MimicJoint {
            joint: "finger_right".into(),
            mimics: "finger_left".into()
        }
    );
    assert_names(
        &err,
        &[
            "joint 'finger_right'",
            "'finger_left'",
            "mimic joints are not supported",
        ],
    );
}

#[test]
fn rejects_a_document_that_is_not_one_robot() {
    assert_names(
        &error_of(r#"<sdf version="1.6"><model name="m"/></sdf>"#),
        &["root element", "<sdf>", "<robot>"],
    );
    let two = format!(
        "{}<robot name='b'/>",
        one_link("revolute", "", GOOD_INERTIAL)
    );
    assert_names(&error_of(&two), &["more than one root element"]);
    // a syntax error names its line
    let broken = one_link("revolute", "", GOOD_INERTIAL)
        .replace("<child link=\"l1\"/>", "<child link=\"l1\">");
    assert_names(&error_of(&broken), &["could not be parsed", "line 3"]);
}

#[test]
fn load_urdf_file_names_the_file() {
    let path = std::env::temp_dir().join(format!("tandem-urdf-test-{}.urdf", std::process::id()));
    std::fs::write(&path, one_link("ball", "", GOOD_INERTIAL)).unwrap();
    let err = load_urdf_file(&path).unwrap_err();
    std::fs::remove_file(&path).unwrap();
    assert!(
        matches!(&err, ModelError::InFile { error, .. } if matches!(**error, ModelError::UnsupportedJointType { .. }))
    );
    assert_names(&err, &[&path.display().to_string(), "joint 'j1'", "'ball'"]);
    let missing = load_urdf_file(&path).unwrap_err();
    assert_names(&missing, &[&path.display().to_string(), "No such file"]);
}

/// A massless link with rotational inertia welded to another massless link keeps it: M equals
/// that of the same arm with the two links written as one body by hand (inertia rotated into the
/// body frame here with nalgebra), and differs from the arm without the welded inertia.
#[test]
fn zero_mass_links_keep_their_inertia_through_a_fixed_joint() {
    let (roll, pitch, yaw) = (0.3, -0.5, 0.9);
    let tip = Mat3::new(0.2, 0.01, -0.02, 0.01, 0.15, 0.03, -0.02, 0.03, 0.1);
    let r = *Rotation3::from_euler_angles(roll, pitch, yaw).matrix();
    let l1 = Mat3::new(0.05, 0.0, 0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 0.08);
    let inertia = |i: &Mat3| {
        format!(
            r#"<inertia ixx="{:.17e}" ixy="{:.17e}" ixz="{:.17e}" iyy="{:.17e}" iyz="{:.17e}" izz="{:.17e}"/>"#,
            i[(0, 0)],
            i[(0, 1)],
            i[(0, 2)],
            i[(1, 1)],
            i[(1, 2)],
            i[(2, 2)]
        )
    };
    let arm = |l1_inertia: &Mat3, welded: Option<&Mat3>| {
        let (weld, j2_parent) = match welded {
            Some(t) => (
                format!(
                    r#"<joint name="weld" type="fixed"><parent link="l1"/><child link="tip"/><origin xyz="0 0 0" rpy="{roll} {pitch} {yaw}"/></joint>
                    <link name="tip"><inertial><mass value="0"/>{}</inertial></link>"#,
                    inertia(t)
                ),
                "tip",
            ),
            None => (String::new(), "l1"),
        };
        // j2's origin in its parent frame: the same place in l1 either way
        let rpy = if welded.is_some() {
            "0 0 0".to_string()
        } else {
            format!("{roll} {pitch} {yaw}")
        };
        format!(
            r#"<robot name="r"><link name="base"/>
            <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
            <link name="l1"><inertial><mass value="0"/>{}</inertial></link>{weld}
            <joint name="j2" type="revolute"><parent link="{j2_parent}"/><child link="l2"/><origin xyz="0 0 0" rpy="{rpy}"/><axis xyz="1 0 0"/></joint>
            <link name="l2"><inertial><origin xyz="0 0.3 0"/><mass value="1.5"/>{}</inertial></link></robot>"#,
            inertia(l1_inertia),
            inertia(&Mat3::from_diagonal(&Vec3::new(0.01, 0.02, 0.02)))
        )
    };
    let welded = parse_urdf(&arm(&l1, Some(&tip))).unwrap();
    let by_hand = parse_urdf(&arm(&(l1 + r * tip * r.transpose()), None)).unwrap();
    let without_tip = parse_urdf(&arm(&l1, None)).unwrap();
    let mass_matrix = |m: &Model, q: &[f64]| crba(m, &mut Data::new(m), q).clone();
    for q in [[0.0, 0.0], [0.4, -1.1], [2.0, 0.7]] {
        let (a, b) = (mass_matrix(&welded, &q), mass_matrix(&by_hand, &q));
        assert_close(
            a.as_slice(),
            b.as_slice(),
            1e-14,
            "M with the welded massless link",
        );
        let lost = (&a - mass_matrix(&without_tip, &q)).abs().max();
        assert!(
            lost > 0.05,
            "the welded inertia must be visible in M ({lost})"
        );
    }
}

/// A number list with a token that is not a number, the wrong count of numbers, or a number
/// with a unit is an error naming the link or joint, the element and the token.
#[test]
fn number_lists_with_a_bad_token_are_refused_by_element() {
    let axis = |xyz: &str| {
        one_link("revolute", "", GOOD_INERTIAL)
            .replace(r#"<axis xyz="0 0 1"/>"#, &format!(r#"<axis xyz="{xyz}"/>"#))
    };
    let cases = [
        (
            axis("1 O 0"),
            &["joint 'j1'", "<axis xyz=\"1 O 0\">", "'O' is not a number"][..],
        ),
        (axis("1 O 0 1"), &["joint 'j1'", "'O' is not a number"][..]),
        (
            axis("1 0"),
            &["joint 'j1'", "<axis", "2 numbers where 3 are expected"][..],
        ),
        (
            one_link("revolute", "", GOOD_INERTIAL).replace(
                r#"xyz="0 0 0.1" rpy="0 0 0""#,
                r#"xyz="0.1 0.2 oops 0.3" rpy="0 0 0""#,
            ),
            &["joint 'j1'", "<origin xyz=", "'oops' is not a number"][..],
        ),
        (
            one_link(
                "revolute",
                "",
                &GOOD_INERTIAL.replace(r#"<mass value="1"/>"#, r#"<mass value="1.5kg"/>"#),
            ),
            &[
                "link 'l1'",
                "<mass value=\"1.5kg\">",
                "'1.5kg' is not a number",
            ][..],
        ),
        (
            one_link(
                "revolute",
                "",
                &GOOD_INERTIAL.replace(r#"ixx="0.01""#, r#"ixx="0.01 0.02""#),
            ),
            &[
                "link 'l1'",
                "<inertia ixx=",
                "2 numbers where 1 are expected",
            ][..],
        ),
        (
            one_link(
                "revolute",
                r#"<limit lower="-1" upper="1" effort="10Nm" velocity="1"/>"#,
                GOOD_INERTIAL,
            ),
            &["joint 'j1'", "<limit effort=", "'10Nm' is not a number"][..],
        ),
        (
            one_link(
                "revolute",
                "",
                &format!(
                    r#"{GOOD_INERTIAL}<visual><geometry><box size="0.1 0.1"/></geometry><material name="m"><color rgba="1 0 0 x"/></material></visual>"#
                ),
            ),
            &["link 'l1'", "<box size=", "2 numbers where 3"][..],
        ),
    ];
    for (urdf, words) in &cases {
        let err = error_of(urdf);
        assert!(matches!(err, ModelError::Parse(_)), "{err:?}");
        assert_names(&err, words);
    }
    // numbers as URDFs write them stay accepted
    let ok = one_link(
        "revolute",
        r#"<limit lower="-1.5e0" upper="+1.5" effort="1E2" velocity=" 3 "/>"#,
        GOOD_INERTIAL,
    )
    .replace(
        r#"<axis xyz="0 0 1"/>"#,
        r#"<axis xyz="  0	0
        1 "/>"#,
    );
    assert!(parse_urdf(&ok).is_ok(), "{:?}", parse_urdf(&ok).err());
}

/// Files that are not robots get an error that says what they are not.
#[test]
fn files_without_a_robot_tree_name_the_cause() {
    let err = error_of(r#"<robot name="empty"></robot>"#);
    assert_eq!(err, ModelError::NoLinks);
    assert_names(&err, &["no <link>"]);
    let mjcf = r#"<mujoco model="arm"><worldbody><body name="l1"><joint name="j1" type="hinge"/></body></worldbody></mujoco>"#;
    assert_names(&error_of(mjcf), &["root element is <mujoco>, not <robot>"]);
    let untyped = one_link("revolute", "", GOOD_INERTIAL).replace(r#" type="revolute""#, "");
    assert_names(
        &error_of(&untyped),
        &["line 2", "joint 'j1'", "has no type attribute"],
    );
}
