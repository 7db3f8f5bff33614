//! The plots (egui_plot): scrolling time plots of the live run, decimated to the plot's pixel columns;
//! the Bode gain and phase of the transfer functions on a log-frequency axis; and the pole-zero map.
//!
//! egui_plot has no log axis, so the Bode plots use x = log10(f / Hz) with decade ticks labelled
//! "0.1", "1", "10". Every number plotted comes from the history or from [`Figures`]; only units are
//! converted here.

use std::ops::RangeInclusive;

use egui::Color32;
use egui_plot::{
    GridInput, GridMark, HLine, HoverPosition, Legend, Line, LineStyle, MarkerShape, Plot, PlotBounds, Points, VLine,
};

use crate::analysis::{Complex, Tf};
use crate::model::{GRAVITY_MPS2, ModelKind};
use crate::sim::Sample;

use super::figures::{BODE_BAND_HZ, Figures};
use super::history::{HISTORY_S, History};
use super::view::{model_colour32, model_label};

/// A quantity of the time plots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Channel {
    /// Steer angle δ.
    Steer,
    /// Yaw rate r.
    YawRate,
    /// Sideslip angle β.
    Sideslip,
    /// Front tire slip angle αf.
    FrontSlip,
    /// Rear tire slip angle αr.
    RearSlip,
    /// Lateral acceleration ay.
    LateralAccel,
}

impl Channel {
    /// Every channel, in the order they are offered.
    pub const ALL: [Self; 6] =
        [Self::Steer, Self::YawRate, Self::Sideslip, Self::FrontSlip, Self::RearSlip, Self::LateralAccel];

    /// Symbol and unit, e.g. `r (deg/s)`.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Steer => "δ (deg)",
            Self::YawRate => "r (deg/s)",
            Self::Sideslip => "β (deg)",
            Self::FrontSlip => "αf (deg)",
            Self::RearSlip => "αr (deg)",
            Self::LateralAccel => "ay (g)",
        }
    }

    /// What the quantity is, for tooltips.
    #[must_use]
    pub fn description(self) -> &'static str {
        match self {
            Self::Steer => "Road-wheel steer angle δ, degrees; positive steers right.",
            Self::YawRate => "Yaw rate r, degrees per second; positive turns the nose right (clockwise from above).",
            Self::Sideslip => {
                "Sideslip angle β at the centre of gravity, degrees: the velocity's angle from the car's axis."
            }
            Self::FrontSlip => {
                "Slip angle αf of the front tires, degrees: wheel velocity direction minus wheel heading."
            }
            Self::RearSlip => "Slip angle αr of the rear tires, degrees.",
            Self::LateralAccel => "Lateral acceleration ay = v̇ + u·r at the centre of gravity, in g.",
        }
    }

    /// The value of a sample in the plotted unit.
    #[must_use]
    pub fn value(self, s: &Sample) -> f64 {
        match self {
            Self::Steer => s.steer_rad.to_degrees(),
            Self::YawRate => s.r_radps.to_degrees(),
            Self::Sideslip => s.beta_rad.to_degrees(),
            Self::FrontSlip => s.alpha_f_rad.to_degrees(),
            Self::RearSlip => s.alpha_r_rad.to_degrees(),
            Self::LateralAccel => s.ay_mps2 / GRAVITY_MPS2,
        }
    }
}

/// Which plots show and how.
#[derive(Clone, Debug, PartialEq)]
pub struct PlotState {
    /// The time plots shown, one per channel (in [`Channel::ALL`] order).
    pub channels: [bool; 6],
    /// The time window shown, s (at most [`HISTORY_S`]).
    pub window_s: f64,
    /// The transfer functions on the Bode plot (in [`Tf::ALL`] order).
    pub bode: [bool; 7],
    /// Gain in dB (else linear).
    pub gain_db: bool,
    /// The transfer function whose zeros the pole-zero map shows.
    pub pz_tf: Tf,
}

impl Default for PlotState {
    fn default() -> Self {
        Self {
            channels: [true, true, true, false, false, true],
            window_s: 10.0,
            bode: [true, false, false, true, false, false, true],
            gain_db: false,
            pz_tf: Tf::BetaDelta,
        }
    }
}

