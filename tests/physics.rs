//! Physical behaviour of the engine alone: resting contact, energy,
//! joint drift, collision filtering.

use knockabout::character::{BodyPlan, Drive, Fighter, FighterDef, Proportions};
use knockabout::math::Vec2;
use knockabout::physics::{
    BodyDef, BodyId, JointDef, JointId, JointMotor, MotorModel, Shape, Terrain, World, WorldConfig,
};
use knockabout::rng::Rng;

fn flat_world() -> World {
    World::new(WorldConfig::default(), Terrain::flat(20.0))
}

/// Lowest point of a body's shape, world y.
fn lowest_point(world: &World, id: BodyId) -> f32 {
    let b = world.body(id);
    b.shape().aabb(b.transform()).min.y
}

fn settles(shape: Shape, angle: f32) {
    let mut world = flat_world();
    let id = world.add_body(&BodyDef::new(shape, 2.0, Vec2::new(0.0, 1.0), angle));
    let mut deepest = f32::MAX;
    for _ in 0..300 {
        world.step();
        deepest = deepest.min(lowest_point(&world, id));
    }
    assert!(deepest > -0.01, "{shape:?} sank {deepest} m into the ground");
    let rest = world.body(id).position();
    let mut wander: f32 = 0.0;
    for _ in 0..100 {
        world.step();
        wander = wander.max((world.body(id).position() - rest).length());
    }
    let b = world.body(id);
    assert!(wander < 1e-3, "{shape:?} jitters: moved {wander} m at rest");
    assert!(b.velocity().length() < 1e-2 && b.angular_velocity().abs() < 1e-1, "{shape:?} still moving");
    assert!(lowest_point(&world, id).abs() < 0.01, "{shape:?} rests at {}", lowest_point(&world, id));
}

#[test]
fn dropped_capsule_comes_to_rest_on_the_ground() {
    settles(Shape::Capsule { half_length: 0.2, radius: 0.05 }, 0.3);
}

#[test]
fn dropped_box_comes_to_rest_on_the_ground() {
    settles(Shape::Box { half_extents: Vec2::new(0.2, 0.1) }, 0.4);
}

#[test]
fn dropped_circle_comes_to_rest_on_the_ground() {
    settles(Shape::Circle { radius: 0.1 }, 0.0);
}

#[test]
fn capsule_comes_to_rest_on_a_box_and_the_contacts_carry_the_weight() {
    let mut world = flat_world();
    let base =
        world.add_body(&BodyDef::new(Shape::Box { half_extents: Vec2::new(0.4, 0.2) }, 20.0, Vec2::new(0.0, 0.2), 0.0));
    let cap = world.add_body(&BodyDef::new(
        Shape::Capsule { half_length: 0.15, radius: 0.05 },
        1.0,
        Vec2::new(0.0, 0.8),
        0.2,
    ));
    for _ in 0..400 {
        world.step();
    }
    let top_of_box = world.body(base).position().y + 0.2;
    let gap = lowest_point(&world, cap) - top_of_box;
    assert!(gap.abs() < 0.01, "capsule rests {gap} m off the box top");
    assert!(world.body(cap).velocity().length() < 1e-2);
    // The box's contact with the 1 kg capsule pushes with 1 g, the
    // ground's with the 20 kg box with 21 g.
    let between = |a: BodyId, b: BodyId| {
        world.contact_forces().filter(|&(x, y, _)| (x, y) == (a, b) || (x, y) == (b, a)).map(|(.., f)| f).sum::<f32>()
    };
    let g = 9.81;
    let (on_box, on_ground) = (between(base, cap), between(World::GROUND, base));
    assert!((on_box - g).abs() < 0.02 * g, "the box bears {on_box} N of the capsule's {g}");
    assert!((on_ground - 21.0 * g).abs() < 0.02 * 21.0 * g, "the ground bears {on_ground} N of {}", 21.0 * g);
}

/// A chain of `n` capsules hanging from a static anchor by revolute joints.
fn chain(world: &mut World, n: usize, start_angle: f32) -> Vec<BodyId> {
    let anchor = world.add_body(&BodyDef::new(Shape::Circle { radius: 0.01 }, 0.0, Vec2::new(0.0, 3.0), 0.0));
    let (half, mut parent, mut tip) = (0.15, anchor, Vec2::new(0.0, 3.0));
    let dir = Vec2::new(knockabout::math::cos(start_angle), knockabout::math::sin(start_angle));
    let mut ids = Vec::new();
    for i in 0..n {
        let center = tip + half * dir;
        let id =
            world.add_body(&BodyDef::new(Shape::Capsule { half_length: half, radius: 0.03 }, 1.0, center, start_angle));
        world.add_joint(JointDef {
            body_a: parent,
            body_b: id,
            local_anchor_a: if i == 0 { Vec2::ZERO } else { Vec2::new(half, 0.0) },
            local_anchor_b: Vec2::new(-half, 0.0),
            reference_angle: if i == 0 { start_angle } else { 0.0 },
            limits: None,
        });
        ids.push(id);
        parent = id;
        tip += 2.0 * half * dir;
    }
    ids
}

