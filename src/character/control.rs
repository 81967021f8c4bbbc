//! The fighter's controller, run once per 100 Hz tick: it eases between key
//! poses, keeps the centre of mass over the feet, steps when the capture
//! point leaves the support region, and turns all of that into joint-servo
//! targets. Everything is in the facing frame (the fighter faces +x).

use crate::character::action::Action;
use crate::character::idle::IdleNoise;
use crate::character::getup::{GetUp, Order};
use crate::character::ik::{swing_path, two_bone};
use crate::character::pose::Pose;
use crate::character::poses;
use crate::character::skeleton::link;
use crate::math::{Vec2, PI};
use crate::snapshot::{Reader, SnapshotError, Writer};

/// Seconds per tick.
pub(crate) const DT: f32 = 0.01;
/// Transition time into a held pose.
const EASE_IN: f32 = 0.15;
/// Gain on the centre-of-mass error (1/1) and its velocity (s) when placing the hips.
const COM_GAIN: f32 = 1.0;
const COM_DAMPING: f32 = 0.25;
/// The capture point may stray this far past the support region before a
/// step (negative: the step starts while it is still over the sole's end).
const STEP_MARGIN: f32 = -0.03;
/// Furthest a foot is put from under the hips, m.
const MAX_STEP: f32 = 0.55;
/// A recovery step lands this far past the capture point, m.
const STEP_OVERSHOOT: f32 = 0.08;
/// A foot further than this from its place in the guard steps back to it, m.
const GUARD_TOLERANCE: f32 = 0.08;
/// A guard correction of less than this (m) tidies a stance that is nearly
/// the guard: nothing is urgent, so the foot unloads first unless the body
/// is already over the other one (lifted at once, a foot bearing half the
/// weight let the body fall into recovery steps: 13 of 36 walks begun at
/// the spawn walked on when let go). A foot further out is part of a
/// recovery and steps at once (unloaded first, −4° forward steps ran on and
/// kicks on +5° were still moving 3 s after).
const TIDY_UP: f32 = 0.12;
/// A tidy-up of `TIDY_UP` or more steps at once only while the capture
/// point is within this (m) of the middle of the staying foot's sole;
/// further off, the foot unloads first. Lifted at once from the wide lunge
/// a kick down a 5° slope ends in (feet 0.8 m apart, the body midway), it
/// left the body 0.4 m from its one foot to fall forward into recovery
/// steps that ran on down the slope: every one of 30 such kicks fell 3–4 s
/// after, now 1 within 6 s (at 0.25 m, 21 of 41 forward steps down 4° went
/// astray; from 0.35 m, 8 or more of the kicks fell).
const TIDY_REACH: f32 = 0.3;
/// A tidy-up moves a foot at most this far (m); one further from its place
/// gets there in more steps. A stumble back can end with the front foot
/// behind the other: swung 0.6 m forward past it in one quick step, it
/// pitched the torso back 30°, hung short of the ground from hips risen to
/// the guard's height, and the body fell back into more recovery steps (9
/// of 90 backward head blows fell so, now none; over 400 CPU-against-CPU
/// minutes the first fall of a match came at a median 8.1 s, now 8.5).
/// 0.5 does as well, 0.4 less (4 of the 90 fall).
const MAX_TIDY_UP: f32 = 0.45;
/// While the centre of mass moves faster than this (m/s), a tidy-up that
/// would move a foot against the motion waits for it to slow (a step
/// action's own follow-up does not). Taken at once, it left the body
/// running on over one foot into more recovery steps: of forward pushes of
/// 150–320 N, 12 of 86 were not back in guard within 3 s, now 9, and of 41
/// steps back down an 8° slope 20 fell, now none (0.2–0.3 m/s do as well;
/// at 0.18, 9 of 41 steps back down 15° fall short of a foot length).
const STILL_ENOUGH: f32 = 0.25;
/// Steeper than this (rad, 6°) under the staying foot, a tidy-up steps at
/// once too: the weight carried onto a foot on a slope slides it downhill
/// (8 cm on −8°, where a step back then came to nothing).
const LEVEL: f32 = 0.105;
/// Standing still in the guard on a slope steeper than `LEVEL` under both
/// feet, the hips' placement learns a lean: it integrates, at this rate
/// (1/s), how far the centre of mass sits from the middle of the support
/// beyond `SLOPE_LEAN_BAND` (m), up to `SLOPE_LEAN_MAX` (m). The stable PD
/// gives under load (`MotorModel::Implicit`), and facing down 15° the bent
/// uphill knee sagged until the centre of mass sat 0.12–0.15 m behind the
/// middle: the straight downhill leg then slid its foot down the slope and
/// the fighter re-stepped it every 1.4 s (19 steps in 30 s standing, now 0).
/// The lean is kept while balancing and fades while a foot steps
/// (`SLOPE_LEAN_FADE` a tick; dropped at once as a step began, the eval's
/// step down and back up 15° fell). Without the band it leant the body
/// facing up 15° too, where little was off: 5 of 30 kicks fell there, and
/// 19 of 41 back steps fell short.
const SLOPE_LEAN_RATE: f32 = 1.0;
const SLOPE_LEAN_BAND: f32 = 0.08;
const SLOPE_LEAN_MAX: f32 = 0.15;
const SLOPE_LEAN_FADE: f32 = 0.97;
/// Below this speed (m/s) the body is still enough to learn the lean from.
/// At 0.05 the drift back after the spawn (0.07–0.15 m/s for 1.5 s) went
/// unlearnt until the front foot had slid and been stepped back once, and
/// steps begun in that time fell: 11 of 41 each way down 15°, now none
/// (0.1–0.2 do as well).
const SLOPE_LEAN_STILL: f32 = 0.1;
/// On a slope steeper than `LEVEL`, a loaded leg's hip also rights a torso
/// pitched back more than `TORSO_BAND` (rad, 12°) past its target, at this
/// gain (1/1) on the excess. Under the stable PD a loaded hip keeps a third
/// of its stiffness, and stepping down 8° the stance knee sagged and the
/// torso pitched up to 34° back: the front foot landed, slid 0.3–0.4 m down
/// the slope, and 36 of 41 forward steps there went 0.36–2.6 m instead of
/// one foot length (now 1). Only backward pitch: righted forward too, 6 of 30
/// kicks on +15° fell. Only on slopes: on level ground too, a 4 s walk
/// went 0.14 m instead of 0.71 and the eval's 300 N forward push was never
/// back in guard (level ground has a narrower case of its own,
/// `SWING_TORSO_GAIN`). (From a band of 11° or a gain of 0.45 the eval's
/// step down and back up 15° fell.)
const TORSO_GAIN: f32 = 0.35;
const TORSO_BAND: f32 = 0.2094;
/// On any ground, while the other foot is on an unhurried swing and the
/// body moves back, a loaded hip rights a torso pitched back more than
/// `SWING_TORSO_BAND` (rad, 17°) past its target, at this gain (1/1). The
/// swinging hip's push pitches the torso back; with the body moving back
/// too (stepping back, or walking in just after a blow) it went on to 35°
/// and the steps ran back into a fall. Held back walks of 4 s from 20 start
/// times went a median 0.27 m, now 0.35; steps back down 4°, 27 of 41
/// right, now 41; CPU against CPU over 400 minutes, falls 1403 → 1390.
/// (Righting whichever way the body moved, the 4 s forward walk went
/// 0.23–0.69 m instead of 0.71 by gain and band; at the slopes' gain and
/// band the back walk gained nothing and 2 of 37 kicks into an opponent
/// fell.)
const SWING_TORSO_GAIN: f32 = 1.0;
const SWING_TORSO_BAND: f32 = 0.3;
/// A foot this much nearer (m) the centre of mass than the other carries it.
const LOADED_MARGIN: f32 = 0.1;
const STEP_LIFT: f32 = 0.09;
/// A recovery step backward lifts its foot higher, m. In a 0.25 s swing the
/// foot lags its path (the hip servo's lag is about 0.08 s), and the body
/// sinks onto the stance knee as it falls back: at `STEP_LIFT` each foot
/// came down 0.15–0.3 m short of where it was aimed, and a body knocked
/// back ran on with every step. Of 90 blows of 38–66 N·s backward to the
/// head 25 fell, now 9, and the median run back went from 1.7 m to 0.7;
/// the largest backward push survived went from 359 N to 531. (0.15–0.19
/// do about as well; from 0.2, as many fall as before. Forward recovery
/// steps keep `STEP_LIFT`: lifted as high, 6 of 86 forward pushes fell and
/// 15 of 30 kicks up 15°.)
const RECOVERY_BACK_LIFT: f32 = 0.16;
const RECOVERY_STEP_TIME: f32 = 0.25;
const DELIBERATE_STEP_TIME: f32 = 0.3;
/// Before a deliberate step the hips carry the weight onto the other foot
/// over this long (s); the foot lifts once the capture point is over that
/// foot, or after `UNLOAD_MAX` (s) in any case. Lifted after 0.6 s, a foot
/// whose weight had not yet gone let the body fall towards it (walking in
/// just after a stumble, the feet crossed): over three sets of 400
/// CPU-against-CPU minutes, falls went 3591 → 3433 and the first fall of a
/// match came at a median 10.1–10.5 s, was 9.4–9.6 (0.9 s did about half
/// as well).
const UNLOAD_TIME: f32 = 0.2;
const UNLOAD_MAX: f32 = 1.2;
/// The swing of a foot so unloaded, s: unhurried, or the swinging hip's
/// push pitches the torso instead of moving the leg; slower still backward,
/// where the leg reaches from hips still over the other foot with its
/// ankle at the limit, so that the body has time to come back over it.
const UNLOADED_STEP_TIME: f32 = 0.4;
const UNLOADED_STEP_BACK_TIME: f32 = 0.5;
/// Steepest a weight-bearing leg may lean from the ground's normal, rad:
/// the feet's friction cone (μ 0.8, 38.7°) less 5°.
const FRICTION_ANGLE: f32 = 0.59;
/// Planted legs stretch to at most this fraction of their length.
const KNEE_SLACK: f32 = 0.998;
/// The kick's lead foot leaves the ground this long (s) after the action,
/// having pushed the hips back towards the rear foot. There is no time to
/// carry the weight over it: the body falls forward during the kick and
/// the kicking foot comes down where it catches it (`landing`).
const KICK_LIFT: f32 = 0.05;
/// The jump's push has the feet off the ground this long (s) into it.
const JUMP_LIFT: f32 = 0.3;
/// A kick or a jump stands on the feet it has: asked for in mid-step, it
/// waits at its start (for up to this long, s, into it) while a foot is in
/// the air, and `begin` drops a step whose foot is still unloading. Begun
/// at once, the kicking foot left the ground with the other still in the
/// air: of 82 kicks asked for 0.05–0.85 s into a step, 32 fell, now 13
/// (over 400 CPU-against-CPU minutes, 1345 falls, now 1185); of 82 such
/// jumps 45 fell, now 2 (with `plan_step` taking no step of a jump's own).
const TAKE_OFF_WAIT: f32 = 0.05;
/// The kicking leg follows the kick's track this far (s) ahead: its servos
/// lag their target by about that much on the way up.
const KICK_LEAD: f32 = 0.07;
/// On one leg under a kick, the stance hip's extra gain on the torso's
/// tilt error (1/1): the raised leg's swing pitches the torso forward.
const KICK_TORSO_GAIN: f32 = 0.6;
/// The stance hip rights the torso only for this long (s) into a kick,
/// until the pose is reached; then the stance leg carries the hips over its
/// foot again. Kept on to the landing, the hips are left behind and the
/// fighter fell after about half the kicks, on flat ground and on −5°.
const KICK_RIGHTING: f32 = 0.3;
/// Facing up a slope steeper than this (rad, 1.4°), the kick first carries
/// the weight onto the rear foot, as an unhurried step does, and begins
/// once the capture point is back over that foot (after `UNLOAD_MAX` in any
/// case). Begun at once, the front leg pushed the hips back and up the
/// slope, the rear foot hung in the air, the body flew back for 0.2 s and
/// the kick rose 0.33 m on +5° (1.01 on level ground), 0.15 on +15°; 25 of
/// 450 kicks on +1° to +15° fell. (On +1° the kick as it is did better.)
const KICK_UPHILL: f32 = 0.025;
/// A kick on a slope steeper than `KICK_UPHILL` either way leans the torso
/// back this much of the pose's lean: the lean is for a body falling
/// forward into the kick on level ground. Facing up, at the full lean the
/// torso was 28-33° back at the landing and the body ran on up the slope;
/// facing down, where the guard leans back already, 90 of 450 kicks on −1°
/// to −15° fell, 35 now (a narrow optimum: 93 at 0.4, 40 at 0.6).
const KICK_SLOPE_LEAN: f32 = 0.5;
/// On a recovery step backward the torso is aimed forward of the pose by
/// this much (rad) per m/s of the centre of mass's backward speed beyond
/// `STUMBLE_SPEED` (m/s). Aimed as the pose has it, a body knocked back kept
/// its torso 20–30° back, each foot came down near the centre of mass
/// instead of behind it, and it ran back faster with every step until it
/// fell 2–4 m on: of 90 blows of 38–66 N·s backward to the head 66 fell so,
/// now 25; to the torso 28, now 8. In CPU-against-CPU matches it was a
/// third of all falls. (From no speed at 0.5 rad per m/s as many were
/// caught, but a few more kicks down 15° fell; capped at 0.2–0.5 rad, half
/// as many were.)
const STUMBLE_LEAN: f32 = 0.7;
const STUMBLE_SPEED: f32 = 0.4;
/// The kicking foot comes down in this long (s): quickly, the body is
/// falling onto it.
const KICK_LANDING_TIME: f32 = 0.12;
/// A deliberate step moves the fighter about one foot length.
const STEP_LENGTH: f32 = 0.175;

