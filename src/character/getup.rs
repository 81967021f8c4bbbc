//! Getting up: how a fighter that is down works its way back onto its
//! feet, from a brace through a sequence of key poses to a squat where the
//! balance controller takes over.
//!
//! A fighter that is down (head, torso or a thigh on the ground, or lying
//! across the other fighter) braces until it comes to rest (back on its
//! feet, it hands over to the balance controller at once), sees whether it
//! lies on its back or its front (come to rest upside down, it first
//! stretches out and topples over), and works through the poses of that
//! side's rise. Nothing but its own joint torques and the ground lifts it
//! (the seed's stated limitation, fixed).

use crate::character::def::FighterDef;
use crate::character::moves::{Moves, PoseName};
use crate::character::poses::sample;
use crate::character::senses::{Senses, FRONT};
use crate::character::tuning::Tuning;
use crate::snapshot::{Reader, SnapshotError, Writer};
use crate::tick::DT;

/// Upside down: the torso points more than 30° below the horizontal. No
/// rise starts from there (`Moves::unfold` first).
pub fn upside_down(torso_angle: f32) -> bool {
    crate::math::sin(torso_angle) < -0.5
}

/// The rest test, one tick of it: how many ticks in a row the centre of mass
/// has now moved slower than `GettingUp::rest_speed`, given the count so far.
pub fn still_ticks(still: u32, com_speed: f32, tuning: &Tuning) -> u32 {
    if com_speed < tuning.get_up.rest_speed {
        still + 1
    } else {
        0
    }
}

/// At rest: still (`still_ticks`) for `GettingUp::rest_ticks` ticks (0.3 s).
pub fn at_rest(still: u32, tuning: &Tuning) -> bool {
    still >= tuning.get_up.rest_ticks
}
/// Which way up a fighter lies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lying {
    /// Face up.
    Back,
    /// Face down.
    Front,
}

impl Lying {
    /// Face down when the torso's front (its facing-frame normal, the torso
    /// axis turned a quarter clockwise) points at the ground.
    pub fn of(torso_angle: f32) -> Lying {
        if crate::math::cos(torso_angle) > 0.0 {
            Lying::Front
        } else {
            Lying::Back
        }
    }

    /// The key poses of the rise (`moves`'): `Moves::rise_front` or
    /// `Moves::rise_back`.
    fn track(self, moves: &Moves) -> &[(f32, PoseName)] {
        match self {
            Lying::Front => &moves.rise_front,
            Lying::Back => &moves.rise_back,
        }
    }
}

/// Where a get-up is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Phase {
    /// Down and still moving, braced; `still` counts ticks at rest so far.
    Falling { still: u32 },
    /// At rest upside down, stretching out until it has toppled over and
    /// come to rest the right way up.
    Unfolding { still: u32 },
    /// Working through the rise's key poses, from lying so.
    Rising(Lying),
    /// Feet planted, the balance controller raising the body in a crouch.
    Standing,
}

impl Phase {
    /// The same resting phase with its count of ticks at rest set.
    fn with_still(self, still: u32) -> Phase {
        match self {
            Phase::Falling { .. } => Phase::Falling { still },
            Phase::Unfolding { .. } => Phase::Unfolding { still },
            other => other,
        }
    }
}

/// What the controller should do this tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Order {
    /// Hold these targets (degrees, as in `poses`), every leg following them.
    Hold([f32; 12]),
    /// Plant both feet where they are and balance in a crouch.
    Plant,
    /// Keep balancing.
    Balance,
    /// Up: back to the guard.
    Done,
}

/// The state of a fighter that is down: the phase, when it began, and the
/// targets it eases from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GetUp {
    /// The phase it is in.
    pub phase: Phase,
    start: u64,
    from: [f32; 12],
    /// Ticks the lunge has held for its front foot (`GettingUp::lunge_reach`), and
    /// that foot's lead over the centre of mass at the last of them.
    waited: u32,
    lead: f32,
}

impl GetUp {
    /// Just down at tick `now`, bracing from the targets `from` (degrees,
    /// as in `poses`).
    pub fn new(from: [f32; 12], now: u64) -> GetUp {
        GetUp { phase: Phase::Falling { still: 0 }, start: now, from, waited: 0, lead: 0.0 }
    }

