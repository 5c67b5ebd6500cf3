//! Unit quaternions (Euler parameters) as in the paper's appendix, and the rotational stiffness
//! built on them (eqs. 16-18).
//!
//! A quaternion is `Q = {η, ε}` with `η = cos(ϑ/2)`, `ε = sin(ϑ/2) r` (eq. 29). The product is the
//! Hamilton product, so that `R(Q₁ * Q₂) = R(Q₁) R(Q₂)` and `Q₂₁ = Q₁⁻¹ * Q₂` is the orientation of
//! frame 2 relative to frame 1 with its vector part referred to frame 1 (eqs. 34-35).
//!
//! Sign of eq. (30): as printed, `R = (η² − εᵀε) I + 2 εεᵀ − 2η S(ε)` is the *transpose* of the
//! rotation matrix that is consistent with the propagation rule (31)-(32) for an angular velocity
//! in the base frame. This module uses `R = (η² − εᵀε) I + 2 εεᵀ + 2η S(ε)`, the matrix that maps
//! body coordinates to base coordinates, for which (31)-(32) hold exactly (checked in the tests).

use crate::dynamics::spatial::{Mat3, Vec3, skew};

/// A unit quaternion {η, ε}: scalar part η, vector part ε (3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quaternion {
    /// scalar part η = cos(ϑ/2)
    pub eta: f64,
    /// vector part ε = sin(ϑ/2) r, (3)
    pub eps: Vec3,
}

impl Default for Quaternion {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Quaternion {
    pub const IDENTITY: Quaternion = Quaternion {
        eta: 1.0,
        eps: Vec3::new(0.0, 0.0, 0.0),
    };

    pub const fn new(eta: f64, eps: Vec3) -> Self {
        Self { eta, eps }
    }

    /// Rotation by `angle` about the unit vector `axis` (eq. 29).
    pub fn from_axis_angle(axis: &Vec3, angle: f64) -> Self {
        let (s, c) = (0.5 * angle).sin_cos();
        Self {
            eta: c,
            eps: axis * s,
        }
    }

    /// Exponential map: the rotation by |φ| about φ/|φ|, exact for every φ (3).
    #[inline]
    pub fn from_rotation_vector(phi: &Vec3) -> Self {
        let theta2 = phi.norm_squared();
        // sin(θ/2)/θ, with its Taylor series where the quotient loses precision (θ < 1e-4, tested
        // on θ² so that the small steps of the impedance integrators need no square root)
        let (s_over_theta, c) = if theta2 < 1e-8 {
            (0.5 - theta2 * (1.0 / 48.0), 1.0 - theta2 * 0.125)
        } else {
            let theta = theta2.sqrt();
            let (s, c) = (0.5 * theta).sin_cos();
            (s / theta, c)
        };
        Self {
            eta: c,
            eps: phi * s_over_theta,
        }
    }

    /// Logarithm: the rotation vector ϑ r with ϑ = 2 atan2(|ε|, η), in (−2π, 2π) around the sign
    /// the quaternion carries (η < 0 gives |ϑ| > π; it is not folded to the short way), except
    /// within |ε| < 1e-8 of η = −1: there r = ε/|ε| is lost to roundoff and the short-way vector
    /// 2ε/η (length below 2e-8) is returned. Trajectory segments pass η ≥ 0; an impedance's
    /// displacement quaternion gets there only after turning by nearly 2π.
    #[inline]
    pub fn to_rotation_vector(&self) -> Vec3 {
        let s2 = self.eps.norm_squared();
        if self.eta > 0.0 && s2 * SERIES_RATIO_INV2 <= self.eta * self.eta {
            // |ε| ≤ η/16 (ϑ ≤ 7.2°, the impedances' usual displacements): 2 atan2(s, η)/s =
            // (2/η) atan(x)/x with x² = s²/η², by the series (no square root, no atan2)
            let inv_eta = 1.0 / self.eta;
            return self.eps * (2.0 * inv_eta * atan_over_arg(s2 * inv_eta * inv_eta));
        }
        let s = s2.sqrt();
        if s < 1e-8 {
            // atan2(s, η)/s → 1/η (η ≈ −1 here, η > 0 took the series); second-order term
            // s²/(3η³) is below roundoff
            return self.eps * (2.0 / self.eta);
        }
        self.eps * (2.0 * s.atan2(self.eta) / s)
    }

