//! Contact constraints: non-penetration with soft push-out and Coulomb
//! friction, solved by sequential impulses (Box2D v3 `b2SolveContact`).

use crate::math::{cross, cross_sv, Vec2};
use crate::physics::body::{Body, BodyId, State};
use crate::physics::collide::{Manifold, MAX_MANIFOLD_POINTS};
use crate::physics::solver::StepContext;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct ContactPoint {
    pub id: u32,
    pub normal: Vec2,
    /// Anchors relative to each body's centre, world-oriented, fixed for the step.
    pub ra: Vec2,
    pub rb: Vec2,
    /// The same anchors in each body's own frame, to track the current separation.
    pub local_a: Vec2,
    pub local_b: Vec2,
    /// separation − n·((pB + rB) − (pA + rA)) at the start of the step.
    pub adjusted_separation: f32,
    pub normal_mass: f32,
    pub tangent_mass: f32,
    /// Accumulated per-substep impulses, warm-started from the previous step.
    pub normal_impulse: f32,
    pub tangent_impulse: f32,
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Contact {
    pub a: BodyId,
    pub b: BodyId,
    pub friction: f32,
    pub count: usize,
    pub points: [ContactPoint; MAX_MANIFOLD_POINTS],
}

impl Contact {
    /// Builds the constraint for a fresh manifold, taking the accumulated
    /// impulses of matching feature ids from last step's contact.
    pub fn new(a: BodyId, b: BodyId, manifold: &Manifold, bodies: &[Body], previous: Option<&Contact>) -> Contact {
        let (ba, bb) = (&bodies[a.0 as usize], &bodies[b.0 as usize]);
        let mut points = [ContactPoint::default(); MAX_MANIFOLD_POINTS];
        for (cp, mp) in points.iter_mut().zip(manifold.points()) {
            let ra = mp.point - ba.p;
            let rb = mp.point - bb.p;
            let n = mp.normal;
            let t = tangent(n);
            let k_normal = effective_mass(ba, bb, ra, rb, n);
            let k_tangent = effective_mass(ba, bb, ra, rb, t);
            let (normal_impulse, tangent_impulse) = previous
                .and_then(|c| c.points[..c.count].iter().find(|p| p.id == mp.id))
                .map_or((0.0, 0.0), |p| (p.normal_impulse, p.tangent_impulse));
            *cp = ContactPoint {
                id: mp.id,
                normal: n,
                ra,
                rb,
                local_a: ba.q.inv_rotate(ra),
                local_b: bb.q.inv_rotate(rb),
                adjusted_separation: mp.separation - n.dot((bb.p + rb) - (ba.p + ra)),
                normal_mass: if k_normal > 0.0 { 1.0 / k_normal } else { 0.0 },
                tangent_mass: if k_tangent > 0.0 { 1.0 / k_tangent } else { 0.0 },
                normal_impulse,
                tangent_impulse,
            };
        }
        Contact { a, b, friction: (ba.friction * bb.friction).sqrt(), count: manifold.count, points }
    }

    pub fn points(&self) -> &[ContactPoint] {
        &self.points[..self.count]
    }

    /// Separation of a point at the bodies' current poses.
    pub fn current_separation(&self, cp: &ContactPoint, bodies: &[Body]) -> f32 {
        separation::<false>(cp, bodies, self.a.0 as usize, self.b.0 as usize)
    }

    pub fn warm_start(&self, states: &mut [State]) {
        if self.a == BodyId::GROUND {
            self.warm_start_on::<true>(states)
        } else {
            self.warm_start_on::<false>(states)
        }
    }

    /// `bodies` for the poses, `states` for the velocities.
    pub fn solve(&mut self, bodies: &[Body], states: &mut [State], ctx: &StepContext, use_bias: bool) {
        if self.a == BodyId::GROUND {
            self.solve_on::<true>(bodies, states, ctx, use_bias)
        } else {
            self.solve_on::<false>(bodies, states, ctx, use_bias)
        }
    }

    /// `GROUND`: body A is the ground, which never moves (`BodyId::GROUND`):
    /// its terms are left out, which changes no bit of the result.
    fn warm_start_on<const GROUND: bool>(&self, states: &mut [State]) {
        let (a, b) = (self.a.0 as usize, self.b.0 as usize);
        for cp in self.points() {
            let p = cp.normal_impulse * cp.normal + cp.tangent_impulse * tangent(cp.normal);
            apply::<GROUND>(states, a, b, cp.ra, cp.rb, p);
        }
    }

    fn solve_on<const GROUND: bool>(
        &mut self,
        bodies: &[Body],
        states: &mut [State],
        ctx: &StepContext,
        use_bias: bool,
    ) {
        let (a, b) = (self.a.0 as usize, self.b.0 as usize);
        for i in 0..self.count {
            let cp = &self.points[i];
            let s = separation::<GROUND>(cp, bodies, a, b);
            let (bias, mass_scale, impulse_scale) = if s > 0.0 {
                (s * ctx.inv_h, 1.0, 0.0) // speculative: may close the gap, no more
            } else if use_bias {
                let soft = ctx.contact_soft;
                ((soft.bias_rate * s).max(-ctx.max_push_out_speed), soft.mass_scale, soft.impulse_scale)
            } else {
                (0.0, 1.0, 0.0)
            };
            let vn = relative_velocity::<GROUND>(states, a, b, cp.ra, cp.rb).dot(cp.normal);
            let impulse = -cp.normal_mass * mass_scale * (vn + bias) - impulse_scale * cp.normal_impulse;
            let total = (cp.normal_impulse + impulse).max(0.0);
            let applied = total - cp.normal_impulse;
            let (ra, rb, n) = (cp.ra, cp.rb, cp.normal);
            self.points[i].normal_impulse = total;
            apply::<GROUND>(states, a, b, ra, rb, applied * n);
        }
        for i in 0..self.count {
            let cp = &self.points[i];
            let t = tangent(cp.normal);
            let vt = relative_velocity::<GROUND>(states, a, b, cp.ra, cp.rb).dot(t);
            let max_friction = self.friction * cp.normal_impulse;
            let total = (cp.tangent_impulse - cp.tangent_mass * vt).clamp(-max_friction, max_friction);
            let applied = total - cp.tangent_impulse;
            let (ra, rb) = (cp.ra, cp.rb);
            self.points[i].tangent_impulse = total;
            apply::<GROUND>(states, a, b, ra, rb, applied * t);
        }
    }
}

/// `Contact::current_separation`, body A the ground if `GROUND` (at the
/// origin, unrotated: its anchor is then `0 + local_a`, to the bit).
fn separation<const GROUND: bool>(cp: &ContactPoint, bodies: &[Body], a: usize, b: usize) -> f32 {
    let bb = &bodies[b];
    let on_a = if GROUND {
        Vec2::ZERO + cp.local_a
    } else {
        let ba = &bodies[a];
        ba.p + ba.q.rotate(cp.local_a)
    };
    cp.normal.dot((bb.p + bb.q.rotate(cp.local_b)) - on_a) + cp.adjusted_separation
}

fn tangent(n: Vec2) -> Vec2 {
    Vec2::new(n.y, -n.x)
}

fn effective_mass(a: &Body, b: &Body, ra: Vec2, rb: Vec2, dir: Vec2) -> f32 {
    let rna = cross(ra, dir);
    let rnb = cross(rb, dir);
    a.inv_mass + b.inv_mass + a.inv_inertia * rna * rna + b.inv_inertia * rnb * rnb
}

fn relative_velocity<const GROUND: bool>(states: &[State], a: usize, b: usize, ra: Vec2, rb: Vec2) -> Vec2 {
    let vb = states[b].v + cross_sv(states[b].w, rb);
    if GROUND {
        vb
    } else {
        vb - (states[a].v + cross_sv(states[a].w, ra))
    }
}

fn apply<const GROUND: bool>(states: &mut [State], a: usize, b: usize, ra: Vec2, rb: Vec2, p: Vec2) {
    if !GROUND {
        let ba = &mut states[a];
        ba.v -= ba.inv_mass * p;
        ba.w -= ba.inv_inertia * cross(ra, p);
    }
    let bb = &mut states[b];
    bb.v += bb.inv_mass * p;
    bb.w += bb.inv_inertia * cross(rb, p);
}
