//! Where the hips should go: over the support at the pose's height, by
//! centre-of-mass feedback; and the torso's two leans, forward into a
//! stumble back and the one learnt standing still on a slope.

use super::*;

/// Gain on the centre-of-mass error (1/1) and its velocity (s) when placing the hips.
const COM_GAIN: f32 = 1.0;
/// See `COM_GAIN`: the gain on the centre of mass's velocity, s.
const COM_DAMPING: f32 = 0.25;
/// Steepest a weight-bearing leg may lean from the ground's normal, rad:
/// the feet's friction cone (μ 0.8, 38.7°) less 5°.
const FRICTION_ANGLE: f32 = 0.59;
/// Planted legs stretch to at most this fraction of their length.
const KNEE_SLACK: f32 = 0.998;
/// Standing still in the guard on a slope steeper than `LEVEL` under both
/// feet, the hips' placement learns a lean: it integrates, at this rate
/// (1/s), how far the centre of mass sits from the middle of the support
/// beyond `SLOPE_LEAN_BAND`, up to `SLOPE_LEAN_MAX` (m). The stable PD gives
/// under load (`MotorModel::StablePd`): facing down a slope the bent uphill
/// knee sags until the centre of mass sits behind the middle, and the
/// straight downhill leg slides its foot down the slope.
const SLOPE_LEAN_RATE: f32 = 1.0;
/// How far (m) the centre of mass may sit from the middle of the support
/// before a lean is learnt: without it the body leans facing up a slope
/// too, where little is off, and kicks and back steps there suffer.
const SLOPE_LEAN_BAND: f32 = 0.08;
/// The learnt lean is kept while balancing and fades by this factor a tick
/// while a foot steps (dropped at once, a step down a steep slope falls).
const SLOPE_LEAN_FADE: f32 = 0.97;
/// Below this speed (m/s) the body is still enough to learn the lean from:
/// high enough that the slow drift back after the spawn counts as still.
const SLOPE_LEAN_STILL: f32 = 0.1;
/// On a recovery step backward the torso is aimed forward of the pose by
/// this much (rad) per m/s of the centre of mass's backward speed beyond
/// `STUMBLE_SPEED`: aimed as the pose has it, a body knocked back keeps its
/// torso back, each foot comes down near the centre of mass instead of
/// behind it, and it runs back faster with every step until it falls.
const STUMBLE_LEAN: f32 = 0.7;
/// The backward speed of the centre of mass (m/s) beyond which the torso
/// leans into a stumble (`STUMBLE_LEAN`).
const STUMBLE_SPEED: f32 = 0.4;

impl Controller {
    /// How far forward of the pose the torso is aimed (`STUMBLE_LEAN`).
    pub(super) fn stumble_lean(&self, s: &Senses) -> f32 {
        let stumbling =
            self.get_up.is_none() && self.legs.iter().any(|l| matches!(l, Leg::Swing { recovery: true, .. }));
        if stumbling {
            STUMBLE_LEAN * (-s.com_velocity.x - STUMBLE_SPEED).max(0.0)
        } else {
            0.0
        }
    }

    /// Updates `slope_lean`: learnt standing still in the guard on a slope,
    /// kept while balancing, faded while stepping, gone on level ground or
    /// once down.
    pub(super) fn learn_slope_lean(&mut self, s: &Senses, ground: Ground, geo: &Geometry) {
        let sloped = self.planted_at.iter().all(|a| ground(a.x).1.abs() > LEVEL);
        if self.get_up.is_some() || !sloped {
            self.slope_lean = 0.0;
        } else if self.balancing()
            && self.pending.is_none()
            && self.action == Action::Stand
            && s.com_velocity.x.abs() < SLOPE_LEAN_STILL
        {
            let middle = 0.5 * (self.planted_at[FRONT].x + self.planted_at[REAR].x) + geo.sole_offset();
            let off = middle - s.com.x;
            let beyond = off.signum() * (off.abs() - SLOPE_LEAN_BAND).max(0.0);
            self.slope_lean = (self.slope_lean + SLOPE_LEAN_RATE * DT * beyond).clamp(-SLOPE_LEAN_MAX, SLOPE_LEAN_MAX);
        } else if !self.balancing() {
            self.slope_lean *= SLOPE_LEAN_FADE;
        }
    }