fn energy(world: &World, ids: &[BodyId]) -> f32 {
    ids.iter()
        .map(|&id| {
            let b = world.body(id);
            b.kinetic_energy() + b.mass() * 9.81 * b.position().y
        })
        .sum()
}

#[test]
fn undriven_pendulum_chain_does_not_gain_energy_in_a_minute() {
    let mut world = flat_world();
    let ids = chain(&mut world, 4, 0.0); // released horizontal: a violent swing
    let e0 = energy(&world, &ids);
    let mut highest = e0;
    for _ in 0..6000 {
        world.step();
        highest = highest.max(energy(&world, &ids));
    }
    // Drop from horizontal releases ~2·m·g·L per link; 1 % of the total swing energy.
    let scale = ids.len() as f32 * 9.81 * 1.2;
    assert!(highest - e0 < 0.01 * scale, "energy grew from {e0} to {highest}");
    let e_end = energy(&world, &ids);
    assert!(e_end < e0, "a real pendulum loses energy: {e0} → {e_end}");
}

#[test]
fn joints_hold_together_under_violent_motion() {
    for model in [MotorModel::StablePd, MotorModel::JointSpring] {
        thrown_about(model);
    }
}

fn thrown_about(model: MotorModel) {
    // A fighter thrown about: every 0.2 s each servo slams to a random
    // target at full strength and a random limb takes a kick of up to
    // 40 N·s (a forearm leaves at 20 m/s); it tumbles onto the ground.
    let mut world = flat_world();
    let def = std::sync::Arc::new(FighterDef::default().with_servo(model));
    let fighter = Fighter::spawn(&mut world, def, 0.0, 1.0, 1, Drive::Servos, None);
    let plan = BodyPlan::new(&Proportions::default());
    let mut rng = Rng::new(11);
    let (mut worst, mut fastest): (f32, f32) = (0.0, 0.0);
    for step in 0..1000 {
        if step % 20 == 0 {
            for (j, spec) in plan.joints.iter().enumerate() {
                let (lo, hi) = spec.tuning.limits_deg;
                let motor = JointMotor {
                    target_angle: rng.range(lo, hi).to_radians(),
                    kp: spec.tuning.kp,
                    kd: spec.tuning.kd,
                    max_torque: spec.tuning.max_torque,
                    model,
                };
                world.set_motor(JointId(j as u32), motor);
            }
            let id = fighter.body((rng.next_u64() % 12) as usize);
            let p = world.body(id).position();
            world.apply_impulse(id, Vec2::new(rng.range(-40.0, 40.0), rng.range(-40.0, 40.0)), p);
        }
        world.step();
        for j in world.joints() {
            worst = worst.max(j.separation(world.bodies()));
        }
        for &id in fighter.bodies() {
            fastest = fastest.max(world.body(id).velocity().length());
        }
    }
    assert!(fastest > 10.0, "{model:?}: the motion must actually be violent ({fastest} m/s)");
    assert!(worst < 1e-3, "{model:?}: joint drift reached {worst} m");
}

/// A light link (1 kg, 0.3 m long) at `angle`, spinning at `spin` rad/s,
/// pinned to a static anchor at `pin` (in the link's frame: zero is its
/// centre), under `gravity`.
fn pinned_link(
    gravity: Vec2,
    pin: Vec2,
    angle: f32,
    spin: f32,
    limits: Option<(f32, f32)>,
) -> (World, BodyId, JointId) {
    let mut world = World::new(WorldConfig { gravity, ..WorldConfig::default() }, Terrain::flat(5.0));
    let anchor = world.add_body(&BodyDef::new(Shape::Circle { radius: 0.01 }, 0.0, Vec2::new(0.0, 2.0), 0.0));
    let mut def =
        BodyDef::new(Shape::Capsule { half_length: 0.15, radius: 0.03 }, 1.0, Vec2::new(0.0, 2.0) - pin, angle);
    def.angular_velocity = spin;
    let link = world.add_body(&def);
    let joint = world.add_joint(JointDef {
        body_a: anchor,
        body_b: link,
        local_anchor_a: Vec2::ZERO,
        local_anchor_b: pin,
        reference_angle: 0.0,
        limits,
    });
    (world, link, joint)
}

