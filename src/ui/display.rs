//! How the visualiser looks, for a desk or a lecture hall: the UI scale (text, widgets and plot labels
//! together; Ctrl + / Ctrl − / Ctrl 0 change it, as does the setting) and the theme (the standard light
//! one, or a high-contrast one with black text, stronger lines and plot lines twice as thick, for a
//! projector). Remembered between runs through eframe's storage (a file natively, the page's local storage
//! in the browser), as a line of JSON: the page is built without eframe's `persistence` (RON and the serde
//! code for egui's own memory, ~0.4 MiB of the bundle), and one format serves both.

use serde::{Deserialize, Serialize};

/// The themes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Theme {
    /// egui's light theme (the view's ground is light).
    #[default]
    Standard,
    /// Black text, darker widget outlines and plot lines twice as thick: readable from the back of a room.
    HighContrast,
}

impl Theme {
    /// A label for people.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Standard => "standard",
            Self::HighContrast => "high contrast",
        }
    }

    /// The factor plot lines are drawn thicker by.
    #[must_use]
    pub fn line_scale(self) -> f32 {
        match self {
            Self::Standard => 1.0,
            Self::HighContrast => 2.0,
        }
    }
}

/// The UI scales offered, as egui zoom factors.
pub const UI_SCALE_RANGE: (f32, f32) = (0.5, 3.0);

/// The key eframe stores [`Display`] under.
pub const STORAGE_KEY: &str = "yawlab_display";

/// The look, as remembered.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Display {
    /// egui's zoom factor: 1 is 100 %.
    pub ui_scale: f32,
    /// The theme.
    pub theme: Theme,
}

impl Default for Display {
    fn default() -> Self {
        Self { ui_scale: 1.0, theme: Theme::Standard }
    }
}

impl Display {
    /// This look with its scale brought into [`UI_SCALE_RANGE`] (a stored value may be anything).
    #[must_use]
    pub fn sanitized(self) -> Self {
        let s = if self.ui_scale.is_finite() { self.ui_scale.clamp(UI_SCALE_RANGE.0, UI_SCALE_RANGE.1) } else { 1.0 };
        Self { ui_scale: s, ..self }
    }

    /// Applies the theme's visuals to `ctx` (the scale is egui's zoom factor, set by the caller when it
    /// changes, so Ctrl + and Ctrl − keep working).
    pub fn apply_theme(&self, ctx: &egui::Context) {
        ctx.set_theme(egui::Theme::Light);
        let mut visuals = egui::Visuals::light();
        if self.theme == Theme::HighContrast {
            let ink = egui::Color32::BLACK;
            visuals.override_text_color = Some(ink);
            visuals.widgets.noninteractive.fg_stroke = egui::Stroke::new(1.5, ink);
            visuals.widgets.noninteractive.bg_stroke = egui::Stroke::new(1.5, egui::Color32::from_gray(60));
            for w in [&mut visuals.widgets.inactive, &mut visuals.widgets.hovered, &mut visuals.widgets.active] {
                w.fg_stroke = egui::Stroke::new(2.0, ink);
                w.bg_stroke = egui::Stroke::new(1.5, egui::Color32::from_gray(40));
            }
            visuals.selection.stroke = egui::Stroke::new(2.0, ink);
            visuals.weak_text_color = Some(egui::Color32::from_gray(45));
        }
        ctx.set_visuals_of(egui::Theme::Light, visuals);
    }
}

impl Display {
    /// What `storage` remembers, brought into range; `None` if it remembers nothing (or nothing readable,
    /// such as the RON an earlier yawlab wrote: the look then starts at its default once).
    #[must_use]
    pub fn load(storage: &dyn eframe::Storage) -> Option<Self> {
        let text = storage.get_string(STORAGE_KEY)?;
        serde_json::from_str::<Self>(&text).ok().map(Self::sanitized)
    }

    /// Remembers this look in `storage`.
    pub fn store(&self, storage: &mut dyn eframe::Storage) {
        // Two plain fields: serialising them cannot fail (a non-finite scale would be written as null,
        // which `load` reads as nothing remembered).
        if let Ok(text) = serde_json::to_string(self) {
            storage.set_string(STORAGE_KEY, text);
        }
    }
}

/// The display settings' row: scale and theme.
pub fn display_ui(ui: &mut egui::Ui, display: &mut Display) {
    ui.horizontal_wrapped(|ui| {
        let mut percent = display.ui_scale * 100.0;
        let response = ui
            .add(
                egui::Slider::new(&mut percent, UI_SCALE_RANGE.0 * 100.0..=UI_SCALE_RANGE.1 * 100.0)
                    .suffix(" %")
                    .fixed_decimals(0)
                    .text("UI scale")
                    .update_while_editing(false),
            )
            .on_hover_text("Text, widgets and plot labels together (also Ctrl + / Ctrl − / Ctrl 0).");
        super::probe::mark(ui, "ui_scale", response.rect);
        if response.changed() {
            display.ui_scale = percent / 100.0;
        }
        egui::ComboBox::from_id_salt("theme")
            .selected_text(display.theme.label())
            .show_ui(ui, |ui| {
                for theme in [Theme::Standard, Theme::HighContrast] {
                    ui.selectable_value(&mut display.theme, theme, theme.label());
                }
            })
            .response
            .on_hover_text(
                "High contrast: black text, stronger outlines, plot lines twice as thick — for a projector.",
            );
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// eframe's storage as a map, as its file and the browser's local storage are.
    #[derive(Default)]
    struct Memory(std::collections::HashMap<String, String>);

    impl eframe::Storage for Memory {
        fn get_string(&self, key: &str) -> Option<String> {
            self.0.get(key).cloned()
        }
        fn set_string(&mut self, key: &str, value: String) {
            self.0.insert(key.to_owned(), value);
        }
        fn remove_string(&mut self, key: &str) {
            self.0.remove(key);
        }
        fn flush(&mut self) {}
    }

    #[test]
    fn the_look_is_remembered_and_a_bad_memory_is_brought_into_range() {
        let mut storage = Memory::default();
        assert_eq!(Display::load(&storage), None);
        let look = Display { ui_scale: 1.5, theme: Theme::HighContrast };
        look.store(&mut storage);
        assert_eq!(Display::load(&storage), Some(look));
        // A file edited by hand: a scale past the range is clamped, one left out is 100 %.
        storage.set_string_raw(r#"{"ui_scale": 40.0, "theme": "standard"}"#);
        assert_eq!(Display::load(&storage).map(|d| d.ui_scale), Some(UI_SCALE_RANGE.1));
        storage.set_string_raw(r#"{"theme": "high-contrast"}"#);
        assert_eq!(Display::load(&storage), Some(Display { ui_scale: 1.0, theme: Theme::HighContrast }));
        // What an earlier yawlab wrote (RON), and what no one wrote: nothing remembered.
        storage.set_string_raw("(ui_scale: 1.5, theme: high-contrast)");
        assert_eq!(Display::load(&storage), None);
        storage.set_string_raw("not json at all");
        assert_eq!(Display::load(&storage), None);
        // A non-finite scale cannot be stored as a number: it is stored as nothing readable.
        Display { ui_scale: f32::INFINITY, theme: Theme::Standard }.store(&mut storage);
        assert_eq!(Display::load(&storage), None);
    }

    impl Memory {
        fn set_string_raw(&mut self, value: &str) {
            self.0.insert(STORAGE_KEY.to_owned(), value.to_owned());
        }
    }
}
