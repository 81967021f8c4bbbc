//! The browser's WebGL2 rasteriser: a `Scene`'s batches (`batch.rs`) drawn
//! with the GLSL ES 3.00 that build.rs translated from `capsule.wgsl`,
//! straight through the canvas's WebGL2 context. Through wgpu's GL backend
//! the page would carry wgpu-core and naga, over half of its wasm.

use crate::render::batch::{Batch, Geometry, Instance, Vertex, ViewUniform};
use crate::render::scene::Scene;
use std::mem::{offset_of, size_of};
use wasm_bindgen::JsCast;
use web_sys::{HtmlCanvasElement, WebGl2RenderingContext as Gl, WebGlBuffer, WebGlProgram, WebGlVertexArrayObject};

const GLSL: [&str; 4] = [
    include_str!(concat!(env!("OUT_DIR"), "/capsule_vs.glsl")),
    include_str!(concat!(env!("OUT_DIR"), "/capsule_fs.glsl")),
    include_str!(concat!(env!("OUT_DIR"), "/fill_vs.glsl")),
    include_str!(concat!(env!("OUT_DIR"), "/fill_fs.glsl")),
];

/// How a pipeline's one buffer feeds its attributes (locations 0, 1, …):
/// per item (`Instance`, capsules) or per vertex (`Vertex`, fills).
#[derive(Clone, Copy)]
struct Layout {
    stride: usize,
    per_instance: bool,
    /// Each attribute's components, whether they are bytes read as 0–1
    /// (else f32), and byte offset.
    attributes: &'static [(i32, bool, usize)],
}

const CAPSULES: Layout = Layout {
    stride: size_of::<Instance>(),
    per_instance: true,
    attributes: &[
        (2, false, offset_of!(Instance, a)),
        (2, false, offset_of!(Instance, b)),
        (3, false, offset_of!(Instance, params)),
        (4, true, offset_of!(Instance, fill)),
        (4, true, offset_of!(Instance, edge)),
    ],
};

const FILLS: Layout = Layout {
    stride: size_of::<Vertex>(),
    per_instance: false,
    attributes: &[(2, false, offset_of!(Vertex, p)), (4, true, offset_of!(Vertex, color))],
};

/// A program, its buffer and the vertex array that reads it.
struct Pipeline {
    program: WebGlProgram,
    vao: WebGlVertexArrayObject,
    buffer: WebGlBuffer,
    layout: Layout,
}

/// The two pipelines and the view's uniform buffer on one WebGL2 context.
pub struct WebGl {
    gl: Gl,
    capsules: Pipeline,
    fills: Pipeline,
    view: WebGlBuffer,
    /// The context was lost (a phone's browser drops it in the background):
    /// everything made on it is made again once it is back.
    lost: bool,
}

impl WebGl {
    /// The renderer on `canvas`'s WebGL2 context, or why there is none
    /// (no context, or a shader that does not compile or link).
    pub fn new(canvas: &HtmlCanvasElement) -> Result<WebGl, String> {
        let options = web_sys::WebGlContextAttributes::new();
        options.set_alpha(false);
        options.set_antialias(false);
        options.set_depth(false);
        options.set_stencil(false);
        let gl: Gl = canvas
            .get_context_with_context_options("webgl2", &options)
            .map_err(|e| format!("{e:?}"))?
            .ok_or("the browser has no WebGL2")?
            .dyn_into()
            .map_err(|_| "not a WebGL2 context")?;
        // Without this the browser never gives a lost context back.
        let keep =
            wasm_bindgen::closure::Closure::<dyn Fn(web_sys::Event)>::new(|e: web_sys::Event| e.prevent_default());
        canvas
            .add_event_listener_with_callback("webglcontextlost", keep.as_ref().unchecked_ref())
            .map_err(|e| format!("{e:?}"))?;
        keep.forget();
        WebGl::on(gl)
    }

    /// The pipelines and buffers made on `gl`.
    fn on(gl: Gl) -> Result<WebGl, String> {
        let capsules = Pipeline::new(&gl, GLSL[0], GLSL[1], CAPSULES)?;
        let fills = Pipeline::new(&gl, GLSL[2], GLSL[3], FILLS)?;
        let view = gl.create_buffer().ok_or("no WebGL buffer")?;
        gl.bind_buffer(Gl::UNIFORM_BUFFER, Some(&view));
        gl.buffer_data_with_i32(Gl::UNIFORM_BUFFER, size_of::<ViewUniform>() as i32, Gl::DYNAMIC_DRAW);
        gl.bind_buffer_base(Gl::UNIFORM_BUFFER, 0, Some(&view));
        // Straight alpha over the frame: wgpu's ALPHA_BLENDING colour with OVER alpha.
        gl.enable(Gl::BLEND);
        gl.blend_func_separate(Gl::SRC_ALPHA, Gl::ONE_MINUS_SRC_ALPHA, Gl::ONE, Gl::ONE_MINUS_SRC_ALPHA);
        Ok(WebGl { gl, capsules, fills, view, lost: false })
    }

