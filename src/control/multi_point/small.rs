//! The multi-point law (model acceleration source) with compile-time sizes: m joints, l task
//! rows, n_r virtual rows as const generics, every intermediate in a stack array. Same equations
//! and the same fast paths as the generic code in `controller.rs` (eqs. 4, 6-9, 13, 16 and the
//! low-rank solve of eq. 18); only the storage differs, and one factor is shared:
//! J̃ᵀ = L⁻¹ Jᵀ gives both M⁻¹ Jᵀ = L⁻ᵀ J̃ᵀ and J M⁻¹ Jᵀ = J̃ J̃ᵀ. Also the warm-started singular
//! values of J_c (Theorem 1) on fixed-capacity arrays.

// dense kernels on small matrices read best as index loops
#![allow(clippy::needless_range_loop)]

use nalgebra::{DMatrix, DVector};

use super::controller::{Impedance, Terms, VirtualPoint};
use super::linalg::{damped_reciprocal, damped_reciprocal_over};

/// Largest number of Jacobi sweeps (as in `linalg`).
const MAX_SWEEPS: usize = 60;

/// Constant parameters of the law in fixed-size form (block-diagonal over the virtual points).
#[derive(Clone, Debug)]
pub(crate) struct SmallLaw<const M: usize, const L: usize, const R: usize> {
    /// M_e^½, M_e⁻¹, B_e, K_e, (l x l)
    me_sqrt: [[f64; L]; L],
    me_inv: [[f64; L]; L],
    be: [[f64; L]; L],
    ke: [[f64; L]; L],
    /// M_v, B_v, K_v, M_v^½ of the active virtual rows (rows of zero impedance left out: they add
    /// nothing to eqs. 16 and 18), block diagonal, (n_r x n_r), n_r = number of active rows
    mv: [[f64; R]; R],
    bv: [[f64; R]; R],
    kv: [[f64; R]; R],
    mv_sqrt: [[f64; R]; R],
}

/// Per-step inputs of the fixed-size law (all read from the controller's buffers).
pub(crate) struct SmallInputs<'a> {
    /// L with M = L Lᵀ, and M, (m x m)
    pub chol: &'a DMatrix<f64>,
    pub mass: &'a DMatrix<f64>,
    /// dX (l), dX_v (n_r), dẊ_v (n_r), g_ext (m), q̇ (m)
    pub dx: &'a DVector<f64>,
    pub dx_v: &'a DVector<f64>,
    pub dxv_dot: &'a DVector<f64>,
    pub g_ext: &'a DVector<f64>,
    pub dq: &'a [f64],
    /// 1/max_inertia_ratio, min_null_inertia_ratio, null-space damping D
    pub mu0: f64,
    pub nu0: f64,
    pub null_damping: f64,
    /// virtual row takes part (the law's rows), (all rows)
    pub active: &'a [bool],
}

fn load<const N: usize>(src: &DMatrix<f64>) -> [[f64; N]; N] {
    let mut a = [[0.0; N]; N];
    for i in 0..N {
        for j in 0..N {
            a[i][j] = src[(i, j)];
        }
    }
    a
}

impl<const M: usize, const L: usize, const R: usize> SmallLaw<M, L, R> {
    pub fn new(
        ee: &Impedance,
        me_sqrt: &DMatrix<f64>,
        me_inv: &DMatrix<f64>,
        points: &[VirtualPoint],
        imps: &[Impedance],
        mv_sqrt: &[DMatrix<f64>],
        active: &[bool],
    ) -> Self {
        let mut s = SmallLaw {
            me_sqrt: [[0.0; L]; L],
            me_inv: [[0.0; L]; L],
            be: [[0.0; L]; L],
            ke: [[0.0; L]; L],
            mv: [[0.0; R]; R],
            bv: [[0.0; R]; R],
            kv: [[0.0; R]; R],
            mv_sqrt: [[0.0; R]; R],
        };
        s.set_end_effector(ee, me_sqrt, me_inv);
        s.set_virtual(points, imps, mv_sqrt, active);
        s
    }

    pub fn set_end_effector(
        &mut self,
        ee: &Impedance,
        me_sqrt: &DMatrix<f64>,
        me_inv: &DMatrix<f64>,
    ) {
        self.me_sqrt = load(me_sqrt);
        self.me_inv = load(me_inv);
        self.be = load(&ee.damping);
        self.ke = load(&ee.stiffness);
    }

    /// The blocks of the active rows (`active`: per virtual row), compacted in row order; an
    /// inactive row's row and column are zero in M_v, B_v, K_v (symmetric) and in M_v^½.
    pub fn set_virtual(
        &mut self,
        points: &[VirtualPoint],
        imps: &[Impedance],
        mv_sqrt: &[DMatrix<f64>],
        active: &[bool],
    ) {
        (self.mv, self.bv, self.kv, self.mv_sqrt) =
            ([[0.0; R]; R], [[0.0; R]; R], [[0.0; R]; R], [[0.0; R]; R]);
        let mut base = 0;
        for ((vp, imp), sq) in points.iter().zip(imps).zip(mv_sqrt) {
            let rows_of = || (0..vp.rows).filter(|&a| active[vp.row + a]);
            for (ia, a) in (base..).zip(rows_of()) {
                for (ib, b) in (base..).zip(rows_of()) {
                    if ia < R && ib < R {
                        self.mv[ia][ib] = imp.inertia[(a, b)];
                        self.bv[ia][ib] = imp.damping[(a, b)];
                        self.kv[ia][ib] = imp.stiffness[(a, b)];
                        self.mv_sqrt[ia][ib] = sq[(a, b)];
                    }
                }
            }
            base += rows_of().count();
        }
    }

    /// The fallback entry (quantities in the controller's buffers): loads `t` and `inp` into a
    /// [`LawIn`], runs [`SmallLaw::solve`] and writes its results into `t`; returns min eig(Ā).
    pub fn step(&self, inp: &SmallInputs, t: &mut Terms) -> f64 {
        let mut x = LawIn::<M, L, R>::zeroed(inp.mu0, inp.nu0, inp.null_damping);
        for i in 0..M {
            for j in 0..M {
                x.chol[i][j] = if j <= i { inp.chol[(i, j)] } else { 0.0 };
                x.mass[i][j] = inp.mass[(i, j)];
            }
            x.chol_inv_diag[i] = 1.0 / x.chol[i][i];
            x.g_ext[i] = inp.g_ext[i];
            x.dq[i] = inp.dq[i];
        }
        for r in 0..L {
            for j in 0..M {
                x.jac[r][j] = t.jacobian[(r, j)];
            }
            x.jdot_qdot[r] = t.jdot_qdot[r];
            x.x_dot[r] = t.x_dot[r];
            x.f_task[r] = t.f_task[r];
            x.dx[r] = inp.dx[r];
            x.dx_d[r] = t.dx_d[r];
            x.ddx_d[r] = t.ddx_d[r];
        }
        for (a, r) in (0..inp.active.len())
            .filter(|&r| inp.active[r])
            .take(R)
            .enumerate()
        {
            for j in 0..M {
                x.jv[a][j] = t.jv[(r, j)];
            }
            x.jv_dot_qdot[a] = t.jv_dot_qdot[r];
            x.f_v[a] = t.f_v[r];
            x.dx_v[a] = inp.dx_v[r];
            x.dxv_dot[a] = inp.dxv_dot[r];
            x.ddxv_d[a] = t.ddxv_d[r];
        }
        let o = self.solve(&x);
        o.write_terms(t);
        o.mu_min
    }

