//! A live session for the page, in plain Rust: each tick turns two players'
//! held buttons into actions, steps the arena once, and keeps the last two
//! scenes so that drawing can interpolate between steps.

use crate::arena::Arena;
use crate::character::{link, Action};
use crate::math::Vec2;
use crate::render::Scene;
use crate::scenario::Scenario;

/// Button bits, one per entry of `BUTTON_NAMES`; the page builds its masks
/// from the names, so this order is the only place they are defined.
pub const BUTTON_NAMES: [&str; 9] = ["left", "right", "up", "down", "jab", "upper", "kick", "protect", "push"];
pub mod button {
    pub const LEFT: u32 = 1 << 0;
    pub const RIGHT: u32 = 1 << 1;
    pub const UP: u32 = 1 << 2;
    pub const DOWN: u32 = 1 << 3;
    pub const JAB: u32 = 1 << 4;
    pub const UPPER: u32 = 1 << 5;
    pub const KICK: u32 = 1 << 6;
    pub const PROTECT: u32 = 1 << 7;
    pub const PUSH: u32 = 1 << 8;
}

/// The training shove (N·s on the torso): 1 m/s to a 60 kg fighter.
const PUSH_IMPULSE: f32 = 60.0;
/// Where a session starts: two fighters face to face on flat ground.
const START: &str = r#"{"seconds": 600, "fighters": [{"x": -0.8, "facing": 1}, {"x": 0.8, "facing": -1}]}"#;

pub struct Play {
    arena: Arena,
    /// Training allows the push button.
    training: bool,
    debug: bool,
    /// What each player's buttons last asked for, so that `Arena::act` is
    /// told only about changes.
    asked: [Action; 2],
    last_buttons: [u32; 2],
    prev: Scene,
    current: Scene,
}

impl Play {
    pub fn new(training: bool) -> Play {
        let arena = Scenario::parse(START).expect("the start scenario is valid").arena();
        let current = Scene::of(&arena);
        Play { arena, training, debug: false, asked: [Action::Stand; 2], last_buttons: [0; 2], prev: current.clone(), current }
    }

    pub fn arena(&self) -> &Arena {
        &self.arena
    }

    /// Shows or hides the debug overlay from the next scene on.
    pub fn set_debug(&mut self, on: bool) {
        self.debug = on;
        self.current = self.scene_now();
    }

    /// Exactly one 0.01 s step with these held buttons (player 1, player 2).
    pub fn tick(&mut self, buttons: [u32; 2]) {
        for (i, &b) in buttons.iter().enumerate() {
            let action = action_for(b, self.arena.fighters()[i].facing());
            if action != self.asked[i] {
                self.arena.act(i, action);
                self.asked[i] = action;
            }
            let pressed = b & !self.last_buttons[i];
            if self.training && pressed & button::PUSH != 0 {
                self.shove(i);
            }
        }
        self.last_buttons = buttons;
        self.arena.step();
        let now = self.scene_now();
        self.prev = std::mem::replace(&mut self.current, now);
    }

    /// The scene `alpha` of the way from the previous step to the last one.
    pub fn scene(&self, alpha: f32) -> Scene {
        self.current.lerp_from(&self.prev, alpha.clamp(0.0, 1.0))
    }

    fn scene_now(&self) -> Scene {
        let scene = Scene::of(&self.arena);
        if self.debug {
            scene.with_debug(&self.arena)
        } else {
            scene
        }
    }

    /// Player `i` shoves the other fighter away from them.
    fn shove(&mut self, i: usize) {
        let other = 1 - i;
        let world = self.arena.world();
        let fighters = self.arena.fighters();
        let away = fighters[other].center_of_mass(world).x - fighters[i].center_of_mass(world).x;
        let dir = if away < 0.0 { -1.0 } else { 1.0 };
        self.arena.push(other, link::TORSO, Vec2::new(dir * PUSH_IMPULSE, 0.0));
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_action_has_a_chord_and_directions_follow_facing() {
        use button::*;
        let chords = [0, JAB, UPPER, KICK, PROTECT, DOWN | PROTECT, UP, RIGHT, LEFT, PROTECT | RIGHT, PROTECT | LEFT, DOWN];
        let mut got: Vec<Action> = chords.iter().map(|&b| action_for(b, 1.0)).collect();
        got.sort();
        assert_eq!(got, Action::ALL);
        assert_eq!(action_for(LEFT, -1.0), Action::StepForward);
        assert_eq!(action_for(JAB | LEFT | DOWN, 1.0), Action::Jab);
        assert_eq!(BUTTON_NAMES.len(), (PUSH.trailing_zeros() + 1) as usize);
    }

    #[test]
    fn a_tick_is_one_step_and_buttons_become_actions() {
        let mut play = Play::new(false);
        play.tick([button::JAB, 0]);
        assert_eq!(play.arena().steps(), 1);
        assert_eq!(play.arena().fighters()[0].action(), Action::Jab);
        assert_eq!(play.arena().fighters()[1].action(), Action::Stand);
    }

    #[test]
    fn push_shoves_the_opponent_in_training_only_on_the_press() {
        let speed = |training: bool, hold: bool| {
            let mut play = Play::new(training);
            play.tick([button::PUSH, 0]);
            play.tick([if hold { button::PUSH } else { 0 }, 0]);
            play.tick([button::PUSH, 0]);
            let a = play.arena();
            a.fighters()[1].center_of_mass_velocity(a.world()).x
        };
        assert!(speed(false, false).abs() < 0.05, "{}", speed(false, false));
        let twice = speed(true, false);
        let once = speed(true, true);
        assert!(once > 0.5 && twice > once + 0.5, "once {once}, twice {twice}");
    }
}
