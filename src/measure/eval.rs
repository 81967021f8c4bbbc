//! `knockabout eval`: the default fighter's measured behaviour, each figure
//! with its target; `make test` asserts them (`tests/spec_controller.rs`,
//! `tests/regression_balance.rs`). A `Lab` names the fighters measured: the
//! default one, or one on another servo law.

use crate::arena::Spawn;
use crate::character::{at_rest, key_pose, link, still_ticks, upside_down, Action, Fighter, FighterDef, Lying};
use crate::math::{Vec2, PI};
use crate::physics::{MotorModel, Shape, TerrainKind, World};
use crate::scenario::{Event, EventKind, Run, Scenario};
use crate::tick::{ticks, DT};
use std::sync::Arc;

/// Pushes start at this time, once the fighter has settled.
const PUSH_AT: f32 = 1.0;
const PUSH_SECONDS: f32 = 0.2;

/// The fighter under measurement: every trial builds its fighters from
/// this def (`knockabout eval --controller LAW` puts the default fighter on
/// another servo law).
#[derive(Clone, Debug, PartialEq)]
pub struct Lab {
    /// The measured fighter.
    pub def: Arc<FighterDef>,
}

impl Default for Lab {
    /// The default fighter.
    fn default() -> Lab {
        Lab { def: FighterDef::shared_default() }
    }
}

impl Lab {
    /// The default fighter on servo law `model`.
    pub fn on(model: MotorModel) -> Lab {
        Lab { def: Arc::new(FighterDef::default().with_servo(model)) }
    }

    /// One fighter at the origin facing +x, with these inputs.
    pub fn solo(&self, terrain: TerrainKind, seconds: f32, events: Vec<Event>) -> Scenario {
        Scenario { steps: ticks(seconds), terrain, spawns: vec![self.fighter(0.0, 1.0)], events }
    }

    /// The fighter under measurement, at `x` facing `facing`.
    fn fighter(&self, x: f32, facing: f32) -> Spawn {
        Spawn { def: self.def.clone(), ..Spawn::new(x, facing) }
    }

    /// A torso push of `newtons` for 0.2 s, forward when positive.
    pub fn push(&self, newtons: f32, terrain: TerrainKind) -> PushOutcome {
        let end = PUSH_AT + PUSH_SECONDS;
        let force = EventKind::Force { force: Vec2::new(newtons, 0.0), steps: ticks(PUSH_SECONDS) };
        // A push can leave the guard intact for a moment and the body stepping
        // on after: the time counts to the last return.
        let mut recovered = None;
        let run = play(self.solo(terrain, end + 3.5, vec![at(PUSH_AT, force)]), |w, f, t| {
            if t <= end || !in_guard(w, f) {
                recovered = None;
            } else if recovered.is_none() {
                recovered = Some(t - end);
            }
        });
        let f = &run.arena.fighters()[0];
        PushOutcome { fell: f.falls() > 0, recovered_after: recovered, steps_taken: f.steps_taken() }
    }

    /// A blow: an impulse (N·s, + forward) on one link at `step`, on flat
    /// ground, watched for 6 s. Whether the fighter fell, and how far its centre
    /// of mass got from where it stood, at x = 0 (a stumble that runs on goes
    /// metres).
    pub fn blow(&self, link: usize, impulse: f32, step: u64) -> (bool, f32) {
        let event = Event { step, fighter: 0, link, kind: EventKind::Push { impulse: Vec2::new(impulse, 0.0) } };
        let mut furthest = 0.0f32;
        let run = play(self.solo(TerrainKind::Flat, step as f32 * DT + 6.0, vec![event]), |w, f, _| {
            furthest = furthest.max(f.center_of_mass(w).x.abs());
        });
        (run.arena.fighters()[0].falls() > 0, furthest)
    }