    /// Λ, J̄, N, τ_effector, τ_cancel, the model q̈, τ_add (with the uncovered-direction damping),
    /// the subtask torque, H's eigenvalues and min eig(Ā) (as `lambda_and_projector`), all from `x`.
    #[inline(always)]
    pub fn solve(&self, x: &LawIn<M, L, R>) -> LawOut<M, L, R> {
        let (chol, inv_d) = (&x.chol, &x.chol_inv_diag);
        let (jac, jv) = (&x.jac, &x.jv);
        // J̃ᵀ = L⁻¹ Jᵀ (column r of J̃ᵀ = row r of jt), M⁻¹ Jᵀ = L⁻ᵀ J̃ᵀ, D = J̃ J̃ᵀ = J M⁻¹ Jᵀ
        let mut jt = *jac;
        for r in 0..L {
            forward(chol, inv_d, &mut jt[r]);
        }
        let mut minv_jt = jt;
        for r in 0..L {
            backward_t(chol, inv_d, &mut minv_jt[r]);
        }
        let mut d = [[0.0; L]; L];
        for a in 0..L {
            for b in 0..=a {
                let v = dot(&jt[a], &jt[b]);
                d[a][b] = v;
                d[b][a] = v;
            }
        }
        // Ā = M_e^½ D M_e^½
        let mut abar = sandwich(&self.me_sqrt, &d);
        symmetrize(&mut abar);
        let mut lambda = [[0.0; L]; L];
        let mut mu_min = f64::INFINITY;
        let mut undamped = false;
        let mut eig = [0.0; L];
        if symmetric_eigenvalues(&abar, &mut eig) {
            for r in 0..L {
                mu_min = mu_min.min(eig[r]);
            }
            if mu_min >= x.mu0 {
                if let Some(inv) = spd_inverse(&d) {
                    lambda = inv;
                    undamped = true;
                }
            }
        }
        if !undamped {
            mu_min = f64::INFINITY;
            let mut v = [[0.0; L]; L];
            symmetric_eigen(&mut abar, &mut v, &mut eig);
            let mut f = [0.0; L];
            for r in 0..L {
                mu_min = mu_min.min(eig[r]);
                f[r] = damped_reciprocal(eig[r], x.mu0);
            }
            let mut dd = [[0.0; L]; L];
            for i in 0..L {
                for j in 0..L {
                    let mut s = 0.0;
                    for k in 0..L {
                        s += v[i][k] * f[k] * v[j][k];
                    }
                    dd[i][j] = s;
                }
            }
            lambda = sandwich(&self.me_sqrt, &dd);
            symmetrize(&mut lambda);
        }
        // J̄ = M⁻¹ Jᵀ Λ (stored as J̄ᵀ rows: jbar_t[r] = column r of J̄), N = I − Jᵀ J̄ᵀ
        let mut jbar_t = [[0.0; M]; L];
        for r in 0..L {
            for i in 0..M {
                let mut acc = 0.0;
                for k in 0..L {
                    acc += minv_jt[k][i] * lambda[k][r];
                }
                jbar_t[r][i] = acc;
            }
        }
        let mut proj = [[0.0; M]; M];
        for i in 0..M {
            for j in 0..M {
                let mut acc = if i == j { 1.0 } else { 0.0 };
                for r in 0..L {
                    acc -= jac[r][i] * jbar_t[r][j];
                }
                proj[i][j] = acc;
            }
        }

        // eq. 4: τ_e = Jᵀ(Λ a − F_e), a = Ẍ_d − M_e⁻¹(B_e dẊ + K_e dX − F_e) − J̇q̇
        let mut t1 = [0.0; L];
        for r in 0..L {
            let mut acc = -x.f_task[r];
            for k in 0..L {
                acc += self.be[r][k] * (x.x_dot[k] - x.dx_d[k]) + self.ke[r][k] * x.dx[k];
            }
            t1[r] = acc;
        }
        let mut a_task = [0.0; L];
        for r in 0..L {
            let mut acc = x.ddx_d[r] - x.jdot_qdot[r];
            for k in 0..L {
                acc -= self.me_inv[r][k] * t1[k];
            }
            a_task[r] = acc;
        }
        let mut w_l = [0.0; L];
        for r in 0..L {
            let mut acc = -x.f_task[r];
            for k in 0..L {
                acc += lambda[r][k] * a_task[k];
            }
            w_l[r] = acc;
        }
        let g_ext = x.g_ext;
        // eq. 13 cancellation −Jᵀ(J̄ᵀ g_ext)
        let mut t2 = [0.0; L];
        for r in 0..L {
            t2[r] = dot(&jbar_t[r], &g_ext);
        }
        let mut tau_effector = [0.0; M];
        let mut tau_cancel = [0.0; M];
        for j in 0..M {
            let (mut te, mut tc) = (0.0, 0.0);
            for r in 0..L {
                te += jac[r][j] * w_l[r];
                tc += jac[r][j] * t2[r];
            }
            tau_effector[j] = te;
            tau_cancel[j] = -tc;
        }

        // model acceleration source (as `model_acceleration` + `null_space_low_rank`)
        let (fv, dxv, dxv_dot) = (&x.f_v, &x.dx_v, &x.dxv_dot);
        // g_u = g_ext − J_vᵀ F_v
        let mut g_u = g_ext;
        for j in 0..M {
            let mut acc = 0.0;
            for r in 0..R {
                acc += jv[r][j] * fv[r];
            }
            g_u[j] -= acc;
        }
        // z = J̄ a
        let mut z = [0.0; M];
        for j in 0..M {
            let mut acc = 0.0;
            for r in 0..L {
                acc += jbar_t[r][j] * a_task[r];
            }
            z[j] = acc;
        }
        // r₀ = M_v (J_v z + J̇_v q̇ − Ẍ_v^d) + B_v dẊ_v + K_v dX_v − F_v
        let mut rv = [0.0; R];
        for r in 0..R {
            rv[r] = x.jv_dot_qdot[r] - x.ddxv_d[r] + dot(&jv[r], &z);
        }
        let mut r0 = [0.0; R];
        for a in 0..R {
            let mut acc = -fv[a];
            for b in 0..R {
                acc += self.mv[a][b] * rv[b] + self.bv[a][b] * dxv_dot[b] + self.kv[a][b] * dxv[b];
            }
            r0[a] = acc;
        }
        // e = L⁻¹ (J_vᵀ r₀ − g_u)
        let mut e = [0.0; M];
        for j in 0..M {
            let mut acc = -g_u[j];
            for r in 0..R {
                acc += jv[r][j] * r0[r];
            }
            e[j] = acc;
        }
        forward(chol, inv_d, &mut e);
        // P̃ = I − J̃ᵀ Λ J̃ (symmetric)
        let mut q = [[0.0; L]; M];
        for i in 0..M {
            for a in 0..L {
                let mut acc = 0.0;
                for b in 0..L {
                    acc += jt[b][i] * lambda[b][a];
                }
                q[i][a] = acc;
            }
        }
        let mut pt = [[0.0; M]; M];
        for i in 0..M {
            for j in 0..M {
                let mut acc = if i == j { 1.0 } else { 0.0 };
                for a in 0..L {
                    acc -= q[i][a] * jt[a][j];
                }
                pt[i][j] = acc;
            }
        }
        symmetrize(&mut pt);
        // b = −P̃ e
        let mut bm = [0.0; M];
        for i in 0..M {
            bm[i] = -dot(&pt[i], &e);
        }
        // G = L⁻¹ J_vᵀ (rows of gt = columns of G), K = P̃ G, C = K M_v^½ (columns as rows of ct)
        let mut gt = *jv;
        for r in 0..R {
            forward(chol, inv_d, &mut gt[r]);
        }
        let mut kt = [[0.0; M]; R];
        for r in 0..R {
            for i in 0..M {
                kt[r][i] = dot(&pt[i], &gt[r]);
            }
        }
        let mut ct = [[0.0; M]; R];
        for a in 0..R {
            for i in 0..M {
                let mut acc = 0.0;
                for b in 0..R {
                    acc += kt[b][i] * self.mv_sqrt[b][a];
                }
                ct[a][i] = acc;
            }
        }
        // Cᵀ C = U diag(ν) Uᵀ
        let mut s_rr = [[0.0; R]; R];
        for a in 0..R {
            for b in 0..=a {
                let v = dot(&ct[a], &ct[b]);
                s_rr[a][b] = v;
                s_rr[b][a] = v;
            }
        }
        let mut u = [[0.0; R]; R];
        let mut nu = [0.0; R];
        if R == 1 {
            nu[0] = s_rr[0][0];
            u[0][0] = 1.0;
        } else {
            symmetric_eigen(&mut s_rr, &mut u, &mut nu);
        }
        // H's eigenvalues, decreasing: the ν (the largest m of them) and zeros
        let mut ratios = [f64::NEG_INFINITY; M];
        for k in 0..R {
            let v = nu[k];
            if v <= ratios[M - 1] {
                continue;
            }
            let mut i = M - 1;
            while i > 0 && ratios[i - 1] < v {
                ratios[i] = ratios[i - 1];
                i -= 1;
            }
            ratios[i] = v;
        }
        for r in ratios.iter_mut() {
            if *r == f64::NEG_INFINITY {
                *r = 0.0;
            }
        }
        // w = C U diag(f(ν)/ν) Uᵀ Cᵀ b, q̈ = J̄ a + L⁻ᵀ w
        let mut w = low_rank_apply(&ct, &u, &nu, &bm, |v| damped_reciprocal_over(v, x.nu0));
        backward_t(chol, inv_d, &mut w);
        let mut acc_used = [0.0; M];
        for j in 0..M {
            acc_used[j] = z[j] + w[j];
        }
        // damping of the uncovered directions: τ_d = −L (P̃ e − C U diag(f(ν)) Uᵀ Cᵀ e), e = L⁻¹ D q̇
        let mut damp = [0.0; M];
        if x.null_damping > 0.0 {
            let mut ed = [0.0; M];
            for j in 0..M {
                ed[j] = x.null_damping * x.dq[j];
            }
            forward(chol, inv_d, &mut ed);
            let wd = low_rank_apply(&ct, &u, &nu, &ed, |v| damped_reciprocal(v, x.nu0));
            let mut pu = [0.0; M];
            for i in 0..M {
                pu[i] = dot(&pt[i], &ed) - wd[i];
            }
            for i in 0..M {
                let mut acc = 0.0;
                for k in 0..=i {
                    acc += chol[i][k] * pu[k];
                }
                damp[i] = -acc;
            }
        }

        // eq. 16: τ_add = N(−J_vᵀ r_v + M q̈) + τ_d, r_v = M_v dẌ_v + B_v dẊ_v + K_v dX_v
        for r in 0..R {
            rv[r] = x.jv_dot_qdot[r] - x.ddxv_d[r] + dot(&jv[r], &acc_used);
        }
        let mut rr = [0.0; R];
        for a in 0..R {
            let mut acc = 0.0;
            for b in 0..R {
                acc += self.mv[a][b] * rv[b] + self.bv[a][b] * dxv_dot[b] + self.kv[a][b] * dxv[b];
            }
            rr[a] = acc;
        }
        let mut subtask = [0.0; M];
        for j in 0..M {
            let mut acc = 0.0;
            for r in 0..R {
                acc -= jv[r][j] * rr[r];
            }
            for k in 0..M {
                acc += x.mass[j][k] * acc_used[k];
            }
            subtask[j] = acc;
        }
        let mut tau_add = [0.0; M];
        for i in 0..M {
            tau_add[i] = dot(&proj[i], &subtask) + damp[i];
        }
        LawOut {
            lambda,
            jbar_t,
            proj,
            tau_effector,
            tau_cancel,
            tau_add,
            acc_used,
            subtask,
            null_ratios: ratios,
            mu_min: mu_min.max(0.0),
        }
    }
}

