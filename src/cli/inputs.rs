//! `--input KIND` (repeatable: the inputs are summed) and its magnitude and time options, with the
//! thesis' defaults (DOF2Control.m and DOF2Param.m: 1°, t0 0, tr 0.2 s, td 1.0 s, period 1 s, 10 000 N,
//! 1° slope).

use std::sync::Arc;

use anyhow::{Context, bail};
use clap::{Args, ValueEnum};
use yawlab::sim::{InputComponent, InputSpec, SteerHistory, SteerProfile, SteerShape};

/// The kinds of input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum InputKind {
    /// Step steer of --steer-deg at --t0.
    Step,
    /// Steer ramped over --ramp-s, then held.
    RampStep,
    /// Steer ramped up over --ramp-s, held --dwell-s, ramped back down.
    RampSquare,
    /// Sine steer of --period-s.
    Sine,
    /// Sine steer at f = V / (2 · --cone-spacing-m), through cones at that spacing.
    Slalom,
    /// Step aerodynamic side force of --aero-n at --t0.
    AeroStep,
    /// Step road side slope of --slope-deg at --t0.
    SlopeStep,
    /// Steer history from --steer-csv (time, steer), linearly interpolated.
    Csv,
    /// No input.
    None,
}

/// Input options shared by `simulate` and `sweep`.
#[derive(Debug, Clone, Args)]
pub struct InputArgs {
    /// Input kind; repeat to sum inputs (e.g. --input ramp-square --input aero-step).
    #[arg(long = "input", value_enum, required = true, value_name = "KIND")]
    pub inputs: Vec<InputKind>,
    /// Steer magnitude δ0, degrees (positive turns right).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub steer_deg: f64,
    /// Start time t0 of the input, s.
    #[arg(long = "t0", allow_negative_numbers = true, default_value_t = 0.0)]
    pub t0_s: f64,
    /// Ramp time tr, s.
    #[arg(long = "ramp-s", allow_negative_numbers = true, default_value_t = 0.2)]
    pub ramp_s: f64,
    /// Dwell time td of the ramp square, s.
    #[arg(long = "dwell-s", allow_negative_numbers = true, default_value_t = 1.0)]
    pub dwell_s: f64,
    /// Period of the sine steer, s.
    #[arg(long = "period-s", allow_negative_numbers = true, default_value_t = 1.0)]
    pub period_s: f64,
    /// Cone spacing of the slalom, m.
    #[arg(long = "cone-spacing-m", allow_negative_numbers = true, default_value_t = 18.0)]
    pub cone_spacing_m: f64,
    /// Aerodynamic side force of the aero step, N (positive pushes right).
    #[arg(long = "aero-n", default_value_t = 10_000.0, allow_negative_numbers = true)]
    pub aero_n: f64,
    /// Road side slope of the slope step, degrees (positive falls away to the right).
    #[arg(long = "slope-deg", default_value_t = 1.0, allow_negative_numbers = true)]
    pub slope_deg: f64,
    /// CSV of a measured steer history: header `t_s,steer_deg` (or `steer_rad`), then rows.
    #[arg(long = "steer-csv", value_name = "FILE")]
    pub steer_csv: Option<String>,
}

/// `--NAME = VALUE is outside the allowed range ALLOWED` unless `value` is finite and `ok`.
pub(super) fn check(name: &str, value: f64, ok: bool, allowed: &str) -> anyhow::Result<()> {
    if !value.is_finite() || !ok {
        bail!("--{name} = {} is outside the allowed range {allowed}", super::output::number(value));
    }
    Ok(())
}

impl InputArgs {
    /// Builds the summed input for a car at `speed_mps` (the slalom's frequency depends on it).
    pub fn build(&self, speed_mps: f64) -> anyhow::Result<InputSpec> {
        self.build_with(speed_mps, self.load_history()?.as_ref())
    }

    /// Reads the steer history of `--input csv`, if asked for (once, however many runs use it).
    pub fn load_history(&self) -> anyhow::Result<Option<Arc<SteerHistory>>> {
        if !self.inputs.contains(&InputKind::Csv) {
            return Ok(None);
        }
        let Some(path) = &self.steer_csv else {
            bail!("--input csv needs --steer-csv FILE");
        };
        let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {path}"))?;
        Ok(Some(Arc::new(SteerHistory::from_csv_str(&text, path)?)))
    }

    /// [`Self::build`] with the steer history already read by [`Self::load_history`].
    pub fn build_with(&self, speed_mps: f64, history: Option<&Arc<SteerHistory>>) -> anyhow::Result<InputSpec> {
        check("steer-deg", self.steer_deg, self.steer_deg.abs() <= 90.0, "[-90, 90] degrees")?;
        check("t0", self.t0_s, self.t0_s >= 0.0, ">= 0 s")?;
        check("ramp-s", self.ramp_s, self.ramp_s > 0.0, "> 0 s")?;
        check("dwell-s", self.dwell_s, self.dwell_s >= 0.0, ">= 0 s")?;
        check("period-s", self.period_s, self.period_s > 0.0, "> 0 s")?;
        check("cone-spacing-m", self.cone_spacing_m, self.cone_spacing_m > 0.0, "> 0 m")?;
        check("aero-n", self.aero_n, true, "finite")?;
        check("slope-deg", self.slope_deg, self.slope_deg.abs() < 90.0, "(-90, 90) degrees")?;
        let steer = |shape: SteerShape| {
            InputComponent::Steer(SteerProfile {
                shape,
                magnitude_rad: self.steer_deg.to_radians(),
                start_s: self.t0_s,
                ramp_s: self.ramp_s,
                dwell_s: self.dwell_s,
                period_s: self.period_s,
            })
        };
        let mut spec = InputSpec::none();
        for kind in &self.inputs {
            let component = match kind {
                InputKind::Step => steer(SteerShape::Step),
                InputKind::RampStep => steer(SteerShape::RampStep),
                InputKind::RampSquare => steer(SteerShape::RampSquare),
                InputKind::Sine => steer(SteerShape::Sine),
                InputKind::Slalom => InputComponent::Steer(yawlab::sim::slalom_steer(
                    self.steer_deg.to_radians(),
                    self.cone_spacing_m,
                    speed_mps,
                    self.t0_s,
                )),
                InputKind::AeroStep => InputComponent::AeroStep { force_n: self.aero_n, start_s: self.t0_s },
                InputKind::SlopeStep => {
                    InputComponent::SlopeStep { slope_rad: self.slope_deg.to_radians(), start_s: self.t0_s }
                }
                InputKind::Csv => {
                    let Some(history) = history else {
                        bail!("--input csv needs --steer-csv FILE");
                    };
                    InputComponent::SteerHistory(Arc::clone(history))
                }
                InputKind::None => continue,
            };
            spec = spec.with(component);
        }
        Ok(spec)
    }
}
