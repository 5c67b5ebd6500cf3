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

/// Most ticks one communication step may run. A longer step is refused with an error instead of
/// computing for minutes: 10^6 ticks are 1000 s of a 1 kHz controller in one DoStep.
pub const MAX_TICKS_PER_STEP: u64 = 1_000_000;

/// Largest tick index, 2^52: up to it k is exact as a float, so t_k = t0 + k·Ts is well defined.
const MAX_TICK_INDEX: u64 = 1 << 52;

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
            return Err(format!(
                "control period {period} s must be positive and finite"
            ));
        }
        if !t0.is_finite() {
            return Err(format!("start time {t0} s is not finite"));
        }
        Ok(SampledClock {
            t0,
            period,
            next: 0,
        })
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
    /// A step whose ticks lie beyond index 2^52 (where k·Ts stops being exact) or that would run
    /// more than [`MAX_TICKS_PER_STEP`] ticks is refused and leaves the clock unchanged.
    pub fn due(&mut self, t: f64, h: f64) -> Result<std::ops::Range<u64>, String> {
        let eps = TICK_EPSILON * self.period;
        let begin = t - eps;
        let end = t + h - eps;
        let reach = (end - self.t0) / self.period;
        if reach.is_nan() || reach >= MAX_TICK_INDEX as f64 || self.next > MAX_TICK_INDEX {
            return Err(format!(
                "the step to t = {} s is out of the control clock's range (tick index {reach:e} at period {} s from t0 = {} s; at most 2^52)",
                t + h,
                self.period,
                self.t0
            ));
        }
        // all indices below are < 2^52 + 2, so neither the float conversions nor `+ 1` overflow
        let mut first = self.next;
        if self.tick_time(first) < begin {
            let mut k = ((begin - self.t0) / self.period).ceil().max(0.0) as u64;
            while k > 0 && self.tick_time(k - 1) >= begin {
                k -= 1;
            }
            while self.tick_time(k) < begin {
                k += 1;
            }
            first = k.max(first);
        }
        let mut last = first;
        if self.tick_time(first) < end {
            last = ((reach.ceil().max(0.0)) as u64).max(first + 1);
            while last > first + 1 && self.tick_time(last - 1) >= end {
                last -= 1;
            }
            while self.tick_time(last) < end {
                last += 1;
            }
        }
        if last - first > MAX_TICKS_PER_STEP {
            return Err(format!(
                "communicationStepSize = {h} s spans {} control ticks of {} s; at most {MAX_TICKS_PER_STEP} are run in one step (use smaller communication steps)",
                last - first,
                self.period
            ));
        }
        self.next = last;
        Ok(first..last)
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
        if next > MAX_TICK_INDEX {
            return Err(format!(
                "next tick index {next} of the saved clock exceeds 2^52"
            ));
        }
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
            ticks.extend(clock.due(t, h).unwrap());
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
        let steps: Vec<f64> = (0..3000)
            .map(|i| [0.3e-3, 0.25e-3, 0.45e-3, 2.7e-3][i % 4])
            .collect();
        let total: f64 = steps.iter().sum();
        let b = run(&mut odd, &steps);
        let expected = (total / ts - TICK_EPSILON).ceil() as u64;
        assert_eq!(b, (0..expected).collect::<Vec<_>>());
    }

    #[test]
    fn tick_at_step_start_belongs_to_that_step() {
        let mut c = SampledClock::new(0.0, 1e-3).unwrap();
        assert_eq!(c.due(0.0, 0.5e-3), Ok(0..1));
        assert_eq!(c.due(0.5e-3, 0.5e-3), Ok(1..1));
        assert_eq!(c.due(1e-3, 1e-3), Ok(1..2));
        assert_eq!(c.due(2e-3, 10e-3), Ok(2..12));
        // a jump forward skips the missed ticks
        assert_eq!(c.due(20e-3, 1e-3), Ok(20..21));
    }

    #[test]
    fn too_long_steps_and_far_times_are_refused_and_change_nothing() {
        let mut c = SampledClock::new(0.0, 1e-3).unwrap();
        assert_eq!(c.due(0.0, 2e-3), Ok(0..2));
        // exactly the maximum is run, one more tick is refused
        let h_max = MAX_TICKS_PER_STEP as f64 * 1e-3;
        let mut at_max = c;
        assert_eq!(
            at_max.due(2e-3, h_max).map(|r| r.end - r.start),
            Ok(MAX_TICKS_PER_STEP)
        );
        let e = c.due(2e-3, h_max + 1e-3).unwrap_err();
        assert!(e.contains("at most 1000000"), "{e}");
        assert_eq!(c.next_tick(), 2);
        // times whose tick index does not fit (the fuzzer's overflow: t = 1e300) are refused
        for (t, h) in [
            (1e300, 1e-3),
            (2e-3, 1e300),
            (4.6e12, 1e-3),
            (f64::MAX, f64::MAX),
        ] {
            let e = c.due(t, h).unwrap_err();
            assert!(e.contains("out of the control clock's range"), "{e}");
            assert_eq!(c.next_tick(), 2);
        }
        // just below the limit a step still works
        let t = 1e9;
        let r = c.due(t, 1e-3).unwrap();
        assert_eq!(r.end - r.start, 1);
        assert!((c.tick_time(r.start) - t).abs() <= 1e-3);
    }

    #[test]
    fn a_saved_clock_with_an_impossible_tick_index_is_refused() {
        let mut w = StateWriter::new();
        w.f64(0.0);
        w.f64(1e-3);
        w.u64(u64::MAX);
        let bytes = w.into_bytes();
        let mut c = SampledClock::new(0.0, 1e-3).unwrap();
        assert!(c.load(&mut StateReader::new(&bytes)).is_err());
        assert_eq!(c.next_tick(), 0);
    }

    #[test]
    fn rejects_bad_period() {
        assert!(SampledClock::new(0.0, 0.0).is_err());
        assert!(SampledClock::new(0.0, f64::NAN).is_err());
        assert!(SampledClock::new(0.0, -1.0).is_err());
    }
}
