//! Regression suite for the balance controller, over seeded trials: pushes,
//! blows, kicks and steps on slopes, get-ups. These are not the controller
//! issue's targets (those are `tests/spec_controller.rs`). Each threshold is
//! the value measured at the last change that moved it, with a stated
//! tolerance. The comment or the assertion message beside it says both, as
//! "measured M of N; tolerance T". When the controller improves, measure again
//! and tighten the threshold. Do not loosen one to let a change through
//! without saying so here.
//!
//! The figures were measured on 2026-12-24 at 592cc8e, in a release build
//! (the trials are deterministic: the same code gives the same counts on
//! every machine). The rule for tolerances: about 5 % of the trials, at least
//! one count. An assertion that every trial passes stays exact. A threshold
//! that already had more room than that kept it, and the room is stated. The
//! get-up tests keep their rates (the 95 %, or 90 % and 80 % for the
//! harder cases), with the measured counts beside them. Where a group is small
//! the rate leaves no room, and the comment says so. Some rates are high, and
//! the comments say so. They are what the controller does today, not a goal.

use knockabout::character::{link, Action, Lying};
use knockabout::measure::eval::{self, Lab};
use knockabout::physics::TerrainKind;

/// The default fighter, as `knockabout eval` measures it.
static LAB: std::sync::LazyLock<Lab> = std::sync::LazyLock::new(Lab::default);

// ---------------------------------------------------------------- standing

#[test]
fn standing_a_minute_on_flat_ground_it_takes_no_step() {
    // Measured 0 steps; tolerance 0 (standing still means no step). The
    // issue's target for this stand is only the fall and the slide
    // (tests/spec_controller.rs); taking no step is this suite's.
    let s = LAB.stand(TerrainKind::Flat, 60.0, &[]);
    assert_eq!(s.steps_taken, 0, "stepped while standing still (measured 0 steps)");
}

#[test]
fn facing_down_13_to_15_degrees_it_stands_still() {
    // The stance's bent uphill knee gave under load until the centre of
    // mass sat behind the middle of the feet; the straight downhill leg
    // then slid its foot down the slope and it was stepped back, over and
    // over: 11-19 steps in 30 s, now none (`tuning.slope_lean.rate`).
    // Measured 0 steps at each of -13°, -14°, -15°; tolerance
    // `eval::SLOPE_STAND_STEPS` (2), the eval's own bound for standing on a slope.
    for degrees in [-13.0, -14.0, -15.0] {
        let s = LAB.stand(TerrainKind::Slope { degrees }, 30.0, &[]);
        assert!(!s.fell, "{degrees}°: fell standing");
        assert!(
            s.steps_taken <= eval::SLOPE_STAND_STEPS,
            "{degrees}°: took {} steps standing 30 s (measured 0)",
            s.steps_taken
        );
    }
}

// ----------------------------------------------------------------- pushes

#[test]
fn a_200_newton_shove_forwards_is_survived_and_the_guard_restored() {
    // Measured: back in guard 0.37 s after the push, no step; the threshold
    // is `survived()`: not fallen and back in guard within 3 s (2.6 s of room).
    let p = LAB.push(200.0, TerrainKind::Flat);
    assert!(p.survived(), "{p:?} (measured: guard after 0.37 s)");
}

#[test]
fn a_shove_the_ankles_can_take_is_ridden_out_without_a_step() {
    // Both feet planted, the ankles balance: 220 N forward or 250 N back
    // is absorbed on the spot (with the stable PD's weak ankles, 220 N
    // forward took two steps).
    // Measured: 0 steps both ways (tolerance 0); back in guard after 0.45 s
    // (220 N) and 0.42 s (-250 N), threshold 1 s (0.55 s of room).
    for newtons in [220.0, -250.0] {
        let p = LAB.push(newtons, TerrainKind::Flat);
        assert!(p.survived() && p.steps_taken == 0, "{newtons} N: {p:?} (measured 0 steps)");
        assert!(p.recovered_after.is_some_and(|t| t < 1.0), "{newtons} N: {p:?} (measured 0.42-0.45 s)");
    }
}

#[test]
fn a_shove_too_hard_to_absorb_is_met_with_steps() {
    // 260 N forward is more than the ankles can hold: it steps, and stays up.
    // Measured: standing, 2 steps, back in guard after 1.71 s; the threshold
    // is at least one step (tolerance 1).
    let p = LAB.push(260.0, TerrainKind::Flat);
    assert!(!p.fell, "fell");
    assert!(p.steps_taken >= 1, "took no step (measured 2)");
}

