//! The fighter's controller, run once a tick: it turns the action under way
//! into joint-servo targets, easing between key poses, keeping the centre of
//! mass over the feet and stepping when the capture point leaves the support.
//!
//! Everything is in the facing frame (the fighter faces +x). Where the hips
//! should go is in `hips`, which step to take in `steps`.

use crate::character::action::Action;
use crate::character::def::FighterDef;
use crate::character::getup::{GetUp, Order};
use crate::character::idle::IdleNoise;
use crate::character::ik::{swing_path, two_bone};
use crate::character::moves::{KeyPoses, Moves, Track};
use crate::character::pose::Pose;
use crate::character::poses;
use crate::character::senses::{Ground, Senses, FRONT, REAR};
use crate::character::skeleton::{joint, link};
use crate::character::tuning::Tuning;
use crate::math::{Vec2, PI};
use crate::snapshot::{Reader, SnapshotError, Writer};
use crate::tick::DT;

mod hips;
mod steps;

/// Body measurements the controller needs, from the body plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    /// Thigh length, hip to knee, m.
    pub thigh: f32,
    /// Shank length, knee to ankle, m.
    pub shank: f32,
    /// Ankle above the ground for a flat foot, m (the sole's radius included).
    pub ankle_height: f32,
    /// How far the sole reaches behind the ankle, m.
    pub heel: f32,
    /// How far the sole reaches ahead of the ankle, m.
    pub toe: f32,
    /// Each ankle's x relative to the centre of mass in the guard, m.
    pub guard_ankles: [f32; 2],
}

impl Geometry {
    /// How far the middle of the sole lies ahead of the ankle, m.
    pub fn sole_offset(&self) -> f32 {
        0.5 * (self.toe - self.heel)
    }

    /// Measures a body: lengths from `p`, the guard (`poses`') ankles by
    /// forward kinematics of `plan` with the feet flat.
    pub fn of(p: &crate::character::Proportions, plan: &crate::character::BodyPlan, poses: &KeyPoses) -> Geometry {
        let guard = poses::guard(poses).with_flat_feet(plan, 0.0);
        let frames = crate::character::forward_kinematics(plan, &guard, Vec2::ZERO);
        let ankle = |foot: usize| frames[foot].apply(plan.links[foot].joint_anchor);
        let mass = plan.total_mass();
        let com = plan.links.iter().zip(&frames).fold(Vec2::ZERO, |c, (l, f)| c + f.p * (l.mass / mass));
        let sole_radius = match plan.links[link::FOOT_L].shape {
            crate::physics::Shape::Capsule { radius, .. } => radius,
            _ => 0.0,
        };
        Geometry {
            thigh: p.thigh.0,
            shank: p.shank.0,
            ankle_height: p.ankle_height + sole_radius,
            heel: p.heel,
            toe: p.foot.0,
            guard_ankles: [ankle(link::FOOT_L).x - com.x, ankle(link::FOOT_R).x - com.x],
        }
    }
}

/// What one leg is doing: planted, unloading for a step, swinging, or
/// following the pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Leg {
    /// On the ground where it was put; the hips move over it.
    Planted,
    /// Planted, with a deliberate step to `to` to come: the weight goes onto
    /// the other foot first, since a foot still bearing it barely lifts and
    /// the body falls onto it.
    Unloading {
        /// Where the ankle is to land (facing frame), m.
        to: Vec2,
        /// The tick the unloading began.
        since: u64,
    },
    /// Travelling along a Bezier from one ankle position to another; a
    /// recovery step is one taken to catch a fall.
    Swing {
        /// The ankle's position at lift-off (facing frame), m.
        from: Vec2,
        /// Where the ankle is aimed to land (facing frame), m.
        to: Vec2,
        /// The tick the swing began.
        start: u64,
        /// How many ticks the swing takes.
        steps: u64,
        /// A recovery step, taken to catch a fall.
        recovery: bool,
    },
    /// Following the pose's own joint angles (a kick, the tuck of a jump).
    Posed,
}

