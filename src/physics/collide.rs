//! Contact generation as pure functions.
//!
//! Every shape is seen the way Box2D v3 sees it: a convex core (a point, a
//! segment or a quad) inflated by a radius. Round pairs use segment closest
//! points, anything with a box uses SAT plus reference-face clipping, and the
//! ground tests shape cores against the polyline and polyline peaks against
//! the shape.

use crate::math::{cross, Transform, Vec2};
use crate::physics::shape::{Aabb, Shape};
use crate::physics::terrain::{Features, Terrain};

/// The most contact points between one pair of shapes.
pub const MAX_MANIFOLD_POINTS: usize = 4;

/// One contact point between two shapes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ManifoldPoint {
    /// World space, midway between the two surfaces, m.
    pub point: Vec2,
    /// Unit, world space, pointing from shape A to shape B.
    pub normal: Vec2,
    /// Signed distance between the surfaces along `normal`, m; negative = overlap.
    pub separation: f32,
    /// Names the touching features, so it stays the same from step to step
    /// while they keep touching (for warm starting); unique within a manifold.
    pub id: u32,
}

/// The contact points between two shapes: the first `count` of `points`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Manifold {
    /// Storage for the points; those past `count` are unused.
    pub points: [ManifoldPoint; MAX_MANIFOLD_POINTS],
    /// How many points there are.
    pub count: usize,
}

impl Manifold {
    /// The points in use.
    pub fn points(&self) -> &[ManifoldPoint] {
        &self.points[..self.count]
    }

    /// Adds a point if it is speculative-close and finite; the finiteness
    /// check is the last line of defence against NaN poses or sizes.
    fn add(&mut self, point: Vec2, normal: Vec2, separation: f32, id: u32, margin: f32) {
        if self.count < MAX_MANIFOLD_POINTS
            && separation < margin
            && separation.is_finite()
            && point.is_finite()
            && normal.is_finite()
        {
            self.points[self.count] = ManifoldPoint { point, normal, separation, id };
            self.count += 1;
        }
    }
}

/// Box2D's linear slop: below this, geometry counts as touching.
const LINEAR_SLOP: f32 = 0.005;
/// Segments and distances shorter than this are treated as zero.
const LENGTH_EPS: f32 = 1.0e-6;
/// |sin| of the angle under which two capsules lie flat on each other (≈ 5.7°).
const PARALLEL_SIN: f32 = 0.1;
/// A capsule pair only gets two points when its closest-point normal is
/// this close to the reference segment's normal (not an end-cap contact).
const FACE_COS: f32 = 0.99;
/// Ground candidates closer than this to a kept point add nothing.
const MIN_SPREAD: f32 = 2.0 * LINEAR_SLOP;
/// Ground candidates kept before reduction (the shallowest are dropped).
const MAX_CANDIDATES: usize = 16;
/// Keeps absurd sizes from overflowing to infinity in products.
const MAX_SIZE: f32 = 1.0e6;
/// Feature number for "the interior of an edge" in ids.
const FACE: u32 = 0xFF;

#[inline]
fn make_id(feature_a: u32, feature_b: u32) -> u32 {
    (feature_a << 8) | (feature_b & 0xFF)
}

#[inline]
fn left_perp(v: Vec2) -> Vec2 {
    Vec2::new(-v.y, v.x)
}

#[inline]
fn right_perp(v: Vec2) -> Vec2 {
    Vec2::new(v.y, -v.x)
}

/// Negative and NaN sizes read as zero.
#[inline]
fn size(x: f32) -> f32 {
    if x > 0.0 {
        x.min(MAX_SIZE)
    } else {
        0.0
    }
}

/// A shape's convex core in world orientation, positioned relative to some
/// origin: 1 vertex (circle), 2 (capsule) or 4 (box, counter-clockwise).
/// Edge `i` runs from `v[i]` to `v[i + 1]` with outward unit normal `n[i]`.
#[derive(Clone, Copy, Debug)]
struct Core {
    v: [Vec2; 4],
    n: [Vec2; 4],
    count: usize,
    radius: f32,
}

impl Core {
    fn new(shape: &Shape, xf: Transform, origin: Vec2) -> Core {
        let p = xf.p - origin;
        // Normalised so that a slightly non-unit rotation cannot scale the shape.
        let ax = xf.q.rotate(Vec2::X).normalize_or(Vec2::X);
        let point = |radius: f32| Core { v: [p; 4], n: [Vec2::ZERO; 4], count: 1, radius: size(radius) };
        match *shape {
            Shape::Circle { radius } => point(radius),
            Shape::Capsule { half_length, radius } => {
                let h = size(half_length);
                if 2.0 * h < LENGTH_EPS {
                    return point(radius);
                }
                let n0 = right_perp(ax);
                Core {
                    v: [p - h * ax, p + h * ax, p, p],
                    n: [n0, -n0, Vec2::ZERO, Vec2::ZERO],
                    count: 2,
                    radius: size(radius),
                }
            }
            Shape::Box { half_extents } => {
                let ay = left_perp(ax);
                let hx = size(half_extents.x) * ax;
                let hy = size(half_extents.y) * ay;
                Core {
                    v: [p - hx - hy, p + hx - hy, p + hx + hy, p - hx + hy],
                    n: [-ay, ax, ay, -ax],
                    count: 4,
                    radius: 0.0,
                }
            }
        }
    }

    /// The core's segment (both ends equal for a point).
    #[inline]
    fn segment(&self) -> (Vec2, Vec2) {
        (self.v[0], self.v[self.count - 1])
    }

    #[inline]
    fn next(&self, i: usize) -> usize {
        if i + 1 == self.count {
            0
        } else {
            i + 1
        }
    }
}

/// Closest points of segments p1–q1 and p2–q2 (Box2D's b2SegmentDistance):
/// fractions along each, the points, and their squared distance.
struct Closest {
    f1: f32,
    f2: f32,
    c1: Vec2,
    c2: Vec2,
    dist_sq: f32,
}

fn closest_points(p1: Vec2, q1: Vec2, p2: Vec2, q2: Vec2) -> Closest {
    let d1 = q1 - p1;
    let d2 = q2 - p2;
    let r = p1 - p2;
    let dd1 = d1.dot(d1);
    let dd2 = d2.dot(d2);
    let rd1 = r.dot(d1);
    let rd2 = r.dot(d2);
    let eps = f32::EPSILON * f32::EPSILON;
    let (mut f1, mut f2) = (0.0, 0.0);
    if dd1 < eps || dd2 < eps {
        if dd1 >= eps {
            f1 = (-rd1 / dd1).clamp(0.0, 1.0);
        } else if dd2 >= eps {
            f2 = (rd2 / dd2).clamp(0.0, 1.0);
        }
    } else {
        let d12 = d1.dot(d2);
        let denom = dd1 * dd2 - d12 * d12;
        // Parallel segments: any f1 works, start from p1.
        f1 = if denom != 0.0 { ((d12 * rd2 - rd1 * dd2) / denom).clamp(0.0, 1.0) } else { 0.0 };
        f2 = (d12 * f1 + rd2) / dd2;
        if f2 < 0.0 {
            f2 = 0.0;
            f1 = (-rd1 / dd1).clamp(0.0, 1.0);
        } else if f2 > 1.0 {
            f2 = 1.0;
            f1 = ((d12 - rd1) / dd1).clamp(0.0, 1.0);
        }
    }
    let c1 = p1 + f1 * d1;
    let c2 = p2 + f2 * d2;
    Closest { f1, f2, c1, c2, dist_sq: c1.distance_squared(c2) }
}

/// Feature id of a closest point on a segment: end 0, end 1, or the interior.
#[inline]
fn segment_feature(f: f32, degenerate: bool) -> u32 {
    if degenerate || f == 0.0 {
        0
    } else if f == 1.0 {
        1
    } else {
        FACE
    }
}

