//! Browser entry point (wasm32 only; `lib.rs` declares it
//! `#[cfg(all(target_arch = "wasm32", feature = "gui"))] mod web;`).
//!
//! Owns only the glue between the page and eframe: finding the canvas, choosing the wgpu backends,
//! starting `eframe::WebRunner` on [`crate::ui::YawlabApp::new_web`] (the simulation stepped in the frame
//! callback), and reporting what the browser gave and what the app shows. It owns no app state and no UI,
//! and builds nothing natively.
//!
//! `index.html` loads the wasm-bindgen output and does
//! `await new WebHandle().start("yawlab_canvas", backend)`, where `backend` is `null`/`"auto"`
//! (WebGPU where the browser offers an adapter, else WebGL2), `"webgpu"` or `"webgl"`.
//!
//! Besides starting eframe, it publishes what the page's tests read, as attributes of the canvas:
//! - `data-wgpu-backend`, `data-wgpu-adapter`: what wgpu really got (from the adapter's `get_info()`),
//! - `data-first-frame-ms`: `performance.now()` just after the first frame was painted,
//! - `data-app-state`: JSON of [`crate::ui::probe::ProbeState`] (time, speed, preset, the stability
//!   verdict, the backend line the UI shows, the last file message), after every frame it changed,
//! - `data-widget-rects`: JSON of the named widgets' rects, `{"speed": [x, y, w, h], ...}` in egui points
//!   from the canvas' top left (CSS pixels at zoom 1), after every frame they moved.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// The id of the `<canvas>` in `index.html`.
pub const CANVAS_ID: &str = "yawlab_canvas";

/// What JavaScript holds on to while the app runs.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
}

#[wasm_bindgen]
impl WebHandle {
    /// Installs the console logger and eframe's panic handler.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Self {
        // A second WebHandle would find the logger set already; that is fine.
        let _ = eframe::WebLogger::init(log::LevelFilter::Info);
        Self { runner: eframe::WebRunner::new() }
    }

    /// Starts the app on the canvas `canvas_id` (default `yawlab_canvas`).
    /// `backend`: `None`/`"auto"`, `"webgpu"` or `"webgl"`.
    pub async fn start(&self, canvas_id: Option<String>, backend: Option<String>) -> Result<(), JsValue> {
        let canvas_id = canvas_id.unwrap_or_else(|| CANVAS_ID.to_owned());
        let canvas = find_canvas(&canvas_id)?;

        let mut web_options = eframe::WebOptions::default();
        let backends = match backend.as_deref() {
            None | Some("" | "auto") => None,
            Some("webgpu") => Some(wgpu::Backends::BROWSER_WEBGPU),
            Some("webgl" | "gl") => Some(wgpu::Backends::GL),
            Some(other) => {
                return Err(JsValue::from_str(&format!("unknown backend {other:?}: use auto, webgpu or webgl")));
            }
        };
        if let (Some(backends), egui_wgpu::WgpuSetup::CreateNew(create_new)) =
            (backends, &mut web_options.wgpu_options.wgpu_setup)
        {
            create_new.instance_descriptor.backends = backends;
        }

        let marked_canvas = canvas.clone();
        let id_for_marker = canvas_id.clone();
        self.runner
            .start(
                canvas,
                web_options,
                Box::new(move |cc| {
                    publish_adapter(&marked_canvas, cc);
                    mark_first_frame(cc, id_for_marker);
                    Ok(Box::new(PublishingApp::new(crate::ui::YawlabApp::new_web(cc), marked_canvas)))
                }),
            )
            .await
    }

    /// Stops the app and removes its event handlers.
    pub fn destroy(&self) {
        self.runner.destroy();
    }

    /// Has the app panicked? (eframe's panic handler has logged it to the console then.)
    pub fn has_panicked(&self) -> bool {
        self.runner.has_panicked()
    }

    /// The panic message, if the app panicked.
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }
}

fn find_canvas(id: &str) -> Result<web_sys::HtmlCanvasElement, JsValue> {
    let document =
        web_sys::window().and_then(|w| w.document()).ok_or_else(|| JsValue::from_str("no window.document"))?;
    document
        .get_element_by_id(id)
        .ok_or_else(|| JsValue::from_str(&format!("no element with id {id:?}")))?
        .dyn_into::<web_sys::HtmlCanvasElement>()
        .map_err(|_| JsValue::from_str(&format!("element {id:?} is not a <canvas>")))
}