/// The controller's whole state (it goes into snapshots).
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    /// The action under way.
    pub action: Action,
    /// Step at which the action began, and the target pose at that moment.
    started: u64,
    from: [f32; 12],
    /// The key pose of the moment, or the get-up's while down (degrees,
    /// laid out as in `poses`), before feedback and idle noise.
    pub target: [f32; 12],
    legs: [Leg; 2],
    /// A deliberate step still to take (step actions): the foot, and how far.
    /// The other foot then follows on its own, back to the guard.
    pending: Option<(usize, f32)>,
    /// Swings that have landed so far: recovery and deliberate steps alike.
    pub steps_taken: u32,
    /// Where each planted foot was put, and the largest slide seen since.
    planted_at: [Vec2; 2],
    /// The furthest (in x) a planted foot has slid from where it was put, m.
    pub max_foot_slip: f32,
    /// The foot that landed last; the other follows it back to the guard.
    last_landed: usize,
    /// The last step taken was a deliberate one: the other foot follows it,
    /// wherever the weight is.
    following: bool,
    /// Idle noise on the upper body, when on.
    idle: Option<IdleNoise>,
    airborne: bool,
    /// Down, and getting up.
    get_up: Option<GetUp>,
    /// An action asked for while the current one must finish first
    /// (`must_wait`); it begins once that is done.
    waiting: Option<Action>,
    /// The lean learnt standing on a slope (m, facing-wise; `SlopeLean::rate`).
    slope_lean: f32,
}

impl Controller {
    /// A controller standing in the guard (`poses`') with its ankles
    /// planted at `ankles` (facing frame), with idle noise if given.
    pub fn new(ankles: [Vec2; 2], idle: Option<IdleNoise>, poses: &KeyPoses) -> Controller {
        Controller {
            action: Action::Stand,
            started: 0,
            from: poses.stand,
            target: poses.stand,
            legs: [Leg::Planted; 2],
            pending: None,
            steps_taken: 0,
            planted_at: ankles,
            max_foot_slip: 0.0,
            last_landed: FRONT,
            following: false,
            idle,
            airborne: false,
            get_up: None,
            waiting: None,
            slope_lean: 0.0,
        }
    }

    /// The arena step (`Arena::steps`) the current action began on.
    pub fn started(&self) -> u64 {
        self.started
    }

    /// Down, or on the way back up.
    pub fn getting_up(&self) -> bool {
        self.get_up.is_some()
    }

    /// In the guard with its pose fully eased in: not on the way into it
    /// (the first ticks of a `stand` still hold nearly the last pose), the
    /// guard being `poses`'.
    pub fn guard_held(&self, poses: &KeyPoses) -> bool {
        self.action == Action::Stand && self.target == poses.stand
    }

    /// What each leg is doing (the debug overlay draws step targets from it).
    pub fn legs(&self) -> &[Leg; 2] {
        &self.legs
    }

    /// Standing on both feet, no step under way and not getting up: the
    /// ankles balance the body. (The get-up's hand-over and the steps' and
    /// kick's timings are tuned with the ankles compliant.)
    pub fn balancing(&self) -> bool {
        // A kick's weight shift too (`Kick::uphill`): kicks up a slope need
        // the ankles' balancing.
        let shifting = self.action == Action::Kick && matches!(self.legs, [Leg::Unloading { .. }, Leg::Planted]);
        (self.legs == [Leg::Planted; 2] || shifting) && self.get_up.is_none()
    }

    /// A step action's steps, and any other step, are over: both feet are
    /// planted and none is due (a held step button then asks for another).
    pub fn steps_done(&self) -> bool {
        self.pending.is_none() && !self.following && self.legs == [Leg::Planted; 2]
    }