    /// Where the hips should go: over the support, at the pose's height.
    pub(super) fn hip_target(&self, s: &Senses, ground: Ground, geo: &Geometry, pose: &Pose, now: u64) -> Vec2 {
        let sole = |l: usize| self.planted_at[l].x + geo.sole_offset();
        let stance: &[usize] = match self.legs.map(on_ground) {
            [true, true] => &[FRONT, REAR],
            [true, false] => &[FRONT],
            [false, true] => &[REAR],
            [false, false] => &[],
        };
        match stance {
            [] => s.hip,
            stance => {
                let spot = |l: usize| ground_ankle(ground, geo, self.planted_at[l].x);
                let mut ground_y = stance.iter().map(|&l| spot(l).y).sum::<f32>() / stance.len() as f32;
                if self.legs.contains(&Leg::Posed) {
                    // A kick's raised foot comes back down where it left, so
                    // the hips stand no higher over the ground than over both
                    // feet. Facing down a slope, the stance foot is the uphill
                    // one: risen to its height, the stance leg launches the
                    // body down the slope. Facing up, the stance foot's lower
                    // height is kept (at the mean, kicks up a slope fall).
                    ground_y = ground_y.min(0.5 * (spot(FRONT).y + spot(REAR).y));
                }
                // The height the pose gives the legs, not counting a kick's
                // raised leg (it says nothing about how high to stand).
                let height = match self.legs.map(|l| l == Leg::Posed) {
                    [true, false] => pose_leg_height(pose, geo, REAR),
                    [false, true] => pose_leg_height(pose, geo, FRONT),
                    _ => pose_hip_height(pose, geo),
                };
                let mut center = stance.iter().map(|&l| sole(l)).sum::<f32>() / stance.len() as f32;
                if self.action == Action::Kick && self.elapsed(now) < KICK_LIFT && !self.kick_uphill(ground) {
                    // The front foot pushes the hips back before it lifts
                    // (facing up a slope the weight has been carried back).
                    center = sole(REAR);
                }
                let mut recovering = false;
                for leg in [FRONT, REAR] {
                    if let Leg::Unloading { since, .. } = self.legs[leg] {
                        let k = crate::character::poses::ease(now.saturating_sub(since) as f32 * DT / UNLOAD_TIME);
                        center += k * (sole(1 - leg) - center);
                        // And down (or up) to the pose's height over that foot:
                        // on a slope, hips left at the mean height over the
                        // downhill foot straighten its leg, which then
                        // pushes it down the slope instead of bearing weight.
                        ground_y += k * (spot(1 - leg).y - ground_y);
                    }
                    if let Leg::Swing { to, recovery, .. } = self.legs[leg] {
                        // A deliberate step carries the body to midway between
                        // the feet; a recovery step lets it fall into the step.
                        center = 0.5 * (center + to.x + geo.sole_offset());
                        recovering |= recovery;
                    }
                }
                let mut x = if recovering {
                    s.hip.x
                } else {
                    s.hip.x + COM_GAIN * (center - s.com.x) - COM_DAMPING * s.com_velocity.x
                };
                if !recovering {
                    // A foot carrying the body alone, or taking it over, pushes
                    // along its leg: the hips stay where that push is inside
                    // the friction cone about the ground's normal, tilted on a
                    // slope, or the foot slides (downhill when the hips are
                    // asked to go uphill of it). Only while the other foot is
                    // unloading or on an unhurried swing: the quick steps (the
                    // get-up's guard steps) need the body carried into them.
                    // After a kick, too: otherwise its follow-up step slides
                    // the front foot back facing down a slope.
                    for leg in [FRONT, REAR] {
                        let other = self.legs[1 - leg];
                        let unhurried = matches!(other, Leg::Unloading { .. }) || unhurried_swing(other);
                        if self.legs[leg] == Leg::Planted && unhurried {
                            let foot = spot(leg);
                            let (_, slope) = ground(foot.x);
                            let tan = |a: f32| crate::math::sin(a) / crate::math::cos(a);
                            let rise = (s.hip.y - foot.y).max(0.0);
                            x = x
                                .max(foot.x + rise * tan(-slope - FRICTION_ANGLE))
                                .min(foot.x + rise * tan(-slope + FRICTION_ANGLE));
                        }
                    }
                }
                // No lower than the pose asks, and low enough that every planted
                // leg keeps a little bend (the downhill leg on a slope) and a foot
                // stepping down the slope can reach where it is to land.
                // (Not for a swing quicker than a recovery step: the kick's
                // landing catches a body already falling onto it, and hips
                // pulled down for it in 0.12 s fold the stance knee.)
                let reach = KNEE_SLACK * (geo.thigh + geo.shank);
                let downhill = self.legs.iter().filter_map(|l| match *l {
                    Leg::Swing { to, recovery: false, steps, .. }
                        if to.y < ground_y && steps >= (RECOVERY_STEP_TIME / DT) as u64 =>
                    {
                        Some(to)
                    }
                    _ => None,
                });
                // A step forward up the slope raises the body halfway to where it lands.
                let base = self.legs.iter().fold(ground_y, |base, l| match *l {
                    Leg::Swing { to, recovery: false, .. } if to.y > ground_y && to.x > x => {
                        base.max(0.5 * (ground_y + to.y))
                    }
                    _ => base,
                });
                let y = stance.iter().map(|&l| spot(l)).chain(downhill).fold(base + height, |y, foot| {
                    let dx = (x - foot.x).clamp(-reach, reach);
                    y.min(foot.y + (reach * reach - dx * dx).sqrt())
                });
                Vec2::new(x, y)
            }
        }
    }
}
