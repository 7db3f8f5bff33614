//! The side panel: the manoeuvre (picker and values), the vehicle (preset and sliders), the files
//! (scenario and vehicle, open and save), the handling readouts and the display (UI scale, theme).

use egui::{Color32, RichText, Ui};

use super::YawlabApp;
use crate::ui::controls::vehicle_ui;
use crate::ui::manoeuvre::manoeuvre_ui;
use crate::ui::probe::mark;
use crate::ui::readouts::readouts_ui;
use crate::ui::settings::Settings;

impl YawlabApp {
    pub(super) fn side_panel_ui(&mut self, ui: &mut Ui) {
        ui.add_space(4.0);
        ui.heading("yawlab").on_hover_text("The 2-DOF bicycle model of a car, after Kiefer (1996).");
        if let Some(line) = &self.adapter {
            let response = ui
                .add(egui::Label::new(RichText::new(line).small().weak()).truncate())
                .on_hover_text(format!("What draws this window: {line}"));
            mark(ui, "adapter", response.rect);
        }
        self.files_ui(ui);
        self.opened_tire_ui(ui);
        egui::CollapsingHeader::new("manoeuvre").default_open(true).show(ui, |ui| {
            let speed = self.settings.params.speed_mps;
            self.models_and_runs_ui(ui);
            let requests = manoeuvre_ui(ui, &mut self.settings.scenario, speed);
            ui.checkbox(&mut self.restart_on_change, "restart on every change").on_hover_text(
                "Start the run over from rest whenever a value changes. Off: a slider changes the running car, which \
                 carries on from where it is (a new manoeuvre, preset or model choice always restarts).",
            );
            if let Some(name) = requests.shipped {
                match crate::scenario::shipped(name).and_then(Settings::of_scenario) {
                    Ok(settings) => self.load_scenario(settings, &format!("assets/scenarios/{name}.toml")),
                    Err(e) => self.say(format!("scenario not loaded: {e}"), false),
                }
            }
        });
        egui::CollapsingHeader::new("vehicle").default_open(true).show(ui, |ui| {
            let requests = vehicle_ui(ui, &mut self.settings, &mut self.preset_choice);
            if requests.loaded_preset.is_some() {
                self.restart_pending = requests.error.is_none();
                self.file_error = None;
            }
            if let Some(e) = requests.error {
                self.say(e, false);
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
        // Last: set once per room, not per run.
        egui::CollapsingHeader::new("display").default_open(false).show(ui, |ui| {
            crate::ui::display::display_ui(ui, &mut self.display);
        });
    }

    /// Takes a scenario's settings (its car on the sliders, its speed), keeping the time scale and pause,
    /// and starts the run over; the status line says what changed.
    pub(super) fn load_scenario(&mut self, settings: Settings, name: &str) {
        let speed_before = self.settings.params.speed_mps;
        let label = match &settings.scenario.vehicle {
            crate::scenario::VehicleChoice::Preset(p) => p.clone(),
            crate::scenario::VehicleChoice::Inline(_) => format!("(file) {name}"),
        };
        self.settings = Settings { time_scale: self.settings.time_scale, paused: self.settings.paused, ..settings };
        self.preset_choice = label;
        self.restart_pending = true;
        self.file_error = None;
        let speed = crate::model::mps_to_kmh(self.settings.params.speed_mps);
        let speed_note = if (self.settings.params.speed_mps - speed_before).abs() > 1e-9 {
            format!(" (speed set to {speed:.1} km/h)")
        } else {
            String::new()
        };
        self.say(format!("opened {name}: {}{speed_note}", self.settings.scenario.describe()), true);
    }
}
