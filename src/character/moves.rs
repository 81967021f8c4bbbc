//! The fighter's key poses and moves as data: the poses it eases between
//! (`KeyPoses`, seed §5, Fig. 14-1/14-2) and the key-pose tracks of its
//! twelve actions and of getting up (`Moves`). `Moves::default()` is the
//! default fighter's. The fighter owns its moves next to its `Tuning` and
//! hands them to the controller and the get-up each tick; `poses` eases
//! along a track (`poses::sample`).
//!
//! Each pose is a joint-angle vector in degrees, in the order root, neck,
//! shoulder_l, elbow_l, shoulder_r, elbow_r, hip_l, knee_l, ankle_l, hip_r,
//! knee_r, ankle_r (the `_l` side is the near side: the lead arm and the
//! front leg). Angles are in the facing-forward frame, positive
//! counter-clockwise: a positive root leans back, a positive shoulder
//! raises the arm forward, a negative knee bends.

use crate::character::action::Action;

/// A key pose: root and eleven joint angles, degrees (see the module docs).
pub type KeyPose = [f32; 12];

/// The name of a key pose: which of `KeyPoses`' fields a track's key holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PoseName {
    /// `KeyPoses::stand`.
    Stand,
    /// `KeyPoses::jab`.
    Jab,
    /// `KeyPoses::upper`.
    Upper,
    /// `KeyPoses::kick`.
    Kick,
    /// `KeyPoses::protect`.
    Protect,
    /// `KeyPoses::duck`.
    Duck,
    /// `KeyPoses::jump_push`.
    JumpPush,
    /// `KeyPoses::jump`.
    Jump,
    /// `KeyPoses::step_forward`.
    StepForward,
    /// `KeyPoses::step_back`.
    StepBack,
    /// `KeyPoses::lean_forward`.
    LeanForward,
    /// `KeyPoses::lean_back`.
    LeanBack,
    /// `KeyPoses::crouch`.
    Crouch,
    /// `KeyPoses::brace`.
    Brace,
    /// `KeyPoses::hands_and_knees`.
    HandsAndKnees,
    /// `KeyPoses::sit_back`.
    SitBack,
    /// `KeyPoses::kneel`.
    Kneel,
    /// `KeyPoses::lunge`.
    Lunge,
    /// `KeyPoses::press`.
    Press,
    /// `KeyPoses::plow`.
    Plow,
    /// `KeyPoses::over`.
    Over,
    /// `KeyPoses::flat`.
    Flat,
    /// `KeyPoses::squat`.
    Squat,
}

impl PoseName {
    /// Every pose name, in `KeyPoses`' field order.
    pub const ALL: [PoseName; 23] = [
        PoseName::Stand,
        PoseName::Jab,
        PoseName::Upper,
        PoseName::Kick,
        PoseName::Protect,
        PoseName::Duck,
        PoseName::JumpPush,
        PoseName::Jump,
        PoseName::StepForward,
        PoseName::StepBack,
        PoseName::LeanForward,
        PoseName::LeanBack,
        PoseName::Crouch,
        PoseName::Brace,
        PoseName::HandsAndKnees,
        PoseName::SitBack,
        PoseName::Kneel,
        PoseName::Lunge,
        PoseName::Press,
        PoseName::Plow,
        PoseName::Over,
        PoseName::Flat,
        PoseName::Squat,
    ];

    /// The name as scripts write it: the `KeyPoses` field's.
    pub fn name(self) -> &'static str {
        match self {
            PoseName::Stand => "stand",
            PoseName::Jab => "jab",
            PoseName::Upper => "upper",
            PoseName::Kick => "kick",
            PoseName::Protect => "protect",
            PoseName::Duck => "duck",
            PoseName::JumpPush => "jump_push",
            PoseName::Jump => "jump",
            PoseName::StepForward => "step_forward",
            PoseName::StepBack => "step_back",
            PoseName::LeanForward => "lean_forward",
            PoseName::LeanBack => "lean_back",
            PoseName::Crouch => "crouch",
            PoseName::Brace => "brace",
            PoseName::HandsAndKnees => "hands_and_knees",
            PoseName::SitBack => "sit_back",
            PoseName::Kneel => "kneel",
            PoseName::Lunge => "lunge",
            PoseName::Press => "press",
            PoseName::Plow => "plow",
            PoseName::Over => "over",
            PoseName::Flat => "flat",
            PoseName::Squat => "squat",
        }
    }

    /// The key pose called `name` (as `name` spells it), if any.
    pub fn from_name(name: &str) -> Option<PoseName> {
        PoseName::ALL.into_iter().find(|p| p.name() == name)
    }
}

