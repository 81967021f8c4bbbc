//! The controller's tuning: every number that sets how the fighter
//! balances, steps, kicks, gets up and senses the ground, in one value
//! (`Tuning`), grouped by what it tunes. `Tuning::default()` is the
//! default fighter's. The fighter owns its tuning and hands it to the
//! controller, the hips' and steps' code and the get-up each tick.
//!
//! The key poses and the moves' key-pose tracks, with the key times that
//! belong to them, are the fighter's `Moves` (`moves`), held next to its
//! tuning.

use crate::physics::MotorModel;

/// The controller's tuning (seconds, metres, radians; gains as noted).
#[derive(Clone, Debug, PartialEq)]
pub struct Tuning {
    /// Ground steeper than this (rad, 6°) is a slope. Under the staying
    /// foot, a tidy-up then steps at once too: the weight carried onto a
    /// foot on a slope slides it downhill.
    pub level: f32,
    /// Where the hips go, and how the loaded hips right the torso.
    pub balance: Balance,
    /// The lean learnt standing still on a slope.
    pub slope_lean: SlopeLean,
    /// Step timing, reach and when to step.
    pub steps: Steps,
    /// The kick's (and the jump's take-off) timings and balance.
    pub kick: Kick,
    /// Getting up: rest, retries and the hand-over to balance.
    pub get_up: GettingUp,
    /// The ankle servos: a swinging foot's softness, the balancing ankles.
    pub ankles: Ankles,
    /// Touching the ground: contact sensing, being down, spawning.
    pub contact: Contact,
}

/// Hip placement by centre-of-mass feedback, and the torso's righting.
#[derive(Clone, Debug, PartialEq)]
pub struct Balance {
    /// Gain on the centre-of-mass error (1/1) and its velocity (s) when
    /// placing the hips.
    pub com_gain: f32,
    /// See `com_gain`: the gain on the centre of mass's velocity, s.
    pub com_damping: f32,
    /// Steepest a weight-bearing leg may lean from the ground's normal,
    /// rad: the feet's friction cone (μ 0.8, 38.7°) less 5°.
    pub friction_angle: f32,
    /// A planted foot on a slope (`Tuning::level`) that carries under this
    /// share of the feet's load (1/1) while the other foot unloads for a
    /// step back reaches from the hips and the torso as they are, in
    /// proportion to the share it lacks, rather than from where they should
    /// be: bearing little, it cannot push the body there, and reaching
    /// from the hips' target drags it along the ground (walking back
    /// facing down 8°, 0.1 m a step and 0.73 m in one walk). 0 turns it off.
    pub bearing_share: f32,
    /// Planted legs stretch to at most this fraction of their length (1/1).
    pub knee_slack: f32,
    /// On a slope steeper than `Tuning::level`, a loaded leg's hip also
    /// rights a torso pitched back more than `torso_band` past its target,
    /// at this gain (1/1) on the excess: under the stable PD a loaded hip
    /// keeps a third of its stiffness, so stepping down a slope the stance
    /// knee sags, the torso pitches back and the front foot lands and
    /// slides down the slope. Only backward pitch, and only on slopes
    /// (level ground has a narrower case of its own, `swing_torso_gain`).
    pub torso_gain: f32,
    /// The backward pitch past its target (rad, 12°) that a loaded hip
    /// leaves alone on a slope (`torso_gain`).
    pub torso_band: f32,
    /// On any ground, while the other foot is on an unhurried swing and the
    /// body moves back, a loaded hip rights a torso pitched back more than
    /// `swing_torso_band` past its target, at this gain (1/1): the swinging
    /// hip's push pitches the torso back, and with the body moving back too
    /// (stepping back, or walking in just after a blow) the steps run back
    /// into a fall.
    pub swing_torso_gain: f32,
    /// The backward pitch past its target (rad, 17°) that a loaded hip
    /// leaves alone under an unhurried swing (`swing_torso_gain`).
    pub swing_torso_band: f32,
    /// On a recovery step backward the torso is aimed forward of the pose
    /// by this much (rad) per m/s of the centre of mass's backward speed
    /// beyond `stumble_speed`: aimed as the pose has it, a body knocked
    /// back keeps its torso back, each foot comes down near the centre of
    /// mass instead of behind it, and it runs back faster with every step
    /// until it falls.
    pub stumble_lean: f32,
    /// The backward speed of the centre of mass (m/s) beyond which the
    /// torso leans into a stumble (`stumble_lean`).
    pub stumble_speed: f32,
}

