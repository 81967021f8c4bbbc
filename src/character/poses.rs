//! The key poses (seed §5, Fig. 14-1/14-2) as data, and the easing between
//! them.
//!
//! Each pose is a joint-angle vector in degrees, in the order root, neck,
//! shoulder_l, elbow_l, shoulder_r, elbow_r, hip_l, knee_l, ankle_l, hip_r,
//! knee_r, ankle_r (the `_l` side is the near side: the lead arm and the
//! front leg). Angles are in the facing-forward frame, positive
//! counter-clockwise: a positive root leans back, a positive shoulder
//! raises the arm forward, a negative knee bends.
//!
//! Legs on the ground are placed by IK (the pose's legs set the hip height);
//! ankles are always aimed to keep the foot flat on the ground (seed §6).

use crate::character::pose::Pose;

/// Guard: front foot ahead, rear foot behind, knees soft, fists at the chin.
/// The leg angles put both soles at the same height (0.8885 m below the hip).
pub const STAND: [f32; 12] = [0.0, 5.0, 5.0, 135.0, 0.0, 140.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0];
/// The lead arm straight out at shoulder height, the torso leaning into it.
pub const JAB: [f32; 12] = [-12.0, 12.0, 102.0, 0.0, 0.0, 140.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0];
/// The rear fist driven up past the chin, leaning back a little.
pub const UPPER: [f32; 12] = [6.0, 0.0, 5.0, 135.0, 150.0, 60.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0];
/// A front kick at the peak: lead thigh level, leg nearly straight, torso back.
pub const KICK: [f32; 12] = [14.0, -8.0, 20.0, 130.0, 10.0, 140.0, 100.0, -15.0, 0.0, -10.0, -8.0, 0.0];
/// Forearms up in front of the face, chin tucked.
pub const PROTECT: [f32; 12] = [-4.0, 15.0, 60.0, 150.0, 50.0, 150.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0];
/// Low and forward under a punch.
pub const DUCK: [f32; 12] = [-35.0, 30.0, 40.0, 130.0, 30.0, 135.0, 85.0, -70.0, 0.0, 45.0, -50.0, 0.0];
/// Legs driven straight for take-off, arms swung up.
pub const JUMP_PUSH: [f32; 12] = [0.0, 0.0, 80.0, 60.0, 70.0, 70.0, 5.0, 0.0, 0.0, -5.0, 0.0, 0.0];
/// Tucked in the air.
pub const JUMP: [f32; 12] = [0.0, 0.0, 40.0, 110.0, 30.0, 120.0, 70.0, -90.0, 0.0, 40.0, -90.0, 0.0];
/// Stepping forward: the guard with the torso 5° forward.
pub const STEP_FORWARD: [f32; 12] = [-5.0, 8.0, 5.0, 135.0, 0.0, 140.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0];
/// Stepping back: the guard with the torso 6° forward, so that the rear hip
/// has the range to reach back (leant back, it meets its 40° extension
/// limit and the foot comes down short).
pub const STEP_BACK: [f32; 12] = [-6.0, 3.0, 5.0, 135.0, 0.0, 140.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0];
/// The torso leant 22° forward, the head tipped back against it.
pub const LEAN_FORWARD: [f32; 12] = [-22.0, 18.0, 10.0, 135.0, 5.0, 140.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0];
/// The torso leant 16° back, the head tipped forward against it.
pub const LEAN_BACK: [f32; 12] = [16.0, -10.0, 5.0, 135.0, 0.0, 140.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0];
/// Knees deep, torso upright.
pub const CROUCH: [f32; 12] = [0.0, 5.0, 5.0, 135.0, 0.0, 140.0, 45.0, -55.0, 0.0, -20.0, -40.0, 0.0];

/// Getting up (see `getup`). Braced while falling: arms out, legs drawn in.
pub const BRACE: [f32; 12] = [0.0, 20.0, 70.0, 90.0, 70.0, 90.0, 40.0, -50.0, 0.0, 40.0, -50.0, 0.0];
/// Face down: hands under the shoulders, knees drawn under the hips.
pub const HANDS_AND_KNEES: [f32; 12] = [0.0, 20.0, 90.0, 20.0, 90.0, 20.0, 100.0, -100.0, -30.0, 100.0, -100.0, -30.0];
/// From hands and knees, the hips sat back towards the heels, the hands
/// still down: the centre of mass goes behind the knees, so that the body
/// rises onto them upright instead of tipping forward.
pub const SIT_BACK: [f32; 12] = [0.0, 20.0, 130.0, 0.0, 130.0, 0.0, 100.0, -140.0, -30.0, 100.0, -140.0, -30.0];
/// Pushed back upright onto the knees.
pub const KNEEL: [f32; 12] = [0.0, 0.0, 160.0, 0.0, 160.0, 0.0, 10.0, -100.0, -40.0, 10.0, -100.0, -40.0];
/// One knee down, the front foot ahead, its shank reaching forward.
pub const LUNGE: [f32; 12] = [0.0, 0.0, 60.0, 90.0, 60.0, 90.0, 90.0, -80.0, -10.0, 0.0, -100.0, -40.0];
/// Face up: palms pressed to the ground by the hips, knees drawn up.
pub const PRESS: [f32; 12] = [0.0, -40.0, -50.0, 0.0, -50.0, 0.0, 30.0, -60.0, 0.0, 30.0, -60.0, 0.0];
/// The legs swung over the head, the palms still pressing: the body rolls
/// back onto its shoulders.
pub const PLOW: [f32; 12] = [0.0, -40.0, -60.0, 0.0, -60.0, 0.0, 120.0, -60.0, 0.0, 120.0, -60.0, 0.0];
/// Over: the knees come down beside the head, face down.
pub const OVER: [f32; 12] = [0.0, -40.0, -60.0, 0.0, -60.0, 0.0, 120.0, -140.0, 0.0, 120.0, -140.0, 0.0];
/// Face down, stretched out, arms forward: where the face-down rise starts.
pub const FLAT: [f32; 12] = [0.0, 20.0, 90.0, 90.0, 90.0, 90.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
/// Low over both feet, ready to stand.
pub const SQUAT: [f32; 12] = [0.0, 20.0, 110.0, 10.0, 110.0, 10.0, 110.0, -110.0, 40.0, 110.0, -110.0, 40.0];

/// A track of (time, pose) keys after an implicit start at `from`, eased
/// between keys, at time `t`; and whether `t` is past the last key.
pub fn sample(from: &[f32; 12], keys: &[(f32, &[f32; 12])], t: f32) -> ([f32; 12], bool) {
    let (mut t0, mut p0) = (0.0, *from);
    for &(t1, p1) in keys {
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

/// The guard (`STAND`) as a pose.
pub fn guard() -> Pose {
    pose(&STAND)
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
        let pose = guard().with_flat_feet(&plan, 0.0);
        let f = forward_kinematics(&plan, &pose, Vec2::ZERO);
        let (l, r) = (f[link::FOOT_L], f[link::FOOT_R]);
        assert!(l.q.angle().abs() < 1e-5 && r.q.angle().abs() < 1e-5);
        assert!((l.p.y - r.p.y).abs() < 0.002, "{} vs {}", l.p.y, r.p.y);
        assert!(l.p.x > 0.15 && r.p.x < -0.15, "front foot ahead, rear behind");
    }
}
