//! The easing between key poses: sampling a track of them, and a key pose
//! (degrees) as a `Pose` (radians). The poses and the tracks themselves are
//! data, the fighter's `Moves` (`moves`), where their layout is described.
//!
//! Legs on the ground are placed by IK (the pose's legs set the hip height);
//! ankles are always aimed to keep the foot flat on the ground (seed §6).

use crate::character::moves::{KeyPose, KeyPoses, PoseName};
use crate::character::pose::Pose;

/// A track of (time, pose) keys, the poses named in `poses`, after an
/// implicit start at `from`, eased between keys, at time `t`; and whether
/// `t` is past the last key.
pub fn sample(poses: &KeyPoses, from: &KeyPose, keys: &[(f32, PoseName)], t: f32) -> (KeyPose, bool) {
    let (mut t0, mut p0) = (0.0, *from);
    for &(t1, name) in keys {
        let p1 = poses.get(name);
        if t < t1 {
            let k = ease((t - t0) / (t1 - t0));
            let mut out = [0.0; 12];
            for i in 0..12 {
                out[i] = p0[i] + k * (p1[i] - p0[i]);
            }
            return (out, false);
        }
        (t0, p0) = (t1, *p1);
    }
    (p0, true)
}

/// Smoothstep easing in [0, 1]: the blend between two key poses.
pub fn ease(t: f32) -> f32 {
    let t = t.clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The guard (`KeyPoses::stand`) as a pose.
pub fn guard(poses: &KeyPoses) -> Pose {
    pose(&poses.stand)
}

/// A vector laid out as this module's (degrees) as a `Pose` (radians).
pub fn pose(v: &[f32; 12]) -> Pose {
    let mut joints = [0.0; 11];
    joints.copy_from_slice(&v[1..]);
    Pose::from_degrees(v[0], joints)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::character::pose::forward_kinematics;
    use crate::character::skeleton::{link, BodyPlan, Proportions};
    use crate::math::Vec2;

    #[test]
    fn stand_pose_puts_both_soles_level_and_flat() {
        let plan = BodyPlan::new(&Proportions::default());
        let pose = guard(&KeyPoses::default()).with_flat_feet(&plan, 0.0);
        let f = forward_kinematics(&plan, &pose, Vec2::ZERO);
        let (l, r) = (f[link::FOOT_L], f[link::FOOT_R]);
        assert!(l.q.angle().abs() < 1e-5 && r.q.angle().abs() < 1e-5);
        assert!((l.p.y - r.p.y).abs() < 0.002, "{} vs {}", l.p.y, r.p.y);
        assert!(l.p.x > 0.15 && r.p.x < -0.15, "front foot ahead, rear behind");
    }
}
