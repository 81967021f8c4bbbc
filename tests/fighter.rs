//! The fighter's body and its standing behaviour.

use knockabout::arena::{Arena, Spawn};
use knockabout::character::{link, BodyPlan, Proportions};
use knockabout::physics::Terrain;

#[test]
fn default_fighter_weighs_sixty_kilograms_in_the_world() {
    let arena = Arena::new(Terrain::flat(5.0), &[Spawn::new(0.0, 1.0)]);
    let mass = arena.fighters()[0].total_mass(arena.world());
    assert!((mass - 60.0).abs() <= 1.0, "{mass} kg");
    assert_eq!(BodyPlan::new(&Proportions::default()).links.len(), 12);
}

fn stands_for(seconds: u32, facing: f32) {
    let mut arena = Arena::new(Terrain::flat(5.0), &[Spawn::new(0.3, facing)]);
    let start = arena.fighters()[0].center_of_mass(arena.world());
    let head_start = arena.world().body(arena.fighters()[0].body(link::HEAD)).position();
    let mut lowest_head = f32::MAX;
    for _ in 0..seconds * 100 {
        arena.step();
        let f = &arena.fighters()[0];
        assert!(!f.fallen(), "fell at step {}", arena.steps());
        lowest_head = lowest_head.min(arena.world().body(f.body(link::HEAD)).position().y);
    }
    let f = &arena.fighters()[0];
    let com = f.center_of_mass(arena.world());
    assert_eq!(f.falls(), 0);
    assert!((com.x - start.x).abs() < 0.05, "drifted {} m", com.x - start.x);
    assert!(lowest_head > head_start.y - 0.1, "sagged: head from {} down to {lowest_head}", head_start.y);
    assert!(f.center_of_mass_velocity(arena.world()).length() < 0.05, "still moving");
}

#[test]
fn fighter_holding_the_stand_pose_stands_ten_seconds() {
    stands_for(10, 1.0);
}

#[test]
fn mirrored_fighter_stands_too() {
    stands_for(10, -1.0);
}

#[test]
fn idle_noise_moves_the_arms_unless_switched_off() {
    let shoulder_travel = |idle: bool| {
        let spawn = Spawn { idle, ..Spawn::new(0.0, 1.0) };
        let mut arena = Arena::new(Terrain::flat(5.0), &[spawn]);
        let joint = arena.fighters()[0].joints()[1];
        let (mut lo, mut hi) = (f32::MAX, f32::MIN);
        for _ in 0..500 {
            arena.step();
            let a = arena.world().joint(joint).motor().target_angle;
            if arena.steps() > 100 {
                lo = lo.min(a);
                hi = hi.max(a);
            }
        }
        assert!(!arena.fighters()[0].fallen());
        (hi - lo).to_degrees()
    };
    assert!(shoulder_travel(true) > 1.0, "idle noise should move the guard");
    assert!(shoulder_travel(false) < 1e-3, "with idle off the guard target holds still");
}

#[test]
fn a_kinematic_fighter_follows_its_key_poses_and_ignores_shoves() {
    use knockabout::scenario::{Run, Scenario};
    let scenario = |controller: &str| {
        Scenario::parse(&format!(
            r#"{{"seconds": 3, "fighters": [{{"x": 0, "facing": 1, "controller": "{controller}"}}],
                 "events": [{{"t": 1.0, "fighter": 0, "push": {{"link": "torso", "impulse": [70, 0]}}}},
                            {{"t": 1.5, "fighter": 0, "action": "protect"}}]}}"#
        ))
        .unwrap()
    };
    let moved = |controller: &str| {
        let mut run = Run::new(scenario(controller));
        let hip = |run: &Run| {
            let f = &run.arena.fighters()[0];
            run.arena.world().joint(f.joints()[5]).anchor(run.arena.world().bodies())
        };
        let start = hip(&run);
        let report = run.finish();
        let end = hip(&run);
        (end.x - start.x, report.fighters[0].pose_error_deg)
    };
    let (kinematic_shift, kinematic_error) = moved("kinematic");
    let (physical_shift, _) = moved("stable_pd");
    assert!(kinematic_shift.abs() < 1e-3, "the kinematic body moved {kinematic_shift} m");
    assert!(kinematic_error < 0.01, "kinematic pose error {kinematic_error}°");
    assert!(physical_shift.abs() > 0.05, "the physical body should give way ({physical_shift} m)");
}

#[test]
fn on_the_joint_spring_the_guard_stands_still_on_a_steep_slope() {
    // Facing down −15° for 30 s. Under the stable PD (the
    // default) the uphill knee, loaded, keeps a ninth of its stiffness: it
    // sags 20–25° past its target and the torso leans 16–20° back (9°
    // with the slope lean, which also stopped it shuffling: 19 steps, now
    // none). The joint spring holds the guard.
    use knockabout::scenario::{Run, Scenario};
    let scenario = r#"{"seconds": 30, "terrain": {"kind": "slope", "degrees": -15},
                       "fighters": [{"x": 0, "facing": 1, "controller": "joint_spring"}]}"#;
    let mut run = Run::new(Scenario::parse(scenario).unwrap());
    let report = run.finish();
    let f = &report.fighters[0];
    let lean = (run.arena.fighters()[0].torso_angle(run.arena.world()).to_degrees() - 90.0).abs();
    assert!(!f.fallen && f.steps_taken == 0, "fell {} or stepped {} times", f.fallen, f.steps_taken);
    assert!(f.pose_error_deg < 2.0, "joints {}° off their targets", f.pose_error_deg);
    assert!(lean < 3.0, "torso {lean}° off upright");
}

#[test]
fn fighters_push_on_each_other_only_where_they_meet() {
    // In guard 0.9 m apart they do not touch; a jab then lands, pushing
    // with several N·s. From 3 m the jab meets nothing.
    let blows = |gap: f32| {
        let spawns = [Spawn::new(-0.5 * gap, 1.0), Spawn::new(0.5 * gap, -1.0)];
        let mut arena = Arena::new(Terrain::flat(10.0), &spawns);
        let mut impulse = [0.0; 2];
        for step in 0..200 {
            if step == 100 {
                arena.act(0, knockabout::character::Action::Jab);
            }
            arena.step();
            impulse[step / 100] += arena.contact_force(0, 1) * arena.world().config().dt;
            assert_eq!(arena.contact_force(0, 1), arena.contact_force(1, 0));
        }
        impulse
    };
    let ([before, jab], far) = (blows(0.9), blows(3.0));
    assert!(before == 0.0 && jab > 5.0, "in guard {before} N·s, the jab {jab} N·s");
    assert_eq!(far, [0.0; 2]);
}