    /// A step action's own steps are under way: a foot unloading for one,
    /// its swing, or the other foot still to follow (recovery steps are not
    /// its own; nor is a step not yet begun, which a `stand` still cancels).
    fn stepping(&self) -> bool {
        matches!(self.action, Action::StepForward | Action::StepBack)
            && (self.following
                || self.legs.iter().any(|l| matches!(l, Leg::Unloading { .. } | Leg::Swing { recovery: false, .. })))
    }

    /// Starts an action, or has it wait (`must_wait`); ignored while down
    /// (getting up comes first).
    pub fn act(&mut self, action: Action, def: &FighterDef, now: u64) {
        let (moves, tuning) = (&def.moves, &def.tuning);
        if self.get_up.is_some() {
            return;
        }
        self.waiting = self.must_wait(action, moves, now).then_some(action);
        if self.waiting.is_none() {
            self.begin(action, tuning, now);
        }
    }

    /// Must `action` wait for the current one? A `stand` (a button let go)
    /// waits for a step action's own steps, and for a strike's whole move:
    /// stood up out of a step halfway through, the body walks on; a strike
    /// cut short at its button's release never reaches out. A step waits
    /// while a leg follows its pose (a kick's leg up, a jump's tuck):
    /// brought down at once from the kick's height, the leg lands the body
    /// into a fall.
    fn must_wait(&self, action: Action, moves: &Moves, now: u64) -> bool {
        match action {
            Action::Stand => self.stepping() || (self.action.is_strike() && !self.key_pose(moves, now).1),
            Action::StepForward | Action::StepBack => self.legs.contains(&Leg::Posed),
            _ => false,
        }
    }

    fn begin(&mut self, action: Action, tuning: &Tuning, now: u64) {
        if takes_off(action) {
            // A step still unloading its foot is dropped: that foot would
            // lift during the kick or the jump (a swing under way is waited
            // for, `Kick::take_off_wait`). Not the rear foot's under a kick
            // (a step back's own, a follow-up, a tidy-up): the kick stands on
            // that foot and waits for it to land. Dropped, the same step was
            // planned again at once as a quick swing of a foot still bearing
            // weight, and the front foot slid on ahead under the hips.
            for (k, leg) in self.legs.iter_mut().enumerate() {
                if matches!(leg, Leg::Unloading { .. }) && !(action == Action::Kick && k == REAR) {
                    *leg = Leg::Planted;
                }
            }
        }
        self.action = action;
        self.started = now;
        self.from = self.target;
        self.airborne = false;
        self.pending = match action {
            Action::StepForward => Some((FRONT, tuning.steps.length)),
            Action::StepBack => Some((REAR, -tuning.steps.length)),
            _ => None,
        };
    }

    /// The current action began from the guard, not out of a step, a walk
    /// or another move (`Kick::thigh_lean`).
    fn began_in_guard(&self, moves: &Moves) -> bool {
        self.from == moves.poses.stand
    }

    fn elapsed(&self, now: u64) -> f32 {
        now.saturating_sub(self.started) as f32 * DT
    }

    /// The slope under the rear foot during a kick.
    fn kick_slope(&self, ground: Ground) -> Option<f32> {
        (self.action == Action::Kick).then(|| ground(self.planted_at[REAR].x).1)
    }

    /// A kick facing up a slope (`Kick::uphill`).
    fn kick_uphill(&self, ground: Ground, tuning: &Tuning) -> bool {
        self.kick_slope(ground).is_some_and(|a| a > tuning.kick.uphill)
    }

