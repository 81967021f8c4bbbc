//! Drawing: the arena becomes a `Scene` (a plain, resolution-independent
//! draw list in world metres), which rasterisers turn into pixels. Nothing
//! here reaches back into the world.

mod raster;
mod scene;

pub use raster::{contact_sheet, rasterize};
pub use scene::{Camera, Color, Item, Primitive, Scene, OUTLINE_WIDTH};
