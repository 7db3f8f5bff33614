//! `--vehicle FILE | --preset NAME [--speed KMH]`: which car, read from a file or a shipped preset.

use anyhow::{Context, bail};
use clap::Args;
use yawlab::model::{MAX_SPEED_MPS, MIN_SPEED_MPS, VehicleParams, mps_to_kmh, preset};

/// Which vehicle to use.
#[derive(Debug, Default, Clone, Args)]
pub struct VehicleArgs {
    /// A vehicle TOML file (see assets/vehicles/).
    #[arg(long, value_name = "FILE", conflicts_with = "preset")]
    pub vehicle: Option<String>,
    /// A shipped preset: thesis-sedan (default) or oversteer-sedan.
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
}

impl VehicleArgs {
    /// Loads and validates the vehicle.
    pub fn load(&self) -> anyhow::Result<VehicleParams> {
        match (&self.vehicle, &self.preset) {
            (Some(path), None) => {
                let text = std::fs::read_to_string(path).with_context(|| format!("cannot read vehicle file {path}"))?;
                Ok(VehicleParams::from_toml_str(&text, path)?)
            }
            (None, Some(name)) => Ok(preset(name)?),
            (None, None) => Ok(VehicleParams::thesis_sedan()),
            (Some(_), Some(_)) => bail!("give --vehicle or --preset, not both"),
        }
    }
}

/// A validated vehicle at `kmh` km/h; `option` names where the speed came from in an error (`--speed`).
pub fn at_speed_kmh(params: &VehicleParams, kmh: f64, option: &str) -> anyhow::Result<VehicleParams> {
    let (lo, hi) = (mps_to_kmh(MIN_SPEED_MPS), mps_to_kmh(MAX_SPEED_MPS));
    if !(kmh.is_finite() && (lo..=hi).contains(&kmh)) {
        bail!(
            "{option} {kmh} km/h is outside the allowed range {lo:.0} to {hi:.0} km/h (the model divides by the forward speed)"
        );
    }
    let p = params.with_speed_mps(yawlab::model::kmh_to_mps(kmh));
    p.validate().with_context(|| format!("{option} {kmh} km/h"))?;
    Ok(p)
}
