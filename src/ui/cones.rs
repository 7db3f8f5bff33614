//! Slalom cones for the top-down view: the core's cone line ([`crate::sim::slalom_cone_line`]) for the
//! current car and steer, cached by both, and the cones of it near the car, so a long run never leaves
//! the cones behind.

use crate::model::{Model, ModelKind, VehicleParams};
use crate::sim::{ConeLine, SteerProfile, slalom_cone_line};

/// The most cones handed to the view at once.
const MAX_CONES: usize = 400;

/// The cones of one slalom.
#[derive(Debug, Default)]
pub struct ConeCache {
    key: Option<(VehicleParams, SteerProfile, f64, ModelKind)>,
    line: Option<ConeLine>,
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
            let line = Model::new(kind, params)
                .map_or_else(|_| ConeLine::along_x(spacing_m), |m| slalom_cone_line(&m, steer, spacing_m));
            self.line = Some(line);
            self.key = Some(key);
        }
        let Some(line) = self.line else { return Vec::new() };
        let [sx, sy] = line.step_m;
        let step_len2 = sx * sx + sy * sy;
        if !(step_len2.is_finite() && step_len2 > 0.0) {
            return Vec::new();
        }
        // Cone index nearest the car, then a window around it.
        let [fx, fy] = line.first_m;
        let along = ((near_m[0] - fx) * sx + (near_m[1] - fy) * sy) / step_len2;
        let reach = (reach_m / step_len2.sqrt()).clamp(1.0, MAX_CONES as f64 / 2.0);
        #[allow(clippy::cast_possible_truncation)]
        let (lo, hi) = (((along - reach).floor().max(0.0)) as i64, (along + reach).ceil().max(0.0) as i64);
        #[allow(clippy::cast_precision_loss)]
        (lo..=hi).map(|k| line.cone(k as f64)).collect()
    }
}