    /// The key-pose track of the current action (`moves`'): (time, pose)
    /// keys after the implicit start at `from`, and whether the last key is
    /// held.
    fn track<'m>(&self, moves: &'m Moves) -> &'m Track {
        moves.of(self.action)
    }

    fn key_pose(&self, moves: &Moves, now: u64) -> ([f32; 12], bool) {
        let track = self.track(moves);
        let (pose, done) = poses::sample(&moves.poses, &self.from, &track.keys, self.elapsed(now));
        (pose, done && !track.hold)
    }

    /// The eased key pose of the moment, with idle noise and no feedback at
    /// all (the kinematic drive), ending timed moves as `update` does.
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    pub fn key_pose_now(&mut self, def: &FighterDef, now: u64) -> Pose {
        let (moves, tuning) = (&def.moves, &def.tuning);
        let (key, finished) = self.key_pose(moves, now);
        self.target = key;
        if finished {
            // A timed move is over: back to guard, eased from where it ended.
            self.begin(Action::Stand, tuning, now);
        }
        self.noisy(poses::pose(&self.target), now)
    }

    fn noisy(&self, mut pose: Pose, now: u64) -> Pose {
        if let Some(idle) = &self.idle {
            for (q, d) in pose.joints.iter_mut().zip(idle.offsets(now as f32 * DT)) {
                *q += d;
            }
        }
        pose
    }

    /// One tick: returns the target pose (radians, facing frame) and which
    /// legs bear weight (their ankles get full stiffness).
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    pub fn update(
        &mut self,
        s: &Senses,
        ground: Ground,
        geo: &Geometry,
        def: &FighterDef,
        now: u64,
    ) -> (Pose, [bool; 2]) {
        let (moves, tuning) = (&def.moves, &def.tuning);
        if let Some(pose) = self.get_up(s, ground, geo, def, now) {
            return (pose, s.grounded);
        }
        if let Some(action) = self.waiting.filter(|&a| !self.must_wait(a, moves, now)) {
            self.waiting = None;
            self.begin(action, tuning, now);
        }
        let pose = self.key_pose_now(def, now);

        self.update_legs(s, ground, geo, def, now);
        let mut out = pose;
        let lean = if self.kick_slope(ground).is_some_and(|a| a.abs() > tuning.kick.uphill) {
            tuning.kick.slope_lean
        } else {
            1.0
        };
        let torso = 0.5 * PI + lean * pose.root - self.stumble_lean(s, tuning);
        self.learn_slope_lean(s, ground, geo, tuning);
        let hip = self.hip_target(s, ground, geo, &pose, tuning, now) + Vec2::new(self.slope_lean, 0.0);
        let mut support = [false; 2];
        for leg in [FRONT, REAR] {
            let [hip_j, knee_j, ankle_j] = joint::LEGS[leg];
            let ankle = match self.legs[leg] {
                // Where it was put down, on the ground: an unloaded foot is held
                // there rather than left to float.
                Leg::Planted | Leg::Unloading { .. } => Some(ground_ankle(ground, geo, self.planted_at[leg].x)),
                Leg::Swing { from, to, start, steps, recovery } => {
                    let t = (now.saturating_sub(start)) as f32 / steps as f32;
                    let lift =
                        if recovery && to.x < from.x { tuning.steps.recovery_back_lift } else { tuning.steps.lift };
                    Some(swing_path(from, to, lift, t))
                }
                Leg::Posed => {
                    if self.action == Action::Kick {
                        let ahead = poses::pose(&self.key_pose(moves, now + (tuning.kick.lead / DT).round() as u64).0);
                        out.joints[hip_j] = ahead.joints[hip_j];
                        out.joints[knee_j] = ahead.joints[knee_j];
                        if !self.began_in_guard(moves) {
                            // Out of a step or a walk the stance hip leaves
                            // the torso pitched as it is (below): the thigh
                            // makes up part of the lean instead.
                            out.joints[hip_j] += tuning.kick.thigh_lean * (torso - s.torso_angle);
                        }
                    }
                    None
                }
            };
            let loaded = on_ground(self.legs[leg]) && s.grounded[leg];
            support[leg] = loaded;
            if let Some(ankle) = ankle {
                // A loaded leg reaches from where the hips should be, and measures
                // from the torso as it should be, so its servos move the body and
                // right the torso (SIMBICON's stance hip). A leg in the air reaches
                // from the hips and torso as they are, so its foot goes where aimed.
                // A planted foot bearing little of the load reaches partly from
                // the body as it is (`bearing`).
                let (root, reference) = match (loaded, self.bearing(s, ground, leg, tuning)) {
                    (false, _) => (s.hip, s.torso_angle),
                    (true, None) => (hip, torso),
                    (true, Some(w)) => (s.hip + (hip - s.hip) * w, s.torso_angle + (torso - s.torso_angle) * w),
                };
                let (_, slope) = ground(ankle.x);
                [out.joints[hip_j], out.joints[knee_j], out.joints[ankle_j]] =
                    leg_angles(root, ankle, reference, slope, geo);
                if loaded {
                    let righting = if slope.abs() > tuning.level {
                        Some((tuning.balance.torso_gain, tuning.balance.torso_band))
                    } else if unhurried_swing(self.legs[1 - leg], tuning) && s.com_velocity.x < 0.0 {
                        Some((tuning.balance.swing_torso_gain, tuning.balance.swing_torso_band))
                    } else {
                        None
                    };
                    if let Some((gain, band)) = righting {
                        out.joints[hip_j] += gain * (s.torso_angle - torso - band).max(0.0);
                    }
                }
                if loaded && self.legs[1 - leg] == Leg::Posed && self.elapsed(now) < tuning.kick.righting {
                    // On one leg under a kick the hips cannot be carried over
                    // the foot in time, and trying to pitches the torso: the
                    // stance hip rights the torso only, measured from the leg
                    // as it stands. Only for a kick begun from the guard: one
                    // out of a step or a walk starts with the torso pitched
                    // well ahead of the kick's lean, and righting it swings
                    // the lightly loaded stance foot off the ground or back
                    // along it (issue #29). Its stance hip holds the torso
                    // as it is, and the kicking thigh makes up the height
                    // (`Kick::thigh_lean`).
                    let aim = if self.began_in_guard(moves) { torso } else { s.torso_angle };
                    let standing = leg_angles(s.hip, s.ankles[leg], aim, slope, geo)[0];
                    out.joints[hip_j] = standing + tuning.kick.torso_gain * (s.torso_angle - aim);
                }
            } else {
                // Level for the leg about where it is: a kicking leg lags its
                // (led) target by about the lead.
                let thigh = torso - PI + pose.joints[hip_j];
                let shank = thigh + pose.joints[knee_j];
                let (_, slope) = ground(s.ankles[leg].x);
                out.joints[ankle_j] = crate::math::wrap_angle(slope - shank - 0.5 * PI);
            }
        }
        (out, support)
    }

    /// How much of its reach from where the hips and torso should be a
    /// planted leg keeps, 0–1 (`Balance::bearing_share`); none when the
    /// rule does not apply or the foot bears its share. Only on a slope,
    /// while the other foot unloads for a step back: applied on level
    /// ground too, back walks slowed (a median 0.37 → 0.25 m in 4 s), and
    /// for steps forward too, steps down slopes ran on.
    fn bearing(&self, s: &Senses, ground: Ground, leg: usize, tuning: &Tuning) -> Option<f32> {
        let other = 1 - leg;
        let stepping_back = matches!(self.legs[other], Leg::Unloading { to, .. } if to.x < self.planted_at[other].x);
        let sloped = ground(s.ankles[leg].x).1.abs() > tuning.level;
        let share = tuning.balance.bearing_share;
        if self.legs[leg] != Leg::Planted || !stepping_back || !sloped || share <= 0.0 {
            return None;
        }
        let w = s.load_share(leg) / share;
        (w < 1.0).then_some(w)
    }

    /// While down: the get-up's pose, every leg following it. Once the feet
    /// are under the body they are planted, the balance controller raises
    /// it in a crouch, and the guard eases back in.
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    fn get_up(&mut self, s: &Senses, ground: Ground, geo: &Geometry, def: &FighterDef, now: u64) -> Option<Pose> {
        let tuning = &def.tuning;
        if self.get_up.is_none() {
            if !s.down {
                return None;
            }
            self.get_up = Some(GetUp::new(self.target, now));
            self.pending = None;
            self.waiting = None;
        }
        let [a, b] = s.ankles.map(|a| a.x);
        let support = (a.min(b) - geo.heel, a.max(b) + geo.toe);
        match self.get_up.as_mut().expect("set above").update(s, support, geo.thigh + geo.shank, def, now) {
            Order::Hold(target) => {
                self.target = target;
                self.legs = [Leg::Posed; 2];
                return Some(level_knees(poses::pose(&target), s, ground));
            }
            Order::Plant => {
                self.legs = [Leg::Planted; 2];
                self.planted_at = s.ankles;
                self.begin(Action::Crouch, tuning, now);
            }
            Order::Balance => {}
            Order::Done => {
                self.get_up = None;
                self.begin(Action::Stand, tuning, now);
            }
        }
        None
    }

    /// Writes the controller's state for a snapshot (`read` reads it back).
    pub fn write(&self, w: &mut Writer) {
        w.u8(self.action.index());
        w.u64(self.started);
        for v in self.from.iter().chain(&self.target) {
            w.f32(*v);
        }
        for leg in &self.legs {
            match *leg {
                Leg::Planted => w.u8(0),
                Leg::Posed => w.u8(3),
                Leg::Unloading { to, since } => {
                    w.u8(1);
                    w.vec2(to);
                    w.u64(since);
                }
                Leg::Swing { from, to, start, steps, recovery } => {
                    w.u8(2);
                    w.vec2(from);
                    w.vec2(to);
                    w.u64(start);
                    w.u64(steps);
                    w.bool(recovery);
                }
            }
        }
        w.bool(self.pending.is_some());
        let (leg, by) = self.pending.unwrap_or((0, 0.0));
        w.u8(leg as u8);
        w.f32(by);
        w.u32(self.steps_taken);
        w.vec2(self.planted_at[0]);
        w.vec2(self.planted_at[1]);
        w.f32(self.max_foot_slip);
        w.u8(self.last_landed as u8);
        w.bool(self.following);
        w.bool(self.airborne);
        w.bool(self.get_up.is_some());
        if let Some(g) = &self.get_up {
            g.write(w);
        }
        w.bool(self.waiting.is_some());
        w.u8(self.waiting.map_or(0, Action::index));
        w.f32(self.slope_lean);
    }

    /// Reads the state written by `write`; the idle noise is configuration
    /// (it comes from the scenario), so it is kept from `self`; the learnt
    /// slope lean is clamped to `tuning`'s `SlopeLean::max`.
    pub fn read(&self, r: &mut Reader, tuning: &Tuning) -> Result<Controller, SnapshotError> {
        let action = Action::from_index(r.u8()?).ok_or_else(|| SnapshotError("unknown action".into()))?;
        let started = r.u64()?;
        let mut from = [0.0; 12];
        let mut target = [0.0; 12];
        for v in from.iter_mut().chain(target.iter_mut()) {
            *v = r.f32()?;
        }
        let mut legs = [Leg::Planted; 2];
        for leg in &mut legs {
            *leg = match r.u8()? {
                0 => Leg::Planted,
                1 => Leg::Unloading { to: r.vec2()?, since: r.u64()? },
                2 => Leg::Swing {
                    from: r.vec2()?,
                    to: r.vec2()?,
                    start: r.u64()?,
                    steps: r.u64()?.max(1),
                    recovery: r.bool()?,
                },
                3 => Leg::Posed,
                k => return Err(SnapshotError(format!("unknown leg state {k}"))),
            };
        }
        let has_pending = r.bool()?;
        let leg = (r.u8()? as usize).min(1);
        let by = r.f32()?;
        Ok(Controller {
            action,
            started,
            from,
            target,
            legs,
            pending: has_pending.then_some((leg, by)),
            steps_taken: r.u32()?,
            planted_at: [r.vec2()?, r.vec2()?],
            max_foot_slip: r.f32()?,
            last_landed: (r.u8()? as usize).min(1),
            following: r.bool()?,
            idle: self.idle,
            airborne: r.bool()?,
            get_up: if r.bool()? { Some(GetUp::read(r)?) } else { None },
            waiting: {
                let (waiting, action) = (r.bool()?, r.u8()?);
                let action =
                    Action::from_index(action).ok_or_else(|| SnapshotError("unknown waiting action".into()))?;
                waiting.then_some(action)
            },
            slope_lean: r.f32()?.clamp(-tuning.slope_lean.max, tuning.slope_lean.max),
        })
    }
}