    /// The largest push (N, for 0.2 s) survived in one direction, by bisection
    /// to within 5 N, searching up to `limit`.
    pub fn largest_push(&self, direction: f32, limit: f32) -> f32 {
        let (mut lo, mut hi) = (0.0, limit);
        if self.push(direction * hi, TerrainKind::Flat).survived() {
            return hi;
        }
        while hi - lo > 5.0 {
            let mid = 0.5 * (lo + hi);
            if self.push(direction * mid, TerrainKind::Flat).survived() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo
    }

    /// Stands on `terrain` for `seconds`, taking the given actions on the way.
    pub fn stand(&self, terrain: TerrainKind, seconds: f32, actions: &[(f32, Action)]) -> Standing {
        let events = actions.iter().map(|&(t, a)| at(t, EventKind::Action(a))).collect();
        let run = play(self.solo(terrain, seconds, events), |_, _, _| {});
        let f = &run.arena.fighters()[0];
        Standing { fell: f.falls() > 0, max_foot_slip: f.max_foot_slip(), steps_taken: f.steps_taken() }
    }

    /// Performs an action from guard at 1 s; standing is checked 2 s after the
    /// 0.3 s window.
    pub fn perform(&self, action: Action) -> PoseOutcome {
        let mut best = f32::MAX;
        let start = 1.0;
        let run =
            play(self.solo(TerrainKind::Flat, start + 2.3, vec![at(start, EventKind::Action(action))]), |w, f, t| {
                if t > start && t <= start + 0.3 + 1e-4 {
                    best = best.min(key_pose_error_deg(w, f, action));
                }
            });
        let f = &run.arena.fighters()[0];
        PoseOutcome { best_error_deg: best, standing_after: f.falls() == 0 }
    }

    /// How far (m, forward positive) a step action from guard carries the
    /// centre of mass in 4 s, whether it is still by then, and whether it fell.
    pub fn step_travel(&self, action: Action) -> (f32, bool, bool) {
        self.step_travel_on(TerrainKind::Flat, 1.0, action)
    }

    /// `step_travel` on any terrain, the action taken at `at` seconds.
    pub fn step_travel_on(&self, terrain: TerrainKind, at_time: f32, action: Action) -> (f32, bool, bool) {
        self.travel_after(terrain, at_time, vec![at(at_time, EventKind::Action(action))])
    }

    /// `step_travel` with a `stand` `after` seconds into the step.
    pub fn interrupted_step_travel(&self, action: Action, after: f32) -> (f32, bool, bool) {
        let events = vec![at(1.0, EventKind::Action(action)), at(1.0 + after, EventKind::Action(Action::Stand))];
        self.travel_after(TerrainKind::Flat, 1.0, events)
    }

    /// Metres the fighter moves (facing-wise) from `at_time` to 4 s after it,
    /// whether it is still then, and whether it fell.
    fn travel_after(&self, terrain: TerrainKind, at_time: f32, events: Vec<Event>) -> (f32, bool, bool) {
        let mut start = 0.0;
        let run = play(self.solo(terrain, at_time + 4.0, events), |w, f, t| {
            if (t - at_time).abs() < 0.005 {
                start = f.center_of_mass(w).x;
            }
        });
        let (w, f) = (run.arena.world(), &run.arena.fighters()[0]);
        let travel = f.facing() * (f.center_of_mass(w).x - start);
        (travel, f.center_of_mass_velocity(w).length() < 0.15, f.falls() > 0)
    }

    /// Did the body leave the ground during a jump, and land standing?
    pub fn jump(&self) -> (bool, bool) {
        let mut airborne = false;
        let run = play(self.solo(TerrainKind::Flat, 4.0, vec![at(1.0, EventKind::Action(Action::Jump))]), |w, f, _| {
            let down = f.bodies().iter().any(|&b| w.touches_ground(b, 0.01));
            airborne |= !down;
        });
        (airborne, run.arena.fighters()[0].falls() == 0)
    }

    /// How high (m above the ground) the lead foot rises during a kick from
    /// guard on flat ground, and whether the fighter is still up two seconds later.
    pub fn kick_height(&self) -> (f32, bool) {
        self.kick_height_on(TerrainKind::Flat)
    }

    /// The same on `terrain`: the lead foot's height over the ground under it.
    pub fn kick_height_on(&self, terrain: TerrainKind) -> (f32, bool) {
        let mut highest = 0.0f32;
        let run = play(self.solo(terrain, 3.0, vec![at(1.0, EventKind::Action(Action::Kick))]), |w, f, _| {
            let foot = w.body(f.body(link::FOOT_L)).position();
            highest = highest.max(foot.y - w.terrain().height_at(foot.x));
        });
        (highest, run.arena.fighters()[0].falls() == 0)
    }

    /// A kick from guard at tick `step` on `terrain`: whether it ends in a
    /// fall within the 6 s after it, and whether it then stands tall and still
    /// (some that never fall end squatting, the feet slid wide). Tall: the
    /// centre of mass at least 0.8 m above the ground (0.9 in the guard; the
    /// guard's pose error is over 5° on ±15° standing still, so `in_guard`
    /// cannot tell). Watched for 6 s because a kick on a slope can run on down
    /// it and fall 3–4 s after.
    pub fn kick_outcome(&self, terrain: TerrainKind, step: u64) -> (bool, bool) {
        let kick = Event { step, fighter: 0, link: link::TORSO, kind: EventKind::Action(Action::Kick) };
        let run = play(self.solo(terrain, step as f32 * DT + 6.0, vec![kick]), |_, _, _| {});
        let (w, f) = (run.arena.world(), &run.arena.fighters()[0]);
        let com = f.center_of_mass(w);
        let tall = com.y - w.terrain().height_at(com.x) >= 0.8;
        (f.falls() > 0, tall && f.center_of_mass_velocity(w).length() < 0.15)
    }

    /// `then` asked for `delay` ticks into `first`, an action begun at 1 s on
    /// flat ground (a kick or a jump in mid-step, a step in mid-kick), watched
    /// for 7 s after.
    pub fn asked_during(&self, first: Action, then: Action, delay: u64) -> AskedDuring {
        let events = vec![
            at(1.0, EventKind::Action(first)),
            Event { step: ticks(1.0) + delay, ..at(1.0, EventKind::Action(then)) },
        ];
        let (mut rise, mut off) = (0.0f32, 0u32);
        let run = play(self.solo(TerrainKind::Flat, 8.0, events), |w, f, _| {
            rise = rise.max(w.body(f.body(link::FOOT_L)).position().y);
            off += [link::FOOT_L, link::FOOT_R].iter().all(|&l| !w.touches_ground(f.body(l), 0.02)) as u32;
        });
        AskedDuring { fell: run.arena.fighters()[0].falls() > 0, rise, airborne: off >= 5 }
    }

    /// Torso blows of 30–60 N·s every 10, backward (`sign` −1) or forward (+1),
    /// each 0.25–0.6 s (every 0.05 s) into `step`, an action begun at 1 s on
    /// flat ground, while a foot swings: how many of the 32 fell within 5 s.
    pub fn blows_in_step(&self, step: Action, sign: f32) -> usize {
        let fell = |n: u32, k: u64| {
            let blow = EventKind::Push { impulse: Vec2::new(sign * 10.0 * n as f32, 0.0) };
            let events = vec![at(1.0, EventKind::Action(step)), Event { step: ticks(1.0) + 5 * k, ..at(1.0, blow) }];
            play(self.solo(TerrainKind::Flat, 6.0, events), |_, _, _| {}).arena.fighters()[0].falls() > 0
        };
        (3..=6).flat_map(|n| (5..=12).map(move |k| (n, k))).filter(|&(n, k)| fell(n, k)).count()
    }

    /// The chains' timings (`strike_chain`, `walk_strike_chain`): the delays
    /// from a step (or a walk's release) to its strike, s.
    pub const CHAIN_DELAYS: [f32; 3] = [0.2, 0.4, 0.6];
    /// How far apart `strike_chain`'s pairs are, s.
    pub const STEP_CHAIN_GAPS: [f32; 3] = [0.8, 1.05, 1.3];
    /// How far apart `walk_strike_chain`'s pairs are, s.
    pub const WALK_CHAIN_GAPS: [f32; 3] = [1.0, 1.15, 1.3];

    /// A lone fighter's 16 steps forward, each followed `delay` s later by
    /// `strike` (None: jab, upper and kick in turn), the pairs `every` s
    /// apart from 1 s on flat ground: how many falls (watched 3 s past the
    /// last), and how many strikes were thrown.
    pub fn strike_chain(&self, strike: Option<Action>, delay: f32, every: f32) -> (u32, u32) {
        let turn = [Action::Jab, Action::Upper, Action::Kick];
        let events = (0..16)
            .flat_map(|k| {
                let t = 1.0 + every * k as f32;
                let strike = strike.unwrap_or(turn[k % 3]);
                [at(t, EventKind::Action(Action::StepForward)), at(t + delay, EventKind::Action(strike))]
            })
            .collect();
        thrown(self.solo(TerrainKind::Flat, 1.0 + 16.0 * every + 3.0, events))
    }

    /// The same through the buttons, as a player does it: 16 times, forward
    /// held 0.3 s (a walk), let go, and `delay` s after the release `strike`'s
    /// button (None: jab, upper and kick in turn) tapped for 0.1 s, the
    /// pairs `every` s apart from 1 s: falls and strikes thrown, as
    /// `strike_chain`.
    pub fn walk_strike_chain(&self, strike: Option<Action>, delay: f32, every: f32) -> (u32, u32) {
        use crate::input::button;
        let turn = [button::JAB, button::UPPER, button::KICK];
        let bit = |a: Action| match a {
            Action::Jab => button::JAB,
            Action::Upper => button::UPPER,
            _ => button::KICK,
        };
        let events = (0..16)
            .flat_map(|k| {
                let t = 1.0 + every * k as f32;
                let strike = strike.map_or(turn[k % 3], bit);
                [(t, button::RIGHT), (t + 0.3, 0), (t + 0.3 + delay, strike), (t + 0.4 + delay, 0)]
            })
            .map(|(t, mask)| at(t, EventKind::Buttons(mask)))
            .collect();
        thrown(self.solo(TerrainKind::Flat, 1.0 + 16.0 * every + 3.0, events))
    }

    /// Player 1's step button `key` (the input layer's) held `seconds` from
    /// 1 s on `terrain`: metres the centre of mass moved while held, the
    /// time from the press until it first moved at 90 % of that average
    /// speed (over 0.1 s; None if never), and whether it fell.
    pub fn walk(&self, terrain: TerrainKind, key: u32, seconds: f32) -> (f32, Option<f32>, bool) {
        let events = vec![at(1.0, EventKind::Buttons(key)), at(1.0 + seconds, EventKind::Buttons(0))];
        let (start, end) = (ticks(1.0), ticks(1.0 + seconds));
        let mut xs = Vec::new();
        let run = play(self.solo(terrain, 1.0 + seconds, events), |w, f, _| xs.push(f.center_of_mass(w).x));
        let window = ticks(0.1) as usize;
        let moved = xs[end as usize - 1] - xs[start as usize - 1];
        let speed = moved / seconds;
        let t90 = (start as usize..end as usize - window)
            .find(|&t| (xs[t + window] - xs[t]) / (window as f32 * DT) * speed.signum() >= 0.9 * speed.abs())
            .map(|t| (t + window - start as usize) as f32 * DT);
        (moved, t90, run.arena.fighters()[0].falls() > 0)
    }

    /// Player 1 holding forward for 4 s at a standing opponent `gap` m away
    /// (between the centres of mass): did either fall?
    pub fn walk_into(&self, gap: f32) -> bool {
        let events = vec![at(1.0, EventKind::Buttons(crate::input::button::RIGHT)), at(5.0, EventKind::Buttons(0))];
        let spawns = vec![self.fighter(-0.5 * gap, 1.0), self.fighter(0.5 * gap, -1.0)];
        let scenario = Scenario { steps: ticks(7.0), terrain: TerrainKind::Flat, spawns, events };
        play(scenario, |_, _, _| {}).arena.fighters().iter().any(|f| f.falls() > 0)
    }

    /// Does a kick from guard at a standing opponent `gap` m away (between the
    /// centres of mass) floor the kicker within `seconds` of it?
    pub fn kick_floors_kicker(&self, gap: f32, seconds: f32) -> bool {
        let spawns = [self.fighter(-0.5 * gap, 1.0), self.fighter(0.5 * gap, -1.0)];
        let mut arena = crate::arena::Arena::new(TerrainKind::Flat.build(), &spawns);
        for now in 0..100 + ticks(seconds) {
            if now == 100 {
                arena.act(0, Action::Kick);
            }
            arena.step();
        }
        arena.fighters()[0].falls() > 0
    }

    /// How close the lead fist comes, during a jab from guard, to the point
    /// 0.8 m in front of the torso at shoulder height (m).
    pub fn jab_miss(&self) -> f32 {
        let mut closest = f32::MAX;
        play(self.solo(TerrainKind::Flat, 2.0, vec![at(1.0, EventKind::Action(Action::Jab))]), |w, f, _| {
            let torso = w.body(f.body(link::TORSO)).position();
            let shoulder = w.joint(f.joints()[1]).anchor(w.bodies());
            let target = Vec2::new(torso.x + f.facing() * 0.8, shoulder.y);
            let fore = w.body(f.body(crate::character::link_index("forearm_l").expect("a forearm")));
            let Shape::Capsule { half_length, radius } = *fore.shape() else { return };
            let fist = fore.transform().apply(Vec2::new(half_length + radius, 0.0));
            closest = closest.min((fist - target).length());
        });
        closest
    }

    /// Knockdown `seed` on flat ground (`knockdown_on`).
    pub fn knockdown(&self, seed: u64) -> GetUpOutcome {
        self.knockdown_on(TerrainKind::Flat, seed)
    }

    /// Knockdown `seed`: a torso push of 700–1400 N for 0.2 s, forward or
    /// backward, up to 20° off the horizontal; then ten seconds to get up.
    pub fn knockdown_on(&self, terrain: TerrainKind, seed: u64) -> GetUpOutcome {
        let mut rng = crate::rng::Rng::new(seed);
        let newtons = rng.range(700.0, 1400.0);
        let angle = rng.range(-20.0, 20.0).to_radians();
        let direction = if rng.next_f32() < 0.5 { 1.0 } else { -1.0 };
        let push = newtons * Vec2::new(direction * crate::math::cos(angle), crate::math::sin(angle));
        let end = PUSH_AT + PUSH_SECONDS;
        let force = EventKind::Force { force: push, steps: ticks(PUSH_SECONDS) };
        let (mut fell, mut still, mut rested, mut up, mut risen, mut lying, mut inverted) =
            (false, 0u32, None, None, None, None, false);
        play(self.solo(terrain, end + 10.0, vec![at(PUSH_AT, force)]), |w, f, t| {
            fell |= f.fallen();
            if !fell || t <= end {
                return;
            }
            match rested {
                None => {
                    still = still_ticks(still, f.center_of_mass_velocity(w).length(), &f.def().tuning);
                    if at_rest(still, &f.def().tuning) {
                        rested = Some(t);
                        lying = Some(Lying::of(f.torso_angle(w)));
                        inverted = upside_down(f.torso_angle(w));
                    }
                }
                Some(r) => {
                    if risen.is_none() && !f.fallen() && !f.controller().getting_up() {
                        risen = Some(t - r);
                    }
                    if up.is_none() && in_guard(w, f) {
                        up = Some(t - r);
                    }
                }
            }
        });
        GetUpOutcome {
            push,
            fell,
            lying,
            upside_down: inverted,
            rested_after: rested.map(|r| r - end),
            up_after: up,
            risen_after: risen,
        }
    }

    /// The whole table, as printed by `knockabout eval`.
    pub fn report(&self) -> String {
        let mut rows: Vec<(String, String, String, bool)> = Vec::new();
        let mut row =
            |name: &str, value: String, target: &str, pass: bool| rows.push((name.into(), value, target.into(), pass));

        let s = self.stand(TerrainKind::Flat, 60.0, &[]);
        row("stand 60 s, flat", if s.fell { "fell".into() } else { "standing".into() }, "standing", !s.fell);
        row("stance foot slip", format!("{:.4} m", s.max_foot_slip), "< 0.01 m", s.max_foot_slip < 0.01);
        for (name, newtons) in [("push 300 N × 0.2 s forward", 300.0), ("push 300 N × 0.2 s backward", -300.0)] {
            let p = self.push(newtons, TerrainKind::Flat);
            let value = match (p.fell, p.recovered_after) {
                (true, _) => "fell".to_string(),
                (false, Some(t)) => format!("guard after {t:.2} s, {} steps", p.steps_taken),
                (false, None) => "never back in guard".to_string(),
            };
            row(name, value, "guard within 3 s", p.survived());
        }
        let fwd = self.largest_push(1.0, 2000.0);
        let back = self.largest_push(-1.0, 2000.0);
        row("largest push survived, forward", format!("{fwd:.0} N"), "≥ 300 N", fwd >= 300.0);
        row("largest push survived, backward", format!("{back:.0} N"), "≥ 300 N", back >= 300.0);
        for degrees in [15.0, -15.0] {
            let terrain = TerrainKind::Slope { degrees };
            let s = self.stand(terrain, 30.0, &[]);
            let value = if s.fell {
                "fell".into()
            } else {
                format!("standing, {} step{}", s.steps_taken, if s.steps_taken == 1 { "" } else { "s" })
            };
            row(
                &format!("stand 30 s on {degrees:+}°"),
                value,
                &format!("standing, ≤ {SLOPE_STAND_STEPS} steps"),
                !s.fell && s.steps_taken <= SLOPE_STAND_STEPS,
            );
            let s = self.stand(terrain, 8.0, &[(2.0, Action::StepForward), (5.0, Action::StepBack)]);
            let ok = !s.fell && s.steps_taken >= 4;
            row(
                &format!("step forward and back on {degrees:+}°"),
                format!("{}, {} steps", if s.fell { "fell" } else { "standing" }, s.steps_taken),
                "standing, ≥ 4 steps",
                ok,
            );
        }
        for action in Action::ALL {
            if matches!(action, Action::Stand | Action::Jump) {
                continue;
            }
            let p = self.perform(action);
            let ok = p.best_error_deg < 5.0 && p.standing_after;
            let value = format!("{:.1}°{}", p.best_error_deg, if p.standing_after { "" } else { ", fell" });
            row(&format!("pose {} within 0.3 s", action.name()), value, "< 5°, standing 2 s on", ok);
        }
        for (action, lo, hi, target) in [
            (Action::StepForward, 0.1, 0.3, "+0.1 to +0.3 m, then still"),
            (Action::StepBack, -0.3, -0.1, "-0.3 to -0.1 m, then still"),
        ] {
            let (travel, still, fell) = self.step_travel(action);
            let state = if fell {
                ", fell"
            } else if still {
                ""
            } else {
                ", still moving"
            };
            let ok = (lo..=hi).contains(&travel) && still && !fell;
            row(
                &format!("{} travels one foot length", action.name()),
                format!("{travel:+.2} m in 4 s{state}"),
                target,
                ok,
            );
        }
        let (airborne, landed) = self.jump();
        row(
            "jump",
            format!(
                "{}, {}",
                if airborne { "left the ground" } else { "stayed down" },
                if landed { "landed standing" } else { "fell" }
            ),
            "airborne, lands standing",
            airborne && landed,
        );
        let (height, up) = self.kick_height();
        row(
            "kick lifts the lead foot",
            format!("{height:.2} m{}", if up { "" } else { ", fell" }),
            "≥ 0.6 m, standing after",
            height >= 0.6 && up,
        );
        let knockdowns: Vec<GetUpOutcome> = (1..=KNOCKDOWNS).map(|seed| self.knockdown(seed)).collect();
        let up = |lying: Option<Lying>| {
            let of = knockdowns.iter().filter(|k| lying.is_none() || k.lying == lying);
            let later = of.clone().filter(|k| k.up_after.is_some_and(|t| t > 4.0)).count();
            (of.clone().filter(|k| k.got_up()).count(), of.count(), later)
        };
        let (all, _, _) = up(None);
        let (front, fronts, front_later) = up(Some(Lying::Front));
        let (back, backs, back_later) = up(Some(Lying::Back));
        row(
            &format!("get up after {KNOCKDOWNS} seeded knockdowns"),
            format!("{all} (down {front}+{front_later} of {fronts}, up {back}+{back_later} of {backs})"),
            "≥ 95 % up within 4 s",
            all as f32 >= 0.95 * KNOCKDOWNS as f32,
        );
        let miss = self.jab_miss();
        row("jab reaches 0.8 m ahead at shoulder height", format!("{miss:.3} m away"), "≤ 0.05 m", miss <= 0.05);

        let width = rows.iter().map(|r| r.0.chars().count()).max().unwrap_or(0);
        let vwidth = rows.iter().map(|r| r.1.chars().count()).max().unwrap_or(0);
        let mut out = String::new();
        for (name, value, target, pass) in &rows {
            let pad = |s: &str, w: usize| format!("{s}{}", " ".repeat(w.saturating_sub(s.chars().count())));
            out += &format!(
                "{}  {}  {:<26} {}\n",
                pad(name, width),
                pad(value, vwidth),
                target,
                if *pass { "ok" } else { "FAIL" }
            );
        }
        let failed = rows.iter().filter(|r| !r.3).count();
        out += &format!("{} passed, {} failed\n", rows.len() - failed, failed);
        out
    }
}

fn at(t: f32, kind: EventKind) -> Event {
    Event { step: ticks(t), fighter: 0, link: link::TORSO, kind }
}

/// Plays a lone fighter's scenario: its falls, and the strikes it began.
fn thrown(scenario: Scenario) -> (u32, u32) {
    let (mut strikes, mut last) = (0, Action::Stand);
    let run = play(scenario, |_, f, _| {
        strikes += (f.action().is_strike() && f.action() != last) as u32;
        last = f.action();
    });
    (run.arena.fighters()[0].falls(), strikes)
}

/// Plays a scenario, calling `watch` after every step.
pub fn play(scenario: Scenario, mut watch: impl FnMut(&World, &Fighter, f32)) -> Run {
    let mut run = Run::new(scenario);
    while !run.done() {
        run.step();
        let t = run.arena.steps() as f32 * DT;
        watch(run.arena.world(), &run.arena.fighters()[0], t);
    }
    run
}

/// Is the fighter upright, both feet down, still, and holding its guard?
pub fn in_guard(world: &World, f: &Fighter) -> bool {
    f.controller().guard_held(&f.def().moves.poses)
        && !f.fallen()
        && f.controller().legs().iter().all(|l| *l == crate::character::Leg::Planted)
        && f.center_of_mass_velocity(world).length() < 0.15
        && f.pose_error_deg(world) < 5.0
}

/// What a push did (`Lab::push`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PushOutcome {
    /// The fighter fell during the trial.
    pub fell: bool,
    /// Seconds from the end of the push until back in guard for good, if
    /// ever: the last return, still held when the trial ends.
    pub recovered_after: Option<f32>,
    /// Steps the fighter took during the trial.
    pub steps_taken: u32,
}

