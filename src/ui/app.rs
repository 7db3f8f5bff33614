//! [`YawlabApp`]: the visualiser's state and its frame. Each frame it drains the backend's samples into
//! the histories, lays out the side panel (controls, readouts), the toolbar, the plots and the top-down
//! view, then turns what changed in the settings into [`Command`]s: a slider reaches the running
//! simulation in the frame it moves; a new input kind, model choice or preset restarts the manoeuvre.
//!
//! The app computes no physics: samples come from the live run, figures from `analysis` (cached by
//! parameters in [`FiguresCache`]), cones from `sim::slalom_cone_line`. Files (screenshots, the run's CSV, the
//! vehicle's TOML) go through [`Files`], which writes them natively and makes them downloads in the browser.

use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};

use egui::{Color32, Key, RichText, Slider, Ui};

use crate::export::labelled_traces_csv;
use crate::model::{Model, ModelKind, ParamError, VehicleParams};
use crate::render::top_down::TopDownResources;
use crate::sim::Divergence;
use crate::sim::live::{Command, LiveRun, LiveStatus, TIME_SCALE_RANGE};

use super::backend::{Backend, SimEvent};
use super::cones::ConeCache;
use super::controls::{input_ui, models_ui, vehicle_ui};
use super::figures::FiguresCache;
use super::files::{FileKind, Files};
use super::history::History;
use super::plots::{PlotState, Series, bode_ui, pole_zero_ui, time_plots_ui};
use super::probe::{FileNote, Probe, ProbeState, mark, take_marks};
use super::readouts::{readouts_ui, stability_text};
use super::settings::{InputKind, InputSettings, Settings};
use super::view::{CarInput, Overlay, ViewState, model_label, top_down_ui, view_options_ui};

/// How the simulated time of a UI-owned run advances.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Clock {
    /// With the frame's time (`egui::InputState::time`): the browser, or a native fallback.
    Wall {
        /// The frame time of the previous frame, s.
        last_s: Option<f64>,
    },
    /// Only when told ([`YawlabApp::run_to`]): screenshots and tests, deterministic.
    Manual,
}

/// The tabs of the plot area.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PlotTab {
    /// Scrolling time plots.
    #[default]
    Time,
    /// Gain and phase against frequency.
    Bode,
    /// Poles and zeros.
    PoleZero,
}

/// Screenshots of the window: requested from eframe, delivered through a channel (a frame or more later),
/// then saved as PNG through [`Files`].
#[derive(Debug)]
struct Screenshots {
    sender: Sender<Arc<egui::ColorImage>>,
    receiver: Receiver<Arc<egui::ColorImage>>,
}

impl Default for Screenshots {
    fn default() -> Self {
        let (sender, receiver) = channel();
        Self { sender, receiver }
    }
}

/// One line naming the wgpu backend and adapter, as the side panel shows it, e.g.
/// `wgpu: Vulkan · llvmpipe (LLVM 15.0.6, 256 bits) · Cpu` or `wgpu: BrowserWebGpu · (no adapter name) · Cpu`.
#[must_use]
pub fn adapter_line(info: &wgpu::AdapterInfo) -> String {
    // In the browser WebGPU only tells wgpu the adapter's description, which Chrome leaves empty for
    // SwiftShader; whether it is a fallback (software) adapter shows as device type Cpu.
    let name = if info.name.trim().is_empty() { "(no adapter name)" } else { info.name.trim() };
    format!("wgpu: {:?} · {name} · {:?}", info.backend, info.device_type)
}

/// The visualiser.
#[derive(Debug)]
pub struct YawlabApp {
    /// What the controls show.
    settings: Settings,
    /// The last settings whose numbers were all finite.
    last_finite: Settings,
    /// What the live run was last told, to send only what changed.
    sent: Settings,
    /// Set when the manoeuvre must start over (new input kind, preset, reset button).
    reset_pending: bool,
    backend: Backend,
    clock: Clock,
    linear: History,
    nonlinear: History,
    generation: Option<u64>,
    status: LiveStatus,
    figures: FiguresCache,
    cones: ConeCache,
    view: ViewState,
    plots: PlotState,
    tab: PlotTab,
    preset_choice: String,
    refused: Option<String>,
    preset_error: Option<String>,
    screenshots: Screenshots,
    files: Files,
    /// The last file action's outcome, shown in the toolbar.
    file_note: Option<FileNote>,
    /// The vehicle file path typed into the side panel (native).
    #[cfg_attr(target_arch = "wasm32", allow(dead_code))]
    vehicle_path: String,
    /// Why the last vehicle file could not be used.
    vehicle_error: Option<String>,
    /// The backend and adapter line ([`adapter_line`]), once known.
    adapter: Option<String>,
    /// What the last frame showed, for test harnesses.
    probe: Probe,
    styled: bool,
    #[cfg(not(target_arch = "wasm32"))]
    stats: Option<super::stats::FrameStats>,
}