/// Per-step quantities the fixed-size law reads, on the stack.
pub(crate) struct LawIn<const M: usize, const L: usize, const R: usize> {
    /// L with M = L Lᵀ (zero upper part), M (both triangles), (m x m); 1/Lᵢᵢ, (m)
    pub chol: [[f64; M]; M],
    pub mass: [[f64; M]; M],
    pub chol_inv_diag: [f64; M],
    /// task Jacobian J, (l x m)
    pub jac: [[f64; M]; L],
    /// J̇q̇, Ẋ, F_e, dX, Ẋ_d, Ẍ_d in task coordinates, (l)
    pub jdot_qdot: [f64; L],
    pub x_dot: [f64; L],
    pub f_task: [f64; L],
    pub dx: [f64; L],
    pub dx_d: [f64; L],
    pub ddx_d: [f64; L],
    /// virtual Jacobian J_v, (n_r x m)
    pub jv: [[f64; M]; R],
    /// J̇_v q̇, F_v, dX_v, dẊ_v, Ẍ_v^d, (n_r)
    pub jv_dot_qdot: [f64; R],
    pub f_v: [f64; R],
    pub dx_v: [f64; R],
    pub dxv_dot: [f64; R],
    pub ddxv_d: [f64; R],
    /// g_ext = Σ J_ptᵀ fᵢ + J6ᵀ h_u, q̇, (m)
    pub g_ext: [f64; M],
    pub dq: [f64; M],
    /// 1/max_inertia_ratio, min_null_inertia_ratio, null-space damping D
    pub mu0: f64,
    pub nu0: f64,
    pub null_damping: f64,
}