impl PushOutcome {
    /// Survived, and back in guard within three seconds.
    pub fn survived(&self) -> bool {
        !self.fell && self.recovered_after.is_some_and(|t| t <= 3.0)
    }
}

/// How a stand went (`Lab::stand`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Standing {
    /// The fighter fell.
    pub fell: bool,
    /// The furthest a planted foot slid, m.
    pub max_foot_slip: f32,
    /// Steps the fighter took.
    pub steps_taken: u32,
}

/// The RMS difference, degrees, between the body and an action's key pose
/// over the joints the pose sets directly: torso tilt, neck, arms, and for a
/// kick the kicking leg. Legs on the ground are placed by IK instead.
pub fn key_pose_error_deg(world: &World, f: &Fighter, action: Action) -> f32 {
    let key = key_pose(&f.def().moves, action);
    let mut joints: Vec<usize> = (0..5).collect();
    if action == Action::Kick {
        joints.extend([5, 6]);
    }
    let tilt = f.torso_angle(world) - 0.5 * PI;
    let mut sum = (tilt - key[0].to_radians()).powi(2);
    for &j in &joints {
        let actual = f.facing() * world.joint(f.joints()[j]).angle(world.bodies());
        sum += crate::math::wrap_angle(actual - key[j + 1].to_radians()).powi(2);
    }
    (sum / (joints.len() + 1) as f32).sqrt().to_degrees()
}