/// The key poses, degrees (see the module docs for the layout).
#[derive(Clone, Debug, PartialEq)]
pub struct KeyPoses {
    /// Guard: front foot ahead, rear foot behind, knees soft, fists at the
    /// chin. The leg angles put both soles at the same height (0.8885 m
    /// below the hip).
    pub stand: KeyPose,
    /// The lead arm straight out at shoulder height, the torso leaning into it.
    pub jab: KeyPose,
    /// The rear fist driven up past the chin, leaning back a little.
    pub upper: KeyPose,
    /// A front kick at the peak: lead thigh level, leg nearly straight, torso back.
    pub kick: KeyPose,
    /// Forearms up in front of the face, chin tucked.
    pub protect: KeyPose,
    /// Low and forward under a punch.
    pub duck: KeyPose,
    /// Legs driven straight for take-off, arms swung up.
    pub jump_push: KeyPose,
    /// Tucked in the air.
    pub jump: KeyPose,
    /// Stepping forward: the guard with the torso 5° forward.
    pub step_forward: KeyPose,
    /// Stepping back: the guard with the torso 6° forward, so that the rear
    /// hip has the range to reach back (leant back, it meets its 40°
    /// extension limit and the foot comes down short).
    pub step_back: KeyPose,
    /// The torso leant 22° forward, the head tipped back against it.
    pub lean_forward: KeyPose,
    /// The torso leant 16° back, the head tipped forward against it.
    pub lean_back: KeyPose,
    /// Knees deep, torso upright.
    pub crouch: KeyPose,
    /// Getting up (see `getup`). Braced while falling: arms out, legs drawn in.
    pub brace: KeyPose,
    /// Face down: hands under the shoulders, knees drawn under the hips.
    pub hands_and_knees: KeyPose,
    /// From hands and knees, the hips sat back towards the heels, the hands
    /// still down: the centre of mass goes behind the knees, so that the
    /// body rises onto them upright instead of tipping forward.
    pub sit_back: KeyPose,
    /// Pushed back upright onto the knees.
    pub kneel: KeyPose,
    /// One knee down, the front foot ahead, its shank reaching forward.
    pub lunge: KeyPose,
    /// Face up: palms pressed to the ground by the hips, knees drawn up.
    pub press: KeyPose,
    /// The legs swung over the head, the palms still pressing: the body
    /// rolls back onto its shoulders.
    pub plow: KeyPose,
    /// Over: the knees come down beside the head, face down.
    pub over: KeyPose,
    /// Face down, stretched out, arms forward: where the face-down rise starts.
    pub flat: KeyPose,
    /// Low over both feet, ready to stand.
    pub squat: KeyPose,
}

impl KeyPoses {
    /// The pose named `name`.
    pub fn get(&self, name: PoseName) -> &KeyPose {
        match name {
            PoseName::Stand => &self.stand,
            PoseName::Jab => &self.jab,
            PoseName::Upper => &self.upper,
            PoseName::Kick => &self.kick,
            PoseName::Protect => &self.protect,
            PoseName::Duck => &self.duck,
            PoseName::JumpPush => &self.jump_push,
            PoseName::Jump => &self.jump,
            PoseName::StepForward => &self.step_forward,
            PoseName::StepBack => &self.step_back,
            PoseName::LeanForward => &self.lean_forward,
            PoseName::LeanBack => &self.lean_back,
            PoseName::Crouch => &self.crouch,
            PoseName::Brace => &self.brace,
            PoseName::HandsAndKnees => &self.hands_and_knees,
            PoseName::SitBack => &self.sit_back,
            PoseName::Kneel => &self.kneel,
            PoseName::Lunge => &self.lunge,
            PoseName::Press => &self.press,
            PoseName::Plow => &self.plow,
            PoseName::Over => &self.over,
            PoseName::Flat => &self.flat,
            PoseName::Squat => &self.squat,
        }
    }

