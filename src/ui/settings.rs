//! What the controls edit: the vehicle (as [`VehicleParams`], SI), the manoeuvre in the terms a person
//! sets it ([`InputSettings`]: kind, magnitude in degrees, times), which models run, and the time scale.
//! Turning these into the core's [`InputSpec`] is plain bookkeeping; the slalom's steer comes from
//! [`crate::sim::slalom_steer`].
//!
//! Also the slider ranges ([`ranges`]): every value inside them passes [`VehicleParams::validate`] and
//! builds both models, so a slider can never hand the core an invalid vehicle. (A vehicle file may hold
//! values outside them; they are kept as they are until a slider is moved.)

use crate::model::VehicleParams;
use crate::sim::live::ModelChoice;
use crate::sim::{InputComponent, InputSpec, SteerProfile, SteerShape, slalom_steer};

/// The kinds of manoeuvre the controls offer.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum InputKind {
    /// Step steer δ0 at t0.
    Step,
    /// Steer ramped up over tr, then held (the visualiser's default).
    #[default]
    RampStep,
    /// Steer ramped up over tr, held td, ramped back down.
    RampSquare,
    /// Sine steer of period ts.
    Sine,
    /// Sine steer at f = V / (2 · cone spacing), through cones.
    Slalom,
    /// No steer (disturbances only).
    None,
}

impl InputKind {
    /// Every kind, in the order the controls list them.
    pub const ALL: [Self; 6] = [Self::Step, Self::RampStep, Self::RampSquare, Self::Sine, Self::Slalom, Self::None];

    /// A label for people.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Step => "step",
            Self::RampStep => "ramp step",
            Self::RampSquare => "ramp square",
            Self::Sine => "sine",
            Self::Slalom => "slalom",
            Self::None => "none",
        }
    }
}

/// The manoeuvre as the controls show it. Degrees and seconds; see [`InputSettings::spec`].
#[derive(Clone, Debug, PartialEq)]
pub struct InputSettings {
    /// Which steer input.
    pub kind: InputKind,
    /// Steer magnitude δ0, degrees (positive turns right). Default 1 (the thesis').
    pub magnitude_deg: f64,
    /// Start t0 of the steer and of the disturbances, s. Default 0.
    pub start_s: f64,
    /// Ramp time tr, s. Default 0.2.
    pub ramp_s: f64,
    /// Dwell td of the ramp square, s. Default 1.0.
    pub dwell_s: f64,
    /// Period ts of the sine, s. Default 1.0.
    pub period_s: f64,
    /// Cone spacing of the slalom, m. Default 18.
    pub cone_spacing_m: f64,
    /// Aerodynamic side force, a step at t0, N (positive pushes right). Default 0.
    pub aero_force_n: f64,
    /// Road side slope, a step at t0, degrees (positive falls away to the right). Default 0.
    pub slope_deg: f64,
}

impl Default for InputSettings {
    fn default() -> Self {
        Self {
            kind: InputKind::default(),
            magnitude_deg: 1.0,
            start_s: 0.0,
            ramp_s: 0.2,
            dwell_s: 1.0,
            period_s: 1.0,
            cone_spacing_m: 18.0,
            aero_force_n: 0.0,
            slope_deg: 0.0,
        }
    }
}

impl InputSettings {
    /// The steer profile of this manoeuvre for a car at `speed_mps`, if it steers.
    #[must_use]
    pub fn steer(&self, speed_mps: f64) -> Option<SteerProfile> {
        let shape = match self.kind {
            InputKind::Step => SteerShape::Step,
            InputKind::RampStep => SteerShape::RampStep,
            InputKind::RampSquare => SteerShape::RampSquare,
            InputKind::Sine => SteerShape::Sine,
            InputKind::Slalom => {
                return Some(slalom_steer(
                    self.magnitude_deg.to_radians(),
                    self.cone_spacing_m,
                    speed_mps,
                    self.start_s,
                ));
            }
            InputKind::None => return None,
        };
        Some(SteerProfile {
            shape,
            magnitude_rad: self.magnitude_deg.to_radians(),
            start_s: self.start_s,
            ramp_s: self.ramp_s,
            dwell_s: self.dwell_s,
            period_s: self.period_s,
        })
    }

