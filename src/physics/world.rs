//! The world and its step: collide → prepare → substeps of
//! (integrate velocities, warm start, solve, integrate positions, relax).

use crate::math::{cross, Vec2};
use crate::physics::body::{Body, BodyDef, BodyId, State};
use crate::physics::collide::{collide_ground, collide_shapes, may_touch_ground};
use crate::physics::contact::Contact;
use crate::physics::joint::{Frame, Joint, JointDef, JointId, JointMotor, MotorModel, Prepared};
use crate::physics::shape::{Aabb, Shape};
use crate::physics::solver::{StepContext, WorldConfig};
use crate::physics::terrain::Terrain;
use crate::snapshot::{fnv1a64, Reader, SnapshotError, Writer};

/// At most this many symmetric sweeps of the joint position pass per step;
/// joints closer than the tolerance (m) are left alone, and the sweeps stop
/// once all are.
const JOINT_POSITION_ITERATIONS: usize = 6;
const JOINT_POSITION_TOLERANCE: f32 = 5e-5;

/// The bodies, joints and contacts on one terrain, and the step that moves them.
#[derive(Clone, Debug, PartialEq)]
pub struct World {
    config: WorldConfig,
    terrain: Terrain,
    bodies: Vec<Body>,
    joints: Vec<Joint>,
    /// Pairs of bodies joined by a joint, (low, high), sorted: they never collide.
    jointed: Vec<(u32, u32)>,
    /// Current contacts sorted by (a, b); ground contacts have a = GROUND.
    contacts: Vec<Contact>,
    steps: u64,
    scratch: Scratch,
}

/// Buffers the step reuses, so that a steady step allocates nothing. Not
/// state: never snapshotted, and any two are equal.
#[derive(Clone, Debug, Default)]
struct Scratch {
    reach: Vec<f32>,
    aabbs: Vec<Aabb>,
    pairs: Vec<(u32, u32)>,
    order: Vec<u32>,
    forces: Vec<Vec2>,
    torques: Vec<f32>,
    /// Each joint as this step solves it (`Joint::prepare`).
    prepared: Vec<Prepared>,
    /// Each joint's angle and frame (`Joint::frame`), made again whenever
    /// the bodies move.
    angles: Vec<f32>,
    frames: Vec<Frame>,
    /// Last step's contacts, while this step's are made.
    previous: Vec<Contact>,
    /// The terrain's points, while a snapshot is read.
    points: Vec<Vec2>,
    /// Each body's velocities and inverse masses while the substeps run.
    states: Vec<State>,
    /// The position pass's sets of joints: union-find parents, the joints
    /// set by set, and where each set ends.
    sets: Vec<u32>,
    set_joints: Vec<u32>,
    set_starts: Vec<u32>,
    /// How many joints the sets were found for (`None`: find them again).
    sets_for: Option<usize>,
    /// Each body's ground contact, an index into the world's contacts
    /// (`u32::MAX`: none); made from them whenever they are.
    ground_contact: Vec<u32>,
}

impl PartialEq for Scratch {
    fn eq(&self, _: &Scratch) -> bool {
        true
    }
}

impl World {
    /// The static body that stands for the terrain in contacts.
    pub const GROUND: BodyId = BodyId::GROUND;

    /// An empty world (the ground body alone) on `terrain`.
    pub fn new(config: WorldConfig, terrain: Terrain) -> World {
        let ground = Body::from_def(&BodyDef::new(Shape::Circle { radius: 0.0 }, 0.0, Vec2::ZERO, 0.0));
        World {
            config,
            terrain,
            bodies: vec![ground],
            joints: Vec::new(),
            jointed: Vec::new(),
            contacts: Vec::new(),
            steps: 0,
            scratch: Scratch::default(),
        }
    }

