//! Joint-space disturbance observer: the estimate d̂ of eq. (8) (Caccavale & Villani), shared by
//! both controllers.
//!
//! The arm's model is M(q) q̈ + n(q, q̇) + Jᵀ h = τ − d, with n = C q̇ + g, h the measured wrench
//! the end effector applies to what it holds or touches, τ the applied joint torque and d the
//! torque the model misses (link mass and inertia errors, joint friction). Eq. (8) adds d̂ to τ.
//!
//! The generalized-momentum observer r = K_O (p − ∫ (τ + Cᵀq̇ − g − Jᵀh + r) dt), p = M q̇,
//! estimates d without a measured q̈: ṙ = K_O (d − r) (here r = d̂, sign folded in). Sampled at
//! the control period T with τ held over each period (a zero-order hold, as a co-simulation master
//! applies it), the momentum change over one period is M (q̇ₖ − q̇ₖ₋₁) + O(T²), and the observer
//! becomes a first-order filter of the one-period torque balance:
//!
//!   d̂ₖ = (1 − a) d̂ₖ₋₁ + a (τₖ₋₁ − nₖ₋₁ − Jᵀhₖ₋₁ − Mₖ (q̇ₖ − q̇ₖ₋₁)/T),   a = 1 − e^(−K_O T).
//!
//! τₖ₋₁ is the torque actually sent (after saturation and rate limits), so the estimate never
//! winds up against a limit. The wrench term makes the observer see model error and friction,
//! not the contact, which eq. (8)'s Jᵀh already compensates. |d̂ᵢ| is clamped to a bound per joint
//! (the joint's torque limit), so a wrong sensor cannot command more than the joint can give.
//! A period whose measured state (q, q̇) is bit-identical to the previous one carries no balance
//! (the measurement did not advance: no plant connected, or a master repeating its values; a
//! real or simulated arm's state always moves by a few ulp): the estimate is then held.

use nalgebra::DVector;

/// The observer of one arm with its preallocated workspace (n joints).
#[derive(Clone, Debug, PartialEq)]
pub struct DisturbanceObserver {
    /// bandwidth K_O, rad/s (0 = off: d̂ stays 0)
    pub bandwidth: f64,
    /// d̂, the estimated model-missing joint torque, N.m (n)
    pub estimate: DVector<f64>,
    /// q at the previous period, rad (n)
    pub position_prev: DVector<f64>,
    /// q̇ at the previous period, rad/s (n)
    pub velocity_prev: DVector<f64>,
    /// τ − n − Jᵀh at the previous period, N.m (n)
    pub balance_prev: DVector<f64>,
    /// the previous period was recorded (else the next update only restarts the balance)
    pub primed: bool,
    /// (q̇ₖ − q̇ₖ₋₁)/T, scratch (n)
    change: DVector<f64>,
    /// Mₖ (q̇ₖ − q̇ₖ₋₁)/T, scratch (n)
    product: DVector<f64>,
}

impl DisturbanceObserver {
    pub fn new(n: usize, bandwidth: f64) -> Self {
        Self {
            bandwidth,
            estimate: DVector::zeros(n),
            position_prev: DVector::zeros(n),
            velocity_prev: DVector::zeros(n),
            balance_prev: DVector::zeros(n),
            primed: false,
            change: DVector::zeros(n),
            product: DVector::zeros(n),
        }
    }

    /// The observer is on (K_O > 0).
    pub fn enabled(&self) -> bool {
        self.bandwidth > 0.0
    }

    /// Forgets the estimate and the previous period (reset, or a new bandwidth of 0).
    pub fn reset(&mut self) {
        self.estimate.fill(0.0);
        self.primed = false;
    }

    /// The next update starts a new balance: the previous period was not recorded (a fault
    /// phase, an unusable state). The estimate is kept.
    pub fn interrupt(&mut self) {
        self.primed = false;
    }

    /// d̂ₖ from qₖ, q̇ₖ and the previous period's balance (module docs); `mass_times(x, y)` writes
    /// y = Mₖ x. Non-finite results and an unchanged state keep d̂ₖ₋₁. `bound[i]` ≥ 0 clamps |d̂ᵢ|.
    pub fn update(
        &mut self,
        period: f64,
        q: &[f64],
        dq: &[f64],
        bound: &[f64],
        mass_times: impl FnOnce(&[f64], &mut [f64]),
    ) {
        if !self.enabled() || !self.primed || self.unchanged(q, dq) {
            return;
        }
        let n = dq.len();
        let a = -(-self.bandwidth * period).exp_m1();
        let inv_t = 1.0 / period;
        for i in 0..n {
            self.change[i] = (dq[i] - self.velocity_prev[i]) * inv_t;
        }
        mass_times(self.change.as_slice(), self.product.as_mut_slice());
        let y = self.product.as_slice();
        if y.iter().any(|v| !v.is_finite()) {
            return;
        }
        for i in 0..n {
            let sample = self.balance_prev[i] - y[i];
            let next = self.estimate[i] + a * (sample - self.estimate[i]);
            if next.is_finite() {
                self.estimate[i] = next.clamp(-bound[i], bound[i]);
            }
        }
    }

