//! Drawing: the arena becomes a `Scene` (a plain, resolution-independent
//! draw list in world metres), which rasterisers turn into pixels: tiny-skia
//! on the CPU, wgpu on the GPU. Nothing here reaches back into the world.

mod gpu;
mod raster;
mod scene;

pub use gpu::Gpu;
pub use raster::{contact_sheet, rasterize};
pub use scene::{Camera, Color, Item, Primitive, Scene, OUTLINE_WIDTH};