/// On the ground where it was put, and bearing weight if it touches.
fn on_ground(leg: Leg) -> bool {
    matches!(leg, Leg::Planted | Leg::Unloading { .. })
}

/// A kick or a jump: a move that lifts feet off the ground by itself.
fn takes_off(action: Action) -> bool {
    matches!(action, Action::Kick | Action::Jump)
}

/// A swing as slow as a deliberate step's (`Steps::unloaded_time`): not a
/// recovery step, a tidy-up, or a kick's landing.
fn unhurried_swing(leg: Leg, tuning: &Tuning) -> bool {
    matches!(leg, Leg::Swing { steps, recovery: false, .. } if steps >= (tuning.steps.unloaded_time / DT) as u64)
}

/// The get-up's poses are for flat ground. On a slope the shanks lie along
/// it, so each knee opens or closes by the slope under its foot and the
/// thighs and torso keep their angle to the vertical: otherwise a kneel
/// facing up a slope falls over backwards, and facing down forwards.
fn level_knees(mut pose: Pose, s: &Senses, ground: Ground) -> Pose {
    for (leg, knee) in [(FRONT, joint::KNEE_L), (REAR, joint::KNEE_R)] {
        pose.joints[knee] += ground(s.ankles[leg].x).1;
    }
    pose
}