    /// The pose named `name`, to change.
    pub fn get_mut(&mut self, name: PoseName) -> &mut KeyPose {
        match name {
            PoseName::Stand => &mut self.stand,
            PoseName::Jab => &mut self.jab,
            PoseName::Upper => &mut self.upper,
            PoseName::Kick => &mut self.kick,
            PoseName::Protect => &mut self.protect,
            PoseName::Duck => &mut self.duck,
            PoseName::JumpPush => &mut self.jump_push,
            PoseName::Jump => &mut self.jump,
            PoseName::StepForward => &mut self.step_forward,
            PoseName::StepBack => &mut self.step_back,
            PoseName::LeanForward => &mut self.lean_forward,
            PoseName::LeanBack => &mut self.lean_back,
            PoseName::Crouch => &mut self.crouch,
            PoseName::Brace => &mut self.brace,
            PoseName::HandsAndKnees => &mut self.hands_and_knees,
            PoseName::SitBack => &mut self.sit_back,
            PoseName::Kneel => &mut self.kneel,
            PoseName::Lunge => &mut self.lunge,
            PoseName::Press => &mut self.press,
            PoseName::Plow => &mut self.plow,
            PoseName::Over => &mut self.over,
            PoseName::Flat => &mut self.flat,
            PoseName::Squat => &mut self.squat,
        }
    }
}

impl Default for KeyPoses {
    fn default() -> KeyPoses {
        KeyPoses {
            stand: [0.0, 5.0, 5.0, 135.0, 0.0, 140.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0],
            jab: [-12.0, 12.0, 102.0, 0.0, 0.0, 140.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0],
            upper: [6.0, 0.0, 5.0, 135.0, 150.0, 60.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0],
            kick: [14.0, -8.0, 20.0, 130.0, 10.0, 140.0, 100.0, -15.0, 0.0, -10.0, -8.0, 0.0],
            protect: [-4.0, 15.0, 60.0, 150.0, 50.0, 150.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0],
            duck: [-35.0, 30.0, 40.0, 130.0, 30.0, 135.0, 85.0, -70.0, 0.0, 45.0, -50.0, 0.0],
            jump_push: [0.0, 0.0, 80.0, 60.0, 70.0, 70.0, 5.0, 0.0, 0.0, -5.0, 0.0, 0.0],
            jump: [0.0, 0.0, 40.0, 110.0, 30.0, 120.0, 70.0, -90.0, 0.0, 40.0, -90.0, 0.0],
            step_forward: [-5.0, 8.0, 5.0, 135.0, 0.0, 140.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0],
            step_back: [-6.0, 3.0, 5.0, 135.0, 0.0, 140.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0],
            lean_forward: [-22.0, 18.0, 10.0, 135.0, 5.0, 140.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0],
            lean_back: [16.0, -10.0, 5.0, 135.0, 0.0, 140.0, 25.0, -25.0, 0.0, -14.3, -10.0, 0.0],
            crouch: [0.0, 5.0, 5.0, 135.0, 0.0, 140.0, 45.0, -55.0, 0.0, -20.0, -40.0, 0.0],
            brace: [0.0, 20.0, 70.0, 90.0, 70.0, 90.0, 40.0, -50.0, 0.0, 40.0, -50.0, 0.0],
            hands_and_knees: [0.0, 20.0, 90.0, 20.0, 90.0, 20.0, 100.0, -100.0, -30.0, 100.0, -100.0, -30.0],
            sit_back: [0.0, 20.0, 130.0, 0.0, 130.0, 0.0, 100.0, -140.0, -30.0, 100.0, -140.0, -30.0],
            kneel: [0.0, 0.0, 160.0, 0.0, 160.0, 0.0, 10.0, -100.0, -40.0, 10.0, -100.0, -40.0],
            lunge: [0.0, 0.0, 60.0, 90.0, 60.0, 90.0, 90.0, -80.0, -10.0, 0.0, -100.0, -40.0],
            press: [0.0, -40.0, -50.0, 0.0, -50.0, 0.0, 30.0, -60.0, 0.0, 30.0, -60.0, 0.0],
            plow: [0.0, -40.0, -60.0, 0.0, -60.0, 0.0, 120.0, -60.0, 0.0, 120.0, -60.0, 0.0],
            over: [0.0, -40.0, -60.0, 0.0, -60.0, 0.0, 120.0, -140.0, 0.0, 120.0, -140.0, 0.0],
            flat: [0.0, 20.0, 90.0, 90.0, 90.0, 90.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            squat: [0.0, 20.0, 110.0, 10.0, 110.0, 10.0, 110.0, -110.0, 40.0, 110.0, -110.0, 40.0],
        }
    }
}

/// A key-pose track: (time, pose) keys, s, after an implicit start at the
/// targets the move begins from, eased between keys (`poses::sample`).
pub type Keys = Vec<(f32, PoseName)>;

/// One action's move: its key-pose track, and whether the last key is held
/// (a hold) or the move ends there and the fighter goes back to its guard
/// (a timed move: a strike).
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    /// The keys, in time order.
    pub keys: Keys,
    /// The last key is held until another action begins.
    pub hold: bool,
    /// The pose the move is about: a strike's peak, a hold's pose (eval
    /// measures how near the body comes to it).
    pub peak: PoseName,
}