/// One model's history, for the time plots.
#[derive(Clone, Copy, Debug)]
pub struct Series<'a> {
    /// Which model.
    pub kind: ModelKind,
    /// Its samples.
    pub history: &'a History,
}

/// The y axis's width on every plot, points: wide enough for any tick label and the axis title, so
/// stacked plots share their time (or frequency) axis pixel for pixel.
const AXIS_WIDTH_PT: f32 = 64.0;

/// The time plots, stacked, sharing a scrolling time axis that ends at the run's time `t_end`.
pub fn time_plots_ui(ui: &mut egui::Ui, state: &mut PlotState, series: &[Series<'_>], t_end: f64) {
    ui.horizontal_wrapped(|ui| {
        for (on, channel) in state.channels.iter_mut().zip(Channel::ALL) {
            ui.toggle_value(on, channel.label()).on_hover_text(channel.description());
        }
        ui.separator();
        egui::ComboBox::from_id_salt("time window")
            .selected_text(format!("{} s", state.window_s))
            .width(60.0)
            .show_ui(ui, |ui| {
                for w in [2.0, 5.0, 10.0, HISTORY_S] {
                    ui.selectable_value(&mut state.window_s, w, format!("{w} s"));
                }
            })
            .response
            .on_hover_text("How much of the history the time plots show (up to 20 s are kept).");
    });
    let shown: Vec<Channel> = Channel::ALL.iter().zip(state.channels).filter(|(_, on)| *on).map(|(c, _)| *c).collect();
    if shown.is_empty() {
        ui.weak("Choose a quantity to plot.");
        return;
    }
    let window = state.window_s.clamp(0.5, HISTORY_S);
    // Until the window fills, it starts at 0 and the lines grow from the left.
    let (t0, t1) = (t_end.max(window) - window, t_end.max(window));
    let spacing = ui.spacing().item_spacing.y;
    #[allow(clippy::cast_precision_loss)]
    let height = ((ui.available_height() - spacing * (shown.len() as f32 - 1.0)) / shown.len() as f32).max(40.0);
    let pixels_per_point = ui.pixels_per_point();
    let mut points = Vec::new();
    // Columns of the plot frame: its width less the y axis, in physical pixels.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let columns = (((ui.available_width() - 50.0).max(10.0)) * pixels_per_point) as usize;
    for (i, &channel) in shown.iter().enumerate() {
        let last = i + 1 == shown.len();
        let mut lines = Vec::new();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for s in series {
            s.history.decimate(t0, t1, columns, |x| channel.value(x), &mut points);
            for p in &points {
                lo = lo.min(p[1]);
                hi = hi.max(p[1]);
            }
            lines.push((s.kind, points.clone()));
        }
        let (y0, y1) = padded_range(lo, hi);
        Plot::new(("time plot", channel))
            .show_background(false)
            .height(height)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .link_cursor(egui::Id::unique("time plots"), [true, false])
            .show_axes([last, true])
            .y_axis_label(channel.label())
            .y_axis_min_width(AXIS_WIDTH_PT)
            .x_axis_label(if last { "t (s)" } else { "" })
            .x_grid_spacer(time_grid(window))
            .y_grid_spacer(value_grid)
            .y_axis_formatter(tick_label)
            .show(ui, |plot_ui| {
                plot_ui.set_plot_bounds(PlotBounds::from_min_max([t0, y0], [t1, y1]));
                plot_ui.hline(HLine::new("", 0.0).color(Color32::from_gray(150)).width(1.0).allow_hover(false));
                for (kind, line) in lines {
                    plot_ui.line(Line::new(model_label(kind), line).color(model_colour32(kind)).width(1.5));
                }
            })
            .response
            .on_hover_text(channel.description());
    }
}

/// Grid lines for a time window of `window_s`: about 20 minor lines, labelled lines 5 minor apart.
fn time_grid(window_s: f64) -> Box<dyn Fn(GridInput) -> Vec<GridMark>> {
    let minor = nice_ceil(window_s / 20.0);
    egui_plot::uniform_grid_spacer(move |_| [minor, 4.0 * minor, 20.0 * minor])
}

/// A tick label with as many decimals as the grid step needs.
fn tick_label(mark: GridMark, _range: &RangeInclusive<f64>) -> String {
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let decimals = (-mark.step_size.log10().floor()).clamp(0.0, 6.0) as usize;
    super::format::finite(mark.value, decimals, "")
}

/// Grid lines for a value axis: labelled lines at a round step (1, 2 or 5 × 10ⁿ) giving about five of
/// them across the range, and faint lines between.
#[allow(clippy::needless_pass_by_value)] // egui_plot's grid-spacer signature
fn value_grid(input: GridInput) -> Vec<GridMark> {
    let (lo, hi) = input.bounds;
    if !(lo.is_finite() && hi.is_finite() && hi > lo) {
        return Vec::new();
    }
    let step = nice_ceil((hi - lo) / 5.0);
    let mantissa = step / 10f64.powf(step.log10().floor());
    let minor = if (mantissa - 2.0).abs() < 1e-9 { step / 4.0 } else { step / 5.0 };
    let mut marks = Vec::new();
    #[allow(clippy::cast_possible_truncation)]
    let (first, last) = ((lo / minor).ceil() as i64, (hi / minor).floor() as i64);
    if last - first > 1000 {
        return marks;
    }
    for i in first..=last {
        #[allow(clippy::cast_precision_loss)]
        let value = i as f64 * minor;
        let on_step = ((value / step) - (value / step).round()).abs() < 1e-6;
        marks.push(GridMark { value, step_size: if on_step { step } else { minor } });
    }
    marks
}

/// A y range around [lo, hi] and zero, with 8 % margins, at least 1e-3 wide.
fn padded_range(lo: f64, hi: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return (-1.0, 1.0);
    }
    let (lo, hi) = (lo.min(0.0), hi.max(0.0));
    let span = (hi - lo).max(1e-3);
    let mid = 0.5 * (hi + lo);
    let half = 0.5 * span * 1.08;
    (mid - half, mid + half)
}

