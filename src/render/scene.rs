//! The draw list: what to draw, in world metres and painter's order, copied
//! out of the arena so that a renderer never touches the world.

use crate::arena::Arena;
use crate::character::{facing_to_world, forward_kinematics, link, Fighter, Leg, LINK_COUNT, LINK_NAMES};
use crate::math::{Rot, Transform, Vec2};
use crate::physics::{Shape, Terrain, World};

/// Outlines lie outside each shape, this thick (m): about 2 px at the
/// default framing of a 400 px tall frame.
pub const OUTLINE_WIDTH: f32 = 0.012;

/// The least the camera shows above and below its centre (m): a standing
/// fighter with headroom.
const MIN_HALF_HEIGHT: f32 = 1.2;
/// Kept clear around the fighters' bodies (m).
const MARGIN: f32 = 0.3;
/// Outputs at least this wide for their height (4:3 and wider) are framed
/// by the height; narrower ones by the fighters' width.
const FIT_ASPECT: f32 = 4.0 / 3.0;
/// The ground reaches this many of the camera's larger half extent either
/// side of the centre and below the surface, enough to fill outputs from
/// 1:4 to 4:1.
const GROUND_REACH: f32 = 4.0;
/// The camera never shows more ground than this band (m) at the bottom of
/// the least framing, so fallen fighters are not drawn over a wall of earth.
const GROUND_BAND: f32 = 0.25;
/// Where an empty arena's camera looks, above the ground at x = 0 (m): about
/// a standing fighter's centre of mass.
const EMPTY_CENTER_HEIGHT: f32 = 1.0;
/// Half the size of the centre-of-mass cross (m) and its stroke width.
const MARKER_SIZE: f32 = 0.04;
const MARKER_WIDTH: f32 = 0.012;

const SKY: Color = Color::hex(0xcfe6f5);
const GROUND: Color = Color::hex(0x8c7b5e);
const GRASS: Color = Color::hex(0x4f7d3a);
const MARKER: Color = Color::hex(0xffd84a);
const MARKER_OUTLINE: Color = Color::hex(0x202020);
/// The debug overlay: the desired pose as a translucent ghost, contact
/// points as dots with their normals.
const GHOST: Color = Color { r: 255, g: 255, b: 255, a: 110 };
const CONTACT: Color = Color::hex(0xff2bd6);
const CONTACT_RADIUS: f32 = 0.018;
const NORMAL_LENGTH: f32 = 0.08;
/// The support region: the span of the soles on the ground, as a band.
const SUPPORT: Color = Color { r: 40, g: 200, b: 90, a: 170 };
const SUPPORT_WIDTH: f32 = 0.03;
/// The capture point, a dot on the ground.
const CAPTURE: Color = Color::hex(0xff8a00);
const CAPTURE_RADIUS: f32 = 0.03;
/// A step's landing point.
const STEP_TARGET: Color = Color::hex(0x2bd6ff);
/// How close (m) a foot must be to the ground to count as support.
const SUPPORT_TOLERANCE: f32 = 0.01;
/// Joint limits: each joint's allowed range as a wedge of this radius (m)
/// around it, and the child link's direction within it as a needle, red
/// when within `AT_LIMIT` (radians) of an end.
const LIMIT_RADIUS: f32 = 0.07;
const LIMIT_RANGE: Color = Color { r: 255, g: 216, b: 74, a: 120 };
const LIMIT_NEEDLE: Color = Color::hex(0x202020);
const LIMIT_HIT: Color = Color::hex(0xe0201a);
const AT_LIMIT: f32 = 0.035;
/// Wedge arcs are drawn with a point every this many radians or fewer.
const ARC_STEP: f32 = 0.15;
/// The HUD's health bars, in fractions of the output (x of its width, y of
/// its height from the top): player 1's on the left, player 2's mirrored on
/// the right. The page places its labels in the same units (cqw, cqh: of
/// the arena the canvas fills).
const BAR_X: (f32, f32) = (0.0125, 0.36);
const BAR_Y: (f32, f32) = (0.05, 0.075);
const BAR_BACK: Color = Color { r: 51, g: 65, b: 77, a: 85 };
/// Player `i`'s health bar (and the default fighter's colours, `FighterDef::colours`).
/// A health bar just hit.
const BAR_FLASH: Color = Color::hex(0xfff3c4);
/// A hit's spark: a star of this many points, its inner corners this
/// fraction of its outer radius.
const SPARK_POINTS: usize = 6;
const SPARK_WAIST: f32 = 0.4;
const SPARK: Color = Color::hex(0xffe14d);
const SPARK_BLOCKED: Color = Color::hex(0xdfe8f0);
const SPARK_EDGE: Color = Color::hex(0xff7a1a);
const PALETTE: [Color; 2] = [Color::hex(0xd6453d), Color::hex(0x3d7bd6)];
/// Far-side limbs are this much darker, so the side view reads in depth.
const FAR_SHADE: f32 = 0.78;
/// Outlines are the fill this much darker.
const OUTLINE_SHADE: f32 = 0.55;

