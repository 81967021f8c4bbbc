//! What a fighter can be told to do: the seed's repertoire (§5) plus crouch.

/// One move of the repertoire. Timed moves (the strikes) run their course
/// and return to the guard; the others hold their pose until the next action.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Action {
    /// The guard: front foot ahead, rear foot behind, fists at the chin.
    Stand,
    /// A straight punch with the lead arm.
    Jab,
    /// An uppercut with the rear fist, from a short crouch.
    Upper,
    /// A front kick with the lead leg.
    Kick,
    /// Forearms up in front of the face.
    Protect,
    /// Low and forward, under a punch.
    Duck,
    /// Crouch, push off both feet, tuck in the air, land and stand.
    Jump,
    /// A step of about one foot length forward, the front foot first.
    StepForward,
    /// A step of about one foot length back, the rear foot first.
    StepBack,
    /// The torso leant forward.
    LeanForward,
    /// The torso leant back.
    LeanBack,
    /// Knees deep, torso upright.
    Crouch,
}

impl Action {
    /// Every action, in index order (`index`).
    pub const ALL: [Action; 12] = [
        Action::Stand,
        Action::Jab,
        Action::Upper,
        Action::Kick,
        Action::Protect,
        Action::Duck,
        Action::Jump,
        Action::StepForward,
        Action::StepBack,
        Action::LeanForward,
        Action::LeanBack,
        Action::Crouch,
    ];

    /// The name used in scenarios, replays and the page.
    pub fn name(self) -> &'static str {
        match self {
            Action::Stand => "stand",
            Action::Jab => "jab",
            Action::Upper => "upper",
            Action::Kick => "kick",
            Action::Protect => "protect",
            Action::Duck => "duck",
            Action::Jump => "jump",
            Action::StepForward => "step_forward",
            Action::StepBack => "step_back",
            Action::LeanForward => "lean_forward",
            Action::LeanBack => "lean_back",
            Action::Crouch => "crouch",
        }
    }

    /// The action called `name` (as `name` spells it), if any.
    pub fn from_name(name: &str) -> Option<Action> {
        Action::ALL.into_iter().find(|a| a.name() == name)
    }

    /// The timed attacks.
    pub fn is_strike(self) -> bool {
        matches!(self, Action::Jab | Action::Upper | Action::Kick)
    }

    /// The action's byte in snapshots: its place in `ALL`.
    pub fn index(self) -> u8 {
        self as u8
    }

    /// The action whose `index` is `i`, if any.
    pub fn from_index(i: u8) -> Option<Action> {
        Action::ALL.get(i as usize).copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_indices_round_trip() {
        for a in Action::ALL {
            assert_eq!(Action::from_name(a.name()), Some(a));
            assert_eq!(Action::from_index(a.index()), Some(a));
        }
        assert_eq!(Action::from_name("moonwalk"), None);
    }
}