    /// Rotation angle ϑ ∈ [0, π] of the orientation (sign-independent).
    pub fn angle(&self) -> f64 {
        let (s2, c) = (self.eps.norm_squared(), self.eta.abs());
        if s2 * SERIES_RATIO_INV2 <= c * c && c > 0.0 {
            // 2 atan(x) = 2 x (atan(x)/x), x = |ε|/|η| ≤ 1/16
            let x = s2.sqrt() / c;
            return 2.0 * x * atan_over_arg(x * x);
        }
        2.0 * s2.sqrt().atan2(c)
    }

    /// Q⁻¹ = {η, −ε} (eq. 34's Q₁⁻¹).
    #[inline]
    pub fn inverse(&self) -> Self {
        Self {
            eta: self.eta,
            eps: -self.eps,
        }
    }

    /// Quaternion product Q₁ * Q₂ = {η₁η₂ − ε₁ᵀε₂, η₁ε₂ + η₂ε₁ + ε₁ × ε₂}.
    #[inline]
    pub fn mul(&self, other: &Quaternion) -> Quaternion {
        Quaternion {
            eta: self.eta * other.eta - self.eps.dot(&other.eps),
            eps: other.eps * self.eta + self.eps * other.eta + self.eps.cross(&other.eps),
        }
    }

    /// Mutual orientation Q₂₁ = Q₁⁻¹ * Q₂ with ε referred to frame 1 (eqs. 34-35); `self` is Q₁.
    #[inline]
    pub fn relative_to_self(&self, q2: &Quaternion) -> Quaternion {
        Quaternion {
            eta: self.eta * q2.eta + self.eps.dot(&q2.eps),
            eps: q2.eps * self.eta - self.eps * q2.eta - self.eps.cross(&q2.eps),
        }
    }

    /// Four-vector dot product η₁η₂ + ε₁ᵀε₂ (the cosine of half the angle between the two).
    #[inline]
    pub fn dot(&self, other: &Quaternion) -> f64 {
        self.eta * other.eta + self.eps.dot(&other.eps)
    }

    #[inline]
    pub fn norm(&self) -> f64 {
        (self.eta * self.eta + self.eps.norm_squared()).sqrt()
    }

    /// Q/|Q| (identity if |Q| is zero or not finite).
    #[inline]
    pub fn normalized(&self) -> Quaternion {
        let n = self.norm();
        if n > 0.0 && n.is_finite() {
            // one division: the four quotients differ from η/|Q|, ε/|Q| by rounding only
            let inv = 1.0 / n;
            Quaternion {
                eta: self.eta * inv,
                eps: self.eps * inv,
            }
        } else {
            Quaternion::IDENTITY
        }
    }

    /// Q/|Q| for a Q within 1e-8 of unit norm (the product of two unit quaternions): 1/|Q| by one
    /// Newton step from 1, (3 − |Q|²)/2, whose error 3δ²/8 (δ = |Q|² − 1) is below half an ulp;
    /// `normalized` further away.
    #[inline]
    pub fn renormalized(&self) -> Quaternion {
        let n2 = self.eta * self.eta + self.eps.norm_squared();
        let d = n2 - 1.0;
        if d.abs() < 1e-8 {
            let inv = 1.5 - 0.5 * n2;
            Quaternion {
                eta: self.eta * inv,
                eps: self.eps * inv,
            }
        } else {
            self.normalized()
        }
    }

    #[inline]
    pub fn negated(&self) -> Quaternion {
        Quaternion {
            eta: -self.eta,
            eps: -self.eps,
        }
    }

    /// Sign continuity: ±Q, whichever is closer to `previous` (Q and −Q are the same orientation).
    #[inline]
    pub fn aligned_with(&self, previous: &Quaternion) -> Quaternion {
        if self.dot(previous) < 0.0 {
            self.negated()
        } else {
            *self
        }
    }

    /// ±Q with η ≥ 0 (the representation of eq. 29 with ϑ ∈ [−π, π]).
    #[inline]
    pub fn with_positive_scalar(&self) -> Quaternion {
        if self.eta < 0.0 {
            self.negated()
        } else {
            *self
        }
    }

