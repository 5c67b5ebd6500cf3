//! Smooth parameter changes: the continuous tunables (gains, impedances, null-space stiffness and
//! damping) move to a new value through a first-order filter, x ← x + a (x* − x) per period with
//! a = 1 − e^(−h/τ), so that a gain set while stepping changes the torque by a fraction a of the
//! jump an immediate change would give. The discrete tunables (limits, switches, bias, posture,
//! fault policy) take effect at once. τ = 0 is immediate.
//!
//! Every blend of two valid parameter sets is valid: the blended matrices are convex combinations
//! of symmetric positive definite ones, the scalars of positive ones.

use super::config::MultiArmParams;
use crate::dynamics::spatial::Mat3;

/// Calls `f(x, x*)` on every continuous tunable of `cur` and its target in `target`.
fn each_continuous(
    cur: &mut MultiArmParams,
    target: &MultiArmParams,
    mut f: impl FnMut(&mut f64, f64),
) {
    let mut mat = |a: &mut Mat3, b: &Mat3| {
        for (x, y) in a.iter_mut().zip(b.iter()) {
            f(x, *y);
        }
    };
    let (g, t) = (&mut cur.gains, &target.gains);
    mat(&mut g.kp_pos, &t.kp_pos);
    mat(&mut g.kv_pos, &t.kv_pos);
    mat(&mut g.kp_ori, &t.kp_ori);
    mat(&mut g.kv_ori, &t.kv_ori);
    let (o, t) = (&mut cur.object, &target.object);
    mat(&mut o.damping_p, &t.damping_p);
    mat(&mut o.stiffness_p, &t.stiffness_p);
    mat(&mut o.damping_eps, &t.damping_eps);
    mat(&mut o.stiffness_eps, &t.stiffness_eps);
    for (i, t) in [
        (&mut cur.internal_p, &target.internal_p),
        (&mut cur.internal_eps, &target.internal_eps),
    ] {
        mat(&mut i.mass, &t.mass);
        mat(&mut i.damping, &t.damping);
        mat(&mut i.stiffness, &t.stiffness);
    }
    let mut scalars = |a: &mut f64, b: f64| f(a, b);
    scalars(&mut o.alpha_p, t.alpha_p);
    scalars(&mut o.alpha_eps, t.alpha_eps);
    for (a, t) in cur.arms.iter_mut().zip(&target.arms) {
        for (x, y) in a.null_stiffness.iter_mut().zip(t.null_stiffness.iter()) {
            f(x, *y);
        }
        for (x, y) in a.null_damping.iter_mut().zip(t.null_damping.iter()) {
            f(x, *y);
        }
    }
}

/// `target` with the continuous tunables of `current` (what takes effect at once when `target`
/// is set while `current` is in force). Allocates (outside the step).
pub fn with_continuous_of(target: &MultiArmParams, current: &MultiArmParams) -> MultiArmParams {
    let mut out = target.clone();
    each_continuous(&mut out, current, |x, y| *x = y);
    out
}

/// One period of the filter with gain `a` ∈ (0, 1]: every continuous tunable of `cur` moves by
/// a (x* − x); once every one is within 1e-12 (relative, 1e-15 absolute) of its target it is set
/// to the target exactly and `true` is returned. Allocation-free.
pub fn blend_toward(cur: &mut MultiArmParams, target: &MultiArmParams, a: f64) -> bool {
    let mut done = true;
    each_continuous(cur, target, |x, y| {
        *x += a * (y - *x);
        if (y - *x).abs() > 1e-12 * y.abs() + 1e-15 {
            done = false;
        }
    });
    if done {
        each_continuous(cur, target, |x, y| *x = y);
    }
    done
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blend_converges_and_ends_exactly_at_the_target() {
        let cfg = crate::control::multi_arm::config::MultiArmConfig::from_file(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("configs/MultiArmImpedance.toml"),
        )
        .unwrap();
        let ctrl = crate::control::multi_arm::MultiArmController::new(
            &cfg,
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")),
        )
        .unwrap();
        let start = ctrl.params().clone();
        let mut target = start.clone();
        target.object.stiffness_p *= 2.0;
        target.torque_rate = 123.0;
        let mut cur = with_continuous_of(&target, &start);
        // the discrete part at once, the continuous part not yet
        assert_eq!(cur.torque_rate, 123.0);
        assert_eq!(cur.object.stiffness_p, start.object.stiffness_p);
        let a = 0.02;
        assert!(!blend_toward(&mut cur, &target, a));
        let k0 = start.object.stiffness_p[(0, 0)];
        assert!((cur.object.stiffness_p[(0, 0)] - (k0 + a * k0)).abs() < 1e-9);
        let mut n = 1;
        while !blend_toward(&mut cur, &target, a) {
            n += 1;
            assert!(n < 10_000);
        }
        assert_eq!(cur, target);
        // (1 − a)^n k0 < 1e-12 · 2 k0 at the end: n ≈ ln(5e-13)/ln(0.98)
        assert!((1300..1500).contains(&n), "{n}");
    }
}