/// The lean the hips' placement learns standing still on a slope.
#[derive(Clone, Debug, PartialEq)]
pub struct SlopeLean {
    /// Standing still in the guard on a slope steeper than `Tuning::level`
    /// under both feet, the hips' placement learns a lean: it integrates,
    /// at this rate (1/s), how far the centre of mass sits from the middle
    /// of the support beyond `band`, up to `max` (m). The stable PD gives
    /// under load (`MotorModel::StablePd`): facing down a slope the bent
    /// uphill knee sags until the centre of mass sits behind the middle,
    /// and the straight downhill leg slides its foot down the slope.
    pub rate: f32,
    /// How far (m) the centre of mass may sit from the middle of the
    /// support before a lean is learnt: without it the body leans facing up
    /// a slope too, where little is off, and kicks and back steps there
    /// suffer.
    pub band: f32,
    /// The learnt lean is kept while balancing and fades by this factor
    /// (1/1) a tick while a foot steps (dropped at once, a step down a
    /// steep slope falls).
    pub fade: f32,
    /// Below this speed (m/s) the body is still enough to learn the lean
    /// from: high enough that the slow drift back after the spawn counts as
    /// still.
    pub still: f32,
    /// The most the lean learnt on a slope may move the hips, m.
    pub max: f32,
}

/// Steps: their swings, when to take one and where it lands.
#[derive(Clone, Debug, PartialEq)]
pub struct Steps {
    /// How high a swing lifts its foot, m: its Bezier's control points sit
    /// this far above both ends (`ik::swing_path`).
    pub lift: f32,
    /// A recovery step backward lifts its foot higher, m: in a 0.25 s swing
    /// the foot lags its path (the hip servo's lag is about 0.08 s) and the
    /// body sinks onto the stance knee as it falls back, so at `lift` the
    /// foot comes down short of where it was aimed. Forward recovery steps
    /// keep `lift`.
    pub recovery_back_lift: f32,
    /// The swing of a recovery step, s: quick, to catch a fall.
    pub recovery_time: f32,
    /// The swing of a tidy-up taken at once, without unloading its foot
    /// first, s; only swings this long or longer turn into recovery steps
    /// (`catch_with_swing`).
    pub deliberate_time: f32,
    /// Before a deliberate step the hips carry the weight onto the other
    /// foot over this long (s); the foot lifts once the capture point is
    /// over that foot, or after `unload_max` in any case.
    pub unload_time: f32,
    /// The longest a foot unloads before it lifts anyway, s: lifted sooner,
    /// a foot whose weight has not yet gone lets the body fall towards it.
    pub unload_max: f32,
    /// The swing of a foot so unloaded, s: unhurried, or the swinging hip's
    /// push pitches the torso instead of moving the leg; slower still
    /// backward, where the leg reaches from hips still over the other foot
    /// with its ankle at the limit, so that the body has time to come back
    /// over it.
    pub unloaded_time: f32,
    /// The same swing backward, s (`unloaded_time`).
    pub unloaded_back_time: f32,
    /// A deliberate step moves its foot this far, m: about one foot length.
    pub length: f32,
    /// The capture point may stray this far (m) past the support region
    /// before a step (negative: the step starts while it is still over the
    /// sole's end).
    pub margin: f32,
    /// Furthest a foot is put from under the hips, m.
    pub max_step: f32,
    /// A recovery step back (and a kick's landing) lands this far past the
    /// capture point, m.
    pub overshoot: f32,
    /// A recovery step forward lands this many times as far from the stance
    /// sole as the capture point will be when it comes down (1/1; Coros et
    /// al. use 1.1–1.3): the capture point now, or the body's travel on to
    /// it, falls short, and the next step runs on.
    pub capture_scale: f32,
    /// A recovery swing forward longer than this (m) takes proportionally
    /// longer than `recovery_time`: in 0.25 s the foot of a long swing
    /// comes down well short of its target.
    pub swing_reach: f32,
    /// The most times `recovery_time` a recovery swing forward is given
    /// (1/1, `swing_reach`): slower still, a body shoved into the other
    /// fighter runs on after it in ever longer steps.
    pub max_slowdown: f32,
    /// A recovery step forward lands at most this far (m) ahead of the
    /// stance foot: reach from where the hips will be allows more, and a
    /// stance wider than that sinks to a knee.
    pub max_stance: f32,
    /// A foot further than this from its place in the guard steps back to
    /// it, m.
    pub guard_tolerance: f32,
    /// A guard correction of less than this (m) tidies a stance that is
    /// nearly the guard: nothing is urgent, so the foot unloads first
    /// unless the body is already over the other one (lifted at once, a
    /// foot bearing half the weight lets the body fall into recovery
    /// steps). A foot further out is part of a recovery and steps at once
    /// (unloaded first, the recovery runs on).
    pub tidy_up: f32,
    /// A tidy-up of `tidy_up` or more steps at once only while the capture
    /// point is within this (m) of the middle of the staying foot's sole;
    /// further off, the foot unloads first: lifted at once from a wide
    /// stance (the lunge a kick down a slope ends in), it leaves the body
    /// to fall forward into recovery steps that run on down the slope.
    pub tidy_reach: f32,
    /// A tidy-up moves a foot at most this far (m); one further from its
    /// place gets there in more steps. A stumble back can end with the
    /// front foot behind the other: swung far forward past it in one quick
    /// step, it pitches the torso back and hangs short of the ground, and
    /// the body falls back into more recovery steps.
    pub max_tidy_up: f32,
    /// While the centre of mass moves faster than this (m/s), a tidy-up
    /// that would move a foot against the motion waits for it to slow (a
    /// step action's own follow-up does not): taken at once, it leaves the
    /// body running on over one foot into more recovery steps.
    pub still_enough: f32,
    /// A foot this much nearer (m) the centre of mass than the other
    /// carries it.
    pub loaded_margin: f32,
}

