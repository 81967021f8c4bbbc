//! The engine on classic scenes, against theory where there is one: a
//! pinned rod's period and how much of its swing it keeps, stacks and a
//! pyramid at rest, a box on a 20° ramp that sticks or slides, a long chain
//! dropped from horizontal, a heavy box on a light one, a fast ball into
//! the ground. Each prints its figures (`cargo test --release --test
//! fidelity -- --nocapture`); the bounds are today's figures with a small
//! margin, so that a change to the solver that makes one worse fails here.

use knockabout::math::{cos, sin, Vec2};
use knockabout::physics::{BodyDef, BodyId, JointDef, Shape, Terrain, World, WorldConfig};
use std::f32::consts::PI;

const G: f32 = 9.81;
const HZ: usize = 100;

fn world_on(terrain: Terrain) -> World {
    World::new(WorldConfig::default(), terrain)
}

fn boxed(half: Vec2, mass: f32, at: Vec2, angle: f32, friction: f32) -> BodyDef {
    let mut def = BodyDef::new(Shape::Box { half_extents: half }, mass, at, angle);
    def.friction = friction;
    def
}

/// The ground's own friction is 0.8 and a contact takes the geometric mean:
/// a body friction that gives the contact `mu`.
fn on_ground(mu: f32) -> f32 {
    mu * mu / 0.8
}

#[test]
fn a_pinned_rod_swings_at_its_theoretical_period_and_keeps_its_swing() {
    // A 1 kg capsule 0.5 m long (radius 2 cm) pinned at one end, let go 5°
    // from hanging: T = 2π √(I_pivot / (m g d)), d from the pin to its centre.
    let (half, amplitude) = (0.25, 5f32.to_radians());
    let mut world = world_on(Terrain::flat(5.0));
    let pin = Vec2::new(0.0, 2.0);
    let anchor = world.add_body(&BodyDef::new(Shape::Circle { radius: 0.01 }, 0.0, pin, 0.0));
    let hang = -0.5 * PI + amplitude;
    let centre = pin + half * Vec2::new(cos(hang), sin(hang));
    let rod = world.add_body(&BodyDef::new(Shape::Capsule { half_length: half, radius: 0.02 }, 1.0, centre, hang));
    world.add_joint(JointDef {
        body_a: anchor,
        body_b: rod,
        local_anchor_a: Vec2::ZERO,
        local_anchor_b: Vec2::new(-half, 0.0),
        reference_angle: 0.0,
        limits: None,
    });
    let b = world.body(rod);
    let theory = 2.0 * PI * ((b.inertia() + b.mass() * half * half) / (b.mass() * G * half)).sqrt();
    // Upward zero crossings of the swing angle, interpolated between steps.
    let swing = |w: &World| w.body(rod).angle() + 0.5 * PI;
    let (mut last, mut crossings, mut late_peak) = (swing(&world), Vec::new(), 0f32);
    for step in 1..=30 * HZ {
        world.step();
        let now = swing(&world);
        if last < 0.0 && now >= 0.0 {
            crossings.push((step as f32 - now / (now - last)) / HZ as f32);
        }
        if step > 29 * HZ {
            late_peak = late_peak.max(now.abs());
        }
        last = now;
    }
    let periods = (crossings.len() - 1) as f32;
    let period = (crossings[crossings.len() - 1] - crossings[0]) / periods;
    let kept = late_peak / amplitude;
    eprintln!(
        "pinned rod: period {period:.4} s against {theory:.4} s in theory; after 30 s {:.1} % of the swing",
        100.0 * kept
    );
    assert!((period - theory).abs() < 0.002 * theory, "period {period} s against {theory} s");
    assert!(kept > 0.99, "kept {kept} of its swing");
}

/// Boxes 0.4 × 0.2 m, 1 kg, friction 0.6 against each other.
const BOX: Vec2 = Vec2::new(0.2, 0.1);

