//! The built-in quintic trajectory: boundary conditions, consistency of ω and ω̇ with Q(t), and
//! sign continuity across segments through 180°.

use tandem::control::multi_arm::orientation::Quaternion;
use tandem::control::multi_arm::trajectory::{
    PiecewiseTrajectory, QuinticSegment, Waypoint, quintic,
};
use tandem::dynamics::spatial::Vec3;

#[test]
fn quintic_boundary_conditions() {
    assert_eq!(quintic(0.0), (0.0, 0.0, 0.0));
    let (s, ds, dds) = quintic(1.0);
    assert!((s - 1.0).abs() < 1e-15 && ds.abs() < 1e-15 && dds.abs() < 1e-12);
    let (s, ds, _) = quintic(0.5);
    assert!((s - 0.5).abs() < 1e-15 && (ds - 1.875).abs() < 1e-15);
}

#[test]
fn segment_velocities_are_consistent_with_the_pose() {
    let seg = QuinticSegment::new(
        Vec3::new(0.6, 0.0, 0.5),
        Quaternion::from_rpy([0.1, 0.2, 0.3]),
        Vec3::new(0.6, 0.0, 0.7),
        Quaternion::from_rpy([0.1, 0.2, 0.3 + 60f64.to_radians()]),
        2.0,
    );
    assert!((seg.angle() - 60f64.to_radians()).abs() < 1e-12);
    let h = 1e-5;
    let mut worst = 0.0f64;
    for i in 1..40 {
        let t = 0.05 * i as f64;
        let (m, mp, mm) = (seg.evaluate(t), seg.evaluate(t + h), seg.evaluate(t - h));
        let dr = mp.quat.to_rotation_matrix() * mm.quat.to_rotation_matrix().transpose();
        let w_fd = Quaternion::from_rotation_matrix(&dr).to_rotation_vector() / (2.0 * h);
        let e = [
            ((mp.pos - mm.pos) / (2.0 * h) - m.lin_vel).norm(),
            ((mp.lin_vel - mm.lin_vel) / (2.0 * h) - m.lin_acc).norm(),
            (w_fd - m.ang_vel).norm(),
            ((mp.ang_vel - mm.ang_vel) / (2.0 * h) - m.ang_acc).norm(),
        ];
        worst = e.iter().copied().fold(worst, f64::max);
    }
    assert!(worst < 1e-8, "{worst}");
    let end = seg.evaluate(5.0);
    assert!((end.pos - Vec3::new(0.6, 0.0, 0.7)).norm() < 1e-15);
    assert_eq!(end.lin_vel, Vec3::zeros());
    assert_eq!(end.ang_vel, Vec3::zeros());
}

/// Three 70° segments about a skew axis (210° in all): the quaternion never flips sign.
#[test]
fn piecewise_trajectory_through_180_degrees_never_flips() {
    let axis = Vec3::new(1.0, 1.0, -0.5).normalize();
    let start = Quaternion::IDENTITY;
    let wps: Vec<Waypoint> = (1..=3)
        .map(|i| Waypoint {
            pos: Vec3::new(0.0, 0.0, 0.05 * i as f64),
            quat: Quaternion::from_axis_angle(&axis, 70f64.to_radians() * i as f64),
            duration: 1.0,
        })
        .collect();
    let traj = PiecewiseTrajectory::new(0.5, Vec3::zeros(), start, &wps, false);
    assert!((traj.duration() - 3.0).abs() < 1e-15);
    let mut prev = traj.evaluate(0.0).quat;
    for i in 0..=4000 {
        let t = i as f64 * 1e-3;
        let m = traj.evaluate(t);
        assert!(m.quat.dot(&prev) > 0.999, "flip at t = {t}");
        prev = m.quat;
        // angle from the start grows monotonically to 210°
        let angle = 2.0 * m.quat.eps.norm().atan2(m.quat.eta);
        let expected = if t <= 0.5 {
            0.0
        } else {
            70f64.to_radians() * ((t - 0.5).floor() + quintic((t - 0.5).fract()).0).min(3.0)
        };
        if t < 3.5 {
            assert!(
                (angle - expected).abs() < 1e-9,
                "t = {t}: {angle} vs {expected}"
            );
        }
    }
    let end = traj.evaluate(10.0);
    assert!(
        end.quat.eta < 0.0,
        "210° has η < 0 on the continuous branch"
    );
    // relative waypoints restart from a new pose without allocation-relevant changes
    let mut rel = PiecewiseTrajectory::new(
        0.0,
        Vec3::zeros(),
        start,
        &[Waypoint {
            pos: Vec3::new(0.0, 0.0, 0.1),
            quat: Quaternion::from_rpy([0.0, 0.0, 0.5]),
            duration: 1.0,
        }],
        true,
    );
    let q0 = Quaternion::from_rpy([0.3, 0.0, 0.0]);
    rel.restart_from(Vec3::new(1.0, 2.0, 3.0), q0);
    let g = rel.evaluate(2.0);
    assert!((g.pos - Vec3::new(1.0, 2.0, 3.1)).norm() < 1e-15);
    let expect = Quaternion::from_rpy([0.0, 0.0, 0.5]).mul(&q0);
    assert!(g.quat.dot(&expect).abs() > 1.0 - 1e-14);
}