/// The kick: its lift-off, the leading leg, the stance hip and the landing;
/// and the wait at the start of a kick or a jump.
#[derive(Clone, Debug, PartialEq)]
pub struct Kick {
    /// The kick's lead foot leaves the ground this long (s) after the
    /// action, having pushed the hips back towards the rear foot. There is
    /// no time to carry the weight over it: the body falls forward during
    /// the kick and the kicking foot comes down where it catches it
    /// (`landing` in `control/steps.rs`).
    pub lift: f32,
    /// A kick or a jump stands on the feet it has: asked for in mid-step,
    /// it waits at its start (for up to this long, s, into it) while a foot
    /// is in the air, and `begin` drops a step whose foot is still
    /// unloading; begun at once, the kicking foot leaves the ground with
    /// the other still in the air. A kick keeps a rear foot's unloading and
    /// waits for that step too (its push of the hips back onto the rear foot
    /// waits with it).
    pub take_off_wait: f32,
    /// The kicking leg follows the kick's track this far (s) ahead: its
    /// servos lag their target by about that much on the way up.
    pub lead: f32,
    /// On one leg under a kick, the stance hip's extra gain on the torso's
    /// tilt error (1/1): the raised leg's swing pitches the torso forward.
    pub torso_gain: f32,
    /// The stance hip rights the torso only for this long (s) into a kick,
    /// until the pose is reached; then the stance leg carries the hips over
    /// its foot again (kept on to the landing, the hips are left behind).
    pub righting: f32,
    /// Facing up a slope steeper than this (rad, 1.4°), the kick first
    /// carries the weight onto the rear foot, as an unhurried step does,
    /// and begins once the capture point is back over that foot (after
    /// `Steps::unload_max` in any case): begun at once, the front leg
    /// pushes the hips back and up the slope and the rear foot hangs in the
    /// air.
    pub uphill: f32,
    /// A kick on a slope steeper than `uphill` either way leans the torso
    /// back this much of the pose's lean (1/1): the full lean is for a body
    /// falling forward into the kick on level ground; on a slope it sends
    /// the body on up the slope facing up, and facing down (where the guard
    /// leans back already) into a fall.
    pub slope_lean: f32,
    /// The kicking foot comes down in this long (s): quickly, the body is
    /// falling onto it.
    pub landing_time: f32,
    /// A kick begun out of anything but the guard (a step, a walk) does not
    /// right the torso on its stance hip: the kicking thigh rises by this
    /// much (1/1) of the torso's shortfall from the kick's lean instead, so
    /// the foot still rises high. All of it (1) raises the leg so quickly
    /// that its reaction topples the body more often.
    pub thigh_lean: f32,
}

/// Getting up: when a body is at rest, how long a rise may take, and when
/// the balance controller takes over.
#[derive(Clone, Debug, PartialEq)]
pub struct GettingUp {
    /// At rest: the centre of mass slower than this (m/s) for `rest_ticks`.
    pub rest_speed: f32,
    /// See `rest_speed`: ticks in a row (0.3 s).
    pub rest_ticks: u32,
    /// A rise that has not handed over this long (s) after its last key
    /// starts again.
    pub retry_after: f32,
    /// Crouched on its feet at least this long (s) before the guard
    /// returns, and still (`rest_speed`).
    pub settle: f32,
    /// The balance controller takes over with both feet down and the centre
    /// of mass within this distance (m) of them: it moves the hips over the
    /// feet.
    pub reach: f32,
    /// The lunge holds while its front foot is on its way to this far (m)
    /// ahead of the centre of mass (gaining at least `lunge_gain` m a
    /// tick), at most `lunge_wait`: eased on into the squat short of that,
    /// the bending knee draws the foot back under the body, which pitches
    /// forward over it and runs off on recovery steps. Face up the foot
    /// reaches only some 0.06 m, so the reach is set below that. A foot
    /// that has stopped short (on the other fighter) is not waited for.
    pub lunge_reach: f32,
    /// The least a tick (m) the lunge's front foot must gain to be waited
    /// for (`lunge_reach`).
    pub lunge_gain: f32,
    /// The longest the lunge waits for its front foot, s (`lunge_reach`).
    pub lunge_wait: f32,
    /// A fall that ends on the feet (a knee or a thigh touched, and the
    /// body came up again) is over once the centre of mass stands this
    /// fraction (1/1) of the leg (thigh and shank) above the ankles, over
    /// them, both feet down and nothing else touching: the balance
    /// controller takes over at once. Braced and waiting to come to rest,
    /// such a body crawls on in the brace and shoves a standing opponent
    /// over; lower, a stance too wide for the guard's tidy-up step sinks to
    /// the knee again and again.
    pub on_feet: f32,
}

