//! Drawing: the arena becomes a `Scene` (a plain, resolution-independent
//! draw list in world metres), which rasterisers turn into pixels: tiny-skia
//! on the CPU, wgpu on the GPU (Vulkan natively, WebGPU in the browser),
//! the browser's WebGL2 with the same shader, and in the browser without a
//! GPU the canvas's 2D context. Nothing here reaches back into the world.

mod batch;
#[cfg(target_arch = "wasm32")]
mod canvas;
mod gpu;
mod raster;
mod scene;
#[cfg(target_arch = "wasm32")]
mod webgl;

#[cfg(target_arch = "wasm32")]
pub use canvas::draw_2d;
pub use gpu::Gpu;
pub use raster::{contact_sheet, rasterize};
pub use scene::{Camera, Color, HudRect, Item, Primitive, Scene, OUTLINE_WIDTH};
#[cfg(target_arch = "wasm32")]
pub use webgl::WebGl;
