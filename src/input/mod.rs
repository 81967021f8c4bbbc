//! A player's input: the buttons held on a tick (`button`), the action they
//! ask for, and passing it on to the fighter. The page, the CPU, replays and
//! scenarios all go through here.

pub mod button;

use crate::arena::Arena;
use crate::character::Action;
pub use button::BUTTON_NAMES;

/// Held buttons to an action, for a fighter facing `facing`: an attack wins,
/// then down (with protect: duck), up (jump), protect (with a direction: a
/// lean), then a step; nothing held is the guard.
pub fn action_for(b: u32, facing: f32) -> Action {
    let (fwd, back) = if facing > 0.0 { (button::RIGHT, button::LEFT) } else { (button::LEFT, button::RIGHT) };
    let held = |bit: u32| b & bit != 0;
    if held(button::JAB) {
        Action::Jab
    } else if held(button::UPPER) {
        Action::Upper
    } else if held(button::KICK) {
        Action::Kick
    } else if held(button::DOWN) {
        if held(button::PROTECT) {
            Action::Duck
        } else {
            Action::Crouch
        }
    } else if held(button::UP) {
        Action::Jump
    } else if held(button::PROTECT) {
        if held(fwd) {
            Action::LeanForward
        } else if held(back) {
            Action::LeanBack
        } else {
            Action::Protect
        }
    } else if held(fwd) {
        Action::StepForward
    } else if held(back) {
        Action::StepBack
    } else {
        Action::Stand
    }
}

/// Passes what fighter `i`'s buttons ask for on to it when it changes
/// (`asked` is what they asked last). A step action moves one foot length,
/// so a held step button asks for another once it is done: holding walks,
/// either way. Letting go of a step button finishes the step (the
/// controller holds a `stand` until then).
pub fn ask(arena: &mut Arena, i: usize, action: Action, asked: &mut Action) {
    let stepping = matches!(action, Action::StepForward | Action::StepBack);
    let walking = stepping && arena.fighters()[i].controller().steps_done();
    if action != *asked || walking {
        arena.act(i, action);
        *asked = action;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_action_has_a_chord_and_directions_follow_facing() {
        use button::*;
        let chords =
            [0, JAB, UPPER, KICK, PROTECT, DOWN | PROTECT, UP, RIGHT, LEFT, PROTECT | RIGHT, PROTECT | LEFT, DOWN];
        let mut got: Vec<Action> = chords.iter().map(|&b| action_for(b, 1.0)).collect();
        got.sort();
        assert_eq!(got, Action::ALL);
        assert_eq!(action_for(LEFT, -1.0), Action::StepForward);
        assert_eq!(action_for(JAB | LEFT | DOWN, 1.0), Action::Jab);
        assert_eq!(BUTTON_NAMES.len(), (PUSH.trailing_zeros() + 1) as usize);
    }
}
