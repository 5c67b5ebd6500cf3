//! `Fmi2Probe`: a small model that exercises every feature of the layer (all four types,
//! vectors, tunable and fixed parameters, a calculated parameter, a calculated output, a sample
//! clock, internal state, and each step outcome on demand). The layer's tests drive it through
//! the C ABI; it is registered like any model but not packaged by `--all`.
//!
//! Per control tick t_k: acc ← acc + Ts·(gain·Σu + r_k), r_k from a 64-bit LCG (so a restored
//! state must restore the generator too); after the ticks y = gain·(u + offset) + acc.

use serde::Deserialize;

use super::clock::SampledClock;
use super::logger::Logger;
use super::model::{BuildContext, DefaultExperiment, Experiment, Model, ModelInfo, StepOutcome};
use super::snapshot::{StateReader, StateWriter};
use super::variables::{Changes, Initial, Values, Var, VarVec, VariableBuilder};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ProbeConfig {
    /// length of the vectors u, offset, y
    n: usize,
    /// optional resource file whose text becomes the start of `note`
    note_file: Option<String>,
}

/// What `mode` asks the next step to do.
pub const MODE_OK: i32 = 0;
pub const MODE_WARNING: i32 = 1;
pub const MODE_DISCARD: i32 = 2;
pub const MODE_ERROR: i32 = 3;
pub const MODE_NAN_OUTPUT: i32 = 4;
pub const MODE_PANIC: i32 = 5;

/// The probe model.
pub struct Probe {
    u: VarVec<f64>,
    mode: Var<i32>,
    flag: Var<bool>,
    gain: Var<f64>,
    offset: VarVec<f64>,
    label: Var<String>,
    ts: Var<f64>,
    gain2: Var<f64>,
    y: VarVec<f64>,
    y0: Var<f64>,
    acc_out: Var<f64>,
    ticks_out: Var<i32>,
    flag_out: Var<bool>,
    echo: Var<String>,
    /// sample clock of the ticks
    clock: SampledClock,
    /// accumulated sum, (1)
    acc: f64,
    /// ticks run so far
    ticks: i32,
    /// LCG state
    rng: u64,
}

fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
}

impl Probe {
    fn check_gain(&self, values: &Values) -> Result<(), String> {
        let g = values.get(self.gain);
        if g == 0.0 {
            return Err("parameter 'gain' = 0 must be nonzero".into());
        }
        Ok(())
    }
}

impl Model for Probe {
    fn build(ctx: &BuildContext<'_>, vars: &mut VariableBuilder) -> Result<Self, String> {
        let cfg: ProbeConfig = ctx.config()?;
        if cfg.n == 0 || cfg.n > 1000 {
            return Err(format!("config 'n' = {} must be in [1, 1000]", cfg.n));
        }
        let note = match &cfg.note_file {
            Some(f) => ctx.read_text(f)?.trim().to_string(),
            None => String::new(),
        };
        let n = cfg.n;
        let u = vars
            .real_vec("u", n)
            .input()
            .start(0.0)
            .unit("m")
            .description("input signal")
            .add()?;
        let mode = vars
            .integer("mode")
            .input()
            .start(0)
            .description("what the next step does: 0 ok, 1 warning, 2 discard, 3 error, 4 NaN output, 5 panic")
            .add()?;
        let flag = vars
            .boolean("flag")
            .input()
            .start(false)
            .description("a Boolean input echoed to flag_out")
            .add()?;
        let gain = vars
            .real("gain")
            .parameter()
            .tunable()
            .start(1.0)
            .min(-10.0)
            .max(10.0)
            .unit("1")
            .description("gain (nonzero)")
            .add()?;
        let offset = vars
            .real_vec("offset", n)
            .parameter()
            .starts(&(0..n).map(|i| 0.1 * i as f64).collect::<Vec<_>>())
            // deliberately the whole double range: the layer's guard against non-finite outputs
            // must be reachable (gain·offset overflows)
            .min(-f64::MAX)
            .max(f64::MAX)
            .unit("m")
            .description("offset")
            .add()?;
        let label = vars
            .string("label")
            .parameter()
            .tunable()
            .start("probe".to_string())
            .description("a string parameter echoed to 'echo'")
            .add()?;
        let _note = vars
            .string("note")
            .parameter()
            .start(note)
            .description("text of the configured note file")
            .add()?;
        let ts = vars
            .real("Ts")
            .parameter()
            .start(1e-3)
            .min(1e-9)
            .unit("s")
            .description("control period")
            .add()?;
        let gain2 = vars
            .real("gain2")
            .calculated_parameter()
            .tunable()
            .unit("1")
            .initial_depends_on(vec![gain.vr()])
            .description("2·gain")
            .add()?;
        let y = vars
            .real_vec("y", n)
            .output()
            .discrete()
            .initial(Initial::Exact)
            .start(0.0)
            .unit("m")
            .description("gain·(u + offset) + acc")
            .add()?;
        let y0 = vars
            .real("y0")
            .output()
            .initial_depends_on(vec![gain.vr(), offset.vr(0)])
            .unit("m")
            .description("gain·offset[1], calculated in initialization mode, then after each step")
            .add()?;
        let acc_out = vars
            .real("acc")
            .output()
            .discrete()
            .initial(Initial::Exact)
            .start(0.0)
            .unit("m")
            .description("accumulated sum")
            .add()?;
        let ticks_out = vars
            .integer("ticks")
            .output()
            .initial(Initial::Exact)
            .start(0)
            .description("ticks run")
            .add()?;
        let flag_out = vars
            .boolean("flag_out")
            .output()
            .initial(Initial::Exact)
            .start(false)
            .description("flag at the last step")
            .add()?;
        let echo = vars
            .string("echo")
            .output()
            .initial(Initial::Exact)
            .start(String::new())
            .description("label at the last step")
            .add()?;
        Ok(Probe {
            u,
            mode,
            flag,
            gain,
            offset,
            label,
            ts,
            gain2,
            y,
            y0,
            acc_out,
            ticks_out,
            flag_out,
            echo,
            clock: SampledClock::new(0.0, 1e-3)?,
            acc: 0.0,
            ticks: 0,
            rng: 12345,
        })
    }