/// Separating axis for two segments whose cores touch or cross, where the
/// closest points give no direction. The Minkowski difference of two
/// segments is a parallelogram with the segments' normals as its face
/// normals, so the better of those is the exact minimum translation.
/// Returns the normal, the core separation along it, and the point midway
/// between the cores at the deepest end (so swapping A and B gives the
/// same point).
fn crossing_axis(a1: Vec2, a2: Vec2, b1: Vec2, b2: Vec2) -> (Vec2, f32, Vec2) {
    let toward_b = 0.5 * (b1 + b2) - 0.5 * (a1 + a2);
    let sep = |n: Vec2| n.dot(b1).min(n.dot(b2)) - n.dot(a1).max(n.dot(a2));
    let mut best: Option<(Vec2, f32, Vec2)> = None;
    for (d, from_a) in [(a2 - a1, true), (b2 - b1, false)] {
        let len = d.length();
        if len < LENGTH_EPS {
            continue;
        }
        let axis = left_perp(d) / len;
        let (sp, sm) = (sep(axis), sep(-axis));
        // Equal depths either way (a symmetric cross): push B away from A.
        let (n, s) = if sp > sm || (sp == sm && axis.dot(toward_b) >= 0.0) { (axis, sp) } else { (-axis, sm) };
        if best.is_none_or(|b| s > b.1) {
            // The deepest end of the other segment, halfway back to this face.
            let mid = if from_a {
                (if n.dot(b1) <= n.dot(b2) { b1 } else { b2 }) - 0.5 * s * n
            } else {
                (if n.dot(a1) >= n.dot(a2) { a1 } else { a2 }) + 0.5 * s * n
            };
            best = Some((n, s, mid));
        }
    }
    best.unwrap_or_else(|| {
        // Two points: only the offset between them (if any) has a direction.
        let n = toward_b.normalize_or(Vec2::Y);
        (n, toward_b.dot(n), 0.5 * (a1 + b1))
    })
}

/// Circle/capsule against circle/capsule.
fn collide_round(a: &Core, b: &Core, margin: f32) -> Manifold {
    let mut m = Manifold::default();
    let (a1, a2) = a.segment();
    let (b1, b2) = b.segment();
    let (ra, rb) = (a.radius, b.radius);
    let cl = closest_points(a1, a2, b1, b2);
    let reach = ra + rb + margin;
    if reach > 0.0 && cl.dist_sq >= reach * reach {
        return m;
    }
    let dist = cl.dist_sq.sqrt();
    let (normal, core_sep, mid) = if dist > LENGTH_EPS {
        ((cl.c2 - cl.c1) / dist, dist, 0.5 * (cl.c1 + cl.c2))
    } else {
        crossing_axis(a1, a2, b1, b2)
    };

    let (da, db) = (a2 - a1, b2 - b1);
    let (la, lb) = (da.length(), db.length());
    if la >= LENGTH_EPS && lb >= LENGTH_EPS {
        let (ua, ub) = (da / la, db / lb);
        let face = left_perp(ua);
        let along = normal.dot(face);
        if cross(ua, ub).abs() < PARALLEL_SIN && along.abs() > FACE_COS {
            let n = if along < 0.0 { -face } else { face };
            clip_round(&mut m, a1, ua, la, b1, b2, n, ra, rb, margin);
            if m.count > 0 {
                return m;
            }
        }
    }

    let id = make_id(segment_feature(cl.f1, la < LENGTH_EPS), segment_feature(cl.f2, lb < LENGTH_EPS));
    m.add(mid + 0.5 * (ra - rb) * normal, normal, core_sep - ra - rb, id, margin);
    m
}

/// Two points for capsules lying on each other (as b2CollideCapsules): B's
/// segment clipped to A's extent, each end measured along A's face normal.
#[allow(clippy::too_many_arguments)]
fn clip_round(
    m: &mut Manifold,
    a1: Vec2,
    ua: Vec2,
    la: f32,
    b1: Vec2,
    b2: Vec2,
    n: Vec2,
    ra: f32,
    rb: f32,
    margin: f32,
) {
    let (t1, t2) = ((b1 - a1).dot(ua), (b2 - a1).dot(ua));
    let ((tl, vl, fl), (tu, vu, fu)) = if t1 <= t2 { ((t1, b1, 0), (t2, b2, 1)) } else { ((t2, b2, 1), (t1, b1, 0)) };
    if !(tu > 0.0 && tl < la) {
        return;
    }
    let span = tu - tl;
    let (lower, lower_id) =
        if tl < 0.0 && span > 0.0 { (vl.lerp(vu, -tl / span), make_id(0, FACE)) } else { (vl, make_id(FACE, fl)) };
    let (upper, upper_id) =
        if tu > la && span > 0.0 { (vl.lerp(vu, (la - tl) / span), make_id(1, FACE)) } else { (vu, make_id(FACE, fu)) };
    // A sliver of overlap is better served by the single closest point.
    if (upper - lower).dot(ua) <= LINEAR_SLOP {
        return;
    }
    for (v, id) in [(lower, lower_id), (upper, upper_id)] {
        let core = (v - a1).dot(n);
        m.add(v + 0.5 * (ra - rb - core) * n, n, core - ra - rb, id, margin);
    }
}

/// Where a point lies relative to a polygon core (Box2D's polygon-circle
/// test): the unit normal from the polygon towards the point, the distance
/// from the core along it (negative inside), and the feature (edge `i`, or
/// vertex `i` as `4 + i`).
fn point_polygon(poly: &Core, c: Vec2) -> (Vec2, f32, u32) {
    let mut best = 0;
    let mut s = f32::MIN;
    for i in 0..poly.count {
        let si = poly.n[i].dot(c - poly.v[i]);
        if si > s {
            s = si;
            best = i;
        }
    }
    if s > LENGTH_EPS {
        let i2 = poly.next(best);
        let (v1, v2) = (poly.v[best], poly.v[i2]);
        let e = v2 - v1;
        // Beyond an end of the nearest face: the vertex is closest. Its
        // distance is at least `s`, so the division is safe.
        for (v, i, toward) in [(v1, best, e), (v2, i2, -e)] {
            if (c - v).dot(toward) < 0.0 {
                let d = c - v;
                let dist = d.length();
                return (d / dist, dist, 4 + i as u32);
            }
        }
    }
    (poly.n[best], s, best as u32)
}

/// A polygon against a circle (or zero-length capsule) centred at `c`.
fn collide_polygon_circle(poly: &Core, c: Vec2, r: f32, circle_is_a: bool, margin: f32) -> Manifold {
    let mut m = Manifold::default();
    let (n, core_dist, feature) = point_polygon(poly, c);
    let point = c + 0.5 * (poly.radius - r - core_dist) * n;
    let separation = core_dist - poly.radius - r;
    if circle_is_a {
        m.add(point, -n, separation, make_id(0, feature), margin);
    } else {
        m.add(point, n, separation, make_id(feature, 0), margin);
    }
    m
}

/// The edge of `p1` along which `p2` is most separated, and that separation.
fn max_separation(p1: &Core, p2: &Core) -> (usize, f32) {
    let mut best = 0;
    let mut max = f32::MIN;
    for i in 0..p1.count {
        let (n, v) = (p1.n[i], p1.v[i]);
        let si = p2.v[..p2.count].iter().fold(f32::MAX, |s, &w| s.min(n.dot(w - v)));
        if si > max {
            max = si;
            best = i;
        }
    }
    (best, max)
}