#[test]
fn implicit_servos_are_stable_where_explicit_explodes() {
    // A link pinned at its centre on a stiff, strongly damped servo:
    // kd·h/I ≫ 2, past the explicit law's stability limit.
    let run = |model| {
        let (mut world, link, joint) = pinned_link(Vec2::ZERO, Vec2::ZERO, 0.0, 0.0, None);
        world.set_motor(joint, JointMotor { target_angle: 1.0, kp: 3000.0, kd: 200.0, max_torque: 1e4, model });
        let mut fastest: f32 = 0.0;
        for _ in 0..200 {
            world.step();
            fastest = fastest.max(world.body(link).angular_velocity().abs());
        }
        (fastest, world.joint(joint).angle(world.bodies()))
    };
    let (explicit_speed, _) = run(MotorModel::ExplicitPd);
    assert!(explicit_speed > 50.0, "explicit PD should blow up here ({explicit_speed} rad/s)");
    for model in [MotorModel::StablePd, MotorModel::JointSpring] {
        let (speed, angle) = run(model);
        assert!(speed < 20.0, "{model:?} spun at {speed} rad/s");
        assert!((angle - 1.0).abs() < 0.02, "{model:?} settled at {angle}");
    }
}

#[test]
fn the_joint_spring_holds_a_load_with_its_full_stiffness() {
    // A link held level by its end against gravity: the load, m·g·r =
    // 1.47 N·m, should sag the servo by load / kp. The stable
    // PD divides its torque by 1 + h·k·(kd + h·kp) (about 4 here): it
    // sags 3.5 times as far. The spring, solved with gravity acting, meets
    // the load with the full kp.
    let sag = |model| {
        let (mut world, _, joint) = pinned_link(Vec2::new(0.0, -9.81), Vec2::new(-0.15, 0.0), 0.0, 0.0, None);
        world.set_motor(joint, JointMotor { target_angle: 0.0, kp: 100.0, kd: 10.0, max_torque: 1e3, model });
        for _ in 0..300 {
            world.step();
        }
        -world.joint(joint).angle(world.bodies())
    };
    let expected = 9.81 * 0.15 / 100.0;
    let spring = sag(MotorModel::JointSpring);
    assert!(
        (spring - expected).abs() < 0.1 * expected,
        "the spring sagged {spring} rad, the load calls for {expected}"
    );
    let one_joint = sag(MotorModel::StablePd);
    assert!(one_joint > 3.0 * expected, "the stable PD sagged only {one_joint} rad");
}

#[test]
fn a_limit_at_half_a_turn_stops_the_link_instead_of_whipping_it_round() {
    // A shoulder's range, −60° to 180°: its upper limit sits where the
    // angle wraps. A link swung past it read as −175° and the lower limit
    // drove it on round the wrong way (a fighter was thrown 4 m up).
    let limits = Some((-60f32.to_radians(), 180f32.to_radians()));
    let (mut world, link, joint) = pinned_link(Vec2::ZERO, Vec2::ZERO, 170f32.to_radians(), 4.0, limits);
    let (mut lowest, mut highest, mut fastest) = (f32::MAX, f32::MIN, 0f32);
    for _ in 0..100 {
        world.step();
        // Read in 0°…360°, where the range does not wrap.
        let a = world.joint(joint).angle(world.bodies()).rem_euclid(std::f32::consts::TAU).to_degrees();
        (lowest, highest) = (lowest.min(a), highest.max(a));
        fastest = fastest.max(world.body(link).angular_velocity().abs());
    }
    assert!(highest < 185.0 && lowest > 160.0, "swung to {lowest}°…{highest}°");
    assert!(fastest <= 4.0 + 1e-3, "sped up to {fastest} rad/s");
}

#[test]
fn jointed_and_grouped_bodies_do_not_collide_but_strangers_do() {
    let overlapping = |group_a, group_b, jointed| {
        let mut world = World::new(WorldConfig { gravity: Vec2::ZERO, ..WorldConfig::default() }, Terrain::flat(5.0));
        let mut def = BodyDef::new(Shape::Circle { radius: 0.2 }, 1.0, Vec2::new(0.0, 2.0), 0.0);
        def.group = group_a;
        let a = world.add_body(&def);
        def.position.x = 0.1;
        def.group = group_b;
        let b = world.add_body(&def);
        if jointed {
            world.add_joint(JointDef {
                body_a: a,
                body_b: b,
                local_anchor_a: Vec2::new(0.05, 0.0),
                local_anchor_b: Vec2::new(-0.05, 0.0),
                reference_angle: 0.0,
                limits: None,
            });
        }
        world.step();
        (world.body(b).position().x - world.body(a).position().x).abs()
    };
    assert!(overlapping(0, 0, false) > 0.1, "strangers must be pushed apart");
    assert!(overlapping(1, 2, false) > 0.1, "different groups collide");
    assert!((overlapping(0, 0, true) - 0.1).abs() < 1e-4, "joint neighbours must not collide");
    assert!((overlapping(3, 3, false) - 0.1).abs() < 1e-4, "one group does not collide with itself");
}
