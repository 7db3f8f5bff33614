//! `yawlab gui` (the default command: the window) and `yawlab screenshot` (the same UI rendered off-screen
//! to a PNG, deterministically, with no display). Feature `gui`.

use std::path::PathBuf;

use anyhow::bail;
use clap::{Args, ValueEnum};
use yawlab::model::VehicleParams;
use yawlab::sim::live::ModelChoice;
use yawlab::ui::{InputKind, InputSettings, PlotTab, Settings, YawlabApp};

use super::inputs::InputKind as CliInput;
use super::vehicle::at_speed_kmh;
use super::{InputArgs, VehicleArgs};

use super::HEADLESS;

/// Options of the visualiser.
#[derive(Debug, Default, Args)]
pub struct GuiArgs {
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Forward speed, km/h (default: the vehicle's, 100 for the presets).
    #[arg(long, value_name = "KMH", allow_negative_numbers = true)]
    speed: Option<f64>,
    /// Open a bare window with one label instead (to measure the frame rate of eframe alone, with
    /// YAWLAB_STATS=1).
    #[arg(long, hide = true)]
    bare: bool,
}

/// Which models run (the CLI spelling of [`ModelChoice`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelsArg {
    /// The linear model.
    Linear,
    /// The non-linear model.
    Nonlinear,
    /// Both, overlaid.
    Both,
}

impl From<ModelsArg> for ModelChoice {
    fn from(m: ModelsArg) -> Self {
        match m {
            ModelsArg::Linear => Self::Linear,
            ModelsArg::Nonlinear => Self::Nonlinear,
            ModelsArg::Both => Self::Both,
        }
    }
}

/// The plot tab shown in a screenshot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TabArg {
    /// Time plots.
    Time,
    /// Bode gain and phase.
    Bode,
    /// Pole-zero map.
    PoleZero,
}

/// Options of `screenshot`.
#[derive(Debug, Args)]
pub struct ScreenshotArgs {
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Forward speed, km/h (default: the vehicle's).
    #[arg(long, value_name = "KMH", allow_negative_numbers = true)]
    speed: Option<f64>,
    #[command(flatten)]
    input: InputArgs,
    /// Which models run.
    #[arg(long, value_enum, default_value_t = ModelsArg::Both)]
    model: ModelsArg,
    /// Simulated time at which the picture is taken, s (the run goes there in fixed 1 ms steps).
    #[arg(long = "at", default_value_t = 5.0, value_name = "SECONDS", allow_negative_numbers = true)]
    at_s: f64,
    /// Image size in pixels, WIDTHxHEIGHT.
    #[arg(long, default_value = "1280x800", value_parser = parse_size)]
    size: (u32, u32),
    /// Physical pixels per egui point (2 for a high-density picture).
    #[arg(long, default_value_t = 1.0)]
    pixels_per_point: f32,
    /// Which plot tab to show.
    #[arg(long, value_enum, default_value_t = TabArg::Time)]
    tab: TabArg,
    /// Where to write the PNG.
    #[arg(value_name = "OUT.png")]
    out: PathBuf,
}

fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let (w, h) =
        text.split_once(['x', 'X']).ok_or_else(|| format!("`{text}`: expected WIDTHxHEIGHT, e.g. 1280x800"))?;
    let parse = |s: &str| s.trim().parse::<u32>().map_err(|e| format!("`{text}`: {e}"));
    let (w, h) = (parse(w)?, parse(h)?);
    if !(16..=8192).contains(&w) || !(16..=8192).contains(&h) {
        return Err(format!("`{text}`: each side must be 16..=8192 px"));
    }
    Ok((w, h))
}

fn vehicle(args: &VehicleArgs, speed_kmh: Option<f64>) -> anyhow::Result<VehicleParams> {
    let params = args.load()?;
    match speed_kmh {
        Some(kmh) => at_speed_kmh(&params, kmh, "--speed"),
        None => Ok(params),
    }
}

/// Why no window can be opened here, if that is known before trying.
fn no_display_reason() -> Option<&'static str> {
    if cfg!(all(unix, not(target_os = "macos"))) {
        let set = |name: &str| std::env::var_os(name).is_some_and(|v| !v.is_empty());
        if !set("DISPLAY") && !set("WAYLAND_DISPLAY") {
            return Some("neither DISPLAY nor WAYLAND_DISPLAY is set");
        }
    }
    None
}

fn native_options() -> eframe::NativeOptions {
    eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default().with_inner_size([1280.0, 800.0]).with_title("yawlab"),
        renderer: eframe::Renderer::Wgpu,
        // The top-down view's pipeline has no depth attachment and one sample.
        depth_buffer: 0,
        multisampling: 0,
        ..eframe::NativeOptions::default()
    }
}