/// An sRGB colour with straight (not premultiplied) alpha, 8 bits a channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Color {
    /// Red.
    pub r: u8,
    /// Green.
    pub g: u8,
    /// Blue.
    pub b: u8,
    /// Alpha: 0 transparent, 255 opaque.
    pub a: u8,
}

impl Color {
    /// An opaque colour from 0xRRGGBB.
    pub const fn hex(rgb: u32) -> Color {
        Color { r: (rgb >> 16) as u8, g: (rgb >> 8) as u8, b: rgb as u8, a: 255 }
    }

    /// Each colour channel times `f` (clamped to 0..=1); alpha kept.
    pub fn shaded(self, f: f32) -> Color {
        let f = f.clamp(0.0, 1.0);
        let s = |c: u8| (c as f32 * f).round() as u8;
        Color { r: s(self.r), g: s(self.g), b: s(self.b), a: self.a }
    }
}

/// What the view shows: at least `half_height` metres above and below
/// `center` and `half_width` either side of it, and as much more as the
/// output's aspect ratio makes room for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The world point at the centre of the output, m.
    pub center: Vec2,
    /// Half the height shown, at least, m.
    pub half_height: f32,
    /// Half the width shown, at least, m.
    pub half_width: f32,
}

impl Camera {
    /// Pixels per metre on a `width` × `height` output: the larger scale
    /// that still shows both the half height and the half width.
    pub fn scale(&self, width: u32, height: u32) -> f32 {
        (height as f32 / (2.0 * self.half_height)).min(width as f32 / (2.0 * self.half_width))
    }
}

/// A shape in world coordinates (metres, y up).
#[derive(Clone, Debug, PartialEq)]
pub enum Primitive {
    /// The segment a–b swept by `radius`: round ends.
    Capsule {
        /// One end of the segment.
        a: Vec2,
        /// The other end.
        b: Vec2,
        /// The radius, m.
        radius: f32,
    },
    /// A disc.
    Circle {
        /// Its centre.
        center: Vec2,
        /// The radius, m.
        radius: f32,
    },
    /// A straight stroke `width` wide with square-cut ends.
    Line {
        /// Where the stroke starts.
        a: Vec2,
        /// Where it ends.
        b: Vec2,
        /// The stroke's width, m.
        width: f32,
    },
    /// Closed and filled.
    Polygon {
        /// The corners in order, either winding.
        points: Vec<Vec2>,
    },
}

/// A primitive filled with `fill` (a line's stroke colour), outlined
/// `OUTLINE_WIDTH` thick outside its edge when `outline` is set.
#[derive(Clone, Debug, PartialEq)]
pub struct Item {
    /// What is drawn.
    pub primitive: Primitive,
    /// Its fill (a line's stroke colour).
    pub fill: Color,
    /// Its outline's colour, if it has one.
    pub outline: Option<Color>,
}

/// A HUD rectangle, fixed to the output rather than the world: corners in
/// fractions of the output's width (x) and height (y, down from the top).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HudRect {
    /// The top-left corner, in fractions of the output.
    pub min: Vec2,
    /// The bottom-right corner, in fractions of the output.
    pub max: Vec2,
    /// Its colour.
    pub fill: Color,
}

/// A frame to draw: background, camera and items, back to front, then the
/// HUD over them.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// What shows where no item is drawn: the sky.
    pub background: Color,
    /// What part of the world the output shows.
    pub camera: Camera,
    /// The world's items, back to front.
    pub items: Vec<Item>,
    /// The HUD, drawn over the items in order.
    pub hud: Vec<HudRect>,
}

