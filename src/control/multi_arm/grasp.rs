//! Grasp geometry of N arms rigidly holding one object: the grasp matrix W (eq. 4), a
//! load-distribution pseudo-inverse W†, the null-space basis V and V† (eqs. 5-6), and the
//! closed-chain mapping C (eq. 7).
//!
//! **Virtual sticks.** The stick of arm k is the vector from end effector k to the object frame
//! origin, given in the object frame as ᵉs_k (the definition in the paper's text). The printed
//! eqs. (4) and (7) use r_k = p_k − p_e, i.e. the opposite vector: with
//! `o_k = p_k − p_e = −R_e ᵉs_k` they read W_k = [I 0; S(o_k) I] and p_k = p_e + o_k, which is
//! what this module implements. Each end-effector control frame Σ_k is aligned with the object
//! frame (R_k = R_e, as in the paper); the controller builds Σ_k from the flange frame and a
//! constant grasp rotation.
//!
//! **Choice of W†.** The Moore–Penrose inverse minimises |h|² and so mixes forces and moments:
//! a pure object moment is partly carried by a pair of opposite forces at the grasps, which
//! loads the object internally even when no internal force is commanded (Walker, Freeman &
//! Marcus; the warning after eq. 6). Here the object wrench is shared in fixed proportions
//! λ_k > 0 (Σλ_k = 1, default 1/N), as in the symmetric load distribution of Uchiyama & Dauchez:
//! `W†_k = λ_k T_c` with `T_c = [I 0; −S(c) I]` and c = Σ λ_k o_k the share-weighted centroid
//! of the grasp points relative to the object origin. Then
//! W W† = Σ λ_k [I 0; S(o_k) − S(c) I] = I, and:
//! - every grasp force is λ_k f_e, parallel to f_e: no squeezing pair of forces;
//! - a pure object moment is carried by the moments λ_k μ_e only, never by a force couple;
//! - a force through the centroid (e.g. the weight of an object held symmetrically) is carried by
//!   forces alone. This is the equilibrium compliant grasps settle into when nobody twists the
//!   object; the alternative of moving each share to its own grasp point (T_k instead of T_c)
//!   would call that state internally loaded by wrist moments ±λ_k o_k × f_e and the internal
//!   impedance would then twist the grasps to produce them.
//!
//! The internal part is h_I = h − W†W h, i.e. h_Ik = h_k − λ_k T_c h_e: what arm k applies beyond
//! its share.
//!
//! **V and V†.** V has, for k = 2..N, the block column with T_1 in block row 1 and −T_k in block
//! row k, T_k = W_k⁻¹ = [I 0; −S(o_k) I] (an internal wrench s_k taken up between arm 1 and arm
//! k), so W V = 0 and rank V = 6N−6. V† h = [λ_k W_k T_c h_e − W_k h_k]_{k=2..N}, which gives
//! V† V = I and V V† = I − W†W (eq. 5).

// `!(x > 0.0)` is deliberate throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::motion::Motion;
use crate::dynamics::spatial::{Mat3, Vec3, Vec6, join6, skew, split6};
use nalgebra::DMatrix;

/// Smallest accepted ratio σ_min(W)/σ_max(W) (numerical rank test of W).
pub const GRASP_RANK_TOLERANCE: f64 = 1e-9;

/// Grasp geometry and load distribution of N ≥ 2 arms; `update` refreshes the world sticks.
#[derive(Clone, Debug)]
pub struct Grasp {
    /// stick of each arm, from end effector k to the object origin, object frame ᵉs_k, m (N x 3)
    sticks_object: Vec<Vec3>,
    /// load share λ_k of each arm, Σ λ_k = 1 (N)
    shares: Vec<f64>,
    /// o_k = p_k − p_e = −R_e ᵉs_k at the last `update`, world frame, m (N x 3)
    offsets_world: Vec<Vec3>,
    /// share-weighted centroid c = Σ λ_k o_k at the last `update`, world frame, m (3)
    centroid_world: Vec3,
}