#[test]
fn a_stumble_comes_to_rest_before_the_feet_are_tidied_against_it() {
    // Shoved forward this hard, the body is still moving on when a recovery
    // step lands. Stepping a foot back to the guard then left it over one
    // foot and it ran on into more steps: 24 of these 36 were back in guard
    // within 3 s; waiting until it slows (`tuning.steps.still_enough`), 27.
    // Measured 27 of 36 on 2026-12-24 (not back in guard within 3 s: 258,
    // 274-282, 304, 306, 314 N; none falls); tolerance 2. Until then the
    // threshold was 26, one count under the measurement, which did not say so.
    let good = (250..=320).step_by(2).filter(|&n| LAB.push(n as f32, TerrainKind::Flat).survived()).count();
    assert!(
        good >= 25,
        "only {good} of 36 forward shoves of 250-320 N back in guard within 3 s (measured 27; tolerance 2)"
    );
}

// ------------------------------------------------------------------ blows

#[test]
fn knocked_back_hard_it_leans_into_its_steps_and_stays_up() {
    // Blows backward to the head and the torso that start the recovery steps
    // running: with the torso aimed as the pose has it, it stayed 20-30°
    // back, each foot came down near the centre of mass instead of behind
    // it, and all 18 of these ran 2-4 m back and fell (`tuning.balance.stumble_lean`).
    // Measured 0 of 18 fell; tolerance 2.
    let blows = [(link::HEAD, -50.0), (link::HEAD, -56.0), (link::TORSO, -64.0)];
    let fell: Vec<_> = blows
        .iter()
        .flat_map(|&(l, n)| (0..6).map(move |k| (l, n, k)))
        .filter(|&(l, n, k)| LAB.blow(l, n, 100 + 7 * k).0)
        .collect();
    assert!(fell.len() <= 2, "{} of 18 fell: {fell:?} (measured 0; tolerance 2)", fell.len());
}

#[test]
fn a_recovery_step_back_clears_the_ground_and_catches_a_blow_within_a_metre() {
    // Lifted as high as a deliberate step's, each foot of a stumble back came
    // down 0.15-0.3 m short of its aim: these blows ran 1.1-1.8 m back (one
    // fell), and the largest backward push survived was 359 N
    // (`tuning.steps.recovery_back_lift`). Now they stop within 0.75 m and it is over 500 N.
    // Measured: 0 of 24 fell (every one must stand); the furthest ran
    // 0.73 m, threshold 0.9 m (0.17 m of room); the largest backward push
    // survived 504 N, threshold 450 N (54 N, about 10 %, of room).
    for n in (46..=52).step_by(2) {
        for k in 0..6 {
            let (fell, furthest) = LAB.blow(link::HEAD, -n as f32, 100 + 7 * k);
            assert!(
                !fell && furthest < 0.9,
                "a {n} N s blow at step {}: fell {fell}, ran {furthest:.2} m (measured at most 0.73 m)",
                100 + 7 * k
            );
        }
    }
    let back = LAB.largest_push(-1.0, 2000.0);
    assert!(back >= 450.0, "survives backward pushes only up to {back} N (measured 504 N)");
}

#[test]
fn a_blow_in_mid_step_is_caught_by_the_swinging_foot() {
    // Blows of 30-60 N·s backward into a step forward and forward into a
    // step back, while a foot swings. Held to its target, the swinging foot
    // let the body fall off the other one: 12 and 16 of these 32 fell.
    // Forward, the movement issue's target: at most 2 of 32 (the recovery
    // step aims at the capture point at its landing). Measured 1 of 32 each
    // way; backward tolerance 2.
    let back = LAB.blows_in_step(Action::StepForward, -1.0);
    assert!(back <= 3, "{back} of 32 blows back in a step forward floored the fighter (measured 1; tolerance 2)");
    let forward = LAB.blows_in_step(Action::StepBack, 1.0);
    assert!(forward <= 2, "{forward} of 32 blows forward in a step back floored the fighter (measured 1; target 2)");
}

#[test]
fn a_stumble_back_that_crosses_the_feet_is_tidied_in_short_steps() {
    // The report's 90 head blows backward. A stumble can end with the front
    // foot behind the other; swung back to its place in one quick step of
    // 0.6 m it pitched the torso back and the body fell back into more
    // recovery steps: 9 of these fell (`tuning.steps.max_tidy_up`), none now.
    // Measured 0 of 90 fell; tolerance 3.
    let fell: Vec<_> = (38..=66)
        .step_by(2)
        .flat_map(|n| (0..6).map(move |k| (n, k)))
        .filter(|&(n, k)| LAB.blow(link::HEAD, -n as f32, 100 + 7 * k).0)
        .collect();
    assert!(fell.len() <= 3, "{} of 90 fell: {fell:?} (measured 0; tolerance 3)", fell.len());
}

// ------------------------------------------------------------------ kicks

