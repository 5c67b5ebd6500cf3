//! Property tests of the spatial algebra (poses, rotations, twists and wrenches).

use nalgebra::Rotation3;
use proptest::prelude::*;
use tandem::dynamics::spatial::*;

fn vec3(r: f64) -> impl Strategy<Value = Vec3> {
    (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn vec6(r: f64) -> impl Strategy<Value = Vec6> {
    (vec3(r), vec3(r)).prop_map(|(a, b)| join6(&a, &b))
}

fn unit3() -> impl Strategy<Value = Vec3> {
    vec3(1.0)
        .prop_filter("not too short", |v| v.norm() > 0.1)
        .prop_map(|v| v.normalize())
}

fn pose() -> impl Strategy<Value = Pose> {
    (vec3(std::f64::consts::PI), vec3(2.0))
        .prop_map(|(rpy, p)| Pose::new(rotation_from_rpy(rpy.x, rpy.y, rpy.z), p))
}

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| (x - y).abs() <= tol * (1.0 + y.abs()))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn compose_is_associative_and_acts_like_successive_maps(a in pose(), b in pose(), c in pose(), x in vec3(3.0)) {
        let left = a.compose(&b).compose(&c);
        let right = a.compose(&b.compose(&c));
        prop_assert!(close(left.rot.as_slice(), right.rot.as_slice(), 1e-14));
        prop_assert!(close(left.pos.as_slice(), right.pos.as_slice(), 1e-14));
        let mapped = a.compose(&b).transform_point(&x);
        prop_assert!(close(mapped.as_slice(), a.transform_point(&b.transform_point(&x)).as_slice(), 1e-14));
        prop_assert!(close(a.transform_vector(&x).as_slice(), (a.transform_point(&x) - a.pos).as_slice(), 1e-14));
    }

    #[test]
    fn inverse_undoes_a_pose(a in pose(), b in pose(), x in vec3(3.0)) {
        let id = a.compose(&a.inverse());
        prop_assert!(close(id.rot.as_slice(), Mat3::identity().as_slice(), 1e-14));
        prop_assert!(close(id.pos.as_slice(), &[0.0; 3], 1e-14));
        let back = a.inverse().transform_point(&a.transform_point(&x));
        prop_assert!(close(back.as_slice(), x.as_slice(), 1e-14));
        // (a b)⁻¹ = b⁻¹ a⁻¹
        let lhs = a.compose(&b).inverse();
        let rhs = b.inverse().compose(&a.inverse());
        prop_assert!(close(lhs.rot.as_slice(), rhs.rot.as_slice(), 1e-14) && close(lhs.pos.as_slice(), rhs.pos.as_slice(), 1e-14));
    }

    #[test]
    fn rpy_is_yaw_pitch_roll_about_fixed_axes(roll in -3.2..3.2f64, pitch in -3.2..3.2f64, yaw in -3.2..3.2f64) {
        let r = rotation_from_rpy(roll, pitch, yaw);
        let (x, y, z) = (Vec3::x(), Vec3::y(), Vec3::z());
        let composed = rotation_about_axis(&z, yaw) * rotation_about_axis(&y, pitch) * rotation_about_axis(&x, roll);
        prop_assert!(close(r.as_slice(), composed.as_slice(), 1e-14));
        let nalgebra = Rotation3::from_euler_angles(roll, pitch, yaw);
        prop_assert!(close(r.as_slice(), nalgebra.matrix().as_slice(), 1e-14));
        prop_assert!((r.transpose() * r - Mat3::identity()).amax() < 1e-14 && (r.determinant() - 1.0).abs() < 1e-14);
    }

    #[test]
    fn rodrigues_equals_the_matrix_exponential(axis in unit3(), angle in -7.0..7.0f64) {
        let r = rotation_about_axis(&axis, angle);
        let exp = (skew(&axis) * angle).exp();
        prop_assert!(close(r.as_slice(), exp.as_slice(), 1e-13));
        // the axis is fixed by the rotation
        prop_assert!(close((r * axis).as_slice(), axis.as_slice(), 1e-14));
    }

    #[test]
    fn skew_is_the_cross_product(a in vec3(3.0), b in vec3(3.0)) {
        prop_assert!(close((skew(&a) * b).as_slice(), a.cross(&b).as_slice(), 1e-15));
        prop_assert_eq!(skew(&a).transpose(), -skew(&a));
    }

    #[test]
    fn shifting_a_twist_and_a_wrench_to_the_same_point_preserves_power(v in vec6(3.0), h in vec6(3.0), r in vec3(2.0)) {
        let p0 = power(&h, &v);
        let p1 = power(&shift_wrench(&h, &r), &shift_twist(&v, &r));
        prop_assert!((p0 - p1).abs() <= 1e-12 * (1.0 + p0.abs()));
        // shifting by r then by −r is the identity
        prop_assert!(close(shift_twist(&shift_twist(&v, &r), &-r).as_slice(), v.as_slice(), 1e-14));
        prop_assert!(close(shift_wrench(&shift_wrench(&h, &r), &-r).as_slice(), h.as_slice(), 1e-14));
    }

    #[test]
    fn shift_twist_gives_the_velocity_of_the_shifted_point(w in vec3(2.0), v0 in vec3(2.0), r in vec3(2.0)) {
        // rigid motion x(t) with ẋ = v0 + ω × (x − o): the point o + r moves at v0 + ω × r
        let shifted = shift_twist(&join6(&v0, &w), &r);
        let (lin, ang) = split6(&shifted);
        prop_assert!(close(lin.as_slice(), (v0 + w.cross(&r)).as_slice(), 1e-15));
        prop_assert_eq!(ang, w);
    }

    #[test]
    fn rotating_twist_and_wrench_preserves_power(rpy in vec3(3.0), v in vec6(3.0), h in vec6(3.0)) {
        let r = rotation_from_rpy(rpy.x, rpy.y, rpy.z);
        let p0 = power(&h, &v);
        prop_assert!((power(&rotate6(&r, &h), &rotate6(&r, &v)) - p0).abs() <= 1e-12 * (1.0 + p0.abs()));
    }

    #[test]
    fn force_cross_is_the_negative_dual_of_motion_cross(a in vec6(3.0), m in vec6(3.0), h in vec6(3.0)) {
        // (a ×* h)ᵀ m = −hᵀ (a × m), i.e. ×* = −(×)ᵀ
        let lhs = power(&force_cross(&a, &h), &m);
        let rhs = -power(&h, &motion_cross(&a, &m));
        prop_assert!((lhs - rhs).abs() <= 1e-12 * (1.0 + lhs.abs()));
        // a × a = 0 and power of a wrench on its own twist's cross product
        prop_assert!(motion_cross(&a, &a).amax() < 1e-14);
        prop_assert!(power(&force_cross(&a, &h), &a).abs() < 1e-12 * (1.0 + h.norm() * a.norm() * a.norm()));
    }

    #[test]
    fn motion_cross_is_the_derivative_of_a_moving_twist(w in vec3(2.0), v0 in vec3(2.0), m in vec6(2.0)) {
        // d/dt [Ad_{exp(t a)} m] at t = 0 = a × m, with the adjoint of the pose (R, p) acting on
        // [v; ω] as [R v + p × R ω; R ω]
        let a = join6(&v0, &w);
        let adjoint = |t: f64| {
            let rot = (skew(&w) * t).exp();
            // exp of the twist: translation from the series Σ tᵏ S(ω)ᵏ⁻¹ v₀ / k!
            let mut pos = Vec3::zeros();
            let mut term = v0 * t;
            for k in 1..30 {
                pos += term;
                term = skew(&w) * term * t / (k as f64 + 1.0);
            }
            let (mv, mw) = split6(&m);
            join6(&(rot * mv + pos.cross(&(rot * mw))), &(rot * mw))
        };
        let h = 1e-6;
        let fd = (adjoint(h) - adjoint(-h)) / (2.0 * h);
        prop_assert!(close(fd.as_slice(), motion_cross(&a, &m).as_slice(), 1e-8));
    }

    #[test]
    fn split_and_join_round_trip(v in vec6(5.0)) {
        let (a, b) = split6(&v);
        prop_assert_eq!(join6(&a, &b), v);
    }

    #[test]
    fn orthonormalize_projects_onto_the_rotations(rpy in vec3(3.0), noise in vec3(1e-3)) {
        let r = rotation_from_rpy(rpy.x, rpy.y, rpy.z);
        let noisy = r + skew(&noise) * 0.3 + Mat3::from_diagonal(&noise);
        let fixed = orthonormalize(&noisy);
        prop_assert!((fixed.transpose() * fixed - Mat3::identity()).amax() < 1e-14);
        prop_assert!((fixed.determinant() - 1.0).abs() < 1e-14);
        prop_assert!((fixed - r).amax() < 1e-2);
        prop_assert!(close(orthonormalize(&r).as_slice(), r.as_slice(), 1e-14));
    }
}

