//! The GPU rasteriser: a `Scene` drawn through wgpu with `capsule.wgsl`.
//! Capsules, circles and lines become instances of one signed-distance quad;
//! polygons become triangles, their outlines capsules along the edges. Items
//! keep painter's order: each run of one kind is one draw call.

use crate::math::Vec2;
use crate::render::scene::{Color, Item, Primitive, Scene, OUTLINE_WIDTH};
use bytemuck::{Pod, Zeroable};
use std::ops::Range;
use wgpu::util::DeviceExt;

/// The WGSL source of both pipelines (`capsule.wgsl`).
pub const SHADER: &str = include_str!("capsule.wgsl");

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Instance {
    a: [f32; 2],
    b: [f32; 2],
    /// radius, outline width, square ends (0 or 1)
    params: [f32; 3],
    fill: [u8; 4],
    edge: [u8; 4],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Vertex {
    p: [f32; 2],
    color: [u8; 4],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct ViewUniform {
    center: [f32; 2],
    half_px: [f32; 2],
    scale: f32,
    srgb: f32,
    pad: [f32; 2],
}

enum Batch {
    Capsules(Range<u32>),
    Triangles(Range<u32>),
}

/// A scene as the GPU draws it.
#[derive(Default)]
struct Geometry {
    instances: Vec<Instance>,
    vertices: Vec<Vertex>,
    batches: Vec<Batch>,
}

impl Geometry {
    fn of(scene: &Scene, width: u32, height: u32) -> Geometry {
        let mut g = Geometry::default();
        for item in scene.items.iter().chain(&scene.hud_items(width, height)) {
            g.push(item);
        }
        g
    }

    fn capsule(&mut self, a: Vec2, b: Vec2, radius: f32, square: bool, fill: Color, outline: Option<Color>) {
        let start = self.instances.len() as u32;
        self.instances.push(Instance {
            a: a.into(),
            b: b.into(),
            params: [radius, if outline.is_some() { OUTLINE_WIDTH } else { 0.0 }, square as u32 as f32],
            fill: rgba(fill),
            edge: rgba(outline.unwrap_or(fill)),
        });
        match self.batches.last_mut() {
            Some(Batch::Capsules(r)) => r.end = start + 1,
            _ => self.batches.push(Batch::Capsules(start..start + 1)),
        }
    }

    fn push(&mut self, item: &Item) {
        match &item.primitive {
            Primitive::Capsule { a, b, radius } => self.capsule(*a, *b, *radius, false, item.fill, item.outline),
            Primitive::Circle { center, radius } => {
                self.capsule(*center, *center, *radius, false, item.fill, item.outline)
            }
            Primitive::Line { a, b, width } => self.capsule(*a, *b, 0.5 * width, true, item.fill, item.outline),
            Primitive::Polygon { points } => {
                let start = self.vertices.len() as u32;
                let color = rgba(item.fill);
                for t in triangulate(points) {
                    self.vertices.extend(t.iter().map(|&i| Vertex { p: points[i].into(), color }));
                }
                let end = self.vertices.len() as u32;
                if end > start {
                    match self.batches.last_mut() {
                        Some(Batch::Triangles(r)) => r.end = end,
                        _ => self.batches.push(Batch::Triangles(start..end)),
                    }
                }
                // As tiny-skia strokes it: centred on the edge, round joins.
                if let Some(c) = item.outline {
                    for (i, &p) in points.iter().enumerate() {
                        self.capsule(p, points[(i + 1) % points.len()], OUTLINE_WIDTH, false, c, None);
                    }
                }
            }
        }
    }
}

fn rgba(c: Color) -> [u8; 4] {
    [c.r, c.g, c.b, c.a]
}

/// Ear clipping: triangles (as point indices) covering a simple polygon of
/// either winding. Degenerate or non-finite input gives fewer or none.
fn triangulate(points: &[Vec2]) -> Vec<[usize; 3]> {
    let area2: f32 = (0..points.len()).map(|i| points[i].perp_dot(points[(i + 1) % points.len()])).sum();
    let winding = if area2 < 0.0 { -1.0 } else { 1.0 };
    let mut left: Vec<usize> = (0..points.len()).collect();
    let mut out = Vec::with_capacity(points.len().saturating_sub(2));
    let mut misses = 0;
    let mut i = 0;
    while left.len() > 2 && misses < left.len() {
        let n = left.len();
        let (ia, ib, ic) = (left[(i + n - 1) % n], left[i % n], left[(i + 1) % n]);
        let (a, b, c) = (points[ia], points[ib], points[ic]);
        let convex = winding * (b - a).perp_dot(c - b) > 0.0;
        let inside = |p: Vec2| {
            let s = |u: Vec2, v: Vec2| winding * (v - u).perp_dot(p - u) >= 0.0;
            s(a, b) && s(b, c) && s(c, a)
        };
        let ear = convex && !left.iter().any(|&j| j != ia && j != ib && j != ic && inside(points[j]));
        if ear {
            out.push([ia, ib, ic]);
            left.remove(i % n);
            misses = 0;
        } else {
            i += 1;
            misses += 1;
        }
        if !left.is_empty() {
            i %= left.len();
        }
    }
    out
}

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

/// A shader module for each of `ENTRY_POINTS`. Natively wgpu translates the
/// WGSL itself: one module serves them all.
#[cfg(not(target_arch = "wasm32"))]
fn shader_modules(device: &wgpu::Device) -> [wgpu::ShaderModule; 4] {
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("capsule.wgsl"),
        source: wgpu::ShaderSource::Wgsl(SHADER.into()),
    });
    ENTRY_POINTS.map(|_| module.clone())
}