impl Grasp {
    /// Builds the grasp for the sticks ᵉs_k (object frame) and optional load shares (normalised
    /// to sum 1). Rejects N < 2, non-finite sticks, non-positive shares and a rank-deficient W.
    pub fn new(sticks_object: &[Vec3], shares: Option<&[f64]>) -> Result<Grasp, String> {
        let n = sticks_object.len();
        if n < 2 {
            return Err(format!("number of arms = {n}, must be >= 2"));
        }
        for (k, s) in sticks_object.iter().enumerate() {
            if s.iter().any(|x| !x.is_finite()) {
                return Err(format!(
                    "arms[{k}].stick = {:?} has a non-finite entry",
                    s.as_slice()
                ));
            }
        }
        let shares = match shares {
            None => vec![1.0 / n as f64; n],
            Some(s) => {
                if s.len() != n {
                    return Err(format!(
                        "grasp.load_shares has {} entries, must have one per arm ({n})",
                        s.len()
                    ));
                }
                for (k, x) in s.iter().enumerate() {
                    if !(x.is_finite() && *x > 0.0) {
                        return Err(format!(
                            "grasp.load_shares[{k}] = {x}, must be finite and > 0"
                        ));
                    }
                }
                let sum: f64 = s.iter().sum();
                s.iter().map(|x| x / sum).collect()
            }
        };
        let mut grasp = Grasp {
            sticks_object: sticks_object.to_vec(),
            shares,
            offsets_world: vec![Vec3::zeros(); n],
            centroid_world: Vec3::zeros(),
        };
        grasp.update(&Mat3::identity());
        let ratio = grasp.rank_ratio();
        if !(ratio > GRASP_RANK_TOLERANCE) {
            return Err(format!(
                "the grasp matrix W is rank-deficient: sigma_min/sigma_max = {ratio:e}, must be > {GRASP_RANK_TOLERANCE:e}"
            ));
        }
        Ok(grasp)
    }

    pub fn num_arms(&self) -> usize {
        self.sticks_object.len()
    }

    /// Stick ᵉs_k of arm k in the object frame, m (3).
    pub fn stick_object(&self, k: usize) -> &Vec3 {
        &self.sticks_object[k]
    }

    /// Load share λ_k of arm k.
    pub fn share(&self, k: usize) -> f64 {
        self.shares[k]
    }

    /// o_k = p_k − p_e = −R_e ᵉs_k at the last `update`, world frame, m (3).
    pub fn offset_world(&self, k: usize) -> &Vec3 {
        &self.offsets_world[k]
    }

    /// c = Σ λ_k o_k at the last `update`, world frame, m (3).
    pub fn centroid_world(&self) -> &Vec3 {
        &self.centroid_world
    }

    /// o_k = −R_e ᵉs_k for the object orientation R_e (the sticks of eq. 4 in the base frame),
    /// and the centroid c = Σ λ_k o_k.
    pub fn update(&mut self, r_e: &Mat3) {
        let mut c = Vec3::zeros();
        for ((o, s), l) in self
            .offsets_world
            .iter_mut()
            .zip(&self.sticks_object)
            .zip(&self.shares)
        {
            *o = -(r_e * s);
            c += *o * *l;
        }
        self.centroid_world = c;
    }

    /// σ_min(W)/σ_max(W) of the current W (allocates; for setup and tests).
    pub fn rank_ratio(&self) -> f64 {
        let mut w = DMatrix::zeros(6, 6 * self.num_arms());
        self.fill_w(&mut w);
        let sv = w.singular_values();
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for s in sv.iter() {
            lo = lo.min(*s);
            hi = hi.max(*s);
        }
        if hi > 0.0 { lo / hi } else { 0.0 }
    }