/// Colours of the transfer functions, in [`Tf::ALL`] order.
const TF_COLOURS: [Color32; 7] = [
    Color32::from_rgb(31, 119, 180),
    Color32::from_rgb(140, 86, 75),
    Color32::from_rgb(148, 103, 189),
    Color32::from_rgb(214, 39, 40),
    Color32::from_rgb(227, 119, 194),
    Color32::from_rgb(127, 127, 127),
    Color32::from_rgb(44, 160, 44),
];

/// The factor from the transfer function's SI gain to the unit it is shown in, and that unit.
#[must_use]
pub fn display_gain(tf: Tf) -> (f64, &'static str) {
    let per_deg = 1f64.to_radians();
    match tf {
        // rad/rad and (rad/s)/rad read the same in degrees.
        Tf::BetaDelta | Tf::BetaSlope => (1.0, "deg/deg"),
        Tf::RDelta | Tf::RSlope => (1.0, "(deg/s)/deg"),
        Tf::BetaAero => (1f64.to_degrees(), "deg/N"),
        Tf::RAero => (1f64.to_degrees(), "(deg/s)/N"),
        Tf::AyDelta => (per_deg / GRAVITY_MPS2, "g/deg"),
    }
}

/// Decade grid for an axis in log10 units: strong lines at whole decades, faint ones at 2..9 × 10ⁿ.
#[allow(clippy::needless_pass_by_value)] // egui_plot's grid-spacer signature
fn log_grid(input: GridInput) -> Vec<GridMark> {
    let (lo, hi) = input.bounds;
    let mut marks = Vec::new();
    if !(lo.is_finite() && hi.is_finite()) || hi - lo > 40.0 {
        return marks;
    }
    #[allow(clippy::cast_possible_truncation)]
    let (first, last) = (lo.floor() as i32, hi.ceil() as i32);
    for decade in first..=last {
        let d = f64::from(decade);
        marks.push(GridMark { value: d, step_size: 1.0 });
        if hi - lo < 6.0 {
            for k in 2..10 {
                marks.push(GridMark { value: d + f64::from(k).log10(), step_size: 0.1 });
            }
        }
    }
    marks.retain(|m| m.value >= lo && m.value <= hi);
    marks
}