    /// The world's settings.
    pub fn config(&self) -> &WorldConfig {
        &self.config
    }
    /// The ground.
    pub fn terrain(&self) -> &Terrain {
        &self.terrain
    }
    /// Steps taken since the world was built.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Simulated time since the world was built, s.
    pub fn time(&self) -> f32 {
        self.steps as f32 * self.config.dt
    }
    /// Every body, indexed by `BodyId` (the ground first).
    pub fn bodies(&self) -> &[Body] {
        &self.bodies
    }
    /// The body `id`.
    pub fn body(&self, id: BodyId) -> &Body {
        &self.bodies[id.0 as usize]
    }
    /// The joint `id`.
    pub fn joint(&self, id: JointId) -> &Joint {
        &self.joints[id.0 as usize]
    }
    /// Every joint, indexed by `JointId`.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// Adds a body built from `def` and returns its id.
    pub fn add_body(&mut self, def: &BodyDef) -> BodyId {
        self.bodies.push(Body::from_def(def));
        BodyId(self.bodies.len() as u32 - 1)
    }

    /// Adds a joint, its servo off, and returns its id; the two bodies it
    /// joins stop colliding with each other.
    pub fn add_joint(&mut self, def: JointDef) -> JointId {
        let (a, b) = (def.body_a.0.min(def.body_b.0), def.body_a.0.max(def.body_b.0));
        if let Err(at) = self.jointed.binary_search(&(a, b)) {
            self.jointed.insert(at, (a, b));
        }
        self.joints.push(Joint::new(def));
        JointId(self.joints.len() as u32 - 1)
    }

    /// Sets a joint's servo; a change of torque law drops the joint
    /// spring's accumulated impulse (it warm-starts only the spring).
    pub fn set_motor(&mut self, id: JointId, motor: JointMotor) {
        let joint = &mut self.joints[id.0 as usize];
        if joint.motor.model != motor.model {
            joint.spring_impulse = 0.0;
        }
        joint.motor = motor;
    }

    /// Adds a force (N) at a world point (m) for the coming step.
    pub fn apply_force(&mut self, id: BodyId, force: Vec2, point: Vec2) {
        let body = &mut self.bodies[id.0 as usize];
        body.force += force;
        body.torque += cross(point - body.p, force);
    }

    /// An instantaneous change of momentum (N·s) at a world point (m).
    pub fn apply_impulse(&mut self, id: BodyId, impulse: Vec2, point: Vec2) {
        let body = &mut self.bodies[id.0 as usize];
        body.v += body.inv_mass * impulse;
        body.w += body.inv_inertia * cross(point - body.p, impulse);
    }

    /// Sets a kinematic body's velocity so that it arrives at `target` at the
    /// end of the coming step.
    pub fn drive(&mut self, id: BodyId, target: crate::math::Transform) {
        let dt = self.config.dt;
        let body = &mut self.bodies[id.0 as usize];
        debug_assert!(body.kinematic, "only kinematic bodies are driven");
        body.v = (target.p - body.p) / dt;
        body.w = body.q.angle_to(target.q) / dt;
    }

    /// This body's contact with the ground, if it has one.
    fn ground_contact(&self, id: BodyId) -> Option<&Contact> {
        self.scratch.ground_contact.get(id.0 as usize).and_then(|&i| self.contacts.get(i as usize))
    }

    /// Is any contact point between this body and the ground closer than `tolerance` (m)?
    pub fn touches_ground(&self, id: BodyId, tolerance: f32) -> bool {
        self.ground_contact(id)
            .is_some_and(|c| c.points().iter().any(|p| c.current_separation(p, &self.bodies) <= tolerance))
    }

    /// How hard the ground pushes on this body along its contact normals,
    /// N (the last substep's normal impulses over its length; 0 off the ground).
    pub fn ground_load(&self, id: BodyId) -> f32 {
        self.ground_contact(id).map_or(0.0, |c| normal_force(c, self.substep()))
    }

    /// Where bodies `a` and `b` touch (the mean of their contact points),
    /// if they do.
    pub fn touch_point(&self, a: BodyId, b: BodyId) -> Option<Vec2> {
        let key = if a < b { (a, b) } else { (b, a) };
        let c = &self.contacts[self.contacts.binary_search_by(|c| (c.a, c.b).cmp(&key)).ok()?];
        let body = &self.bodies[c.b.0 as usize];
        let points = c.points();
        (!points.is_empty()).then(|| points.iter().map(|p| body.p + p.rb).sum::<Vec2>() / points.len() as f32)
    }