impl YawlabApp {
    /// The app eframe starts: the thesis sedan at 100 km/h, running. Registers the top-down view's GPU
    /// resources with eframe's renderer; native builds run the simulation on the `sim` thread, the
    /// browser steps it in the frame.
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        match Self::with_settings(cc, Settings::default()) {
            Ok(app) => app,
            // The thesis sedan is a constant that the tests validate; no user value gets here.
            Err(e) => panic!("the thesis sedan must validate: {e}"),
        }
    }

    /// The browser's app: as [`Self::new`], with the simulation stepped inside the frame callback from the
    /// page's elapsed time (there are no threads in the page). Builds natively too, for comparison.
    #[must_use]
    pub fn new_web(cc: &eframe::CreationContext<'_>) -> Self {
        match Self::with_frame_clock(Settings::default()) {
            Ok(app) => app.attach(cc),
            // As in `new`: a constant, validated by the tests.
            Err(e) => panic!("the thesis sedan must validate: {e}"),
        }
    }

    /// Registers the top-down view's resources with eframe's renderer, styles the context and learns the
    /// adapter.
    fn attach(mut self, cc: &eframe::CreationContext<'_>) -> Self {
        if let Some(render_state) = &cc.wgpu_render_state {
            TopDownResources::register_with_eframe(render_state);
            self.adapter = Some(adapter_line(&render_state.adapter.get_info()));
        } else {
            log::error!("eframe has no wgpu render state: the top-down view will stay empty");
        }
        self
    }

    /// As [`Self::new`] with the given settings.
    ///
    /// # Errors
    /// If the vehicle does not validate or a chosen model cannot be built for it.
    pub fn with_settings(cc: &eframe::CreationContext<'_>, settings: Settings) -> Result<Self, ParamError> {
        let run = live_run(&settings)?;
        #[cfg(not(target_arch = "wasm32"))]
        {
            let ctx = cc.egui_ctx.clone();
            match crate::sim::thread::SimThread::spawn(run.clone(), move || ctx.request_repaint()) {
                Ok(thread) => {
                    let app = Self::from_parts(settings, Backend::Thread(thread), Clock::Wall { last_s: None });
                    return Ok(app.attach(cc));
                }
                Err(e) => log::error!("could not start the simulation thread ({e}); stepping it in the frame instead"),
            }
        }
        Ok(Self::from_parts(settings, Backend::local(run), Clock::Wall { last_s: None }).attach(cc))
    }

    /// An app whose simulation is stepped in its frames, from the frames' time (`egui::InputState::time`),
    /// as the browser runs it; no thread, no eframe. For tests that drive frames themselves.
    ///
    /// # Errors
    /// If the vehicle does not validate or a chosen model cannot be built for it.
    pub fn with_frame_clock(settings: Settings) -> Result<Self, ParamError> {
        let run = live_run(&settings)?;
        Ok(Self::from_parts(settings, Backend::local(run), Clock::Wall { last_s: None }))
    }

    /// An app whose simulation runs only when told ([`Self::run_to`]), with no thread and no clock: the
    /// same inputs give the same frames. For `yawlab screenshot` and tests.
    ///
    /// # Errors
    /// If the vehicle does not validate or a chosen model cannot be built for it.
    pub fn deterministic(settings: Settings) -> Result<Self, ParamError> {
        let run = live_run(&settings)?;
        Ok(Self::from_parts(settings, Backend::local(run), Clock::Manual))
    }

    fn from_parts(settings: Settings, backend: Backend, clock: Clock) -> Self {
        let sent = settings.clone();
        let mut app = Self {
            last_finite: settings.clone(),
            settings,
            sent,
            reset_pending: false,
            backend,
            clock,
            linear: History::default(),
            nonlinear: History::default(),
            generation: None,
            status: LiveStatus::default(),
            figures: FiguresCache::default(),
            cones: ConeCache::default(),
            view: ViewState::default(),
            plots: PlotState::default(),
            tab: PlotTab::default(),
            preset_choice: "thesis-sedan".to_owned(),
            refused: None,
            preset_error: None,
            screenshots: Screenshots::default(),
            files: Files::default(),
            file_note: None,
            vehicle_path: String::new(),
            vehicle_error: None,
            adapter: None,
            probe: Probe::default(),
            styled: false,
            #[cfg(not(target_arch = "wasm32"))]
            stats: super::stats::FrameStats::from_env("yawlab"),
        };
        app.drain();
        app
    }

    /// Runs a UI-owned simulation to simulated time `t_s` in fixed 1 ms steps, and takes its samples.
    pub fn run_to(&mut self, t_s: f64) {
        self.sync_sim();
        self.drain();
        self.backend.run_to(self.time_s(), t_s);
        self.drain();
    }

    /// The current settings.
    #[must_use]
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The live run's status as of the last batch.
    #[must_use]
    pub fn status(&self) -> &LiveStatus {
        &self.status
    }

    /// Simulated time of the run (its own clock: it goes on when one car has diverged).
    #[must_use]
    pub fn time_s(&self) -> f64 {
        self.status.t_s
    }

    /// The history of one model.
    #[must_use]
    pub fn history(&self, kind: ModelKind) -> &History {
        pick(kind, &self.linear, &self.nonlinear)
    }

    /// The top-down view's camera and options.
    #[must_use]
    pub fn view(&self) -> &ViewState {
        &self.view
    }

    /// Mutable view options (tests and the screenshot command set the camera).
    pub fn view_mut(&mut self) -> &mut ViewState {
        &mut self.view
    }

    /// Where the screenshot button and F12 write (default `screenshots/`, relative to the working
    /// directory). Native only: the browser downloads.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn set_screenshot_dir(&mut self, dir: impl Into<std::path::PathBuf>) {
        self.files.set_screenshot_dir(dir.into());
    }

    /// Where the CSV and TOML exports go (default `exports/`, relative to the working directory). Native
    /// only: the browser downloads.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn set_export_dir(&mut self, dir: impl Into<std::path::PathBuf>) {
        self.files.set_export_dir(dir.into());
    }

    /// The vehicle file path shown in the side panel's path field (e.g. from `--vehicle`).
    pub fn set_vehicle_path(&mut self, path: &str) {
        path.clone_into(&mut self.vehicle_path);
    }

    /// The last file action's outcome as shown in the toolbar: the message, and whether it succeeded.
    #[must_use]
    pub fn file_note(&self) -> Option<&FileNote> {
        self.file_note.as_ref()
    }

    /// Why the last vehicle file could not be used, as shown (file, line and reason).
    #[must_use]
    pub fn vehicle_error(&self) -> Option<&str> {
        self.vehicle_error.as_deref()
    }

    /// Shows `info` as the backend and adapter line (eframe's adapter is learnt by itself; the off-screen
    /// renderer says which it used).
    pub fn set_adapter_info(&mut self, info: &wgpu::AdapterInfo) {
        self.adapter = Some(adapter_line(info));
    }

    /// The backend and adapter line shown in the side panel, once known.
    #[must_use]
    pub fn adapter(&self) -> Option<&str> {
        self.adapter.as_deref()
    }

    /// What the last frame showed, and where its named widgets were (see [`super::probe`]).
    #[must_use]
    pub fn probe(&self) -> &Probe {
        &self.probe
    }

    /// The run's history, both models when both run, as CSV: `yawlab simulate --csv`'s columns plus
    /// `model` (`linear`, `nonlinear`), rows grouped by model in time order. The last 20 s are kept.
    #[must_use]
    pub fn history_csv(&self) -> String {
        let kinds = self.sent.models.kinds();
        labelled_traces_csv(kinds.iter().map(|&k| (k.name(), self.history(k).iter())))
    }

    /// Shows a plot tab.
    pub fn set_tab(&mut self, tab: PlotTab) {
        self.tab = tab;
    }

    /// The name in the preset picker.
    pub fn set_preset_label(&mut self, name: &str) {
        name.clone_into(&mut self.preset_choice);
    }

    /// Takes everything the backend produced into the histories.
    fn drain(&mut self) {
        for event in self.backend.drain() {
            match event {
                SimEvent::Batch(batch) => {
                    if self.generation != Some(batch.generation) {
                        self.linear.clear();
                        self.nonlinear.clear();
                        self.generation = Some(batch.generation);
                    }
                    self.linear.extend(&batch.linear);
                    self.nonlinear.extend(&batch.nonlinear);
                    self.status = batch.status;
                }
                SimEvent::Refused(why) => self.refused = Some(why),
            }
        }
    }

    /// Sends the live run what changed in the settings since it was last told.
    fn sync_sim(&mut self) {
        let s = &self.settings;
        let input = s.input_spec();
        // Only a vehicle both chosen models accept goes to the core (the sliders' ranges make sure of it;
        // a vehicle file might not).
        if s.params != self.sent.params || s.models != self.sent.models {
            // Model::new validates the vehicle, and the non-linear model's tire at its loads.
            let vehicle_ok = s.models.kinds().iter().try_for_each(|&k| Model::new(k, &s.params).map(|_| ()));
            if let Err(e) = vehicle_ok {
                self.refused = Some(format!("vehicle not sent: {e}"));
                return;
            }
        }
        let mut commands = Vec::new();
        if s.params != self.sent.params {
            commands.push(Command::SetVehicle(Box::new(s.params.clone())));
        }
        if input != self.sent.input_spec() {
            commands.push(Command::SetInput(input.clone()));
        }
        if s.models != self.sent.models {
            commands.push(Command::SetModels(s.models));
        }
        if s.input.kind != self.sent.input.kind {
            self.reset_pending = true;
        }
        if (s.time_scale - self.sent.time_scale).abs() > f64::EPSILON {
            commands.push(Command::SetTimeScale(s.time_scale));
        }
        if s.paused != self.sent.paused {
            commands.push(Command::SetPaused(s.paused));
        }
        if self.reset_pending {
            commands.push(Command::Reset);
            // The cars start again at the origin: look at them.
            self.view.follow = true;
        }
        if commands.is_empty() {
            return;
        }
        if commands.into_iter().all(|c| self.backend.send(c)) {
            self.sent = s.clone();
            self.reset_pending = false;
            self.refused = None;
        } else {
            self.refused = Some("the simulation thread is not answering; try Reset".to_owned());
        }
    }

    /// The kinds that run, with their divergence.
    fn runs(&self) -> Vec<(ModelKind, Option<Divergence>)> {
        self.sent
            .models
            .kinds()
            .iter()
            .map(|&k| {
                let d = match k {
                    ModelKind::Linear => self.status.linear_divergence,
                    ModelKind::Nonlinear => self.status.nonlinear_divergence,
                };
                (k, d)
            })
            .collect()
    }

    /// The whole frame, inside `ui` (eframe's root ui, or a test harness's). Panels are not filled: the
    /// caller clears the target to [`egui::Visuals::panel_fill`] (eframe does, from
    /// [`eframe::App::clear_color`]).
    pub fn app_ui(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        if !self.styled {
            setup_style(&ctx);
            self.styled = true;
        }
        self.save_screenshots();
        self.take_opened_files();
        if ctx.input(|i| i.key_pressed(Key::F12)) {
            self.request_screenshot(&ctx);
        }
        if let Clock::Wall { last_s } = &mut self.clock {
            let now = ctx.input(|i| i.time);
            let dt = last_s.map_or(0.0, |last| (now - last).max(0.0));
            *last_s = Some(now);
            self.backend.advance(dt);
        }
        self.drain();

        // Panels are not filled: the window is cleared to the panel colour (`clear_color`), so no layer of
        // fill covers the screen. On a software rasteriser that is most of a frame's cost.
        let side = egui::Frame::side_top_panel(ui.style()).fill(Color32::TRANSPARENT);
        egui::Panel::left("controls").resizable(true).default_size(340.0).min_size(280.0).frame(side).show(ui, |ui| {
            egui::ScrollArea::vertical().auto_shrink([false, false]).show(ui, |ui| self.side_panel_ui(ui));
        });
        egui::Panel::top("toolbar").frame(side).show(ui, |ui| self.toolbar_ui(ui));
        let plots_width = (ui.available_width() * 0.48).max(300.0);
        egui::Panel::right("plots").resizable(true).default_size(plots_width).min_size(260.0).frame(side).show(
            ui,
            |ui| {
                self.plots_ui(ui);
                mark(ui, "plots", ui.min_rect());
            },
        );
        let central = egui::Frame::central_panel(ui.style()).inner_margin(4.0).fill(Color32::TRANSPARENT);
        egui::CentralPanel::default().frame(central).show(ui, |ui| {
            self.view_ui(ui);
        });

        // A slider clamps what is typed into its box to its range, but "nan" would pass: keep the last
        // settings that were all finite numbers.
        if self.settings.all_finite() {
            self.settings.clone_into(&mut self.last_finite);
        } else {
            self.settings = self.last_finite.clone();
        }
        self.sync_sim();
        let running = !self.status.paused && self.runs().iter().any(|(_, d)| d.is_none());
        if self.backend.is_local() && matches!(self.clock, Clock::Wall { .. }) && running {
            ctx.request_repaint();
        }
        #[cfg(not(target_arch = "wasm32"))]
        let time_s = self.time_s();
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(stats) = &mut self.stats {
            stats.sim_time(time_s, self.status.time_scale, running);
        }
        self.update_probe(&ctx);
    }

    /// Records what this frame showed ([`Self::probe`]).
    fn update_probe(&mut self, ctx: &egui::Context) {
        let figures = self.figures.get(&self.settings.params);
        let (verdict, stable) = figures.map_or_else(
            || ("the vehicle does not validate".to_owned(), None),
            |f| {
                let (text, stable) = stability_text(f);
                (text, Some(stable))
            },
        );
        let models = self.sent.models.name();
        self.probe = Probe {
            state: ProbeState {
                pass: ctx.cumulative_pass_nr(),
                t_s: self.time_s(),
                paused: self.status.paused,
                speed_kmh: crate::model::mps_to_kmh(self.settings.params.speed_mps),
                preset: self.preset_choice.clone(),
                models: models.to_owned(),
                stable,
                verdict,
                linear_diverged: self.status.linear_divergence.is_some(),
                nonlinear_diverged: self.status.nonlinear_divergence.is_some(),
                adapter: self.adapter.clone().unwrap_or_default(),
                file: self.file_note.clone(),
                vehicle_error: self.vehicle_error.clone(),
                pixels_per_point: ctx.pixels_per_point(),
            },
            widgets: take_marks(ctx),
        };
    }

    /// Takes the vehicle files opened since the last frame: a vehicle that parses and validates replaces
    /// the sliders' one (all of it, speed included) and the run restarts; otherwise the side panel says
    /// why, with the file and line.
    fn take_opened_files(&mut self) {
        for opened in self.files.take_opened() {
            let result = opened.map_err(|e| e.to_string()).and_then(|f| {
                VehicleParams::from_toml_str(&f.text, &f.name).map(|p| (f.name, p)).map_err(|e| e.to_string())
            });
            match result {
                Ok((name, params)) => {
                    self.settings.params = params;
                    self.preset_choice = format!("(file) {name}");
                    self.reset_pending = true;
                    self.vehicle_error = None;
                    self.preset_error = None;
                    self.file_note = Some(FileNote { text: format!("opened {name}"), ok: true });
                }
                Err(why) => {
                    self.file_note = Some(FileNote { text: format!("vehicle not opened: {why}"), ok: false });
                    self.vehicle_error = Some(why);
                }
            }
        }
    }

    fn side_panel_ui(&mut self, ui: &mut Ui) {
        ui.add_space(4.0);
        ui.heading("yawlab").on_hover_text("The 2-DOF bicycle model of a car, after Kiefer (1996).");
        if let Some(line) = &self.adapter {
            let response = ui
                .add(egui::Label::new(RichText::new(line).small().weak()).truncate())
                .on_hover_text(format!("What draws this window: {line}"));
            mark(ui, "adapter", response.rect);
        }
        egui::CollapsingHeader::new("vehicle").default_open(true).show(ui, |ui| {
            let requests = vehicle_ui(ui, &mut self.settings, &mut self.preset_choice);
            if requests.loaded_preset.is_some() {
                self.reset_pending = requests.error.is_none();
                self.vehicle_error = None;
            }
            if requests.loaded_preset.is_some() || requests.error.is_some() {
                self.preset_error = requests.error;
            }
            if let Some(e) = &self.preset_error {
                ui.colored_label(Color32::from_rgb(200, 0, 0), e);
            }
            self.vehicle_file_ui(ui);
        });
        egui::CollapsingHeader::new("manoeuvre").default_open(true).show(ui, |ui| {
            let speed = self.settings.params.speed_mps;
            if input_ui(ui, &mut self.settings.input, speed) {
                let magnitude = if self.settings.input.kind == InputKind::Slalom {
                    self.settings.input.magnitude_deg
                } else {
                    SLALOM_MAGNITUDE_DEG
                };
                self.settings.input = InputSettings::slalom(magnitude);
                self.settings.params.speed_mps = crate::model::kmh_to_mps(SLALOM_SPEED_KMH);
                self.reset_pending = true;
            }
        });
        egui::CollapsingHeader::new("handling").default_open(true).show(ui, |ui| {
            match self.figures.get(&self.settings.params) {
                Some(figures) => readouts_ui(ui, figures),
                None => {
                    ui.colored_label(Color32::from_rgb(200, 0, 0), "the vehicle does not validate");
                }
            }
            mark(ui, "readouts", ui.min_rect());
        });
    }

    /// Save the vehicle as TOML; open one (a typed path natively, the browser's file chooser on the web).
    fn vehicle_file_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            let save = ui.button("save TOML").on_hover_text(if cfg!(target_arch = "wasm32") {
                "Download the vehicle on the sliders as a TOML file (speed included)."
            } else {
                "Write the vehicle on the sliders to exports/vehicle-<n>.toml (speed included)."
            });
            mark(ui, "save_vehicle", save.rect);
            if save.clicked() {
                let text = self.settings.params.to_toml_string();
                self.save_file(FileKind::VehicleToml, text.as_bytes());
            }
            #[cfg(target_arch = "wasm32")]
            {
                let open = ui
                    .button("open TOML…")
                    .on_hover_text("Open a vehicle TOML file (see assets/vehicles/); it replaces every value, speed included, and the run restarts.");
                mark(ui, "open_vehicle", open.rect);
                if open.clicked()
                    && let Err(e) = self.files.choose_vehicle(ui.ctx())
                {
                    self.file_note = Some(FileNote { text: format!("cannot open a file: {e}"), ok: false });
                }
            }
            #[cfg(not(target_arch = "wasm32"))]
            {
                let field = ui.add(
                    egui::TextEdit::singleline(&mut self.vehicle_path)
                        .hint_text("vehicle.toml")
                        .desired_width(110.0),
                );
                field.clone().on_hover_text("Path of a vehicle TOML file, relative to where yawlab was started.");
                let entered = field.lost_focus() && ui.input(|i| i.key_pressed(Key::Enter));
                let open = ui
                    .button("open")
                    .on_hover_text("Open the vehicle TOML file at the path; it replaces every value, speed included, and the run restarts.");
                mark(ui, "open_vehicle", open.rect);
                if open.clicked() || entered {
                    self.files.open_path(&self.vehicle_path);
                }
            }
        });
        if let Some(e) = &self.vehicle_error {
            ui.colored_label(Color32::from_rgb(200, 0, 0), e);
        }
    }

    /// Saves `bytes` as a file of `kind` and notes the outcome for the toolbar.
    fn save_file(&mut self, kind: FileKind, bytes: &[u8]) {
        self.file_note = Some(match self.files.save(kind, bytes) {
            Ok(place) => FileNote { text: format!("saved {place}"), ok: true },
            Err(e) => FileNote { text: format!("not saved: {e}"), ok: false },
        });
    }

    fn toolbar_ui(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            let paused = self.settings.paused;
            if ui
                .button(if paused { "run" } else { "pause" })
                .on_hover_text("Pause or run the simulation (space).")
                .clicked()
                || (ui.input(|i| i.key_pressed(Key::Space)) && ui.memory(|m| m.focused().is_none()))
            {
                self.settings.paused = !paused;
            }
            for (label, steps, help) in [
                ("+1 ms", 1, "Pause and advance one 1 ms step."),
                ("+0.1 s", 100, "Pause and advance 100 steps of 1 ms."),
            ] {
                if ui.button(label).on_hover_text(help).clicked() {
                    self.settings.paused = true;
                    self.sync_sim();
                    self.backend.send(Command::Step(steps));
                }
            }
            if ui.button("reset").on_hover_text("Back to rest at the origin, t = 0, same settings.").clicked() {
                self.reset_pending = true;
            }
            ui.add(
                Slider::new(&mut self.settings.time_scale, TIME_SCALE_RANGE.0..=TIME_SCALE_RANGE.1)
                    .logarithmic(true)
                    .text("time scale")
                    .suffix("×")
                    .fixed_decimals(2)
                    .custom_parser(super::controls::finite_number),
            )
            .on_hover_text("Simulated seconds per wall-clock second.");
            ui.label(RichText::new(format!("t = {:.3} s", self.time_s())).monospace())
                .on_hover_text("Simulated time since the last reset.");
            ui.separator();
            models_ui(ui, &mut self.settings.models);
            ui.separator();
            let shot_help = if cfg!(target_arch = "wasm32") {
                "Download a PNG of the page's canvas (F12)."
            } else {
                "Save a PNG of the window in screenshots/ (F12)."
            };
            let shot = ui.button("screenshot").on_hover_text(shot_help);
            mark(ui, "screenshot", shot.rect);
            if shot.clicked() {
                self.request_screenshot(ui.ctx());
            }
        });
        for (kind, divergence) in self.runs() {
            if let Some(d) = divergence {
                ui.horizontal_wrapped(|ui| {
                    ui.colored_label(Color32::from_rgb(200, 0, 0), format!("{} car: {d}", model_label(kind)));
                    if ui.button("reset").on_hover_text("Start the manoeuvre over from rest.").clicked() {
                        self.reset_pending = true;
                    }
                });
            }
        }
        if let Some(why) = &self.refused {
            ui.colored_label(Color32::from_rgb(200, 0, 0), format!("refused: {why}"));
        }
        if let Some(note) = &self.file_note {
            let colour = if note.ok { Color32::from_rgb(0, 110, 40) } else { Color32::from_rgb(200, 0, 0) };
            ui.colored_label(colour, &note.text);
        }
    }

    /// The CSV button: the run's history as `yawlab simulate --csv` writes a run, plus the model.
    fn export_csv_ui(&mut self, ui: &mut Ui) {
        let place = if cfg!(target_arch = "wasm32") {
            "Download the run's last 20 s as CSV"
        } else {
            "Write the run's last 20 s to exports/yawlab-run-<n>.csv"
        };
        let csv = ui.button("CSV").on_hover_text(format!(
            "{place}, both models when both run: the columns of `yawlab simulate --csv` (t_s, steer_deg, v_mps, \
             r_radps, beta_deg, alpha_f_deg, alpha_r_deg, fy_f_n, fy_r_n, ay_g, x_m, y_m, psi_deg), then model."
        ));
        mark(ui, "export_csv", csv.rect);
        if csv.clicked() {
            let text = self.history_csv();
            self.save_file(FileKind::RunCsv, text.as_bytes());
        }
    }

    fn plots_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.selectable_value(&mut self.tab, PlotTab::Time, "time plots")
                .on_hover_text("The live run's last seconds, both models overlaid when both run.");
            ui.selectable_value(&mut self.tab, PlotTab::Bode, "Bode")
                .on_hover_text("Gain and phase of the linear model's transfer functions at the current speed.");
            ui.selectable_value(&mut self.tab, PlotTab::PoleZero, "poles & zeros")
                .on_hover_text("Poles and zeros of the linear model at the current speed.");
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| self.export_csv_ui(ui));
        });
        ui.separator();
        match self.tab {
            PlotTab::Time => {
                let (linear, nonlinear) = (&self.linear, &self.nonlinear);
                let series: Vec<Series<'_>> = self
                    .sent
                    .models
                    .kinds()
                    .iter()
                    .map(|&kind| Series { kind, history: pick(kind, linear, nonlinear) })
                    .collect();
                time_plots_ui(ui, &mut self.plots, &series, self.status.t_s);
            }
            PlotTab::Bode => {
                let sine = self.sent.input_spec().sine_frequency_hz();
                if let Some(figures) = self.figures.get(&self.settings.params) {
                    bode_ui(ui, &mut self.plots, figures, sine);
                }
            }
            PlotTab::PoleZero => {
                if let Some(figures) = self.figures.get(&self.settings.params) {
                    pole_zero_ui(ui, &mut self.plots, figures);
                }
            }
        }
    }

    fn view_ui(&mut self, ui: &mut Ui) {
        view_options_ui(ui, &mut self.view);
        let runs = self.runs();
        let cars: Vec<CarInput<'_>> = runs
            .iter()
            .map(|&(kind, d)| CarInput {
                kind,
                history: pick(kind, &self.linear, &self.nonlinear),
                stopped: d.is_some(),
            })
            .collect();
        let mut cones = Vec::new();
        if self.settings.input.kind == InputKind::Slalom
            && let Some(steer) = self.settings.input.steer(self.sent.params.speed_mps)
        {
            let kind = self.sent.models.kinds().first().copied().unwrap_or(ModelKind::Linear);
            let near = super::view::follow_point_m(&cars).unwrap_or([0.0, 0.0]);
            let reach_m = 4000.0 * self.view.camera.metres_per_px;
            cones =
                self.cones.cones(&self.sent.params, kind, &steer, self.settings.input.cone_spacing_m, near, reach_m);
        }
        let overlay = Overlay {
            warnings: runs.iter().filter_map(|(k, d)| d.map(|d| format!("{} car: {d}", model_label(*k)))).collect(),
            models: runs.iter().map(|(k, _)| *k).collect(),
        };
        let params = self.sent.params.clone();
        let rect = top_down_ui(ui, &mut self.view, &params, &cars, &cones, &overlay);
        mark(ui, "view", rect);
        // Where each car's centre of gravity is drawn, for tests that look for its body colour there.
        for car in &cars {
            if let Some(s) = car.history.latest() {
                let p = crate::render::top_down::world_to_screen_px(&self.view.drawn_camera, rect, [s.x_m, s.y_m]);
                if rect.contains(p) {
                    mark(ui, format!("car:{}", car.kind.name()), egui::Rect::from_min_size(p, egui::Vec2::ZERO));
                }
            }
        }
    }

    fn request_screenshot(&mut self, ctx: &egui::Context) {
        let sender = self.screenshots.sender.clone();
        let repaint = ctx.clone();
        ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(egui::ScreenshotCallback::new(move |image| {
            let _ = sender.send(image);
            repaint.request_repaint();
        })));
    }

    fn save_screenshots(&mut self) {
        while let Ok(image) = self.screenshots.receiver.try_recv() {
            match screenshot_png(&image) {
                Ok(png) => self.save_file(FileKind::Screenshot, &png),
                Err(e) => self.file_note = Some(FileNote { text: format!("screenshot not saved: {e}"), ok: false }),
            }
        }
    }
}

