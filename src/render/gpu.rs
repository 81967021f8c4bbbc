//! The GPU rasteriser through wgpu: a `Scene`'s batches (`batch.rs`) drawn
//! with `capsule.wgsl`, natively on Vulkan and in the browser on WebGPU.

use crate::render::batch::{Batch, Geometry, Instance, Vertex, ViewUniform};
use crate::render::scene::{Color, Scene};
use wgpu::util::DeviceExt;

/// The WGSL source of both pipelines (`capsule.wgsl`).
pub const SHADER: &str = include_str!("capsule.wgsl");

/// The background colour as a clear value for a target of this kind.
fn clear_color(c: Color, srgb: bool) -> wgpu::Color {
    let f = |v: u8| {
        let v = v as f64 / 255.0;
        if srgb {
            v.powf(2.2)
        } else {
            v
        }
    };
    wgpu::Color { r: f(c.r), g: f(c.g), b: f(c.b), a: 1.0 }
}

/// The shader's entry points, in the order `shader_modules` returns them.
const ENTRY_POINTS: [&str; 4] = ["capsule_vs", "capsule_fs", "fill_vs", "fill_fs"];

/// A shader module for each of `ENTRY_POINTS`: one module serves them all.
/// Natively wgpu translates the WGSL itself; in the browser WebGPU takes it
/// as it is, passed through, so the page ships no translator.
fn shader_modules(device: &wgpu::Device) -> [wgpu::ShaderModule; 4] {
    #[cfg(not(target_arch = "wasm32"))]
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("capsule.wgsl"),
        source: wgpu::ShaderSource::Wgsl(SHADER.into()),
    });
    // SAFETY: naga validates the WGSL in build.rs and in the native tests;
    // passthrough skips only wgpu's copy of that check.
    #[cfg(target_arch = "wasm32")]
    let module = unsafe {
        device.create_shader_module_passthrough(wgpu::ShaderModuleDescriptorPassthrough {
            label: Some("capsule.wgsl"),
            wgsl: Some(SHADER.into()),
            ..Default::default()
        })
    };
    ENTRY_POINTS.map(|_| module.clone())
}

/// Pipelines for one target format, and buffers that grow as scenes need.
pub struct Gpu {
    /// The device the pipelines and buffers live on.
    pub device: wgpu::Device,
    /// The queue draws are submitted to.
    pub queue: wgpu::Queue,
    srgb: bool,
    capsules: wgpu::RenderPipeline,
    fills: wgpu::RenderPipeline,
    view: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    instances: Option<wgpu::Buffer>,
    vertices: Option<wgpu::Buffer>,
}

impl Gpu {
    /// Pipelines on `device` for render targets of `format` (an sRGB format
    /// gets its colours converted to linear).
    pub fn new(device: wgpu::Device, queue: wgpu::Queue, format: wgpu::TextureFormat) -> Gpu {
        let [capsule_vs, capsule_fs, fill_vs, fill_fs] = shader_modules(&device);
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let view = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("view"),
            size: std::mem::size_of::<ViewUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: view.as_entire_binding() }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: None,
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let blend =
            wgpu::BlendState { color: wgpu::BlendState::ALPHA_BLENDING.color, alpha: wgpu::BlendComponent::OVER };
        let pipeline = |(vs, vs_module): (&str, wgpu::ShaderModule),
                        (fs, fs_module): (&str, wgpu::ShaderModule),
                        buffer: wgpu::VertexBufferLayout,
                        topology| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(vs),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &vs_module,
                    entry_point: Some(vs),
                    compilation_options: Default::default(),
                    buffers: &[Some(buffer)],
                },
                primitive: wgpu::PrimitiveState { topology, ..Default::default() },
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &fs_module,
                    entry_point: Some(fs),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: Some(blend),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let capsules = pipeline(
            ("capsule_vs", capsule_vs),
            ("capsule_fs", capsule_fs),
            wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Instance>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x2, 2 => Float32x3, 3 => Unorm8x4, 4 => Unorm8x4],
            },
            wgpu::PrimitiveTopology::TriangleStrip,
        );
        let fills = pipeline(
            ("fill_vs", fill_vs),
            ("fill_fs", fill_fs),
            wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &wgpu::vertex_attr_array![0 => Float32x2, 1 => Unorm8x4],
            },
            wgpu::PrimitiveTopology::TriangleList,
        );
        Gpu {
            device,
            queue,
            srgb: format.is_srgb(),
            capsules,
            fills,
            view,
            bind_group,
            instances: None,
            vertices: None,
        }
    }

    /// Draws `scene` into `target` (`width` × `height` pixels), cleared first.
    pub fn draw(&mut self, scene: &Scene, target: &wgpu::TextureView, width: u32, height: u32) {
        let geometry = Geometry::of(scene, width, height);
        let uniform = ViewUniform::of(scene, width, height, self.srgb);
        self.queue.write_buffer(&self.view, 0, bytemuck::bytes_of(&uniform));
        upload(&self.device, &self.queue, &mut self.instances, bytemuck::cast_slice(&geometry.instances));
        upload(&self.device, &self.queue, &mut self.vertices, bytemuck::cast_slice(&geometry.vertices));

        let mut encoder = self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: None,
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: target,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(clear_color(scene.background, self.srgb)),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.bind_group, &[]);
            for batch in &geometry.batches {
                match batch {
                    Batch::Capsules(r) => {
                        pass.set_pipeline(&self.capsules);
                        pass.set_vertex_buffer(0, self.instances.as_ref().expect("uploaded above").slice(..));
                        pass.draw(0..4, r.clone());
                    }
                    Batch::Triangles(r) => {
                        pass.set_pipeline(&self.fills);
                        pass.set_vertex_buffer(0, self.vertices.as_ref().expect("uploaded above").slice(..));
                        pass.draw(r.clone(), 0..1);
                    }
                }
            }
        }
        self.queue.submit([encoder.finish()]);
    }
}

