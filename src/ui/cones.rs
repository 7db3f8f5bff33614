//! Slalom cones for the top-down view: where [`crate::sim::slalom_cones`] puts them for the current car
//! and steer, cached by both, and continued along the same line (the core spaces them evenly on the
//! car's mean line) for as far as the car has gone, so a long run never leaves the cones behind.

use crate::model::{Model, ModelKind, VehicleParams};
use crate::sim::{SteerProfile, slalom_cones};

/// Cones the core computes; the rest continue its line.
const CORE_CONES: usize = 6;

/// The most cones handed to the view at once.
const MAX_CONES: usize = 400;

/// The cones of one slalom.
#[derive(Debug, Default)]
pub struct ConeCache {
    key: Option<(VehicleParams, SteerProfile, f64, ModelKind)>,
    first_m: [f64; 2],
    step_m: [f64; 2],
}

impl ConeCache {
    /// Cones for the slalom `steer` with `spacing_m`, for the car `params` as model `kind`, from the first
    /// cone up to `reach_m` metres beyond the point `near_m` (the car) along the cone line, at most
    /// [`MAX_CONES`] of them, the ones nearest `near_m`.
    pub fn cones(
        &mut self,
        params: &VehicleParams,
        kind: ModelKind,
        steer: &SteerProfile,
        spacing_m: f64,
        near_m: [f64; 2],
        reach_m: f64,
    ) -> Vec<[f64; 2]> {
        let key = (params.clone(), *steer, spacing_m, kind);
        if self.key.as_ref() != Some(&key) {
            let cones =
                Model::new(kind, params).map(|m| slalom_cones(&m, steer, spacing_m, CORE_CONES)).unwrap_or_default();
            let (first, step) = match cones.as_slice() {
                [a, b, ..] => (*a, [b[0] - a[0], b[1] - a[1]]),
                [a] => (*a, [spacing_m, 0.0]),
                [] => ([0.5 * spacing_m, 0.0], [spacing_m, 0.0]),
            };
            self.first_m = first;
            self.step_m = step;
            self.key = Some(key);
        }
        let [fx, fy] = self.first_m;
        let [sx, sy] = self.step_m;
        let step_len2 = sx * sx + sy * sy;
        if !(step_len2.is_finite() && step_len2 > 0.0) {
            return Vec::new();
        }
        // Cone index nearest the car, then a window around it.
        let along = ((near_m[0] - fx) * sx + (near_m[1] - fy) * sy) / step_len2;
        let reach = (reach_m / step_len2.sqrt()).clamp(1.0, MAX_CONES as f64 / 2.0);
        #[allow(clippy::cast_possible_truncation)]
        let (lo, hi) = (((along - reach).floor().max(0.0)) as i64, (along + reach).ceil().max(0.0) as i64);
        #[allow(clippy::cast_precision_loss)]
        (lo..=hi).map(|k| [fx + k as f64 * sx, fy + k as f64 * sy]).collect()
    }
}