impl Scene {
    /// The arena as seen now: the ground, each fighter's links (far side
    /// first), then a cross at each fighter's centre of mass.
    pub fn of(arena: &Arena) -> Scene {
        let world = arena.world();
        let fighters = arena.fighters();
        let centers: Vec<Vec2> = fighters.iter().map(|f| f.center_of_mass(world)).collect();
        let camera = framing(world, fighters, &centers);
        // The ground, every link, two strokes a marker: room made once.
        let mut items = Vec::with_capacity(1 + fighters.len() * (LINK_COUNT + 2));
        items.push(ground(world.terrain(), &camera));
        for (i, fighter) in fighters.iter().enumerate() {
            // Each fighter wears its def's colour for its side: player 1's, or player 2's.
            push_fighter(&mut items, world, fighter, Color::hex(fighter.def().colours[i.min(1)]));
        }
        for &center in &centers {
            push_marker(&mut items, center);
        }
        Scene { background: SKY, camera, items, hud: Vec::with_capacity(4) }
    }

    /// Adds each fighter's health bar to the HUD, `health[i]` full from 0
    /// to 1; player 2's drains towards the centre from the right. A bar
    /// whose `flash` is set (just hit) shows pale.
    pub fn with_health_bars(mut self, health: [f32; 2], flash: [bool; 2]) -> Scene {
        for (i, h) in health.into_iter().enumerate() {
            let (x0, x1) = if i == 0 { BAR_X } else { (1.0 - BAR_X.1, 1.0 - BAR_X.0) };
            let full = (x1 - x0) * h.clamp(0.0, 1.0);
            let (f0, f1) = if i == 0 { (x0, x0 + full) } else { (x1 - full, x1) };
            let fill = if flash[i] { BAR_FLASH } else { PALETTE[i] };
            for (a, b, fill) in [(x0, x1, BAR_BACK), (f0, f1, fill)] {
                self.hud.push(HudRect { min: Vec2::new(a, BAR_Y.0), max: Vec2::new(b, BAR_Y.1), fill });
            }
        }
        self
    }

    /// Adds a spark over everything at each hit: `(point, size, blocked)`,
    /// `size` the star's width in metres; a blocked hit's is pale.
    pub fn with_sparks(mut self, sparks: impl IntoIterator<Item = (Vec2, f32, bool)>) -> Scene {
        for (center, size, blocked) in sparks {
            let points = (0..2 * SPARK_POINTS)
                .map(|k| {
                    let r = if k % 2 == 0 { 0.5 * size } else { 0.5 * size * SPARK_WAIST };
                    center + r * Rot::from_angle(k as f32 * std::f32::consts::PI / SPARK_POINTS as f32).rotate(Vec2::Y)
                })
                .collect();
            let fill = if blocked { SPARK_BLOCKED } else { SPARK };
            self.items.push(Item { primitive: Primitive::Polygon { points }, fill, outline: Some(SPARK_EDGE) });
        }
        self
    }

    /// The HUD as world-space polygons for a `width` × `height` output,
    /// to draw after the items: both rasterisers draw it this way.
    pub fn hud_items(&self, width: u32, height: u32) -> Vec<Item> {
        let (w, h) = (width as f32, height as f32);
        let scale = self.camera.scale(width, height);
        let world = |x: f32, y: f32| self.camera.center + Vec2::new((x - 0.5) * w, (0.5 - y) * h) / scale;
        self.hud
            .iter()
            .map(|r| Item {
                primitive: Primitive::Polygon {
                    points: vec![
                        world(r.min.x, r.min.y),
                        world(r.max.x, r.min.y),
                        world(r.max.x, r.max.y),
                        world(r.min.x, r.max.y),
                    ],
                },
                fill: r.fill,
                outline: None,
            })
            .collect()
    }

