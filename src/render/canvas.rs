//! The browser's CPU fallback: a `Scene` drawn through the canvas's own 2D
//! context, item by item as `raster.rs` draws it with tiny-skia. The page
//! does not ship tiny-skia (about a tenth of its wasm), and the browser's
//! rasteriser skips the copy of every pixel that an ImageData would take.

use crate::math::Vec2;
use crate::render::raster::View;
use crate::render::scene::{Color, Item, Primitive, Scene, OUTLINE_WIDTH};
use web_sys::CanvasRenderingContext2d as Context;

/// Draws `scene` over the whole `width` × `height` canvas behind `ctx`.
pub fn draw_2d(ctx: &Context, scene: &Scene, width: u32, height: u32) {
    ctx.set_fill_style_str(&css(scene.background));
    ctx.fill_rect(0.0, 0.0, width as f64, height as f64);
    ctx.set_line_join("round");
    let view = View::new(&scene.camera, width, height);
    for item in scene.items.iter().chain(&scene.hud_items(width, height)) {
        draw(ctx, &view, item);
    }
}

fn draw(ctx: &Context, view: &View, item: &Item) {
    let outline = OUTLINE_WIDTH * view.scale;
    match &item.primitive {
        Primitive::Capsule { a, b, radius } => {
            let width = 2.0 * radius * view.scale;
            trace(ctx, view, &[*a, *b], false);
            if let Some(c) = item.outline {
                stroke(ctx, width + 2.0 * outline, "round", c);
            }
            stroke(ctx, width, "round", item.fill);
        }
        Primitive::Line { a, b, width } => {
            let width = width * view.scale;
            if let Some(c) = item.outline {
                // Lengthened so the outline also shows past the square-cut ends.
                let out = (*b - *a).normalize_or_zero() * OUTLINE_WIDTH;
                trace(ctx, view, &[*a - out, *b + out], false);
                stroke(ctx, width + 2.0 * outline, "butt", c);
            }
            trace(ctx, view, &[*a, *b], false);
            stroke(ctx, width, "butt", item.fill);
        }
        Primitive::Circle { center, radius } => {
            let c = view.pixel(*center);
            let r = radius * view.scale;
            for (r, color) in [(r + outline, item.outline), (r, Some(item.fill))] {
                if let Some(color) = color {
                    ctx.begin_path();
                    // An arc never fails for a non-negative radius.
                    let _ = ctx.arc(c.x as f64, c.y as f64, r.max(0.0) as f64, 0.0, std::f64::consts::TAU);
                    ctx.set_fill_style_str(&css(color));
                    ctx.fill();
                }
            }
        }
        Primitive::Polygon { points } => {
            trace(ctx, view, points, true);
            ctx.set_fill_style_str(&css(item.fill));
            ctx.fill();
            // Centred on the edge, so the outer half is OUTLINE_WIDTH thick.
            if let Some(c) = item.outline {
                stroke(ctx, 2.0 * outline, "round", c);
            }
        }
    }
}

/// A new path through the projected points, closed when `closed`.
fn trace(ctx: &Context, view: &View, points: &[Vec2], closed: bool) {
    ctx.begin_path();
    for (i, p) in points.iter().enumerate() {
        let p = view.pixel(*p);
        if i == 0 {
            ctx.move_to(p.x as f64, p.y as f64);
        } else {
            ctx.line_to(p.x as f64, p.y as f64);
        }
    }
    if closed {
        ctx.close_path();
    }
}

fn stroke(ctx: &Context, width: f32, cap: &str, color: Color) {
    ctx.set_line_width(width as f64);
    ctx.set_line_cap(cap);
    ctx.set_stroke_style_str(&css(color));
    ctx.stroke();
}

fn css(c: Color) -> String {
    format!("rgba({},{},{},{})", c.r, c.g, c.b, c.a as f32 / 255.0)
}