    /// h_e = W h = Σ_k [f_k; o_k × f_k + μ_k], the wrench the arms apply to the object about its
    /// origin (eq. 4); `h` holds each arm's wrench at its end-effector point, world frame.
    #[inline]
    pub fn object_wrench(&self, h: &[Vec6]) -> Vec6 {
        let (mut f, mut m) = (Vec3::zeros(), Vec3::zeros());
        for (hk, o) in h.iter().zip(&self.offsets_world) {
            let (fk, mk) = split6(hk);
            f += fk;
            m += o.cross(&fk) + mk;
        }
        join6(&f, &m)
    }

    /// W_k h_k: the wrench of arm k moved to the object origin.
    #[inline]
    pub fn arm_wrench_at_object(&self, k: usize, hk: &Vec6) -> Vec6 {
        let (f, m) = split6(hk);
        join6(&f, &(self.offsets_world[k].cross(&f) + m))
    }

    /// T_c x = [f; μ − c × f]: an object-origin wrench moved to the grasp centroid.
    #[inline]
    pub fn object_wrench_at_centroid(&self, x: &Vec6) -> Vec6 {
        let (f, m) = split6(x);
        join6(&f, &(m - self.centroid_world.cross(&f)))
    }

    /// h_M = W† h_e: arm k carries λ_k T_c h_e (eq. 5, first term).
    pub fn motion_wrenches(&self, h_e: &Vec6, out: &mut [Vec6]) {
        let t = self.object_wrench_at_centroid(h_e);
        for (k, o) in out.iter_mut().enumerate() {
            *o = t * self.shares[k];
        }
    }

    /// h_I = V V† h = h − W†W h, i.e. h_Ik = h_k − λ_k T_c h_e (eq. 6); returns h_e = W h.
    pub fn internal_wrenches(&self, h: &[Vec6], out: &mut [Vec6]) -> Vec6 {
        let h_e = self.object_wrench(h);
        let t = self.object_wrench_at_centroid(&h_e);
        for (k, o) in out.iter_mut().enumerate() {
            *o = h[k] - t * self.shares[k];
        }
        h_e
    }

    /// h_s = V† h = [W_k (λ_k T_c h_e − h_k)]_{k=2..N}, the internal-force coordinates (N−1
    /// six-vectors).
    pub fn internal_coordinates(&self, h: &[Vec6], out: &mut [Vec6]) {
        let h_e = self.object_wrench(h);
        let t = self.object_wrench_at_centroid(&h_e);
        for (j, o) in out.iter_mut().enumerate() {
            let k = j + 1;
            *o = self.arm_wrench_at_object(k, &(t * self.shares[k] - h[k]));
        }
    }

    /// W (6 x 6N), eq. (4) with the current sticks.
    pub fn fill_w(&self, w: &mut DMatrix<f64>) {
        assert_eq!(w.shape(), (6, 6 * self.num_arms()));
        w.fill(0.0);
        for (k, o) in self.offsets_world.iter().enumerate() {
            let c = 6 * k;
            w.view_mut((0, c), (3, 3)).copy_from(&Mat3::identity());
            w.view_mut((3, c), (3, 3)).copy_from(&skew(o));
            w.view_mut((3, c + 3), (3, 3)).copy_from(&Mat3::identity());
        }
    }

    /// W† (6N x 6) = [λ_k T_c].
    pub fn fill_w_pinv(&self, wp: &mut DMatrix<f64>) {
        assert_eq!(wp.shape(), (6 * self.num_arms(), 6));
        wp.fill(0.0);
        for k in 0..self.num_arms() {
            let r = 6 * k;
            let l = self.shares[k];
            wp.view_mut((r, 0), (3, 3))
                .copy_from(&(Mat3::identity() * l));
            wp.view_mut((r + 3, 0), (3, 3))
                .copy_from(&(-skew(&self.centroid_world) * l));
            wp.view_mut((r + 3, 3), (3, 3))
                .copy_from(&(Mat3::identity() * l));
        }
    }

