//! The visualiser's files, with a native half and a browser half behind one interface, so the app never
//! asks where it runs:
//!
//! - [`Files::save`] takes bytes and a [`FileKind`]. Natively it writes `<dir>/<stem>-<n>.<ext>` (the first
//!   free n) relative to the working directory: `screenshots/` for PNGs, `exports/` for the run's CSV and
//!   the vehicle's TOML. In the browser it offers the same kind of name as a download (a Blob URL clicked
//!   through an `<a download>`).
//! - Opening a vehicle TOML: natively [`Files::open_path`] reads a path typed into the UI; in the browser
//!   [`Files::choose_vehicle`] opens the file chooser of a hidden `<input type=file>` and the file arrives
//!   later, once the browser has read it. Either way it comes out of [`Files::take_opened`] as its name
//!   and text, so the app handles an opened file in one place.
//!
//! Owns no app state and parses nothing: encoding the PNG, writing the CSV and TOML text and turning TOML
//! into a vehicle belong to the app (with `export` and `model`).

use std::sync::mpsc::{Receiver, Sender, channel};

/// The largest vehicle file opened, bytes (a vehicle is under 1 kB; this only stops a wrong pick).
pub const MAX_VEHICLE_FILE_BYTES: u64 = 1 << 20;

/// The `id` of the hidden file input the browser build adds to the page.
pub const VEHICLE_INPUT_ID: &str = "yawlab_vehicle_file";

/// What is being saved: decides the name, the directory (natively) and the MIME type (in the browser).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    /// A PNG of the window: `yawlab-<n>.png`, in `screenshots/`.
    Screenshot,
    /// The run's history as CSV: `yawlab-run-<n>.csv`, in `exports/`.
    RunCsv,
    /// The vehicle as TOML: `vehicle-<n>.toml`, in `exports/`.
    VehicleToml,
    /// The whole scenario (car, manoeuvre, models) as TOML: `scenario-<n>.toml`, in `exports/`.
    ScenarioToml,
    /// A recording of the window: `yawlab-run-<n>.gif`, in `screenshots/`.
    Recording,
}

impl FileKind {
    fn stem(self) -> &'static str {
        match self {
            Self::Screenshot => "yawlab",
            Self::RunCsv => "yawlab-run",
            Self::VehicleToml => "vehicle",
            Self::ScenarioToml => "scenario",
            Self::Recording => "yawlab-run",
        }
    }

    fn extension(self) -> &'static str {
        match self {
            Self::Screenshot => "png",
            Self::RunCsv => "csv",
            Self::VehicleToml | Self::ScenarioToml => "toml",
            Self::Recording => "gif",
        }
    }

    /// The MIME type a browser download is given.
    #[must_use]
    pub fn mime(self) -> &'static str {
        match self {
            Self::Screenshot => "image/png",
            Self::RunCsv => "text/csv",
            Self::VehicleToml | Self::ScenarioToml => "application/toml",
            Self::Recording => "image/gif",
        }
    }

    fn file_name(self, n: u32) -> String {
        format!("{}-{n}.{}", self.stem(), self.extension())
    }
}

/// A file that was opened: the name it was opened by (the typed path, or the browser's file name) and
/// its text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OpenedFile {
    /// The path as typed (native) or the file's name (browser).
    pub name: String,
    /// The whole file, as UTF-8.
    pub text: String,
}

/// What went wrong with a file. The OS or browser reason is part of the message once.
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// A directory could not be created.
    #[error("cannot create {}: {reason}", dir.display())]
    CreateDir {
        /// The directory.
        dir: std::path::PathBuf,
        /// The OS error.
        reason: std::io::Error,
    },
    /// Every numbered name is taken.
    #[error("{} already holds {MAX_NUMBERED} files named {}-<n>.{}", dir.display(), kind.stem(), kind.extension())]
    NoFreeName {
        /// The directory.
        dir: std::path::PathBuf,
        /// What was being saved.
        kind: FileKind,
    },
    /// A file could not be written.
    #[error("cannot write {}: {reason}", path.display())]
    Write {
        /// The file.
        path: std::path::PathBuf,
        /// The OS error.
        reason: std::io::Error,
    },
    /// A file could not be read.
    #[error("cannot read {name}: {reason}")]
    Read {
        /// The file, as the user named it.
        name: String,
        /// The OS or browser reason.
        reason: String,
    },
    /// A file is larger than a vehicle file can be.
    #[error("{name} is {bytes} bytes; a vehicle file is at most {MAX_VEHICLE_FILE_BYTES}")]
    TooLarge {
        /// The file, as the user named it.
        name: String,
        /// Its size, bytes.
        bytes: u64,
    },
    /// No path was typed.
    #[error("type the path of a vehicle TOML file first")]
    NoPath,
    /// The browser refused a step of a download or upload.
    #[error("the browser could not {action}: {message}")]
    Browser {
        /// What was being done.
        action: &'static str,
        /// The browser's message.
        message: String,
    },
}