/// The hover text of a point on a log-frequency plot: the curve, the frequency in Hz and the value.
fn log_f_label(hover: &HoverPosition<'_>, what: &str, decimals: usize) -> Option<String> {
    match hover {
        HoverPosition::NearDataPoint { plot_name, position, .. } if !plot_name.is_empty() => {
            let f = 10f64.powf(position.x);
            Some(format!("{plot_name}\nf = {f:.3} Hz\n{what} = {:.*}", decimals, position.y))
        }
        _ => None,
    }
}

/// Labels whole decades of a log10 axis as plain numbers: 0.01, 0.1, 1, 10, 100.
fn decade_label(mark: GridMark, _range: &RangeInclusive<f64>) -> String {
    let rounded = mark.value.round();
    if (mark.value - rounded).abs() > 1e-9 {
        return String::new();
    }
    #[allow(clippy::cast_possible_truncation)]
    let exponent = rounded as i32;
    if exponent < 0 {
        #[allow(clippy::cast_sign_loss)]
        let decimals = (-exponent) as usize;
        format!("{:.*}", decimals, 10f64.powi(exponent))
    } else {
        format!("{}", 10f64.powi(exponent))
    }
}

/// Bode gain and phase of the chosen transfer functions, with markers at the input's sine frequency and
/// at the undamped natural frequency.
pub fn bode_ui(ui: &mut egui::Ui, state: &mut PlotState, figures: &Figures, sine_hz: Option<f64>) {
    ui.horizontal_wrapped(|ui| {
        for ((on, tf), colour) in state.bode.iter_mut().zip(Tf::ALL).zip(TF_COLOURS) {
            let (_, unit) = display_gain(tf);
            ui.toggle_value(on, egui::RichText::new(tf.label()).color(colour))
                .on_hover_text(format!("Show {} ({unit}) on the Bode plot.", tf.label()));
        }
        ui.separator();
        ui.checkbox(&mut state.gain_db, "dB")
            .on_hover_text("Gain in decibels (20·log10 of the gain in the unit shown).");
    });
    if !figures.speed.stable {
        ui.colored_label(
            Color32::from_rgb(200, 0, 0),
            "Unstable at this speed: this is the transfer function's response, not one the car can settle into.",
        );
    }
    let height = ((ui.available_height() - ui.spacing().item_spacing.y) / 2.0).max(60.0);
    let (lo_hz, hi_hz) = BODE_BAND_HZ;
    // A little room beyond the band, so the end decades' labels are not cut.
    let x_bounds = (lo_hz.log10() - 0.05, hi_hz.log10() + 0.12);
    let markers = |plot_ui: &mut egui_plot::PlotUi<'_>| {
        if let Some(f) = sine_hz.filter(|f| f.is_finite() && *f > 0.0) {
            plot_ui.vline(
                VLine::new(format!("input {f:.2} Hz"), f.log10()).color(Color32::from_rgb(230, 120, 0)).width(2.0),
            );
        }
        if let (Some(wn), Some(f)) = (figures.speed.natural_frequency_radps, figures.speed.natural_frequency_hz()) {
            plot_ui.vline(
                VLine::new(format!("ωn {wn:.2} rad/s = {f:.2} Hz"), f.log10())
                    .color(Color32::from_gray(120))
                    .style(LineStyle::Dashed { length: 6.0 }),
            );
        }
    };
    let shown: Vec<(usize, Tf)> = Tf::ALL.iter().copied().enumerate().filter(|(i, _)| state.bode[*i]).collect();
    let gain_db = state.gain_db;
    let gain_label = if gain_db { "gain (dB)" } else { "gain" };
    // Gain over phase, on one log-frequency axis (linked, so a pan or zoom of one moves both).
    let frequency_plot = |id: &'static str| {
        Plot::new(id)
            .show_background(false)
            .height(height)
            .x_grid_spacer(log_grid)
            .x_axis_formatter(decade_label)
            .link_axis(egui::Id::unique("bode frequency"), [true, false])
            .link_cursor(egui::Id::unique("bode frequency"), [true, false])
            .y_axis_min_width(AXIS_WIDTH_PT)
            .default_x_bounds(x_bounds.0, x_bounds.1)
    };
    frequency_plot("bode gain")
        .legend(Legend::default().position(egui_plot::Corner::RightTop))
        .show_axes([false, true])
        .y_axis_label(gain_label)
        .y_grid_spacer(value_grid)
        .y_axis_formatter(tick_label)
        .label_formatter(|hover| log_f_label(hover, "gain", 4))
        .show(ui, |plot_ui| {
            for &(i, tf) in &shown {
                let (factor, unit) = display_gain(tf);
                let points: Vec<[f64; 2]> = figures.bode[i]
                    .iter()
                    .filter(|p| p.gain.is_finite() && p.gain > 0.0)
                    .map(|p| {
                        let g = p.gain * factor;
                        [p.freq_hz.log10(), if gain_db { 20.0 * g.log10() } else { g }]
                    })
                    .collect();
                plot_ui.line(Line::new(format!("{} ({unit})", tf.label()), points).color(TF_COLOURS[i]).width(1.5));
            }
            markers(plot_ui);
        });
    frequency_plot("bode phase")
        .x_axis_label("frequency (Hz)")
        .y_axis_label("phase (deg)")
        .y_grid_spacer(egui_plot::uniform_grid_spacer(|_| [15.0, 45.0, 90.0]))
        .label_formatter(|hover| log_f_label(hover, "phase (deg)", 1))
        .show(ui, |plot_ui| {
            for &(i, tf) in &shown {
                let points: Vec<[f64; 2]> = figures.bode[i]
                    .iter()
                    .filter(|p| p.phase_deg.is_finite())
                    .map(|p| [p.freq_hz.log10(), p.phase_deg])
                    .collect();
                plot_ui.line(Line::new(tf.label(), points).color(TF_COLOURS[i]).width(1.5));
            }
            markers(plot_ui);
        });
}

