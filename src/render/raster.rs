//! The native rasteriser: a `Scene` to an anti-aliased tiny-skia pixmap,
//! and frames to a contact sheet.

use crate::math::Vec2;
use crate::render::scene::{Camera, Color, Item, Primitive, Scene, OUTLINE_WIDTH};
use tiny_skia::{FillRule, FilterQuality, LineCap, Paint, Path, PathBuilder, Pixmap, PixmapPaint, Stroke, Transform};

/// The widest a contact sheet gets (px); cells shrink to fit the columns.
const SHEET_WIDTH: u32 = 1920;
/// Space between and around contact-sheet cells (px).
const SHEET_GAP: u32 = 4;
const SHEET_BACKGROUND: Color = Color::hex(0x303030);

/// World metres to pixels: the camera's height fills the output's height,
/// pixels are square, and y flips to point down.
pub(crate) struct View {
    center: Vec2,
    /// Pixels per metre.
    pub scale: f32,
    half_size: Vec2,
}

impl View {
    pub fn new(camera: &Camera, width: u32, height: u32) -> View {
        View {
            center: camera.center,
            scale: camera.scale(width, height),
            half_size: 0.5 * Vec2::new(width as f32, height as f32),
        }
    }

    pub fn pixel(&self, p: Vec2) -> Vec2 {
        let d = (p - self.center) * self.scale;
        Vec2::new(self.half_size.x + d.x, self.half_size.y - d.y)
    }
}

/// Draws `scene` into a new `width` × `height` pixmap.
///
/// Panics if either size is zero or the pixmap would be too large for
/// tiny-skia (over `i32::MAX / 4` pixels wide). Items with non-finite
/// coordinates are skipped.
pub fn rasterize(scene: &Scene, width: u32, height: u32) -> Pixmap {
    let mut pixmap = Pixmap::new(width, height).expect("rasterize: size must be non-zero and not huge");
    pixmap.fill(sk_color(scene.background));
    let view = View::new(&scene.camera, width, height);
    for item in scene.items.iter().chain(&scene.hud_items(width, height)) {
        draw(&mut pixmap, &view, item);
    }
    pixmap
}

fn draw(pixmap: &mut Pixmap, view: &View, item: &Item) {
    let outline = OUTLINE_WIDTH * view.scale;
    // Each outline is drawn just beneath its own fill, so it also separates
    // the item from whatever lies behind it.
    match &item.primitive {
        Primitive::Capsule { a, b, radius } => {
            let width = 2.0 * radius * view.scale;
            if let Some(path) = path(view, false, &[*a, *b]) {
                if let Some(c) = item.outline {
                    stroke(pixmap, &path, width + 2.0 * outline, LineCap::Round, c);
                }
                stroke(pixmap, &path, width, LineCap::Round, item.fill);
            }
        }
        Primitive::Line { a, b, width } => {
            let width = width * view.scale;
            if let Some(c) = item.outline {
                // Lengthened so the outline also shows past the square-cut ends.
                let out = (*b - *a).normalize_or_zero() * OUTLINE_WIDTH;
                if let Some(path) = path(view, false, &[*a - out, *b + out]) {
                    stroke(pixmap, &path, width + 2.0 * outline, LineCap::Butt, c);
                }
            }
            if let Some(path) = path(view, false, &[*a, *b]) {
                stroke(pixmap, &path, width, LineCap::Butt, item.fill);
            }
        }
        Primitive::Circle { center, radius } => {
            let c = view.pixel(*center);
            let r = radius * view.scale;
            if let Some(color) = item.outline {
                fill(pixmap, PathBuilder::from_circle(c.x, c.y, r + outline), color);
            }
            fill(pixmap, PathBuilder::from_circle(c.x, c.y, r), item.fill);
        }
        Primitive::Polygon { points } => {
            if let Some(path) = path(view, true, points) {
                pixmap.fill_path(&path, &paint(item.fill), FillRule::Winding, Transform::identity(), None);
                // Centred on the edge, so the outer half is OUTLINE_WIDTH thick.
                if let Some(c) = item.outline {
                    stroke(pixmap, &path, 2.0 * outline, LineCap::Round, c);
                }
            }
        }
    }
}

/// The points projected and joined, back to the first when `closed`; `None`
/// for fewer than two or any non-finite point.
fn path(view: &View, closed: bool, points: &[Vec2]) -> Option<Path> {
    let (first, rest) = points.split_first()?;
    let mut pb = PathBuilder::new();
    let p = view.pixel(*first);
    pb.move_to(p.x, p.y);
    for q in rest {
        let q = view.pixel(*q);
        pb.line_to(q.x, q.y);
    }
    if closed {
        pb.close();
    }
    pb.finish()
}

fn stroke(pixmap: &mut Pixmap, path: &Path, width: f32, line_cap: LineCap, color: Color) {
    let stroke = Stroke { width, line_cap, ..Stroke::default() };
    pixmap.stroke_path(path, &paint(color), &stroke, Transform::identity(), None);
}

fn fill(pixmap: &mut Pixmap, path: Option<Path>, color: Color) {
    if let Some(path) = path {
        pixmap.fill_path(&path, &paint(color), FillRule::Winding, Transform::identity(), None);
    }
}

fn paint(color: Color) -> Paint<'static> {
    let mut paint = Paint { anti_alias: true, ..Paint::default() };
    paint.set_color_rgba8(color.r, color.g, color.b, color.a);
    paint
}

