//! The "solid" pipeline: flat-coloured, non-indexed triangle lists in world metres
//! (`shaders/solid.wgsl`), and a [`SolidBatch`] of GPU buffers that is refilled every frame and
//! grown, never recreated, when the geometry outgrows it.
//!
//! This module knows nothing about cars or cameras: [`super::top_down`] tessellates a scene into
//! [`SolidVertex`]es and hands over the `clip_from_view` transform.
//!
//! Cheap on a CPU rasteriser by construction: no MSAA, no depth buffer, no textures, 12-byte
//! vertices, all colour work per vertex, one draw call per batch.

use bytemuck::{Pod, Zeroable};
use glam::Mat4;

/// One vertex: a position in metres relative to the view centre, and a colour.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct SolidVertex {
    /// Position in metres, relative to the camera centre, in the frame that `clip_from_view` maps
    /// to clip space (for the top-down view: world X, world Y).
    pub position_m: [f32; 2],
    /// sRGB RGBA, not premultiplied (premultiplied in the shader).
    pub colour: [u8; 4],
}

/// The uniform block of `solid.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct SolidUniforms {
    /// Maps [`SolidVertex::position_m`] (z = 0, w = 1) to clip space.
    pub clip_from_view: Mat4,
    /// 1 when the target format is `*Srgb` (the shader then outputs linear colour), else 0.
    pub linear_output: u32,
    /// Pads the block to a multiple of 16 bytes, as WGSL's uniform layout requires.
    pub _padding: [u32; 3],
}

impl SolidUniforms {
    /// The uniforms for drawing into `target_format` with the given transform.
    #[must_use]
    pub fn new(clip_from_view: Mat4, target_format: wgpu::TextureFormat) -> Self {
        Self { clip_from_view, linear_output: u32::from(target_format.is_srgb()), _padding: [0; 3] }
    }
}

const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 2] = wgpu::vertex_attr_array![0 => Float32x2, 1 => Unorm8x4];

/// Smallest vertex buffer a batch allocates, in vertices.
const MIN_VERTEX_CAPACITY: u64 = 1024;

/// The compiled pipeline and its bind group layout, for one colour target format.
#[derive(Debug)]
pub struct SolidPipeline {
    pipeline: wgpu::RenderPipeline,
    bind_group_layout: wgpu::BindGroupLayout,
    target_format: wgpu::TextureFormat,
}

impl SolidPipeline {
    /// Compiles the pipeline for a single-sampled colour target of `target_format`, without depth.
    ///
    /// Inside eframe, pass `RenderState::target_format`; this matches eframe's defaults
    /// (`multisampling = 0`, `depth_buffer = 0`), which the top-down view relies on.
    #[must_use]
    pub fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat) -> Self {
        let module = device.create_shader_module(wgpu::include_wgsl!("../../shaders/solid.wgsl"));
        let uniform_size = wgpu::BufferSize::new(size_of::<SolidUniforms>() as u64);
        let bind_group_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("solid"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: uniform_size,
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("solid"),
            bind_group_layouts: &[Some(&bind_group_layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("solid"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: size_of::<SolidVertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &VERTEX_ATTRIBUTES,
                })],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                cull_mode: None,
                ..Default::default()
            },
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: target_format,
                    blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        Self { pipeline, bind_group_layout, target_format }
    }

    /// The colour format this pipeline draws into.
    #[must_use]
    pub fn target_format(&self) -> wgpu::TextureFormat {
        self.target_format
    }
}

/// GPU buffers for one set of triangles: a uniform buffer and a vertex buffer that grows (by
/// doubling) but is never shrunk or recreated while it is big enough.
#[derive(Debug)]
pub struct SolidBatch {
    uniform_buffer: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    vertex_buffer: wgpu::Buffer,
    vertex_capacity: u64,
    vertex_count: u32,
}

impl SolidBatch {
    /// Empty buffers for use with `pipeline`.
    #[must_use]
    pub fn new(device: &wgpu::Device, pipeline: &SolidPipeline) -> Self {
        let uniform_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("solid uniforms"),
            size: size_of::<SolidUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("solid"),
            layout: &pipeline.bind_group_layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: uniform_buffer.as_entire_binding() }],
        });
        Self {
            uniform_buffer,
            bind_group,
            vertex_buffer: create_vertex_buffer(device, MIN_VERTEX_CAPACITY),
            vertex_capacity: MIN_VERTEX_CAPACITY,
            vertex_count: 0,
        }
    }

    /// Uploads this frame's uniforms and triangles (three vertices each), growing the vertex
    /// buffer if needed. A trailing partial triangle is ignored.
    pub fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        uniforms: &SolidUniforms,
        vertices: &[SolidVertex],
    ) {
        queue.write_buffer(&self.uniform_buffer, 0, bytemuck::bytes_of(uniforms));
        let whole_triangles = vertices.len() - vertices.len() % 3;
        let vertices = &vertices[..whole_triangles];
        let needed = vertices.len() as u64;
        if needed > self.vertex_capacity {
            self.vertex_capacity = needed.next_power_of_two().max(MIN_VERTEX_CAPACITY);
            self.vertex_buffer = create_vertex_buffer(device, self.vertex_capacity);
        }
        if !vertices.is_empty() {
            queue.write_buffer(&self.vertex_buffer, 0, bytemuck::cast_slice(vertices));
        }
        // A frame with more than u32::MAX vertices would not fit in the buffer anyway.
        self.vertex_count = u32::try_from(vertices.len()).unwrap_or(u32::MAX);
    }

    /// Records the draw call (nothing if the last upload was empty).
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, pipeline: &SolidPipeline) {
        if self.vertex_count == 0 {
            return;
        }
        let bytes = u64::from(self.vertex_count) * size_of::<SolidVertex>() as u64;
        pass.set_pipeline(&pipeline.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.set_vertex_buffer(0, self.vertex_buffer.slice(..bytes));
        pass.draw(0..self.vertex_count, 0..1);
    }

    /// Number of vertices the last upload drew.
    #[must_use]
    pub fn vertex_count(&self) -> u32 {
        self.vertex_count
    }

    /// Vertices the buffer holds before it must grow.
    #[must_use]
    pub fn vertex_capacity(&self) -> u64 {
        self.vertex_capacity
    }
}

fn create_vertex_buffer(device: &wgpu::Device, capacity: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("solid vertices"),
        size: capacity * size_of::<SolidVertex>() as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}
