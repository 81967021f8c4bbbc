//! Stepping: swings that land, a swing turned into a recovery step when
//! its foot can no longer catch the body, and the next step to take (a
//! recovery step to the capture point, a step action's own, or back to
//! the guard's spread).

use super::*;

impl Controller {
    /// One tick of the legs: swings that are done land, unloaded feet lift,
    /// the kick's and the jump's legs leave and meet the ground, and with
    /// both feet down the next step is planned.
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    pub(super) fn update_legs(&mut self, s: &Senses, ground: Ground, geo: &Geometry, def: &FighterDef, now: u64) {
        let (moves, tuning) = (&def.moves, &def.tuning);
        // Swings end when their time is up and the foot has landed.
        for leg in [FRONT, REAR] {
            if let Leg::Swing { start, steps, .. } = self.legs[leg] {
                if now >= start + steps && (s.grounded[leg] || now >= start + 2 * steps) {
                    self.legs[leg] = Leg::Planted;
                    self.planted_at[leg] = s.ankles[leg];
                    self.last_landed = leg;
                    self.steps_taken += 1;
                }
            }
        }
        self.catch_with_swing(s, ground, geo, tuning, now);
        for leg in [FRONT, REAR] {
            if let Leg::Unloading { to, since } = self.legs[leg] {
                if self.action == Action::Kick && leg == FRONT {
                    // A kick's weight shift: the kick lifts this foot.
                    continue;
                }
                // Lift once the body could come to rest over the other foot,
                // or at `unload_max` — unless the body is still nearer this
                // foot than the other: it carries the body, and lifting it
                // drops the body; the step is given up and the foot stays.
                let capture = s.capture_point(geo.ankle_height);
                let timed_out = now >= since + (tuning.steps.unload_max / DT) as u64;
                if timed_out && (capture - s.ankles[leg].x).abs() < (capture - s.ankles[1 - leg].x).abs() {
                    self.legs[leg] = Leg::Planted;
                    continue;
                }
                if on_sole(geo, s.ankles[1 - leg].x, capture) || timed_out {
                    let time = if to.x < s.ankles[leg].x {
                        tuning.steps.unloaded_back_time
                    } else {
                        tuning.steps.unloaded_time
                    };
                    let steps = (time / DT) as u64;
                    self.legs[leg] = Leg::Swing { from: s.ankles[leg], to, start: now, steps, recovery: false };
                }
            }
        }
        if takes_off(self.action)
            && self.elapsed(now) < tuning.kick.take_off_wait
            && (self.legs.iter().any(|l| matches!(l, Leg::Swing { .. }))
                || (self.action == Action::Kick && matches!(self.legs[REAR], Leg::Unloading { .. })))
        {
            self.started = now;
        }
        if self.kick_uphill(ground, tuning) && self.elapsed(now) < tuning.kick.lift {
            // The kick's clock waits at its start while the weight is still
            // ahead of the rear foot.
            let ahead = s.capture_point(geo.ankle_height) > s.ankles[REAR].x + geo.toe;
            match self.legs[FRONT] {
                Leg::Planted if ahead && self.legs[REAR] == Leg::Planted => {
                    self.legs[FRONT] = Leg::Unloading { to: self.planted_at[FRONT], since: now };
                    self.started = now;
                }
                Leg::Unloading { since, .. } if ahead && now < since + (tuning.steps.unload_max / DT) as u64 => {
                    self.started = now
                }
                _ => {}
            }
        }
        // The kick's lead leg leaves the ground for the strike itself.
        let t = self.elapsed(now);
        let kicking = self.action == Action::Kick && (tuning.kick.lift..moves.kick_down).contains(&t);
        let jumping =
            self.action == Action::Jump && t >= moves.jump_lift && !(self.airborne && s.grounded.iter().any(|&g| g));
        if self.action == Action::Jump && t >= moves.jump_lift && !s.grounded.iter().any(|&g| g) {
            self.airborne = true;
        }
        if self.action == Action::Jump && self.airborne && s.grounded.iter().any(|&g| g) {
            // Landed: plant both feet where they are and stand.
            for leg in [FRONT, REAR] {
                self.legs[leg] = Leg::Planted;
                self.planted_at[leg] = s.ankles[leg];
            }
            self.begin(Action::Stand, tuning, now);
        }
        for leg in [FRONT, REAR] {
            let posed = (kicking && leg == FRONT) || (jumping && self.airborne);
            match (self.legs[leg], posed) {
                (l, true) if on_ground(l) => self.legs[leg] = Leg::Posed,
                (Leg::Posed, false) => {
                    // Back down where it left, or further on if the body has
                    // gone on ahead (a kick falls forward onto its foot).
                    let x = self.planted_at[leg].x.max(recovery_landing(s, geo, true, tuning));
                    let to = ground_ankle(ground, geo, x);
                    self.legs[leg] = Leg::Swing {
                        from: s.ankles[leg],
                        to,
                        start: now,
                        steps: (tuning.kick.landing_time / DT) as u64,
                        recovery: false,
                    };
                    // It lands as a deliberate step does: the other foot
                    // follows it, the weight first carried off that foot (swung
                    // in loaded from the lunge a kick ends in, it pitches the
                    // torso back and falls).
                    self.following = true;
                }
                _ => {}
            }
        }
        for leg in [FRONT, REAR] {
            if on_ground(self.legs[leg]) {
                self.max_foot_slip = self.max_foot_slip.max((s.ankles[leg].x - self.planted_at[leg].x).abs());
            }
        }
        if self.legs.iter().all(|&l| on_ground(l)) {
            self.plan_step(s, ground, geo, tuning, now);
        }
    }