fn sk_color(c: Color) -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(c.r, c.g, c.b, c.a)
}

/// The frames in reading order on a grid `columns` wide, each scaled to the
/// first frame's size shrunk to fit the sheet's width.
///
/// Panics if `frames` is empty.
pub fn contact_sheet(frames: &[Pixmap], columns: u32) -> Pixmap {
    let first = frames.first().expect("contact_sheet needs at least one frame");
    let count = u32::try_from(frames.len()).unwrap_or(u32::MAX);
    let columns = columns.clamp(1, count);
    let room = SHEET_WIDTH.saturating_sub(SHEET_GAP * (columns + 1)) / columns;
    let cell_w = first.width().min(room).max(1);
    let cell_h = ((first.height() as f32 * cell_w as f32 / first.width() as f32).round() as u32).max(1);
    let rows = count.div_ceil(columns);
    let mut sheet = Pixmap::new(SHEET_GAP + columns * (cell_w + SHEET_GAP), SHEET_GAP + rows * (cell_h + SHEET_GAP))
        .expect("contact_sheet: the sheet is too large");
    sheet.fill(sk_color(SHEET_BACKGROUND));
    let paint = PixmapPaint { quality: FilterQuality::Bicubic, ..PixmapPaint::default() };
    for (i, frame) in (0..).zip(frames) {
        let x = SHEET_GAP + (i % columns) * (cell_w + SHEET_GAP);
        let y = SHEET_GAP + (i / columns) * (cell_h + SHEET_GAP);
        let (sx, sy) = (cell_w as f32 / frame.width() as f32, cell_h as f32 / frame.height() as f32);
        let place = Transform::from_row(sx, 0.0, 0.0, sy, x as f32, y as f32);
        sheet.draw_pixmap(0, 0, frame.as_ref(), &paint, place, None);
    }
    sheet
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arena::{Arena, Spawn};
    use crate::physics::Terrain;

    fn near(p: tiny_skia::PremultipliedColorU8, c: Color, tolerance: i32) -> bool {
        let d = |a: u8, b: u8| (a as i32 - b as i32).abs() <= tolerance;
        d(p.red(), c.r) && d(p.green(), c.g) && d(p.blue(), c.b)
    }

    fn count(pixmap: &Pixmap, c: Color) -> usize {
        pixmap.pixels().iter().filter(|&&p| near(p, c, 8)).count()
    }

    #[test]
    fn two_fighters_show_in_their_colours_above_the_ground() {
        let spawns = [Spawn::new(-0.8, 1.0), Spawn::new(0.8, -1.0)];
        let arena = Arena::new(Terrain::flat(20.0), &spawns);
        let scene = Scene::of(&arena);
        let pixmap = rasterize(&scene, 320, 200);

        let sky = count(&pixmap, scene.background);
        assert!((320 * 200 / 10..320 * 200 * 9 / 10).contains(&sky), "{sky} sky pixels");
        for (i, fill) in [Color::hex(0xd6453d), Color::hex(0x3d7bd6)].into_iter().enumerate() {
            let n = count(&pixmap, fill);
            assert!(n > 200, "fighter {i}: {n} pixels of {fill:?}");
        }
        let ground = scene.items[0].fill;
        let bottom = &pixmap.pixels()[(320 * 199)..];
        assert!(bottom.iter().all(|&p| near(p, ground, 2)), "the bottom row is ground");
    }

    #[test]
    fn a_capsule_lands_where_the_camera_projects_it() {
        let red = Color::hex(0xff0000);
        let white = Color::hex(0xffffff);
        let scene = Scene {
            background: white,
            camera: Camera { center: Vec2::new(1.0, 2.0), half_height: 1.0, half_width: 1.0 },
            items: vec![Item {
                primitive: Primitive::Capsule { a: Vec2::new(1.5, 2.5), b: Vec2::new(1.7, 2.5), radius: 0.1 },
                fill: red,
                outline: Some(Color::hex(0x000000)),
            }],
            hud: Vec::new(),
        };
        // 50 px per metre: the centre (1.6, 2.5) is 0.6 m right and 0.5 m up.
        let pixmap = rasterize(&scene, 200, 100);
        assert!(near(pixmap.pixel(130, 25).unwrap(), red, 0));
        // Its mirror image through the camera centre stays empty.
        assert!(near(pixmap.pixel(70, 75).unwrap(), white, 0));
        // About a (2r × (length + 2r)) = 10 × 20 px capsule, minus round ends.
        let n = count(&pixmap, red);
        assert!((150..=210).contains(&n), "{n}");
    }

    #[test]
    fn contact_sheet_lays_frames_out_in_rows() {
        let frame = |c: u32| {
            let mut p = Pixmap::new(64, 40).unwrap();
            p.fill(sk_color(Color::hex(c)));
            p
        };
        let frames = [frame(0xff0000), frame(0x00ff00), frame(0x0000ff)];
        let sheet = contact_sheet(&frames, 2);
        assert_eq!((sheet.width(), sheet.height()), (4 + 2 * 68, 4 + 2 * 44));
        let at = |x, y| sheet.pixel(x, y).unwrap();
        assert!(near(at(4 + 32, 4 + 20), Color::hex(0xff0000), 2));
        assert!(near(at(72 + 32, 4 + 20), Color::hex(0x00ff00), 2));
        assert!(near(at(4 + 32, 48 + 20), Color::hex(0x0000ff), 2));
        assert!(near(at(72 + 32, 48 + 20), SHEET_BACKGROUND, 0));
    }
}