impl<const M: usize, const L: usize, const R: usize> LawIn<M, L, R> {
    /// Every array zero, the numerics as given.
    pub fn zeroed(mu0: f64, nu0: f64, null_damping: f64) -> Self {
        LawIn {
            chol: [[0.0; M]; M],
            mass: [[0.0; M]; M],
            chol_inv_diag: [0.0; M],
            jac: [[0.0; M]; L],
            jdot_qdot: [0.0; L],
            x_dot: [0.0; L],
            f_task: [0.0; L],
            dx: [0.0; L],
            dx_d: [0.0; L],
            ddx_d: [0.0; L],
            jv: [[0.0; M]; R],
            jv_dot_qdot: [0.0; R],
            f_v: [0.0; R],
            dx_v: [0.0; R],
            dxv_dot: [0.0; R],
            ddxv_d: [0.0; R],
            g_ext: [0.0; M],
            dq: [0.0; M],
            mu0,
            nu0,
            null_damping,
        }
    }
}

/// Results of [`SmallLaw::solve`].
pub(crate) struct LawOut<const M: usize, const L: usize, const R: usize> {
    /// Λ, (l x l); J̄ᵀ, (l x m); N, (m x m)
    pub lambda: [[f64; L]; L],
    pub jbar_t: [[f64; M]; L],
    pub proj: [[f64; M]; M],
    /// τ_effector, τ_cancel, τ_add, the model q̈, the subtask torque y, H's eigenvalues, (m)
    pub tau_effector: [f64; M],
    pub tau_cancel: [f64; M],
    pub tau_add: [f64; M],
    pub acc_used: [f64; M],
    pub subtask: [f64; M],
    pub null_ratios: [f64; M],
    /// min eig(Ā) (≥ 0)
    pub mu_min: f64,
}

impl<const M: usize, const L: usize, const R: usize> LawOut<M, L, R> {
    /// The results into the diagnostics (Λ, J̄, N, τ parts, q̈, y, ν).
    #[inline(always)]
    pub fn write_terms(&self, t: &mut Terms) {
        let lam = &mut t.lambda.as_mut_slice()[..L * L];
        for b in 0..L {
            for a in 0..L {
                lam[b * L + a] = self.lambda[a][b];
            }
        }
        // column-major: J̄ column r is jbar_t[r]
        let jb = &mut t.jbar.as_mut_slice()[..M * L];
        for r in 0..L {
            jb[r * M..(r + 1) * M].copy_from_slice(&self.jbar_t[r]);
        }
        let pr = &mut t.projector.as_mut_slice()[..M * M];
        for j in 0..M {
            for i in 0..M {
                pr[j * M + i] = self.proj[i][j];
            }
        }
        t.tau_effector.as_mut_slice()[..M].copy_from_slice(&self.tau_effector);
        t.tau_cancel.as_mut_slice()[..M].copy_from_slice(&self.tau_cancel);
        t.tau_add.as_mut_slice()[..M].copy_from_slice(&self.tau_add);
        t.acc_used.as_mut_slice()[..M].copy_from_slice(&self.acc_used);
        t.subtask_torque.as_mut_slice()[..M].copy_from_slice(&self.subtask);
        t.null_inertia_ratios.as_mut_slice()[..M].copy_from_slice(&self.null_ratios);
    }
}

#[inline(always)]
fn dot<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    let mut s = 0.0;
    for i in 0..N {
        s += a[i] * b[i];
    }
    s
}

/// L y = b in place (L lower triangular, `inv_d` = 1/Lᵢᵢ).
#[inline(always)]
fn forward<const N: usize>(l: &[[f64; N]; N], inv_d: &[f64; N], b: &mut [f64; N]) {
    for i in 0..N {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * b[k];
        }
        b[i] = s * inv_d[i];
    }
}

/// Lᵀ x = b in place (L lower triangular, `inv_d` = 1/Lᵢᵢ).
#[inline(always)]
fn backward_t<const N: usize>(l: &[[f64; N]; N], inv_d: &[f64; N], b: &mut [f64; N]) {
    for i in (0..N).rev() {
        let mut s = b[i];
        for k in (i + 1)..N {
            s -= l[k][i] * b[k];
        }
        b[i] = s * inv_d[i];
    }
}

/// S A S (S symmetric).
fn sandwich<const N: usize>(sm: &[[f64; N]; N], a: &[[f64; N]; N]) -> [[f64; N]; N] {
    let mut out = [[0.0; N]; N];
    for j in 0..N {
        let mut col = [0.0; N];
        for p in 0..N {
            let mut sa = 0.0;
            for q in 0..N {
                sa += a[p][q] * sm[q][j];
            }
            col[p] = sa;
        }
        for i in 0..N {
            out[i][j] = dot(&sm[i], &col);
        }
    }
    out
}

fn symmetrize<const N: usize>(a: &mut [[f64; N]; N]) {
    for i in 0..N {
        for j in (i + 1)..N {
            let v = 0.5 * (a[i][j] + a[j][i]);
            a[i][j] = v;
            a[j][i] = v;
        }
    }
}