/// The fighter's key poses and moves.
#[derive(Clone, Debug, PartialEq)]
pub struct Moves {
    /// The poses the tracks' keys name.
    pub poses: KeyPoses,
    /// Back to the guard.
    pub stand: Track,
    /// A jab: out, held, back.
    pub jab: Track,
    /// An uppercut: dipped into the crouch first.
    pub upper: Track,
    /// A front kick: up, held, down. Its lead leg follows the track led by
    /// `Kick::lead` (`control`).
    pub kick: Track,
    /// The guard up.
    pub protect: Track,
    /// Ducked.
    pub duck: Track,
    /// Crouched.
    pub crouch: Track,
    /// Leant forward.
    pub lean_forward: Track,
    /// Leant back.
    pub lean_back: Track,
    /// A step forward's pose (the steps themselves are the controller's).
    pub step_forward: Track,
    /// A step back's pose.
    pub step_back: Track,
    /// A jump: crouched, pushed off, tucked.
    pub jump: Track,
    /// The jump's feet may leave the ground this long (s) into it: the
    /// time of its push key (`jump`).
    pub jump_lift: f32,
    /// The kick's lead foot follows the pose, off the ground, from
    /// `Kick::lift` until this long (s) into the kick.
    pub kick_down: f32,
    /// Bracing while falling: into the brace over 0.15 s.
    pub brace: Keys,
    /// Come to rest upside down (on the head and shoulders, the hips above
    /// them), stretching out over 0.3 s: straight, the body topples over.
    pub unfold: Keys,
    /// The rise from lying face down (`getup`'s `Lying::Front`). The track's
    /// `lunge` key is held while its front foot comes on short
    /// (`GettingUp::lunge_reach`).
    pub rise_front: Keys,
    /// The rise from lying face up. There is no way to the feet in a plane
    /// with these hips (flexion stops at 120°, so sitting up never brings
    /// the centre of mass over the feet): the body rolls back over its
    /// shoulders instead, comes down onto its hands and knees, and rises
    /// from there as from the front. It comes out of the roll still moving
    /// back over its knees, so it needs no sitting back and kneels upright
    /// sooner. The times are a narrow working point, found by search: move
    /// a key from the plough to hands and knees 0.05 s either way and the
    /// face-up rise fails.
    pub rise_back: Keys,
}

