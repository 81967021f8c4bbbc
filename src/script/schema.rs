//! The script's fields: each one's key, where it sits in the def and the
//! range it must lie in, written once. The reader, the writer and the
//! extreme-values test all walk the def through `visit_def`.

use crate::character::{Action, FighterDef, JointTuning, Keys, PoseName, Track, JOINT_COUNT, JOINT_NAMES, MAX_NAME};
use crate::physics::MotorModel;

/// The most keys a track may have.
pub const MAX_KEYS: usize = 16;
/// The latest a track's key may come, s.
pub const MAX_KEY_TIME: f32 = 5.0;
/// The root's range in a key pose (the torso's lean from upright), degrees.
pub const ROOT_RANGE: (f32, f32) = (-60.0, 60.0);

/// One walk over a def's fields. A reader sets each field from the text
/// (leaving it as it is where the text is silent), a writer prints it.
pub trait Visitor {
    /// A number that must lie in `lo..=hi`.
    fn num(&mut self, key: &'static str, v: &mut f32, lo: f32, hi: f32);
    /// A whole number that must lie in `lo..=hi`.
    fn int(&mut self, key: &'static str, v: &mut u32, lo: u32, hi: u32);
    /// True or false.
    fn flag(&mut self, key: &'static str, v: &mut bool);
    /// Plain text of at most `max_chars` characters, no control characters.
    fn text(&mut self, key: &'static str, v: &mut String, max_chars: usize);
    /// Two colours, "#rrggbb".
    fn colours(&mut self, key: &'static str, v: &mut [u32; 2]);
    /// One of `names`, by index.
    fn choice(&mut self, key: &'static str, v: &mut usize, names: &[&'static str]);
    /// A key pose: twelve angles, degrees, each in its range.
    fn angles(&mut self, key: &'static str, v: &mut [f32; 12], ranges: &[(f32, f32); 12]);
    /// A track: 1 to `MAX_KEYS` [time, pose] pairs, times rising from above 0.
    fn keys(&mut self, key: &'static str, v: &mut Keys);
    /// A table of fields (`inline`: written on one line).
    fn table(&mut self, key: &'static str, inline: bool, body: &mut dyn FnMut(&mut dyn Visitor));
    /// A rule between fields of the current table: `ok`, or `message` at `key`.
    fn check(&mut self, key: &'static str, ok: bool, message: &str);
}

fn servo(v: &mut dyn Visitor, key: &'static str, m: &mut MotorModel) {
    let names = MotorModel::ALL.map(|m| m.name());
    let mut i = MotorModel::ALL.iter().position(|x| x == m).unwrap_or(0);
    v.choice(key, &mut i, &names);
    *m = MotorModel::ALL[i];
}

fn pose_name(v: &mut dyn Visitor, key: &'static str, p: &mut PoseName) {
    let names = PoseName::ALL.map(|p| p.name());
    let mut i = PoseName::ALL.iter().position(|x| x == p).unwrap_or(0);
    v.choice(key, &mut i, &names);
    *p = PoseName::ALL[i];
}

/// A link's (length, mass): `size` names the length (the head's is its diameter).
fn link(
    v: &mut dyn Visitor,
    key: &'static str,
    size: &'static str,
    lm: &mut (f32, f32),
    len: (f32, f32),
    mass: (f32, f32),
) {
    v.table(key, true, &mut |v| {
        v.num(size, &mut lm.0, len.0, len.1);
        v.num("mass", &mut lm.1, mass.0, mass.1);
    });
}

fn joint(v: &mut dyn Visitor, key: &'static str, j: &mut JointTuning) {
    v.table(key, true, &mut |v| {
        v.num("min", &mut j.limits_deg.0, -180.0, 0.0);
        v.num("max", &mut j.limits_deg.1, 0.0, 180.0);
        v.check("max", j.limits_deg.1 - j.limits_deg.0 >= 10.0, "a joint's range must span at least 10°");
        v.num("kp", &mut j.kp, 0.0, 5000.0);
        v.num("kd", &mut j.kd, 0.0, 400.0);
        v.num("max_torque", &mut j.max_torque, 0.0, 1500.0);
    });
}

fn track(v: &mut dyn Visitor, key: &'static str, t: &mut Track) {
    v.table(key, true, &mut |v| {
        v.keys("keys", &mut t.keys);
        v.flag("hold", &mut t.hold);
        pose_name(v, "peak", &mut t.peak);
    });
}

/// Walks every field of `d`, in the script's order.
pub fn visit_def(d: &mut FighterDef, v: &mut dyn Visitor) {
    v.text("name", &mut d.name, MAX_NAME);
    v.colours("colours", &mut d.colours);
    servo(v, "servo", &mut d.servo);

    let b = &mut d.body;
    v.table("body", false, &mut |v| {
        v.num("heel", &mut b.heel, 0.0, 0.1);
        v.num("ankle_height", &mut b.ankle_height, 0.02, 0.1);
        v.num("shoulder_drop", &mut b.shoulder_drop, 0.0, 0.12);
        link(v, "torso", "length", &mut b.torso, (0.3, 0.7), (5.0, 40.0));
        link(v, "head", "diameter", &mut b.head, (0.12, 0.3), (2.0, 15.0));
        link(v, "upper_arm", "length", &mut b.upper_arm, (0.15, 0.45), (0.5, 6.0));
        link(v, "forearm", "length", &mut b.forearm, (0.2, 0.6), (0.5, 5.0));
        link(v, "thigh", "length", &mut b.thigh, (0.3, 0.75), (3.0, 25.0));
        link(v, "shank", "length", &mut b.shank, (0.25, 0.6), (1.0, 10.0));
        link(v, "foot", "length", &mut b.foot, (0.07, 0.2), (0.3, 3.0));
        let r = &mut b.radii;
        v.table("radii", true, &mut |v| {
            v.num("torso", &mut r[0], 0.05, 0.16);
            v.num("upper_arm", &mut r[1], 0.02, 0.08);
            v.num("forearm", &mut r[2], 0.02, 0.08);
            v.num("thigh", &mut r[3], 0.03, 0.1);
            v.num("shank", &mut r[4], 0.025, 0.08);
            v.num("sole", &mut r[5], 0.015, 0.04);
        });
        let torso_core = b.torso.0 - 2.0 * b.radii[0];
        v.check("radii", torso_core >= 0.05, "the torso's radius leaves under 5 cm of its length straight");
    });
    let joints = &mut d.body.joints;
    v.table("joints", false, &mut |v| {
        for (j, name) in joints.iter_mut().zip(JOINT_NAMES) {
            joint(v, name, j);
        }
    });

    let t = &mut d.tuning;
    v.table("tuning", false, &mut |v| {
        v.num("level", &mut t.level, 0.02, 0.3);
        let b = &mut t.balance;
        v.table("balance", false, &mut |v| {
            v.num("com_gain", &mut b.com_gain, 0.0, 3.0);
            v.num("com_damping", &mut b.com_damping, 0.0, 1.0);
            v.num("friction_angle", &mut b.friction_angle, 0.1, 1.2);
            v.num("bearing_share", &mut b.bearing_share, 0.0, 1.0);
            v.num("knee_slack", &mut b.knee_slack, 0.9, 1.0);
            v.num("torso_gain", &mut b.torso_gain, 0.0, 2.0);
            v.num("torso_band", &mut b.torso_band, 0.0, 1.0);
            v.num("swing_torso_gain", &mut b.swing_torso_gain, 0.0, 3.0);
            v.num("swing_torso_band", &mut b.swing_torso_band, 0.0, 1.0);
            v.num("stumble_lean", &mut b.stumble_lean, 0.0, 2.0);
            v.num("stumble_speed", &mut b.stumble_speed, 0.0, 2.0);
        });
        let s = &mut t.slope_lean;
        v.table("slope_lean", false, &mut |v| {
            v.num("rate", &mut s.rate, 0.0, 5.0);
            v.num("band", &mut s.band, 0.0, 0.5);
            v.num("fade", &mut s.fade, 0.5, 1.0);
            v.num("still", &mut s.still, 0.0, 1.0);
            v.num("max", &mut s.max, 0.0, 0.4);
        });
        let s = &mut t.steps;
        v.table("steps", false, &mut |v| {
            v.num("lift", &mut s.lift, 0.0, 0.3);
            v.num("recovery_back_lift", &mut s.recovery_back_lift, 0.0, 0.3);
            v.num("recovery_time", &mut s.recovery_time, 0.1, 1.0);
            v.num("deliberate_time", &mut s.deliberate_time, 0.1, 1.0);
            v.num("unload_time", &mut s.unload_time, 0.0, 1.0);
            v.num("unload_max", &mut s.unload_max, 0.0, 3.0);
            v.num("unloaded_time", &mut s.unloaded_time, 0.0, 2.0);
            v.num("unloaded_back_time", &mut s.unloaded_back_time, 0.0, 2.0);
            v.num("length", &mut s.length, 0.0, 0.5);
            v.num("margin", &mut s.margin, -0.2, 0.2);
            v.num("max_step", &mut s.max_step, 0.1, 1.0);
            v.num("overshoot", &mut s.overshoot, 0.0, 0.3);
            v.num("guard_tolerance", &mut s.guard_tolerance, 0.0, 0.3);
            v.num("tidy_up", &mut s.tidy_up, 0.0, 0.5);
            v.num("tidy_reach", &mut s.tidy_reach, 0.0, 1.0);
            v.num("max_tidy_up", &mut s.max_tidy_up, 0.0, 1.0);
            v.num("still_enough", &mut s.still_enough, 0.0, 2.0);
            v.num("loaded_margin", &mut s.loaded_margin, 0.0, 0.5);
            v.num("capture_scale", &mut s.capture_scale, 1.0, 2.0);
            v.num("swing_reach", &mut s.swing_reach, 0.2, 2.0);
            v.num("max_slowdown", &mut s.max_slowdown, 1.0, 3.0);
            v.num("max_stance", &mut s.max_stance, 0.2, 2.0);
        });
        let k = &mut t.kick;
        v.table("kick", false, &mut |v| {
            v.num("lift", &mut k.lift, 0.0, 0.5);
            v.num("take_off_wait", &mut k.take_off_wait, 0.0, 0.5);
            v.num("lead", &mut k.lead, 0.0, 0.3);
            v.num("torso_gain", &mut k.torso_gain, 0.0, 3.0);
            v.num("righting", &mut k.righting, 0.0, 2.0);
            v.num("uphill", &mut k.uphill, 0.0, 0.5);
            v.num("slope_lean", &mut k.slope_lean, 0.0, 2.0);
            v.num("landing_time", &mut k.landing_time, 0.0, 1.0);
            v.num("thigh_lean", &mut k.thigh_lean, 0.0, 2.0);
        });
        let g = &mut t.get_up;
        v.table("get_up", false, &mut |v| {
            v.num("rest_speed", &mut g.rest_speed, 0.01, 2.0);
            v.int("rest_ticks", &mut g.rest_ticks, 1, 500);
            v.num("retry_after", &mut g.retry_after, 0.0, 5.0);
            v.num("settle", &mut g.settle, 0.0, 2.0);
            v.num("reach", &mut g.reach, 0.0, 1.0);
            v.num("lunge_reach", &mut g.lunge_reach, -0.5, 0.5);
            v.num("lunge_gain", &mut g.lunge_gain, 0.0, 0.1);
            v.num("lunge_wait", &mut g.lunge_wait, 0.0, 2.0);
            v.num("on_feet", &mut g.on_feet, 0.3, 1.0);
        });
        let a = &mut t.ankles;
        v.table("ankles", false, &mut |v| {
            v.num("swing_scale", &mut a.swing_scale, 0.0, 1.0);
            v.num("balancing_kp", &mut a.balancing_kp, 0.0, 2000.0);
            v.num("balancing_kd", &mut a.balancing_kd, 0.0, 200.0);
            servo(v, "balancing_servo", &mut a.balancing_model);
        });
        let c = &mut t.contact;
        v.table("contact", false, &mut |v| {
            v.num("touch_tolerance", &mut c.touch_tolerance, 0.0, 0.05);
            v.num("head_down_height", &mut c.head_down_height, 0.0, 1.2);
            v.num("spawn_clearance", &mut c.spawn_clearance, 0.0, 0.05);
        });
    });

    // A key pose's joints stay within the joints' limits (read above).
    let mut ranges = [ROOT_RANGE; 12];
    for j in 0..JOINT_COUNT {
        ranges[j + 1] = d.body.joints[j].limits_deg;
    }
    let poses = &mut d.moves.poses;
    v.table("poses", false, &mut |v| {
        for name in PoseName::ALL {
            v.angles(name.name(), poses.get_mut(name), &ranges);
        }
    });
    let m = &mut d.moves;
    v.table("moves", false, &mut |v| {
        v.num("jump_lift", &mut m.jump_lift, 0.0, MAX_KEY_TIME);
        v.num("kick_down", &mut m.kick_down, 0.0, MAX_KEY_TIME);
        for action in Action::ALL {
            track(v, action.name(), m.of_mut(action));
        }
        v.keys("brace", &mut m.brace);
        v.keys("unfold", &mut m.unfold);
        v.keys("rise_front", &mut m.rise_front);
        v.keys("rise_back", &mut m.rise_back);
    });
}
