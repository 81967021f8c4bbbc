//! Two-bone inverse kinematics and the Bezier swing path of a stepping
//! foot (seed §6.1, §9.2), in the facing frame.

use crate::math::{atan2, Vec2};

/// World angles (facing frame) of the upper and lower bone that put the end
/// of a chain rooted at `root` on `target`, with the middle joint on the
/// counter-clockwise side of the root→target line: ahead of a leg reaching
/// down, as a knee is, and above a leg reaching forward. Out of reach, the
/// chain points straight at the target.
pub fn two_bone(root: Vec2, target: Vec2, upper: f32, lower: f32) -> (f32, f32) {
    let to = target - root;
    let reach = upper + lower;
    let d = to.length().clamp((upper - lower).abs() + 1e-4, reach - 1e-4);
    let toward = atan2(to.y, to.x);
    // Law of cosines for the angle between the upper bone and the root→target line.
    let c = ((upper * upper + d * d - lower * lower) / (2.0 * upper * d)).clamp(-1.0, 1.0);
    let bend = atan2((1.0 - c * c).sqrt(), c);
    let first = toward + bend;
    let knee = root + upper * Vec2::new(crate::math::cos(first), crate::math::sin(first));
    let end = root + to.normalize_or_zero() * d;
    let second = atan2(end.y - knee.y, end.x - knee.x);
    (first, second)
}

/// The cubic Bezier from `from` to `to` that lifts by `lift` on the way:
/// control points straight above both ends, so the foot leaves and lands
/// vertically.
pub fn swing_path(from: Vec2, to: Vec2, lift: f32, t: f32) -> Vec2 {
    let t = t.clamp(0.0, 1.0);
    let up = Vec2::new(0.0, lift);
    let (p0, p1, p2, p3) = (from, from + up, to + up, to);
    let s = 1.0 - t;
    s * s * s * p0 + 3.0 * s * s * t * p1 + 3.0 * s * t * t * p2 + t * t * t * p3
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{cos, sin};

    fn end_of(root: Vec2, (a, b): (f32, f32), l1: f32, l2: f32) -> (Vec2, Vec2) {
        let knee = root + l1 * Vec2::new(cos(a), sin(a));
        (knee, knee + l2 * Vec2::new(cos(b), sin(b)))
    }

    #[test]
    fn reaches_targets_in_range_with_the_knee_forward() {
        let hip = Vec2::new(0.0, 0.9);
        for target in [Vec2::new(0.2, 0.08), Vec2::new(-0.3, 0.1), Vec2::new(0.0, 0.3)] {
            let angles = two_bone(hip, target, 0.55, 0.39);
            let (knee, foot) = end_of(hip, angles, 0.55, 0.39);
            assert!((foot - target).length() < 1e-4, "{target:?} → {foot:?}");
            // The knee lies ahead of the hip→foot line.
            let line = target - hip;
            assert!(crate::math::cross(line, knee - hip) > 0.0, "knee bends backwards for {target:?}");
        }
    }

    #[test]
    fn out_of_reach_points_straight_at_the_target() {
        let (a, b) = two_bone(Vec2::ZERO, Vec2::new(0.0, -5.0), 0.55, 0.39);
        assert!((a - b).abs() < 0.05 && (a + 0.5 * crate::math::PI).abs() < 0.05);
    }

    #[test]
    fn swing_starts_and_ends_on_the_ground_and_lifts_between() {
        let (a, b) = (Vec2::new(0.0, 0.0), Vec2::new(0.3, 0.0));
        assert_eq!(swing_path(a, b, 0.1, 0.0), a);
        assert!((swing_path(a, b, 0.1, 1.0) - b).length() < 1e-6);
        let mid = swing_path(a, b, 0.1, 0.5);
        assert!((mid.x - 0.15).abs() < 1e-6 && (mid.y - 0.075).abs() < 1e-6);
    }
}