/// The pose an action is about in `moves`: a strike's peak, a hold's pose.
pub fn key_pose(moves: &Moves, action: Action) -> &[f32; 12] {
    moves.key_pose(action)
}

/// Hip, knee and ankle angles (relative, facing frame) that put the ankle
/// at `ankle` from a hip at `hip` with the torso at `torso`, the foot flat
/// on ground of slope `slope`.
pub fn leg_angles(hip: Vec2, ankle: Vec2, torso: f32, slope: f32, geo: &Geometry) -> [f32; 3] {
    let (thigh, shank) = two_bone(hip, ankle, geo.thigh, geo.shank);
    // The thigh hangs from the torso with rest angle −π, the foot turns
    // forward from the shank by π/2.
    [
        crate::math::wrap_angle(thigh - torso + PI),
        crate::math::wrap_angle(shank - thigh),
        crate::math::wrap_angle(slope - shank - 0.5 * PI),
    ]
}

/// The ankle position of a flat foot standing at facing-frame x.
pub fn ground_ankle(ground: Ground, geo: &Geometry, x: f32) -> Vec2 {
    let (y, slope) = ground(x);
    Vec2::new(x, y + geo.ankle_height / crate::math::cos(slope))
}

/// The hip's height above the ankles in a pose: the mean over both legs of
/// their vertical extent in the pose's own forward kinematics.
pub fn pose_hip_height(pose: &Pose, geo: &Geometry) -> f32 {
    0.5 * (pose_leg_height(pose, geo, FRONT) + pose_leg_height(pose, geo, REAR))
}

/// One leg's vertical extent, hip to ankle, in a pose.
fn pose_leg_height(pose: &Pose, geo: &Geometry, leg: usize) -> f32 {
    let [hip, knee, _] = joint::LEGS[leg];
    let thigh = 0.5 * PI + pose.root - PI + pose.joints[hip];
    let shank = thigh + pose.joints[knee];
    -(geo.thigh * crate::math::sin(thigh) + geo.shank * crate::math::sin(shank))
}
