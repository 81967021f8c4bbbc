//! The page's session as a player drives it: step buttons tapped and held.

use knockabout::measure::eval::Lab;
use knockabout::measure::robustness;
use knockabout::play::button;

#[test]
fn a_tapped_step_button_takes_one_whole_step() {
    // Let go halfway through, the step is still finished, and only one.
    for (key, lo, hi) in [(button::RIGHT, 0.1, 0.3), (button::LEFT, -0.3, -0.1)] {
        for hold in [5, 30, 60] {
            let (moved, _, still) = robustness::press(&Lab::default(), key, 0, hold);
            assert!((lo..=hi).contains(&moved), "held {hold} ticks: moved {moved} m");
            assert!(still, "held {hold} ticks: fell or not still");
        }
    }
}

#[test]
fn a_walk_begun_at_the_spawn_stops_when_let_go() {
    // Let go after 1.4-2.6 s, a walk stops within 0.4 m: the guard's last
    // correction must not lift a foot that still bears weight.
    for (key, sign) in [(button::RIGHT, 1.0), (button::LEFT, -1.0)] {
        for hold in (140..=260).step_by(20) {
            let (_, after, still) = robustness::press(&Lab::default(), key, 0, hold);
            assert!(still && sign * after < 0.4, "held {hold} ticks: {after} m on after letting go, still {still}");
        }
    }
}
