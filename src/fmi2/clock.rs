//! The sample clock of a discrete-time controller inside a co-simulation step.
//!
//! The controller runs at ticks t_k = t0 + k·Ts (k = 0, 1, ...), independent of the importer's
//! communication steps. A step [t, t+h) runs every tick with t − ε ≤ t_k < t + h − ε, where
//! ε = 1e-6·Ts absorbs rounding of the importer's time. Inputs are held (zero-order hold) from
//! the communication point at which they were set, so the tick at time t uses the inputs set at
//! t: the loop "set inputs at t, DoStep(t, h), read outputs, apply them over [t, t+h)" has no
//! extra delay. The tick counter is an integer, so there is no drift, and a tick is never run
//! twice or skipped whatever the step sizes are (steps that are not multiples of Ts included).

use super::snapshot::{StateReader, StateWriter};

/// Relative tolerance ε/Ts of the tick test.
pub const TICK_EPSILON: f64 = 1e-6;

/// Integer-counted sample clock (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampledClock {
    /// time of tick 0, s
    t0: f64,
    /// sample period Ts, s
    period: f64,
    /// index of the next tick to run
    next: u64,
}

impl SampledClock {
    /// A clock whose first tick is at `t0`; `period` must be positive and finite.
    pub fn new(t0: f64, period: f64) -> Result<SampledClock, String> {
        if !(period.is_finite() && period > 0.0) {
            return Err(format!("control period {period} s must be positive and finite"));
        }
        if !t0.is_finite() {
            return Err(format!("start time {t0} s is not finite"));
        }
        Ok(SampledClock { t0, period, next: 0 })
    }

    pub fn period(&self) -> f64 {
        self.period
    }

    /// t_k = t0 + k·Ts.
    #[inline]
    pub fn tick_time(&self, k: u64) -> f64 {
        self.t0 + k as f64 * self.period
    }

    /// Index of the next tick to run.
    pub fn next_tick(&self) -> u64 {
        self.next
    }

    /// The ticks due in the step [t, t+h): returns their index range and marks them as run.
    /// Ticks before t − ε that were never run (a jump forward) are skipped, not run late.
    pub fn due(&mut self, t: f64, h: f64) -> std::ops::Range<u64> {
        let eps = TICK_EPSILON * self.period;
        let begin = t - eps;
        let end = t + h - eps;
        if self.tick_time(self.next) < begin {
            let mut k = ((begin - self.t0) / self.period).ceil().max(0.0) as u64;
            while k > 0 && self.tick_time(k - 1) >= begin {
                k -= 1;
            }
            while self.tick_time(k) < begin {
                k += 1;
            }
            self.next = k.max(self.next);
        }
        let first = self.next;
        let mut last = first;
        if self.tick_time(first) < end {
            last = (((end - self.t0) / self.period).ceil().max(0.0) as u64).max(first + 1);
            while last > first + 1 && self.tick_time(last - 1) >= end {
                last -= 1;
            }
            while self.tick_time(last) < end {
                last += 1;
            }
        }
        self.next = last;
        first..last
    }

    /// Appends the clock to a saved state.
    pub fn save(&self, w: &mut StateWriter) {
        w.f64(self.t0);
        w.f64(self.period);
        w.u64(self.next);
    }

    /// Restores the clock from a saved state.
    pub fn load(&mut self, r: &mut StateReader) -> Result<(), String> {
        let t0 = r.f64()?;
        let period = r.f64()?;
        let next = r.u64()?;
        *self = SampledClock::new(t0, period)?;
        self.next = next;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(clock: &mut SampledClock, steps: &[f64]) -> Vec<u64> {
        let mut t = 0.0;
        let mut ticks = Vec::new();
        for &h in steps {
            ticks.extend(clock.due(t, h));
            t += h;
        }
        ticks
    }

    #[test]
    fn every_tick_runs_once_for_any_partition() {
        let ts = 1e-3;
        let mut fixed = SampledClock::new(0.0, ts).unwrap();
        let a = run(&mut fixed, &vec![1e-3; 1000]);
        assert_eq!(a, (0..1000).collect::<Vec<_>>());
        let mut odd = SampledClock::new(0.0, ts).unwrap();
        let steps: Vec<f64> = (0..3000).map(|i| [0.3e-3, 0.25e-3, 0.45e-3, 2.7e-3][i % 4]).collect();
        let total: f64 = steps.iter().sum();
        let b = run(&mut odd, &steps);
        let expected = (total / ts - TICK_EPSILON).ceil() as u64;
        assert_eq!(b, (0..expected).collect::<Vec<_>>());
    }

    #[test]
    fn tick_at_step_start_belongs_to_that_step() {
        let mut c = SampledClock::new(0.0, 1e-3).unwrap();
        assert_eq!(c.due(0.0, 0.5e-3), 0..1);
        assert_eq!(c.due(0.5e-3, 0.5e-3), 1..1);
        assert_eq!(c.due(1e-3, 1e-3), 1..2);
        assert_eq!(c.due(2e-3, 10e-3), 2..12);
        // a jump forward skips the missed ticks
        assert_eq!(c.due(20e-3, 1e-3), 20..21);
    }

    #[test]
    fn rejects_bad_period() {
        assert!(SampledClock::new(0.0, 0.0).is_err());
        assert!(SampledClock::new(0.0, f64::NAN).is_err());
        assert!(SampledClock::new(0.0, -1.0).is_err());
    }
}
