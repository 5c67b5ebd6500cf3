//! Whether a plant configuration can be integrated (issue 21): the grasp springs are integrated
//! explicitly (semi-implicit Euler at substeps h ≤ `max_substep`), which is stable only for
//! (ω h)² + 2 γ h < 4, with ω² and γ the largest eigenvalues of K·A and C·A: K, C the grasp
//! stiffness and damping, A the mobility (inverse inertia) the springs act on, arms and object
//! together. A configuration beyond it (stiff springs, a long lever from the object to a grasp
//! because q0 and the object pose disagree, a large step) diverges within a few substeps, so it is
//! refused at initialization with the cause; so are start torques that no actuator could give.

use super::{MultiArmPlant, PlantError};
use crate::dynamics::spatial::Mat3;
use nalgebra::{DMatrix, SymmetricEigen};

/// Fraction of the stability bound a configuration may use (the state moves away from the
/// initial one, where the bound is evaluated).
pub const STABILITY_MARGIN: f64 = 0.9;
/// A torque above this multiple of the URDF effort limit is beyond any actuator of the arm.
pub const EFFORT_FACTOR: f64 = 10.0;
/// Torque bound of a joint whose URDF gives no effort limit, N.m.
pub const UNLIMITED_EFFORT: f64 = 1e6;

/// The largest torque joint `effort` can meaningfully be given, N.m.
pub fn torque_bound(effort: f64) -> f64 {
    if effort.is_finite() {
        EFFORT_FACTOR * effort
    } else {
        UNLIMITED_EFFORT
    }
}

fn skew(r: &crate::dynamics::spatial::Vec3) -> Mat3 {
    Mat3::new(0.0, -r.z, r.y, r.z, 0.0, -r.x, -r.y, r.x, 0.0)
}

/// The mobility A (6N x 6N) of the grasp-spring coordinates at the present state, world axes.
fn mobility(p: &MultiArmPlant) -> Option<DMatrix<f64>> {
    let n = p.arms.len();
    let mut a = DMatrix::zeros(6 * n, 6 * n);
    let o = &p.object;
    let j_world = o.rot * p.object_inertia * o.rot.transpose();
    let j_inv = j_world.try_inverse()?;
    let m_inv = 1.0 / p.config.object.mass;
    // G_k maps the object twist [v; ω] to the grasp point's: [v − S(r_k) ω; ω]
    let g: Vec<DMatrix<f64>> = p
        .arms
        .iter()
        .map(|arm| {
            let mut gk = DMatrix::identity(6, 6);
            gk.view_mut((0, 3), (3, 3))
                .copy_from(&(-skew(&(arm.grasp_point - o.pos))));
            gk
        })
        .collect();
    let mut mo_inv = DMatrix::zeros(6, 6);
    mo_inv.view_mut((0, 0), (3, 3)).fill_diagonal(m_inv);
    mo_inv.view_mut((3, 3), (3, 3)).copy_from(&j_inv);
    for (k, arm) in p.arms.iter().enumerate() {
        let m = arm.data.mass_matrix.clone().cholesky()?;
        // J in world axes: the arm's base rotation on the linear and the angular rows
        let mut jw = arm.jac.clone();
        let r = arm.base.rot;
        for rows in [0, 3] {
            for c in 0..jw.ncols() {
                let v = r * arm.jac.fixed_view::<3, 1>(rows, c).clone_owned();
                jw.fixed_view_mut::<3, 1>(rows, c).copy_from(&v);
            }
        }
        let arm_part = &jw * m.solve(&jw.transpose());
        let mut blk = a.view_mut((6 * k, 6 * k), (6, 6));
        blk += arm_part;
        for l in 0..n {
            let obj = &g[k] * &mo_inv * g[l].transpose();
            let mut blk = a.view_mut((6 * k, 6 * l), (6, 6));
            blk += obj;
        }
    }
    Some(a)
}

/// λ_max(S A S) with S = diag(√x, √x, √x, √y, √y, √y) per spring.
fn largest(a: &DMatrix<f64>, x: f64, y: f64) -> f64 {
    let s = DMatrix::from_fn(
        a.nrows(),
        1,
        |i, _| if i % 6 < 3 { x.sqrt() } else { y.sqrt() },
    );
    let sas = DMatrix::from_fn(a.nrows(), a.ncols(), |i, j| s[i] * a[(i, j)] * s[j]);
    if sas.iter().any(|x| !x.is_finite()) {
        return f64::INFINITY;
    }
    let sym = (&sas + sas.transpose()) * 0.5;
    SymmetricEigen::new(sym)
        .eigenvalues
        .iter()
        .copied()
        .fold(0.0, f64::max)
}

/// Refuses a plant whose start torques are beyond its actuators or whose grasp springs the
/// substep cannot integrate (see the module documentation).
pub fn check(p: &MultiArmPlant) -> Result<(), PlantError> {
    let param = |name: &str, value: String, bound: String| PlantError::Parameter {
        name: name.into(),
        value,
        bound,
    };
    for (k, arm) in p.arms.iter().enumerate() {
        for (i, (t, j)) in arm.holding_torque.iter().zip(&arm.model.joints).enumerate() {
            let b = torque_bound(j.limits.effort);
            if !(t.abs() <= b) {
                return Err(param(
                    "object.mass",
                    format!("{} kg", p.config.object.mass),
                    format!(
                        "holding it at rest at arm{}.q0 takes {t:.4e} N.m at joint {} ('{}'), beyond {EFFORT_FACTOR} x its effort limit ({b} N.m); lighten the object or change gravity or q0",
                        k + 1,
                        i + 1,
                        j.name
                    ),
                ));
            }
        }
    }
    let g = &p.config.grasp;
    let Some(a) = mobility(p) else {
        return Err(param(
            "object.inertia",
            "singular".into(),
            "the object's or an arm's inertia must be positive definite".into(),
        ));
    };
    let (w2, gamma) = (
        largest(&a, g.stiffness, g.angular_stiffness),
        largest(&a, g.damping, g.angular_damping),
    );
    let h = p.config.max_substep;
    let used = (w2 * h * h + 2.0 * gamma * h) / 4.0;
    if !(used <= STABILITY_MARGIN) {
        // the substep at which the configuration would use the margin
        let h_ok = {
            let (qa, qb, qc) = (w2, 2.0 * gamma, -4.0 * STABILITY_MARGIN);
            if qa > 0.0 {
                (-qb + (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa)
            } else {
                -qc / qb
            }
        };
        let lever = p
            .arms
            .iter()
            .map(|arm| (arm.grasp_point - p.object.pos).norm())
            .fold(0.0, f64::max);
        return Err(param(
            "max_substep",
            format!("{h} s"),
            format!(
                "the grasp springs cannot be integrated at this substep: fastest mode {:.4e} rad/s, damping rate {gamma:.4e} 1/s (grasp.stiffness {} N/m, grasp.angular_stiffness {} N.m/rad, grasp.damping {} N.s/m, grasp.angular_damping {} N.m.s/rad, longest lever from the object centre to a grasp {lever:.4} m: armK.q0 and object.xyz0/rpy0 must put the flanges on the object); it needs max_substep <= {h_ok:.3e} s",
                w2.sqrt(),
                g.stiffness,
                g.angular_stiffness,
                g.damping,
                g.angular_damping
            ),
        ));
    }
    Ok(())
}