    /// A deliberate swing (a step action's, a follow-up, a tidy-up) whose foot
    /// cannot catch the body becomes a recovery step: the capture point has
    /// left the stance foot's sole and passed the far end of the swing's
    /// target. `plan_step`, which would step, waits for both feet down, and
    /// a front foot swung forward while the body ran back (kicked back, it
    /// was asked to step forward) leaves the body to fall off its rear heel.
    /// Passing the target itself is not enough: a swing whose target the
    /// capture point is on lands the body. Not a swing quicker than a
    /// tidy-up's, which is the kick's landing, aimed at where the body falls
    /// already, nor forward on a slope, where a step down falls into its
    /// swing by design.
    fn catch_with_swing(&mut self, s: &Senses, ground: Ground, geo: &Geometry, tuning: &Tuning, now: u64) {
        for leg in [FRONT, REAR] {
            let Leg::Swing { to, recovery: false, steps, .. } = self.legs[leg] else { continue };
            let stance = 1 - leg;
            if steps < (tuning.steps.deliberate_time / DT) as u64
                || !(on_ground(self.legs[stance]) && s.grounded[stance])
            {
                continue;
            }
            let capture = s.capture_point(geo.ankle_height);
            let foot = s.ankles[stance].x;
            let back = capture < foot - geo.heel - tuning.steps.margin && capture < to.x - geo.heel;
            let level = ground(foot).1.abs() <= tuning.level;
            let forward = level && capture > foot + geo.toe + tuning.steps.margin && capture > to.x + geo.toe;
            if back || forward {
                let (x, time) = recovery_step(s, geo, stance, forward, tuning);
                let to = ground_ankle(ground, geo, x);
                let steps = (time / DT) as u64;
                self.legs[leg] = Leg::Swing { from: s.ankles[leg], to, start: now, steps, recovery: true };
                self.following = false;
            }
        }
    }

