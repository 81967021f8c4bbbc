//! The ground: a polyline heightfield, solid below the line.

use crate::math::{atan2, cos, cross, sin, Vec2, PI};
use crate::rng::Rng;

/// Constructors clamp sizes to this so that coordinates, point counts and
/// segment lengths all stay comfortably inside f32 range and precision.
const MAX_HALF_WIDTH: f32 = 1.0e5;
const MIN_HALF_WIDTH: f32 = 1.0e-3;
/// Steeper slopes would make `tan` blow up.
const MAX_SLOPE_DEGREES: f32 = 89.0;
const BUMP_SPACING: f32 = 0.1;
const BUMP_KNOT_SPACING: f32 = 0.6;
/// How far the arena's ground reaches either side of the origin, m.
pub const GROUND_HALF_WIDTH: f32 = 40.0;
/// Ground vertices that bend by less than this (sine of the angle) are
/// treated as flat rather than as peaks.
const PEAK_SIN: f32 = 1.0e-4;

/// The ground's surface: a polyline of increasing x, continued flat beyond
/// its ends; everything below it is solid.
#[derive(Clone, Debug, PartialEq)]
pub struct Terrain {
    /// Strictly increasing x.
    points: Vec<Vec2>,
    /// Unit upward normal of each segment, cached because lookups sit in the
    /// hot loop and would otherwise each pay a square root.
    normals: Vec<Vec2>,
    /// Each segment's slope angle (`angle_at`), cached to spare the
    /// controller an atan2 for each of its ground readings.
    angles: Vec<f32>,
    /// The whole ground's bounds (`Bounds`), for the broad phase.
    bounds: Bounds,
}

/// The highest point of a ground, its least upward normal's y and its most
/// sideways normal's |x| (the flat ends' normal, straight up, included).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Bounds {
    pub top: f32,
    pub ny: f32,
    pub nx: f32,
}

impl Bounds {
    fn of(points: &[Vec2], normals: &[Vec2]) -> Bounds {
        let top = points.iter().fold(f32::MIN, |t, p| t.max(p.y));
        let ny = normals.iter().fold(1.0f32, |m, n| m.min(n.y));
        let nx = normals.iter().fold(0.0f32, |m, n| m.max(n.x.abs()));
        Bounds { top, ny, nx }
    }
}

fn clamp_half_width(half_width: f32) -> f32 {
    if half_width.is_nan() {
        MIN_HALF_WIDTH
    } else {
        half_width.clamp(MIN_HALF_WIDTH, MAX_HALF_WIDTH)
    }
}

/// Upward unit normal of a segment with `d.x > 0`. Scaling by the larger
/// component first keeps the square root from overflowing or underflowing.
fn upward_normal(d: Vec2) -> Vec2 {
    let s = d.x.abs().max(d.y.abs());
    let n = Vec2::new(-d.y / s, d.x / s);
    n / n.length()
}

impl Terrain {
    /// Needs at least two finite points with strictly increasing x whose
    /// differences are also finite (so segment directions never overflow).
    pub fn from_points(points: Vec<Vec2>) -> Result<Terrain, String> {
        if points.len() < 2 {
            return Err(format!("terrain needs at least 2 points, got {}", points.len()));
        }
        if let Some(i) = points.iter().position(|p| !p.is_finite()) {
            return Err(format!("terrain point {i} is not finite: {:?}", points[i]));
        }
        let mut normals = Vec::with_capacity(points.len() - 1);
        for (i, w) in points.windows(2).enumerate() {
            let d = w[1] - w[0];
            if w[1].x <= w[0].x {
                return Err(format!("terrain x must strictly increase: point {} ({}) after {}", i + 1, w[1].x, w[0].x));
            }
            if !d.is_finite() {
                return Err(format!("terrain segment {i} is too long to represent"));
            }
            normals.push(upward_normal(d));
        }
        Ok(Terrain::with_normals(points, normals))
    }

    /// Sanitised inputs always satisfy `from_points`' rules.
    fn from_valid(points: Vec<Vec2>) -> Terrain {
        let normals = points.windows(2).map(|w| upward_normal(w[1] - w[0])).collect();
        Terrain::with_normals(points, normals)
    }