#[test]
fn a_kick_raises_the_lead_foot_to_hip_height_on_one_leg_and_stays_up() {
    // The eval's "kick lifts the lead foot" row (its own target, not the
    // issue's). Measured 1.01 m, standing; the threshold 0.6 m is hip height
    // (0.41 m of room).
    let (height, standing) = LAB.kick_height();
    assert!(height >= 0.6, "the lead foot rose only {height:.2} m (measured 1.01 m)");
    assert!(standing, "fell after the kick");
}

#[test]
fn a_kick_facing_up_a_slope_rises_as_on_flat_ground() {
    // Lifted at once, before the weight was over the rear foot, the lead
    // foot rose 0.34 m on +5° and 0.20 on +10° (1.01 on flat ground).
    // Measured 0.94 m on +5°, threshold 0.8 (0.14 m of room); 0.73 m on +10°,
    // threshold 0.5 (0.23 m of room); standing after both.
    for (degrees, least, measured) in [(5.0, 0.8, 0.94), (10.0, 0.5, 0.73)] {
        let (height, standing) = LAB.kick_height_on(TerrainKind::Slope { degrees });
        assert!(height >= least, "{degrees}°: the lead foot rose only {height:.2} m (measured {measured} m)");
        assert!(standing, "{degrees}°: fell after the kick");
    }
}

#[test]
fn a_kick_or_a_jump_asked_for_in_mid_step_waits_for_both_feet_and_stays_up() {
    // Kicks and jumps 0.05-0.85 s into a step forward or back (`tuning.kick.take_off_wait`).
    // Begun at once, the kicking foot left the ground while the other was
    // still in the air: 32 of these 82 kicks fell, and 34 rose under 0.6 m.
    // A jump also jumped off one foot, the step's follow-up lifting the
    // other during its crouch: 45 of 82 fell. Then 13 kicks still fell; 6
    // since a swing that cannot catch the body becomes a recovery step (11
    // with it retargeted as soon as the capture point passes the target).
    // Measured of 82: kicks fell 6 (tolerance 3), kicks rose under 0.6 m 4
    // (tolerance 4), jumps fell 3 (tolerance 5), jumps never airborne 0
    // (exact: every jump leaves the ground).
    let outcomes = |then| -> Vec<eval::AskedDuring> {
        [Action::StepForward, Action::StepBack]
            .into_iter()
            .flat_map(|step| (0..41).map(move |k| LAB.asked_during(step, then, 5 + 2 * k)))
            .collect()
    };
    let kicks = outcomes(Action::Kick);
    let falls = kicks.iter().filter(|o| o.fell).count();
    let low = kicks.iter().filter(|o| o.rise < 0.6).count();
    assert!(falls <= 9, "{falls} of 82 kicks in mid-step fell (measured 6; tolerance 3)");
    assert!(low <= 8, "{low} of 82 kicks in mid-step rose under 0.6 m (measured 4; tolerance 4)");
    let jumps = outcomes(Action::Jump);
    let falls = jumps.iter().filter(|o| o.fell).count();
    let grounded = jumps.iter().filter(|o| !o.airborne).count();
    assert!(falls <= 8, "{falls} of 82 jumps in mid-step fell (measured 3; tolerance 5)");
    assert_eq!(grounded, 0, "{grounded} of 82 jumps in mid-step never left the ground (measured 0)");
}

#[test]
fn a_step_asked_for_in_mid_kick_waits_for_the_landing_and_stays_up() {
    // Steps forward and back 0.05-0.8 s into a kick. Begun at once, the
    // kicking leg came straight down from its height and the step's own
    // foot moved before the landing's follow-up: 12 of these 32 fell.
    // Measured 0 of 32 fell; tolerance 3.
    let falls = [Action::StepForward, Action::StepBack]
        .into_iter()
        .flat_map(|step| (1..=16).map(move |k| LAB.asked_during(Action::Kick, step, 5 * k)))
        .filter(|o| o.fell)
        .count();
    assert!(falls <= 3, "{falls} of 32 steps in mid-kick fell (measured 0; tolerance 3)");
}

#[test]
fn a_kick_into_a_standing_opponent_does_not_floor_the_kicker() {
    // The CPU kicks from 0.8-1.1 m. Where the leg meets the opponent it
    // jams and the body ends in a wide lunge: a first fast kick (lifting
    // after 0.03 s, the rear foot then swinging in loaded) fell from it at 7
    // of these 13 gaps. Within 3 s: at 1.2 m the kicker goes on leaning on
    // the opponent, which falls 3.4 s after the kick, and falls across it
    // half a second later (the robustness report's 4 s count shows that).
    // Measured: floored at none of the 13 gaps; exact (none may).
    let floored: Vec<f32> =
        (0..13).map(|k| 0.9 + 0.06 * k as f32).filter(|&gap| LAB.kick_floors_kicker(gap, 3.0)).collect();
    assert!(floored.is_empty(), "the kicker fell at gaps {floored:?} m (measured none)");
}