#[test]
fn rpy_of_a_quarter_turn_about_each_axis() {
    let q = std::f64::consts::FRAC_PI_2;
    let rx = rotation_from_rpy(q, 0.0, 0.0);
    assert!(close((rx * Vec3::y()).as_slice(), &[0.0, 0.0, 1.0], 1e-15));
    let ry = rotation_from_rpy(0.0, q, 0.0);
    assert!(close((ry * Vec3::z()).as_slice(), &[1.0, 0.0, 0.0], 1e-15));
    let rz = rotation_from_rpy(0.0, 0.0, q);
    assert!(close((rz * Vec3::x()).as_slice(), &[0.0, 1.0, 0.0], 1e-15));
}

/// rpy in multiples of π/2 gives every one of the 24 quarter-turn rotations as an exact signed
/// permutation (entries 0 or ±1, no −0, one non-zero per row and column, det = +1), within 1e-15
/// of the rotation as computed.
#[test]
fn rpy_quarter_turns_are_exact_signed_permutations() {
    use std::f64::consts::{FRAC_PI_2, PI};
    let angles = [-PI, -FRAC_PI_2, 0.0, FRAC_PI_2, PI];
    let mut distinct: Vec<Mat3> = Vec::new();
    for r in angles {
        for p in angles {
            for y in angles {
                let m = rotation_from_rpy(r, p, y);
                assert!(
                    m.iter()
                        .all(|x| (*x == 0.0 && x.is_sign_positive()) || x.abs() == 1.0),
                    "{m}"
                );
                for i in 0..3 {
                    assert_eq!(m.row(i).iter().filter(|x| **x != 0.0).count(), 1);
                    assert_eq!(m.column(i).iter().filter(|x| **x != 0.0).count(), 1);
                }
                assert_eq!(m.determinant(), 1.0);
                assert!((m - rotation_from_rpy_unrounded(r, p, y)).amax() < 1e-15);
                if !distinct.contains(&m) {
                    distinct.push(m);
                }
            }
        }
    }
    assert_eq!(distinct.len(), 24);
}

/// Any rotation that is not a quarter turn to within the tolerance keeps every bit.
#[test]
fn rpy_off_quarter_turns_is_not_rounded() {
    let h = std::f64::consts::FRAC_PI_2;
    for (r, p, y) in [
        (h + 1e-9, 0.0, 0.0),
        (1e-8, 0.0, 0.0),
        (0.3, -1.2, 2.0),
        (h, 0.0, 1e-10),
        (h, h, 1e-11),
    ] {
        let (m, raw) = (
            rotation_from_rpy(r, p, y),
            rotation_from_rpy_unrounded(r, p, y),
        );
        assert!(
            m.iter()
                .zip(raw.iter())
                .all(|(a, b)| a.to_bits() == b.to_bits()),
            "({r}, {p}, {y})"
        );
    }
    assert!(QUARTER_TURN_TOLERANCE < 1e-10);
}