    /// One tick of getting up; `leg` is the thigh and shank's length.
    /// The tracks are `moves`'.
    pub fn update(&mut self, s: &Senses, support: (f32, f32), leg: f32, def: &FighterDef, now: u64) -> Order {
        let (moves, tuning) = (&def.moves, &def.tuning);
        let up = &tuning.get_up;
        let t = self.elapsed(now);
        let over_feet =
            s.grounded.iter().all(|&g| g) && (support.0 - up.reach..support.1 + up.reach).contains(&s.com.x);
        let standing = s.com.y - 0.5 * (s.ankles[0].y + s.ankles[1].y) > up.on_feet * leg;
        match self.phase {
            Phase::Falling { .. } if !s.down && over_feet && standing => {
                self.stand(sample(&moves.poses, &self.from, &moves.brace, t).0, now)
            }
            Phase::Falling { still } | Phase::Unfolding { still } => {
                let track = if matches!(self.phase, Phase::Falling { .. }) { &moves.brace } else { &moves.unfold };
                let still = still_ticks(still, s.com_velocity.length(), tuning);
                match self.phase {
                    _ if !at_rest(still, tuning) => self.phase = self.phase.with_still(still),
                    // Still upside down: stretched out it should topple; wait.
                    Phase::Unfolding { .. } if upside_down(s.torso_angle) => {
                        self.phase = self.phase.with_still(up.rest_ticks)
                    }
                    Phase::Falling { .. } if upside_down(s.torso_angle) => {
                        self.restart(Phase::Unfolding { still: 0 }, moves, now)
                    }
                    _ => self.restart(Phase::Rising(Lying::of(s.torso_angle)), moves, now),
                }
                Order::Hold(sample(&moves.poses, &self.from, track, t).0)
            }
            Phase::Rising(lying) => {
                let keys = lying.track(moves);
                let t = self.hold_lunge(s, keys, t, tuning, now);
                let (pose, done) = sample(&moves.poses, &self.from, keys, t);
                if done && over_feet {
                    return self.stand(pose, now);
                }
                let now_lying = Lying::of(s.torso_angle);
                if done && now_lying != lying {
                    // Ended on the other side (a roll that did not rise): rise from there at once.
                    self.restart(Phase::Rising(now_lying), moves, now);
                } else if done && t > keys[keys.len() - 1].0 + up.retry_after {
                    self.restart(Phase::Falling { still: 0 }, moves, now);
                }
                Order::Hold(pose)
            }
            // The head may still brush the ground as the balance controller takes over.
            Phase::Standing if s.down && t > up.settle => {
                self.phase = Phase::Falling { still: 0 };
                self.start = now;
                Order::Hold(self.from)
            }
            Phase::Standing if t > up.settle && s.com_velocity.length() < up.rest_speed => Order::Done,
            Phase::Standing => Order::Balance,
        }
    }

    /// On its feet from `pose`: the feet are planted where they are.
    fn stand(&mut self, pose: [f32; 12], now: u64) -> Order {
        self.from = pose;
        self.phase = Phase::Standing;
        self.start = now;
        Order::Plant
    }

    /// The track's time `t`, held at the lunge key (the track's start
    /// moved on a tick) while its front foot comes on short of
    /// `GettingUp::lunge_reach`.
    fn hold_lunge(&mut self, s: &Senses, keys: &[(f32, PoseName)], t: f32, tuning: &Tuning, now: u64) -> f32 {
        let up = &tuning.get_up;
        let at_lunge = keys.iter().any(|&(at, pose)| pose == PoseName::Lunge && (t - at).abs() < 0.5 * DT);
        let lead = s.ankles[FRONT].x - s.com.x;
        let coming = self.waited == 0 || lead > self.lead + up.lunge_gain;
        if at_lunge && lead < up.lunge_reach && coming && (self.waited as f32 * DT) < up.lunge_wait {
            self.waited += 1;
            self.lead = lead;
            self.start += 1;
            return self.elapsed(now);
        }
        t
    }

    fn elapsed(&self, now: u64) -> f32 {
        now.saturating_sub(self.start) as f32 * DT
    }

    fn restart(&mut self, phase: Phase, moves: &Moves, now: u64) {
        let t = self.elapsed(now);
        self.from = match self.phase {
            Phase::Falling { .. } => sample(&moves.poses, &self.from, &moves.brace, t).0,
            Phase::Unfolding { .. } => sample(&moves.poses, &self.from, &moves.unfold, t).0,
            Phase::Rising(lying) => sample(&moves.poses, &self.from, lying.track(moves), t).0,
            Phase::Standing => self.from,
        };
        self.phase = phase;
        self.start = now;
        self.waited = 0;
        self.lead = 0.0;
    }

    /// Writes the state for a snapshot (`read` reads it back).
    pub fn write(&self, w: &mut Writer) {
        match self.phase {
            Phase::Falling { still } => {
                w.u8(0);
                w.u32(still);
            }
            Phase::Rising(lying) => {
                w.u8(1);
                w.bool(lying == Lying::Front);
            }
            Phase::Standing => w.u8(2),
            Phase::Unfolding { still } => {
                w.u8(3);
                w.u32(still);
            }
        }
        w.u64(self.start);
        for &v in &self.from {
            w.f32(v);
        }
        w.u32(self.waited);
        w.f32(self.lead);
    }

    /// Reads the state written by `write`.
    pub fn read(r: &mut Reader) -> Result<GetUp, SnapshotError> {
        let phase = match r.u8()? {
            0 => Phase::Falling { still: r.u32()? },
            1 => Phase::Rising(if r.bool()? { Lying::Front } else { Lying::Back }),
            2 => Phase::Standing,
            3 => Phase::Unfolding { still: r.u32()? },
            k => return Err(SnapshotError(format!("unknown get-up phase {k}"))),
        };
        let start = r.u64()?;
        let mut from = [0.0; 12];
        for v in &mut from {
            *v = r.f32()?;
        }
        Ok(GetUp { phase, start, from, waited: r.u32()?, lead: r.f32()? })
    }
}