/// Opens the visualiser.
pub fn run(args: &GuiArgs) -> anyhow::Result<()> {
    let params = vehicle(&args.vehicle, args.speed)?;
    if let Some(reason) = no_display_reason() {
        bail!(
            "cannot open the visualiser's window: {reason}. Without a display, use the headless commands: {HEADLESS}"
        );
    }
    let options = native_options();
    let result = if args.bare {
        let mut stats = yawlab::ui::stats::FrameStats::from_env("yawlab --bare");
        eframe::run_ui_native("yawlab (bare)", options, move |ui, frame| {
            let start = std::time::Instant::now();
            egui::CentralPanel::default().show(ui, |ui| {
                ui.label("yawlab: a bare eframe window with one label");
            });
            ui.ctx().request_repaint();
            if let Some(stats) = &mut stats {
                stats.frame(start.elapsed(), frame.info().cpu_usage);
            }
        })
    } else {
        let settings = Settings { params, ..Settings::default() };
        let preset = args.vehicle.preset.clone();
        let file = args.vehicle.vehicle.clone();
        eframe::run_native(
            "yawlab",
            options,
            Box::new(move |cc| {
                let mut app = YawlabApp::with_settings(cc, settings)?;
                if let Some(name) = &preset {
                    app.set_preset_label(name);
                }
                if let Some(path) = &file {
                    app.set_preset_label(&format!("(file) {path}"));
                    app.set_vehicle_path(path);
                }
                Ok(Box::new(app))
            }),
        )
    };
    result.map_err(|e| {
        anyhow::anyhow!(
            "cannot open the visualiser's window: {e}. Without a display, use the headless commands: {HEADLESS}"
        )
    })
}

/// The visualiser's manoeuvre from `--input` options: the first steer kind, plus an aero or slope step.
fn input_settings(args: &InputArgs, speed_mps: f64) -> anyhow::Result<InputSettings> {
    // Validates the values the same way `simulate` does.
    args.build(speed_mps)?;
    let mut input = InputSettings {
        kind: InputKind::None,
        magnitude_deg: args.steer_deg,
        start_s: args.t0_s,
        ramp_s: args.ramp_s,
        dwell_s: args.dwell_s,
        period_s: args.period_s,
        cone_spacing_m: args.cone_spacing_m,
        aero_force_n: 0.0,
        slope_deg: 0.0,
    };
    if args.inputs.is_empty() {
        return Ok(InputSettings { kind: InputKind::default(), ..input });
    }
    for kind in &args.inputs {
        let steer = match kind {
            CliInput::Step => Some(InputKind::Step),
            CliInput::RampStep => Some(InputKind::RampStep),
            CliInput::RampSquare => Some(InputKind::RampSquare),
            CliInput::Sine => Some(InputKind::Sine),
            CliInput::Slalom => Some(InputKind::Slalom),
            CliInput::AeroStep => {
                input.aero_force_n = args.aero_n;
                None
            }
            CliInput::SlopeStep => {
                input.slope_deg = args.slope_deg;
                None
            }
            CliInput::Csv => {
                bail!("the visualiser cannot replay --input csv; use `yawlab simulate` for a steer history")
            }
            CliInput::None => None,
        };
        if let Some(steer) = steer {
            if input.kind != InputKind::None {
                bail!(
                    "the visualiser shows one steer input at a time; give one of step, ramp-step, ramp-square, sine, slalom"
                );
            }
            input.kind = steer;
        }
    }
    Ok(input)
}

/// Renders the visualiser off-screen to a PNG.
pub fn screenshot(args: &ScreenshotArgs) -> anyhow::Result<()> {
    if !(args.at_s.is_finite() && (0.0..=3600.0).contains(&args.at_s)) {
        bail!("--at {} is outside the allowed range [0, 3600] s", args.at_s);
    }
    if !(args.pixels_per_point.is_finite() && (0.5..=4.0).contains(&args.pixels_per_point)) {
        bail!("--pixels-per-point {} is outside the allowed range [0.5, 4]", args.pixels_per_point);
    }
    let params = vehicle(&args.vehicle, args.speed)?;
    let input = input_settings(&args.input, params.speed_mps)?;
    let settings = Settings { params, input, models: args.model.into(), ..Settings::default() };
    let mut app = YawlabApp::deterministic(settings)?;
    if let Some(name) = &args.vehicle.preset {
        app.set_preset_label(name);
    } else if let Some(path) = &args.vehicle.vehicle {
        app.set_preset_label(&format!("(file) {path}"));
        app.set_vehicle_path(path);
    }
    app.set_tab(match args.tab {
        TabArg::Time => PlotTab::Time,
        TabArg::Bode => PlotTab::Bode,
        TabArg::PoleZero => PlotTab::PoleZero,
    });
    app.run_to(args.at_s);
    let (width, height) = args.size;
    let image = yawlab::ui::offscreen::render_app(&mut app, width, height, args.pixels_per_point)?;
    image.write_png(&args.out)?;
    println!("wrote {} ({width}x{height} px, t = {:.3} s)", args.out.display(), app.time_s());
    Ok(())
}