/// The ankle servos, beyond each joint's own gains.
#[derive(Clone, Debug, PartialEq)]
pub struct Ankles {
    /// Ankle gains of a foot in the air, relative to a foot on the ground
    /// (1/1).
    pub swing_scale: f32,
    /// The ankles' servo while they balance the body on both feet (the
    /// ankle strategy): this stiffness (N·m/rad) with `balancing_kd` under
    /// `balancing_model`, whatever the fighter's torque law. The stable PD
    /// divides its torque by 1 + h·k·(kd + h·kp), k the joint's inverse
    /// inertia as if both links were free; for the light foot that is about
    /// 13, too soft to hold a pushed body over its feet. The ground holds a
    /// planted foot, so the explicit law is stable there. Each ankle's
    /// torque is capped at what its sole holds before tipping over its toe:
    /// the foot's share of the weight times the toe's length (`ankle_caps`).
    pub balancing_kp: f32,
    /// The balancing ankles' damping, N·m·s/rad (`balancing_kp`).
    pub balancing_kd: f32,
    /// The balancing ankles' torque law: the seed's explicit PD
    /// (`balancing_kp`).
    pub balancing_model: MotorModel,
}

/// Touching the ground.
#[derive(Clone, Debug, PartialEq)]
pub struct Contact {
    /// How close (m) a link must be to the ground to count as touching it.
    pub touch_tolerance: f32,
    /// A head nearer the ground than this (m, centre above the ground under
    /// it) is down though it touches nothing there: lying across the other
    /// fighter. No move takes a standing head below 1.2 m on flat ground.
    pub head_down_height: f32,
    /// Fighters are built this far (m) above the ground, so nothing starts
    /// inside it.
    pub spawn_clearance: f32,
}

impl Default for Tuning {
    /// The default fighter's tuning.
    fn default() -> Tuning {
        Tuning {
            level: 0.105,
            balance: Balance {
                com_gain: 1.0,
                com_damping: 0.25,
                friction_angle: 0.59,
                bearing_share: 0.1,
                knee_slack: 0.998,
                torso_gain: 0.35,
                torso_band: 0.2094,
                swing_torso_gain: 1.0,
                swing_torso_band: 0.3,
                stumble_lean: 0.7,
                stumble_speed: 0.4,
            },
            slope_lean: SlopeLean { rate: 1.0, band: 0.08, fade: 0.97, still: 0.1, max: 0.15 },
            steps: Steps {
                lift: 0.09,
                recovery_back_lift: 0.16,
                recovery_time: 0.25,
                deliberate_time: 0.3,
                unload_time: 0.2,
                unload_max: 1.2,
                unloaded_time: 0.4,
                unloaded_back_time: 0.5,
                length: 0.175,
                margin: -0.03,
                max_step: 0.55,
                overshoot: 0.08,
                capture_scale: 1.3,
                swing_reach: 0.75,
                max_slowdown: 1.6,
                max_stance: 0.95,
                guard_tolerance: 0.08,
                tidy_up: 0.12,
                tidy_reach: 0.3,
                max_tidy_up: 0.45,
                still_enough: 0.25,
                loaded_margin: 0.1,
            },
            kick: Kick {
                lift: 0.05,
                take_off_wait: 0.05,
                lead: 0.07,
                torso_gain: 0.6,
                righting: 0.3,
                uphill: 0.025,
                slope_lean: 0.5,
                landing_time: 0.12,
                thigh_lean: 0.75,
            },
            get_up: GettingUp {
                rest_speed: 0.25,
                rest_ticks: 30,
                retry_after: 1.0,
                settle: 0.3,
                reach: 0.3,
                lunge_reach: 0.05,
                lunge_gain: 0.001,
                lunge_wait: 0.3,
                on_feet: 0.75,
            },
            ankles: Ankles {
                swing_scale: 0.2,
                balancing_kp: 150.0,
                balancing_kd: 7.5,
                balancing_model: MotorModel::ExplicitPd,
            },
            contact: Contact { touch_tolerance: 0.01, head_down_height: 0.5, spawn_clearance: 0.001 },
        }
    }
}