/// Polygon cores (box or capsule, at least one a box) against each other,
/// after Box2D v3's b2CollidePolygons.
fn collide_polygons(a: &Core, b: &Core, margin: f32) -> Manifold {
    let (edge_a, sep_a) = max_separation(a, b);
    let (edge_b, sep_b) = max_separation(b, a);
    let radius = a.radius + b.radius;
    if sep_a - radius > margin || sep_b - radius > margin {
        return Manifold::default();
    }
    // Prefer A's face unless B's is clearly better, so resting contacts do
    // not flicker between reference faces.
    let flip = sep_b > sep_a + 0.1 * LINEAR_SLOP;
    let (p1, p2, i11) = if flip { (b, a, edge_b) } else { (a, b, edge_a) };
    let n1 = p1.n[i11];
    let mut i21 = 0;
    let mut min_dot = f32::MAX;
    for i in 0..p2.count {
        let d = n1.dot(p2.n[i]);
        if d < min_dot {
            min_dot = d;
            i21 = i;
        }
    }
    let (i12, i22) = (p1.next(i11), p2.next(i21));

    // Separated cores touching only through their radii: if the closest
    // features are two vertices, the contact normal runs between them.
    if sep_a.max(sep_b) > 0.1 * LINEAR_SLOP {
        let cl = closest_points(p1.v[i11], p1.v[i12], p2.v[i21], p2.v[i22]);
        let end = |f: f32, i0: usize, i1: usize| {
            if f == 0.0 {
                Some(i0)
            } else if f == 1.0 {
                Some(i1)
            } else {
                None
            }
        };
        if let (Some(k1), Some(k2)) = (end(cl.f1, i11, i12), end(cl.f2, i21, i22)) {
            let mut m = Manifold::default();
            // At least the SAT separation, which is positive here.
            let dist = cl.dist_sq.sqrt();
            let n = (cl.c2 - cl.c1) / dist;
            let point = cl.c1 + 0.5 * (p1.radius - p2.radius + dist) * n;
            let (normal, id) =
                if flip { (-n, make_id(k2 as u32, k1 as u32)) } else { (n, make_id(k1 as u32, k2 as u32)) };
            m.add(point, normal, dist - radius, id, margin);
            return m;
        }
    }
    clip_polygons(p1, p2, i11, i12, i21, i22, flip, margin)
}

/// Clips incident edge i21–i22 of `p2` to the side planes of reference edge
/// i11–i12 of `p1` (Box2D's b2ClipPolygons); `flip` means `p1` is shape B.
#[allow(clippy::too_many_arguments)]
fn clip_polygons(
    p1: &Core,
    p2: &Core,
    i11: usize,
    i12: usize,
    i21: usize,
    i22: usize,
    flip: bool,
    margin: f32,
) -> Manifold {
    let (v11, v12, v21, v22) = (p1.v[i11], p1.v[i12], p2.v[i21], p2.v[i22]);
    let n = p1.n[i11];
    // The reference edge's own direction, derived from the normal so that
    // zero-size boxes still have one.
    let t = left_perp(n);
    let upper1 = (v12 - v11).dot(t);
    // The incident edge faces the other way, so v21 is its upper end.
    let upper2 = (v21 - v11).dot(t);
    let lower2 = (v22 - v11).dot(t);
    let span = upper2 - lower2;
    // Ids name what made each point: an incident vertex on the reference
    // face, or a reference vertex cutting the incident edge. Unlike Box2D's
    // (reference vertex, incident vertex) pairs these survive the incident
    // edge flipping between the two edges of a corner.
    let (lower, l1, l2) = if lower2 < 0.0 && span > f32::EPSILON {
        (v22.lerp(v21, -lower2 / span), i11 as u32, FACE)
    } else {
        (v22, FACE, i22 as u32)
    };
    let (upper, u1, u2) = if upper2 > upper1 && span > f32::EPSILON {
        (v22.lerp(v21, (upper1 - lower2) / span), i12 as u32, FACE)
    } else {
        (v21, FACE, i21 as u32)
    };

    let (r1, r2) = (p1.radius, p2.radius);
    let mut m = Manifold::default();
    for (v, k1, k2) in [(lower, l1, l2), (upper, u1, u2)] {
        let core = (v - v11).dot(n);
        let point = v + 0.5 * (r1 - r2 - core) * n;
        let (normal, id) = if flip { (-n, make_id(k2, k1)) } else { (n, make_id(k1, k2)) };
        m.add(point, normal, core - r1 - r2, id, margin);
    }
    m
}

/// Contacts between two shapes, reporting every point whose separation is
/// below `margin` (speculative contacts; margin ~ 0.02 m). Normals point
/// from A to B.
#[cfg_attr(target_arch = "wasm32", inline(never))]
pub fn collide_shapes(a: &Shape, xa: Transform, b: &Shape, xb: Transform, margin: f32) -> Manifold {
    // Work relative to A so precision follows shape size, not world position.
    let origin = xa.p;
    let ca = Core::new(a, xa, origin);
    let cb = Core::new(b, xb, origin);
    let mut m = match (ca.count, cb.count) {
        (1 | 2, 1 | 2) => collide_round(&ca, &cb, margin),
        (1, _) => collide_polygon_circle(&cb, ca.v[0], ca.radius, true, margin),
        (_, 1) => collide_polygon_circle(&ca, cb.v[0], cb.radius, false, margin),
        _ => collide_polygons(&ca, &cb, margin),
    };
    for p in &mut m.points[..m.count] {
        p.point += origin;
    }
    m
}

/// Ground candidates, bounded so a shape sunk into fine terrain costs no
/// allocation: once full, a new point replaces the shallowest if deeper.
struct Candidates {
    pts: [ManifoldPoint; MAX_CANDIDATES],
    len: usize,
    margin: f32,
}

impl Candidates {
    fn push(&mut self, point: Vec2, normal: Vec2, separation: f32, id: u32) {
        if !(separation < self.margin && separation.is_finite() && point.is_finite() && normal.is_finite()) {
            return;
        }
        let p = ManifoldPoint { point, normal, separation, id };
        if self.len < MAX_CANDIDATES {
            self.pts[self.len] = p;
            self.len += 1;
            return;
        }
        let mut worst = 0;
        for i in 1..MAX_CANDIDATES {
            if self.pts[i].separation > self.pts[worst].separation {
                worst = i;
            }
        }
        if separation < self.pts[worst].separation {
            self.pts[worst] = p;
        }
    }

    /// Keeps the deepest point, the one farthest from it, then the deepest
    /// of the rest that are not crowding a kept point.
    fn reduce(&self) -> Manifold {
        let pts = &self.pts[..self.len];
        let mut m = Manifold::default();
        if pts.len() <= MAX_MANIFOLD_POINTS {
            m.points[..pts.len()].copy_from_slice(pts);
            m.count = pts.len();
            return m;
        }
        let mut chosen = [0usize; MAX_MANIFOLD_POINTS];
        let deepest = (1..pts.len()).fold(0, |b, i| if pts[i].separation < pts[b].separation { i } else { b });
        chosen[0] = deepest;
        let mut n = 1;
        let anchor = pts[deepest].point;
        let far = |i: usize| pts[i].point.distance_squared(anchor);
        let farthest = (0..pts.len()).fold(deepest, |b, i| if far(i) > far(b) { i } else { b });
        if farthest != deepest {
            chosen[1] = farthest;
            n = 2;
        }
        while n < MAX_MANIFOLD_POINTS {
            let mut next: Option<usize> = None;
            for i in 0..pts.len() {
                let crowded = chosen[..n]
                    .iter()
                    .any(|&k| k == i || pts[k].point.distance_squared(pts[i].point) < MIN_SPREAD * MIN_SPREAD);
                if !crowded && next.is_none_or(|b| pts[i].separation < pts[b].separation) {
                    next = Some(i);
                }
            }
            match next {
                Some(i) => {
                    chosen[n] = i;
                    n += 1;
                }
                None => break,
            }
        }
        for (slot, &i) in chosen[..n].iter().enumerate() {
            m.points[slot] = pts[i];
        }
        m.count = n;
        m
    }
}

/// Ground ids: core point `k` (0..4) against feature `f`, or peak vertex `i`.
#[inline]
fn core_id(f: usize, k: usize) -> u32 {
    ((f as u32) << 3) | k as u32
}

#[inline]
fn peak_id(i: usize) -> u32 {
    ((i as u32) << 3) | 4
}

