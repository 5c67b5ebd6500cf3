//! The external wrench from measured joint torques, for arms with joint torque sensors and no
//! wrist force/torque sensor (iiwa, Panda); both controllers use it when an arm's sensing source
//! is `joint_torque`.
//!
//! A link-side joint torque sensor reads τ_J = M q̈ + C q̇ + g + Jᵀ h, with h the wrench the end
//! effector applies to what it holds or touches (the wrist sensor's convention): the friction of
//! motor and gear acts before the sensor and is not in τ_J. The generalized-momentum observer of
//! [`crate::control::observer`], with τ_J in place of the command and no wrench term, estimates the
//! external joint torque
//!
//!   τ̂_ext → τ_J − M q̈ − n = Jᵀ h + (the torque the link model misses)
//!
//! at its bandwidth K_W, without a measured q̈. The wrench is the damped least-squares solution
//! of Jᵀ h = τ̂_ext − b:
//!
//!   h = (J Jᵀ + λ² I)⁻¹ J (τ̂_ext − b),   λ² = 10⁻⁶,
//!
//! exact for a six-joint arm away from singularities. The rest, τ̂_ext − b − Jᵀh (for a redundant
//! arm the part in the null space of Jᵀ, which no end-effector wrench makes: model error, or a
//! contact on the links), is added to the command with eq. (8)'s d̂, so that eq. (8) compensates
//! all of τ̂_ext.
//!
//! **d̂ with joint torque sensing** is what the link-side sensor does not see: the torque sent
//! less τ_J, the joint's friction, filtered at the observer's bandwidth. (Observing the full
//! torque balance again, as with a wrist sensor, would estimate τ̂_ext a second time at another
//! bandwidth: the two in cascade pass a(2s + a)/(s + a)², whose gain exceeds 1 near a, and the
//! loop through a stiff contact oscillates.)
//!
//! **What it cannot tell apart.** A link mass or inertia error looks like a wrench at the end
//! effector. `b` is a tare: with `tare` on, for the first [`TARE_TIME_CONSTANTS`] time constants
//! (10/K_W) the arm is taken to be at rest under the owner's expectation (the multi-arm controller:
//! the wrench that holds the object at rest; the multi-point controller: no contact), b is
//! τ̂_ext − Jᵀh_expected (over the first half of the window, while the estimate converges from its
//! seed) and then the mean of it over the second half, and it is then kept. It removes the gravity part of the model error at
//! the tare posture, not its change with posture.
//!
//! The estimate starts at the owner's expectation (the wrist sensor's filter is seeded the same
//! way), and the tare is taken over a window rather than from the first reading, so that a
//! co-simulation whose first joint torques were taken before any command reached the plant (a
//! Jacobi master's) neither drops the load nor tares it away.

use crate::control::observer::DisturbanceObserver;
use nalgebra::DVector;

/// the tare window, in time constants 1/K_W of the observer
pub const TARE_TIME_CONSTANTS: f64 = 10.0;

/// λ² of the damped least-squares wrench, in the units of J Jᵀ (m² rows, 1 for the angular rows)
pub const WRENCH_DAMPING: f64 = 1e-6;

/// Where an arm's end-effector wrench comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WrenchSource {
    /// a wrist force/torque sensor
    #[default]
    WristFt,
    /// the arm's joint torque sensors, through [`JointTorqueWrench`]
    JointTorque,
}

impl WrenchSource {
    /// The FMU's integer code: 0 wrist_ft, 1 joint_torque.
    pub fn index(self) -> i32 {
        match self {
            WrenchSource::WristFt => 0,
            WrenchSource::JointTorque => 1,
        }
    }

    pub fn from_index(i: i32) -> Option<Self> {
        match i {
            0 => Some(WrenchSource::WristFt),
            1 => Some(WrenchSource::JointTorque),
            _ => None,
        }
    }
}

/// The external-torque observer of one arm and its tare (n joints).
#[derive(Clone, Debug, PartialEq)]
pub struct JointTorqueWrench {
    /// the observer with τ_J as its input: its estimate is τ̂_ext, N.m (n)
    pub observer: DisturbanceObserver,
    /// tare b, N.m (n)
    pub tare: DVector<f64>,
    /// take the tare over the first `tare_periods` periods after the expectation
    pub tare_on_start: bool,
    /// length of the tare window, control periods
    pub tare_periods: u64,
    /// the estimate was seeded: later expectations are ignored
    pub seeded: bool,
    /// periods since the seed (saturates at `tare_periods`)
    pub periods: u64,
    /// Jᵀ h_expected of the seed, N.m (n)
    pub expected: DVector<f64>,
    /// τ̂_ext − b, N.m (n)
    pub external: DVector<f64>,
    /// τ̂_ext − b − Jᵀh: the part no end-effector wrench explains (a redundant arm's null-space
    /// model error, a contact on the links), added to the command like d̂, N.m (n)
    pub residual: DVector<f64>,
    /// τ_J − n of this period, scratch (n)
    balance: DVector<f64>,
    /// bₖ − bₖ₋₁, scratch (n)
    change: DVector<f64>,
}