    /// The core's input: the steer plus the disturbances that are not zero.
    #[must_use]
    pub fn spec(&self, speed_mps: f64) -> InputSpec {
        let mut spec = self.steer(speed_mps).map_or_else(InputSpec::none, InputSpec::steer);
        if self.aero_force_n != 0.0 {
            spec = spec.with(InputComponent::AeroStep { force_n: self.aero_force_n, start_s: self.start_s });
        }
        if self.slope_deg != 0.0 {
            spec =
                spec.with(InputComponent::SlopeStep { slope_rad: self.slope_deg.to_radians(), start_s: self.start_s });
        }
        spec
    }

    /// The slalom preset: cones 18 m apart, a sine steer at f = V / (2 · 18 m) from t0 = 0, of
    /// `magnitude_deg`.
    #[must_use]
    pub fn slalom(magnitude_deg: f64) -> Self {
        Self { kind: InputKind::Slalom, magnitude_deg, start_s: 0.0, cone_spacing_m: 18.0, ..Self::default() }
    }
}

/// Everything the controls set.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// The vehicle, speed included.
    pub params: VehicleParams,
    /// The manoeuvre.
    pub input: InputSettings,
    /// Which models run.
    pub models: ModelChoice,
    /// Simulated seconds per wall second, 0.1 to 4.
    pub time_scale: f64,
    /// Whether the run is paused.
    pub paused: bool,
}

impl Default for Settings {
    /// The thesis sedan at 100 km/h, a 1° ramp step, both models, real time, running.
    fn default() -> Self {
        Self {
            params: VehicleParams::thesis_sedan(),
            input: InputSettings::default(),
            models: ModelChoice::Both,
            time_scale: 1.0,
            paused: false,
        }
    }
}

impl Settings {
    /// The core's input for these settings.
    #[must_use]
    pub fn input_spec(&self) -> InputSpec {
        self.input.spec(self.params.speed_mps)
    }

    /// True when every number is finite. A value typed into a slider's box is clamped to the slider's
    /// range but could still be "nan"; the app keeps the last finite settings instead.
    #[must_use]
    pub fn all_finite(&self) -> bool {
        let p = &self.params;
        let i = &self.input;
        [
            p.speed_mps,
            p.mass_kg,
            p.yaw_inertia_kg_m2,
            p.front_weight_fraction,
            p.wheelbase_m,
            p.aero_point_from_front_m,
            p.front_cornering_stiffness_n_per_rad,
            p.rear_cornering_stiffness_n_per_rad,
            p.track_width_m,
            i.magnitude_deg,
            i.start_s,
            i.ramp_s,
            i.dwell_s,
            i.period_s,
            i.cone_spacing_m,
            i.aero_force_n,
            i.slope_deg,
            self.time_scale,
        ]
        .iter()
        .all(|v| v.is_finite())
    }
}