    /// (q, q̇) is bit-identical to the recorded previous state.
    fn unchanged(&self, q: &[f64], dq: &[f64]) -> bool {
        let same = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        same(q, self.position_prev.as_slice()) && same(dq, self.velocity_prev.as_slice())
    }

    /// Records period k's balance τₖ − nₖ − Jᵀhₖ (`balance`), qₖ and q̇ₖ for the next update.
    pub fn record(&mut self, q: &[f64], dq: &[f64], balance: &[f64]) {
        if !self.enabled() {
            return;
        }
        if q.iter().chain(dq).chain(balance).all(|v| v.is_finite()) {
            self.position_prev.as_mut_slice().copy_from_slice(q);
            self.velocity_prev.as_mut_slice().copy_from_slice(dq);
            self.balance_prev.as_mut_slice().copy_from_slice(balance);
            self.primed = true;
        } else {
            self.primed = false;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // a 1-DOF joint of inertia m under a constant unmodelled torque, integrated exactly over each
    // period: the estimate converges to that torque with the filter's time constant
    #[test]
    fn converges_to_a_constant_disturbance_at_its_bandwidth() {
        let (m, t, k_o, d) = (2.0, 1e-3, 50.0, 0.7);
        let mut obs = DisturbanceObserver::new(1, k_o);
        let (mut p, mut v) = (0.0, 0.0);
        let tau = 0.3;
        let mut estimates = vec![];
        for _ in 0..200 {
            obs.update(t, &[p], &[v], &[10.0], |x, y| y[0] = m * x[0]);
            estimates.push(obs.estimate[0]);
            obs.record(&[p], &[v], &[tau]);
            // plant: m v̇ = τ − d (n = 0, h = 0)
            v += (tau - d) / m * t;
            p += v * t;
        }
        // first update only primes
        assert_eq!(estimates[0], 0.0);
        // after one time constant (20 periods) 1 − 1/e of d, within the discretisation
        let at_tau = estimates[20];
        assert!(
            (at_tau / d - (1.0 - (-1.0f64).exp())).abs() < 0.02,
            "{at_tau}"
        );
        assert!((estimates[199] - d).abs() < 1e-4 * d, "{}", estimates[199]);
    }

    #[test]
    fn clamps_and_ignores_non_finite_samples() {
        let mut obs = DisturbanceObserver::new(2, 1000.0);
        let q = [0.1, 0.2];
        obs.record(&q, &[0.0, 0.0], &[100.0, 1.0]);
        obs.update(1e-3, &[0.1, 0.2001], &[0.0, 0.0], &[5.0, 5.0], |x, y| {
            y.copy_from_slice(x)
        });
        assert_eq!(obs.estimate[0], 5.0);
        assert!(obs.estimate[1] > 0.5 && obs.estimate[1] < 1.0);
        let before = obs.estimate.clone();
        obs.record(&q, &[0.0, 0.0], &[1.0, 1.0]);
        obs.update(1e-3, &q, &[f64::NAN, 0.0], &[5.0, 5.0], |x, y| {
            y.copy_from_slice(x)
        });
        assert_eq!(obs.estimate, before);
        // a non-finite balance is not recorded: the next update only restarts
        obs.record(&q, &[0.0, f64::INFINITY], &[1.0, 1.0]);
        assert!(!obs.primed);
    }

    // a master that repeats the measured state (nothing connected) gives no balance: the
    // estimate holds however far the torque is from the model's
    #[test]
    fn holds_while_the_measured_state_does_not_advance() {
        let mut obs = DisturbanceObserver::new(1, 200.0);
        for _ in 0..1000 {
            obs.update(1e-3, &[0.3], &[0.0], &[50.0], |x, y| y.copy_from_slice(x));
            obs.record(&[0.3], &[0.0], &[7.0]);
        }
        assert_eq!(obs.estimate[0], 0.0);
        // one ulp of motion is a new measurement
        obs.update(1e-3, &[0.3f64.next_up()], &[0.0], &[50.0], |x, y| {
            y.copy_from_slice(x)
        });
        assert!(obs.estimate[0] > 1.0);
    }

    #[test]
    fn off_means_zero() {
        let mut obs = DisturbanceObserver::new(1, 0.0);
        obs.record(&[0.0], &[0.0], &[3.0]);
        obs.update(1e-3, &[0.5], &[1.0], &[10.0], |x, y| y.copy_from_slice(x));
        assert_eq!(obs.estimate[0], 0.0);
    }
}