impl JointTorqueWrench {
    /// `period`: the control period, s (sizes the tare window).
    pub fn new(n: usize, bandwidth: f64, tare_on_start: bool, period: f64) -> Self {
        Self {
            observer: DisturbanceObserver::new(n, bandwidth),
            tare: DVector::zeros(n),
            tare_on_start,
            tare_periods: (TARE_TIME_CONSTANTS / (bandwidth * period)).ceil().max(1.0) as u64,
            seeded: false,
            periods: 0,
            expected: DVector::zeros(n),
            external: DVector::zeros(n),
            residual: DVector::zeros(n),
            balance: DVector::zeros(n),
            change: DVector::zeros(n),
        }
    }

    /// Forgets estimate, tare and seed (reset).
    pub fn reset(&mut self) {
        self.observer.reset();
        self.tare.fill(0.0);
        self.external.fill(0.0);
        self.residual.fill(0.0);
        self.expected.fill(0.0);
        self.seeded = false;
        self.periods = 0;
    }

    /// One period: τ̂_ext from the previous period's balance (see `DisturbanceObserver::update`),
    /// then this period's τ_J − n recorded. `minus_nle(τ, out)` writes out = τ − (C q̇ + g) at qₖ,
    /// `mass_times(x, y)` y = Mₖ x; `bound[i]` clamps |τ̂_ext,i|.
    #[allow(clippy::too_many_arguments)]
    pub fn update(
        &mut self,
        period: f64,
        q: &[f64],
        dq: &[f64],
        tau_measured: &[f64],
        bound: &[f64],
        mass_times: impl FnOnce(&[f64], &mut [f64]),
        minus_nle: impl FnOnce(&[f64], &mut [f64]),
    ) {
        minus_nle(tau_measured, self.balance.as_mut_slice());
        // bₖ against the momentum change over [tₖ₋₁, tₖ]: τ_J read at tₖ, before the next command,
        // is the torque the held command gave over that period (the balance the observer records
        // is one period older: the change bₖ − bₖ₋₁ is added back)
        for i in 0..self.change.len() {
            self.change[i] = self.balance[i] - self.observer.balance_prev[i];
        }
        let change = &self.change;
        self.observer.update(period, q, dq, bound, |x, y| {
            mass_times(x, y);
            for (yi, c) in y.iter_mut().zip(change.iter()) {
                *yi -= c;
            }
        });
        self.observer.record(q, dq, self.balance.as_slice());
        if self.seeded && self.periods < self.tare_periods {
            self.periods += 1;
            if self.tare_on_start {
                // b follows τ̂_ext − Jᵀh_expected over the first half (the estimate converges
                // from the seed), then is the mean over the second (a start transient averages out)
                let half = self.tare_periods / 2;
                let w = if self.periods > half {
                    1.0 / (self.periods - half) as f64
                } else {
                    1.0
                };
                for i in 0..self.tare.len() {
                    let x = self.observer.estimate[i] - self.expected[i];
                    self.tare[i] += w * (x - self.tare[i]);
                }
            }
        }
        self.refresh();
    }

    /// Seeds the estimate with the torque the owner expects, Jᵀ h_expected (n), once; with
    /// `tare_on_start` the tare window starts (module docs).
    pub fn expect(&mut self, expected: &[f64]) {
        if self.seeded || expected.iter().any(|x| !x.is_finite()) {
            return;
        }
        self.seeded = true;
        self.periods = 0;
        self.expected.as_mut_slice().copy_from_slice(expected);
        self.observer.estimate.copy_from(&self.expected);
        self.tare.fill(0.0);
        self.refresh();
    }

    fn refresh(&mut self) {
        self.external.copy_from(&self.observer.estimate);
        self.external -= &self.tare;
    }

    /// residual = τ̂_ext − b − `explained` (= Jᵀh of the wrench solved from it), (n).
    pub fn set_explained(&mut self, explained: &[f64]) {
        for i in 0..explained.len() {
            self.residual[i] = self.external[i] - explained[i];
        }
    }

    /// The observer is interrupted (an unusable state): the next update only restarts it.
    pub fn interrupt(&mut self) {
        self.observer.interrupt();
    }
}

/// h = (J Jᵀ + λ² I)⁻¹ J τ for J (6 x n) given by `jac(r, i)`; `None` if J Jᵀ + λ² I is not
/// positive definite (a non-finite J).
pub fn wrench_from_joint_torque(
    jac: impl Fn(usize, usize) -> f64,
    n: usize,
    tau: &[f64],
) -> Option<[f64; 6]> {
    let mut a = [[0.0; 6]; 6];
    let mut rhs = [0.0; 6];
    for r in 0..6 {
        for c in 0..=r {
            let mut s = 0.0;
            for i in 0..n {
                s += jac(r, i) * jac(c, i);
            }
            a[r][c] = s;
            a[c][r] = s;
        }
        a[r][r] += WRENCH_DAMPING;
        rhs[r] = (0..n).map(|i| jac(r, i) * tau[i]).sum();
    }
    solve_spd6(&a, &rhs)
}