/// How well an action reached its key pose (`Lab::perform`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseOutcome {
    /// The smallest key-pose error within 0.3 s of the action, degrees.
    pub best_error_deg: f32,
    /// The fighter never fell in the trial.
    pub standing_after: bool,
}

/// What became of one action asked for during another (`asked_during`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AskedDuring {
    /// The fighter fell within the trial.
    pub fell: bool,
    /// Highest the lead foot rose, m.
    pub rise: f32,
    /// Both feet were off the ground together for 0.05 s or more.
    pub airborne: bool,
}

/// Knockdowns for the get-up figure: this many seeded pushes.
pub const KNOCKDOWNS: u64 = 20;
/// Most steps a fighter may take standing 30 s on a slope: it stands, not
/// shuffles.
pub const SLOPE_STAND_STEPS: u32 = 2;

/// What became of a knockdown (`Lab::knockdown_on`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GetUpOutcome {
    /// The push that knocked it down, N (for 0.2 s).
    pub push: Vec2,
    /// The fighter went down.
    pub fell: bool,
    /// How it lay when it came to rest.
    pub lying: Option<Lying>,
    /// Whether it came to rest upside down.
    pub upside_down: bool,
    /// Seconds from the end of the push until at rest on the ground.
    pub rested_after: Option<f32>,
    /// Seconds from coming to rest until standing in guard.
    pub up_after: Option<f32>,
    /// Seconds from coming to rest until the get-up ended on its feet (the
    /// guard may take longer: on a slope its tidy-up steps are slow).
    pub risen_after: Option<f32>,
}

impl GetUpOutcome {
    /// Down, at rest, and back in guard within four seconds.
    pub fn got_up(&self) -> bool {
        self.fell && self.up_after.is_some_and(|t| t <= 4.0)
    }
}
