//! The live run: the visualiser's simulation, stepped in fixed 1 ms steps of simulated time, as many as
//! the elapsed wall time (times a time scale) calls for. It holds one [`Simulation`] per model shown (both
//! models run side by side on the same input), applies [`Command`]s between steps only, and hands out the
//! samples it produced as a [`Batch`].
//!
//! It reads no clock itself: the caller passes the elapsed wall time. The native app's `sim` thread
//! (`sim::thread`) wraps it with a clock and channels; the browser build calls it from the frame callback
//! with the page's elapsed time. Both therefore produce the same trace for the same inputs.

use super::{Divergence, InputSpec, Sample, Simulation};
use crate::model::{Model, ModelKind, ParamError, VehicleParams};

/// The live step, s: 1 ms.
pub const LIVE_DT_S: f64 = 1e-3;

/// Allowed time scales: 0.1× to 4× real time.
pub const TIME_SCALE_RANGE: (f64, f64) = (0.1, 4.0);

/// The most simulated time one `advance` may cover, s. A caller that stalls longer (a hidden window, a
/// debugger) makes the run skip ahead rather than try to catch up in one burst.
pub const MAX_CATCH_UP_S: f64 = 0.25;

/// Which model or models run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum ModelChoice {
    /// The linear model alone.
    #[default]
    Linear,
    /// The non-linear model alone.
    Nonlinear,
    /// Both, overlaid, on the same input.
    Both,
}

impl ModelChoice {
    /// The models this choice runs, in a fixed order (linear first).
    #[must_use]
    pub fn kinds(self) -> &'static [ModelKind] {
        match self {
            Self::Linear => &[ModelKind::Linear],
            Self::Nonlinear => &[ModelKind::Nonlinear],
            Self::Both => &[ModelKind::Linear, ModelKind::Nonlinear],
        }
    }

    /// A short lower-case name: `linear`, `nonlinear` or `both`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Both => "both",
            Self::Linear | Self::Nonlinear => self.kinds()[0].name(),
        }
    }
}

/// What the UI asks of the live run. Applied between steps, in the order sent.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// New vehicle parameters (speed included). The state carries on; the model is rebuilt.
    SetVehicle(Box<VehicleParams>),
    /// A new input. The state and time carry on (send [`Command::Reset`] too to start the manoeuvre over).
    SetInput(InputSpec),
    /// Which models run. Restarts from rest.
    SetModels(ModelChoice),
    /// Simulated seconds per wall second, clamped to [`TIME_SCALE_RANGE`].
    SetTimeScale(f64),
    /// Pause or run.
    SetPaused(bool),
    /// While paused: advance this many steps now.
    Step(u32),
    /// Back to rest at the origin, t = 0.
    Reset,
}

/// The state of the live run, as of the end of a batch.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LiveStatus {
    /// Simulated time of the run, s (it goes on when a car has diverged and stopped).
    pub t_s: f64,
    /// Steps since the last reset.
    pub steps: u64,
    /// Paused?
    pub paused: bool,
    /// Simulated seconds per wall second.
    pub time_scale: f64,
    /// Divergence of the linear car, if it runs and diverged.
    pub linear_divergence: Option<Divergence>,
    /// Divergence of the non-linear car, if it runs and diverged.
    pub nonlinear_divergence: Option<Divergence>,
    /// Simulated time skipped because the caller fell behind by more than [`MAX_CATCH_UP_S`], s.
    pub skipped_s: f64,
}

/// Samples produced since the last batch, per model, and the status after them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Batch {
    /// Increases on every restart (reset, model choice): samples of an older generation are stale.
    pub generation: u64,
    /// New samples of the linear car, in time order.
    pub linear: Vec<Sample>,
    /// New samples of the non-linear car, in time order.
    pub nonlinear: Vec<Sample>,
    /// The status after these samples.
    pub status: LiveStatus,
}

impl Batch {
    /// The samples of one model.
    #[must_use]
    pub fn samples(&self, kind: ModelKind) -> &[Sample] {
        match kind {
            ModelKind::Linear => &self.linear,
            ModelKind::Nonlinear => &self.nonlinear,
        }
    }

    /// Appends a later batch of the same generation (used when the receiver is slow); a newer generation
    /// replaces this one.
    pub fn merge(&mut self, later: Self) {
        if later.generation != self.generation {
            *self = later;
            return;
        }
        self.linear.extend(later.linear);
        self.nonlinear.extend(later.nonlinear);
        self.status = later.status;
    }

    /// Keeps at most `max` samples per model, dropping the oldest.
    pub fn truncate_front(&mut self, max: usize) {
        for v in [&mut self.linear, &mut self.nonlinear] {
            if v.len() > max {
                v.drain(..v.len() - max);
            }
        }
    }
}

/// The live simulation: the models, the input, pacing and the samples not yet handed out.
#[derive(Clone, Debug)]
pub struct LiveRun {
    params: VehicleParams,
    input: InputSpec,
    choice: ModelChoice,
    sims: Vec<(ModelKind, Simulation<Model>)>,
    time_scale: f64,
    paused: bool,
    /// Simulated time owed to the wall clock but not yet stepped, s.
    budget_s: f64,
    /// The run's own clock: every car steps together, but a diverged car stops, so no car's time is
    /// the run's.
    t_s: f64,
    steps: u64,
    generation: u64,
    skipped_s: f64,
    pending: Batch,
}