/// What the controller reads from the world each tick (facing frame).
#[derive(Clone, Copy, Debug)]
pub struct Senses {
    pub hip: Vec2,
    pub ankles: [Vec2; 2],
    pub torso_angle: f32,
    pub com: Vec2,
    pub com_velocity: Vec2,
    /// Is each foot on the ground?
    pub grounded: [bool; 2],
    /// Is the fighter down (`Fighter::fallen`)?
    pub down: bool,
}

/// Ground height and slope angle (facing frame) under a facing-frame x.
pub type Ground<'a> = &'a dyn Fn(f32) -> (f32, f32);

/// Body measurements the controller needs, from the body plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    pub thigh: f32,
    pub shank: f32,
    /// Ankle above the ground for a flat foot.
    pub ankle_height: f32,
    pub heel: f32,
    pub toe: f32,
    /// Each ankle's x relative to the centre of mass in the guard.
    pub guard_ankles: [f32; 2],
}

impl Geometry {
    /// How far the middle of the sole lies ahead of the ankle.
    pub fn sole_offset(&self) -> f32 {
        0.5 * (self.toe - self.heel)
    }

    pub fn of(p: &crate::character::Proportions, plan: &crate::character::BodyPlan) -> Geometry {
        let guard = Pose::stand().with_flat_feet(plan, 0.0);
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

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Leg {
    /// On the ground where it was put; the hips move over it.
    Planted,
    /// Planted, with a deliberate step to `to` to come: the weight goes onto
    /// the other foot first, since a foot still bearing it barely lifts and
    /// the body falls onto it.
    Unloading { to: Vec2, since: u64 },
    /// Travelling along a Bezier from one ankle position to another; a
    /// recovery step is one taken to catch a fall.
    Swing { from: Vec2, to: Vec2, start: u64, steps: u64, recovery: bool },
    /// Following the pose's own joint angles (a kick, the tuck of a jump).
    Posed,
}

/// The controller's whole state (it goes into snapshots).
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    pub action: Action,
    /// Step at which the action began, and the target pose at that moment.
    started: u64,
    from: [f32; 12],
    pub target: [f32; 12],
    legs: [Leg; 2],
    /// A deliberate step still to take (step actions): the foot, and how far.
    /// The other foot then follows on its own, back to the guard.
    pending: Option<(usize, f32)>,
    pub steps_taken: u32,
    /// Where each planted foot was put, and the largest slide seen since.
    planted_at: [Vec2; 2],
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
    /// The lean learnt standing on a slope (m, facing-wise; `SLOPE_LEAN_RATE`).
    slope_lean: f32,
}

pub const FRONT: usize = 0;
pub const REAR: usize = 1;

impl Controller {
    pub fn new(ankles: [Vec2; 2], idle: Option<IdleNoise>) -> Controller {
        Controller {
            action: Action::Stand,
            started: 0,
            from: poses::STAND,
            target: poses::STAND,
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

    /// Down, or on the way back up.
    pub fn getting_up(&self) -> bool {
        self.get_up.is_some()
    }

    /// In the guard with its pose fully eased in: not on the way into it
    /// (the first ticks of a `stand` still hold nearly the last pose).
    pub fn guard_held(&self) -> bool {
        self.action == Action::Stand && self.target == poses::STAND
    }

    /// What each leg is doing (the debug overlay draws step targets from it).
    pub fn legs(&self) -> &[Leg; 2] {
        &self.legs
    }

    /// Standing on both feet, no step under way and not getting up: the
    /// ankles balance the body. (The get-up's hand-over and the steps' and
    /// kick's timings are tuned with the ankles compliant.)
    pub fn balancing(&self) -> bool {
        // A kick's weight shift too (`KICK_UPHILL`): without the ankles'
        // balancing, 46 of 450 kicks on +1° to +15° fell, 3 with it.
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
            && (self.following || self.legs.iter().any(|l| matches!(l, Leg::Unloading { .. } | Leg::Swing { recovery: false, .. })))
    }

    /// Starts an action, or has it wait (`must_wait`); ignored while down
    /// (getting up comes first).
    pub fn act(&mut self, action: Action, now: u64) {
        if self.get_up.is_some() {
            return;
        }
        self.waiting = self.must_wait(action, now).then_some(action);
        if self.waiting.is_none() {
            self.begin(action, now);
        }
    }

    /// Must `action` wait for the current one? A `stand` (a button let go)
    /// waits for a step action's own steps, and for a strike's whole move:
    /// standing up out of a step halfway through made the body walk on,
    /// 0.7–5.7 m in 5 s, and sometimes fall; and a strike cut short at its
    /// button's release never reached out (a 0.03 s tap of jab stopped it
    /// in its wind-up). A step waits while a leg follows its pose (a kick's
    /// leg up, a jump's tuck): brought down at once from the kick's height,
    /// the leg landed the body into a fall (6 of 12 steps forward asked
    /// 0.05–0.6 s into a kick fell).
    fn must_wait(&self, action: Action, now: u64) -> bool {
        match action {
            Action::Stand => self.stepping() || (self.action.is_strike() && !self.key_pose(now).1),
            Action::StepForward | Action::StepBack => self.legs.contains(&Leg::Posed),
            _ => false,
        }
    }

    fn begin(&mut self, action: Action, now: u64) {
        if takes_off(action) {
            // A step still unloading its foot is dropped: that foot would
            // lift during the kick or the jump (a swing under way is waited
            // for, `TAKE_OFF_WAIT`).
            for leg in &mut self.legs {
                if matches!(leg, Leg::Unloading { .. }) {
                    *leg = Leg::Planted;
                }
            }
        }
        self.action = action;
        self.started = now;
        self.from = self.target;
        self.airborne = false;
        self.pending = match action {
            Action::StepForward => Some((FRONT, STEP_LENGTH)),
            Action::StepBack => Some((REAR, -STEP_LENGTH)),
            _ => None,
        };
    }

    fn elapsed(&self, now: u64) -> f32 {
        now.saturating_sub(self.started) as f32 * DT
    }

    /// The slope under the rear foot during a kick.
    fn kick_slope(&self, ground: Ground) -> Option<f32> {
        (self.action == Action::Kick).then(|| ground(self.planted_at[REAR].x).1)
    }

    /// A kick facing up a slope (`KICK_UPHILL`).
    fn kick_uphill(&self, ground: Ground) -> bool {
        self.kick_slope(ground).is_some_and(|a| a > KICK_UPHILL)
    }

    /// The key-pose track of the current action: (time, pose) keys after the
    /// implicit start at `from`, and whether the last key is held.
    fn track(&self) -> (&'static [(f32, &'static [f32; 12])], bool) {
        use poses::*;
        match self.action {
            Action::Stand => (&[(EASE_IN, &STAND)], true),
            Action::Jab => (&[(0.12, &JAB), (0.22, &JAB), (0.38, &STAND)], false),
            Action::Upper => (&[(0.08, &CROUCH), (0.2, &UPPER), (0.28, &UPPER), (0.46, &STAND)], false),
            Action::Kick => (&[(0.13, &KICK), (0.27, &KICK), (0.49, &STAND)], false),
            Action::Protect => (&[(EASE_IN, &PROTECT)], true),
            Action::Duck => (&[(EASE_IN, &DUCK)], true),
            Action::Crouch => (&[(EASE_IN, &CROUCH)], true),
            Action::LeanForward => (&[(EASE_IN, &LEAN_FORWARD)], true),
            Action::LeanBack => (&[(EASE_IN, &LEAN_BACK)], true),
            Action::StepForward => (&[(EASE_IN, &STEP_FORWARD)], true),
            Action::StepBack => (&[(EASE_IN, &STEP_BACK)], true),
            Action::Jump => (&[(0.2, &CROUCH), (JUMP_LIFT, &JUMP_PUSH), (0.45, &JUMP)], true),
        }
    }