/// A⁻¹ of a symmetric positive-definite A by Cholesky (symmetrised); None if A is not definite.
/// N = 2: [[d, −b], [−b, a]] / (ad − b²), definite iff a > 0 and ad − b² > 0 (the two Cholesky
/// pivots are a and (ad − b²)/a).
fn spd_inverse<const N: usize>(a: &[[f64; N]; N]) -> Option<[[f64; N]; N]> {
    if N == 2 {
        let (p, q, r) = (a[0][0], 0.5 * (a[0][1] + a[1][0]), a[1][1]);
        let det = p * r - q * q;
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // also rejects NaN
        if !(p > 0.0 && det > 0.0 && p.is_finite() && det.is_finite()) {
            return None;
        }
        let inv = 1.0 / det;
        let mut out = [[0.0; N]; N];
        out[0][0] = r * inv;
        out[1][1] = p * inv;
        out[0][1] = -q * inv;
        out[1][0] = -q * inv;
        return Some(out);
    }
    let mut l = [[0.0; N]; N];
    let mut inv_d = [0.0; N];
    for j in 0..N {
        let mut d = a[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // also rejects NaN
        if !(d > 0.0) || !d.is_finite() {
            return None;
        }
        let d = d.sqrt();
        l[j][j] = d;
        inv_d[j] = 1.0 / d;
        for i in (j + 1)..N {
            let mut x = a[i][j];
            for k in 0..j {
                x -= l[i][k] * l[j][k];
            }
            l[i][j] = x / d;
        }
    }
    let mut inv = [[0.0; N]; N];
    for c in 0..N {
        let mut e = [0.0; N];
        e[c] = 1.0;
        forward(&l, &inv_d, &mut e);
        backward_t(&l, &inv_d, &mut e);
        inv[c] = e;
    }
    symmetrize(&mut inv);
    Some(inv)
}

/// C U diag(g(ν)) Uᵀ Cᵀ x (columns of C as rows of `ct`).
#[inline(always)]
fn low_rank_apply<const M: usize, const R: usize>(
    ct: &[[f64; M]; R],
    u: &[[f64; R]; R],
    nu: &[f64; R],
    x: &[f64; M],
    g: impl Fn(f64) -> f64,
) -> [f64; M] {
    let mut y = [0.0; R];
    for r in 0..R {
        y[r] = dot(&ct[r], x);
    }
    let mut z = [0.0; R];
    for k in 0..R {
        let mut acc = 0.0;
        for r in 0..R {
            acc += u[r][k] * y[r];
        }
        z[k] = acc * g(nu[k]);
    }
    for r in 0..R {
        let mut acc = 0.0;
        for k in 0..R {
            acc += u[r][k] * z[k];
        }
        y[r] = acc;
    }
    let mut w = [0.0; M];
    for i in 0..M {
        let mut acc = 0.0;
        for r in 0..R {
            acc += ct[r][i] * y[r];
        }
        w[i] = acc;
    }
    w
}

/// Cyclic Jacobi (as `linalg::symmetric_eigen`): A = V diag(λ) Vᵀ, A destroyed, eigenvectors in
/// the columns of V (v[i][k]: component i of vector k). Unsorted.
fn symmetric_eigen<const N: usize>(
    a: &mut [[f64; N]; N],
    v: &mut [[f64; N]; N],
    eig: &mut [f64; N],
) {
    for i in 0..N {
        for j in 0..N {
            v[i][j] = if i == j { 1.0 } else { 0.0 };
        }
    }
    let mut scale = 0.0f64;
    for i in 0..N {
        for j in 0..N {
            scale = scale.max(a[i][j].abs());
        }
    }
    if scale > 0.0 && scale.is_finite() {
        for _ in 0..MAX_SWEEPS {
            let mut off = 0.0;
            for p in 0..N {
                for q in (p + 1)..N {
                    off += a[p][q] * a[p][q];
                }
            }
            if off.sqrt() <= 1e-300 + f64::EPSILON * 1e-3 * scale {
                break;
            }
            for p in 0..N {
                for q in (p + 1)..N {
                    let apq = a[p][q];
                    if apq.abs() <= 1e-300 {
                        continue;
                    }
                    let (app, aqq) = (a[p][p], a[q][q]);
                    let (c, s, _) = jacobi_rotation(app, aqq, apq);
                    for k in 0..N {
                        let (akp, akq) = (a[k][p], a[k][q]);
                        a[k][p] = c * akp - s * akq;
                        a[k][q] = s * akp + c * akq;
                    }
                    for k in 0..N {
                        let (apk, aqk) = (a[p][k], a[q][k]);
                        a[p][k] = c * apk - s * aqk;
                        a[q][k] = s * apk + c * aqk;
                    }
                    for k in 0..N {
                        let (vkp, vkq) = (v[k][p], v[k][q]);
                        v[k][p] = c * vkp - s * vkq;
                        v[k][q] = s * vkp + c * vkq;
                    }
                }
            }
        }
    }
    for i in 0..N {
        eig[i] = a[i][i];
    }
}

/// Eigenvalues only (as `linalg::symmetric_eigenvalues`): n ≤ 2 in closed form, larger n by
/// Householder tridiagonalisation and implicit QL; false if QL did not converge.
fn symmetric_eigenvalues<const N: usize>(a0: &[[f64; N]; N], eig: &mut [f64; N]) -> bool {
    match N {
        0 => return true,
        1 => {
            eig[0] = a0[0][0];
            return eig[0].is_finite();
        }
        2 => {
            let (app, apq, aqq) = (a0[0][0], 0.5 * (a0[0][1] + a0[1][0]), a0[1][1]);
            if apq == 0.0 {
                eig[0] = app;
                eig[1] = aqq;
            } else {
                let zeta = (aqq - app) / (2.0 * apq);
                let t = if zeta == 0.0 {
                    1.0
                } else {
                    zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt())
                };
                eig[0] = app - t * apq;
                eig[1] = aqq + t * apq;
            }
            return eig[0].is_finite() && eig[1].is_finite();
        }
        _ => {}
    }
    let n = N;
    let mut a = *a0;
    let mut off = [0.0; N];
    for i in (1..n).rev() {
        let l = i - 1;
        let mut h = 0.0;
        if l > 0 {
            let mut scale = 0.0;
            for k in 0..=l {
                scale += a[i][k].abs();
            }
            if scale == 0.0 {
                off[i] = a[i][l];
            } else {
                for k in 0..=l {
                    a[i][k] /= scale;
                    h += a[i][k] * a[i][k];
                }
                let f = a[i][l];
                let g = if f >= 0.0 { -h.sqrt() } else { h.sqrt() };
                off[i] = scale * g;
                h -= f * g;
                a[i][l] = f - g;
                let mut f = 0.0;
                for j in 0..=l {
                    let mut g = 0.0;
                    for k in 0..=j {
                        g += a[j][k] * a[i][k];
                    }
                    for k in (j + 1)..=l {
                        g += a[k][j] * a[i][k];
                    }
                    off[j] = g / h;
                    f += off[j] * a[i][j];
                }
                let hh = f / (h + h);
                for j in 0..=l {
                    let f = a[i][j];
                    let g = off[j] - hh * f;
                    off[j] = g;
                    for k in 0..=j {
                        a[j][k] -= f * off[k] + g * a[i][k];
                    }
                }
            }
        } else {
            off[i] = a[i][l];
        }
    }
    for i in 0..n {
        eig[i] = a[i][i];
    }
    for i in 1..n {
        off[i - 1] = off[i];
    }
    off[n - 1] = 0.0;
    for l in 0..n {
        let mut iter = 0;
        loop {
            let mut m = l;
            while m + 1 < n {
                let dd = eig[m].abs() + eig[m + 1].abs();
                if off[m].abs() <= f64::EPSILON * dd {
                    break;
                }
                m += 1;
            }
            if m == l {
                break;
            }
            iter += 1;
            if iter > 60 {
                return false;
            }
            let mut g = (eig[l + 1] - eig[l]) / (2.0 * off[l]);
            let mut r = (g * g + 1.0).sqrt();
            g = eig[m] - eig[l] + off[l] / (g + if g >= 0.0 { r.abs() } else { -r.abs() });
            let (mut s, mut c, mut p) = (1.0, 1.0, 0.0);
            let mut i = m;
            let mut deflated = false;
            while i > l {
                i -= 1;
                let f = s * off[i];
                let b = c * off[i];
                r = (f * f + g * g).sqrt();
                off[i + 1] = r;
                if r == 0.0 {
                    eig[i + 1] -= p;
                    off[m] = 0.0;
                    deflated = true;
                    break;
                }
                s = f / r;
                c = g / r;
                g = eig[i + 1] - p;
                r = (eig[i] - g) * s + 2.0 * c * b;
                p = s * r;
                eig[i + 1] = g + p;
                g = c * r - b;
            }
            if deflated {
                continue;
            }
            eig[l] -= p;
            off[l] = g;
            off[m] = 0.0;
        }
    }
    (0..n).all(|i| eig[i].is_finite())
}