/// Numbered names tried per directory before giving up.
pub const MAX_NUMBERED: u32 = 100_000;

/// Saves and opens the visualiser's files; see the module docs.
#[derive(Debug)]
pub struct Files {
    #[cfg(not(target_arch = "wasm32"))]
    screenshot_dir: std::path::PathBuf,
    #[cfg(not(target_arch = "wasm32"))]
    export_dir: std::path::PathBuf,
    /// Numbers of the next download per kind (the browser picks its own directory).
    #[cfg(target_arch = "wasm32")]
    next_number: [u32; 5],
    #[cfg(target_arch = "wasm32")]
    chooser: Option<web::Chooser>,
    opened_tx: Sender<Result<OpenedFile, FileError>>,
    opened_rx: Receiver<Result<OpenedFile, FileError>>,
}

impl Default for Files {
    fn default() -> Self {
        let (opened_tx, opened_rx) = channel();
        Self {
            #[cfg(not(target_arch = "wasm32"))]
            screenshot_dir: std::path::PathBuf::from("screenshots"),
            #[cfg(not(target_arch = "wasm32"))]
            export_dir: std::path::PathBuf::from("exports"),
            #[cfg(target_arch = "wasm32")]
            next_number: [1; 5],
            #[cfg(target_arch = "wasm32")]
            chooser: None,
            opened_tx,
            opened_rx,
        }
    }
}

impl Files {
    /// Everything opened since the last call (a browser upload arrives some frames after the choice).
    pub fn take_opened(&self) -> Vec<Result<OpenedFile, FileError>> {
        self.opened_rx.try_iter().collect()
    }