/// Core point `c` (index `k`, radius `r`) against the line of the feature
/// under it and of either neighbour whose perpendicular foot it lies over
/// (so a valley's far wall is seen).
fn core_point_contacts(g: &Features, c: Vec2, r: f32, k: usize, out: &mut Candidates) {
    let under = g.feature_under(c.x);
    for f in under.saturating_sub(1)..=(under + 1).min(g.last()) {
        let side = g.foot_side(f, c);
        let (p, n) = (g.anchor(f), g.normal(f));
        let d = (c - p).dot(n);
        if f != under {
            if side != 0 {
                continue;
            }
        } else if side != 0 && d > 0.0 {
            // Off the end of its own segment and above ground: if that end
            // is a peak, the line would claim ground that is not there
            // (the peak test measures it properly instead).
            let vertex = if side < 0 { f.wrapping_sub(1) } else { f };
            if vertex < g.pts.len() && g.is_peak(vertex) {
                continue;
            }
        }
        out.push(c - 0.5 * (d + r) * n, n, d - r, core_id(f, k));
    }
}

/// Peak vertex `i` against the shape core.
fn peak_contact(g: &Features, i: usize, core: &Core, out: &mut Candidates) {
    let v = g.pts[i];
    let nv = (g.normal(i) + g.normal(i + 1)).normalize_or(Vec2::Y);
    let (to_shape, dist) = if core.count == 4 {
        // The polygon's normal points from it to the vertex; flip it.
        let (n, d, _) = point_polygon(core, v);
        (-n, d)
    } else {
        let (s0, s1) = core.segment();
        let cl = closest_points(s0, s1, v, v);
        let dist = cl.dist_sq.sqrt();
        let n = if dist > LENGTH_EPS { (cl.c1 - v) / dist } else { Vec2::ZERO };
        (n, dist)
    };
    let (nl, nr) = (g.normal(i), g.normal(i + 1));
    let upward = to_shape.dot(nv) > 0.0;
    if upward && cross(nl, to_shape) <= 0.0 && cross(to_shape, nr) <= 0.0 {
        let sep = dist - core.radius;
        out.push(v + 0.5 * sep * to_shape, to_shape, sep, peak_id(i));
    } else {
        // Outside the peak's cone of normals the shape is sunk past the peak
        // or beside it: push along the nearest normal the ground really has
        // there, by the core's deepest point along it.
        let n = if !upward {
            nv
        } else if to_shape.dot(nl) >= to_shape.dot(nr) {
            nl
        } else {
            nr
        };
        let low = core.v[..core.count].iter().fold(f32::MAX, |s, &w| s.min((w - v).dot(n)));
        let sep = low - core.radius;
        out.push(v + 0.5 * sep * n, n, sep, peak_id(i));
    }
}

/// Could a shape lying within `bounds` come within `margin` of the ground?
/// The broad phase's test, before `collide_ground`: `false` only where no
/// separation that search measures could. Each of them, less the shape's
/// radius, is at least
///   T = (bounds' bottom − H)·ny − W·nx
/// where H is the highest vertex of the features it reads, ny the least
/// upward and nx the most sideways of their normals, and W the x-window it
/// searches (the bounds' width and the margin either side): a line's
/// distance is the height above it times its ny (or the true distance, when
/// the foot falls on the segment), and a peak's a span of at most W along x
/// and a height above it. The millimetre covers rounding; NaN bounds may touch.
pub fn may_touch_ground(ground: &Terrain, bounds: &Aabb, margin: f32) -> bool {
    let (lo, hi) = (bounds.min.x - margin, bounds.max.x + margin);
    if !(lo.is_finite() && hi.is_finite()) {
        return true;
    }
    // The whole ground's bounds first (exact on the flat), then the features'.
    let clear = |top: f32, ny: f32, nx: f32| (bounds.min.y - top) * ny - (hi - lo) * nx > margin + 1e-3;
    let whole = ground.bounds();
    if clear(whole.top, whole.ny, whole.nx) {
        return false;
    }
    let g = ground.features();
    let n = g.pts.len();
    let first = g.feature_under(lo).saturating_sub(1);
    let last = (g.feature_under(hi) + 1).min(g.last());
    let (mut top, mut ny, mut nx) = (f32::MIN, 1.0f32, 0.0f32);
    for f in first..=last {
        // Feature f runs from vertex f − 1 to vertex f (one of them at the ends).
        top = top.max(g.pts[f.saturating_sub(1)].y).max(g.pts[f.min(n - 1)].y);
        let normal = g.normal(f);
        ny = ny.min(normal.y);
        nx = nx.max(normal.x.abs());
    }
    !clear(top, ny, nx)
}

