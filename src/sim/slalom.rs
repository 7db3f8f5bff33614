//! The slalom: cones at a fixed spacing and a sine steer at f = V / (2 · spacing), so the car passes one
//! cone per half period. The thesis motivates its frequency response with exactly this test (section
//! 4.5.26).
//!
//! The steer is [`SteerShape::SlalomSine`]: a plain sine from rest would leave the car with a mean
//! heading (the heading is the integral of a yaw rate that starts in phase with the steer); its half-size
//! first swing, as a driver enters a slalom, keeps the weave about the starting line. The cones are still
//! placed from the car's own path: on its mean line over its last whole period, at the path's extremes of
//! lateral offset from that line, `spacing` apart.

use super::{InputSpec, Method, RunOptions, SteerProfile, SteerShape, run};
use crate::model::LateralModel;

/// The slalom's steer frequency f = V / (2 · spacing), Hz.
#[must_use]
pub fn slalom_frequency_hz(spacing_m: f64, speed_mps: f64) -> f64 {
    speed_mps / (2.0 * spacing_m)
}

/// The slalom's sine steer: magnitude `magnitude_rad`, period 2 · spacing / V, from `start_s`.
#[must_use]
pub fn slalom_steer(magnitude_rad: f64, spacing_m: f64, speed_mps: f64, start_s: f64) -> SteerProfile {
    SteerProfile {
        period_s: 1.0 / slalom_frequency_hz(spacing_m, speed_mps),
        magnitude_rad,
        start_s,
        ..SteerProfile::thesis(SteerShape::SlalomSine)
    }
}

/// A slalom's cones: evenly spaced on a straight line, cone `k` at `first_m + k · step_m` (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConeLine {
    /// The first cone at or after the start, [X, Y], m.
    pub first_m: [f64; 2],
    /// From one cone to the next, [X, Y], m (`spacing` long).
    pub step_m: [f64; 2],
}

impl ConeLine {
    /// Cones along the X axis from half a spacing on: where a car that goes straight would meet them.
    #[must_use]
    pub fn along_x(spacing_m: f64) -> Self {
        Self { first_m: [0.5 * spacing_m, 0.0], step_m: [spacing_m, 0.0] }
    }

    /// Cone `k` (0 is the first), [X, Y], m.
    #[must_use]
    pub fn cone(&self, k: f64) -> [f64; 2] {
        [self.first_m[0] + k * self.step_m[0], self.first_m[1] + k * self.step_m[1]]
    }
}

/// How many periods of the slalom are run to find the car's mean line (the last one is averaged).
const SETTLE_PERIODS: f64 = 5.0;

/// The cone line for the path the car takes through `steer`: on its mean line over its last period after
/// [`SETTLE_PERIODS`], with cones at the path's extremes of lateral offset from that line, `spacing_m`
/// apart. Along the X axis ([`ConeLine::along_x`]) when the run diverges first.
#[must_use]
pub fn slalom_cone_line<M: LateralModel>(model: &M, steer: &SteerProfile, spacing_m: f64) -> ConeLine {
    let period = steer.period_s;
    let duration_s = steer.start_s + SETTLE_PERIODS * period;
    let options = RunOptions { duration_s, output_step_s: period / 200.0, method: Method::Rk4 { dt_s: 1e-3 } };
    let path = run(model, &InputSpec::steer(*steer), &options);
    let last_period: Vec<_> = path.samples.iter().filter(|s| s.t_s > duration_s - period).collect();
    if path.divergence.is_some() || last_period.len() < 10 {
        return ConeLine::along_x(spacing_m);
    }
    #[allow(clippy::cast_precision_loss)]
    let n = last_period.len() as f64;
    let mean = |f: &dyn Fn(&super::Sample) -> f64| last_period.iter().map(|s| f(s)).sum::<f64>() / n;
    let (cx, cy) = (mean(&|s| s.x_m), mean(&|s| s.y_m));
    let heading = mean(&|s| s.psi_rad);
    let (dy, dx) = heading.sin_cos();
    // The extreme lateral offset from the mean line in the last period, and its distance along the line.
    let Some(extreme) =
        last_period.iter().max_by(|a, b| lateral(a, cx, cy, dx, dy).abs().total_cmp(&lateral(b, cx, cy, dx, dy).abs()))
    else {
        return ConeLine::along_x(spacing_m);
    };
    let s_extreme = (extreme.x_m - cx) * dx + (extreme.y_m - cy) * dy;
    // Along-line distance of the start (the origin), then the first cone at or after it.
    let s_start = -cx * dx - cy * dy;
    let s_first = s_extreme + ((s_start - s_extreme) / spacing_m).ceil() * spacing_m;
    ConeLine { first_m: [cx + s_first * dx, cy + s_first * dy], step_m: [spacing_m * dx, spacing_m * dy] }
}

fn lateral(s: &super::Sample, cx: f64, cy: f64, dx: f64, dy: f64) -> f64 {
    -(s.x_m - cx) * dy + (s.y_m - cy) * dx
}