/// Writes `bytes` into the buffer, first replacing it with one twice the
/// size when too small (or absent).
fn upload(device: &wgpu::Device, queue: &wgpu::Queue, buffer: &mut Option<wgpu::Buffer>, bytes: &[u8]) {
    if bytes.is_empty() {
        return;
    }
    match buffer {
        Some(b) if b.size() >= bytes.len() as u64 => queue.write_buffer(b, 0, bytes),
        _ => {
            let mut contents = bytes.to_vec();
            contents.resize(2 * bytes.len(), 0);
            *buffer = Some(device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: None,
                contents: &contents,
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            }));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec2;
    use crate::render::rasterize;
    use crate::scenario::Scenario;

    #[test]
    fn the_shader_validates() {
        let module = naga::front::wgsl::parse_str(SHADER).unwrap_or_else(|e| panic!("{}", e.emit_to_string(SHADER)));
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
            .validate(&module)
            .unwrap_or_else(|e| panic!("{}", e.emit_to_string(SHADER)));
    }

    /// The two rasterisers agree on a scene of two fighters on bumpy ground,
    /// up to anti-aliasing at the edges. Runs on whatever Vulkan adapter
    /// there is (Mesa's lavapipe in CI).
    #[test]
    fn wgpu_draws_what_tiny_skia_draws() {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends: wgpu::Backends::VULKAN,
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        });
        let adapter = match pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default())) {
            Ok(a) => a,
            Err(e) => {
                eprintln!(
                    "SKIPPED wgpu_draws_what_tiny_skia_draws: no Vulkan adapter ({e}); install mesa-vulkan-drivers"
                );
                return;
            }
        };
        let (device, queue) = pollster::block_on(
            adapter.request_device(&wgpu::DeviceDescriptor { required_limits: adapter.limits(), ..Default::default() }),
        )
        .expect("a device");
        let (w, h) = (320u32, 200u32);
        let format = wgpu::TextureFormat::Rgba8Unorm;
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: None,
            size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let mut gpu = Gpu::new(device, queue, format);

        let scenario = r#"{"seconds": 1, "terrain": {"kind": "bumps", "height": 0.1, "seed": 7},
                           "fighters": [{"x": -0.6, "facing": 1}, {"x": 0.7, "facing": -1}]}"#;
        let mut arena = Scenario::parse(scenario).unwrap().arena();
        arena.push(1, 0, Vec2::new(-40.0, 0.0));
        for _ in 0..30 {
            arena.step();
        }
        let scene = Scene::of(&arena).with_debug(&arena).with_health_bars([1.0, 0.4], [false, true]);
        gpu.draw(&scene, &texture.create_view(&Default::default()), w, h);

        let readback = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: (w * h * 4) as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &readback,
                layout: wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(w * 4), rows_per_image: None },
            },
            texture.size(),
        );
        gpu.queue.submit([encoder.finish()]);
        readback.slice(..).map_async(wgpu::MapMode::Read, |r| r.expect("map"));
        gpu.device.poll(wgpu::PollType::wait_indefinitely()).expect("poll");
        let got = readback.slice(..).get_mapped_range().expect("mapped").to_vec();

        let want = rasterize(&scene, w, h);
        let diffs: Vec<u8> = got
            .chunks(4)
            .zip(want.pixels())
            .map(|(g, p)| {
                [g[0].abs_diff(p.red()), g[1].abs_diff(p.green()), g[2].abs_diff(p.blue())].into_iter().max().unwrap()
            })
            .collect();
        let far = diffs.iter().filter(|&&d| d > 48).count();
        let mean = diffs.iter().map(|&d| d as f64).sum::<f64>() / diffs.len() as f64;
        if std::env::var_os("KNOCKABOUT_GPU_PNG").is_some() {
            let mut pixmap = tiny_skia::Pixmap::new(w, h).unwrap();
            pixmap.data_mut().copy_from_slice(&got);
            pixmap.save_png("target/gpu.png").unwrap();
            want.save_png("target/cpu.png").unwrap();
        }
        eprintln!(
            "wgpu ({:?}) vs tiny-skia: mean difference {mean:.2}, {far} pixels over 48",
            adapter.get_info().backend
        );
        assert!(mean < 2.0 && far < (w * h / 100) as usize, "mean {mean:.2}, {far} pixels differ by over 48");
    }
}
