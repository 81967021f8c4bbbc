//! The controller issue's specification (issue #3, "Fighters that keep their
//! feet", its "Measured, in tests and in a report" list and its poses and
//! actions): each test asserts one of the targets as the issue states
//! it, on the default fighter, the same figure `knockabout eval` prints in its
//! table. Where the issue's words need a number (a foot length, "reaches a
//! point", "steps forward and back") the test uses the eval's reading of them,
//! said beside it.
//!
//! The measured counts that guard what later work has won (stumbles, blows in
//! mid-step, kicks on slopes, the hundred knockdowns...) are a regression
//! suite of their own: `tests/regression_balance.rs`.

use knockabout::character::Action;
use knockabout::measure::eval::{self, Lab};
use knockabout::physics::TerrainKind;

/// The default fighter, as `knockabout eval` measures it.
static LAB: std::sync::LazyLock<Lab> = std::sync::LazyLock::new(Lab::default);

/// "stands 60 s on flat ground; the stance foot slides less than 1 cm".
#[test]
fn stands_a_minute_without_the_feet_sliding() {
    let s = LAB.stand(TerrainKind::Flat, 60.0, &[]);
    assert!(!s.fell, "fell while standing");
    assert!(s.max_foot_slip < 0.01, "a stance foot slid {} m", s.max_foot_slip);
}

/// "survives torso pushes of 300 N for 0.2 s, forward and backward, and is
/// back in guard, standing, within 3 s".
#[test]
fn a_300_newton_shove_either_way_is_survived_and_the_guard_restored() {
    for newtons in [300.0, -300.0] {
        let p = LAB.push(newtons, TerrainKind::Flat);
        assert!(!p.fell, "{newtons} N: fell");
        let t = p.recovered_after.expect("never back in guard");
        assert!(t <= 3.0, "{newtons} N: back in guard only after {t} s");
    }
}

/// "stands 30 s on slopes of +15° and −15°, and steps forward and back on them
/// without falling". A step action is the step and its follow-up, so stepping
/// forward and then back is at least 4 steps (the eval's "≥ 4 steps"): that
/// checks the steps were taken, not only that it did not fall.
#[test]
fn stands_and_steps_on_15_degree_slopes_up_and_down() {
    for degrees in [15.0, -15.0] {
        let slope = TerrainKind::Slope { degrees };
        assert!(!LAB.stand(slope, 30.0, &[]).fell, "{degrees}°: fell standing");
        let s = LAB.stand(slope, 8.0, &[(2.0, Action::StepForward), (5.0, Action::StepBack)]);
        assert!(!s.fell, "{degrees}°: fell stepping");
        assert!(s.steps_taken >= 4, "{degrees}°: took {} steps", s.steps_taken);
    }
}

/// "each key pose is reached (RMS joint error under 5°) within 0.3 s of the
/// action, and the fighter is still standing 2 s later": the strikes.
#[test]
fn strikes_reach_their_key_pose_within_0_3_s_and_the_fighter_stays_up() {
    for action in [Action::Jab, Action::Upper, Action::Kick] {
        let p = LAB.perform(action);
        assert!(p.best_error_deg < 5.0, "{}: {:.1}° off the key pose", action.name(), p.best_error_deg);
        assert!(p.standing_after, "{}: fell afterwards", action.name());
    }
}

/// The same target for the held poses and the steps. Together with the strikes
/// these are the eval's poses: every action but `stand` (the guard itself,
/// which every other target ends in) and `jump` (whose target is its own test).
#[test]
fn held_and_step_poses_are_reached_within_0_3_s_and_the_fighter_stays_up() {
    for action in [
        Action::Protect,
        Action::Duck,
        Action::Crouch,
        Action::LeanForward,
        Action::LeanBack,
        Action::StepForward,
        Action::StepBack,
    ] {
        let p = LAB.perform(action);
        assert!(p.best_error_deg < 5.0, "{}: {:.1}° off the key pose", action.name(), p.best_error_deg);
        assert!(p.standing_after, "{}: fell afterwards", action.name());
    }
}

/// "step_forward/step_back move the fighter about one foot length". A foot is
/// 0.175 m long; the eval reads "about" as 0.1-0.3 m of travel in the 4 s
/// after, and then still (walking on covers metres in that time).
#[test]
fn a_step_action_moves_about_one_foot_length_and_stops() {
    for (action, lo, hi) in [(Action::StepForward, 0.1, 0.3), (Action::StepBack, -0.3, -0.1)] {
        let (travel, still, fell) = LAB.step_travel(action);
        assert!(!fell && still, "{}: fell {fell}, still {still}", action.name());
        assert!((lo..=hi).contains(&travel), "{}: moved {travel} m", action.name());
    }
}

/// "jump leaves the ground and lands balanced".
#[test]
fn a_jump_leaves_the_ground_and_lands_standing() {
    let (airborne, landed) = LAB.jump();
    assert!(airborne, "never left the ground");
    assert!(landed, "fell on landing");
}

/// "get-up succeeds in at least 95 % of 20 seeded knockdowns (pushes of varied
/// size and direction), standing in guard within 4 s of coming to rest".
#[test]
fn the_evals_twenty_knockdowns_are_up_in_guard_within_4_s() {
    // Upside-down rests included (none of these twenty rests so; those take
    // 5.1-5.2 s, README).
    let up = (1..=eval::KNOCKDOWNS).map(|seed| LAB.knockdown(seed)).filter(|k| k.got_up()).count() as u64;
    assert!(up * 20 >= eval::KNOCKDOWNS * 19, "only {up} of {} up within 4 s", eval::KNOCKDOWNS);
}

/// "a jab from guard reaches a point 0.8 m in front of the torso at shoulder
/// height": the lead fist passes within 5 cm of it (the eval's "≤ 0.05 m").
#[test]
fn a_jab_reaches_a_point_80_cm_ahead_at_shoulder_height() {
    let miss = LAB.jab_miss();
    assert!(miss <= 0.05, "the fist passed {miss} m from the point");
}
