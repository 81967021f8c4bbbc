//! The fighter's body as data: twelve links, eleven joints, their sizes,
//! masses, limits, gains and strengths. A different body (short, heavy,
//! thin) is a different `Proportions`, not different code.
//!
//! ## The default 60 kg body, reconciled from the seed (Fig. 4-3, Table 1)
//!
//! | link            | length mm | mass g | source / reconciliation                                   |
//! |-----------------|-----------|--------|-----------------------------------------------------------|
//! | torso ("body")  | 470       | 15710  | Fig. 4-3 table                                            |
//! | head            | 190       | 7910   | Fig. 4-3 table (the M/L vectors pair 7910 g with 470 mm: a typo) |
//! | upper arm (×2)  | 300       | 2180   | Fig. 4-3 table and vectors agree                          |
//! | forearm+hand (×2)| 430      | 1830   | Fig. 4-3 table and vectors agree                          |
//! | thigh (×2)      | 550       | 10050  | table labels say 390 mm; the vectors pair 10050 g with 550 mm and Table 1 makes the thigh the heavier leg segment (10.9 % vs 4.7 %): lengths swapped back |
//! | shank (×2)      | 390       | 3510   | see thigh                                                 |
//! | foot (×2)       | 125       | 1110   | 125 mm read as ankle-to-toe; a 50 mm heel behind the ankle gives a 175 mm sole |
//!
//! Total 60.98 kg. Table 1's second column (head 8 %, body 28 %, …) sums
//! past 100 % and is not used; its first column (Dempster) agrees with the
//! Fig. 4-3 masses to within the seed's own rounding for arms and feet.
//! Radii are not in the seed: they are chosen for a side-view silhouette.

use crate::math::{Vec2, PI};
use crate::physics::Shape;

/// Links in a body.
pub const LINK_COUNT: usize = 12;
/// Joints in a body.
pub const JOINT_COUNT: usize = 11;

/// Links in body order; joint `j` connects link `JOINT_PARENT[j]` to link `j + 1`.
pub const LINK_NAMES: [&str; LINK_COUNT] = [
    "torso",
    "head",
    "upper_arm_l",
    "forearm_l",
    "upper_arm_r",
    "forearm_r",
    "thigh_l",
    "shank_l",
    "foot_l",
    "thigh_r",
    "shank_r",
    "foot_r",
];

/// Joints in order; joint `j` joins link `j + 1` to its parent (`JOINT_PARENT`).
pub const JOINT_NAMES: [&str; JOINT_COUNT] = [
    "neck",
    "shoulder_l",
    "elbow_l",
    "shoulder_r",
    "elbow_r",
    "hip_l",
    "knee_l",
    "ankle_l",
    "hip_r",
    "knee_r",
    "ankle_r",
];

/// Each joint's parent link; the child of joint `j` is link `j + 1`.
pub const JOINT_PARENT: [usize; JOINT_COUNT] = [0, 0, 2, 0, 4, 0, 6, 7, 0, 9, 10];

/// Link indices by name, into `LINK_NAMES` and per-link arrays (the links
/// the code names; `_l` is the near side: the lead arm and the front leg).
pub mod link {
    /// The torso, the root of the chain.
    pub const TORSO: usize = 0;
    /// The head.
    pub const HEAD: usize = 1;
    /// The lead upper arm.
    pub const UPPER_ARM_L: usize = 2;
    /// The lead forearm, hand included (the jab's).
    pub const FOREARM_L: usize = 3;
    /// The rear upper arm.
    pub const UPPER_ARM_R: usize = 4;
    /// The rear forearm, hand included (the uppercut's).
    pub const FOREARM_R: usize = 5;
    /// The front leg's thigh.
    pub const THIGH_L: usize = 6;
    /// The front leg's shank.
    pub const SHANK_L: usize = 7;
    /// The front foot.
    pub const FOOT_L: usize = 8;
    /// The rear leg's thigh.
    pub const THIGH_R: usize = 9;
    /// The rear leg's shank.
    pub const SHANK_R: usize = 10;
    /// The rear foot.
    pub const FOOT_R: usize = 11;
}