/// A round number at least `x`: 1, 2 or 5 times a power of ten.
fn nice_ceil(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(x.log10().floor());
    [1.0, 2.0, 5.0, 10.0].iter().map(|m| m * p).find(|&v| v >= x * (1.0 - 1e-12)).unwrap_or(10.0 * p)
}

/// The pole-zero map: poles (×) of the characteristic polynomial, zeros (○) of one transfer function,
/// the poles' path over the speed range (faint, with the current speed on it), the imaginary axis.
pub fn pole_zero_ui(ui: &mut egui::Ui, state: &mut PlotState, figures: &Figures) {
    ui.horizontal_wrapped(|ui| {
        ui.label("zeros of").on_hover_text("Whose zeros to show; the poles are shared by every transfer function.");
        for tf in Tf::ALL {
            ui.selectable_value(&mut state.pz_tf, tf, tf.label());
        }
    });
    let poles = &figures.speed.poles;
    let zeros = figures.zeros(state.pz_tf);
    // Bounds from the current poles and zeros and the origin, rounded so they change in steps.
    let (mut re_lo, mut re_hi, mut im) = (0.0f64, 0.0f64, 0.0f64);
    for z in poles.iter().chain(zeros) {
        if z.re.is_finite() && z.im.is_finite() {
            re_lo = re_lo.min(z.re);
            re_hi = re_hi.max(z.re);
            im = im.max(z.im.abs());
        }
    }
    let extent = nice_ceil((re_hi - re_lo).max(2.0 * im).max(1.0) * 1.15);
    let left = -nice_ceil((-re_lo).max(0.1 * extent) * 1.15);
    let right = nice_ceil(re_hi.max(0.1 * extent) * 1.15);
    let half_height = nice_ceil(im.max(0.25 * (right - left)) * 1.2);
    let stable = figures.speed.stable;
    let pole_colour = if stable { Color32::from_rgb(20, 60, 160) } else { Color32::from_rgb(200, 0, 0) };
    let to_points = |zs: &[Complex]| -> Vec<[f64; 2]> { zs.iter().map(|z| [z.re, z.im]).collect() };
    let locus: [Vec<[f64; 2]>; 2] = [0, 1].map(|k| {
        figures
            .locus
            .iter()
            .filter_map(|(_, p)| p.get(k))
            .filter(|z| z.re.is_finite() && z.im.is_finite())
            .map(|z| [z.re, z.im])
            .collect()
    });
    Plot::new("pole zero")
        .show_background(false)
        .height(ui.available_height().max(80.0))
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .x_axis_label("Re s (rad/s)")
        .x_grid_spacer(value_grid)
        .x_axis_formatter(tick_label)
        .y_grid_spacer(value_grid)
        .y_axis_formatter(tick_label)
        .y_axis_label("Im s (rad/s)")
        .y_axis_min_width(AXIS_WIDTH_PT)
        .legend(Legend::default().position(egui_plot::Corner::LeftTop))
        .label_formatter(|hover| match hover {
            HoverPosition::NearDataPoint { plot_name, position, .. } if !plot_name.is_empty() => {
                Some(format!("{plot_name}\nRe {:.3}, Im {:.3} rad/s", position.x, position.y))
            }
            _ => None,
        })
        .show(ui, |plot_ui| {
            plot_ui.set_plot_bounds(PlotBounds::from_min_max([left, -half_height], [right, half_height]));
            plot_ui.vline(VLine::new("", 0.0).color(Color32::from_gray(40)).width(1.5).allow_hover(false));
            plot_ui.hline(HLine::new("", 0.0).color(Color32::from_gray(160)).width(1.0).allow_hover(false));
            for line in locus {
                plot_ui.line(
                    Line::new("poles, 5–250 km/h", line)
                        .color(Color32::from_rgba_unmultiplied(150, 80, 210, 170))
                        .width(2.5),
                );
            }
            plot_ui.points(
                Points::new("poles (×)", to_points(poles)).shape(MarkerShape::Cross).radius(7.0).color(pole_colour),
            );
            plot_ui.points(
                Points::new(format!("zeros of {} (o)", state.pz_tf.label()), to_points(zeros))
                    .shape(MarkerShape::Circle)
                    .filled(false)
                    .radius(6.0)
                    .color(Color32::from_rgb(0, 130, 60)),
            );
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decade_labels_read_as_plain_frequencies() {
        let label = |v: f64| decade_label(GridMark { value: v, step_size: 1.0 }, &(0.0..=1.0));
        assert_eq!(label(-2.0), "0.01");
        assert_eq!(label(-1.0), "0.1");
        assert_eq!(label(0.0), "1");
        assert_eq!(label(1.0), "10");
        assert_eq!(label(2.0), "100");
        assert_eq!(label(2f64.log10()), "");
    }

    #[test]
    fn log_grid_has_decades_and_minor_lines() {
        let marks = log_grid(GridInput { bounds: (-1.0, 1.0), base_step_size: 0.01 });
        let decades: Vec<f64> = marks.iter().filter(|m| m.step_size == 1.0).map(|m| m.value).collect();
        assert_eq!(decades, vec![-1.0, 0.0, 1.0]);
        assert_eq!(marks.len(), 3 + 2 * 8);
    }

    #[test]
    fn nice_numbers_round_up() {
        assert_eq!(nice_ceil(3.2), 5.0);
        assert_eq!(nice_ceil(0.011), 0.02);
        assert_eq!(nice_ceil(10.0), 10.0);
        assert_eq!(nice_ceil(f64::NAN), 1.0);
    }

    #[test]
    fn ay_gain_is_shown_in_g_per_degree() {
        let (factor, unit) = display_gain(Tf::AyDelta);
        assert_eq!(unit, "g/deg");
        // 9.81 m/s² per rad is 1 g per rad, 1/57.3 g per degree.
        assert!((9.81 * factor - 1f64.to_radians()).abs() < 1e-12);
    }
}