/// Lets `ids` settle for 2 s, then steps 8 s more: how far the highest of
/// them sank while settling (soft contacts give a little under load), how
/// far any of them crept after that, m, and the fastest one's speed at the end.
fn settle(world: &mut World, ids: &[BodyId]) -> (f32, f32, f32) {
    let top = *ids.iter().max_by(|&&a, &&b| world.body(a).position().y.total_cmp(&world.body(b).position().y)).unwrap();
    let top_y = world.body(top).position().y;
    for _ in 0..2 * HZ {
        world.step();
    }
    let sag = top_y - world.body(top).position().y;
    let settled: Vec<Vec2> = ids.iter().map(|&id| world.body(id).position()).collect();
    for _ in 0..8 * HZ {
        world.step();
    }
    let crept = ids.iter().zip(&settled).map(|(&id, &p)| (world.body(id).position() - p).length()).fold(0.0, f32::max);
    let fastest = ids.iter().map(|&id| world.body(id).velocity().length()).fold(0.0, f32::max);
    (sag, crept, fastest)
}

fn print_settled(what: &str, (sag, crept, fastest): (f32, f32, f32)) {
    eprintln!(
        "{what}: the top sank {:.2} mm settling, then crept {:.3} mm in 8 s; fastest {fastest:.5} m/s",
        1e3 * sag,
        1e3 * crept
    );
}

#[test]
fn a_stack_of_ten_boxes_stands_still() {
    let mut world = world_on(Terrain::flat(5.0));
    let ids: Vec<BodyId> = (0..10)
        .map(|i| world.add_body(&boxed(BOX, 1.0, Vec2::new(0.0, BOX.y * (2 * i + 1) as f32), 0.0, 0.6)))
        .collect();
    let (sag, crept, fastest) = settle(&mut world, &ids);
    print_settled("stack of 10 boxes", (sag, crept, fastest));
    assert!(sag < 0.015 && crept < 1e-4 && fastest < 1e-3, "sag {sag} m, crept {crept} m, speed {fastest} m/s");
}

#[test]
fn a_pyramid_of_ten_rows_stands() {
    let mut world = world_on(Terrain::flat(5.0));
    let mut ids = Vec::new();
    for row in 0..10 {
        for k in 0..10 - row {
            let x = (k as f32 - 0.5 * (9 - row) as f32) * 2.0 * BOX.x;
            ids.push(world.add_body(&boxed(BOX, 1.0, Vec2::new(x, BOX.y * (2 * row + 1) as f32), 0.0, 0.6)));
        }
    }
    let (sag, crept, fastest) = settle(&mut world, &ids);
    print_settled("pyramid of 10 rows (55 boxes)", (sag, crept, fastest));
    assert!(sag < 0.004 && crept < 1e-4 && fastest < 1e-3, "sag {sag} m, crept {crept} m, speed {fastest} m/s");
}

/// A box let go at rest on a 20° ramp with contact friction `mu`: how far
/// along the ramp it has gone, and its speed along it, after 1 and 2 s.
fn on_ramp(mu: f32) -> [(f32, f32); 2] {
    let theta = 20f32.to_radians();
    let mut world = world_on(Terrain::slope(20.0, 20.0));
    let (down, normal) = (Vec2::new(-cos(theta), -sin(theta)), Vec2::new(-sin(theta), cos(theta)));
    let at = Vec2::new(5.0 * cos(theta), 5.0 * sin(theta)) + BOX.y * normal;
    let id = world.add_body(&boxed(BOX, 1.0, at, theta, on_ground(mu)));
    let mut out = [(0.0, 0.0); 2];
    for slot in out.iter_mut() {
        for _ in 0..HZ {
            world.step();
        }
        let b = world.body(id);
        *slot = ((b.position() - at).dot(down), b.velocity().dot(down));
    }
    out
}