    /// Chooses the next step, if any: a recovery step when the capture point
    /// has left the support region (it overrides a deliberate step still
    /// unloading), a deliberate one for a step action, or a follow-up that
    /// restores the guard's spread.
    pub(super) fn plan_step(&mut self, s: &Senses, ground: Ground, geo: &Geometry, tuning: &Tuning, now: u64) {
        let t = &tuning.steps;
        let ahead = if s.ankles[FRONT].x >= s.ankles[REAR].x { FRONT } else { REAR };
        let behind = 1 - ahead;
        let capture = s.capture_point(geo.ankle_height);
        let lo = s.ankles[behind].x - geo.heel - t.margin;
        let hi = s.ankles[ahead].x + geo.toe + t.margin;
        // A step asked for while the last one's follow-up is due (a kick's
        // landing too) waits for it.
        let following = self.following;
        // A recovery step lands past the capture point, within the leg's reach.
        // (foot, where, how long its swing takes: none when it waits for the
        // weight to leave it first; a recovery step?)
        let step = if capture > hi {
            // Falling forward: the trailing foot, already unloaded, swings through.
            self.following = false;
            let (x, time) = recovery_step(s, geo, ahead, true, tuning);
            Some((behind, x, Some(time), true))
        } else if capture < lo {
            self.following = false;
            let (x, time) = recovery_step(s, geo, behind, false, tuning);
            Some((ahead, x, Some(time), true))
        } else if !(s.grounded[FRONT] && s.grounded[REAR]) || self.legs != [Leg::Planted; 2] {
            // Deliberate steps start from both feet down, one at a time.
            None
        } else if self.action == Action::Jump {
            // The feet stay where they are for a jump: a step's follow-up
            // lifting one during its crouch left it to jump off the other
            // (`Kick::take_off_wait`).
            None
        } else if self.get_up.is_some() {
            // Crouched at the end of a get-up, the feet stay where the rise
            // put them until the guard returns: a step towards the guard's
            // spread from there slides the loaded foot and chains into more.
            None
        } else if let Some((leg, by)) = self.pending.take_if(|_| !following) {
            self.following = true;
            // Feet out of the guard's order (crossed): the step takes its foot
            // past the other one by its length, as far as the leg reaches.
            let (x, past) = (s.ankles[leg].x + by, s.ankles[1 - leg].x + by);
            let crossed = (past - x) * by > 0.0;
            Some((leg, if crossed { within_reach(s, past, tuning) } else { x }, None, false))
        } else {
            // Back to the guard's spread: the foot that did not just land
            // steps to its place relative to the one that did, unless it is
            // the one carrying the body (the other is then the one to move).
            // After a deliberate step it is always the other foot, the weight
            // first moved off it: choosing by the weight would often undo the
            // step, which leaves the body behind it.
            let from_com = |l: usize| (s.ankles[l].x + geo.sole_offset() - s.com.x).abs();
            let mut stay = self.last_landed;
            self.following = false;
            if !following && from_com(1 - stay) + t.loaded_margin < from_com(stay) {
                stay = 1 - stay;
            }
            let other = 1 - stay;
            let spread = geo.guard_ankles[FRONT] - geo.guard_ankles[REAR];
            let place = s.ankles[stay].x + if other == FRONT { spread } else { -spread };
            let place = place.clamp(s.ankles[other].x - t.max_tidy_up, s.ankles[other].x + t.max_tidy_up);
            let off = (s.ankles[other].x - place).abs();
            let against = (place - s.ankles[other].x) * s.com_velocity.x < 0.0;
            let wait = !following && against && s.com_velocity.x.abs() > t.still_enough;
            (off > t.guard_tolerance && !wait).then(|| {
                let sloped = ground(s.ankles[stay].x).1.abs() > tuning.level;
                let over = on_sole(geo, s.ankles[stay].x, capture);
                let near = (capture - s.ankles[stay].x - geo.sole_offset()).abs() < t.tidy_reach;
                let quick = !following && ((off >= t.tidy_up && near) || over || sloped);
                (other, place, quick.then_some(t.deliberate_time), false)
            })
        };
        if let Some((leg, x, time, recovery)) = step {
            let to = ground_ankle(ground, geo, x);
            self.legs = [Leg::Planted; 2];
            self.legs[leg] = match time {
                None => Leg::Unloading { to, since: now },
                Some(time) => Leg::Swing { from: s.ankles[leg], to, start: now, steps: (time / DT) as u64, recovery },
            };
        }
    }
}

/// Is `x` over the sole of the foot whose ankle is at `ankle`?
fn on_sole(geo: &Geometry, ankle: f32, x: f32) -> bool {
    (ankle - geo.heel..=ankle + geo.toe).contains(&x)
}

/// Where a recovery step is aimed, before its margin: the capture point as
/// it will be when the foot comes down, the body having travelled on meanwhile.
fn landing(s: &Senses, geo: &Geometry, tuning: &Tuning) -> f32 {
    s.capture_point(geo.ankle_height) + s.com_velocity.x * tuning.steps.recovery_time
}

/// Where a recovery step back (or a kick's landing) lands: past the
/// capture point by `Steps::overshoot`, within the leg's reach.
fn recovery_landing(s: &Senses, geo: &Geometry, forward: bool, tuning: &Tuning) -> f32 {
    let overshoot = if forward { tuning.steps.overshoot } else { -tuning.steps.overshoot };
    within_reach(s, landing(s, geo, tuning) + overshoot, tuning)
}

/// A foot's x kept within the leg's reach of the hips (`Steps::max_step`).
fn within_reach(s: &Senses, x: f32, tuning: &Tuning) -> f32 {
    x.clamp(s.hip.x - tuning.steps.max_step, s.hip.x + tuning.steps.max_step)
}