    fn info(&self) -> ModelInfo {
        ModelInfo {
            description: "Test model of the FMI layer".into(),
            equations: "acc += Ts·(gain·Σu + r_k) per tick; y = gain·(u + offset) + acc".into(),
            default_experiment: DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(1.0),
                step_size: Some(1e-3),
                tolerance: None,
            },
            can_handle_variable_step: true,
        }
    }

    fn calculate_initial_values(&mut self, values: &mut Values) -> Result<(), String> {
        let g = values.get(self.gain);
        values.set(self.gain2, 2.0 * g);
        let y0 = g * values.slice(self.offset)[0];
        values.set(self.y0, y0);
        Ok(())
    }

    fn exit_initialization(
        &mut self,
        values: &mut Values,
        experiment: &Experiment,
        log: &Logger,
    ) -> Result<(), String> {
        self.check_gain(values)?;
        self.clock = SampledClock::new(experiment.start_time, values.get(self.ts))
            .map_err(|e| format!("parameter 'Ts': {e}"))?;
        self.acc = 0.0;
        self.ticks = 0;
        self.rng = 12345;
        log.event(format_args!(
            "probe initialized, gain = {}",
            values.get(self.gain)
        ));
        Ok(())
    }

    fn tunables_changed(&mut self, values: &mut Values, changed: &Changes) -> Result<(), String> {
        if self.gain.changed_in(changed) {
            self.check_gain(values)?;
            let g = values.get(self.gain);
            values.set(self.gain2, 2.0 * g);
        }
        Ok(())
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64, _log: &Logger) -> StepOutcome {
        let mode = values.get(self.mode);
        if mode == MODE_PANIC {
            panic!("probe asked to panic (100% on purpose)");
        }
        let gain = values.get(self.gain);
        let ts = self.clock.period();
        let sum: f64 = values.slice(self.u).iter().sum();
        let ticks = match self.clock.due(t, h) {
            Ok(ticks) => ticks,
            Err(m) => return StepOutcome::Error(m),
        };
        for _ in ticks {
            self.acc += ts * (gain * sum + lcg(&mut self.rng));
            self.ticks += 1;
        }
        for i in 0..self.y.len() {
            let yi = gain * (values.slice(self.u)[i] + values.slice(self.offset)[i]) + self.acc;
            values.slice_mut(self.y)[i] = yi;
        }
        let y0 = gain * values.slice(self.offset)[0];
        values.set(self.y0, y0);
        values.set(self.acc_out, self.acc);
        values.set(self.ticks_out, self.ticks);
        let flag = values.get(self.flag);
        values.set(self.flag_out, flag);
        if values.get_ref(self.echo) != values.get_ref(self.label) {
            let label = values.get_ref(self.label).clone();
            values.set(self.echo, label);
        }
        match mode {
            MODE_WARNING => StepOutcome::Warning("probe warning with 100% literal %s %d %n".into()),
            MODE_DISCARD => StepOutcome::Discard("probe discards this step".into()),
            MODE_ERROR => StepOutcome::Error("probe error".into()),
            MODE_NAN_OUTPUT => {
                values.slice_mut(self.y)[0] = f64::NAN;
                StepOutcome::Ok
            }
            _ => StepOutcome::Ok,
        }
    }

    fn save_state(&self, out: &mut StateWriter) {
        self.clock.save(out);
        out.f64(self.acc);
        out.i32(self.ticks);
        out.u64(self.rng);
    }

    fn load_state(&mut self, _values: &Values, input: &mut StateReader<'_>) -> Result<(), String> {
        self.clock.load(input)?;
        self.acc = input.f64()?;
        self.ticks = input.i32()?;
        self.rng = input.u64()?;
        Ok(())
    }
}