    /// Where screenshots go (default `screenshots/`).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn set_screenshot_dir(&mut self, dir: std::path::PathBuf) {
        self.screenshot_dir = dir;
    }

    /// Where the CSV and TOML exports go (default `exports/`).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn set_export_dir(&mut self, dir: std::path::PathBuf) {
        self.export_dir = dir;
    }

    /// Saves `bytes` as a new file of `kind`, and says where it went, for people: the full path, or the
    /// name of the browser download.
    ///
    /// # Errors
    /// The directory or file cannot be created or written (native), or the browser refused the download.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn save(&mut self, kind: FileKind, bytes: &[u8]) -> Result<String, FileError> {
        let dir = match kind {
            FileKind::Screenshot | FileKind::Recording => &self.screenshot_dir,
            FileKind::RunCsv | FileKind::VehicleToml | FileKind::ScenarioToml => &self.export_dir,
        };
        std::fs::create_dir_all(dir).map_err(|reason| FileError::CreateDir { dir: dir.clone(), reason })?;
        for n in 1..=MAX_NUMBERED {
            let path = dir.join(kind.file_name(n));
            // create_new reserves the name: one taken meanwhile (another yawlab) is skipped, never
            // overwritten. The bytes go to a temporary file renamed over it, so a crash mid-write leaves
            // the reserved name empty, never half a file.
            match std::fs::OpenOptions::new().write(true).create_new(true).open(&path) {
                Ok(_) => {}
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(reason) => return Err(FileError::Write { path, reason }),
            }
            if let Err(reason) = crate::partial_file::PartialFile::write_all_to(&path, bytes) {
                let _ = std::fs::remove_file(&path);
                return Err(FileError::Write { path, reason });
            }
            let shown = std::fs::canonicalize(&path).unwrap_or(path);
            return Ok(shown.display().to_string());
        }
        Err(FileError::NoFreeName { dir: dir.clone(), kind })
    }

    /// Saves `bytes` as a browser download of `kind` (`yawlab-<n>.png` and so on), and says so.
    ///
    /// # Errors
    /// The browser refused a step of the download.
    #[cfg(target_arch = "wasm32")]
    pub fn save(&mut self, kind: FileKind, bytes: &[u8]) -> Result<String, FileError> {
        let index = kind as usize;
        let n = self.next_number[index];
        let name = kind.file_name(n);
        web::download(&name, kind.mime(), bytes)?;
        self.next_number[index] = n.saturating_add(1);
        Ok(format!("{name} (a download)"))
    }

    /// Puts the scenario `toml` into the page's link and says the link (the browser), or says where the
    /// scenario can be saved instead (natively there is no page to link to).
    ///
    /// # Errors
    /// The browser refused to change the link.
    pub fn share_link(&self, toml: &str) -> Result<String, FileError> {
        #[cfg(target_arch = "wasm32")]
        {
            web::share_link(toml)
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = toml;
            Ok(String::new())
        }
    }

    /// The scenario the page was opened with, from its link's `#scenario=` fragment (browser only).
    #[must_use]
    pub fn scenario_in_link() -> Option<String> {
        #[cfg(target_arch = "wasm32")]
        {
            web::scenario_in_link()
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            None
        }
    }

    /// Reads the vehicle file at `path` (as typed; relative to the working directory) and queues it for
    /// [`Self::take_opened`], or the reason it could not be read.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn open_path(&self, path: &str) {
        let name = path.trim();
        let result = if name.is_empty() { Err(FileError::NoPath) } else { read_vehicle_file(name) };
        let _ = self.opened_tx.send(result);
    }

    /// Opens the browser's file chooser for a vehicle TOML; the chosen file arrives through
    /// [`Self::take_opened`] and `ctx` is asked to repaint then. Must be called in the frame of the
    /// click (browsers open a chooser only shortly after a user's action).
    ///
    /// # Errors
    /// The page has no document, or the browser refused to add the hidden input.
    #[cfg(target_arch = "wasm32")]
    pub fn choose_vehicle(&mut self, ctx: &egui::Context) -> Result<(), FileError> {
        if self.chooser.is_none() {
            self.chooser = Some(web::Chooser::new(self.opened_tx.clone(), ctx.clone())?);
        }
        if let Some(chooser) = &self.chooser {
            chooser.open();
        }
        Ok(())
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn read_vehicle_file(name: &str) -> Result<OpenedFile, FileError> {
    let read_error = |e: std::io::Error| FileError::Read { name: name.to_owned(), reason: e.to_string() };
    let bytes = std::fs::metadata(name).map_err(read_error)?.len();
    if bytes > MAX_VEHICLE_FILE_BYTES {
        return Err(FileError::TooLarge { name: name.to_owned(), bytes });
    }
    let text = std::fs::read_to_string(name).map_err(read_error)?;
    Ok(OpenedFile { name: name.to_owned(), text })
}

/// The browser half: Blob downloads and the hidden file input.
#[cfg(target_arch = "wasm32")]
mod web {
    use std::sync::mpsc::Sender;

    use wasm_bindgen::JsCast as _;
    use wasm_bindgen::prelude::*;

    use super::{FileError, MAX_VEHICLE_FILE_BYTES, OpenedFile, VEHICLE_INPUT_ID};

    /// The browser's message in a JavaScript error value.
    fn message(value: &JsValue) -> String {
        value
            .dyn_ref::<js_sys::Error>()
            .map(|e| String::from(e.message()))
            .or_else(|| value.as_string())
            .unwrap_or_else(|| format!("{value:?}"))
    }

    fn browser(action: &'static str) -> impl Fn(JsValue) -> FileError {
        move |value| FileError::Browser { action, message: message(&value) }
    }

    fn document() -> Result<(web_sys::Window, web_sys::Document, web_sys::HtmlElement), FileError> {
        let missing = |what: &str| FileError::Browser { action: "find the page", message: format!("no {what}") };
        let window = web_sys::window().ok_or_else(|| missing("window"))?;
        let document = window.document().ok_or_else(|| missing("document"))?;
        let body = document.body().ok_or_else(|| missing("document.body"))?;
        Ok((window, document, body))
    }

    /// The prefix of the page's URL fragment that holds a scenario.
    pub(super) const SCENARIO_FRAGMENT: &str = "#scenario=";

    /// Puts `toml` into the page's URL fragment (`#scenario=<URL-encoded TOML>`, with no reload) and
    /// returns the whole link.
    pub(super) fn share_link(toml: &str) -> Result<String, FileError> {
        let (window, _, _) = document()?;
        let encoded = String::from(js_sys::encode_uri_component(toml));
        let hash = format!("{SCENARIO_FRAGMENT}{encoded}");
        let location = window.location();
        location.set_hash(&hash).map_err(browser("set the link's fragment"))?;
        location.href().map_err(browser("read the link"))
    }

    /// The scenario in the page's URL fragment, if it holds one (as TOML).
    pub(super) fn scenario_in_link() -> Option<String> {
        let hash = web_sys::window()?.location().hash().ok()?;
        let encoded = hash.strip_prefix(SCENARIO_FRAGMENT)?;
        js_sys::decode_uri_component(encoded).ok().map(String::from)
    }

    /// Offers `bytes` as a download named `name`.
    pub(super) fn download(name: &str, mime: &str, bytes: &[u8]) -> Result<(), FileError> {
        let (window, document, body) = document()?;
        let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
        let options = web_sys::BlobPropertyBag::new();
        options.set_type(mime);
        let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
            .map_err(browser("make a Blob of the file"))?;
        let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(browser("make a URL for the file"))?;
        let anchor: web_sys::HtmlAnchorElement = document
            .create_element("a")
            .map_err(browser("make a link"))?
            .dyn_into()
            .map_err(|_| FileError::Browser { action: "make a link", message: "not an <a>".to_owned() })?;
        anchor.set_href(&url);
        anchor.set_download(name);
        anchor.set_hidden(true);
        body.append_child(&anchor).map_err(browser("add the download link"))?;
        anchor.click();
        anchor.remove();
        // The download has taken the Blob's bytes long before this runs.
        let revoke = Closure::once_into_js(move || {
            let _ = web_sys::Url::revoke_object_url(&url);
        });
        let _ = window.set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 60_000);
        Ok(())
    }

    /// The hidden `<input type=file>` and its change handler, which reads the chosen file and sends it.
    #[derive(Debug)]
    pub(super) struct Chooser {
        input: web_sys::HtmlInputElement,
        _on_change: Closure<dyn FnMut(web_sys::Event)>,
    }

    impl Chooser {
        pub(super) fn new(
            sender: Sender<Result<OpenedFile, FileError>>,
            ctx: egui::Context,
        ) -> Result<Self, FileError> {
            let (_, document, body) = document()?;
            let input: web_sys::HtmlInputElement =
                document.create_element("input").map_err(browser("make a file input"))?.dyn_into().map_err(|_| {
                    FileError::Browser { action: "make a file input", message: "not an <input>".to_owned() }
                })?;
            input.set_type("file");
            input.set_accept(".toml,.tir,.csv,application/toml,text/plain,text/csv");
            input.set_id(VEHICLE_INPUT_ID);
            input.set_hidden(true);
            let target = input.clone();
            let on_change = Closure::<dyn FnMut(web_sys::Event)>::new(move |_event: web_sys::Event| {
                let Some(file) = target.files().and_then(|list| list.get(0)) else {
                    return;
                };
                // So that choosing the same file again is a change too.
                target.set_value("");
                let sender = sender.clone();
                let ctx = ctx.clone();
                wasm_bindgen_futures::spawn_local(async move {
                    let _ = sender.send(read(&file).await);
                    ctx.request_repaint();
                });
            });
            input
                .add_event_listener_with_callback("change", on_change.as_ref().unchecked_ref())
                .map_err(browser("listen to the file input"))?;
            body.append_child(&input).map_err(browser("add the file input"))?;
            Ok(Self { input, _on_change: on_change })
        }

        pub(super) fn open(&self) {
            self.input.click();
        }
    }

    impl Drop for Chooser {
        fn drop(&mut self) {
            self.input.remove();
        }
    }

    async fn read(file: &web_sys::File) -> Result<OpenedFile, FileError> {
        let name = file.name();
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let bytes = file.size().max(0.0) as u64;
        if bytes > MAX_VEHICLE_FILE_BYTES {
            return Err(FileError::TooLarge { name, bytes });
        }
        let text = wasm_bindgen_futures::JsFuture::from(file.text())
            .await
            .map_err(|e| FileError::Read { name: name.clone(), reason: message(&e) })?;
        let text = text
            .as_string()
            .ok_or_else(|| FileError::Read { name: name.clone(), reason: "the browser gave no text".to_owned() })?;
        Ok(OpenedFile { name, text })
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    fn temp_dir(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("yawlab-files-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn saves_number_files_and_never_overwrite() {
        let dir = temp_dir("save");
        let mut files = Files::default();
        files.set_export_dir(dir.clone());
        let first = files.save(FileKind::RunCsv, b"a\n").unwrap();
        let second = files.save(FileKind::RunCsv, b"b\n").unwrap();
        assert!(first.ends_with("yawlab-run-1.csv"), "{first}");
        assert!(second.ends_with("yawlab-run-2.csv"), "{second}");
        assert_eq!(std::fs::read(dir.join("yawlab-run-1.csv")).unwrap(), b"a\n");
        let toml = files.save(FileKind::VehicleToml, b"mass_kg = 1\n").unwrap();
        assert!(toml.ends_with("vehicle-1.toml"), "{toml}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn opening_reports_a_missing_file_by_the_name_typed() {
        let files = Files::default();
        files.open_path("  ");
        files.open_path("no/such/vehicle.toml");
        let opened = files.take_opened();
        assert!(matches!(opened[0], Err(FileError::NoPath)));
        let e = opened[1].as_ref().unwrap_err().to_string();
        assert!(e.starts_with("cannot read no/such/vehicle.toml: "), "{e}");
        assert!(files.take_opened().is_empty());
    }

    #[test]
    fn an_unwritable_directory_names_the_directory() {
        let dir = temp_dir("blocked");
        std::fs::write(&dir, b"a file, not a directory").unwrap();
        let mut files = Files::default();
        files.set_screenshot_dir(dir.join("sub"));
        let e = files.save(FileKind::Screenshot, b"png").unwrap_err().to_string();
        assert!(e.contains(&dir.join("sub").display().to_string()), "{e}");
        let _ = std::fs::remove_file(&dir);
    }
}