/// Slider ranges, in the units the sliders show. Inside them, [`VehicleParams::validate`] passes and
/// the non-linear tire's cornering and friction coefficients stay positive at the static loads (the
/// heaviest axle load, 3500 kg × 0.7 on two tires, is 12 kN per tire; they would reach zero at 24.6 and
/// 31.7 kN).
pub mod ranges {
    /// Forward speed, km/h.
    pub const SPEED_KMH: (f64, f64) = (5.0, 250.0);
    /// Mass, kg.
    pub const MASS_KG: (f64, f64) = (500.0, 3500.0);
    /// Yaw inertia, kg·m².
    pub const YAW_INERTIA_KG_M2: (f64, f64) = (300.0, 8000.0);
    /// Fraction of the weight on the front axle.
    pub const FRONT_WEIGHT_FRACTION: (f64, f64) = (0.30, 0.70);
    /// Wheelbase, m.
    pub const WHEELBASE_M: (f64, f64) = (1.8, 4.0);
    /// Front axle to the aerodynamic side-force point, m (negative: ahead of the front axle).
    pub const AERO_POINT_FROM_FRONT_M: (f64, f64) = (-1.0, 5.0);
    /// Cornering stiffness magnitude of one tire, N/deg (stored negative, SAE).
    pub const CORNERING_STIFFNESS_N_PER_DEG: (f64, f64) = (200.0, 3000.0);
    /// Steer magnitude, degrees.
    pub const STEER_DEG: (f64, f64) = (-10.0, 10.0);
    /// Input start time, s.
    pub const START_S: (f64, f64) = (0.0, 10.0);
    /// Ramp time, s.
    pub const RAMP_S: (f64, f64) = (0.01, 2.0);
    /// Dwell time, s.
    pub const DWELL_S: (f64, f64) = (0.0, 10.0);
    /// Sine period, s.
    pub const PERIOD_S: (f64, f64) = (0.1, 20.0);
    /// Slalom cone spacing, m.
    pub const CONE_SPACING_M: (f64, f64) = (5.0, 60.0);
    /// Aerodynamic side force, N.
    pub const AERO_FORCE_N: (f64, f64) = (-20_000.0, 20_000.0);
    /// Road side slope, degrees.
    pub const SLOPE_DEG: (f64, f64) = (-15.0, 15.0);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Model, ModelKind, kmh_to_mps};

    /// The corners of the slider ranges all make a vehicle both models accept.
    #[test]
    fn every_corner_of_the_slider_ranges_validates() {
        let per_deg = 180.0 / std::f64::consts::PI;
        let mut checked = 0;
        for &speed in &[ranges::SPEED_KMH.0, ranges::SPEED_KMH.1] {
            for &mass in &[ranges::MASS_KG.0, ranges::MASS_KG.1] {
                for &f in &[ranges::FRONT_WEIGHT_FRACTION.0, ranges::FRONT_WEIGHT_FRACTION.1] {
                    for &c in &[ranges::CORNERING_STIFFNESS_N_PER_DEG.0, ranges::CORNERING_STIFFNESS_N_PER_DEG.1] {
                        for &l in &[ranges::WHEELBASE_M.0, ranges::WHEELBASE_M.1] {
                            let p = VehicleParams {
                                speed_mps: kmh_to_mps(speed),
                                mass_kg: mass,
                                front_weight_fraction: f,
                                front_cornering_stiffness_n_per_rad: -c * per_deg,
                                rear_cornering_stiffness_n_per_rad: -c * per_deg,
                                wheelbase_m: l,
                                yaw_inertia_kg_m2: ranges::YAW_INERTIA_KG_M2.0,
                                aero_point_from_front_m: ranges::AERO_POINT_FROM_FRONT_M.0,
                                ..VehicleParams::thesis_sedan()
                            };
                            p.validate().unwrap();
                            Model::new(ModelKind::Linear, &p).unwrap();
                            Model::new(ModelKind::Nonlinear, &p).unwrap();
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert_eq!(checked, 32);
    }

    #[test]
    fn non_finite_settings_are_caught() {
        let mut s = Settings::default();
        assert!(s.all_finite());
        s.params.mass_kg = f64::NAN;
        assert!(!s.all_finite());
        let mut s = Settings::default();
        s.input.period_s = f64::INFINITY;
        assert!(!s.all_finite());
    }

    #[test]
    fn slalom_steer_frequency_follows_speed_and_spacing() {
        let input = InputSettings::slalom(3.0);
        let spec = input.spec(20.0);
        let f = spec.sine_frequency_hz().unwrap();
        assert!((f - 20.0 / 36.0).abs() < 1e-12, "{f}");
        assert!(InputSettings { kind: InputKind::None, ..input }.spec(20.0).components.is_empty());
    }
}