impl LiveRun {
    /// A run at rest, real time, not paused.
    pub fn new(params: VehicleParams, input: InputSpec, choice: ModelChoice) -> Result<Self, ParamError> {
        let sims = Self::build(&params, &input, choice)?;
        let mut run = Self {
            params,
            input,
            choice,
            sims,
            time_scale: 1.0,
            paused: false,
            budget_s: 0.0,
            t_s: 0.0,
            steps: 0,
            generation: 0,
            skipped_s: 0.0,
            pending: Batch::default(),
        };
        run.record();
        Ok(run)
    }

    fn build(
        params: &VehicleParams,
        input: &InputSpec,
        choice: ModelChoice,
    ) -> Result<Vec<(ModelKind, Simulation<Model>)>, ParamError> {
        choice.kinds().iter().map(|&k| Ok((k, Simulation::new(Model::new(k, params)?, input.clone())))).collect()
    }

    /// Applies one command. A vehicle that does not validate is refused and the run carries on unchanged.
    pub fn apply(&mut self, command: Command) -> Result<(), ParamError> {
        match command {
            Command::SetVehicle(params) => {
                let models: Vec<Model> =
                    self.sims.iter().map(|(k, _)| Model::new(*k, &params)).collect::<Result<_, _>>()?;
                for ((_, sim), model) in self.sims.iter_mut().zip(models) {
                    sim.set_model(model);
                }
                self.params = *params;
            }
            Command::SetInput(input) => {
                for (_, sim) in &mut self.sims {
                    sim.set_input(input.clone());
                }
                self.input = input;
            }
            Command::SetModels(choice) => {
                self.sims = Self::build(&self.params, &self.input, choice)?;
                self.choice = choice;
                self.restart();
            }
            Command::SetTimeScale(scale) => {
                let (lo, hi) = TIME_SCALE_RANGE;
                self.time_scale = if scale.is_finite() { scale.clamp(lo, hi) } else { 1.0 };
            }
            Command::SetPaused(paused) => {
                self.paused = paused;
                self.budget_s = 0.0;
            }
            Command::Step(n) => {
                if self.paused {
                    for _ in 0..n {
                        self.step_once();
                    }
                }
            }
            Command::Reset => {
                for (_, sim) in &mut self.sims {
                    sim.reset();
                }
                self.restart();
            }
        }
        Ok(())
    }

    fn restart(&mut self) {
        self.generation += 1;
        self.t_s = 0.0;
        self.steps = 0;
        self.budget_s = 0.0;
        self.skipped_s = 0.0;
        self.pending = Batch { generation: self.generation, ..Batch::default() };
        // The first sample of a run is the state at rest, so plots start at t = 0.
        self.record();
    }

    fn record(&mut self) {
        for (kind, sim) in &self.sims {
            if sim.divergence().is_none() {
                let s = sim.sample();
                match kind {
                    ModelKind::Linear => self.pending.linear.push(s),
                    ModelKind::Nonlinear => self.pending.nonlinear.push(s),
                }
            }
        }
    }

    fn step_once(&mut self) {
        for (_, sim) in &mut self.sims {
            sim.step(LIVE_DT_S);
        }
        // The same sum as each Simulation's, so the run's time equals its cars' while they run.
        self.t_s += LIVE_DT_S;
        self.steps += 1;
        self.record();
    }

    /// Steps as many fixed steps as `wall_elapsed_s` of wall time (times the time scale) calls for.
    /// Returns the number of steps taken.
    pub fn advance(&mut self, wall_elapsed_s: f64) -> u64 {
        if self.paused || !(wall_elapsed_s.is_finite() && wall_elapsed_s > 0.0) {
            return 0;
        }
        // Every car has diverged and stopped: the run is over until a reset, its clock stops too.
        if self.sims.iter().all(|(_, sim)| sim.divergence().is_some()) {
            self.budget_s = 0.0;
            return 0;
        }
        self.budget_s += wall_elapsed_s * self.time_scale;
        if self.budget_s > MAX_CATCH_UP_S {
            self.skipped_s += self.budget_s - MAX_CATCH_UP_S;
            self.budget_s = MAX_CATCH_UP_S;
        }
        let mut steps = 0;
        // Half a step of tolerance keeps rounding from dropping a step the clock owes.
        while self.budget_s >= LIVE_DT_S * (1.0 - 1e-9) {
            self.step_once();
            self.budget_s -= LIVE_DT_S;
            steps += 1;
        }
        steps
    }

    /// Takes the samples produced since the last call, with the current status.
    pub fn take_batch(&mut self) -> Batch {
        let status = self.status();
        let mut batch = std::mem::replace(&mut self.pending, Batch { generation: self.generation, ..Batch::default() });
        batch.status = status;
        batch
    }

    /// The current status.
    #[must_use]
    pub fn status(&self) -> LiveStatus {
        let divergence = |kind| self.sims.iter().find(|(k, _)| *k == kind).and_then(|(_, s)| s.divergence());
        LiveStatus {
            t_s: self.t_s,
            steps: self.steps,
            paused: self.paused,
            time_scale: self.time_scale,
            linear_divergence: divergence(ModelKind::Linear),
            nonlinear_divergence: divergence(ModelKind::Nonlinear),
            skipped_s: self.skipped_s,
        }
    }

    /// The vehicle now.
    #[must_use]
    pub fn params(&self) -> &VehicleParams {
        &self.params
    }

    /// The input now.
    #[must_use]
    pub fn input(&self) -> &InputSpec {
        &self.input
    }

    /// Which models run.
    #[must_use]
    pub fn choice(&self) -> ModelChoice {
        self.choice
    }

    /// The generation (increases on every restart).
    #[must_use]
    pub fn generation(&self) -> u64 {
        self.generation
    }
}