    fn with_normals(points: Vec<Vec2>, normals: Vec<Vec2>) -> Terrain {
        let angles = points.windows(2).map(|w| atan2(w[1].y - w[0].y, w[1].x - w[0].x)).collect();
        Terrain { bounds: Bounds::of(&points, &normals), points, normals, angles }
    }

    /// y = 0 from -half_width to +half_width (m).
    pub fn flat(half_width: f32) -> Terrain {
        let hw = clamp_half_width(half_width);
        Terrain::from_valid(vec![Vec2::new(-hw, 0.0), Vec2::new(hw, 0.0)])
    }

    /// The line y = x·tan(degrees) through the origin; the angle is clamped
    /// to ±89° (NaN gives flat ground).
    pub fn slope(degrees: f32, half_width: f32) -> Terrain {
        let hw = clamp_half_width(half_width);
        let deg = if degrees.is_nan() { 0.0 } else { degrees.clamp(-MAX_SLOPE_DEGREES, MAX_SLOPE_DEGREES) };
        let a = deg * (PI / 180.0);
        let tan = sin(a) / cos(a);
        Terrain::from_valid(vec![Vec2::new(-hw, -hw * tan), Vec2::new(hw, hw * tan)])
    }

    /// Rolling bumps sampled every 0.1 m: value noise over knots 0.6 m apart,
    /// alternately high and low so every knot pair is a real bump, blended
    /// with smoothstep, then shifted to mean 0 and scaled so that the highest
    /// peak sits exactly `height` above the lowest trough.
    pub fn bumps(height: f32, seed: u64, half_width: f32) -> Terrain {
        let hw = clamp_half_width(half_width);
        let height = if height.is_finite() { height.clamp(-MAX_HALF_WIDTH, MAX_HALF_WIDTH) } else { 0.0 };
        let width = 2.0 * hw;
        let segments = ((width / BUMP_SPACING).ceil() as usize).max(1);
        let knot_count = (width / BUMP_KNOT_SPACING) as usize + 2;
        let mut rng = Rng::new(seed);
        let knots: Vec<f32> = (0..knot_count)
            .map(|k| {
                let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
                sign * rng.range(0.5, 1.0)
            })
            .collect();

        let step = width / segments as f32;
        let mut points: Vec<Vec2> = (0..=segments)
            .map(|i| {
                // Pin the last x so the terrain spans exactly ±hw.
                let x = if i == segments { hw } else { -hw + i as f32 * step };
                let u = (x + hw) / BUMP_KNOT_SPACING;
                let k = (u as usize).min(knot_count - 2);
                let t = (u - k as f32).clamp(0.0, 1.0);
                let s = t * t * (3.0 - 2.0 * t);
                Vec2::new(x, knots[k] + (knots[k + 1] - knots[k]) * s)
            })
            .collect();

        let mean = points.iter().map(|p| p.y).sum::<f32>() / points.len() as f32;
        let (lo, hi) = points.iter().fold((f32::MAX, f32::MIN), |(lo, hi), p| (lo.min(p.y), hi.max(p.y)));
        let scale = if hi > lo { height / (hi - lo) } else { 0.0 };
        for p in &mut points {
            p.y = (p.y - mean) * scale;
        }
        Terrain::from_valid(points)
    }

    /// The polyline's vertices, m, in increasing x.
    pub fn points(&self) -> &[Vec2] {
        &self.points
    }

    /// The whole ground's bounds.
    pub(crate) fn bounds(&self) -> Bounds {
        self.bounds
    }