    /// Adds the debug overlay on top: each fighter's target pose drawn as a
    /// ghost at its torso (seed Figure 9-1), its support region (the span of
    /// the feet touching the ground) and the capture point its controller
    /// steps to (`Fighter::capture_point`), then every contact point with
    /// its normal.
    pub fn with_debug(mut self, arena: &Arena) -> Scene {
        let world = arena.world();
        let terrain = world.terrain();
        for fighter in arena.fighters() {
            let soles: Vec<Vec2> = [link::FOOT_L, link::FOOT_R]
                .into_iter()
                .map(|l| fighter.body(l))
                .filter(|&id| world.touches_ground(id, SUPPORT_TOLERANCE))
                .flat_map(|id| {
                    let body = world.body(id);
                    let aabb = body.shape().aabb(body.transform());
                    [aabb.min.x, aabb.max.x]
                })
                .map(|x| Vec2::new(x, terrain.height_at(x)))
                .collect();
            let (left, right) = soles.iter().fold((None::<Vec2>, None::<Vec2>), |(lo, hi), &p| {
                (
                    Some(lo.map_or(p, |q| if p.x < q.x { p } else { q })),
                    Some(hi.map_or(p, |q| if p.x > q.x { p } else { q })),
                )
            });
            if let (Some(a), Some(b)) = (left, right) {
                let line = Primitive::Line { a, b, width: SUPPORT_WIDTH };
                self.items.push(Item { primitive: line, fill: SUPPORT, outline: None });
            }
            let dot = Primitive::Circle { center: fighter.capture_point(world), radius: CAPTURE_RADIUS };
            self.items.push(Item { primitive: dot, fill: CAPTURE, outline: Some(MARKER_OUTLINE) });
            // Where a stepping foot is headed: its ankle's landing point
            // (the controller works in the facing frame: x is mirrored).
            for leg in fighter.controller().legs() {
                if let Leg::Swing { to, .. } = *leg {
                    let at = Vec2::new(fighter.facing() * to.x, to.y);
                    let dot = Primitive::Circle { center: at, radius: CAPTURE_RADIUS };
                    self.items.push(Item { primitive: dot, fill: STEP_TARGET, outline: Some(MARKER_OUTLINE) });
                }
            }
        }
        for i in 0..arena.fighters().len() {
            self = self.with_ghost(arena, i);
        }
        for fighter in arena.fighters() {
            push_joint_limits(&mut self.items, world, fighter);
        }
        for (point, normal) in world.contact_points() {
            let line = Primitive::Line { a: point, b: point + NORMAL_LENGTH * normal, width: MARKER_WIDTH };
            self.items.push(Item { primitive: line, fill: CONTACT, outline: None });
            let dot = Primitive::Circle { center: point, radius: CONTACT_RADIUS };
            self.items.push(Item { primitive: dot, fill: CONTACT, outline: Some(MARKER_OUTLINE) });
        }
        self
    }

    /// Adds fighter `i`'s target pose (the servos' targets, by forward
    /// kinematics) as a translucent ghost at its torso, over everything so
    /// far; nothing for a fighter the arena does not have. The debug
    /// overlay draws one per fighter; the script editor one alone.
    pub fn with_ghost(mut self, arena: &Arena, i: usize) -> Scene {
        let Some(fighter) = arena.fighters().get(i) else { return self };
        let torso = arena.world().body(fighter.body(0)).position();
        let plan = fighter.plan();
        for (link, local) in forward_kinematics(plan, fighter.target(), Vec2::ZERO).into_iter().enumerate() {
            let xf = facing_to_world(local, fighter.facing(), torso);
            self.items.push(Item { primitive: primitive(&plan.links[link].shape, xf), fill: GHOST, outline: None });
        }
        self
    }