    /// Each current contact's pair of bodies and how deep they overlap now
    /// at its deepest point, m (0 or less: apart).
    pub fn contact_depths(&self) -> impl Iterator<Item = (BodyId, BodyId, f32)> + '_ {
        self.contacts.iter().map(move |c| {
            let deepest = c.points().iter().map(|p| -c.current_separation(p, &self.bodies)).fold(f32::MIN, f32::max);
            (c.a, c.b, deepest)
        })
    }

    /// World-space contact points and normals, for drawing and debugging.
    pub fn contact_points(&self) -> impl Iterator<Item = (Vec2, Vec2)> + '_ {
        self.contacts.iter().flat_map(move |c| {
            let b = &self.bodies[c.b.0 as usize];
            c.points().iter().map(move |p| (b.p + p.rb, p.normal))
        })
    }

    /// Each current contact's pair of bodies and how hard it pushed them
    /// apart in the last substep, N (its normal impulses over the
    /// substep's length).
    pub fn contact_forces(&self) -> impl Iterator<Item = (BodyId, BodyId, f32)> + '_ {
        let substep = self.substep();
        self.contacts.iter().map(move |c| (c.a, c.b, normal_force(c, substep)))
    }

    /// A substep's length, s.
    fn substep(&self) -> f32 {
        self.config.dt / self.config.substeps.max(1) as f32
    }

    /// Advances the world by one step of `config().dt`, in `config().substeps` substeps.
    pub fn step(&mut self) {
        let ctx = StepContext::new(&self.config);
        let mut scratch = std::mem::take(&mut self.scratch);
        self.update_contacts(&mut scratch);
        let Scratch { forces, torques, prepared, angles, frames, states, .. } = &mut scratch;
        self.clamped_loads(forces, torques);
        prepared.clear();
        prepared.extend(self.joints.iter().map(|j| j.prepare(&self.bodies, ctx.h)));
        // Joint angles cost an atan2 each, computed once a step and carried
        // through the substeps; frames cost two rotations and a 2×2 mass,
        // made once per pose.
        angles.clear();
        angles.extend(self.joints.iter().map(|j| j.angle(&self.bodies)));
        frames.clear();
        frames.extend(self.joints.iter().zip(prepared.iter()).map(|(j, p)| j.frame(&self.bodies, p)));
        let (forces, torques, prepared) = (&*forces, &*torques, &*prepared);
        states.clear();
        states.extend(self.bodies.iter().map(State::of));
        for _ in 0..self.config.substeps.max(1) {
            self.integrate_velocities(&ctx, states, forces, torques, prepared, angles);
            self.warm_start(states, prepared, frames);
            self.solve(&ctx, states, prepared, angles, frames, true);
            self.integrate_positions(&ctx, states);
            self.turn_joints(ctx.h, states, prepared, angles, frames);
            self.solve(&ctx, states, prepared, angles, frames, false);
        }
        for (body, state) in self.bodies.iter_mut().zip(states.iter()) {
            body.v = state.v;
            body.w = state.w;
        }
        self.project_joints(&mut scratch);
        self.scratch = scratch;
        for body in &mut self.bodies {
            body.force = Vec2::ZERO;
            body.torque = 0.0;
        }
        self.steps += 1;
    }

    /// Symmetric Gauss-Seidel sweeps (down each chain, then back up) of the
    /// joint position pass, until the largest separation is negligible: one
    /// set of joints at a time, those that share moving bodies (a fighter).
    /// Sets share no body the pass moves (the ground, which it leaves
    /// exactly where it is, joins none), so each set's sweeps are the ones
    /// a sweep over all joints would make of it, to the bit; but a crowd's
    /// settled fighters stop sweeping while others go on.
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    fn project_joints(&mut self, scratch: &mut Scratch) {
        if scratch.sets_for != Some(self.joints.len()) {
            self.find_joint_sets(scratch);
        }
        let mut start = 0;
        for &end in scratch.set_starts.iter() {
            let set = &scratch.set_joints[start as usize..end as usize];
            start = end;
            for _ in 0..JOINT_POSITION_ITERATIONS {
                let mut largest: f32 = 0.0;
                for &j in set.iter().chain(set.iter().rev()) {
                    let joint = &self.joints[j as usize];
                    largest = largest.max(joint.project_positions(&mut self.bodies, JOINT_POSITION_TOLERANCE));
                }
                if largest < JOINT_POSITION_TOLERANCE {
                    break;
                }
            }
        }
    }

    /// The position pass's sets: made when the joints change (they are only
    /// ever added, or all read anew from a snapshot).
    fn find_joint_sets(&self, scratch: &mut Scratch) {
        scratch.sets_for = Some(self.joints.len());
        let Scratch { sets, set_joints, set_starts, .. } = scratch;
        // Union-find over the joints' bodies, the ground left out.
        sets.clear();
        sets.extend(0..self.bodies.len() as u32);
        let ground = World::GROUND.0;
        for j in &self.joints {
            let (a, b) = (j.def.body_a.0, j.def.body_b.0);
            if a != ground && b != ground {
                let (ra, rb) = (set_root(sets, a), set_root(sets, b));
                sets[ra.max(rb) as usize] = ra.min(rb);
            }
        }
        // Each joint under its set's root, in joint order (a counting sort).
        set_starts.clear();
        set_starts.resize(self.bodies.len() + 1, 0);
        let key = |sets: &mut Vec<u32>, j: &Joint| {
            let (a, b) = (j.def.body_a.0, j.def.body_b.0);
            set_root(sets, if a != ground { a } else { b }) as usize
        };
        for j in &self.joints {
            set_starts[key(sets, j) + 1] += 1;
        }
        for i in 1..set_starts.len() {
            set_starts[i] += set_starts[i - 1];
        }
        set_joints.clear();
        set_joints.resize(self.joints.len(), 0);
        for (index, j) in self.joints.iter().enumerate() {
            let at = &mut set_starts[key(sets, j)];
            set_joints[*at as usize] = index as u32;
            *at += 1;
        }
        // set_starts[k] now ends set k, which starts where set k − 1 ends;
        // only the sets' ends are kept.
        set_starts.retain(|&end| end > 0);
        set_starts.dedup();
    }

    /// Applies last substep's joint and contact impulses again.
    fn warm_start(&self, states: &mut [State], prepared: &[Prepared], frames: &[Frame]) {
        for ((joint, p), f) in self.joints.iter().zip(prepared).zip(frames) {
            joint.warm_start(p, states, f);
        }
        for contact in &self.contacts {
            contact.warm_start(states);
        }
    }

    /// Carries each joint's angle and frame through a position update.
    fn turn_joints(&self, h: f32, states: &[State], prepared: &[Prepared], angles: &mut [f32], frames: &mut [Frame]) {
        for (((angle, f), joint), p) in angles.iter_mut().zip(frames.iter_mut()).zip(&self.joints).zip(prepared) {
            *angle = joint.turned(p, states, *angle, h);
            *f = joint.frame(&self.bodies, p);
        }
    }

    #[cfg_attr(target_arch = "wasm32", inline(never))]
    fn solve(
        &mut self,
        ctx: &StepContext,
        states: &mut [State],
        prepared: &[Prepared],
        angles: &[f32],
        frames: &[Frame],
        use_bias: bool,
    ) {
        for (((joint, p), &angle), f) in self.joints.iter_mut().zip(prepared).zip(angles).zip(frames) {
            joint.solve(p, states, ctx, angle, f, use_bias);
        }
        for contact in &mut self.contacts {
            contact.solve(&self.bodies, states, ctx, use_bias);
        }
    }

    /// This step's external loads per body, clamped to the configured limits.
    fn clamped_loads(&self, forces: &mut Vec<Vec2>, torques: &mut Vec<f32>) {
        forces.clear();
        forces.extend(self.bodies.iter().map(|b| b.force.clamp_length_max(self.config.max_force)));
        torques.clear();
        torques.extend(self.bodies.iter().map(|b| b.torque.clamp(-self.config.max_torque, self.config.max_torque)));
    }

    fn integrate_velocities(
        &mut self,
        ctx: &StepContext,
        states: &mut [State],
        forces: &[Vec2],
        torques: &[f32],
        prepared: &[Prepared],
        angles: &[f32],
    ) {
        let h = ctx.h;
        for ((joint, p), &angle) in self.joints.iter().zip(prepared).zip(angles) {
            joint.apply_motor(p, states, angle, h);
        }
        let gravity = self.config.gravity;
        let (max_v, max_w) = (self.config.max_linear_speed, self.config.max_angular_speed);
        for ((state, &force), &torque) in states.iter_mut().zip(forces).zip(torques) {
            if state.inv_mass == 0.0 {
                continue;
            }
            let v = state.v + h * (gravity + state.inv_mass * force);
            let w = state.w + h * state.inv_inertia * torque;
            // Last resort: a non-finite velocity is dropped rather than spread.
            state.v = if v.is_finite() { v.clamp_length_max(max_v) } else { Vec2::ZERO };
            state.w = if w.is_finite() { w.clamp(-max_w, max_w) } else { 0.0 };
        }
    }

    fn integrate_positions(&mut self, ctx: &StepContext, states: &[State]) {
        for (body, state) in self.bodies.iter_mut().zip(states) {
            if body.is_static() {
                continue;
            }
            body.p += ctx.h * state.v;
            body.q = body.q.integrate(ctx.h * state.w);
        }
    }

    /// Broad phase (sort and sweep on x), narrow phase, and warm-start
    /// matching against the previous contacts by (pair, feature id).
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    fn update_contacts(&mut self, scratch: &mut Scratch) {
        let Scratch { reach, aabbs, pairs, order, previous, .. } = scratch;
        // Each body reaches ahead by what it can travel this step, so fast
        // bodies get their (speculative) contacts before they arrive.
        let dt = self.config.dt;
        reach.clear();
        reach.extend(
            self.bodies
                .iter()
                .map(|b| 0.5 * self.config.contact_margin + dt * (b.v.length() + b.w.abs() * b.shape.extent())),
        );
        aabbs.clear();
        aabbs.extend(self.bodies.iter().zip(reach.iter()).map(|(b, &r)| b.shape.aabb(b.transform()).grow(r)));

        pairs.clear();
        for (i, body) in self.bodies.iter().enumerate().skip(1) {
            // The shape's own box (its reach taken off again), the reach in the margin.
            if body.inv_mass > 0.0 && may_touch_ground(&self.terrain, &aabbs[i].grow(-reach[i]), reach[0] + reach[i]) {
                pairs.push((World::GROUND.0, i as u32));
            }
        }
        // Last step's order is nearly this one's: an insertion sort finishes
        // it in about one pass. The order is total (ties by index), so the
        // result is the same whatever the sort.
        if order.len() != self.bodies.len() - 1 {
            order.clear();
            order.extend(1..self.bodies.len() as u32);
        }
        let before =
            |i: u32, j: u32| (aabbs[i as usize].min.x.total_cmp(&aabbs[j as usize].min.x).then(i.cmp(&j))).is_lt();
        for k in 1..order.len() {
            let item = order[k];
            let mut at = k;
            while at > 0 && before(item, order[at - 1]) {
                order[at] = order[at - 1];
                at -= 1;
            }
            order[at] = item;
        }
        for (k, &i) in order.iter().enumerate() {
            let box_i = &aabbs[i as usize];
            for &j in &order[k + 1..] {
                let box_j = &aabbs[j as usize];
                if box_j.min.x > box_i.max.x {
                    break;
                }
                if self.may_collide(i, j) && box_i.overlaps(box_j) {
                    pairs.push((i.min(j), i.max(j)));
                }
            }
        }
        pairs.sort_unstable();

        std::mem::swap(&mut self.contacts, previous);
        self.contacts.clear();
        let mut old = previous.iter().peekable();
        for &(a, b) in pairs.iter() {
            let (ba, bb) = (&self.bodies[a as usize], &self.bodies[b as usize]);
            let margin = reach[a as usize] + reach[b as usize];
            let manifold = if a == World::GROUND.0 {
                collide_ground(&self.terrain, &bb.shape, bb.transform(), margin)
            } else {
                collide_shapes(&ba.shape, ba.transform(), &bb.shape, bb.transform(), margin)
            };
            if manifold.count == 0 {
                continue;
            }
            let (ida, idb) = (BodyId(a), BodyId(b));
            while old.peek().is_some_and(|c| (c.a, c.b) < (ida, idb)) {
                old.next();
            }
            let matched = old.peek().filter(|c| (c.a, c.b) == (ida, idb)).copied();
            self.contacts.push(Contact::new(ida, idb, &manifold, &self.bodies, matched));
        }
        index_ground_contacts(&self.contacts, self.bodies.len(), &mut scratch.ground_contact);
    }

    fn may_collide(&self, i: u32, j: u32) -> bool {
        let (bi, bj) = (&self.bodies[i as usize], &self.bodies[j as usize]);
        if bi.inv_mass == 0.0 && bj.inv_mass == 0.0 {
            // Neither can be pushed (static or kinematic).
            return false;
        }
        if bi.group != 0 && bi.group == bj.group {
            return false;
        }
        self.jointed.binary_search(&(i.min(j), i.max(j))).is_err()
    }

    /// Every bit that influences the future: config, terrain, bodies, joints
    /// (with their servos and accumulated impulses), contacts' warm-start
    /// impulses and the step count.
    pub fn snapshot(&self) -> Vec<u8> {
        let mut w = Writer::new();
        w.header(b"KNKW");
        self.write(&mut w);
        w.into_bytes()
    }

    /// The 64-bit FNV-1a hash of `snapshot()`, to compare worlds bit for bit.
    pub fn hash(&self) -> u64 {
        fnv1a64(&self.snapshot())
    }

    /// Replaces this world with the one a snapshot describes; on error the
    /// world is left as it was.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), SnapshotError> {
        let mut r = Reader::new(bytes);
        r.header(b"KNKW", "world")?;
        let world = World::read(&mut r)?;
        r.finish()?;
        *self = world;
        Ok(())
    }

    pub(crate) fn write(&self, w: &mut Writer) {
        let c = &self.config;
        w.vec2(c.gravity);
        w.f32(c.dt);
        w.u32(c.substeps);
        for v in [
            c.contact_hertz,
            c.contact_damping_ratio,
            c.joint_damping_ratio,
            c.max_push_out_speed,
            c.contact_margin,
            c.max_linear_speed,
            c.max_angular_speed,
            c.max_force,
            c.max_torque,
        ] {
            w.f32(v);
        }
        w.len(self.terrain.points().len());
        for &p in self.terrain.points() {
            w.vec2(p);
        }
        w.len(self.bodies.len());
        for b in &self.bodies {
            write_shape(w, &b.shape);
            w.f32(b.mass);
            w.f32(b.inv_mass);
            w.f32(b.inv_inertia);
            w.f32(b.friction);
            w.u32(b.group);
            w.bool(b.kinematic);
            w.vec2(b.p);
            w.rot(b.q);
            w.vec2(b.v);
            w.f32(b.w);
            w.vec2(b.force);
            w.f32(b.torque);
        }
        w.len(self.joints.len());
        for j in &self.joints {
            let d = &j.def;
            w.u32(d.body_a.0);
            w.u32(d.body_b.0);
            w.vec2(d.local_anchor_a);
            w.vec2(d.local_anchor_b);
            w.f32(d.reference_angle);
            w.bool(d.limits.is_some());
            let (lo, hi) = d.limits.unwrap_or((0.0, 0.0));
            w.f32(lo);
            w.f32(hi);
            let m = &j.motor;
            for v in [m.target_angle, m.kp, m.kd, m.max_torque] {
                w.f32(v);
            }
            w.u8(match m.model {
                MotorModel::ExplicitPd => 0,
                MotorModel::StablePd => 1,
                MotorModel::JointSpring => 2,
            });
            w.vec2(j.linear_impulse);
            w.f32(j.lower_impulse);
            w.f32(j.upper_impulse);
            w.f32(j.spring_impulse);
        }
        // Contacts are rebuilt each step, but queries between steps and the
        // warm start read them, so they are saved whole.
        w.len(self.contacts.len());
        for c in &self.contacts {
            w.u32(c.a.0);
            w.u32(c.b.0);
            w.f32(c.friction);
            w.len(c.count);
            for p in c.points() {
                w.u32(p.id);
                for v in [p.normal, p.ra, p.rb, p.local_a, p.local_b] {
                    w.vec2(v);
                }
                for v in [p.adjusted_separation, p.normal_mass, p.tangent_mass, p.normal_impulse, p.tangent_impulse] {
                    w.f32(v);
                }
            }
        }
        w.u64(self.steps);
    }

    pub(crate) fn read(r: &mut Reader) -> Result<World, SnapshotError> {
        let mut world = World::new(WorldConfig::default(), Terrain::flat(1.0));
        world.read_over(r)?;
        Ok(world)
    }

    /// `read` into this world's own buffers, which a steady restore then
    /// does not allocate; on error the world is left half-read (a spare's
    /// use: `Arena::restore`).
    pub(crate) fn read_over(&mut self, r: &mut Reader) -> Result<(), SnapshotError> {
        let gravity = r.vec2()?;
        let dt = r.f32()?;
        let substeps = r.u32()?;
        let mut f = [0.0f32; 9];
        for v in &mut f {
            *v = r.f32()?;
        }
        let config = WorldConfig {
            gravity,
            dt,
            substeps,
            contact_hertz: f[0],
            contact_damping_ratio: f[1],
            joint_damping_ratio: f[2],
            max_push_out_speed: f[3],
            contact_margin: f[4],
            max_linear_speed: f[5],
            max_angular_speed: f[6],
            max_force: f[7],
            max_torque: f[8],
        };
        if dt <= 0.0 || substeps == 0 || substeps > 64 {
            return Err(SnapshotError("bad step settings".into()));
        }
        let n = r.len(8)?;
        let points = &mut self.scratch.points;
        points.clear();
        for _ in 0..n {
            points.push(r.vec2()?);
        }
        // The terrain is rebuilt (and its normals made) only when it changes.
        if self.terrain.points() != points.as_slice() {
            self.terrain = Terrain::from_points(points.clone()).map_err(SnapshotError)?;
        }
        self.config = config;
        let world = self;
        world.bodies.clear();
        let n = r.len(60)?;
        world.bodies.reserve_exact(n);
        for _ in 0..n {
            let shape = read_shape(r)?;
            let body = Body {
                mass: r.f32()?,
                inv_mass: r.f32()?,
                inv_inertia: r.f32()?,
                friction: r.f32()?,
                group: r.u32()?,
                kinematic: r.bool()?,
                p: r.vec2()?,
                q: r.rot()?,
                v: r.vec2()?,
                w: r.f32()?,
                force: r.vec2()?,
                torque: r.f32()?,
                shape,
            };
            world.bodies.push(body);
        }
        if world.bodies.first().is_none_or(|g| g.inv_mass != 0.0) {
            return Err(SnapshotError("body 0 must be the static ground".into()));
        }
        let body_id = |id: u32| {
            if (id as usize) < n {
                Ok(BodyId(id))
            } else {
                Err(SnapshotError(format!("body {id} out of range")))
            }
        };
        let joints = r.len(60)?;
        world.scratch.sets_for = None;
        world.joints.clear();
        world.jointed.clear();
        world.joints.reserve_exact(joints);
        world.jointed.reserve_exact(joints);
        for _ in 0..joints {
            let body_a = body_id(r.u32()?)?;
            let body_b = body_id(r.u32()?)?;
            let local_anchor_a = r.vec2()?;
            let local_anchor_b = r.vec2()?;
            let reference_angle = r.f32()?;
            let has_limits = r.bool()?;
            let limits = (r.f32()?, r.f32()?);
            let id = world.add_joint(JointDef {
                body_a,
                body_b,
                local_anchor_a,
                local_anchor_b,
                reference_angle,
                limits: has_limits.then_some(limits),
            });
            let joint = &mut world.joints[id.0 as usize];
            joint.motor = JointMotor {
                target_angle: r.f32()?,
                kp: r.f32()?,
                kd: r.f32()?,
                max_torque: r.f32()?,
                model: match r.u8()? {
                    0 => MotorModel::ExplicitPd,
                    1 => MotorModel::StablePd,
                    2 => MotorModel::JointSpring,
                    k => return Err(SnapshotError(format!("unknown servo law {k}"))),
                },
            };
            joint.linear_impulse = r.vec2()?;
            joint.lower_impulse = r.f32()?;
            joint.upper_impulse = r.f32()?;
            joint.spring_impulse = r.f32()?;
        }
        let contacts = r.len(12)?;
        let list = &mut world.contacts;
        list.clear();
        list.reserve_exact(contacts);
        for _ in 0..contacts {
            let a = body_id(r.u32()?)?;
            let b = body_id(r.u32()?)?;
            let friction = r.f32()?;
            let count = r.len(64)?;
            if count > crate::physics::collide::MAX_MANIFOLD_POINTS {
                return Err(SnapshotError("too many contact points".into()));
            }
            let mut contact = Contact { a, b, friction, count, points: Default::default() };
            for p in &mut contact.points[..count] {
                p.id = r.u32()?;
                p.normal = r.vec2()?;
                p.ra = r.vec2()?;
                p.rb = r.vec2()?;
                p.local_a = r.vec2()?;
                p.local_b = r.vec2()?;
                p.adjusted_separation = r.f32()?;
                p.normal_mass = r.f32()?;
                p.tangent_mass = r.f32()?;
                p.normal_impulse = r.f32()?;
                p.tangent_impulse = r.f32()?;
            }
            list.push(contact);
        }
        if list.windows(2).any(|w| (w[0].a, w[0].b) >= (w[1].a, w[1].b)) {
            return Err(SnapshotError("contacts out of order".into()));
        }
        world.steps = r.u64()?;
        index_ground_contacts(&world.contacts, world.bodies.len(), &mut world.scratch.ground_contact);
        Ok(())
    }
}