    /// The polyline's features, as the ground collider walks them.
    pub(crate) fn features(&self) -> Features<'_> {
        Features { terrain: self, pts: &self.points }
    }

    /// Index of the segment whose x-range holds `x`, clamped to the end
    /// segments (a point exactly on a vertex belongs to the segment to its right,
    /// except the last vertex).
    #[inline]
    pub(crate) fn segment_index(&self, x: f32) -> usize {
        let i = self.points.partition_point(|p| p.x <= x);
        i.saturating_sub(1).min(self.points.len() - 2)
    }

    /// Whether `x` lies beyond either end, where the ground continues flat.
    #[inline]
    fn is_beyond_ends(&self, x: f32) -> bool {
        !(x >= self.points[0].x && x <= self.points[self.points.len() - 1].x)
    }

    /// Cached unit upward normal of segment `i`.
    #[inline]
    pub(crate) fn segment_normal(&self, i: usize) -> Vec2 {
        self.normals[i]
    }

    /// The ground's height (m) at `x`. Beyond the ends the end heights extend
    /// flat; NaN reads the left end.
    pub fn height_at(&self, x: f32) -> f32 {
        let i = self.segment_index(x);
        let (p0, p1) = (self.points[i], self.points[i + 1]);
        let t = (x - p0.x) / (p1.x - p0.x);
        let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
        p0.y + (p1.y - p0.y) * t
    }

    /// Unit upward normal of the segment under `x`; (0, 1) beyond the ends,
    /// matching the flat extension of `height_at`.
    pub fn normal_at(&self, x: f32) -> Vec2 {
        if self.is_beyond_ends(x) {
            Vec2::Y
        } else {
            self.normals[self.segment_index(x)]
        }
    }

    /// Slope angle in radians of the segment under `x`; 0 beyond the ends.
    pub fn angle_at(&self, x: f32) -> f32 {
        if self.is_beyond_ends(x) {
            return 0.0;
        }
        self.angles[self.segment_index(x)]
    }
}

/// The grounds a scenario or a match is played on (`TerrainKind::build`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TerrainKind {
    /// `Terrain::flat`.
    Flat,
    /// `Terrain::slope`: rising towards +x by `degrees`.
    Slope {
        /// The slope's angle, degrees.
        degrees: f32,
    },
    /// `Terrain::bumps`.
    Bumps {
        /// Highest peak over lowest trough, m.
        height: f32,
        /// Seeds the bumps' random knots.
        seed: u64,
    },
}

impl TerrainKind {
    /// The terrain, `GROUND_HALF_WIDTH` either side of the origin.
    pub fn build(&self) -> Terrain {
        match *self {
            TerrainKind::Flat => Terrain::flat(GROUND_HALF_WIDTH),
            TerrainKind::Slope { degrees } => Terrain::slope(degrees, GROUND_HALF_WIDTH),
            TerrainKind::Bumps { height, seed } => Terrain::bumps(height, seed, GROUND_HALF_WIDTH),
        }
    }
}

/// The polyline split into "features": 0 is the flat extension left of the
/// first point, `f` in 1..n is segment `f - 1`, and n is the flat extension
/// right of the last point (n = number of points), matching `height_at`.
pub(crate) struct Features<'a> {
    terrain: &'a Terrain,
    pub(crate) pts: &'a [Vec2],
}