    /// `alpha` of the way from `prev` to `self` (0 gives `prev`), for drawing
    /// between two simulation steps. Items pair up by index; where a pair
    /// differs in kind or point count (the ground's extent, contacts that
    /// came or went) the current item is drawn as it is.
    pub fn lerp_from(&self, prev: &Scene, alpha: f32) -> Scene {
        let mix = |a: Vec2, b: Vec2| a.lerp(b, alpha);
        let camera = Camera {
            center: mix(prev.camera.center, self.camera.center),
            half_height: prev.camera.half_height + (self.camera.half_height - prev.camera.half_height) * alpha,
            half_width: prev.camera.half_width + (self.camera.half_width - prev.camera.half_width) * alpha,
        };
        let items = self
            .items
            .iter()
            .enumerate()
            .map(|(i, item)| {
                let primitive = match (prev.items.get(i).map(|p| &p.primitive), &item.primitive) {
                    (Some(Primitive::Capsule { a: a0, b: b0, .. }), &Primitive::Capsule { a, b, radius }) => {
                        Primitive::Capsule { a: mix(*a0, a), b: mix(*b0, b), radius }
                    }
                    (Some(Primitive::Circle { center: c0, .. }), &Primitive::Circle { center, radius }) => {
                        Primitive::Circle { center: mix(*c0, center), radius }
                    }
                    (Some(Primitive::Line { a: a0, b: b0, .. }), &Primitive::Line { a, b, width }) => {
                        Primitive::Line { a: mix(*a0, a), b: mix(*b0, b), width }
                    }
                    (Some(Primitive::Polygon { points: p0 }), Primitive::Polygon { points })
                        if p0.len() == points.len() =>
                    {
                        Primitive::Polygon { points: p0.iter().zip(points).map(|(&a, &b)| mix(a, b)).collect() }
                    }
                    (_, other) => other.clone(),
                };
                Item { primitive, ..item.clone() }
            })
            .collect();
        Scene { background: self.background, camera, items, hud: self.hud.clone() }
    }
}

/// Each joint's range of motion as a wedge around it, and a needle along
/// the child link. The world joint holds the limits as built (mirrored for
/// a fighter facing −x) relative to its reference angle.
fn push_joint_limits(items: &mut Vec<Item>, world: &World, fighter: &Fighter) {
    for &id in fighter.joints() {
        let joint = world.joint(id);
        let def = joint.def();
        let Some((lo, hi)) = def.limits else { continue };
        let (parent, child) = (world.body(def.body_a), world.body(def.body_b));
        let base = parent.angle() + def.reference_angle;
        let center = joint.anchor(world.bodies());
        let at = |angle: f32| center + LIMIT_RADIUS * Rot::from_angle(angle).rotate(Vec2::X);
        let steps = ((hi - lo) / ARC_STEP).ceil().max(1.0) as usize;
        let mut points = vec![center];
        points.extend((0..=steps).map(|k| at(base + lo + (hi - lo) * k as f32 / steps as f32)));
        items.push(Item { primitive: Primitive::Polygon { points }, fill: LIMIT_RANGE, outline: None });
        let q = joint.angle(world.bodies());
        let needle = if q < lo + AT_LIMIT || q > hi - AT_LIMIT { LIMIT_HIT } else { LIMIT_NEEDLE };
        let line = Primitive::Line { a: center, b: at(child.angle()), width: MARKER_WIDTH };
        items.push(Item { primitive: line, fill: needle, outline: None });
    }
}

/// Centred between the fighters' centres of mass (raised to keep at most
/// `GROUND_BAND` of ground in view), tall and wide enough for every one of
/// their bodies plus a margin.
/// `centers`: each fighter's centre of mass.
fn framing(world: &World, fighters: &[Fighter], centers: &[Vec2]) -> Camera {
    let terrain = world.terrain();
    if fighters.is_empty() {
        let center = Vec2::new(0.0, terrain.height_at(0.0) + EMPTY_CENTER_HEIGHT);
        return Camera { center, half_height: MIN_HALF_HEIGHT, half_width: MIN_HALF_HEIGHT };
    }
    let mut center = centers.iter().sum::<Vec2>() / fighters.len() as f32;
    center.y = center.y.max(terrain.height_at(center.x) + MIN_HALF_HEIGHT - GROUND_BAND);
    let reach = fighters
        .iter()
        .flat_map(|f| f.bodies().iter())
        .map(|&id| {
            let body = world.body(id);
            let aabb = body.shape().aabb(body.transform());
            (aabb.min - center).abs().max((aabb.max - center).abs())
        })
        .fold(Vec2::ZERO, Vec2::max);
    // Outputs 4:3 and wider fit by the height; narrower ones (a phone held
    // upright) by the width, showing more sky and ground.
    let half_height = MIN_HALF_HEIGHT.max(reach.y + MARGIN).max((reach.x + MARGIN) / FIT_ASPECT);
    Camera { center, half_height, half_width: reach.x + MARGIN }
}