/// Logs the adapter eframe's wgpu painter got and writes it onto the canvas for tests.
fn publish_adapter(canvas: &web_sys::HtmlCanvasElement, cc: &eframe::CreationContext<'_>) {
    let (backend, adapter) = match cc.wgpu_render_state.as_ref() {
        Some(rs) => {
            let info = rs.adapter.get_info();
            // On WebGPU wgpu only learns the browser's GPUAdapterInfo.description (empty for
            // Chrome's SwiftShader) and whether it is a fallback adapter (device_type Cpu).
            let name = if info.name.is_empty() { "(no description from the browser)" } else { info.name.as_str() };
            (
                format!("{:?}", info.backend),
                format!("{name} | {:?} | {} {}", info.device_type, info.driver, info.driver_info),
            )
        }
        None => ("none".to_owned(), String::new()),
    };
    log::info!("wgpu backend: {backend}; adapter: {adapter}");
    let _ = canvas.set_attribute("data-wgpu-backend", &backend);
    let _ = canvas.set_attribute("data-wgpu-adapter", &adapter);
}

/// Stamps `data-first-frame-ms` once, in a task queued at the end of the first egui pass, i.e.
/// after eframe has painted and submitted that frame in the same animation-frame callback.
fn mark_first_frame(cc: &eframe::CreationContext<'_>, canvas_id: String) {
    let done = Arc::new(AtomicBool::new(false));
    cc.egui_ctx.on_end_pass(
        "yawlab_first_frame",
        Arc::new(move |_ui| {
            if done.swap(true, Ordering::Relaxed) {
                return;
            }
            let id = canvas_id.clone();
            let stamp = Closure::once_into_js(move || {
                let Some(window) = web_sys::window() else {
                    return;
                };
                let now = window.performance().map_or(f64::NAN, |p| p.now());
                if let Some(el) = window.document().and_then(|d| d.get_element_by_id(&id)) {
                    let _ = el.set_attribute("data-first-frame-ms", &format!("{now:.1}"));
                }
            });
            if let Some(window) = web_sys::window() {
                let _ = window.set_timeout_with_callback_and_timeout_and_arguments_0(stamp.unchecked_ref(), 0);
            }
        }),
    );
}

/// The app, and after each of its frames what it showed, written onto the canvas for the page's tests
/// (only when it changed, so a still frame costs a string comparison).
struct PublishingApp {
    app: crate::ui::YawlabApp,
    canvas: web_sys::HtmlCanvasElement,
    state_json: String,
    rects_json: String,
}

impl PublishingApp {
    fn new(app: crate::ui::YawlabApp, canvas: web_sys::HtmlCanvasElement) -> Self {
        Self { app, canvas, state_json: String::new(), rects_json: String::new() }
    }

    fn publish(&mut self) {
        let probe = self.app.probe();
        for (attribute, json, last) in [
            ("data-app-state", serde_json::to_string(&probe.state), &mut self.state_json),
            ("data-widget-rects", serde_json::to_string(&probe.widgets), &mut self.rects_json),
        ] {
            match json {
                Ok(json) if json != *last => {
                    let _ = self.canvas.set_attribute(attribute, &json);
                    *last = json;
                }
                Ok(_) => {}
                Err(e) => log::warn!("{attribute} not published: {e}"),
            }
        }
    }
}

impl eframe::App for PublishingApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.app.ui(ui, frame);
        self.publish();
    }

    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        self.app.clear_color(visuals)
    }

    /// The display settings, to the page's local storage (this wrapper once left it out, so the page
    /// remembered nothing; `web/test.mjs` checks it now).
    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.app.save(storage);
    }

    /// eframe saves on this timer and when the canvas loses focus only (eframe 0.37 listens for
    /// "onbeforeunload", an event name that never fires), so at its 30 s a setting changed just before
    /// the tab closes would be lost: the page saves every second, a few dozen bytes to local storage.
    fn auto_save_interval(&self) -> std::time::Duration {
        std::time::Duration::from_secs(1)
    }
}