/// In the browser the shader is passed through, so the page ships no
/// translator (naga's WGSL front end is a tenth of the wasm): WebGPU takes
/// the WGSL as it is, WebGL2 the GLSL ES 3.00 that build.rs made of it, one
/// module per entry point.
#[cfg(target_arch = "wasm32")]
fn shader_modules(device: &wgpu::Device) -> [wgpu::ShaderModule; 4] {
    use std::borrow::Cow;
    const GLSL: [&str; 4] = [
        include_str!(concat!(env!("OUT_DIR"), "/capsule_vs.glsl")),
        include_str!(concat!(env!("OUT_DIR"), "/capsule_fs.glsl")),
        include_str!(concat!(env!("OUT_DIR"), "/fill_vs.glsl")),
        include_str!(concat!(env!("OUT_DIR"), "/fill_fs.glsl")),
    ];
    // SAFETY: naga validated the WGSL when build.rs translated it (and the
    // native tests validate it again); passthrough skips only wgpu's copy.
    let create = |desc| unsafe { device.create_shader_module_passthrough(desc) };
    if device.adapter_info().backend != wgpu::Backend::Gl {
        let module = create(wgpu::ShaderModuleDescriptorPassthrough {
            label: Some("capsule.wgsl"),
            wgsl: Some(SHADER.into()),
            ..Default::default()
        });
        return ENTRY_POINTS.map(|_| module.clone());
    }
    std::array::from_fn(|i| {
        let entry = wgpu::PassthroughShaderEntryPoint { name: ENTRY_POINTS[i].into(), workgroup_size: (0, 0, 0) };
        create(wgpu::ShaderModuleDescriptorPassthrough {
            label: Some(ENTRY_POINTS[i]),
            entry_points: Cow::Owned(vec![entry]),
            glsl: Some(GLSL[i].into()),
            ..Default::default()
        })
    })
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
        let scale = scene.camera.scale(width, height);
        let uniform = ViewUniform {
            center: scene.camera.center.into(),
            half_px: [0.5 * width as f32, 0.5 * height as f32],
            scale,
            srgb: self.srgb as u32 as f32,
            pad: [0.0; 2],
        };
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
    use crate::render::rasterize;
    use crate::scenario::Scenario;

    #[test]
    fn the_shader_validates() {
        let module = naga::front::wgsl::parse_str(SHADER).unwrap_or_else(|e| panic!("{}", e.emit_to_string(SHADER)));
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
            .validate(&module)
            .unwrap_or_else(|e| panic!("{}", e.emit_to_string(SHADER)));
    }

    #[test]
    fn ear_clipping_covers_a_concave_polygon_in_either_winding() {
        // An L: area 3.
        let l = [(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 1.0), (1.0, 2.0), (0.0, 2.0)].map(|(x, y)| Vec2::new(x, y));
        for points in [l.to_vec(), l.iter().rev().copied().collect()] {
            let tris = triangulate(&points);
            assert_eq!(tris.len(), 4);
            let area: f32 = tris
                .iter()
                .map(|t| 0.5 * (points[t[1]] - points[t[0]]).perp_dot(points[t[2]] - points[t[0]]).abs())
                .sum();
            assert!((area - 3.0).abs() < 1e-5, "{area}");
        }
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