    /// The short-way representative of ±Q: η > 0, or at η = ±0 (ϑ = π) the one whose first
    /// non-zero ε component is positive. Q and −Q give bitwise the same result (negation is exact).
    #[inline]
    pub fn short_way(&self) -> Quaternion {
        let flip = if self.eta != 0.0 {
            self.eta < 0.0
        } else {
            let e = &self.eps;
            let first = if e.x != 0.0 {
                e.x
            } else if e.y != 0.0 {
                e.y
            } else {
                e.z
            };
            first < 0.0
        };
        if flip { self.negated() } else { *self }
    }

    pub fn is_finite(&self) -> bool {
        self.eta.is_finite() && self.eps.iter().all(|x| x.is_finite())
    }

    /// R(η, ε) = (η² − εᵀε) I + 2 εεᵀ + 2η S(ε) (eq. 30, sign as explained in the module notes).
    #[inline]
    pub fn to_rotation_matrix(&self) -> Mat3 {
        let (w, x, y, z) = (self.eta, self.eps.x, self.eps.y, self.eps.z);
        Mat3::new(
            w * w + x * x - y * y - z * z,
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
            2.0 * (x * y + w * z),
            w * w - x * x + y * y - z * z,
            2.0 * (y * z - w * x),
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            w * w - x * x - y * y + z * z,
        )
    }

    /// Inverse of eq. (30) by Shepperd's method (largest of 1 + tr R, 1 + 2Rᵢᵢ − tr R as pivot, so no
    /// division by a small number); returns η ≥ 0. `r` must be a rotation matrix. Each branch forms
    /// 4p Q for its pivot component p (e.g. 4η Q = {4η², 4η ε} = {1 + tr R, R₂₁ − R₁₂, ...}), which
    /// the normalisation scales back to Q: one square root and no quotient per component.
    pub fn from_rotation_matrix(r: &Mat3) -> Quaternion {
        let tr = r[(0, 0)] + r[(1, 1)] + r[(2, 2)];
        let q = if tr >= r[(0, 0)] && tr >= r[(1, 1)] && tr >= r[(2, 2)] {
            // tr R ≥ every Rᵢᵢ implies tr R ≥ 0: the pivot 1 + tr R is at least 1
            Quaternion {
                eta: 1.0 + tr,
                eps: Vec3::new(
                    r[(2, 1)] - r[(1, 2)],
                    r[(0, 2)] - r[(2, 0)],
                    r[(1, 0)] - r[(0, 1)],
                ),
            }
        } else if r[(0, 0)] >= r[(1, 1)] && r[(0, 0)] >= r[(2, 2)] {
            Quaternion {
                eta: r[(2, 1)] - r[(1, 2)],
                eps: Vec3::new(
                    1.0 + 2.0 * r[(0, 0)] - tr,
                    r[(0, 1)] + r[(1, 0)],
                    r[(0, 2)] + r[(2, 0)],
                ),
            }
        } else if r[(1, 1)] >= r[(2, 2)] {
            Quaternion {
                eta: r[(0, 2)] - r[(2, 0)],
                eps: Vec3::new(
                    r[(0, 1)] + r[(1, 0)],
                    1.0 + 2.0 * r[(1, 1)] - tr,
                    r[(1, 2)] + r[(2, 1)],
                ),
            }
        } else {
            Quaternion {
                eta: r[(1, 0)] - r[(0, 1)],
                eps: Vec3::new(
                    r[(0, 2)] + r[(2, 0)],
                    r[(1, 2)] + r[(2, 1)],
                    1.0 + 2.0 * r[(2, 2)] - tr,
                ),
            }
        };
        q.normalized().with_positive_scalar()
    }

    /// Orientation from URDF-style roll, pitch, yaw (R = Rz Ry Rx).
    pub fn from_rpy(rpy: [f64; 3]) -> Quaternion {
        let qx = Quaternion::from_axis_angle(&Vec3::x(), rpy[0]);
        let qy = Quaternion::from_axis_angle(&Vec3::y(), rpy[1]);
        let qz = Quaternion::from_axis_angle(&Vec3::z(), rpy[2]);
        qz.mul(&qy).mul(&qx)
    }

    /// Q(t + dt) for a constant angular velocity ω in the base frame: exp(ω dt) * Q (eq. 31
    /// integrated exactly), renormalised.
    #[inline]
    pub fn integrate_world(&self, omega: &Vec3, dt: f64) -> Quaternion {
        Quaternion::from_rotation_vector(&(omega * dt))
            .mul(self)
            .normalized()
    }