/// Capacity of the fixed-size singular-value routine (rows and columns of J_c).
pub(crate) const SV_CAP: usize = 8;

/// As `linalg::singular_values_warm` on stack arrays: singular values of the rows x cols matrix
/// `a` (a[i][j], row-major) by one-sided Jacobi started from the k x k right rotation `rot`
/// (k = min(rows, cols), re-orthonormalised, replaced by I if not close to orthogonal), which
/// returns the new rotation; into `sv[..k]`, decreasing. rows, cols ≤ SV_CAP. The usual shapes
/// run with compile-time sizes.
pub(crate) fn singular_values_warm_small(
    a: &[[f64; SV_CAP]; SV_CAP],
    rows: usize,
    cols: usize,
    rot: &mut DMatrix<f64>,
    sv: &mut DVector<f64>,
) -> usize {
    let (r, k) = if rows >= cols {
        (rows, cols)
    } else {
        (cols, rows)
    };
    assert!(r <= SV_CAP && k <= SV_CAP && rot.nrows() >= k && rot.ncols() >= k && sv.len() >= k);
    let tall = rows >= cols;
    let gram = match (r, k) {
        (2, 2) => gram_singular_values::<2, 2>(a, tall, sv),
        (3, 2) => gram_singular_values::<2, 3>(a, tall, sv),
        (3, 3) => gram_singular_values::<3, 3>(a, tall, sv),
        (4, 3) => gram_singular_values::<3, 4>(a, tall, sv),
        (r, 2) => gram_singular_values_dyn::<2>(a, tall, r, sv),
        (r, 3) => gram_singular_values_dyn::<3>(a, tall, r, sv),
        _ => false,
    };
    if gram {
        return k;
    }
    macro_rules! shapes {
        ($(($rr:literal, $kk:literal)),*) => {
            match (r, k) {
                $(($rr, $kk) => singular_values_warm_fixed::<$rr, $kk>(a, tall, rot, sv),)*
                _ => singular_values_warm_dyn(a, rows, cols, rot, sv),
            }
        };
    }
    shapes!(
        (2, 2),
        (3, 2),
        (3, 3),
        (4, 3),
        (6, 3),
        (6, 4),
        (6, 6),
        (7, 4),
        (7, 6),
        (7, 7)
    )
}

/// Smallest λ_min/λ_max of the Gram matrix for which `gram_singular_values` answers: σ_min ≥
/// 10^-1.5 σ_max.
const GRAM_MIN_RATIO: f64 = 1e-3;

/// Singular values of the rows x cols matrix `a` (k = min(rows, cols) = 2 or 3) as σᵢ = √λᵢ of its
/// k x k Gram matrix G (AᵀA or AAᵀ), the λ in closed form: k = 2 from the mean and half-gap, k = 3
/// by the trigonometric solution of the characteristic cubic (λ = q + 2p cos(φ + 2πj/3), φ =
/// acos(det((G − qI)/p)/2)/3). Each λ has an absolute error of a few ε λ_max, i.e. σᵢ one of a few
/// ε σ_max²/σᵢ; only when λ_min ≥ `GRAM_MIN_RATIO` λ_max (then that is ≤ ~32 · few ε σ_max, below
/// 10⁻¹³ σ_max) are the values taken (into `sv[..k]`, decreasing, true), else false and the
/// caller runs Jacobi. The rank test (σ > 10⁻⁶ σ_max by default) is then full rank either way.
/// K = min(rows, cols), N = max(rows, cols) at compile time (`tall`: rows ≥ cols).
#[inline(always)]
fn gram_singular_values<const K: usize, const N: usize>(
    a: &[[f64; SV_CAP]; SV_CAP],
    tall: bool,
    sv: &mut DVector<f64>,
) -> bool {
    gram_singular_values_dyn::<K>(a, tall, N, sv)
}

/// `gram_singular_values` with the long side n at run time.
#[inline(always)]
fn gram_singular_values_dyn<const K: usize>(
    a: &[[f64; SV_CAP]; SV_CAP],
    tall: bool,
    n: usize,
    sv: &mut DVector<f64>,
) -> bool {
    let k = K;
    // g[i][j] = Σ_x A(x, i) A(x, j) (tall) or Σ_x A(i, x) A(j, x) (wide)
    let mut g = [[0.0; 3]; 3];
    if tall {
        for i in 0..K {
            for j in 0..=i {
                let mut acc = 0.0;
                for x in 0..n.min(SV_CAP) {
                    acc += a[x][i] * a[x][j];
                }
                g[i][j] = acc;
            }
        }
    } else {
        for i in 0..K {
            for j in 0..=i {
                let mut acc = 0.0;
                for x in 0..n.min(SV_CAP) {
                    acc += a[i][x] * a[j][x];
                }
                g[i][j] = acc;
            }
        }
    }
    let mut lam = [0.0; 3];
    if k == 2 {
        let (p, q, r) = (g[0][0], g[1][0], g[1][1]);
        let mean = 0.5 * (p + r);
        let half = 0.5 * (p - r);
        let d = (half * half + q * q).sqrt();
        lam[0] = mean + d;
        lam[1] = mean - d;
    } else {
        let (a00, a11, a22, a01, a02, a12) = (g[0][0], g[1][1], g[2][2], g[1][0], g[2][0], g[2][1]);
        let p1 = a01 * a01 + a02 * a02 + a12 * a12;
        let q = (a00 + a11 + a22) / 3.0;
        let (b00, b11, b22) = (a00 - q, a11 - q, a22 - q);
        let p2 = b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * p1;
        if p2 > 0.0 {
            let p = (p2 / 6.0).sqrt();
            // det(G − qI)
            let det = b00 * (b11 * b22 - a12 * a12) - a01 * (a01 * b22 - a12 * a02)
                + a02 * (a01 * a12 - b11 * a02);
            let r = (det / (2.0 * p * p * p)).clamp(-1.0, 1.0);
            let (sn, cs) = crate::dynamics::trig::sin_cos(r.acos() / 3.0);
            // cos(φ + 2π/3) = −cos φ / 2 − (√3/2) sin φ
            lam[0] = q + 2.0 * p * cs;
            lam[2] = q - p * (cs + 3f64.sqrt() * sn);
            lam[1] = 3.0 * q - lam[0] - lam[2];
        } else {
            lam = [q; 3];
        }
    }
    let (lmax, lmin) = (lam[0], lam[k - 1]);
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // also rejects NaN
    if !(lmin >= GRAM_MIN_RATIO * lmax && lmax > 0.0 && lmax.is_finite()) {
        return false;
    }
    // λ₂ from the trace can sit a rounding error outside [λ₃, λ₁]
    if k == 3 {
        lam[1] = lam[1].clamp(lam[2], lam[0]);
    }
    let out = &mut sv.as_mut_slice()[..k];
    for i in 0..k {
        out[i] = lam[i].sqrt();
    }
    true
}