/// Kicks from ten start times (the idle noise differs) on a slope: how
/// many end in a fall. A first fast kick fell after every one of them.
fn kick_falls_on(degrees: f32) -> usize {
    (0..10).filter(|k| LAB.kick_outcome(TerrainKind::Slope { degrees }, 100 + 7 * k).0).count()
}

#[test]
fn kicks_on_5_degree_slopes_up_and_down_stay_up() {
    // Measured 0 of 10 fell on +5° and on -5°; exact (none may).
    for degrees in [5.0, -5.0] {
        let fell = kick_falls_on(degrees);
        assert_eq!(fell, 0, "{degrees}°: fell after {fell} of 10 kicks (measured 0)");
    }
}

#[test]
fn most_kicks_facing_down_10_degrees_stay_up() {
    // With the kick's full lean back (for level ground), 7 of these fell:
    // the stance leg's hop threw the body down the slope.
    // Measured 2 of 10 fell; tolerance 1. That is a high rate: one kick in
    // five down 10° ends on the ground. It is a known weakness, not a goal.
    let fell = kick_falls_on(-10.0);
    assert!(fell <= 3, "fell after {fell} of 10 kicks (measured 2; tolerance 1)");
}

#[test]
fn most_kicks_facing_down_15_degrees_stay_up() {
    // Every one of these fell: the hips rose to the uphill stance foot's
    // height as the kicking foot lifted (then 5 did), and were pulled down
    // for its landing down the slope (then 3 did).
    // Measured 0 of 10 fell on 2026-12-24 (2 of the 10 do not end standing
    // tall and still); tolerance 1. Until then the threshold was 4 of 10.
    let fell = kick_falls_on(-15.0);
    assert!(fell <= 1, "fell after {fell} of 10 kicks (measured 0; tolerance 1)");
}

#[test]
fn a_kick_ends_standing_still_on_flat_ground_and_mostly_down_5_degrees() {
    // Not falling within a few seconds is not enough: down 5° every kick
    // used to run on downhill from its closing lunge and fall 3–4 s after
    // it; standing tall and still 6 s after rules that out.
    // Measured: 10 of 10 standing still on flat ground (exact) and 10 of 10
    // down 5° (tolerance 1), as do the robustness report's 30.
    let standing = |terrain: TerrainKind| {
        (0..10).filter(|k| matches!(LAB.kick_outcome(terrain, 100 + 7 * k), (false, true))).count()
    };
    assert_eq!(standing(TerrainKind::Flat), 10, "flat: not every kick ends standing still (measured 10 of 10)");
    let down = standing(TerrainKind::Slope { degrees: -5.0 });
    assert!(down >= 9, "-5°: only {down} of 10 kicks end standing still (measured 10; tolerance 1)");
}

// ------------------------------------------------------------------ steps

#[test]
fn steps_facing_down_15_degrees_do_not_fall_whenever_they_begin() {
    // Before the slope lean 22 of 41 forward and 12 of 41 back steps fell
    // (start times 1-3 s, `knockabout robustness`); learnt only below
    // 0.05 m/s, it missed the stance's drift after the spawn and 11 and 11
    // still fell; now none (`tuning.slope_lean.still`).
    // Measured 0 of 18 fell (9 start times, forward and back); exact.
    let slope = TerrainKind::Slope { degrees: -15.0 };
    for k in 0..9 {
        let at = 1.0 + 0.25 * k as f32;
        for action in [Action::StepForward, Action::StepBack] {
            let (_, _, fell) = LAB.step_travel_on(slope, at, action);
            assert!(!fell, "{} at {at} s down 15° fell (measured: none of 18)", action.name());
        }
    }
}

#[test]
fn a_stand_during_a_step_lets_it_finish_one_foot_length() {
    // Standing up out of the step's pose halfway through it made the body
    // walk on (0.7–5.7 m) and sometimes fall, for most times up to 0.65 s.
    // Measured: every one still and standing; forward +0.185 m and back
    // -0.121 m at all 16 times, within the foot-length band 0.1-0.3 m
    // (tolerance: the band).
    for (action, lo, hi) in [(Action::StepForward, 0.1, 0.3), (Action::StepBack, -0.3, -0.1)] {
        for k in 1..=16 {
            let after = 0.05 * k as f32;
            let (travel, still, fell) = LAB.interrupted_step_travel(action, after);
            assert!(!fell && still, "{} stood at {after} s: fell {fell}, still {still}", action.name());
            assert!(
                (lo..=hi).contains(&travel),
                "{} stood at {after} s: moved {travel} m (measured +0.185 / -0.121 m)",
                action.name()
            );
        }
    }
}