#[test]
fn a_box_on_a_20_degree_ramp_sticks_above_tan_theta_and_slides_at_theory_below() {
    let theta = 20f32.to_radians();
    let [_, (stuck, _)] = on_ramp(0.6);
    let [(_, v1), (_, v2)] = on_ramp(0.2);
    let accel = v2 - v1;
    let theory = G * (sin(theta) - 0.2 * cos(theta));
    eprintln!(
        "ramp 20°: μ 0.6 (> tan 20° = 0.364) slid {:.2} mm in 2 s; μ 0.2 slides at {accel:.3} m/s² against {theory:.3} in theory",
        1e3 * stuck
    );
    assert!(stuck.abs() < 5e-4, "μ 0.6 slid {stuck} m");
    assert!((accel - theory).abs() < 0.01 * theory, "μ 0.2: {accel} m/s² against {theory}");
}

#[test]
fn a_thirty_link_chain_dropped_from_horizontal_stays_joined() {
    // 30 capsules 0.1 m long, 0.1 kg each, the first pinned, let go level.
    let (n, half) = (30, 0.05);
    let mut world = world_on(Terrain::flat(5.0));
    let top = Vec2::new(0.0, 4.0);
    let mut parent = world.add_body(&BodyDef::new(Shape::Circle { radius: 0.01 }, 0.0, top, 0.0));
    for i in 0..n {
        let centre = top + Vec2::new((2 * i + 1) as f32 * half, 0.0);
        let id = world.add_body(&BodyDef::new(Shape::Capsule { half_length: half, radius: 0.01 }, 0.1, centre, 0.0));
        world.add_joint(JointDef {
            body_a: parent,
            body_b: id,
            local_anchor_a: if i == 0 { Vec2::ZERO } else { Vec2::new(half, 0.0) },
            local_anchor_b: Vec2::new(-half, 0.0),
            reference_angle: 0.0,
            limits: None,
        });
        parent = id;
    }
    let (mut worst, mut at_rest) = (0f32, 0f32);
    for step in 0..10 * HZ {
        world.step();
        let gap = world.joints().iter().map(|j| j.separation(world.bodies())).fold(0.0, f32::max);
        worst = worst.max(gap);
        if step >= 9 * HZ {
            at_rest = at_rest.max(gap);
        }
    }
    eprintln!(
        "chain of 30 from horizontal: widest joint gap {:.3} mm while it falls, {:.4} mm in its tenth second",
        1e3 * worst,
        1e3 * at_rest
    );
    assert!(worst < 6.5e-3 && at_rest < 1.7e-3, "gap {worst} m falling, {at_rest} m hanging");
}

#[test]
fn a_hundred_kilogram_box_rests_on_a_one_kilogram_box() {
    let mut world = world_on(Terrain::flat(5.0));
    let small = world.add_body(&boxed(Vec2::new(0.1, 0.1), 1.0, Vec2::new(0.0, 0.1), 0.0, 0.6));
    let big = world.add_body(&boxed(Vec2::new(0.3, 0.3), 100.0, Vec2::new(0.0, 0.5), 0.0, 0.6));
    let (sag, crept, fastest) = settle(&mut world, &[small, big]);
    print_settled("100 kg box on a 1 kg box", (sag, crept, fastest));
    assert!(sag < 0.022 && crept < 1e-4 && fastest < 1e-3, "sag {sag} m, crept {crept} m, speed {fastest} m/s");
}

#[test]
fn a_fast_ball_into_the_ground_does_not_pass_through() {
    // A 5 cm ball at the speed clamp (50 m/s), straight down from 2 m: it
    // would cross the ground in a step.
    let mut world = world_on(Terrain::flat(5.0));
    let mut def = BodyDef::new(Shape::Circle { radius: 0.05 }, 0.5, Vec2::new(0.0, 2.0), 0.0);
    def.velocity = Vec2::new(0.0, -50.0);
    let ball = world.add_body(&def);
    let mut lowest = f32::MAX;
    for _ in 0..2 * HZ {
        world.step();
        lowest = lowest.min(world.body(ball).position().y - 0.05);
    }
    let rest = world.body(ball).position().y - 0.05;
    eprintln!(
        "ball at 50 m/s into the ground: deepest {:.2} mm below it, resting {:.2} mm off it",
        -1e3 * lowest,
        1e3 * rest
    );
    assert!(lowest > -1e-3 && rest.abs() < 5e-4, "deepest {lowest} m, resting at {rest} m");
}
