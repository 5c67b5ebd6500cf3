//! Task-coordinate maps and the built-in trajectory: polar coordinates about a centre and the
//! paper's quintic circle.

use std::f64::consts::PI;

use crate::dynamics::{Mat3, Vec3};

/// Polar coordinates of a planar point about a centre, with their first and second derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolarMap {
    /// φ = atan2(y − c_y, x − c_x) in (−π, π] (not unwrapped), rad
    pub phi_wrapped: f64,
    /// r = |X − c|, m
    pub r: f64,
    /// J_p = ∂(φ, r)/∂(x, y) = [[−d_y/r², d_x/r²], [d_x/r, d_y/r]], (2 x 2)
    pub jac: [[f64; 2]; 2],
    /// J̇_p Ẋ = [−2 (d×Ẋ)(d·Ẋ)/r⁴; (d×Ẋ)²/r³], d × Ẋ = d_x ẏ − d_y ẋ, (2)
    pub jdot_xdot: [f64; 2],
    /// J_p⁻ᵀ = [[−d_y, d_x], [d_x/r, d_y/r]]: F_polar = J_p⁻ᵀ F_cart has the same power, (2 x 2)
    pub inv_t: [[f64; 2]; 2],
}

/// (φ, r) of point `p` with velocity `v` about `centre`; the radius used in the derivatives is
/// max(r, r_min) so that the map stays finite at the centre.
pub fn polar_map(centre: [f64; 2], p: [f64; 2], v: [f64; 2], r_min: f64) -> PolarMap {
    let (dx, dy) = (p[0] - centre[0], p[1] - centre[1]);
    let r_true = (dx * dx + dy * dy).sqrt();
    let r = r_true.max(r_min);
    // one division: 1/r, 1/r² (the products differ from the quotients by rounding only)
    let inv_r = 1.0 / r;
    let inv_r2 = inv_r * inv_r;
    let cross = dx * v[1] - dy * v[0];
    let dot = dx * v[0] + dy * v[1];
    PolarMap {
        phi_wrapped: dy.atan2(dx),
        r: r_true,
        jac: [[-dy * inv_r2, dx * inv_r2], [dx * inv_r, dy * inv_r]],
        jdot_xdot: [
            -2.0 * cross * dot * (inv_r2 * inv_r2),
            cross * cross * (inv_r2 * inv_r),
        ],
        // F_polar = J_p⁻ᵀ F_cart = [d × F (moment about the centre); d·F / r (radial force)]
        inv_t: [[-dy, dx], [dx * inv_r, dy * inv_r]],
    }
}

/// Unwraps φ continuously: the representative of `phi_wrapped` + 2πk nearest to `reference`.
#[inline]
pub fn unwrap_near(phi_wrapped: f64, reference: f64) -> f64 {
    let k = ((reference - phi_wrapped) / (2.0 * PI)).round();
    phi_wrapped + 2.0 * PI * k
}

/// The paper's end-effector trajectory (Section 5, eq. 19 as intended): φ_d = φ₀ + 2π(10s³ − 15s⁴ + 6s⁵),
/// s = clamp((t − t₀)/t_f, 0, 1), r_d = radius; returns ((φ_d, r_d), (φ̇_d, ṙ_d), (φ̈_d, r̈_d)).
pub fn paper_circle(
    t: f64,
    radius: f64,
    duration: f64,
    start_angle: f64,
    start_time: f64,
) -> ([f64; 2], [f64; 2], [f64; 2]) {
    let s = ((t - start_time) / duration).clamp(0.0, 1.0);
    let inside = t > start_time && t < start_time + duration;
    let sweep = 2.0 * PI;
    let phi = start_angle + sweep * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    let (dphi, ddphi) = if inside {
        (
            sweep * 30.0 * s * s * (1.0 - s) * (1.0 - s) / duration,
            sweep * 60.0 * s * (1.0 - 3.0 * s + 2.0 * s * s) / (duration * duration),
        )
    } else {
        (0.0, 0.0)
    };
    ([phi, radius], [dphi, 0.0], [ddphi, 0.0])
}

/// Rotation vector θ a of R = exp(θ [a]×), θ ∈ [0, π] (log map), world components.
pub fn rotation_log(r: &Mat3) -> Vec3 {
    let cos = ((r.trace() - 1.0) * 0.5).clamp(-1.0, 1.0);
    let theta = cos.acos();
    // R − Rᵀ = 2 sin θ [a]×
    let w = Vec3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    );
    if theta < 1e-5 {
        // θ/(2 sin θ) = 1/2 + θ²/12 + …
        return w * (0.5 + theta * theta / 12.0);
    }
    if theta < PI - 1e-3 {
        // sin θ = sin(acos c) = √((1 − c)(1 + c)), no libm call (1 − c is exact for c ≥ ½)
        let sin = ((1.0 - cos) * (1.0 + cos)).sqrt();
        return w * (theta / (2.0 * sin));
    }
    // near π: R + Rᵀ = 2(cos θ I + (1 − cos θ) a aᵀ); largest diagonal gives the best-conditioned axis
    let one_minus = 1.0 - cos;
    let k = (0..3)
        .max_by(|&i, &j| {
            r[(i, i)]
                .partial_cmp(&r[(j, j)])
                .unwrap_or(std::cmp::Ordering::Equal)
        })
        .unwrap_or(0);
    let mut a = Vec3::zeros();
    a[k] = ((r[(k, k)] - cos) / one_minus).max(0.0).sqrt();
    for i in 0..3 {
        if i != k {
            a[i] = (r[(i, k)] + r[(k, i)]) / (2.0 * one_minus * a[k]);
        }
    }
    let a = a.normalize();
    // the sign of the axis follows sin θ a = w/2
    if a.dot(&w) < 0.0 {
        -a * theta
    } else {
        a * theta
    }
}

/// R = exp([v]×), v = θ a a rotation vector: the dynamics' exponential map (Rodrigues).
pub use crate::dynamics::spatial::rotation_exp;