/// Contacts between the ground (shape A, static) and shape B; normals point
/// from the ground to B (upward-ish) and may differ per point on bumps.
#[cfg_attr(target_arch = "wasm32", inline(never))]
pub fn collide_ground(ground: &Terrain, b: &Shape, xb: Transform, margin: f32) -> Manifold {
    let core = Core::new(b, xb, Vec2::ZERO);
    let reach = core.radius + margin.max(0.0);
    let (lo, hi) = core.v[..core.count].iter().fold((f32::MAX, f32::MIN), |(lo, hi), w| (lo.min(w.x), hi.max(w.x)));
    let (lo, hi) = (lo - reach, hi + reach);
    // Also rejects NaN poses and sizes before they reach a search.
    if !(lo.is_finite() && hi.is_finite() && core.v[0].y.is_finite()) {
        return Manifold::default();
    }
    let g = ground.features();
    let mut out = Candidates { pts: [ManifoldPoint::default(); MAX_CANDIDATES], len: 0, margin };
    for (k, &c) in core.v[..core.count].iter().enumerate() {
        core_point_contacts(&g, c, core.radius, k, &mut out);
    }
    // Only the vertices within the shape's x-extent can touch it.
    let start = g.pts.partition_point(|p| p.x < lo);
    for i in start..g.pts.len() {
        if g.pts[i].x > hi {
            break;
        }
        if g.is_peak(i) {
            peak_contact(&g, i, &core, &mut out);
        }
    }
    out.reduce()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{cos, sin, Rot, PI};
    use crate::rng::Rng;

    const MARGIN: f32 = 0.02;

    fn xf(x: f32, y: f32, angle: f32) -> Transform {
        Transform { p: Vec2::new(x, y), q: Rot::from_angle(angle) }
    }

    fn circle(radius: f32) -> Shape {
        Shape::Circle { radius }
    }

    fn capsule(half_length: f32, radius: f32) -> Shape {
        Shape::Capsule { half_length, radius }
    }

    fn cuboid(hx: f32, hy: f32) -> Shape {
        Shape::Box { half_extents: Vec2::new(hx, hy) }
    }

    fn near(a: f32, b: f32, tol: f32) -> bool {
        (a - b).abs() <= tol
    }

    fn assert_vec(v: Vec2, x: f32, y: f32, tol: f32) {
        assert!(near(v.x, x, tol) && near(v.y, y, tol), "{v} != ({x}, {y})");
    }

    /// Finite, unit normals, unique ids, within capacity, below margin.
    fn assert_sane(m: &Manifold, margin: f32) {
        assert!(m.count <= MAX_MANIFOLD_POINTS);
        for (i, p) in m.points().iter().enumerate() {
            assert!(p.point.is_finite() && p.normal.is_finite() && p.separation.is_finite(), "{p:?}");
            assert!(near(p.normal.length(), 1.0, 1e-4), "{p:?}");
            assert!(p.separation < margin, "{p:?}");
            assert!(m.points()[..i].iter().all(|q| q.id != p.id), "duplicate id in {m:?}");
        }
    }

    fn sorted_ids(m: &Manifold) -> Vec<u32> {
        let mut ids: Vec<u32> = m.points().iter().map(|p| p.id).collect();
        ids.sort_unstable();
        ids
    }

    /// The point of `m` nearest `x` (tests order-independently).
    fn point_near(m: &Manifold, x: f32) -> ManifoldPoint {
        *m.points()
            .iter()
            .min_by(|a, b| (a.point.x - x).abs().total_cmp(&(b.point.x - x).abs()))
            .expect("no contact points")
    }

    #[test]
    fn circles_separated_touching_and_overlapping() {
        let (a, b) = (circle(0.5), circle(0.3));
        let at = |x: f32| collide_shapes(&a, xf(0.0, 0.0, 0.0), &b, xf(x, 0.0, 0.0), MARGIN);

        assert_eq!(at(1.0).count, 0);

        let m = at(0.81);
        assert_eq!(m.count, 1);
        let p = m.points[0];
        assert!(near(p.separation, 0.01, 1e-6));
        assert_vec(p.normal, 1.0, 0.0, 1e-6);
        assert_vec(p.point, 0.505, 0.0, 1e-6);

        let m = at(0.8);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, 0.0, 1e-6));
        assert_vec(m.points[0].point, 0.5, 0.0, 1e-6);

        let m = at(0.7);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, -0.1, 1e-6));
        assert_vec(m.points[0].point, 0.45, 0.0, 1e-6);

        // Far from the world origin, and along a diagonal.
        let m = collide_shapes(&a, xf(1000.0, -500.0, 1.0), &b, xf(1000.81, -500.0, 0.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, 0.01, 1e-4));
        assert_eq!(collide_shapes(&a, xf(1000.0, -500.0, 1.0), &b, xf(1000.6, -499.2, 0.0), MARGIN).count, 0);
        let m = collide_shapes(&a, xf(0.0, 0.0, 0.0), &b, xf(0.42, 0.56, 0.0), MARGIN);
        assert!(near(m.points[0].separation, -0.1, 1e-6));
        assert_vec(m.points[0].normal, 0.6, 0.8, 1e-6);
    }

    #[test]
    fn coincident_and_zero_size_shapes_stay_finite() {
        let m = collide_shapes(&circle(0.5), xf(1.0, 1.0, 0.0), &circle(0.3), xf(1.0, 1.0, 0.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, -0.8, 1e-6));
        assert_eq!(m.points[0].normal, Vec2::Y);
        assert_sane(&m, MARGIN);

        // A circle centred on a capsule's segment is pushed off its side.
        let m = collide_shapes(&capsule(0.5, 0.1), xf(0.0, 0.0, 0.0), &circle(0.2), xf(0.2, 0.0, 0.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, -0.3, 1e-6));
        assert_vec(m.points[0].normal, 0.0, 1.0, 1e-6);

        let zero = [circle(0.0), capsule(0.0, 0.0), capsule(0.0, 0.2), cuboid(0.0, 0.0), cuboid(0.3, 0.0)];
        for a in &zero {
            for b in &zero {
                let m = collide_shapes(a, xf(0.0, 0.0, 0.3), b, xf(0.0, 0.0, -1.2), MARGIN);
                assert_sane(&m, MARGIN);
            }
        }
    }

    #[test]
    fn crossing_capsules_get_the_minimum_translation_depth() {
        let a = capsule(0.5, 0.1);
        // A perfect X: B must move up (or sideways) by its half length.
        let m = collide_shapes(&a, xf(0.0, 0.0, 0.0), &a, xf(0.0, 0.0, PI / 2.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, -0.7, 1e-6), "{m:?}");
        assert_sane(&m, MARGIN);

        // Off-centre: B's lower end is 0.3 below A's axis, the cheapest way out.
        let m = collide_shapes(&a, xf(0.0, 0.0, 0.0), &a, xf(0.1, 0.2, PI / 2.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, -0.5, 1e-6), "{m:?}");
        assert_vec(m.points[0].normal, 0.0, 1.0, 1e-6);
    }

    #[test]
    fn separated_crossing_capsules_use_closest_points() {
        let a = capsule(0.5, 0.1);
        // B tilted 45°, its lower end 0.205 above A's axis.
        let c = 0.5 * (0.5f32).sqrt();
        let m = collide_shapes(&a, xf(0.0, 0.0, 0.0), &a, xf(0.1 + c, 0.205 + c, PI / 4.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, 0.005, 1e-5), "{m:?}");
        assert_vec(m.points[0].normal, 0.0, 1.0, 1e-5);
        assert_vec(m.points[0].point, 0.1, 0.1025, 1e-5);
    }

    #[test]
    fn parallel_capsules_resting_get_two_points() {
        let a = capsule(0.5, 0.1);
        for angle in [0.0, PI] {
            let m = collide_shapes(&a, xf(0.0, 0.0, 0.0), &a, xf(0.2, 0.19, angle), MARGIN);
            assert_eq!(m.count, 2, "{m:?}");
            assert_sane(&m, MARGIN);
            for p in m.points() {
                assert!(near(p.separation, -0.01, 1e-6), "{p:?}");
                assert_vec(p.normal, 0.0, 1.0, 1e-6);
                assert!(near(p.point.y, 0.095, 1e-6));
            }
            assert!(near(point_near(&m, -0.3).point.x, -0.3, 1e-6));
            assert!(near(point_near(&m, 0.5).point.x, 0.5, 1e-6));
        }
        // Rotated as a pair, far from the origin: same numbers.
        let q = Rot::from_angle(0.7);
        let base = Vec2::new(30.0, -12.0);
        let xb = Transform { p: base + q.rotate(Vec2::new(0.2, 0.19)), q };
        let m = collide_shapes(&a, Transform { p: base, q }, &a, xb, MARGIN);
        assert_eq!(m.count, 2);
        for p in m.points() {
            assert!(near(p.separation, -0.01, 1e-5));
            assert!((p.normal - q.rotate(Vec2::Y)).length() < 1e-5);
        }
        // A capsule end to end with another (collinear, apart) is one point.
        let m = collide_shapes(&a, xf(0.0, 0.0, 0.0), &a, xf(1.21, 0.0, 0.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, 0.01, 1e-6));
        assert_vec(m.points[0].normal, 1.0, 0.0, 1e-6);
    }

    #[test]
    fn capsule_end_into_box_face() {
        let bx = cuboid(0.5, 0.5);
        let cap = capsule(0.3, 0.1);
        let xb = xf(0.2, 0.5 + 0.3 + 0.1 - 0.01, PI / 2.0);
        let m = collide_shapes(&bx, xf(0.0, 0.0, 0.0), &cap, xb, MARGIN);
        assert_eq!(m.count, 1, "{m:?}");
        assert_sane(&m, MARGIN);
        let p = m.points[0];
        assert!(near(p.separation, -0.01, 1e-5));
        assert_vec(p.normal, 0.0, 1.0, 1e-5);
        assert_vec(p.point, 0.2, 0.495, 1e-5);

        let m = collide_shapes(&cap, xb, &bx, xf(0.0, 0.0, 0.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, -0.01, 1e-5));
        assert_vec(m.points[0].normal, 0.0, -1.0, 1e-5);
        assert_vec(m.points[0].point, 0.2, 0.495, 1e-5);
    }

    #[test]
    fn capsule_lying_on_box_gets_two_points() {
        let m = collide_shapes(&cuboid(1.0, 0.5), xf(0.0, 0.0, 0.0), &capsule(0.4, 0.1), xf(0.1, 0.598, 0.0), MARGIN);
        assert_eq!(m.count, 2, "{m:?}");
        for p in m.points() {
            assert!(near(p.separation, -0.002, 1e-5));
            assert_vec(p.normal, 0.0, 1.0, 1e-6);
        }
        assert!(near(point_near(&m, -0.3).point.x, -0.3, 1e-5));
        assert!(near(point_near(&m, 0.5).point.x, 0.5, 1e-5));
    }

    #[test]
    fn box_corner_into_capsule() {
        let cap = capsule(1.0, 0.1);
        let bx = cuboid(0.2, 0.2);
        let corner_y = 0.08;
        let xb = xf(0.3, corner_y + 0.2 * 2f32.sqrt(), PI / 4.0);
        let m = collide_shapes(&cap, xf(0.0, 0.0, 0.0), &bx, xb, MARGIN);
        assert_eq!(m.count, 1, "{m:?}");
        let p = m.points[0];
        assert!(near(p.separation, -0.02, 1e-5));
        assert_vec(p.normal, 0.0, 1.0, 1e-5);
        assert_vec(p.point, 0.3, 0.09, 1e-5);

        // A corner near a capsule's rounded end: normal runs from the end centre.
        let xb = xf(1.0 + 0.06 + 0.2 * 2f32.sqrt(), 0.0, PI / 4.0);
        let m = collide_shapes(&cap, xf(0.0, 0.0, 0.0), &bx, xb, MARGIN);
        assert_eq!(m.count, 1, "{m:?}");
        assert!(near(m.points[0].separation, -0.04, 1e-5));
        assert_vec(m.points[0].normal, 1.0, 0.0, 1e-5);
    }

    #[test]
    fn circle_against_box_faces_and_corners() {
        let bx = cuboid(0.5, 0.25);
        let c = circle(0.1);
        let m = collide_shapes(&bx, xf(0.0, 0.0, 0.0), &c, xf(0.2, 0.34, 0.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, -0.01, 1e-6));
        assert_vec(m.points[0].normal, 0.0, 1.0, 1e-6);
        assert_vec(m.points[0].point, 0.2, 0.245, 1e-6);
        // Diagonal off the corner (0.5, 0.25).
        let m = collide_shapes(&bx, xf(0.0, 0.0, 0.0), &c, xf(0.5 + 0.066, 0.25 + 0.088, 0.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, 0.01, 1e-6));
        assert_vec(m.points[0].normal, 0.6, 0.8, 1e-5);
        // Centre inside the box: out through the nearest face.
        let m = collide_shapes(&c, xf(0.45, 0.0, 0.0), &bx, xf(0.0, 0.0, 0.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, -0.15, 1e-6));
        assert_vec(m.points[0].normal, -1.0, 0.0, 1e-6);
        // A zero-length capsule is a circle.
        let m2 = collide_shapes(&capsule(0.0, 0.1), xf(0.45, 0.0, 0.3), &bx, xf(0.0, 0.0, 0.0), MARGIN);
        assert_eq!(m2.points[0].separation, m.points[0].separation);
    }

    #[test]
    fn box_on_box_resting_flat_gets_two_points() {
        let m = collide_shapes(&cuboid(2.0, 0.5), xf(0.0, 0.0, 0.0), &cuboid(0.5, 0.5), xf(0.3, 0.995, 0.0), MARGIN);
        assert_eq!(m.count, 2, "{m:?}");
        assert_sane(&m, MARGIN);
        for p in m.points() {
            assert!(near(p.separation, -0.005, 1e-6));
            assert_vec(p.normal, 0.0, 1.0, 1e-6);
            assert!(near(p.point.y, 0.4975, 1e-6));
        }
        assert!(near(point_near(&m, -0.2).point.x, -0.2, 1e-6));
        assert!(near(point_near(&m, 0.8).point.x, 0.8, 1e-6));

        // The same stack tilted 30° and moved away from the origin.
        let q = Rot::from_angle(PI / 6.0);
        let base = Vec2::new(-7.0, 3.0);
        let xb = Transform { p: base + q.rotate(Vec2::new(0.3, 0.995)), q };
        let m = collide_shapes(&cuboid(2.0, 0.5), Transform { p: base, q }, &cuboid(0.5, 0.5), xb, MARGIN);
        assert_eq!(m.count, 2);
        for p in m.points() {
            assert!(near(p.separation, -0.005, 1e-5));
            assert!((p.normal - q.rotate(Vec2::Y)).length() < 1e-5);
        }
        // Overhanging: clipped at the lower box's edge.
        let m = collide_shapes(&cuboid(0.5, 0.5), xf(0.0, 0.0, 0.0), &cuboid(0.5, 0.5), xf(0.7, 1.0, 0.0), MARGIN);
        assert_eq!(m.count, 2);
        assert!(near(point_near(&m, 0.2).point.x, 0.2, 1e-6));
        assert!(near(point_near(&m, 0.5).point.x, 0.5, 1e-6));
    }

    #[test]
    fn box_corner_into_box() {
        let big = cuboid(1.0, 0.5);
        let small = cuboid(0.2, 0.2);
        let xb = xf(0.1, 0.5 + 0.2 * 2f32.sqrt() - 0.03, PI / 4.0);
        let m = collide_shapes(&big, xf(0.0, 0.0, 0.0), &small, xb, MARGIN);
        assert_eq!(m.count, 1, "{m:?}");
        assert!(near(m.points[0].separation, -0.03, 1e-5));
        assert_vec(m.points[0].normal, 0.0, 1.0, 1e-6);
        assert_vec(m.points[0].point, 0.1, 0.485, 1e-5);
    }

    #[test]
    fn nothing_beyond_the_margin() {
        let cases = [
            (circle(0.5), xf(0.0, 0.0, 0.0), circle(0.5), xf(1.03, 0.0, 0.0)),
            (capsule(0.5, 0.1), xf(0.0, 0.0, 0.0), capsule(0.5, 0.1), xf(0.0, 0.23, 0.0)),
            (capsule(0.5, 0.1), xf(0.0, 0.0, 0.0), capsule(0.5, 0.1), xf(1.23, 0.0, 0.0)),
            (cuboid(0.5, 0.5), xf(0.0, 0.0, 0.0), capsule(0.5, 0.1), xf(0.0, 0.63, 0.0)),
            (cuboid(0.5, 0.5), xf(0.0, 0.0, 0.0), circle(0.1), xf(0.5 + 0.6 * 0.121, 0.5 + 0.8 * 0.121, 0.0)),
            (cuboid(0.5, 0.5), xf(0.0, 0.0, 0.0), cuboid(0.5, 0.5), xf(0.2, 1.021, 0.0)),
            (cuboid(0.5, 0.5), xf(0.0, 0.0, 0.0), cuboid(0.5, 0.5), xf(1.1, 1.1, 0.0)),
        ];
        for (a, xa, b, xb) in cases {
            assert_eq!(collide_shapes(&a, xa, &b, xb, MARGIN).count, 0, "{a:?} {b:?}");
            assert_eq!(collide_shapes(&b, xb, &a, xa, MARGIN).count, 0, "{b:?} {a:?}");
        }
        let flat = Terrain::flat(10.0);
        assert_eq!(collide_ground(&flat, &circle(0.3), xf(0.0, 0.321, 0.0), MARGIN).count, 0);
        assert_eq!(collide_ground(&flat, &cuboid(0.3, 0.3), xf(0.0, 0.321, 0.0), MARGIN).count, 0);
        assert_eq!(collide_ground(&flat, &capsule(0.3, 0.1), xf(0.0, 0.121, 0.0), MARGIN).count, 0);
    }

    #[test]
    fn swapping_shapes_flips_normals() {
        let cases = [
            (circle(0.3), xf(0.1, 0.2, 0.0), capsule(0.5, 0.1), xf(0.3, 0.55, 0.4)),
            (capsule(0.5, 0.1), xf(0.0, 0.0, 0.2), capsule(0.4, 0.15), xf(0.2, 0.1, 1.7)),
            (capsule(0.5, 0.1), xf(0.0, 0.0, 0.0), capsule(0.5, 0.1), xf(0.2, 0.19, 0.0)),
            (capsule(0.3, 0.1), xf(0.2, 0.89, 1.5), cuboid(0.5, 0.5), xf(0.0, 0.0, 0.0)),
            (circle(0.2), xf(0.6, 0.3, 0.0), cuboid(0.5, 0.25), xf(0.0, 0.0, 0.1)),
            (cuboid(1.0, 0.5), xf(0.0, 0.0, 0.0), cuboid(0.2, 0.2), xf(0.1, 0.75, 0.9)),
            (cuboid(1.0, 0.5), xf(0.0, 0.0, 0.0), cuboid(0.5, 0.5), xf(0.3, 0.99, 0.0)),
        ];
        for (a, xa, b, xb) in cases {
            let ab = collide_shapes(&a, xa, &b, xb, MARGIN);
            let ba = collide_shapes(&b, xb, &a, xa, MARGIN);
            assert!(ab.count > 0, "{a:?} {b:?}");
            assert_eq!(ab.count, ba.count, "{ab:?} {ba:?}");
            for p in ab.points() {
                let q = ba
                    .points()
                    .iter()
                    .find(|q| (q.point - p.point).length() < 1e-5)
                    .unwrap_or_else(|| panic!("{p:?} missing from {ba:?}"));
                assert!((q.normal + p.normal).length() < 1e-5, "{p:?} {q:?}");
                assert!(near(q.separation, p.separation, 1e-6));
            }
        }
    }

    #[test]
    fn ids_are_stable_under_small_motion() {
        let cases = [
            (cuboid(2.0, 0.5), xf(0.0, 0.0, 0.0), cuboid(0.5, 0.5), xf(0.3, 0.995, 0.0)),
            (capsule(0.5, 0.1), xf(0.0, 0.0, 0.0), capsule(0.5, 0.1), xf(0.2, 0.19, 0.0)),
            (cuboid(1.0, 0.5), xf(0.0, 0.0, 0.0), capsule(0.4, 0.1), xf(0.1, 0.598, 0.0)),
            (capsule(1.0, 0.1), xf(0.0, 0.0, 0.0), cuboid(0.2, 0.2), xf(0.3, 0.36, PI / 4.0)),
            (cuboid(0.5, 0.25), xf(0.0, 0.0, 0.0), circle(0.1), xf(0.2, 0.34, 0.0)),
            (circle(0.5), xf(0.0, 0.0, 0.0), capsule(0.5, 0.1), xf(0.1, 0.59, 0.3)),
        ];
        for (a, xa, b, xb) in cases {
            let before = collide_shapes(&a, xa, &b, xb, MARGIN);
            let nudged = Transform { p: xb.p + Vec2::new(0.002, -0.001), q: xb.q.integrate(0.002) };
            let after = collide_shapes(&a, xa, &b, nudged, MARGIN);
            assert!(before.count > 0);
            assert_eq!(sorted_ids(&before), sorted_ids(&after), "{a:?} {b:?}");
        }

        let ground = Terrain::bumps(0.2, 9, 10.0);
        let shapes = [circle(0.2), capsule(0.4, 0.1), cuboid(0.3, 0.2)];
        for s in &shapes {
            let x = 1.234;
            let y = ground.height_at(x) + 0.19;
            let before = collide_ground(&ground, s, xf(x, y, 0.05), MARGIN);
            let after = collide_ground(&ground, s, xf(x + 0.001, y - 0.0005, 0.051), MARGIN);
            assert!(before.count > 0, "{s:?}");
            assert_eq!(sorted_ids(&before), sorted_ids(&after), "{s:?}");
        }
    }

    #[test]
    fn shapes_on_flat_ground_at_known_heights() {
        let ground = Terrain::flat(10.0);
        let m = collide_ground(&ground, &circle(0.3), xf(1.0, 0.31, 0.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, 0.01, 1e-5));
        assert_eq!(m.points[0].normal, Vec2::Y);
        assert_vec(m.points[0].point, 1.0, 0.005, 1e-5);

        let m = collide_ground(&ground, &capsule(0.5, 0.1), xf(0.0, 0.09, 0.0), MARGIN);
        assert_eq!(m.count, 2, "{m:?}");
        assert_sane(&m, MARGIN);
        for p in m.points() {
            assert!(near(p.separation, -0.01, 1e-5));
            assert_eq!(p.normal, Vec2::Y);
        }
        assert!(near(point_near(&m, -0.5).point.x, -0.5, 1e-6));
        assert!(near(point_near(&m, 0.5).point.x, 0.5, 1e-6));

        let m = collide_ground(&ground, &cuboid(0.4, 0.2), xf(2.0, 0.203, 0.0), MARGIN);
        assert_eq!(m.count, 2, "{m:?}");
        for p in m.points() {
            assert!(near(p.separation, 0.003, 1e-5));
            assert!(near(p.point.y, 0.0015, 1e-5));
        }
        assert!(near(point_near(&m, 1.6).point.x, 1.6, 1e-5));
        assert!(near(point_near(&m, 2.4).point.x, 2.4, 1e-5));

        // Beyond the polyline's ends the ground continues flat.
        let m = collide_ground(&ground, &circle(0.3), xf(25.0, 0.29, 0.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, -0.01, 1e-5));
    }

    #[test]
    fn shapes_on_a_ten_degree_slope() {
        let a = 10f32.to_radians();
        let ground = Terrain::slope(10.0, 20.0);
        let n = Vec2::new(-sin(a), cos(a));
        let on_line = |x: f32| Vec2::new(x, x * sin(a) / cos(a));

        let c = on_line(1.0) + 0.21 * n;
        let m = collide_ground(&ground, &circle(0.2), xf(c.x, c.y, 0.0), MARGIN);
        assert_eq!(m.count, 1);
        assert!(near(m.points[0].separation, 0.01, 1e-5));
        assert!((m.points[0].normal - n).length() < 1e-6);

        let c = on_line(-2.0) + 0.095 * n;
        let m = collide_ground(&ground, &capsule(0.5, 0.1), xf(c.x, c.y, a), MARGIN);
        assert_eq!(m.count, 2, "{m:?}");
        for p in m.points() {
            assert!(near(p.separation, -0.005, 1e-5));
            assert!((p.normal - n).length() < 1e-6);
        }

        let c = on_line(3.0) + 0.3 * n;
        let m = collide_ground(&ground, &cuboid(0.5, 0.3), xf(c.x, c.y, a), MARGIN);
        assert_eq!(m.count, 2, "{m:?}");
        for p in m.points() {
            assert!(near(p.separation, 0.0, 1e-5));
            assert!((p.normal - n).length() < 1e-6);
        }
    }

    fn spike() -> Terrain {
        Terrain::from_points(vec![
            Vec2::new(-5.0, 0.0),
            Vec2::new(-0.1, 0.0),
            Vec2::new(0.0, 0.1),
            Vec2::new(0.1, 0.0),
            Vec2::new(5.0, 0.0),
        ])
        .unwrap()
    }

    #[test]
    fn long_capsule_over_a_sharp_bump_touches_the_peak() {
        let m = collide_ground(&spike(), &capsule(1.0, 0.1), xf(0.2, 0.205, 0.0), MARGIN);
        assert_eq!(m.count, 1, "{m:?}");
        let p = m.points[0];
        assert!(near(p.separation, 0.005, 1e-5));
        assert_vec(p.normal, 0.0, 1.0, 1e-6);
        assert_vec(p.point, 0.0, 0.1025, 1e-5);
        // Sunk onto the peak it still pushes up, by the peak's depth.
        let m = collide_ground(&spike(), &capsule(1.0, 0.1), xf(0.2, 0.15, 0.0), MARGIN);
        let p = point_near(&m, 0.0);
        assert!(near(p.separation, -0.05, 1e-5));
        assert_vec(p.normal, 0.0, 1.0, 1e-6);
    }

    #[test]
    fn a_circle_over_a_peak_measures_true_distance() {
        // Directly above the 45° spike the side lines would report less
        // than the real gap; only the vertex is measured.
        let m = collide_ground(&spike(), &circle(0.1), xf(0.0, 0.21, 0.0), MARGIN);
        assert_eq!(m.count, 1, "{m:?}");
        assert!(near(m.points[0].separation, 0.01, 1e-6));
        assert_vec(m.points[0].normal, 0.0, 1.0, 1e-6);
        // A box balanced on the peak.
        let m = collide_ground(&spike(), &cuboid(0.3, 0.1), xf(0.05, 0.2, 0.0), MARGIN);
        assert_eq!(m.count, 1, "{m:?}");
        assert!(near(m.points[0].separation, 0.0, 1e-6));
        assert_vec(m.points[0].normal, 0.0, 1.0, 1e-6);
    }

    #[test]
    fn a_circle_in_a_valley_touches_both_walls() {
        let v = Terrain::from_points(vec![Vec2::new(-1.0, 1.0), Vec2::ZERO, Vec2::new(1.0, 1.0)]).unwrap();
        let r = 0.2;
        // Centre on the axis, at distance r from each 45° wall.
        let m = collide_ground(&v, &circle(r), xf(-0.001, r * 2f32.sqrt(), 0.0), MARGIN);
        assert_eq!(m.count, 2, "{m:?}");
        let s = 0.5f32.sqrt();
        let left = point_near(&m, -1.0);
        let right = point_near(&m, 1.0);
        assert_vec(left.normal, s, s, 1e-6);
        assert_vec(right.normal, -s, s, 1e-6);
        assert!(near(left.separation, -s * 0.001, 1e-5) && near(right.separation, s * 0.001, 1e-5));
    }

    #[test]
    fn deep_and_on_the_line_cases_push_straight_up() {
        let ground = Terrain::flat(10.0);
        let m = collide_ground(&ground, &cuboid(0.5, 0.25), xf(0.0, -3.0, 0.3), MARGIN);
        assert!(m.count >= 2);
        assert_sane(&m, MARGIN);
        assert!(m.points().iter().all(|p| p.normal == Vec2::Y && p.separation < -2.5));

        let m = collide_ground(&spike(), &circle(0.2), xf(0.0, -2.0, 0.0), MARGIN);
        assert_sane(&m, MARGIN);
        assert!(m.count >= 1 && m.points().iter().all(|p| p.normal.y > 0.7));

        for s in [circle(0.0), capsule(0.5, 0.0), cuboid(0.0, 0.0), capsule(0.0, 0.0)] {
            let m = collide_ground(&ground, &s, xf(0.0, 0.0, 0.0), MARGIN);
            assert!(m.count >= 1, "{s:?}");
            assert_sane(&m, MARGIN);
            assert!(m.points().iter().all(|p| p.separation == 0.0 && p.normal == Vec2::Y));
            let m = collide_ground(&spike(), &s, xf(0.0, 0.1, 0.0), MARGIN);
            assert!(m.count >= 1, "{s:?}");
            assert_sane(&m, MARGIN);
        }
    }

    #[test]
    fn may_touch_ground_never_drops_a_contact_collide_ground_finds() {
        // Random shapes and poses over every kind of ground, many of them
        // just above it: whenever the broad phase's test says "cannot
        // touch", collide_ground finds nothing within the margin either. On
        // flat ground it is exact to its millimetre.
        let mut rng = Rng::new(31);
        let grounds = [
            Terrain::flat(10.0),
            Terrain::slope(8.0, 10.0),
            Terrain::slope(-30.0, 10.0),
            Terrain::bumps(0.04, 3, 10.0),
            Terrain::bumps(0.4, 7, 10.0),
            Terrain::from_points(vec![
                Vec2::new(-2.0, 0.0),
                Vec2::new(0.0, 0.6),
                Vec2::new(0.3, 0.1),
                Vec2::new(2.0, 0.5),
            ])
            .unwrap(),
        ];
        let mut clear = 0;
        for (k, ground) in grounds.iter().enumerate() {
            for _ in 0..4000 {
                let shape = match rng.next_u64() % 3 {
                    0 => circle(rng.range(0.02, 0.3)),
                    1 => capsule(rng.range(0.02, 0.4), rng.range(0.02, 0.15)),
                    _ => cuboid(rng.range(0.02, 0.5), rng.range(0.02, 0.3)),
                };
                let x = rng.range(-2.5, 2.5);
                let pose = xf(x, ground.height_at(x) + rng.range(-0.1, 1.5), rng.range(-PI, PI));
                let margin = rng.range(0.0, 0.1);
                let bounds = shape.aabb(pose);
                if !may_touch_ground(ground, &bounds, margin) {
                    clear += 1;
                    let m = collide_ground(ground, &shape, pose, margin);
                    assert_eq!(m.count, 0, "{shape:?} at {pose:?} over {ground:?}: {m:?}");
                } else if k == 0 {
                    assert!(bounds.min.y <= margin + 2e-3, "{shape:?} at {pose:?}");
                }
            }
        }
        assert!(clear > 8_000, "{clear} of 24 000 found clear");
    }

    #[test]
    fn ground_keeps_the_deepest_and_most_spread_points() {
        // A long box sunk into bumps has many candidates; four survive.
        let ground = Terrain::bumps(0.3, 4, 10.0);
        let m = collide_ground(&ground, &cuboid(1.5, 0.1), xf(0.0, 0.0, 0.0), MARGIN);
        assert_eq!(m.count, MAX_MANIFOLD_POINTS);
        assert_sane(&m, MARGIN);
        let deepest = m.points[0];
        for p in m.points() {
            assert!(p.separation >= deepest.separation);
            assert!(p.normal.y > 0.0);
        }
        for (i, p) in m.points().iter().enumerate() {
            for q in &m.points()[..i] {
                assert!(p.point.distance(q.point) >= MIN_SPREAD);
            }
        }
        let xs: Vec<f32> = m.points().iter().map(|p| p.point.x).collect();
        let spread = xs.iter().cloned().fold(f32::MIN, f32::max) - xs.iter().cloned().fold(f32::MAX, f32::min);
        assert!(spread > 2.0, "{xs:?}");
    }

    #[test]
    fn ground_works_far_along_a_big_terrain() {
        let ground = Terrain::bumps(0.4, 11, 1000.0);
        // Mid-segment, 0.1 above the ground: the line distance is 0.1·n.y.
        for x in [-999.95, -400.05, 0.05, 733.35, 999.85] {
            let y = ground.height_at(x);
            let m = collide_ground(&ground, &circle(0.1), xf(x, y + 0.1, 0.0), MARGIN);
            assert!(m.count >= 1, "{x}");
            assert_sane(&m, MARGIN);
            let expect = 0.1 * ground.normal_at(x).y - 0.1;
            assert!(m.points().iter().any(|p| near(p.separation, expect, 1e-4)), "{expect} {m:?}");
        }
    }

    #[test]
    fn random_poses_never_give_nan() {
        let shapes = [
            circle(0.2),
            circle(0.0),
            capsule(0.5, 0.1),
            capsule(0.0, 0.1),
            capsule(0.3, 0.0),
            capsule(1e-7, 0.05),
            cuboid(0.4, 0.2),
            cuboid(0.0, 0.0),
            cuboid(0.3, 0.0),
            Shape::Capsule { half_length: f32::NAN, radius: -1.0 },
        ];
        let grounds = [Terrain::flat(5.0), Terrain::slope(30.0, 5.0), Terrain::bumps(0.5, 2, 5.0), spike()];
        let mut rng = Rng::new(2024);
        let pose = |rng: &mut Rng| xf(rng.range(-0.8, 0.8), rng.range(-0.8, 0.8), rng.range(-PI, PI));
        let mut contacts = 0;
        for _ in 0..300 {
            let xa = pose(&mut rng);
            let xb = if rng.next_f32() < 0.1 { xa } else { pose(&mut rng) };
            for a in &shapes {
                for b in &shapes {
                    let m = collide_shapes(a, xa, b, xb, MARGIN);
                    assert_sane(&m, MARGIN);
                    contacts += m.count;
                }
            }
            for g in &grounds {
                for b in &shapes {
                    let m = collide_ground(g, b, xb, MARGIN);
                    assert_sane(&m, MARGIN);
                    assert!(m.points().iter().all(|p| p.normal.y > -1e-6), "{m:?}");
                }
            }
        }
        assert!(contacts > 1000, "{contacts}");
        // Non-finite poses produce nothing rather than NaN.
        let bad = Transform { p: Vec2::new(f32::NAN, 0.0), q: Rot::IDENTITY };
        assert_eq!(collide_ground(&grounds[0], &shapes[0], bad, MARGIN).count, 0);
        assert_sane(&collide_shapes(&shapes[6], bad, &shapes[2], xf(0.0, 0.0, 0.0), MARGIN), MARGIN);
    }
}