#[test]
fn stepping_back_on_slopes_moves_back_and_stops() {
    // Facing down 8° the front foot carries the weight while the rear one
    // steps up behind; it used to slide downhill and fall every time, then
    // fell short (0.06-0.08 m). Facing up 8° every step ended 0.6-1.3 m
    // *forward*. Both went a foot length once the step's torso leant 6°
    // forward instead of 5° back (`KeyPoses::step_back`): the rear hip no
    // longer meets its 40° extension limit reaching back.
    // Measured, all still and standing: +8° -0.18 to -0.20 m, -8° -0.14 to
    // -0.23 m (band -0.3 to -0.1); +15° -0.085 to -0.095 m (band -0.3 to
    // -0.05: 0.035 m of room).
    for at in [1.0, 1.3, 1.6, 1.9, 2.2] {
        for degrees in [8.0, -8.0] {
            let slope = TerrainKind::Slope { degrees };
            let (travel, still, fell) = LAB.step_travel_on(slope, at, Action::StepBack);
            assert!(!fell && still, "{degrees}° at {at} s: fell {fell}, still {still}");
            assert!(
                (-0.3..=-0.1).contains(&travel),
                "{degrees}° at {at} s: moved {travel} m (measured -0.14 to -0.23 m)"
            );
        }
        // Up 15° the hips used to stay high over the uphill front foot and
        // the step came to nothing; now it goes 0.085-0.095 m, just short of
        // a foot length (0.12 m with the torso leant back).
        let slope = TerrainKind::Slope { degrees: 15.0 };
        let (travel, still, fell) = LAB.step_travel_on(slope, at, Action::StepBack);
        assert!(!fell && still, "+15° at {at} s: fell {fell}, still {still}");
        assert!((-0.3..=-0.05).contains(&travel), "+15° at {at} s: moved {travel} m (measured -0.085 to -0.095 m)");
    }
}

#[test]
fn walking_back_up_8_degrees_moves_back() {
    // Facing down 8°, back held 4 s: each rear foot unloading for its step
    // back eased the hips forward over the front foot, which bore none of
    // the weight yet, and its leg reaching from the hips' target dragged it
    // down the slope (0.1 m a step, 0.76 m in one swing); the walk went
    // +0.38 m, the wrong way. Reaching from the hips as they are in
    // proportion to the load it lacks (`tuning.balance.bearing_share`), it
    // goes back. Measured, held from 1.0-2.0 s: -0.09 to -0.12 m, no fall
    // (threshold -0.05 m: 0.04 m of room).
    use knockabout::play::button;
    use knockabout::scenario::{Event, EventKind};
    for at in [1.0, 1.25, 1.5, 1.75, 2.0] {
        let press = |t: f32, buttons| Event {
            step: (t * 100.0).round() as u64,
            fighter: 0,
            link: link::TORSO,
            kind: EventKind::Buttons(buttons),
        };
        let events = vec![press(at, button::LEFT), press(at + 4.0, 0)];
        let mut start = 0.0;
        let run = eval::play(LAB.solo(TerrainKind::Slope { degrees: -8.0 }, at + 4.0, events), |w, f, t| {
            if (t - at).abs() < 0.005 {
                start = f.center_of_mass(w).x;
            }
        });
        let f = &run.arena.fighters()[0];
        let moved = f.center_of_mass(run.arena.world()).x - start;
        assert_eq!(f.falls(), 0, "held from {at} s: fell");
        assert!(moved < -0.05, "held from {at} s: moved {moved:+.2} m (measured -0.09 to -0.12 m)");
    }
}

#[test]
fn a_torso_righted_while_stepping_back_steadies_steps_down_4_degrees_and_lengthens_back_walks() {
    // The swinging hip pitched the torso back while the body moved back,
    // and 12 of 41 steps back facing down 4° were still moving 4 s on;
    // righted (`tuning.balance.swing_torso_gain`), all 41 go a foot length and stop.
    // Every fifth of them: measured -0.12 to -0.24 m, all still (band -0.3
    // to -0.1).
    for k in (0..41).step_by(5) {
        let at = 1.0 + 0.05 * k as f32;
        let (travel, still, fell) = LAB.step_travel_on(TerrainKind::Slope { degrees: -4.0 }, at, Action::StepBack);
        assert!(
            !fell && still && (-0.3..=-0.1).contains(&travel),
            "at {at} s: moved {travel} m, still {still}, fell {fell} (measured -0.12 to -0.24 m)"
        );
    }
    // Held 4 s from 20 start times, back walks went a median 0.27 m before
    // the torso was righted. Measured a median 0.369 m (the 11th of 20,
    // 0.20-0.42 m); threshold 0.31 m (0.06 m, about 15 %, of room).
    use knockabout::{measure::robustness::press, play::button};
    let mut walked: Vec<f32> =
        (0..20).map(|k| press(&LAB, button::LEFT, 60 + 7 * k, 400)).map(|p| p.after - p.moved).collect();
    walked.sort_by(f32::total_cmp);
    assert!(walked[10] >= 0.31, "a median back walk of {:.2} m in 4 s (measured 0.37 m): {walked:.2?}", walked[10]);
}

