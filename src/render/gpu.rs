//! Headless wgpu device creation: no window, no display server, no surface.
//!
//! Used by the GPU tests and by `yawlab screenshot`. The live GUI does not come through here:
//! eframe creates its own device, and our pipelines are built from its
//! [`egui_wgpu::RenderState`].
//!
//! Adapter choice is deterministic: among the adapters of the requested backends a software
//! rasteriser (Mesa lavapipe on Vulkan, llvmpipe on GL) is preferred, so the same inputs give the
//! same pixels on every machine; a hardware adapter is used only when there is no software one.

use super::RenderError;

/// The Debian package that provides Mesa's software Vulkan driver (lavapipe).
pub const SOFTWARE_DRIVER_PACKAGE: &str = "mesa-vulkan-drivers";

/// The backends searched for an adapter: `WGPU_BACKEND` if set (e.g. `vulkan`, `gl`, `vulkan,gl`),
/// else Vulkan and GL.
#[must_use]
pub fn requested_backends() -> wgpu::Backends {
    wgpu::Backends::from_env().unwrap_or(wgpu::Backends::VULKAN | wgpu::Backends::GL)
}

/// One line naming an adapter, its backend, type and driver, e.g.
/// `llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan, Cpu, driver llvmpipe Mesa 22.3.6)`.
#[must_use]
pub fn describe_adapter(info: &wgpu::AdapterInfo) -> String {
    format!("{} ({:?}, {:?}, driver {} {})", info.name, info.backend, info.device_type, info.driver, info.driver_info)
}

/// Creates a device and queue without any window or display, on the software adapter if there is
/// one (see the module docs), honouring `WGPU_BACKEND`.
///
/// The device gets WebGL2's limits (raised to the adapter's texture sizes), so whatever works here
/// also fits the browser build.
///
/// # Errors
/// [`RenderError::NoAdapter`], naming [`SOFTWARE_DRIVER_PACKAGE`], when no backend offers an
/// adapter; [`RenderError::RequestDevice`] when the adapter refuses the device.
pub fn headless_device() -> Result<(wgpu::Device, wgpu::Queue, wgpu::AdapterInfo), RenderError> {
    pollster::block_on(headless_device_async())
}

async fn headless_device_async() -> Result<(wgpu::Device, wgpu::Queue, wgpu::AdapterInfo), RenderError> {
    let backends = requested_backends();
    let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
    descriptor.backends = backends;
    let instance = wgpu::Instance::new(descriptor);

    let adapter = choose_adapter(&instance, backends).await?;
    let info = adapter.get_info();
    log::info!("wgpu adapter: {}", describe_adapter(&info));

    let required_limits = wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits());
    let (device, queue) = adapter
        .request_device(&wgpu::DeviceDescriptor {
            label: Some("yawlab headless"),
            required_features: wgpu::Features::empty(),
            required_limits,
            ..Default::default()
        })
        .await
        .map_err(|source| RenderError::RequestDevice { adapter: info.name.clone(), source })?;
    Ok((device, queue, info))
}

async fn choose_adapter(instance: &wgpu::Instance, backends: wgpu::Backends) -> Result<wgpu::Adapter, RenderError> {
    let adapters = instance.enumerate_adapters(backends).await;
    for adapter in &adapters {
        log::debug!("wgpu adapter found: {}", describe_adapter(&adapter.get_info()));
    }
    // Software first (deterministic pixels), then Vulkan before GL, then enumeration order.
    let rank = |adapter: &wgpu::Adapter| {
        let info = adapter.get_info();
        let software = info.device_type == wgpu::DeviceType::Cpu;
        let vulkan = info.backend == wgpu::Backend::Vulkan;
        (!software, !vulkan)
    };
    if let Some(best) = adapters.into_iter().min_by_key(rank) {
        return Ok(best);
    }
    // `enumerate_adapters` can come back empty where `request_adapter` still succeeds (e.g. GL
    // adapters that are only created on request), so ask once more before giving up.
    instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::LowPower,
            force_fallback_adapter: false,
            compatible_surface: None,
            ..Default::default()
        })
        .await
        .map_err(|error| RenderError::NoAdapter {
            backends: format!("{backends:?}"),
            reason: error.to_string(),
            package: SOFTWARE_DRIVER_PACKAGE,
        })
}