/// One model's history of the two.
fn pick<'a>(kind: ModelKind, linear: &'a History, nonlinear: &'a History) -> &'a History {
    match kind {
        ModelKind::Linear => linear,
        ModelKind::Nonlinear => nonlinear,
    }
}

/// The slalom preset's speed, km/h. The weave through cones `s` apart is about δ0·s²/(π²·L) whatever
/// the speed (at low frequency), while the lateral acceleration it takes grows with V²: at 40 km/h the
/// steer frequency is 0.31 Hz and the preset's weave takes 0.53 g, where the linear model still holds.
pub const SLALOM_SPEED_KMH: f64 = 40.0;

/// The slalom preset's steer magnitude, degrees: ±1.4 m of weave for the thesis sedan through 18 m
/// cones, so its 1.85 m wide body clears each 0.18 m cone by about 0.3 m.
pub const SLALOM_MAGNITUDE_DEG: f64 = 6.0;

/// The live run for some settings, at their time scale and pause state.
fn live_run(settings: &Settings) -> Result<LiveRun, ParamError> {
    let mut run = LiveRun::new(settings.params.clone(), settings.input_spec(), settings.models)?;
    run.apply(Command::SetTimeScale(settings.time_scale))?;
    run.apply(Command::SetPaused(settings.paused))?;
    Ok(run)
}

/// A window screenshot as PNG bytes.
fn screenshot_png(image: &egui::ColorImage) -> Result<Vec<u8>, crate::render::RenderError> {
    let [w, h] = image.size;
    let pixels = image.pixels.iter().flat_map(Color32::to_srgba_unmultiplied).collect();
    #[allow(clippy::cast_possible_truncation)]
    let rgba = crate::render::offscreen::RgbaImage { width: w as u32, height: h as u32, pixels };
    rgba.to_png()
}

/// The visualiser's look: the light theme (the ground of the view is light). Applied in the first frame.
pub fn setup_style(ctx: &egui::Context) {
    ctx.set_theme(egui::Theme::Light);
}

impl eframe::App for YawlabApp {
    fn ui(&mut self, ui: &mut Ui, frame: &mut eframe::Frame) {
        #[cfg(not(target_arch = "wasm32"))]
        let start = std::time::Instant::now();
        if self.adapter.is_none()
            && let Some(render_state) = frame.wgpu_render_state()
        {
            self.adapter = Some(adapter_line(&render_state.adapter.get_info()));
        }
        self.app_ui(ui);
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(stats) = &mut self.stats {
            stats.frame(start.elapsed(), frame.info().cpu_usage);
        }
    }

    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }
}