#[test]
fn steps_forward_down_4_and_8_degrees_move_one_foot_length() {
    // Down 4°, with the guard's far-off corrections unloaded first too
    // (`tuning.steps.tidy_up` unbounded), every one of these ended 0.31-0.33 m on. Down
    // 8°, before the hips righted a torso pitched back on a slope
    // (`tuning.balance.torso_gain`), the front foot slid downhill and 8 of them ended
    // 0.36-2.6 m on.
    // Measured 9 of 10 right down 4° and 9 of 10 down 8°; tolerance 1.
    for degrees in [-4.0, -8.0] {
        let slope = TerrainKind::Slope { degrees };
        let right = (0..10)
            .filter(|k| {
                let (travel, still, fell) = LAB.step_travel_on(slope, 1.0 + 0.2 * *k as f32, Action::StepForward);
                !fell && still && (0.1..=0.3).contains(&travel)
            })
            .count();
        assert!(
            right >= 8,
            "only {right} of 10 steps forward down {degrees}° moved 0.1-0.3 m and stopped (measured 9; tolerance 1)"
        );
    }
}

#[test]
fn a_stand_is_not_the_guard_until_its_pose_has_eased_in() {
    // The first ticks of a `stand` still hold nearly the last pose: a
    // get-up handing over from a crouch with a small pose error read as
    // standing in guard at once (`eval::in_guard` asks for the guard held).
    // Measured 0 ticks wrong either way; exact.
    use knockabout::scenario::{Event, EventKind};
    let act = |t: f32, action| Event { step: (t * 100.0) as u64, fighter: 0, link: 0, kind: EventKind::Action(action) };
    let events = vec![act(0.5, Action::Crouch), act(2.0, Action::Stand)];
    let (mut easing, mut held) = (0, 0);
    eval::play(LAB.solo(TerrainKind::Flat, 3.0, events), |_, f, t| {
        let guard = f.controller().guard_held(&f.def().moves.poses);
        if (0.6..2.0).contains(&t) || (2.0..2.14).contains(&t) {
            easing += guard as u32;
        } else if t > 2.2 {
            held += !guard as u32;
        }
    });
    assert_eq!(easing, 0, "ticks read as holding the guard while crouched or easing out of it");
    assert_eq!(held, 0, "ticks not holding the guard after the stand had eased in");
}

// ---------------------------------------------------------------- get-ups

/// The knockdowns of seeds 1 to 100 that leave the fighter lying this way
/// and the right way up; at least `at_least` of them.
fn knockdowns_lying(lying: Lying, at_least: usize) -> Vec<eval::GetUpOutcome> {
    let them: Vec<_> =
        (1..=100).map(|seed| LAB.knockdown(seed)).filter(|k| k.lying == Some(lying) && !k.upside_down).collect();
    assert!(them.len() >= at_least, "too few of the seeded pushes leave it {lying:?}: {}", them.len());
    them
}

/// At least 95 % of these knockdowns (the rate) are up in guard
/// within 4 s of coming to rest.
fn assert_up_within_4_s(knockdowns: &[eval::GetUpOutcome]) {
    assert!(knockdowns.iter().all(|k| k.fell && k.rested_after.is_some()), "{knockdowns:?}");
    let up = knockdowns.iter().filter(|k| k.got_up()).count();
    assert!(up * 20 >= knockdowns.len() * 19, "only {up} of {} got up within 4 s", knockdowns.len());
}

#[test]
fn knocked_down_face_down_it_gets_up_into_guard() {
    // Over the first hundred seeds, not just the eval's twenty. Kneeling up
    // straight from the hands, without sitting back first, the body tipped
    // forward onto its hands again as the front leg lifted: 29 of 42.
    // Measured: 42 of the 100 rest face down, and all 42 are up in guard
    // within 4 s. The threshold is the 95 %, so 2 of 42 may fail.
    // At least 30 must rest face down (12 of room) so the test has cases.
    assert_up_within_4_s(&knockdowns_lying(Lying::Front, 30));
}

#[test]
fn knocked_down_face_up_it_rolls_over_and_gets_up_into_guard() {
    // With guard corrections stepping from the crouch at the end of the
    // rise, none of these was up within 4 s.
    // Measured: 52 of the 100 rest face up, and all 52 are up in guard
    // within 4 s. The threshold is the 95 %, so 2 of 52 may fail.
    // At least 30 must rest face up (22 of room).
    assert_up_within_4_s(&knockdowns_lying(Lying::Back, 30));
}