/// x = A⁻¹ b for a symmetric positive-definite 6 x 6 A (Cholesky); `None` if it is not.
fn solve_spd6(a: &[[f64; 6]; 6], b: &[f64; 6]) -> Option<[f64; 6]> {
    let mut l = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in 0..=i {
            let mut s = a[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            if i == j {
                if !(s > 0.0) {
                    return None;
                }
                l[i][i] = s.sqrt();
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    }
    let mut y = *b;
    for i in 0..6 {
        for k in 0..i {
            y[i] -= l[i][k] * y[k];
        }
        y[i] /= l[i][i];
    }
    for i in (0..6).rev() {
        for k in i + 1..6 {
            y[i] -= l[k][i] * y[k];
        }
        y[i] /= l[i][i];
    }
    y.iter().all(|x| x.is_finite()).then_some(y)
}

#[cfg(test)]
mod tests {
    use super::*;

    // a full-rank J: the wrench that made τ = Jᵀ h comes back up to the damping
    #[test]
    fn recovers_the_wrench_of_a_six_joint_torque() {
        let jac: [[f64; 6]; 6] = std::array::from_fn(|r| {
            std::array::from_fn(|i| {
                ((r * 7 + i * 3) % 5) as f64 * 0.1 + if r == i { 0.6 } else { 0.0 }
            })
        });
        let h = [3.0, -1.0, 2.0, 0.4, -0.2, 0.1];
        let tau: Vec<f64> = (0..6)
            .map(|i| (0..6).map(|r| jac[r][i] * h[r]).sum())
            .collect();
        let back = wrench_from_joint_torque(|r, i| jac[r][i], 6, &tau).unwrap();
        for r in 0..6 {
            assert!((back[r] - h[r]).abs() < 1e-4, "{back:?}");
        }
    }

    // a redundant arm: the null-space part of τ makes no wrench
    #[test]
    fn ignores_the_null_space_part_of_a_redundant_torque() {
        let mut jac = [[0.0; 7]; 6];
        for r in 0..6 {
            jac[r][r] = 1.0;
        }
        // column 6 = column 0: τ = (1, 0, ..., 0, −1) is in the null space of J
        jac[0][6] = 1.0;
        let back =
            wrench_from_joint_torque(|r, i| jac[r][i], 7, &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0])
                .unwrap();
        assert!(back.iter().all(|x| x.abs() < 1e-9), "{back:?}");
    }

    // a 1-DOF arm at rest (n = 1 N.m): the first reading is taken before any command reached
    // the plant (τ_J = 0), then the plant holds 5 N.m where the model expects 3 + 1
    fn at_rest(s: &mut JointTorqueWrench, k: usize, tau_j: f64) {
        let q = [k as f64 * 1e-12];
        s.update(
            1e-3,
            &q,
            &[0.0],
            &[tau_j],
            &[100.0],
            |x, y| y.copy_from_slice(x),
            |t, o| o[0] = t[0] - 1.0,
        );
    }

    // over the window the external torque is the expectation, whatever the first reading; the
    // model error it ends with (1 N.m) is kept as the tare; later changes pass through
    #[test]
    fn tare_window_takes_the_model_error_not_the_first_reading() {
        let mut s = JointTorqueWrench::new(1, 200.0, true, 1e-3);
        assert_eq!(s.tare_periods, 50);
        at_rest(&mut s, 0, 0.0);
        s.expect(&[3.0]);
        assert_eq!(s.external[0], 3.0);
        // a later expectation is ignored
        s.expect(&[0.0]);
        for k in 1..=50 {
            at_rest(&mut s, k, 5.0);
            // the expectation over the first half, within the estimate's last steps after
            let tol = if k <= 25 { 1e-12 } else { 1e-2 };
            assert!((s.external[0] - 3.0).abs() < tol, "{k}: {}", s.external[0]);
        }
        // the mean over the second half of the window: 1 N.m up to e^-5 of its start gap
        assert!((s.tare[0] - 1.0).abs() < 2e-3, "{}", s.tare[0]);
        let tare = s.tare[0];
        // 2 N.m more measured at rest: the external torque converges to 3 + 2 + (1 − tare)
        for k in 51..400 {
            at_rest(&mut s, k, 7.0);
        }
        assert_eq!(s.tare[0], tare);
        assert!(
            (s.external[0] - (6.0 - tare)).abs() < 1e-9,
            "{}",
            s.external[0]
        );
    }

    // without the tare the estimate starts at the expectation and converges to the reading
    #[test]
    fn without_tare_the_estimate_converges_to_the_reading() {
        let mut s = JointTorqueWrench::new(1, 200.0, false, 1e-3);
        at_rest(&mut s, 0, 0.0);
        s.expect(&[3.0]);
        for k in 1..200 {
            at_rest(&mut s, k, 5.0);
        }
        assert_eq!(s.tare[0], 0.0);
        assert!((s.external[0] - 4.0).abs() < 1e-9, "{}", s.external[0]);
    }
}