/// The solid below the terrain line across the reachable view, its surface
/// outlined as a grass edge. It extends past every edge of the view so the
/// outline shows only along the surface.
fn ground(terrain: &Terrain, camera: &Camera) -> Item {
    let reach = GROUND_REACH * camera.half_height.max(camera.half_width);
    let (x0, x1) = (camera.center.x - reach, camera.center.x + reach);
    let points = terrain.points();
    let lo = points.partition_point(|p| p.x <= x0);
    let hi = points.partition_point(|p| p.x < x1).max(lo);
    let mut surface = Vec::with_capacity(hi - lo + 4);
    surface.push(Vec2::new(x0, terrain.height_at(x0)));
    surface.extend_from_slice(&points[lo..hi]);
    surface.push(Vec2::new(x1, terrain.height_at(x1)));
    let lowest = surface.iter().map(|p| p.y).fold(camera.center.y, f32::min);
    let bottom = lowest - reach;
    surface.push(Vec2::new(x1, bottom));
    surface.push(Vec2::new(x0, bottom));
    Item { primitive: Primitive::Polygon { points: surface }, fill: GROUND, outline: Some(GRASS) }
}

/// Far limbs behind the body, near arms in front of it.
fn depth(name: &str) -> u8 {
    if name.ends_with("_r") {
        0
    } else if name.contains("arm") {
        2
    } else {
        1
    }
}

/// Each link's depth, and the links in drawing order (by depth, stable):
/// worked out from the names once.
static DRAWING: std::sync::LazyLock<([u8; LINK_COUNT], [usize; LINK_COUNT])> = std::sync::LazyLock::new(|| {
    let depths = LINK_NAMES.map(depth);
    let mut order: [usize; LINK_COUNT] = std::array::from_fn(|i| i);
    order.sort_by_key(|&i| depths[i]);
    (depths, order)
});

fn push_fighter(items: &mut Vec<Item>, world: &World, fighter: &Fighter, color: Color) {
    let (depths, order) = &*DRAWING;
    for &link in order {
        let body = world.body(fighter.body(link));
        let fill = if depths[link] == 0 { color.shaded(FAR_SHADE) } else { color };
        items.push(Item {
            primitive: primitive(body.shape(), body.transform()),
            fill,
            outline: Some(fill.shaded(OUTLINE_SHADE)),
        });
    }
}