/// How hard a contact pushed its bodies apart in the last substep, N: its
/// normal impulses over the substep's length `substep`.
fn normal_force(c: &Contact, substep: f32) -> f32 {
    c.points().iter().map(|p| p.normal_impulse).sum::<f32>() / substep
}

/// `Scratch::ground_contact` for `contacts` among `bodies` bodies.
fn index_ground_contacts(contacts: &[Contact], bodies: usize, ground_contact: &mut Vec<u32>) {
    ground_contact.clear();
    ground_contact.resize(bodies, u32::MAX);
    for (i, c) in contacts.iter().enumerate().take_while(|(_, c)| c.a == World::GROUND) {
        ground_contact[c.b.0 as usize] = i as u32;
    }
}

/// The root of `i`'s set, halving the path on the way.
fn set_root(sets: &mut [u32], mut i: u32) -> u32 {
    while sets[i as usize] != i {
        let parent = sets[i as usize];
        sets[i as usize] = sets[parent as usize];
        i = parent;
    }
    i
}

fn write_shape(w: &mut Writer, shape: &Shape) {
    match *shape {
        Shape::Circle { radius } => {
            w.u8(0);
            w.f32(radius);
            w.f32(0.0);
        }
        Shape::Capsule { half_length, radius } => {
            w.u8(1);
            w.f32(half_length);
            w.f32(radius);
        }
        Shape::Box { half_extents } => {
            w.u8(2);
            w.vec2(half_extents);
        }
    }
}

fn read_shape(r: &mut Reader) -> Result<Shape, SnapshotError> {
    let kind = r.u8()?;
    let (x, y) = (r.f32()?, r.f32()?);
    if x < 0.0 || y < 0.0 {
        return Err(SnapshotError("negative shape size".into()));
    }
    match kind {
        0 => Ok(Shape::Circle { radius: x }),
        1 => Ok(Shape::Capsule { half_length: x, radius: y }),
        2 => Ok(Shape::Box { half_extents: Vec2::new(x, y) }),
        k => Err(SnapshotError(format!("unknown shape kind {k}"))),
    }
}