    /// V (6N x 6(N−1)): column block k−1 has T_1 in row block 1 and −T_k in row block k.
    pub fn fill_v(&self, v: &mut DMatrix<f64>) {
        let n = self.num_arms();
        assert_eq!(v.shape(), (6 * n, 6 * (n - 1)));
        v.fill(0.0);
        let t = |o: &Vec3| {
            let mut m = nalgebra::Matrix6::<f64>::identity();
            m.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-skew(o)));
            m
        };
        let t1 = t(&self.offsets_world[0]);
        for k in 1..n {
            let c = 6 * (k - 1);
            v.view_mut((0, c), (6, 6)).copy_from(&t1);
            v.view_mut((6 * k, c), (6, 6))
                .copy_from(&(-t(&self.offsets_world[k])));
        }
    }

    /// V† (6(N−1) x 6N): row block k−1 is λ_k W_k T_c W − (W_k in column block k).
    pub fn fill_v_pinv(&self, vp: &mut DMatrix<f64>) {
        let n = self.num_arms();
        assert_eq!(vp.shape(), (6 * (n - 1), 6 * n));
        let mut w = DMatrix::zeros(6, 6 * n);
        self.fill_w(&mut w);
        let mut t_c = nalgebra::Matrix6::<f64>::identity();
        t_c.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(-skew(&self.centroid_world)));
        vp.fill(0.0);
        for k in 1..n {
            let r = 6 * (k - 1);
            let wk = w.view((0, 6 * k), (6, 6)).clone_owned();
            let mut block = vp.view_mut((r, 0), (6, 6 * n));
            block.copy_from(&(&wk * t_c * &w * self.shares[k]));
            let mut sub = block.view_mut((0, 6 * k), (6, 6));
            sub -= wk;
        }
    }

    /// Closed-chain mapping C (eq. 7) for arm k: p_k = p_e + o_k, R_k = R_e, ṗ_k = ṗ_e + ω_e × o_k,
    /// ω_k = ω_e, p̈_k = p̈_e + ω̇_e × o_k + ω_e × (ω_e × o_k), ω̇_k = ω̇_e, with o_k = −R_e ᵉs_k and
    /// `r_e` = R(Q_e) of `object`.
    #[inline]
    pub fn closed_chain(&self, k: usize, object: &Motion, r_e: &Mat3) -> Motion {
        let o = -(r_e * self.sticks_object[k]);
        let w = object.ang_vel;
        Motion {
            pos: object.pos + o,
            quat: object.quat,
            lin_vel: object.lin_vel + w.cross(&o),
            ang_vel: w,
            lin_acc: object.lin_acc + object.ang_acc.cross(&o) + w.cross(&w.cross(&o)),
            ang_acc: object.ang_acc,
        }
    }

    /// Object pose and twist seen from arm k's end effector (inverse of eq. 7 to first order):
    /// p_e = p_k − o_k, R_e = R_k, ṗ_e = ṗ_k − ω_k × o_k, ω_e = ω_k (o_k from R_k).
    #[inline]
    pub fn object_from_arm(&self, k: usize, arm: &Motion, r_k: &Mat3) -> Motion {
        Self::object_from_offset(arm, &-(r_k * self.sticks_object[k]))
    }

    /// `object_from_arm` with R_k = R_b ᵇR_k from the base rotation R_b and the orientation ᵇR_k
    /// in the base frame: o_k = −R_b (ᵇR_k ᵉs_k), two matrix-vector products instead of R_b ᵇR_k.
    #[inline]
    pub fn object_from_arm_in_base(
        &self,
        k: usize,
        arm: &Motion,
        r_base: &Mat3,
        r_k_base: &Mat3,
    ) -> Motion {
        Self::object_from_offset(arm, &-(r_base * (r_k_base * self.sticks_object[k])))
    }

    #[inline]
    fn object_from_offset(arm: &Motion, o: &Vec3) -> Motion {
        Motion {
            pos: arm.pos - o,
            quat: arm.quat,
            lin_vel: arm.lin_vel - arm.ang_vel.cross(o),
            ang_vel: arm.ang_vel,
            ..Default::default()
        }
    }
}