#[test]
fn on_the_joint_spring_too_the_evals_knockdowns_are_up_within_4_s() {
    // Risen on the spring itself, none of these was up within 4 s; on the
    // stable PD but with the lunge not waiting for its front foot, 16.
    // Measured 19 of 20. The threshold is the 95 % (19 of 20)
    // carried over to the spring, so there is no tolerance: one more
    // failure fails this test.
    use knockabout::physics::MotorModel;
    let lab = Lab::on(MotorModel::JointSpring);
    assert_eq!(lab.solo(TerrainKind::Flat, 1.0, vec![]).spawns[0].def.servo, MotorModel::JointSpring);
    let up = (1..=eval::KNOCKDOWNS).map(|seed| lab.knockdown(seed)).filter(|k| k.got_up()).count() as u64;
    assert!(
        up * 20 >= eval::KNOCKDOWNS * 19,
        "only {up} of {} up within 4 s (measured 19; no tolerance)",
        eval::KNOCKDOWNS
    );
}

#[test]
fn knocked_down_on_a_5_degree_slope_it_gets_back_on_its_feet() {
    // The rise's poses are for flat ground: without `level_knees`, a kneel
    // facing up the slope fell over backwards and one facing down it
    // forwards, and not one of these got up. (Face up and facing down the
    // slope, the backward roll goes uphill and sticks: not asserted.)
    // Measured: facing up, 20 of 20 back on their feet; facing down, face
    // down, 7 of 7. The threshold is 90 %, so 2 of 20 may fail facing up,
    // but facing down, with 7, every one must rise. At least 4 knockdowns in
    // each group (measured 20 and 7).
    let rest = |degrees: f32| {
        (1..=20)
            .map(move |s| LAB.knockdown_on(TerrainKind::Slope { degrees }, s))
            .filter(|k| k.rested_after.is_some() && !k.upside_down)
    };
    let up_slope: Vec<_> = rest(5.0).collect();
    let down_slope: Vec<_> = rest(-5.0).filter(|k| k.lying == Some(Lying::Front)).collect();
    for (name, knockdowns) in [("facing up", &up_slope), ("facing down, face down", &down_slope)] {
        let risen = knockdowns.iter().filter(|k| k.risen_after.is_some()).count();
        assert!(knockdowns.len() >= 4, "{name}: too few knockdowns ({})", knockdowns.len());
        assert!(
            risen * 10 >= knockdowns.len() * 9,
            "{name}: only {risen} of {} got back on their feet (measured 20 of 20 facing up, 7 of 7 facing down)",
            knockdowns.len()
        );
    }
}

#[test]
fn come_to_rest_upside_down_it_topples_over_and_gets_up() {
    // On its head and shoulders, hips up: 15 of 160 seeded knockdowns came
    // to rest so, and not one got up until it stretched out to topple over.
    // Measured: 6 of seeds 21-100 rest upside down (at least 5, so the test
    // has cases: tolerance 1), and 6 of 6 get up at all (at least 80 %).
    let upside_down: Vec<_> = (21..=100).map(|seed| LAB.knockdown(seed)).filter(|k| k.upside_down).collect();
    assert!(upside_down.len() >= 5, "too few knockdowns rest upside down: {} (measured 6)", upside_down.len());
    let up = upside_down.iter().filter(|k| k.up_after.is_some()).count();
    assert!(
        up * 10 >= upside_down.len() * 8,
        "only {up} of {} got up at all (measured 6 of 6): {upside_down:?}",
        upside_down.len()
    );
}

#[test]
fn pushed_over_onto_a_fighter_lying_down_it_is_down_and_gets_up() {
    // Lying across the other fighter, nothing but the feet touches the
    // ground: 3 % of CPU-against-CPU time a fighter lay so, balancing and
    // stepping as if it stood. Where it lands is chaotic (a change to the
    // guard's corrections, then the higher recovery step back, moved which
    // gaps drape: 2 of 17 at 25 mm apart; the swing that catches the body
    // left 3 of 5 at 12.5 mm getting up, was 4 of 5), so 65 gaps, 6.25 mm
    // apart: 10 of the 15 that drape get up, as 10 of 14 did before it.
    // Draped, both fighters are down together and their get-ups tangle.
    // Measured: 15 of 65 gaps drape (at least 5: 10 of room), 10 of those 15
    // get up (at least half: 2 of room), and at most 0 ticks of any gap
    // across the other while not getting up (threshold 2 ticks).
    use knockabout::arena::{Arena, Spawn};
    use knockabout::character::link;
    use knockabout::math::Vec2;
    use knockabout::physics::Terrain;
    let (mut draped, mut ups) = (0, 0);
    for k in 0..65 {
        let gap = 0.6 + 0.00625 * k as f32;
        let spawns = [Spawn::new(-0.5 * gap, 1.0), Spawn::new(0.5 * gap, -1.0)];
        let mut arena = Arena::new(Terrain::flat(8.0), &spawns);
        let (mut across, mut standing_so, mut got_up) = (0, 0, false);
        for now in 0..1500 {
            if (100..120).contains(&now) {
                arena.force(1, link::TORSO, Vec2::new(1000.0, 0.0));
            }
            if (150..170).contains(&now) {
                arena.force(0, link::TORSO, Vec2::new(700.0, 0.0));
            }
            arena.step();
            let (w, f) = (arena.world(), &arena.fighters()[0]);
            let on_ground = [link::HEAD, link::TORSO, link::THIGH_L, link::THIGH_R]
                .iter()
                .any(|&l| w.touches_ground(f.body(l), 0.01));
            if !on_ground && w.body(f.body(link::HEAD)).position().y < 0.4 {
                across += 1;
                standing_so += !f.controller().getting_up() as u32;
            }
            got_up |= across > 0 && !f.fallen() && !f.controller().getting_up();
        }
        assert!(
            standing_so <= 2,
            "gap {gap:.2}: {standing_so} of {across} ticks across the other it was not getting up (measured 0)"
        );
        if across >= 20 {
            draped += 1;
            ups += got_up as u32;
        }
    }
    assert!(draped >= 5, "only {draped} of 65 gaps left it lying across the other (measured 15)");
    assert!(ups * 2 >= draped, "only {ups} of {draped} got up again within 15 s (measured 10 of 15)");
}