/// Joint indices by name, into `JOINT_NAMES`, per-joint arrays and
/// `Pose::joints` (`_l` is the near side: the lead arm and the front leg).
pub mod joint {
    /// Torso to head.
    pub const NECK: usize = 0;
    /// Torso to the lead upper arm.
    pub const SHOULDER_L: usize = 1;
    /// Lead upper arm to forearm.
    pub const ELBOW_L: usize = 2;
    /// Torso to the rear upper arm.
    pub const SHOULDER_R: usize = 3;
    /// Rear upper arm to forearm.
    pub const ELBOW_R: usize = 4;
    /// Torso to the front thigh.
    pub const HIP_L: usize = 5;
    /// Front thigh to shank.
    pub const KNEE_L: usize = 6;
    /// Front shank to foot.
    pub const ANKLE_L: usize = 7;
    /// Torso to the rear thigh.
    pub const HIP_R: usize = 8;
    /// Rear thigh to shank.
    pub const KNEE_R: usize = 9;
    /// Rear shank to foot.
    pub const ANKLE_R: usize = 10;
    /// Each leg's hip, knee and ankle: the front (`_l`) leg, then the rear.
    pub const LEGS: [[usize; 3]; 2] = [[HIP_L, KNEE_L, ANKLE_L], [HIP_R, KNEE_R, ANKLE_R]];
}

/// The index of the link called `name` in `LINK_NAMES`, if any.
pub fn link_index(name: &str) -> Option<usize> {
    LINK_NAMES.iter().position(|&n| n == name)
}

/// The constants that make a body. Lengths in metres, masses in kilograms.
#[derive(Clone, Debug, PartialEq)]
pub struct Proportions {
    /// The torso's (length, mass): neck to hip, m; kg.
    pub torso: (f32, f32),
    /// The head's (diameter, mass): m; kg.
    pub head: (f32, f32),
    /// Each upper arm's (length, mass), shoulder to elbow: m; kg.
    pub upper_arm: (f32, f32),
    /// Each forearm's (length, mass), hand included, from the elbow: m; kg.
    pub forearm: (f32, f32),
    /// Each thigh's (length, mass), hip to knee: m; kg.
    pub thigh: (f32, f32),
    /// Each shank's (length, mass), knee to ankle: m; kg.
    pub shank: (f32, f32),
    /// Each foot's (length, mass): ankle to toe, m; kg.
    pub foot: (f32, f32),
    /// How far the sole reaches behind the ankle, m.
    pub heel: f32,
    /// Height of the ankle joint above the sole's axis, m.
    pub ankle_height: f32,
    /// Capsule radii, m: torso, upper arm, forearm, thigh, shank, sole.
    pub radii: [f32; 6],
    /// The shoulders sit this far below the neck, m.
    pub shoulder_drop: f32,
    /// Each joint's limits, gains and strength, in joint order (`JOINT_NAMES`).
    pub joints: [JointTuning; JOINT_COUNT],
}

/// Per-joint limits (degrees, in the facing-forward frame; positive turns
/// the child counter-clockwise when the fighter faces +x), PD gains and
/// strength.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointTuning {
    /// The joint's range (lowest, highest), degrees from its rest angle.
    pub limits_deg: (f32, f32),
    /// N·m per radian.
    pub kp: f32,
    /// N·m per radian per second.
    pub kd: f32,
    /// N·m.
    pub max_torque: f32,
}

const fn tune(lo: f32, hi: f32, kp: f32, kd: f32, max_torque: f32) -> JointTuning {
    JointTuning { limits_deg: (lo, hi), kp, kd, max_torque }
}