    /// Q(t + dt) for a constant angular velocity ᵇω in the body frame: Q * exp(ᵇω dt), renormalised.
    #[inline]
    pub fn integrate_body(&self, omega_body: &Vec3, dt: f64) -> Quaternion {
        self.mul(&Quaternion::from_rotation_vector(&(omega_body * dt)))
            .normalized()
    }
}

/// 1/x² bound of the argument of [`atan_over_arg`]: x ≤ 1/16.
const SERIES_RATIO_INV2: f64 = 256.0;

/// atan(x)/x = 1 − x²/3 + x⁴/5 − … for t = x² ≤ 1/256, to the term in t⁶: the first omitted
/// term t⁷/15 is below 2⁻⁵⁹, so the sum is atan(x)/x to rounding. Summed in powers t² and t⁴
/// (Estrin) rather than nested (Horner): three dependent steps instead of six.
#[inline]
pub fn atan_over_arg(t: f64) -> f64 {
    let (t2, t4) = (t * t, (t * t) * (t * t));
    let low = (1.0 - t * (1.0 / 3.0)) + t2 * (1.0 / 5.0 - t * (1.0 / 7.0));
    let high = (1.0 / 9.0 - t * (1.0 / 11.0)) + t2 * (1.0 / 13.0);
    low + t4 * high
}

/// E(η, ε) = η I − S(ε) (eq. 32).
#[inline]
pub fn e_matrix(q: &Quaternion) -> Mat3 {
    Mat3::identity() * q.eta - skew(&q.eps)
}

/// Propagation rule η̇ = −½ εᵀω, ε̇ = ½ E(η, ε) ω (eq. 31, ω in the base frame; eq. 36 for a
/// mutual orientation with Δ¹ω₂₁ referred to frame 1).
#[inline]
pub fn propagation_rate(q: &Quaternion, omega: &Vec3) -> Quaternion {
    Quaternion {
        eta: -0.5 * q.eps.dot(omega),
        eps: e_matrix(q) * omega * 0.5,
    }
}

/// Equivalent rotational stiffness K' = 2 (η I + S(ε)) K for the mutual orientation Q_dr (eq. 16).
#[inline]
pub fn equivalent_stiffness(q_dr: &Quaternion, k: &Mat3) -> Mat3 {
    (Mat3::identity() * q_dr.eta + skew(&q_dr.eps)) * k * 2.0
}

/// Elastic moment K' ε_dr = 2 (η Kε + ε × Kε) (eqs. 15-16, K' applied to ε without forming it);
/// γᵢ sin ϑ uᵢ for a rotation ϑ about an eigen-axis uᵢ (eq. 18).
#[inline]
pub fn elastic_moment(q_dr: &Quaternion, k: &Mat3) -> Vec3 {
    let k_eps = k * q_dr.eps;
    (k_eps * q_dr.eta + q_dr.eps.cross(&k_eps)) * 2.0
}

/// Largest deviation from orthonormality accepted for principal axes, |UᵀU − I|max.
pub const AXES_ORTHONORMAL_TOLERANCE: f64 = 1e-6;

/// K = U Γ Uᵀ from principal stiffnesses γᵢ > 0 and principal axes uᵢ (the columns of U) (eq. 17).
/// Rejects non-positive or non-finite γᵢ and a U that is not orthonormal, naming the element.
pub fn stiffness_from_principal(values: &[f64; 3], axes: &Mat3) -> Result<Mat3, String> {
    for (i, g) in values.iter().enumerate() {
        if !(g.is_finite() && *g > 0.0) {
            return Err(format!("principal value {i} = {g} must be finite and > 0"));
        }
    }
    if axes.iter().any(|x| !x.is_finite()) {
        return Err("principal axes contain a non-finite entry".into());
    }
    let dev = (axes.transpose() * axes - Mat3::identity()).abs().max();
    if dev > AXES_ORTHONORMAL_TOLERANCE {
        return Err(format!(
            "principal axes are not orthonormal: max |UᵀU − I| = {dev:.3e} > {AXES_ORTHONORMAL_TOLERANCE:e}"
        ));
    }
    let k =
        axes * Mat3::from_diagonal(&Vec3::new(values[0], values[1], values[2])) * axes.transpose();
    Ok((k + k.transpose()) * 0.5)
}