    /// Draws `scene` over the whole `width` × `height` canvas, cleared first;
    /// nothing while the context is lost, and once it is back everything is
    /// made again first.
    pub fn draw(&mut self, scene: &Scene, width: u32, height: u32) {
        if self.gl.is_context_lost() {
            self.lost = true;
            return;
        }
        if self.lost {
            match WebGl::on(self.gl.clone()) {
                Ok(fresh) => *self = fresh,
                Err(_) => return,
            }
        }
        let gl = &self.gl;
        let geometry = Geometry::of(scene, width, height);
        gl.viewport(0, 0, width as i32, height as i32);
        let c = scene.background;
        gl.clear_color(c.r as f32 / 255.0, c.g as f32 / 255.0, c.b as f32 / 255.0, 1.0);
        gl.clear(Gl::COLOR_BUFFER_BIT);
        // The canvas holds sRGB-encoded colours as they are: no conversion.
        let view = ViewUniform::of(scene, width, height, false);
        gl.bind_buffer(Gl::UNIFORM_BUFFER, Some(&self.view));
        gl.buffer_sub_data_with_i32_and_u8_array(Gl::UNIFORM_BUFFER, 0, bytemuck::bytes_of(&view));
        self.capsules.upload(gl, bytemuck::cast_slice(&geometry.instances));
        self.fills.upload(gl, bytemuck::cast_slice(&geometry.vertices));
        for batch in &geometry.batches {
            match batch {
                Batch::Capsules(r) => {
                    // WebGL2 has no first instance: the attributes start at it.
                    self.capsules.bind(gl, r.start as usize);
                    gl.draw_arrays_instanced(Gl::TRIANGLE_STRIP, 0, 4, (r.end - r.start) as i32);
                }
                Batch::Triangles(r) => {
                    self.fills.bind(gl, 0);
                    gl.draw_arrays(Gl::TRIANGLES, r.start as i32, (r.end - r.start) as i32);
                }
            }
        }
        gl.bind_vertex_array(None);
    }
}

impl Pipeline {
    fn new(gl: &Gl, vs: &str, fs: &str, layout: Layout) -> Result<Pipeline, String> {
        let program = gl.create_program().ok_or("no WebGL program")?;
        for (kind, source) in [(Gl::VERTEX_SHADER, vs), (Gl::FRAGMENT_SHADER, fs)] {
            let shader = gl.create_shader(kind).ok_or("no WebGL shader")?;
            gl.shader_source(&shader, source);
            gl.compile_shader(&shader);
            if gl.get_shader_parameter(&shader, Gl::COMPILE_STATUS).as_bool() != Some(true) {
                return Err(format!("shader: {}", gl.get_shader_info_log(&shader).unwrap_or_default()));
            }
            gl.attach_shader(&program, &shader);
        }
        gl.link_program(&program);
        if gl.get_program_parameter(&program, Gl::LINK_STATUS).as_bool() != Some(true) {
            return Err(format!("program: {}", gl.get_program_info_log(&program).unwrap_or_default()));
        }
        // naga names the view's block once per stage; each is the view, slot 0.
        let blocks = gl.get_program_parameter(&program, Gl::ACTIVE_UNIFORM_BLOCKS).as_f64().unwrap_or(0.0) as u32;
        for block in 0..blocks {
            gl.uniform_block_binding(&program, block, 0);
        }
        let vao = gl.create_vertex_array().ok_or("no WebGL vertex array")?;
        let buffer = gl.create_buffer().ok_or("no WebGL buffer")?;
        // Which attributes are on and how they step are the vertex array's:
        // set once; `bind` only points them into the buffer.
        gl.bind_vertex_array(Some(&vao));
        for i in 0..layout.attributes.len() as u32 {
            gl.enable_vertex_attrib_array(i);
            gl.vertex_attrib_divisor(i, layout.per_instance as u32);
        }
        gl.bind_vertex_array(None);
        Ok(Pipeline { program, vao, buffer, layout })
    }

    /// Replaces the buffer's contents with `bytes`.
    fn upload(&self, gl: &Gl, bytes: &[u8]) {
        if !bytes.is_empty() {
            gl.bind_buffer(Gl::ARRAY_BUFFER, Some(&self.buffer));
            gl.buffer_data_with_u8_array(Gl::ARRAY_BUFFER, bytes, Gl::STREAM_DRAW);
        }
    }

    /// Uses the program, its attributes reading the buffer from item `first`.
    fn bind(&self, gl: &Gl, first: usize) {
        gl.use_program(Some(&self.program));
        gl.bind_vertex_array(Some(&self.vao));
        gl.bind_buffer(Gl::ARRAY_BUFFER, Some(&self.buffer));
        let Layout { stride, attributes, .. } = self.layout;
        for (i, &(components, bytes, offset)) in attributes.iter().enumerate() {
            let kind = if bytes { Gl::UNSIGNED_BYTE } else { Gl::FLOAT };
            let at = (first * stride + offset) as i32;
            gl.vertex_attrib_pointer_with_i32(i as u32, components, kind, bytes, stride as i32, at);
        }
    }
}