impl Features<'_> {
    #[inline]
    pub(crate) fn last(&self) -> usize {
        self.pts.len()
    }

    #[inline]
    pub(crate) fn feature_under(&self, x: f32) -> usize {
        if x < self.pts[0].x {
            0
        } else if x > self.pts[self.pts.len() - 1].x {
            self.last()
        } else {
            self.terrain.segment_index(x) + 1
        }
    }

    #[inline]
    pub(crate) fn normal(&self, f: usize) -> Vec2 {
        if f == 0 || f == self.last() {
            Vec2::Y
        } else {
            self.terrain.segment_normal(f - 1)
        }
    }

    /// A point on the feature's line.
    #[inline]
    pub(crate) fn anchor(&self, f: usize) -> Vec2 {
        self.pts[f.saturating_sub(1).min(self.pts.len() - 1)]
    }

    /// Where `c`'s perpendicular foot falls on feature `f`: -1 before its
    /// start, 0 on it, 1 past its end.
    #[inline]
    pub(crate) fn foot_side(&self, f: usize, c: Vec2) -> i32 {
        if f == 0 {
            return if c.x < self.pts[0].x { 0 } else { 1 };
        }
        if f == self.last() {
            return if c.x > self.pts[f - 1].x { 0 } else { -1 };
        }
        let (p0, p1) = (self.pts[f - 1], self.pts[f]);
        let d = p1 - p0;
        let t = (c - p0).dot(d);
        if t < 0.0 {
            -1
        } else if t > d.dot(d) {
            1
        } else {
            0
        }
    }

    /// Vertex `i` sits between features `i` and `i + 1`; it is a peak when
    /// the ground turns clockwise there.
    #[inline]
    pub(crate) fn is_peak(&self, i: usize) -> bool {
        cross(self.normal(i), self.normal(i + 1)) < -PEAK_SIN
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_points_validates() {
        assert!(Terrain::from_points(vec![]).is_err());
        assert!(Terrain::from_points(vec![Vec2::ZERO]).is_err());
        assert!(Terrain::from_points(vec![Vec2::ZERO, Vec2::new(0.0, 1.0)]).is_err());
        assert!(Terrain::from_points(vec![Vec2::new(1.0, 0.0), Vec2::ZERO]).is_err());
        assert!(Terrain::from_points(vec![Vec2::ZERO, Vec2::new(f32::NAN, 1.0)]).is_err());
        assert!(Terrain::from_points(vec![Vec2::ZERO, Vec2::new(1.0, f32::INFINITY)]).is_err());
        assert!(Terrain::from_points(vec![Vec2::new(-f32::MAX, 0.0), Vec2::new(f32::MAX, 0.0)]).is_err());
        let t = Terrain::from_points(vec![Vec2::ZERO, Vec2::new(1.0, 1.0)]).unwrap();
        assert_eq!(t.points(), &[Vec2::ZERO, Vec2::new(1.0, 1.0)]);
    }

    #[test]
    fn flat_ground_is_level_everywhere() {
        let t = Terrain::flat(10.0);
        assert_eq!(t.points(), &[Vec2::new(-10.0, 0.0), Vec2::new(10.0, 0.0)]);
        for x in [-100.0, -10.0, 0.0, 3.3, 10.0, 55.0] {
            assert_eq!(t.height_at(x), 0.0);
            assert_eq!(t.normal_at(x), Vec2::Y);
            assert_eq!(t.angle_at(x), 0.0);
        }
        // Degenerate widths still give a valid terrain.
        for hw in [0.0, -5.0, f32::NAN, f32::INFINITY] {
            let t = Terrain::flat(hw);
            assert!(t.points().iter().all(|p| p.is_finite()));
            assert!(t.points()[1].x > t.points()[0].x);
        }
    }

    #[test]
    fn slope_has_the_right_height_normal_and_angle() {
        let deg = 10.0f32;
        let a = deg.to_radians();
        let t = Terrain::slope(deg, 20.0);
        let tan = sin(a) / cos(a);
        for x in [-19.0, -1.0, 0.0, 2.5, 19.9] {
            assert!((t.height_at(x) - x * tan).abs() < 1e-5, "{x}");
            let n = t.normal_at(x);
            assert!((n - Vec2::new(-sin(a), cos(a))).length() < 1e-6, "{n}");
            assert!((t.angle_at(x) - a).abs() < 1e-6);
        }
        // Flat extension beyond the ends.
        assert!((t.height_at(50.0) - 20.0 * tan).abs() < 1e-5);
        assert!((t.height_at(-50.0) + 20.0 * tan).abs() < 1e-5);
        assert_eq!(t.normal_at(50.0), Vec2::Y);
        assert_eq!(t.angle_at(-50.0), 0.0);
        // Near-vertical and NaN angles are clamped, not infinite.
        for d in [90.0, -90.0, f32::NAN] {
            assert!(Terrain::slope(d, 5.0).points().iter().all(|p| p.is_finite()));
        }
    }

    #[test]
    fn height_interpolates_between_points() {
        let t = Terrain::from_points(vec![
            Vec2::new(0.0, 1.0),
            Vec2::new(1.0, 3.0),
            Vec2::new(3.0, 3.0),
            Vec2::new(4.0, 2.0),
        ])
        .unwrap();
        assert_eq!(t.height_at(0.5), 2.0);
        assert_eq!(t.height_at(1.0), 3.0);
        assert_eq!(t.height_at(2.0), 3.0);
        assert_eq!(t.height_at(3.5), 2.5);
        assert_eq!(t.height_at(-1.0), 1.0);
        assert_eq!(t.height_at(9.0), 2.0);
        assert_eq!(t.height_at(f32::NAN), 1.0);
        assert_eq!(t.height_at(f32::INFINITY), 2.0);
        assert_eq!(t.height_at(f32::NEG_INFINITY), 1.0);
        let n = t.normal_at(0.5);
        assert!((n - Vec2::new(-2.0, 1.0) / 5f32.sqrt()).length() < 1e-6);
        assert!((t.angle_at(3.5) + PI / 4.0).abs() < 1e-6);
        assert!(t.normal_at(f32::NAN).is_finite());
    }

    #[test]
    fn bumps_are_deterministic_and_sized() {
        let a = Terrain::bumps(0.3, 5, 10.0);
        let b = Terrain::bumps(0.3, 5, 10.0);
        let c = Terrain::bumps(0.3, 6, 10.0);
        let bits = |t: &Terrain| t.points().iter().map(|p| (p.x.to_bits(), p.y.to_bits())).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b));
        assert_ne!(bits(&a), bits(&c));

        let p = a.points();
        assert_eq!(p.len(), 201);
        assert_eq!(p[0].x, -10.0);
        assert_eq!(p[200].x, 10.0);
        for w in p.windows(2) {
            assert!((w[1].x - w[0].x - 0.1).abs() < 1e-4);
        }
        let (lo, hi) = p.iter().fold((f32::MAX, f32::MIN), |(lo, hi), q| (lo.min(q.y), hi.max(q.y)));
        assert!((hi - lo - 0.3).abs() < 1e-5, "{}", hi - lo);
        let mean = p.iter().map(|q| q.y).sum::<f32>() / p.len() as f32;
        assert!(mean.abs() < 1e-5, "{mean}");
        // Alternating knots: the ground genuinely rolls rather than drifting.
        let crossings = p.windows(2).filter(|w| (w[0].y < 0.0) != (w[1].y < 0.0)).count();
        assert!(crossings >= 20, "{crossings}");
        // Smooth: neighbouring slopes change gently.
        for w in p.windows(3) {
            let s0 = (w[1].y - w[0].y) / 0.1;
            let s1 = (w[2].y - w[1].y) / 0.1;
            assert!((s1 - s0).abs() < 1.0, "{s0} {s1}");
        }
    }

    #[test]
    fn bumps_survive_degenerate_inputs() {
        for (h, hw) in [(f32::NAN, 1.0), (1.0, f32::NAN), (0.0, 3.0), (-0.2, 0.0), (f32::INFINITY, 1.0)] {
            let t = Terrain::bumps(h, 1, hw);
            assert!(t.points().len() >= 2);
            assert!(t.points().iter().all(|p| p.is_finite()));
            assert!(t.points().windows(2).all(|w| w[1].x > w[0].x));
        }
    }

    #[test]
    fn lookups_match_a_linear_scan_on_a_big_terrain() {
        let t = Terrain::bumps(0.5, 77, 1000.0);
        assert_eq!(t.points().len(), 20_001);
        let mut rng = Rng::new(3);
        for _ in 0..2000 {
            let x = rng.range(-1000.0, 1000.0);
            let p = t.points();
            let i = p.windows(2).position(|w| x >= w[0].x && x < w[1].x).unwrap();
            let expect = p[i].y + (p[i + 1].y - p[i].y) * (x - p[i].x) / (p[i + 1].x - p[i].x);
            assert!((t.height_at(x) - expect).abs() < 1e-5);
            let n = t.normal_at(x);
            let d = p[i + 1] - p[i];
            assert!((n - Vec2::new(-d.y, d.x).normalize()).length() < 1e-6);
            assert!((n.length() - 1.0).abs() < 1e-6 && n.y > 0.0);
        }
    }
}
