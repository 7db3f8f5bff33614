//! Parses and validates every `.wgsl` file in `shaders/` with naga, as wgpu would on the WebGL2
//! path, and reports every failure at once.
//!
//! For each file:
//! - it parses (WGSL front end) and validates with the capabilities wgpu grants a device with no
//!   optional features on WebGL2's downlevel flags, which is none
//!   (`wgpu_naga_bridge::features_to_naga_capabilities` sets each capability only for an optional
//!   feature or for `SHADER_F16_IN_F32`/`MULTISAMPLED_SHADING`/`CUBE_ARRAY_TEXTURES`, none of
//!   which WebGL2 has);
//! - it stays within WebGL2: only vertex and fragment entry points, no storage buffers or storage
//!   textures (WebGL2 allows zero per stage);
//! - it follows the house rule: one pipeline per file, entry points `vs_main` and `fs_main`;
//! - each entry point translates to GLSL ES 3.00 for WebGL, as the browser build will need.
#![cfg(feature = "gui")]

use std::path::{Path, PathBuf};

use naga::back::glsl;
use naga::valid::{Capabilities, ValidationFlags, Validator};

fn shader_files() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|entry| entry.unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display())).path())
        .filter(|path| path.extension().is_some_and(|ext| ext == "wgsl"))
        .collect();
    files.sort();
    files
}

/// Every problem found in one file, as human-readable lines.
fn check_file(path: &Path) -> Vec<String> {
    let name = path.display().to_string();
    let source = match std::fs::read_to_string(path) {
        Ok(source) => source,
        Err(e) => return vec![format!("cannot read: {e}")],
    };
    let module = match naga::front::wgsl::parse_str(&source) {
        Ok(module) => module,
        Err(e) => return vec![e.emit_to_string_with_path(&source, &name)],
    };
    let info = match Validator::new(ValidationFlags::all(), Capabilities::empty()).validate(&module) {
        Ok(info) => info,
        Err(e) => return vec![e.emit_to_string_with_path(&source, &name)],
    };

    let mut problems = Vec::new();
    for (_, global) in module.global_variables.iter() {
        let what = global.name.as_deref().unwrap_or("<unnamed>");
        if let naga::AddressSpace::Storage { .. } = global.space {
            problems.push(format!("global `{what}` is a storage buffer (WebGL2 has none)"));
        }
        if let naga::TypeInner::Image { class: naga::ImageClass::Storage { .. }, .. } = module.types[global.ty].inner {
            problems.push(format!("global `{what}` is a storage texture (WebGL2 has none)"));
        }
    }
    let stages: Vec<(naga::ShaderStage, &str)> =
        module.entry_points.iter().map(|ep| (ep.stage, ep.name.as_str())).collect();
    for &(stage, entry) in &stages {
        if !matches!(stage, naga::ShaderStage::Vertex | naga::ShaderStage::Fragment) {
            problems.push(format!("entry point `{entry}` is {stage:?} (WebGL2: vertex and fragment only)"));
        }
    }
    for (stage, wanted) in [(naga::ShaderStage::Vertex, "vs_main"), (naga::ShaderStage::Fragment, "fs_main")] {
        let of_stage: Vec<&str> = stages.iter().filter(|s| s.0 == stage).map(|s| s.1).collect();
        if of_stage != [wanted] {
            problems.push(format!("{stage:?} entry points are {of_stage:?}; house style wants exactly [\"{wanted}\"]"));
        }
    }

    let options =
        glsl::Options { version: glsl::Version::Embedded { version: 300, is_webgl: true }, ..glsl::Options::default() };
    for &(stage, entry) in &stages {
        let pipeline_options =
            glsl::PipelineOptions { shader_stage: stage, entry_point: entry.to_owned(), multiview: None };
        let mut glsl_source = String::new();
        let written = glsl::Writer::new(
            &mut glsl_source,
            &module,
            &info,
            &options,
            &pipeline_options,
            naga::proc::BoundsCheckPolicies::default(),
        )
        .and_then(|mut writer| writer.write());
        if let Err(e) = written {
            problems.push(format!("entry point `{entry}` does not translate to GLSL ES 3.00 (WebGL2): {e}"));
        }
    }
    problems
}

#[test]
fn every_shader_validates_for_webgl2() {
    let files = shader_files();
    assert!(!files.is_empty(), "no .wgsl files found in shaders/");

    let mut report = String::new();
    for path in &files {
        let problems = check_file(path);
        println!("{}: {}", path.display(), if problems.is_empty() { "ok" } else { "FAILED" });
        for problem in problems {
            report.push_str(&format!("\n--- {}\n{problem}\n", path.display()));
        }
    }
    assert!(report.is_empty(), "shader validation failed:{report}");
}
