//! Where the hips should go: over the support at the pose's height, by
//! centre-of-mass feedback; and the torso's two leans, forward into a
//! stumble back and the one learnt standing still on a slope.

use super::*;

impl Controller {
    /// How far forward of the pose the torso is aimed (`Balance::stumble_lean`).
    pub(super) fn stumble_lean(&self, s: &Senses, tuning: &Tuning) -> f32 {
        let stumbling =
            self.get_up.is_none() && self.legs.iter().any(|l| matches!(l, Leg::Swing { recovery: true, .. }));
        if stumbling {
            tuning.balance.stumble_lean * (-s.com_velocity.x - tuning.balance.stumble_speed).max(0.0)
        } else {
            0.0
        }
    }

    /// Updates `slope_lean`: learnt standing still in the guard on a slope,
    /// kept while balancing, faded while stepping, gone on level ground or
    /// once down.
    pub(super) fn learn_slope_lean(&mut self, s: &Senses, ground: Ground, geo: &Geometry, tuning: &Tuning) {
        let lean = &tuning.slope_lean;
        let sloped = self.planted_at.iter().all(|a| ground(a.x).1.abs() > tuning.level);
        if self.get_up.is_some() || !sloped {
            self.slope_lean = 0.0;
        } else if self.balancing()
            && self.pending.is_none()
            && self.action == Action::Stand
            && s.com_velocity.x.abs() < lean.still
        {
            let middle = 0.5 * (self.planted_at[FRONT].x + self.planted_at[REAR].x) + geo.sole_offset();
            let off = middle - s.com.x;
            let beyond = off.signum() * (off.abs() - lean.band).max(0.0);
            self.slope_lean = (self.slope_lean + lean.rate * DT * beyond).clamp(-lean.max, lean.max);
        } else if !self.balancing() {
            self.slope_lean *= lean.fade;
        }
    }

    /// Where the hips should go: over the support, at the pose's height.
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    pub(super) fn hip_target(
        &self,
        s: &Senses,
        ground: Ground,
        geo: &Geometry,
        pose: &Pose,
        tuning: &Tuning,
        now: u64,
    ) -> Vec2 {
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
                if self.action == Action::Kick
                    && self.elapsed(now) < tuning.kick.lift
                    && !self.kick_uphill(ground, tuning)
                    && !matches!(self.legs[REAR], Leg::Unloading { .. } | Leg::Swing { .. })
                {
                    // The front foot pushes the hips back before it lifts
                    // (facing up a slope the weight has been carried back);
                    // not while the rear foot is still to land (the kick
                    // waits for it, `Kick::take_off_wait`).
                    center = sole(REAR);
                }
                let mut recovering = false;
                for leg in [FRONT, REAR] {
                    if let Leg::Unloading { since, .. } = self.legs[leg] {
                        let k = crate::character::poses::ease(
                            now.saturating_sub(since) as f32 * DT / tuning.steps.unload_time,
                        );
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
                    s.hip.x + tuning.balance.com_gain * (center - s.com.x)
                        - tuning.balance.com_damping * s.com_velocity.x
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
                        let unhurried = matches!(other, Leg::Unloading { .. }) || unhurried_swing(other, tuning);
                        if self.legs[leg] == Leg::Planted && unhurried {
                            let foot = spot(leg);
                            let (_, slope) = ground(foot.x);
                            let tan = |a: f32| crate::math::sin(a) / crate::math::cos(a);
                            let rise = (s.hip.y - foot.y).max(0.0);
                            x = x
                                .max(foot.x + rise * tan(-slope - tuning.balance.friction_angle))
                                .min(foot.x + rise * tan(-slope + tuning.balance.friction_angle));
                        }
                    }
                }
                // No lower than the pose asks, and low enough that every planted
                // leg keeps a little bend (the downhill leg on a slope) and a foot
                // stepping down the slope can reach where it is to land.
                // (Not for a swing quicker than a recovery step: the kick's
                // landing catches a body already falling onto it, and hips
                // pulled down for it in 0.12 s fold the stance knee.)
                let reach = tuning.balance.knee_slack * (geo.thigh + geo.shank);
                let downhill = self.legs.iter().filter_map(|l| match *l {
                    Leg::Swing { to, recovery: false, steps, .. }
                        if to.y < ground_y && steps >= (tuning.steps.recovery_time / DT) as u64 =>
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