impl Default for Proportions {
    /// The seed's 60 kg fighter (see the table above). Gains are stiff and
    /// over-damped, as the seed recommends; strengths follow human joint
    /// torque capacity roughly (hips and knees strongest).
    fn default() -> Proportions {
        Proportions {
            torso: (0.47, 15.71),
            head: (0.19, 7.91),
            upper_arm: (0.30, 2.18),
            forearm: (0.43, 1.83),
            thigh: (0.55, 10.05),
            shank: (0.39, 3.51),
            foot: (0.125, 1.11),
            heel: 0.05,
            ankle_height: 0.05,
            radii: [0.11, 0.045, 0.04, 0.065, 0.05, 0.025],
            shoulder_drop: 0.04,
            joints: [
                tune(-40.0, 40.0, 600.0, 40.0, 120.0),    // neck
                tune(-60.0, 180.0, 800.0, 40.0, 200.0),   // shoulder_l
                tune(0.0, 150.0, 300.0, 15.0, 120.0),     // elbow_l
                tune(-60.0, 180.0, 800.0, 40.0, 200.0),   // shoulder_r
                tune(0.0, 150.0, 300.0, 15.0, 120.0),     // elbow_r
                tune(-40.0, 120.0, 1500.0, 120.0, 500.0), // hip_l
                tune(-150.0, 0.0, 1500.0, 120.0, 500.0),  // knee_l
                tune(-45.0, 45.0, 400.0, 20.0, 150.0),    // ankle_l
                tune(-40.0, 120.0, 1500.0, 120.0, 500.0), // hip_r
                tune(-150.0, 0.0, 1500.0, 120.0, 500.0),  // knee_r
                tune(-45.0, 45.0, 400.0, 20.0, 150.0),    // ankle_r
            ],
        }
    }
}

/// One link as built: its name, mass, collision shape and where its joint
/// to the parent sits.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkSpec {
    /// As in `LINK_NAMES`.
    pub name: &'static str,
    /// kg.
    pub mass: f32,
    /// The collision shape, centred on the link's frame (m).
    pub shape: Shape,
    /// Where the joint to the parent sits, in this link's frame, m.
    pub joint_anchor: Vec2,
}

/// One joint as built: the links it joins, where it sits on the parent,
/// its rest angle and its tuning.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    /// As in `JOINT_NAMES`.
    pub name: &'static str,
    /// The parent link's index (`JOINT_PARENT`).
    pub parent: usize,
    /// The child link's index: `j + 1` for joint `j`.
    pub child: usize,
    /// Where the joint sits in the parent's frame, m.
    pub parent_anchor: Vec2,
    /// Child angle − parent angle with every joint at zero, rad: standing
    /// straight, arms hanging, feet flat.
    pub rest_angle: f32,
    /// Limits, gains and strength (from `Proportions::joints`).
    pub tuning: JointTuning,
}

/// The body, ready to build: each link's frame has its origin at the centre
/// of mass and its x axis along the limb, from the parent joint outwards.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyPlan {
    /// Every link, in body order (`LINK_NAMES`).
    pub links: Vec<LinkSpec>,
    /// Every joint, in joint order (`JOINT_NAMES`).
    pub joints: Vec<JointSpec>,
}

