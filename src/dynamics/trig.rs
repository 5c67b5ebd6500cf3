//! sin and cos of joint angles without a libm call: the control step takes one (sin, cos) per
//! revolute joint, and glibc's `sincos` (a call, a branchy range check, `round` without SSE4.1)
//! is a visible share of a microsecond step.
//!
//! Method: Cody-Waite reduction x = n·π/2 + y with π/2 split into three 33-bit parts (each
//! n·part is exact for |n| < 2^20), keeping the reduction's rounding error as a tail term, and
//! the minimax polynomials of fdlibm's `__kernel_sin`/`__kernel_cos` on [−π/4, π/4] (their
//! published coefficients). Error within 1 ulp of the exact value; outside |x| < 2^19 and for
//! non-finite x it defers to `f64::sin_cos`.
//!
//! [`sin_cos`] and [`sin_cos_pairs`] perform the same IEEE operations per value, so the SIMD-lane
//! dynamics stay bit-identical to the one-arm dynamics.

/// Largest |x| reduced here: n = round(x·2/π) stays below 2^20.
const REDUCED_MAX: f64 = 524_288.0;
/// 2/π
const INV_PIO2: f64 = std::f64::consts::FRAC_2_PI;
/// π/2 in three parts of 33 significant bits and the rest
const PIO2_1: f64 = 1.570_796_326_734_125_6;
const PIO2_2: f64 = 6.077_100_506_303_966e-11;
const PIO2_3: f64 = 2.022_266_248_711_166_5e-21;
const PIO2_3T: f64 = 8.478_427_660_368_9e-32;
/// 1.5·2^52: adding and subtracting it rounds to the nearest integer (ties to even)
const ROUND_MAGIC: f64 = 6_755_399_441_055_744.0;

const S1: f64 = -1.666_666_666_666_663_2e-1;
const S2: f64 = 8.333_333_333_322_49e-3;
const S3: f64 = -1.984_126_982_985_795e-4;
const S4: f64 = 2.755_731_370_707_007e-6;
const S5: f64 = -2.505_076_025_340_686_3e-8;
const S6: f64 = 1.589_690_995_211_55e-10;
const C1: f64 = 4.166_666_666_666_66e-2;
const C2: f64 = -1.388_888_888_887_411e-3;
const C3: f64 = 2.480_158_728_947_673e-5;
const C4: f64 = -2.755_731_435_139_066_3e-7;
const C5: f64 = 2.087_572_321_298_175e-9;
const C6: f64 = -1.135_964_755_778_819_5e-11;

/// The operations on one value or on two lanes; written once, so both do exactly the same.
macro_rules! reduce_and_evaluate {
    ($x:expr) => {{
        let x = $x;
        // n = round(x·2/π); the low bits of t hold n mod 4
        let t = x * INV_PIO2 + ROUND_MAGIC;
        let n = t - ROUND_MAGIC;
        // y + yy = x − n·π/2: n·PIO2_1 and n·PIO2_2 are exact, x − n·PIO2_1 is exact (Sterbenz),
        // the rounding of the second subtraction joins the third part's correction w
        let r1 = x - n * PIO2_1;
        let w2 = n * PIO2_2;
        let r2 = r1 - w2;
        let w = (n * PIO2_3 + n * PIO2_3T) - ((r1 - r2) - w2);
        let y = r2 - w;
        let yy = (r2 - y) - w;
        // sin(y + yy) and cos(y + yy) on |y| ≤ π/4 (+ rounding)
        let z = y * y;
        let z2 = z * z;
        let v = z * y;
        let rs = S2 + z * (S3 + z * S4) + z * z2 * (S5 + z * S6);
        let sin = y - ((z * (0.5 * yy - v * rs) - yy) - v * S1);
        let rc = z * (C1 + z * (C2 + z * C3)) + z2 * z2 * (C4 + z * (C5 + z * C6));
        let hz = 0.5 * z;
        let one_minus_hz = 1.0 - hz;
        let cos = one_minus_hz + (((1.0 - one_minus_hz) - hz) + (z * rc - y * yy));
        (t, sin, cos)
    }};
}

/// (sin, cos) of y rotated by the quadrant n mod 4.
#[inline(always)]
fn by_quadrant(t: f64, sin: f64, cos: f64) -> (f64, f64) {
    match t.to_bits() & 3 {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}

/// (sin x, cos x) within 1 ulp; `f64::sin_cos` for |x| ≥ 2^19 and non-finite x.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() >= REDUCED_MAX {
        return x.sin_cos();
    }
    let (t, s, c) = reduce_and_evaluate!(x);
    by_quadrant(t, s, c)
}

/// [`sin_cos`] of N pairs of values in SIMD lanes, `[[sin x0ᵢ, sin x1ᵢ], [cos x0ᵢ, cos x1ᵢ]]` per
/// i, bit-identical to it: the joints of two arms for the lane sweep (one call, and the pairs'
/// independent polynomial chains side by side). Not inlined: inside the lane sweep it would
/// only add register pressure.
#[inline(never)]
pub fn sin_cos_pairs<const N: usize>(x0: &[f64; N], x1: &[f64; N]) -> [[[f64; 2]; 2]; N] {
    std::array::from_fn(|i| sin_cos_lanes([x0[i], x1[i]]))
}