/// Jacobi rotation (c, s, t = s/c) that zeroes γ between columns of squared norms α, β:
/// ζ = (β − α)/(2γ), t = sign ζ/(|ζ| + √(1 + ζ²)), c = 1/√(1 + t²). With u = 1/(2ζ) = γ/(β − α),
/// t = u − u³ + 2u⁵ − … and c = 1 − t²/2 + 3t⁴/8 − …; for |u| ≤ 2⁻¹⁴ (the later sweeps of a warm
/// start) the dropped terms are below 2⁻⁵⁵ relative, so t = u(1 − u²), c = 1 − t²/2 agree with the
/// closed form to rounding, with one division and no square root.
#[inline(always)]
fn jacobi_rotation(alpha: f64, beta: f64, gamma: f64) -> (f64, f64, f64) {
    let diff = beta - alpha;
    if diff.abs() >= 16_384.0 * gamma.abs() {
        let u = gamma / diff;
        let t = u - u * u * u;
        let c = 1.0 - 0.5 * (t * t);
        return (c, c * t, t);
    }
    let zeta = diff / (2.0 * gamma);
    let t = if zeta == 0.0 {
        1.0
    } else {
        zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt())
    };
    let c = 1.0 / (1.0 + t * t).sqrt();
    (c, c * t, t)
}

/// 1/√x; for |x − 1| ≤ 2⁻²⁸ (a column of a rotation that was orthonormal last step) the Newton
/// form 3/2 − x/2, whose error (3/8)(x − 1)² is below 2⁻⁵⁷.
#[inline(always)]
fn inv_sqrt_near_one(x: f64) -> f64 {
    if (x - 1.0).abs() <= 3.725_290_298_461_914e-9 {
        1.5 - 0.5 * x
    } else {
        1.0 / x.sqrt()
    }
}

/// `singular_values_warm_small` for an R x K (tall) or K x R (wide, `!tall`) matrix, R ≥ K.
#[inline(never)]
fn singular_values_warm_fixed<const R: usize, const K: usize>(
    a: &[[f64; SV_CAP]; SV_CAP],
    tall: bool,
    rot: &mut DMatrix<f64>,
    sv: &mut DVector<f64>,
) -> usize {
    // v[j][x]: component x of column j
    let mut v = [[0.0; K]; K];
    for j in 0..K {
        for x in 0..K {
            v[j][x] = rot[(x, j)];
        }
    }
    let mut ok = true;
    'mgs: for j in 0..K {
        for i in 0..j {
            let d = dot(&v[i], &v[j]);
            for x in 0..K {
                v[j][x] -= d * v[i][x];
            }
        }
        let n2 = dot(&v[j], &v[j]);
        if !(n2 > 0.25 && n2 < 4.0) {
            ok = false;
            break 'mgs;
        }
        let inv = inv_sqrt_near_one(n2);
        for x in 0..K {
            v[j][x] *= inv;
        }
    }
    if !ok {
        for j in 0..K {
            for x in 0..K {
                v[j][x] = if x == j { 1.0 } else { 0.0 };
            }
        }
    }
    // W = A V (tall) or Aᵀ V (wide): w[j] is column j, length R
    let mut w = [[0.0; R]; K];
    for j in 0..K {
        for i in 0..R {
            let mut acc = 0.0;
            for x in 0..K {
                let at = if tall { a[i][x] } else { a[x][i] };
                acc += at * v[j][x];
            }
            w[j][i] = acc;
        }
    }
    let mut norms = [0.0; K];
    for _ in 0..MAX_SWEEPS {
        for j in 0..K {
            norms[j] = w[j].iter().map(|x| x * x).sum();
        }
        let mut rotated = false;
        for p in 0..K {
            for q in (p + 1)..K {
                let gamma = dot(&w[p], &w[q]);
                let (alpha, beta) = (norms[p], norms[q]);
                if gamma * gamma <= 1e-30 * (alpha * beta) || gamma == 0.0 {
                    continue;
                }
                rotated = true;
                let (c, s, t) = jacobi_rotation(alpha, beta, gamma);
                for i in 0..R {
                    let (xp, xq) = (w[p][i], w[q][i]);
                    w[p][i] = c * xp - s * xq;
                    w[q][i] = s * xp + c * xq;
                }
                for x in 0..K {
                    let (xp, xq) = (v[p][x], v[q][x]);
                    v[p][x] = c * xp - s * xq;
                    v[q][x] = s * xp + c * xq;
                }
                norms[p] = (alpha - t * gamma).max(0.0);
                norms[q] = (beta + t * gamma).max(0.0);
            }
        }
        if !rotated {
            break;
        }
    }
    for j in 0..K {
        norms[j] = w[j].iter().map(|x| x * x).sum::<f64>().sqrt();
    }
    for i in 1..K {
        let x = norms[i];
        let mut j = i;
        while j > 0 && norms[j - 1] < x {
            norms[j] = norms[j - 1];
            j -= 1;
        }
        norms[j] = x;
    }
    for j in 0..K {
        sv[j] = norms[j];
        for x in 0..K {
            rot[(x, j)] = v[j][x];
        }
    }
    K
}