impl BodyPlan {
    /// The body `p` describes: capsules for the torso, limbs and soles, a
    /// circle for the head, and the joints between them.
    pub fn new(p: &Proportions) -> BodyPlan {
        let [r_torso, r_upper, r_fore, r_thigh, r_shank, r_sole] = p.radii;
        let capsule = |len: f32, radius: f32| Shape::Capsule { half_length: 0.5 * len, radius };
        let limb = |name, (len, mass): (f32, f32), radius| LinkSpec {
            name,
            mass,
            shape: capsule(len, radius),
            joint_anchor: Vec2::new(-0.5 * len, 0.0),
        };
        let (foot_len, foot_mass) = p.foot;
        let sole = foot_len + p.heel;
        let foot = |name| LinkSpec {
            name,
            mass: foot_mass,
            shape: capsule(sole, r_sole),
            // The sole's centre lies ahead of the ankle by (toe − heel)/2.
            joint_anchor: Vec2::new(-(0.5 * sole - p.heel), p.ankle_height),
        };
        let head = LinkSpec {
            name: "head",
            mass: p.head.1,
            shape: Shape::Circle { radius: 0.5 * p.head.0 },
            joint_anchor: Vec2::new(-0.5 * p.head.0, 0.0),
        };
        // The torso's rounded ends stop at the hip and neck, leaving the head
        // and the hips clear of it.
        let torso = LinkSpec { shape: capsule(p.torso.0 - 2.0 * r_torso, r_torso), ..limb("torso", p.torso, r_torso) };
        let links = vec![
            torso,
            head,
            limb("upper_arm_l", p.upper_arm, r_upper),
            limb("forearm_l", p.forearm, r_fore),
            limb("upper_arm_r", p.upper_arm, r_upper),
            limb("forearm_r", p.forearm, r_fore),
            limb("thigh_l", p.thigh, r_thigh),
            limb("shank_l", p.shank, r_shank),
            foot("foot_l"),
            limb("thigh_r", p.thigh, r_thigh),
            limb("shank_r", p.shank, r_shank),
            foot("foot_r"),
        ];
        let half = |(len, _): (f32, f32)| 0.5 * len;
        let neck = Vec2::new(half(p.torso), 0.0);
        let shoulder = Vec2::new(half(p.torso) - p.shoulder_drop, 0.0);
        let hip = Vec2::new(-half(p.torso), 0.0);
        let elbow = Vec2::new(half(p.upper_arm), 0.0);
        let knee = Vec2::new(half(p.thigh), 0.0);
        let ankle = Vec2::new(half(p.shank), 0.0);
        // (parent anchor, rest angle): limbs hang opposite the torso's axis,
        // feet turn forward from the shank.
        let placement = [
            (neck, 0.0),
            (shoulder, -PI),
            (elbow, 0.0),
            (shoulder, -PI),
            (elbow, 0.0),
            (hip, -PI),
            (knee, 0.0),
            (ankle, 0.5 * PI),
            (hip, -PI),
            (knee, 0.0),
            (ankle, 0.5 * PI),
        ];
        let joints = (0..JOINT_COUNT)
            .map(|j| JointSpec {
                name: JOINT_NAMES[j],
                parent: JOINT_PARENT[j],
                child: j + 1,
                parent_anchor: placement[j].0,
                rest_angle: placement[j].1,
                tuning: p.joints[j],
            })
            .collect();
        BodyPlan { links, joints }
    }

    /// The links' masses summed, kg.
    pub fn total_mass(&self) -> f32 {
        self.links.iter().map(|l| l.mass).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_named_indices_name_what_the_tables_hold() {
        use joint::*;
        let joints = [NECK, SHOULDER_L, ELBOW_L, SHOULDER_R, ELBOW_R, HIP_L, KNEE_L, ANKLE_L, HIP_R, KNEE_R, ANKLE_R];
        for (name, j) in JOINT_NAMES.iter().zip(joints) {
            assert_eq!(JOINT_NAMES[j], *name);
        }
        for (leg, side) in LEGS.iter().zip(["l", "r"]) {
            let names = leg.map(|j| JOINT_NAMES[j]);
            assert_eq!(
                names,
                [format!("hip_{side}"), format!("knee_{side}"), format!("ankle_{side}")].map(|s| s.leak() as &str)
            );
        }
        let links = [
            link::TORSO,
            link::HEAD,
            link::UPPER_ARM_L,
            link::FOREARM_L,
            link::UPPER_ARM_R,
            link::FOREARM_R,
            link::THIGH_L,
            link::SHANK_L,
            link::FOOT_L,
            link::THIGH_R,
            link::SHANK_R,
            link::FOOT_R,
        ];
        let names = [
            "torso",
            "head",
            "upper_arm_l",
            "forearm_l",
            "upper_arm_r",
            "forearm_r",
            "thigh_l",
            "shank_l",
            "foot_l",
            "thigh_r",
            "shank_r",
            "foot_r",
        ];
        for (l, name) in links.into_iter().zip(names) {
            assert_eq!(LINK_NAMES[l], name);
        }
    }

    #[test]
    fn default_body_weighs_sixty_kilograms() {
        let plan = BodyPlan::new(&Proportions::default());
        assert!((plan.total_mass() - 60.0).abs() <= 1.0, "{}", plan.total_mass());
        assert_eq!(plan.links.len(), LINK_COUNT);
        assert_eq!(plan.joints.len(), JOINT_COUNT);
    }

    #[test]
    fn every_joint_names_an_earlier_parent() {
        for (j, &p) in JOINT_PARENT.iter().enumerate() {
            assert!(p < j + 1, "joint {j}");
        }
        assert_eq!(link_index("shank_r"), Some(10));
        assert_eq!(link_index("tail"), None);
    }
}