/// The two lanes' `[sin, cos]`, quadrants applied without branches.
#[inline(always)]
fn sin_cos_lanes(x: [f64; 2]) -> [[f64; 2]; 2] {
    if !(x[0].abs() < REDUCED_MAX && x[1].abs() < REDUCED_MAX) {
        let ((s0, c0), (s1, c1)) = (sin_cos(x[0]), sin_cos(x[1]));
        return [[s0, s1], [c0, c1]];
    }
    let (t, s, c) = reduce_and_evaluate!(Lanes(x));
    let [(s0, c0), (s1, c1)] = [
        by_quadrant_bits(t.0[0], s.0[0], c.0[0]),
        by_quadrant_bits(t.0[1], s.0[1], c.0[1]),
    ];
    [[s0, s1], [c0, c1]]
}

/// `by_quadrant` by bit selection: odd quadrants swap sin and cos, the sign bit flips sin in
/// quadrants 2 and 3 and cos in 1 and 2 (the same values as the negations of `by_quadrant`).
#[inline(always)]
fn by_quadrant_bits(t: f64, sin: f64, cos: f64) -> (f64, f64) {
    let q = t.to_bits();
    let swap = 0u64.wrapping_sub(q & 1);
    let (sb, cb) = (sin.to_bits(), cos.to_bits());
    let s = ((sb & !swap) | (cb & swap)) ^ ((q & 2) << 62);
    let c = ((cb & !swap) | (sb & swap)) ^ (((q + 1) & 2) << 62);
    (f64::from_bits(s), f64::from_bits(c))
}

/// Two values under lane-wise arithmetic (only what the macro uses).
#[derive(Clone, Copy)]
struct Lanes([f64; 2]);

macro_rules! lane_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl std::ops::$tr for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $f(self, o: Lanes) -> Lanes {
                Lanes([self.0[0] $op o.0[0], self.0[1] $op o.0[1]])
            }
        }
        impl std::ops::$tr<f64> for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $f(self, o: f64) -> Lanes {
                Lanes([self.0[0] $op o, self.0[1] $op o])
            }
        }
        impl std::ops::$tr<Lanes> for f64 {
            type Output = Lanes;
            #[inline(always)]
            fn $f(self, o: Lanes) -> Lanes {
                Lanes([self $op o.0[0], self $op o.0[1]])
            }
        }
    };
}
lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);

#[cfg(test)]
mod tests {
    use super::*;

    /// distance in units in the last place between two finite doubles of the same sign region
    fn ulps(a: f64, b: f64) -> u64 {
        let key = |x: f64| {
            let b = x.to_bits() as i64;
            if b < 0 { i64::MIN - b } else { b }
        };
        key(a).abs_diff(key(b))
    }

    fn check(x: f64) {
        let (s, c) = sin_cos(x);
        let (s_ref, c_ref) = x.sin_cos();
        // within 1 ulp of glibc's sincos (itself within 1 ulp of exact), relative also near the
        // zeros of sin and cos
        let close = |a: f64, b: f64| ulps(a, b) <= 1;
        assert!(close(s, s_ref), "sin({x:e}) = {s:e}, libm {s_ref:e}");
        assert!(close(c, c_ref), "cos({x:e}) = {c:e}, libm {c_ref:e}");
        let [[sp, _], [cp, _]] = sin_cos_pairs(&[x], &[0.5])[0];
        assert_eq!(
            (sp.to_bits(), cp.to_bits()),
            (s.to_bits(), c.to_bits()),
            "pair at {x:e}"
        );
        let [[_, sp], [_, cp]] = sin_cos_pairs(&[0.5], &[x])[0];
        assert_eq!(
            (sp.to_bits(), cp.to_bits()),
            (s.to_bits(), c.to_bits()),
            "pairs at {x:e}"
        );
    }

    #[test]
    fn matches_libm_over_joint_ranges_and_hard_points() {
        // a deterministic sweep of [−50, 50] rad with an irrational step
        let mut x = -50.0;
        while x < 50.0 {
            check(x);
            x += 0.000_731_183_2;
        }
        // near multiples of π/4 (quadrant edges) and of π/2 (cancellation in the reduction)
        for k in -400..=400 {
            let m = k as f64 * std::f64::consts::FRAC_PI_4;
            for d in [0.0, 1e-300, 1e-16, -1e-16, 1e-9, -1e-9] {
                check(m + d);
                check(f64::from_bits(m.to_bits() + 1));
                check(f64::from_bits(m.to_bits().saturating_sub(1)));
            }
        }
        for x in [
            0.0, -0.0, 1e-310, 5e-324, 1e-8, 3.0e5, -5.2e5, 524_287.9, 524_288.0, 1e10,
        ] {
            check(x);
        }
        assert_eq!(sin_cos(-0.0).0.to_bits(), (-0.0f64).to_bits());
    }

    #[test]
    fn non_finite_and_huge_inputs_follow_libm() {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan());
            let [[s0, s1], [c0, c1]] = sin_cos_pairs(&[x], &[1.0])[0];
            assert!(s0.is_nan() && c0.is_nan());
            assert_eq!((s1, c1), sin_cos(1.0));
        }
        assert_eq!(sin_cos(1e300), 1e300f64.sin_cos());
    }
}