impl Moves {
    /// The move of `action`.
    pub fn of(&self, action: Action) -> &Track {
        match action {
            Action::Stand => &self.stand,
            Action::Jab => &self.jab,
            Action::Upper => &self.upper,
            Action::Kick => &self.kick,
            Action::Protect => &self.protect,
            Action::Duck => &self.duck,
            Action::Crouch => &self.crouch,
            Action::LeanForward => &self.lean_forward,
            Action::LeanBack => &self.lean_back,
            Action::StepForward => &self.step_forward,
            Action::StepBack => &self.step_back,
            Action::Jump => &self.jump,
        }
    }

    /// The move of `action`, to change.
    pub fn of_mut(&mut self, action: Action) -> &mut Track {
        match action {
            Action::Stand => &mut self.stand,
            Action::Jab => &mut self.jab,
            Action::Upper => &mut self.upper,
            Action::Kick => &mut self.kick,
            Action::Protect => &mut self.protect,
            Action::Duck => &mut self.duck,
            Action::Crouch => &mut self.crouch,
            Action::LeanForward => &mut self.lean_forward,
            Action::LeanBack => &mut self.lean_back,
            Action::StepForward => &mut self.step_forward,
            Action::StepBack => &mut self.step_back,
            Action::Jump => &mut self.jump,
        }
    }

    /// The pose an action is about: its move's `Track::peak`.
    pub fn key_pose(&self, action: Action) -> &KeyPose {
        self.poses.get(self.of(action).peak)
    }
}

impl Default for Moves {
    fn default() -> Moves {
        use PoseName::*;
        // Transition time into a held pose, s.
        const EASE_IN: f32 = 0.15;
        // The jump's push key, s (`Moves::jump_lift`).
        const JUMP_LIFT: f32 = 0.3;
        let hold = |pose| Track { keys: vec![(EASE_IN, pose)], hold: true, peak: pose };
        let timed = |keys: &[(f32, PoseName)], peak| Track { keys: keys.to_vec(), hold: false, peak };
        Moves {
            poses: KeyPoses::default(),
            stand: hold(Stand),
            jab: timed(&[(0.12, Jab), (0.22, Jab), (0.38, Stand)], Jab),
            upper: timed(&[(0.08, Crouch), (0.2, Upper), (0.28, Upper), (0.46, Stand)], Upper),
            kick: timed(&[(0.13, Kick), (0.27, Kick), (0.49, Stand)], Kick),
            protect: hold(Protect),
            duck: hold(Duck),
            crouch: hold(Crouch),
            lean_forward: hold(LeanForward),
            lean_back: hold(LeanBack),
            step_forward: hold(StepForward),
            step_back: hold(StepBack),
            jump: Track { keys: vec![(0.2, Crouch), (JUMP_LIFT, JumpPush), (0.45, Jump)], hold: true, peak: Jump },
            jump_lift: JUMP_LIFT,
            kick_down: 0.39,
            brace: vec![(0.15, Brace)],
            unfold: vec![(0.3, Flat)],
            rise_front: vec![(0.35, HandsAndKnees), (0.6, SitBack), (1.0, Kneel), (1.5, Lunge), (2.1, Squat)],
            rise_back: vec![
                (0.3, Press),
                (0.65, Plow),
                (0.95, Over),
                (1.15, Over),
                (1.45, Flat),
                (1.7, HandsAndKnees),
                (2.1, Kneel),
                (2.45, Lunge),
                (2.9, Squat),
            ],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jump_lift_is_the_jump_push_key() {
        let m = Moves::default();
        assert!(m.jump.keys.contains(&(m.jump_lift, PoseName::JumpPush)));
    }

    #[test]
    fn tracks_keys_are_in_time_order() {
        let m = Moves::default();
        let actions = Action::ALL.iter().map(|&a| &m.of(a).keys);
        for keys in actions.chain([&m.brace, &m.unfold, &m.rise_front, &m.rise_back]) {
            assert!(keys.windows(2).all(|w| w[0].0 <= w[1].0), "{keys:?}");
        }
    }
}