/// A recovery step off the foot `stance`: where it lands and how long its
/// swing takes, s. Back, as `recovery_landing` has it. Forward, at
/// `Steps::capture_scale` times as far from the stance sole as the capture
/// point will be when the foot comes down (the body a pendulum over that
/// sole), within the leg's reach of where the hips will be then and at most
/// `Steps::max_stance` ahead of the stance foot; a swing longer than
/// `Steps::swing_reach` takes longer in proportion, up to
/// `Steps::max_slowdown` times: in the usual time the foot comes down short
/// of such a target, where it catches nothing.
fn recovery_step(s: &Senses, geo: &Geometry, stance: usize, forward: bool, tuning: &Tuning) -> (f32, f32) {
    let t = &tuning.steps;
    if !forward {
        return (recovery_landing(s, geo, false, tuning), t.recovery_time);
    }
    let pivot = s.ankles[stance].x + geo.sole_offset();
    let (capture, com) = s.capture_point_after(geo.ankle_height, pivot, t.recovery_time);
    let hip = s.hip.x + (com - s.com.x);
    let x = (pivot + t.capture_scale * (capture - pivot)).clamp(hip - t.max_step, hip + t.max_step);
    let x = x.min(s.ankles[stance].x + t.max_stance);
    let length = (x - s.ankles[1 - stance].x).abs();
    (x, t.recovery_time * (length / t.swing_reach).clamp(1.0, t.max_slowdown))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::character::BodyPlan;

    /// Standing still on flat ground with the ankles at `front` and `rear`
    /// (facing frame), the centre of mass midway.
    fn standing(front: f32, rear: f32) -> Senses {
        let mid = 0.5 * (front + rear);
        Senses {
            hip: Vec2::new(mid, 0.9),
            ankles: [Vec2::new(front, 0.075), Vec2::new(rear, 0.075)],
            torso_angle: 0.5 * PI,
            com: Vec2::new(mid, 0.95),
            com_velocity: Vec2::ZERO,
            grounded: [true; 2],
            load: [300.0; 2],
            down: false,
            gravity: 9.81,
        }
    }

    /// Where a step action's own foot is sent from feet at `front`, `rear`.
    fn step_target(action: Action, front: f32, rear: f32) -> f32 {
        let def = FighterDef::shared_default();
        let geo = Geometry::of(&def.body, &BodyPlan::new(&def.body), &def.moves.poses);
        let s = standing(front, rear);
        let ankles = s.ankles;
        let mut c = Controller::new(ankles, None, &def.moves.poses);
        c.act(action, &def, 0);
        c.update(&s, &|_| (0.0, 0.0), &geo, &def, 1);
        match c.legs {
            [Leg::Unloading { to, .. }, Leg::Planted] | [Leg::Planted, Leg::Unloading { to, .. }] => to.x,
            legs => panic!("no step planned: {legs:?}"),
        }
    }

    /// A step forward from the guard's feet whose senses never change: the
    /// legs after `ticks` ticks with the centre of mass at `com_x`.
    fn unloading_held(com_x: f32, ticks: u64) -> [Leg; 2] {
        let def = FighterDef::shared_default();
        let geo = Geometry::of(&def.body, &BodyPlan::new(&def.body), &def.moves.poses);
        let mut s = standing(0.25, -0.25);
        s.com.x = com_x;
        let mut c = Controller::new(s.ankles, None, &def.moves.poses);
        c.act(Action::StepForward, &def, 0);
        for now in 1..=ticks {
            c.update(&s, &|_| (0.0, 0.0), &geo, &def, now);
        }
        c.legs
    }

    #[test]
    fn an_unloading_foot_that_still_carries_the_body_is_not_lifted() {
        let max = (FighterDef::shared_default().tuning.steps.unload_max / DT) as u64;
        // The weight never leaves the front foot: past unload_max it stays
        // planted (lifted, it would drop the body).
        assert!(matches!(unloading_held(0.2, max - 5), [Leg::Unloading { .. }, Leg::Planted]));
        assert_eq!(unloading_held(0.2, max + 5), [Leg::Planted; 2]);
        // Over the rear foot's sole it lifts at once; nearer the rear foot
        // than the front, at unload_max.
        assert!(matches!(unloading_held(-0.22, 2), [Leg::Swing { .. }, Leg::Planted]));
        assert!(matches!(unloading_held(-0.1, max + 5), [Leg::Swing { .. }, Leg::Planted]));
    }

    #[test]
    fn a_step_from_crossed_feet_takes_its_foot_past_the_other() {
        let length = FighterDef::shared_default().tuning.steps.length;
        // In the guard's order the foot moves one step length.
        assert!((step_target(Action::StepForward, 0.25, -0.25) - (0.25 + length)).abs() < 1e-5);
        assert!((step_target(Action::StepBack, 0.25, -0.25) - (-0.25 - length)).abs() < 1e-5);
        // Crossed by 0.2 m, it lands a step length past the other foot.
        assert!((step_target(Action::StepForward, -0.1, 0.1) - (0.1 + length)).abs() < 1e-5);
        assert!((step_target(Action::StepBack, -0.1, 0.1) - (-0.1 - length)).abs() < 1e-5);
    }
}