#[test]
fn a_fall_that_ends_on_the_feet_hands_over_to_the_balance_at_once() {
    // A knee or a thigh touches, and the body comes up again: braced and
    // waiting to come to rest, it crawled on for up to 1.6 s in these ten
    // CPU-against-CPU minutes (2.5 s in others), shoving the standing
    // opponent over backward. Now the crouch it rises from is short.
    // Measured: 0.29 s at most (29 ticks, seed 0); threshold 0.75 s (75
    // ticks: 0.46 s of room; it was 0.43 s when the threshold was set).
    use knockabout::play::{Cpu, Mode, Play};
    let mut longest = (0, 0);
    for seed in 0..10 {
        let mut play = Play::new(Mode::Cpu).without_rules();
        play.set_cpu_seed(seed);
        let mut cpu = Cpu::new(seed + 1000);
        let mut spell = [0; 2];
        for _ in 0..6000 {
            let p1 = cpu.buttons(play.arena(), 0, play.ticks());
            play.tick([p1, 0]);
            let (w, fighters) = (play.arena().world(), play.arena().fighters());
            for (i, f) in fighters.iter().enumerate() {
                let feet = [link::FOOT_L, link::FOOT_R];
                let grounded = feet.iter().all(|&l| w.touches_ground(f.body(l), 0.01));
                let feet_y = feet.iter().map(|&l| w.body(f.body(l)).position().y).sum::<f32>() / 2.0;
                let on_feet = !f.fallen() && grounded && f.center_of_mass(w).y - feet_y > 0.7;
                spell[i] = if on_feet && f.controller().getting_up() { spell[i] + 1 } else { 0 };
                longest = longest.max((spell[i], seed));
            }
        }
    }
    let (ticks, seed) = longest;
    assert!(
        ticks <= 75,
        "seed {seed}: {:.2} s on its feet and still getting up (measured 0.29 s)",
        ticks as f32 * 0.01
    );
}

/// Falls over the robustness report's nine timings of 16 × (a step
/// forward, then `strike` 0.2–0.6 s later, the pairs 0.8–1.3 s apart), and
/// strikes thrown.
fn step_chain_falls(strike: Option<Action>) -> (u32, u32) {
    let mut sum = (0, 0);
    for delay in Lab::CHAIN_DELAYS {
        for every in Lab::STEP_CHAIN_GAPS {
            let (falls, thrown) = LAB.strike_chain(strike, delay, every);
            sum = (sum.0 + falls, sum.1 + thrown);
        }
    }
    sum
}

#[test]
fn kicks_chained_after_steps_seldom_floor_the_kicker() {
    // The movement issue's chains: a kick thrown while the body still moves
    // from the last step fell 20 times in these 144 pairs (16 with jab,
    // uppercut and kick in turn) before a kick waited for the rear foot's
    // step and held the torso as it was on its stance hip. Measured 7 and
    // 2, with 134 and 139 strikes thrown; the counts move by 3-5 from
    // last-bit changes, hence the tolerance (the target is none).
    let (falls, thrown) = step_chain_falls(Some(Action::Kick));
    assert!(falls <= 12, "step + kick: {falls} falls (measured 7, 20 before; tolerance 5)");
    assert!(thrown >= 120, "step + kick: {thrown} of 144 kicks thrown (measured 134)");
    let (falls, thrown) = step_chain_falls(None);
    assert!(falls <= 7, "step + in turn: {falls} falls (measured 2, 16 before; tolerance 5)");
    assert!(thrown >= 125, "step + in turn: {thrown} of 144 strikes thrown (measured 139)");
}
