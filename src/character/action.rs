//! What a fighter can be told to do: the seed's repertoire (§5) plus crouch.

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Action {
    Stand,
    Jab,
    Upper,
    Kick,
    Protect,
    Duck,
    Jump,
    StepForward,
    StepBack,
    LeanForward,
    LeanBack,
    Crouch,
}

impl Action {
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

    pub fn from_name(name: &str) -> Option<Action> {
        Action::ALL.into_iter().find(|a| a.name() == name)
    }

    /// The timed attacks.
    pub fn is_strike(self) -> bool {
        matches!(self, Action::Jab | Action::Upper | Action::Kick)
    }

    pub fn index(self) -> u8 {
        self as u8
    }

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