fn primitive(shape: &Shape, xf: Transform) -> Primitive {
    match *shape {
        Shape::Circle { radius } => Primitive::Circle { center: xf.p, radius },
        Shape::Capsule { half_length, radius } => Primitive::Capsule {
            a: xf.apply(Vec2::new(-half_length, 0.0)),
            b: xf.apply(Vec2::new(half_length, 0.0)),
            radius,
        },
        Shape::Box { half_extents: e } => Primitive::Polygon {
            points: [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                .iter()
                .map(|&(sx, sy)| xf.apply(Vec2::new(sx * e.x, sy * e.y)))
                .collect(),
        },
    }
}

fn push_marker(items: &mut Vec<Item>, com: Vec2) {
    for d in [Vec2::X, Vec2::Y] {
        items.push(Item {
            primitive: Primitive::Line { a: com - MARKER_SIZE * d, b: com + MARKER_SIZE * d, width: MARKER_WIDTH },
            fill: MARKER,
            outline: Some(MARKER_OUTLINE),
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arena::Spawn;

    fn two_fighters() -> Arena {
        let spawns = [Spawn::new(-0.8, 1.0), Spawn::new(0.8, -1.0)];
        Arena::new(Terrain::flat(20.0), &spawns)
    }

    #[test]
    fn every_aspect_ratio_shows_both_fighters_whole_with_a_margin() {
        // Fighters 1.6 m and 3 m apart, on outputs from a phone held
        // upright to a wide desktop: every body inside the output, 0.2 m
        // clear of its edges.
        for gap in [1.6, 3.0] {
            let arena = Arena::new(Terrain::flat(20.0), &[Spawn::new(-gap / 2.0, 1.0), Spawn::new(gap / 2.0, -1.0)]);
            let camera = Scene::of(&arena).camera;
            for (w, h) in [(390, 844), (360, 740), (844, 390), (1280, 720), (800, 800), (2560, 720)] {
                let scale = camera.scale(w, h);
                let half = Vec2::new(w as f32, h as f32) / (2.0 * scale);
                for f in arena.fighters() {
                    for &id in f.bodies() {
                        let body = arena.world().body(id);
                        let aabb = body.shape().aabb(body.transform());
                        let (lo, hi) = (aabb.min - camera.center, aabb.max - camera.center);
                        let clear = (half - hi.abs().max(lo.abs())).min_element();
                        assert!(clear > 0.2, "{w}x{h}, gap {gap}: a body only {clear:.2} m from the edge");
                    }
                }
            }
        }
    }

    fn fighter_colors(i: usize) -> [Color; 2] {
        [PALETTE[i], PALETTE[i].shaded(FAR_SHADE)]
    }

    #[test]
    fn two_fighters_give_24_links_framed_with_both_centres_of_mass() {
        let arena = two_fighters();
        let scene = Scene::of(&arena);
        for i in 0..2 {
            let links: Vec<&Item> = scene.items.iter().filter(|it| fighter_colors(i).contains(&it.fill)).collect();
            assert_eq!(links.len(), 12, "fighter {i}");
            let heads = links.iter().filter(|it| matches!(it.primitive, Primitive::Circle { .. })).count();
            assert_eq!(heads, 1, "fighter {i}");
        }
        let is_link = |it: &&Item| matches!(it.primitive, Primitive::Capsule { .. } | Primitive::Circle { .. });
        assert_eq!(scene.items.iter().filter(is_link).count(), 24);

        let cam = scene.camera;
        assert!(cam.half_height >= MIN_HALF_HEIGHT);
        for f in arena.fighters() {
            let d = (f.center_of_mass(arena.world()) - cam.center).abs();
            assert!(d.y < cam.half_height && d.x < cam.half_height * FIT_ASPECT, "{d} vs {}", cam.half_height);
        }
    }

    #[test]
    fn far_limbs_come_before_the_body_and_far_apart_fighters_widen_the_view() {
        let scene = Scene::of(&two_fighters());
        let far = PALETTE[0].shaded(FAR_SHADE);
        let first_near = scene.items.iter().position(|it| it.fill == PALETTE[0]).unwrap();
        let last_far = scene.items.iter().rposition(|it| it.fill == far).unwrap();
        assert!(last_far < first_near);

        let spawns = [Spawn::new(-6.0, 1.0), Spawn::new(6.0, -1.0)];
        let wide = Scene::of(&Arena::new(Terrain::flat(20.0), &spawns));
        assert!(wide.camera.half_height * FIT_ASPECT > 6.0 + MARGIN);
    }

    #[test]
    fn lerp_goes_from_the_previous_scene_to_the_current_one() {
        let mut arena = two_fighters();
        let before = Scene::of(&arena);
        for _ in 0..20 {
            arena.push(0, 0, Vec2::new(30.0, 0.0));
            arena.step();
        }
        let after = Scene::of(&arena);
        assert_eq!(after.lerp_from(&before, 0.0), before);
        assert_eq!(after.lerp_from(&before, 1.0), after);
        let half = after.lerp_from(&before, 0.5);
        let centers = |s: &Scene| match s
            .items
            .iter()
            .find(|it| matches!(it.primitive, Primitive::Circle { .. }))
            .unwrap()
            .primitive
        {
            Primitive::Circle { center, .. } => center,
            _ => unreachable!(),
        };
        assert!((centers(&half) - 0.5 * (centers(&before) + centers(&after))).length() < 1e-5);
    }

    #[test]
    fn the_debug_overlay_adds_ghosts_support_regions_and_capture_points() {
        let mut arena = two_fighters();
        let plain = Scene::of(&arena);
        let debug = Scene::of(&arena).with_debug(&arena);
        let count = |s: &Scene, c: Color| s.items.iter().filter(|it| it.fill == c).count();
        assert_eq!(count(&debug, GHOST), 2 * LINK_COUNT);
        assert_eq!(count(&debug, SUPPORT), 0, "no contacts before the first step");
        assert_eq!(debug.items[..plain.items.len()], plain.items[..]);
        // Just spawned in its target pose, fighter 0's ghost torso lies on its torso.
        let ends = |p: &Primitive| match *p {
            Primitive::Capsule { a, b, .. } | Primitive::Line { a, b, .. } => (a, b),
            _ => panic!("not a segment"),
        };
        let torso = ends(&plain.items.iter().find(|it| it.fill == PALETTE[0]).unwrap().primitive);
        let ghost = ends(&debug.items.iter().find(|it| it.fill == GHOST).unwrap().primitive);
        assert!((torso.0 - ghost.0).length() < 1e-3 && (torso.1 - ghost.1).length() < 1e-3, "{torso:?} vs {ghost:?}");

        // Standing: both feet support each fighter, whose centre of mass
        // lies above its support region; each has a capture point.
        for _ in 0..50 {
            arena.step();
        }
        let debug = Scene::of(&arena).with_debug(&arena);
        assert_eq!((count(&debug, SUPPORT), count(&debug, CAPTURE)), (2, 2));
        let supports: Vec<_> =
            debug.items.iter().filter(|it| it.fill == SUPPORT).map(|it| ends(&it.primitive)).collect();
        for (i, f) in arena.fighters().iter().enumerate() {
            let x = f.center_of_mass(arena.world()).x;
            let (a, b) = supports[i];
            assert!(a.x < x && x < b.x, "fighter {i}: COM x {x} outside {a}..{b}");
        }
    }

    #[test]
    fn a_ghost_alone_is_one_fighters_target_pose_and_nothing_else() {
        let arena = two_fighters();
        let plain = Scene::of(&arena);
        let debug = Scene::of(&arena).with_debug(&arena);
        let ghosts = |s: &Scene| s.items.iter().filter(|it| it.fill == GHOST).cloned().collect::<Vec<_>>();
        for i in 0..2 {
            let ghost = Scene::of(&arena).with_ghost(&arena, i);
            assert_eq!(ghost.items.len(), plain.items.len() + LINK_COUNT, "fighter {i}: its 12 links, no overlay");
            assert_eq!(ghost.items[..plain.items.len()], plain.items[..]);
            // The same ghost as the debug overlay draws for that fighter.
            assert_eq!(ghosts(&ghost)[..], ghosts(&debug)[i * LINK_COUNT..(i + 1) * LINK_COUNT]);
        }
        assert_eq!(Scene::of(&arena).with_ghost(&arena, 2), plain, "no third fighter, no ghost");
    }

    #[test]
    fn the_overlays_capture_point_is_the_one_the_controller_steps_to() {
        // Both shoved towards -x: each capture point runs ahead of its centre
        // of mass by v·√(h/g), whichever way the fighter faces.
        let mut arena = two_fighters();
        for _ in 0..50 {
            arena.step();
        }
        for i in 0..2 {
            arena.push(i, link::TORSO, Vec2::new(-25.0, 0.0));
        }
        for _ in 0..5 {
            arena.step();
        }
        let debug = Scene::of(&arena).with_debug(&arena);
        let dots: Vec<Vec2> = debug
            .items
            .iter()
            .filter(|it| it.fill == CAPTURE)
            .map(|it| match it.primitive {
                Primitive::Circle { center, .. } => center,
                _ => panic!("a capture point is a dot"),
            })
            .collect();
        assert_eq!(dots.len(), 2);
        let world = arena.world();
        for (f, dot) in arena.fighters().iter().zip(dots) {
            assert_eq!(dot, f.capture_point(world));
            let (com, v) = (f.center_of_mass(world), f.center_of_mass_velocity(world));
            let lead = (dot.x - com.x) / v.x;
            let (low, high) = ((0.3f32 / 9.81).sqrt(), (1.2f32 / 9.81).sqrt());
            assert!(v.x < -0.1 && (low..=high).contains(&lead), "facing {}: lead {lead} s at {v}", f.facing());
        }
    }

    #[test]
    fn the_debug_overlay_marks_where_a_stepping_foot_will_land() {
        let mut arena = two_fighters();
        let count =
            |arena: &Arena| Scene::of(arena).with_debug(arena).items.iter().filter(|it| it.fill == STEP_TARGET).count();
        assert_eq!(count(&arena), 0, "no step yet");
        arena.act(0, crate::character::Action::StepForward);
        let mut seen = false;
        for _ in 0..60 {
            arena.step();
            seen |= count(&arena) == 1;
        }
        assert!(seen, "a step forward shows its landing point");
    }
}