    fn key_pose(&self, now: u64) -> ([f32; 12], bool) {
        let (keys, hold) = self.track();
        let (pose, done) = poses::sample(&self.from, keys, self.elapsed(now));
        (pose, done && !hold)
    }

    /// The eased key pose of the moment, with idle noise and no feedback at
    /// all (the kinematic drive), ending timed moves as `update` does.
    pub fn key_pose_now(&mut self, now: u64) -> Pose {
        let (key, finished) = self.key_pose(now);
        self.target = key;
        if finished {
            // A timed move is over: back to guard, eased from where it ended.
            self.begin(Action::Stand, now);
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
    pub fn update(&mut self, s: &Senses, ground: Ground, geo: &Geometry, now: u64) -> (Pose, [bool; 2]) {
        if let Some(pose) = self.get_up(s, ground, geo, now) {
            return (pose, s.grounded);
        }
        if let Some(action) = self.waiting.filter(|&a| !self.must_wait(a, now)) {
            self.waiting = None;
            self.begin(action, now);
        }
        let pose = self.key_pose_now(now);

        self.update_legs(s, ground, geo, now);
        let mut out = pose;
        let lean = if self.kick_slope(ground).is_some_and(|a| a.abs() > KICK_UPHILL) { KICK_SLOPE_LEAN } else { 1.0 };
        let torso = 0.5 * PI + lean * pose.root - self.stumble_lean(s);
        self.learn_slope_lean(s, ground, geo);
        let hip = self.hip_target(s, ground, geo, &pose, now) + Vec2::new(self.slope_lean, 0.0);
        let mut support = [false; 2];
        for leg in [FRONT, REAR] {
            let (hip_j, knee_j, ankle_j) = if leg == FRONT { (5, 6, 7) } else { (8, 9, 10) };
            let ankle = match self.legs[leg] {
                // Where it was put down, on the ground: an unloaded foot is held
                // there rather than left to float.
                Leg::Planted | Leg::Unloading { .. } => Some(ground_ankle(ground, geo, self.planted_at[leg].x)),
                Leg::Swing { from, to, start, steps, recovery } => {
                    let t = (now.saturating_sub(start)) as f32 / steps as f32;
                    let lift = if recovery && to.x < from.x { RECOVERY_BACK_LIFT } else { STEP_LIFT };
                    Some(swing_path(from, to, lift, t))
                }
                Leg::Posed => {
                    if self.action == Action::Kick {
                        let ahead = poses::pose(&self.key_pose(now + (KICK_LEAD / DT).round() as u64).0);
                        out.joints[hip_j] = ahead.joints[hip_j];
                        out.joints[knee_j] = ahead.joints[knee_j];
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
                let (root, reference) = if loaded { (hip, torso) } else { (s.hip, s.torso_angle) };
                let (_, slope) = ground(ankle.x);
                [out.joints[hip_j], out.joints[knee_j], out.joints[ankle_j]] =
                    leg_angles(root, ankle, reference, slope, geo);
                if loaded {
                    let righting = if slope.abs() > LEVEL {
                        Some((TORSO_GAIN, TORSO_BAND))
                    } else if unhurried_swing(self.legs[1 - leg]) && s.com_velocity.x < 0.0 {
                        Some((SWING_TORSO_GAIN, SWING_TORSO_BAND))
                    } else {
                        None
                    };
                    if let Some((gain, band)) = righting {
                        out.joints[hip_j] += gain * (s.torso_angle - torso - band).max(0.0);
                    }
                }
                if loaded && self.legs[1 - leg] == Leg::Posed && self.elapsed(now) < KICK_RIGHTING {
                    // On one leg under a kick the hips cannot be carried over
                    // the foot in time, and trying to pitches the torso: the
                    // stance hip rights the torso only, measured from the leg
                    // as it stands.
                    let standing = leg_angles(s.hip, s.ankles[leg], torso, slope, geo)[0];
                    out.joints[hip_j] = standing + KICK_TORSO_GAIN * (s.torso_angle - torso);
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

    /// While down: the get-up's pose, every leg following it. Once the feet
    /// are under the body they are planted, the balance controller raises
    /// it in a crouch, and the guard eases back in.
    fn get_up(&mut self, s: &Senses, ground: Ground, geo: &Geometry, now: u64) -> Option<Pose> {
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
        match self.get_up.as_mut().expect("set above").update(s, support, geo.thigh + geo.shank, now) {
            Order::Hold(target) => {
                self.target = target;
                self.legs = [Leg::Posed; 2];
                return Some(level_knees(poses::pose(&target), s, ground));
            }
            Order::Plant => {
                self.legs = [Leg::Planted; 2];
                self.planted_at = s.ankles;
                self.begin(Action::Crouch, now);
            }
            Order::Balance => {}
            Order::Done => {
                self.get_up = None;
                self.begin(Action::Stand, now);
            }
        }
        None
    }

    /// How far forward of the pose the torso is aimed (`STUMBLE_LEAN`).
    fn stumble_lean(&self, s: &Senses) -> f32 {
        let stumbling = self.get_up.is_none() && self.legs.iter().any(|l| matches!(l, Leg::Swing { recovery: true, .. }));
        if stumbling {
            STUMBLE_LEAN * (-s.com_velocity.x - STUMBLE_SPEED).max(0.0)
        } else {
            0.0
        }
    }

    /// Updates `slope_lean`: learnt standing still in the guard on a slope,
    /// kept while balancing, faded while stepping, gone on level ground or
    /// once down.
    fn learn_slope_lean(&mut self, s: &Senses, ground: Ground, geo: &Geometry) {
        let sloped = self.planted_at.iter().all(|a| ground(a.x).1.abs() > LEVEL);
        if self.get_up.is_some() || !sloped {
            self.slope_lean = 0.0;
        } else if self.balancing() && self.pending.is_none() && self.action == Action::Stand && s.com_velocity.x.abs() < SLOPE_LEAN_STILL {
            let middle = 0.5 * (self.planted_at[FRONT].x + self.planted_at[REAR].x) + geo.sole_offset();
            let off = middle - s.com.x;
            let beyond = off.signum() * (off.abs() - SLOPE_LEAN_BAND).max(0.0);
            self.slope_lean = (self.slope_lean + SLOPE_LEAN_RATE * DT * beyond).clamp(-SLOPE_LEAN_MAX, SLOPE_LEAN_MAX);
        } else if !self.balancing() {
            self.slope_lean *= SLOPE_LEAN_FADE;
        }
    }

    /// Where the hips should go: over the support, at the pose's height.
    fn hip_target(&self, s: &Senses, ground: Ground, geo: &Geometry, pose: &Pose, now: u64) -> Vec2 {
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
                    // one: risen to its height, the stance leg launched the
                    // body down the slope (every one of 30 kicks on −15° fell;
                    // 15 with this alone). Facing up, the stance foot's lower
                    // height is kept: at the mean, 16 of 30 kicks on +15° fell.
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
                        let k = crate::character::ik::ease(now.saturating_sub(since) as f32 * DT / UNLOAD_TIME);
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
                    // After a kick, too: its follow-up step slid the front
                    // foot back on −5° and 25 of 30 kicks fell (with the
                    // ankles compliant in the guard, this limit had made
                    // every one of them fall).
                    for leg in [FRONT, REAR] {
                        let other = self.legs[1 - leg];
                        let unhurried = matches!(other, Leg::Unloading { .. }) || unhurried_swing(other);
                        if self.legs[leg] == Leg::Planted && unhurried {
                            let foot = spot(leg);
                            let (_, slope) = ground(foot.x);
                            let tan = |a: f32| crate::math::sin(a) / crate::math::cos(a);
                            let rise = (s.hip.y - foot.y).max(0.0);
                            x = x.max(foot.x + rise * tan(-slope - FRICTION_ANGLE)).min(foot.x + rise * tan(-slope + FRICTION_ANGLE));
                        }
                    }
                }
                // No lower than the pose asks, and low enough that every planted
                // leg keeps a little bend (the downhill leg on a slope) and a foot
                // stepping down the slope can reach where it is to land.
                // (Not for a swing quicker than a recovery step: the kick's
                // landing catches a body already falling onto it, and hips
                // pulled down 20 cm for it in 0.12 s folded the stance knee:
                // of 30 kicks facing down 15°, 15 fell, 6 without it.)
                let reach = KNEE_SLACK * (geo.thigh + geo.shank);
                let downhill = self.legs.iter().filter_map(|l| match *l {
                    Leg::Swing { to, recovery: false, steps, .. } if to.y < ground_y && steps >= (RECOVERY_STEP_TIME / DT) as u64 => Some(to),
                    _ => None,
                });
                // A step forward up the slope raises the body halfway to where it lands.
                let base = self.legs.iter().fold(ground_y, |base, l| match *l {
                    Leg::Swing { to, recovery: false, .. } if to.y > ground_y && to.x > x => base.max(0.5 * (ground_y + to.y)),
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

    fn update_legs(&mut self, s: &Senses, ground: Ground, geo: &Geometry, now: u64) {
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
        self.catch_with_swing(s, ground, geo, now);
        for leg in [FRONT, REAR] {
            if let Leg::Unloading { to, since } = self.legs[leg] {
                if self.action == Action::Kick && leg == FRONT {
                    // A kick's weight shift: the kick lifts this foot.
                    continue;
                }
                // Lift once the body could come to rest over the other foot.
                if on_sole(geo, s.ankles[1 - leg].x, capture_point(s, geo)) || now >= since + (UNLOAD_MAX / DT) as u64 {
                    let time = if to.x < s.ankles[leg].x { UNLOADED_STEP_BACK_TIME } else { UNLOADED_STEP_TIME };
                    let steps = (time / DT) as u64;
                    self.legs[leg] = Leg::Swing { from: s.ankles[leg], to, start: now, steps, recovery: false };
                }
            }
        }
        if takes_off(self.action) && self.elapsed(now) < TAKE_OFF_WAIT && self.legs.iter().any(|l| matches!(l, Leg::Swing { .. })) {
            self.started = now;
        }
        if self.kick_uphill(ground) && self.elapsed(now) < KICK_LIFT {
            // The kick's clock waits at its start while the weight is still
            // ahead of the rear foot.
            let ahead = capture_point(s, geo) > s.ankles[REAR].x + geo.toe;
            match self.legs[FRONT] {
                Leg::Planted if ahead && self.legs[REAR] == Leg::Planted => {
                    self.legs[FRONT] = Leg::Unloading { to: self.planted_at[FRONT], since: now };
                    self.started = now;
                }
                Leg::Unloading { since, .. } if ahead && now < since + (UNLOAD_MAX / DT) as u64 => self.started = now,
                _ => {}
            }
        }
        // The kick's lead leg leaves the ground for the strike itself.
        let t = self.elapsed(now);
        let kicking = self.action == Action::Kick && (KICK_LIFT..0.39).contains(&t);
        let jumping = self.action == Action::Jump && t >= JUMP_LIFT && !(self.airborne && s.grounded.iter().any(|&g| g));
        if self.action == Action::Jump && t >= JUMP_LIFT && !s.grounded.iter().any(|&g| g) {
            self.airborne = true;
        }
        if self.action == Action::Jump && self.airborne && s.grounded.iter().any(|&g| g) {
            // Landed: plant both feet where they are and stand.
            for leg in [FRONT, REAR] {
                self.legs[leg] = Leg::Planted;
                self.planted_at[leg] = s.ankles[leg];
            }
            self.begin(Action::Stand, now);
        }
        for leg in [FRONT, REAR] {
            let posed = (kicking && leg == FRONT) || (jumping && self.airborne);
            match (self.legs[leg], posed) {
                (l, true) if on_ground(l) => self.legs[leg] = Leg::Posed,
                (Leg::Posed, false) => {
                    // Back down where it left, or further on if the body has
                    // gone on ahead (a kick falls forward onto its foot).
                    let x = self.planted_at[leg].x.max(recovery_landing(s, geo, true));
                    let to = ground_ankle(ground, geo, x);
                    self.legs[leg] = Leg::Swing { from: s.ankles[leg], to, start: now, steps: (KICK_LANDING_TIME / DT) as u64, recovery: false };
                    // It lands as a deliberate step does: the other foot
                    // follows it, the weight first carried off that foot (swung
                    // in loaded from the lunge a kick ends in, it pitched the
                    // torso back and fell).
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
            self.plan_step(s, ground, geo, now);
        }
    }

    /// A deliberate swing (a step action's, a follow-up, a tidy-up) whose foot
    /// cannot catch the body becomes a recovery step: the capture point has
    /// left the stance foot's sole and passed the far end of the swing's
    /// target. `plan_step`, which would step, waits for both feet down, and
    /// a front foot swung forward while the body ran back (kicked back, it
    /// was asked to step forward) left the body to fall off its rear heel.
    /// Over three sets of 400 CPU-against-CPU minutes falls went 1073–1102
    /// → 808–836 and the first fall of a match came at a median 14.7–16.4
    /// s, was 10.6–11.6. Passing the target itself is not enough: a swing
    /// whose target the capture point is on lands the body (retargeted
    /// from the target on, falls on those seeds 817–836 → 853–920, and 11
    /// of 82 kicks in mid-step fell, 6 now). Not a swing quicker than a
    /// tidy-up's, which is the kick's landing, aimed at where the body falls
    /// already (retargeted, 2 of 37 kicks into an opponent fell), nor
    /// forward on a slope, where a step down falls into its swing by design
    /// (39 of 41 forward steps down 15° fell).
    fn catch_with_swing(&mut self, s: &Senses, ground: Ground, geo: &Geometry, now: u64) {
        for leg in [FRONT, REAR] {
            let Leg::Swing { to, recovery: false, steps, .. } = self.legs[leg] else { continue };
            let stance = 1 - leg;
            if steps < (DELIBERATE_STEP_TIME / DT) as u64 || !(on_ground(self.legs[stance]) && s.grounded[stance]) {
                continue;
            }
            let capture = capture_point(s, geo);
            let foot = s.ankles[stance].x;
            let back = capture < foot - geo.heel - STEP_MARGIN && capture < to.x - geo.heel;
            let level = ground(foot).1.abs() <= LEVEL;
            let forward = level && capture > foot + geo.toe + STEP_MARGIN && capture > to.x + geo.toe;
            if back || forward {
                let to = ground_ankle(ground, geo, recovery_landing(s, geo, forward));
                let steps = (RECOVERY_STEP_TIME / DT) as u64;
                self.legs[leg] = Leg::Swing { from: s.ankles[leg], to, start: now, steps, recovery: true };
                self.following = false;
            }
        }
    }

    /// Chooses the next step, if any: a recovery step when the capture point
    /// has left the support region (it overrides a deliberate step still
    /// unloading), a deliberate one for a step action, or a follow-up that
    /// restores the guard's spread.
    fn plan_step(&mut self, s: &Senses, ground: Ground, geo: &Geometry, now: u64) {
        let ahead = if s.ankles[FRONT].x >= s.ankles[REAR].x { FRONT } else { REAR };
        let behind = 1 - ahead;
        let capture = capture_point(s, geo);
        let lo = s.ankles[behind].x - geo.heel - STEP_MARGIN;
        let hi = s.ankles[ahead].x + geo.toe + STEP_MARGIN;
        // A step asked for while the last one's follow-up is due (a kick's
        // landing too) waits for it.
        let following = self.following;
        // A recovery step lands past the capture point, within the leg's reach.
        // (foot, where, how long its swing takes: none when it waits for the
        // weight to leave it first)
        let step = if capture > hi {
            // Falling forward: the trailing foot, already unloaded, swings through.
            self.following = false;
            Some((behind, recovery_landing(s, geo, true), Some(RECOVERY_STEP_TIME)))
        } else if capture < lo {
            self.following = false;
            Some((ahead, recovery_landing(s, geo, false), Some(RECOVERY_STEP_TIME)))
        } else if !(s.grounded[FRONT] && s.grounded[REAR]) || self.legs != [Leg::Planted; 2] {
            // Deliberate steps start from both feet down, one at a time.
            None
        } else if self.action == Action::Jump {
            // The feet stay where they are for a jump: a step's follow-up
            // lifting one during its crouch left it to jump off the other
            // (`TAKE_OFF_WAIT`).
            None
        } else if self.get_up.is_some() {
            // Crouched at the end of a get-up, the feet stay where the rise
            // put them until the guard returns: a step towards the guard's
            // spread from there slid the loaded foot and chained into more
            // (face up, none of 107 rises was then up within 4 s).
            None
        } else if let Some((leg, by)) = self.pending.take_if(|_| !following) {
            self.following = true;
            Some((leg, s.ankles[leg].x + by, None))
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
            if !following && from_com(1 - stay) + LOADED_MARGIN < from_com(stay) {
                stay = 1 - stay;
            }
            let other = 1 - stay;
            let spread = geo.guard_ankles[FRONT] - geo.guard_ankles[REAR];
            let place = s.ankles[stay].x + if other == FRONT { spread } else { -spread };
            let place = place.clamp(s.ankles[other].x - MAX_TIDY_UP, s.ankles[other].x + MAX_TIDY_UP);
            let off = (s.ankles[other].x - place).abs();
            let against = (place - s.ankles[other].x) * s.com_velocity.x < 0.0;
            let wait = !following && against && s.com_velocity.x.abs() > STILL_ENOUGH;
            (off > GUARD_TOLERANCE && !wait).then(|| {
                let sloped = ground(s.ankles[stay].x).1.abs() > LEVEL;
                let over = on_sole(geo, s.ankles[stay].x, capture);
                let near = (capture - s.ankles[stay].x - geo.sole_offset()).abs() < TIDY_REACH;
                let quick = !following && ((off >= TIDY_UP && near) || over || sloped);
                (other, place, quick.then_some(DELIBERATE_STEP_TIME))
            })
        };
        if let Some((leg, x, time)) = step {
            let to = ground_ankle(ground, geo, x);
            self.legs = [Leg::Planted; 2];
            self.legs[leg] = match time {
                None => Leg::Unloading { to, since: now },
                Some(time) => {
                    let recovery = time == RECOVERY_STEP_TIME;
                    Leg::Swing { from: s.ankles[leg], to, start: now, steps: (time / DT) as u64, recovery }
                }
            };
        }
    }

    pub fn write(&self, w: &mut Writer) {
        w.u8(self.action.index());
        w.u64(self.started);
        for v in self.from.iter().chain(&self.target) {
            w.f32(*v);
        }
        for leg in &self.legs {
            match *leg {
                Leg::Planted => w.u8(0),
                Leg::Posed => w.u8(1),
                Leg::Unloading { to, since } => {
                    w.u8(3);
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
        // 0 for none, else the action's index + 1 (a waiting `stand` reads
        // as the flag this byte once was).
        w.u8(self.waiting.map_or(0, |a| a.index() + 1));
        w.f32(self.slope_lean);
    }

    /// Reads the state written by `write`; the idle noise is configuration
    /// (it comes from the scenario), so it is kept from `self`.
    pub fn read(&self, r: &mut Reader) -> Result<Controller, SnapshotError> {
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
                1 => Leg::Posed,
                2 => Leg::Swing {
                    from: r.vec2()?,
                    to: r.vec2()?,
                    start: r.u64()?,
                    steps: r.u64()?.max(1),
                    recovery: r.bool()?,
                },
                3 => Leg::Unloading { to: r.vec2()?, since: r.u64()? },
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
            waiting: match r.u8()? {
                0 => None,
                i => Some(Action::from_index(i - 1).ok_or_else(|| SnapshotError("unknown waiting action".into()))?),
            },
            slope_lean: r.f32()?.clamp(-SLOPE_LEAN_MAX, SLOPE_LEAN_MAX),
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

/// A swing as slow as a deliberate step's (`UNLOADED_STEP_TIME`): not a
/// recovery step, a tidy-up, or a kick's landing.
fn unhurried_swing(leg: Leg) -> bool {
    matches!(leg, Leg::Swing { steps, .. } if steps >= (UNLOADED_STEP_TIME / DT) as u64)
}

/// The get-up's poses are for flat ground. On a slope the shanks lie along
/// it, so each knee opens or closes by the slope under its foot and the
/// thighs and torso keep their angle to the vertical: without this, a
/// kneel facing up a 5° slope fell over backwards (knockdowns of seeds
/// 1–60 back on their feet within 12 s: 0, with it 60), and facing down it
/// forwards (1, 18).
fn level_knees(mut pose: Pose, s: &Senses, ground: Ground) -> Pose {
    for (leg, knee) in [(FRONT, 6), (REAR, 9)] {
        pose.joints[knee] += ground(s.ankles[leg].x).1;
    }
    pose
}

/// Where the body would come to rest over a single point of support: the
/// centre of mass, ahead by its velocity times the pendulum's time constant.
fn capture_point(s: &Senses, geo: &Geometry) -> f32 {
    let h = (s.com.y - 0.5 * (s.ankles[FRONT].y + s.ankles[REAR].y) + geo.ankle_height).max(0.3);
    s.com.x + s.com_velocity.x * (h / 9.81).sqrt()
}

/// Is `x` over the sole of the foot whose ankle is at `ankle`?
fn on_sole(geo: &Geometry, ankle: f32, x: f32) -> bool {
    (ankle - geo.heel..=ankle + geo.toe).contains(&x)
}

/// Where a recovery step is aimed, before its margin: the capture point as
/// it will be when the foot comes down, the body having travelled on meanwhile.
fn landing(s: &Senses, geo: &Geometry) -> f32 {
    capture_point(s, geo) + s.com_velocity.x * RECOVERY_STEP_TIME
}

/// Where a recovery step forward or back lands: past the capture point by
/// `STEP_OVERSHOOT`, within the leg's reach.
fn recovery_landing(s: &Senses, geo: &Geometry, forward: bool) -> f32 {
    let overshoot = if forward { STEP_OVERSHOOT } else { -STEP_OVERSHOOT };
    within_reach(s, landing(s, geo) + overshoot)
}

/// A foot's x kept within the leg's reach of the hips.
fn within_reach(s: &Senses, x: f32) -> f32 {
    x.clamp(s.hip.x - MAX_STEP, s.hip.x + MAX_STEP)
}

/// The pose an action is about: a strike's peak, a hold's pose.
pub fn key_pose(action: Action) -> &'static [f32; 12] {
    use poses::*;
    match action {
        Action::Stand => &STAND,
        Action::Jab => &JAB,
        Action::Upper => &UPPER,
        Action::Kick => &KICK,
        Action::Protect => &PROTECT,
        Action::Duck => &DUCK,
        Action::Jump => &JUMP,
        Action::StepForward => &STEP_FORWARD,
        Action::StepBack => &STEP_BACK,
        Action::LeanForward => &LEAN_FORWARD,
        Action::LeanBack => &LEAN_BACK,
        Action::Crouch => &CROUCH,
    }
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
    let (hip, knee) = if leg == FRONT { (5, 6) } else { (8, 9) };
    let thigh = 0.5 * PI + pose.root - PI + pose.joints[hip];
    let shank = thigh + pose.joints[knee];
    -(geo.thigh * crate::math::sin(thigh) + geo.shank * crate::math::sin(shank))
}