/// `singular_values_warm_small` for the sizes without a compile-time instance.
fn singular_values_warm_dyn(
    a: &[[f64; SV_CAP]; SV_CAP],
    rows: usize,
    cols: usize,
    rot: &mut DMatrix<f64>,
    sv: &mut DVector<f64>,
) -> usize {
    let (r, k) = if rows >= cols {
        (rows, cols)
    } else {
        (cols, rows)
    };
    assert!(r <= SV_CAP && k <= SV_CAP && rot.nrows() >= k && rot.ncols() >= k && sv.len() >= k);
    // v[j][x]: component x of column j
    let mut v = [[0.0; SV_CAP]; SV_CAP];
    for j in 0..k {
        for x in 0..k {
            v[j][x] = rot[(x, j)];
        }
    }
    let mut ok = true;
    'mgs: for j in 0..k {
        for i in 0..j {
            let mut d = 0.0;
            for x in 0..k {
                d += v[i][x] * v[j][x];
            }
            for x in 0..k {
                v[j][x] -= d * v[i][x];
            }
        }
        let mut n2 = 0.0;
        for x in 0..k {
            n2 += v[j][x] * v[j][x];
        }
        if !(n2 > 0.25 && n2 < 4.0) {
            ok = false;
            break 'mgs;
        }
        let inv = 1.0 / n2.sqrt();
        for x in 0..k {
            v[j][x] *= inv;
        }
    }
    if !ok {
        for j in 0..k {
            for x in 0..k {
                v[j][x] = if x == j { 1.0 } else { 0.0 };
            }
        }
    }
    // W = A V (tall) or Aᵀ V (wide): w[j] is column j, length r
    let mut w = [[0.0; SV_CAP]; SV_CAP];
    for j in 0..k {
        for i in 0..r {
            let mut acc = 0.0;
            for x in 0..k {
                let at = if rows >= cols { a[i][x] } else { a[x][i] };
                acc += at * v[j][x];
            }
            w[j][i] = acc;
        }
    }
    let mut norms = [0.0; SV_CAP];
    for _ in 0..MAX_SWEEPS {
        for j in 0..k {
            norms[j] = w[j][..r].iter().map(|x| x * x).sum();
        }
        let mut rotated = false;
        for p in 0..k {
            for q in (p + 1)..k {
                let mut gamma = 0.0;
                for i in 0..r {
                    gamma += w[p][i] * w[q][i];
                }
                let (alpha, beta) = (norms[p], norms[q]);
                if gamma * gamma <= 1e-30 * (alpha * beta) || gamma == 0.0 {
                    continue;
                }
                rotated = true;
                let (c, s, t) = jacobi_rotation(alpha, beta, gamma);
                for i in 0..r {
                    let (xp, xq) = (w[p][i], w[q][i]);
                    w[p][i] = c * xp - s * xq;
                    w[q][i] = s * xp + c * xq;
                }
                for x in 0..k {
                    let (xp, xq) = (v[p][x], v[q][x]);
                    v[p][x] = c * xp - s * xq;
                    v[q][x] = s * xp + c * xq;
                }
                norms[p] = (alpha - t * gamma).max(0.0);
                norms[q] = (beta + t * gamma).max(0.0);
            }
        }
        if !rotated {
            break;
        }
    }
    for j in 0..k {
        norms[j] = w[j][..r].iter().map(|x| x * x).sum::<f64>().sqrt();
    }
    for i in 1..k {
        let x = norms[i];
        let mut j = i;
        while j > 0 && norms[j - 1] < x {
            norms[j] = norms[j - 1];
            j -= 1;
        }
        norms[j] = x;
    }
    for j in 0..k {
        sv[j] = norms[j];
        for x in 0..k {
            rot[(x, j)] = v[j][x];
        }
    }
    k
}

/// The fixed-size law for the sizes it is instantiated for (m, l, n_r active virtual rows);
/// `None` otherwise.
#[derive(Clone, Debug)]
pub(crate) enum SmallKernel {
    None,
    P3x2x2(Box<SmallLaw<3, 2, 2>>),
    P3x2x1(Box<SmallLaw<3, 2, 1>>),
    P6x2x2(Box<SmallLaw<6, 2, 2>>),
    P7x6x1(Box<SmallLaw<7, 6, 1>>),
    P7x3x1(Box<SmallLaw<7, 3, 1>>),
}

macro_rules! each_small {
    ($self:expr, $law:ident => $body:expr, $none:expr) => {
        match $self {
            SmallKernel::None => $none,
            SmallKernel::P3x2x2($law) => $body,
            SmallKernel::P3x2x1($law) => $body,
            SmallKernel::P6x2x2($law) => $body,
            SmallKernel::P7x6x1($law) => $body,
            SmallKernel::P7x3x1($law) => $body,
        }
    };
}

impl SmallKernel {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        sizes: (usize, usize, usize),
        ee: &Impedance,
        me_sqrt: &DMatrix<f64>,
        me_inv: &DMatrix<f64>,
        points: &[VirtualPoint],
        imps: &[Impedance],
        mv_sqrt: &[DMatrix<f64>],
        active: &[bool],
    ) -> Self {
        macro_rules! mk {
            ($v:ident) => {
                SmallKernel::$v(Box::new(SmallLaw::new(
                    ee, me_sqrt, me_inv, points, imps, mv_sqrt, active,
                )))
            };
        }
        match sizes {
            (3, 2, 2) => mk!(P3x2x2),
            (3, 2, 1) => mk!(P3x2x1),
            (6, 2, 2) => mk!(P6x2x2),
            (7, 6, 1) => mk!(P7x6x1),
            (7, 3, 1) => mk!(P7x3x1),
            _ => SmallKernel::None,
        }
    }

    pub fn is_some(&self) -> bool {
        !matches!(self, SmallKernel::None)
    }

    pub fn set_end_effector(
        &mut self,
        ee: &Impedance,
        me_sqrt: &DMatrix<f64>,
        me_inv: &DMatrix<f64>,
    ) {
        each_small!(self, law => law.set_end_effector(ee, me_sqrt, me_inv), ())
    }

    pub fn set_virtual(
        &mut self,
        points: &[VirtualPoint],
        imps: &[Impedance],
        mv_sqrt: &[DMatrix<f64>],
        active: &[bool],
    ) {
        each_small!(self, law => law.set_virtual(points, imps, mv_sqrt, active), ())
    }

    /// (m, l, n_r) the law is built for (n_r: active virtual rows).
    pub fn sizes(&self) -> Option<(usize, usize, usize)> {
        fn of<const M: usize, const L: usize, const R: usize>(
            _: &SmallLaw<M, L, R>,
        ) -> (usize, usize, usize) {
            (M, L, R)
        }
        each_small!(self, law => Some(of(law)), None)
    }

    /// `SmallLaw::step`; None when no size matches.
    pub fn step(&self, inp: &SmallInputs, t: &mut Terms) -> Option<f64> {
        each_small!(self, law => Some(law.step(inp, t)), None)
    }
}
