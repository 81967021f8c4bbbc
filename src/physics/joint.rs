//! Revolute joints: a point constraint, optional angle limits, and an
//! optional PD servo, solved as soft velocity constraints (Box2D v3).

use crate::math::{cross, cross_sv, wrap_angle, Vec2, PI};
use crate::physics::body::{Body, BodyId};
use crate::physics::solver::{Softness, StepContext};

/// Index of a joint in its world, in the order joints were added.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct JointId(pub u32);

/// What a revolute joint joins and where: `World::add_joint` builds it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointDef {
    /// The parent.
    pub body_a: BodyId,
    /// The child.
    pub body_b: BodyId,
    /// The joint's point in the parent's frame, m.
    pub local_anchor_a: Vec2,
    /// The joint's point in the child's frame, m.
    pub local_anchor_b: Vec2,
    /// angle(B) − angle(A) at which the joint angle reads zero, rad.
    pub reference_angle: f32,
    /// Lower and upper joint angle, radians.
    pub limits: Option<(f32, f32)>,
}

/// How a joint servo turns its gains into torque.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MotorModel {
    /// The seed's eq. 7-1 at the current state: τ = kp·(q̄ − q) − kd·q̇.
    ExplicitPd,
    /// Stable PD (Tan, Liu, Turk 2011) for one joint alone: the same law
    /// evaluated at the end of the substep, τ = kp·(q̄ − q − h·q̇′) − kd·q̇′
    /// with q̇′ = q̇ + h·k·τ and k the joint's axial inverse inertia, as if
    /// its two links were free. Solving for τ:
    ///   τ = (kp·(q̄ − q) − (kd + h·kp)·q̇) / (1 + h·k·(kd + h·kp)).
    /// It stays stable at gains where the explicit law explodes, but a
    /// joint under load keeps only 1 / (1 + h·k·(kd + h·kp)) of its
    /// stiffness: about a ninth for a planted knee, a third for a hip.
    #[default]
    StablePd,
    /// The same law with q̇′ the speed that everything acting on the links
    /// leaves (gravity, contacts, the other joints): an implicit joint
    /// spring, solved as a soft angular constraint among the others
    /// (Catto's soft constraints; Box2D v3's joint spring, with absolute
    /// gains). Per substep its impulse P satisfies
    ///   Ċ′ + kp/(kd + h·kp)·C + P/(h·(kd + h·kp)) = 0,  C = q − q̄,
    /// clamped to ±max_torque·h. As stable, and a load meets the full kp.
    JointSpring,
}

impl MotorModel {
    /// Every law, in the order of `name`'s list.
    pub const ALL: [MotorModel; 3] = [MotorModel::StablePd, MotorModel::ExplicitPd, MotorModel::JointSpring];

    /// The law's name in scenarios, scripts and the CLI.
    pub fn name(self) -> &'static str {
        match self {
            MotorModel::StablePd => "stable_pd",
            MotorModel::ExplicitPd => "explicit_pd",
            MotorModel::JointSpring => "joint_spring",
        }
    }

    /// The law called `name`, if any.
    pub fn from_name(name: &str) -> Option<MotorModel> {
        MotorModel::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// A PD servo evaluated at every substep, clamped to ±max_torque and
/// applied +τ to the child, −τ to the parent. Evaluating it at the substep
/// rate rather than once per 100 Hz tick keeps light links (feet, hands)
/// stable at useful gains.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointMotor {
    /// The joint angle the servo drives towards, rad.
    pub target_angle: f32,
    /// Stiffness, N·m/rad.
    pub kp: f32,
    /// Damping, N·m·s/rad.
    pub kd: f32,
    /// The most torque it applies, N·m; 0 or less switches the servo off.
    pub max_torque: f32,
    /// How the gains become torque.
    pub model: MotorModel,
}

/// A revolute joint in a world: its definition, servo and warm-start state.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    pub(crate) def: JointDef,
    pub(crate) motor: JointMotor,
    /// Accumulated impulses, kept across steps for warm starting.
    pub(crate) linear_impulse: Vec2,
    pub(crate) lower_impulse: f32,
    pub(crate) upper_impulse: f32,
    /// The joint spring's impulse this substep (warm started).
    pub(crate) spring_impulse: f32,
}

impl Joint {
    pub(crate) fn new(def: JointDef) -> Joint {
        Joint {
            def,
            motor: JointMotor::default(),
            linear_impulse: Vec2::ZERO,
            lower_impulse: 0.0,
            upper_impulse: 0.0,
            spring_impulse: 0.0,
        }
    }

    /// What the joint was built from.
    pub fn def(&self) -> &JointDef {
        &self.def
    }

    /// The joint's current servo.
    pub fn motor(&self) -> &JointMotor {
        &self.motor
    }

    fn ids(&self) -> (usize, usize) {
        (self.def.body_a.0 as usize, self.def.body_b.0 as usize)
    }

    /// The joint angle, rad in [-π, π): relative rotation of the child less the reference.
    pub fn angle(&self, bodies: &[Body]) -> f32 {
        let (a, b) = self.ids();
        wrap_angle(bodies[a].q.angle_to(bodies[b].q) - self.def.reference_angle)
    }

    /// The child's angular velocity relative to the parent's, rad/s.
    pub fn angular_speed(&self, bodies: &[Body]) -> f32 {
        let (a, b) = self.ids();
        bodies[b].w - bodies[a].w
    }

    /// The joint's position in the world (its anchor on the parent).
    pub fn anchor(&self, bodies: &[Body]) -> Vec2 {
        bodies[self.def.body_a.0 as usize].transform().apply(self.def.local_anchor_a)
    }

    /// Distance between the two anchor points in the world (the drift), m.
    pub fn separation(&self, bodies: &[Body]) -> f32 {
        let (a, b) = self.ids();
        let pa = bodies[a].transform().apply(self.def.local_anchor_a);
        let pb = bodies[b].transform().apply(self.def.local_anchor_b);
        (pb - pa).length()
    }

    /// Applies the explicit and stable PD laws' torque ahead of the solve
    /// (the spring is solved in it); `angle` is this joint's current angle
    /// (computed once per substep).
    pub(crate) fn apply_motor(&self, bodies: &mut [Body], angle: f32, h: f32) {
        let m = &self.motor;
        if m.max_torque <= 0.0 {
            return;
        }
        let (a, b) = self.ids();
        let error = wrap_angle(m.target_angle - angle);
        let q_dot = self.angular_speed(bodies);
        let tau = match m.model {
            MotorModel::ExplicitPd => m.kp * error - m.kd * q_dot,
            MotorModel::StablePd => {
                // k: the axial inverse inertia, 1/I_parent + 1/I_child.
                let k = bodies[a].inv_inertia + bodies[b].inv_inertia;
                let d = m.kd + h * m.kp;
                (m.kp * error - d * q_dot) / (1.0 + h * k * d)
            }
            MotorModel::JointSpring => return,
        }
        .clamp(-m.max_torque, m.max_torque);
        bodies[a].w -= h * bodies[a].inv_inertia * tau;
        bodies[b].w += h * bodies[b].inv_inertia * tau;
    }

    /// The anchors relative to each body's centre, rotated as the bodies
    /// are now: valid until the next position update.
    pub(crate) fn anchors(&self, bodies: &[Body]) -> (Vec2, Vec2) {
        let (a, b) = self.ids();
        (bodies[a].q.rotate(self.def.local_anchor_a), bodies[b].q.rotate(self.def.local_anchor_b))
    }

    /// `(ra, rb)`: `anchors` since the bodies last moved.
    pub(crate) fn warm_start(&self, bodies: &mut [Body], (ra, rb): (Vec2, Vec2)) {
        let (a, b) = self.ids();
        let p = self.linear_impulse;
        let axial = self.lower_impulse - self.upper_impulse + self.spring_impulse;
        let (ma, ia, mb, ib) = masses(bodies, a, b);
        bodies[a].v -= ma * p;
        bodies[a].w -= ia * (cross(ra, p) + axial);
        bodies[b].v += mb * p;
        bodies[b].w += ib * (cross(rb, p) + axial);
    }

    /// `(ra, rb)`: `anchors` since the bodies last moved.
    pub(crate) fn solve(
        &mut self,
        bodies: &mut [Body],
        ctx: &StepContext,
        angle: f32,
        (ra, rb): (Vec2, Vec2),
        use_bias: bool,
    ) {
        let (a, b) = self.ids();
        let (ma, ia, mb, ib) = masses(bodies, a, b);
        let (mut va, mut wa) = (bodies[a].v, bodies[a].w);
        let (mut vb, mut wb) = (bodies[b].v, bodies[b].w);

        let m = self.motor;
        let damping = m.kd + ctx.h * m.kp;
        if m.model == MotorModel::JointSpring && m.max_torque > 0.0 && damping > 0.0 && ia + ib > 0.0 {
            let compliance = 1.0 / (ctx.h * damping);
            let c = -wrap_angle(m.target_angle - angle);
            let impulse = -(wb - wa + m.kp / damping * c + compliance * self.spring_impulse) / (ia + ib + compliance);
            let cap = m.max_torque * ctx.h;
            let total = (self.spring_impulse + impulse).clamp(-cap, cap);
            let applied = total - self.spring_impulse;
            self.spring_impulse = total;
            wa -= ia * applied;
            wb += ib * applied;
        } else {
            self.spring_impulse = 0.0;
        }

        if let Some((lower, upper)) = self.def.limits {
            let angle = unwrapped_about(angle, 0.5 * (lower + upper));
            let axial_mass = if ia + ib > 0.0 { 1.0 / (ia + ib) } else { 0.0 };
            // Lower limit: C = angle − lower ≥ 0. Upper: C = upper − angle ≥ 0.
            for (c, sign, acc) in
                [(angle - lower, 1.0, &mut self.lower_impulse), (upper - angle, -1.0, &mut self.upper_impulse)]
            {
                let soft = if c > 0.0 {
                    None // not yet at the limit: only stop it from crossing this substep
                } else if use_bias {
                    Some(ctx.joint_soft)
                } else {
                    Some(Softness::RIGID)
                };
                let (bias, mass_scale, impulse_scale) = match soft {
                    None => (c * ctx.inv_h, 1.0, 0.0),
                    Some(s) => (s.bias_rate * c, s.mass_scale, s.impulse_scale),
                };
                let cdot = sign * (wb - wa);
                let impulse = -axial_mass * mass_scale * (cdot + bias) - impulse_scale * *acc;
                let new_acc = (*acc + impulse).max(0.0);
                let applied = new_acc - *acc;
                *acc = new_acc;
                wa -= sign * ia * applied;
                wb += sign * ib * applied;
            }
        }

        // Point constraint: the anchors move together. Solved rigid (no soft
        // bias): a soft point constraint keeps a separation that grows with the
        // load, and a 60 kg body standing on a 1 kg foot is a big load. What
        // drift the velocity solve leaves, `project_positions` removes.
        let cdot = vb + cross_sv(wb, rb) - va - cross_sv(wa, ra);
        let impulse = -solve_point((ma, ia, mb, ib), ra, rb, cdot);
        self.linear_impulse += impulse;
        va -= ma * impulse;
        wa -= ia * cross(ra, impulse);
        vb += mb * impulse;
        wb += ib * cross(rb, impulse);

        bodies[a].v = va;
        bodies[a].w = wa;
        bodies[b].v = vb;
        bodies[b].w = wb;
    }

    /// Moves the two bodies so the anchors coincide, weighted by mass (the
    /// position pass of Box2D v2.4). Soft constraints leave a separation that
    /// grows with the load; this pass, run after the substeps, bounds it.
    /// Returns the separation it found; below `tolerance` it leaves it be.
    pub(crate) fn project_positions(&self, bodies: &mut [Body], tolerance: f32) -> f32 {
        let (a, b) = self.ids();
        let (ma, ia, mb, ib) = masses(bodies, a, b);
        let ra = bodies[a].q.rotate(self.def.local_anchor_a);
        let rb = bodies[b].q.rotate(self.def.local_anchor_b);
        let c = (bodies[b].p + rb) - (bodies[a].p + ra);
        let separation = c.length();
        if separation < tolerance {
            return separation;
        }
        let p = -solve_point((ma, ia, mb, ib), ra, rb, c);
        bodies[a].p -= ma * p;
        bodies[a].q = bodies[a].q.integrate(-ia * cross(ra, p));
        bodies[b].p += mb * p;
        bodies[b].q = bodies[b].q.integrate(ib * cross(rb, p));
        separation
    }
}

/// `angle` (in −π…π) taken within π of `mid`, the middle of a joint's
/// range, so that the wrap lies opposite the range. A shoulder may rise to
/// 180°, where the angle wraps: without this an arm swung 5° past it would
/// read as −175°, far below the lower limit, and the limit would drive it
/// the long way round.
/// Unchanged, to the bit, for angles already within π of `mid`.
fn unwrapped_about(angle: f32, mid: f32) -> f32 {
    if (angle - mid).abs() > PI {
        mid + wrap_angle(angle - mid)
    } else {
        angle
    }
}

/// K⁻¹·rhs for the point constraint's 2×2 effective mass matrix
///   K = [mA+mB+iA·rA.y²+iB·rB.y²,  −iA·rA.x·rA.y−iB·rB.x·rB.y]
///       [symmetric,                 mA+mB+iA·rA.x²+iB·rB.x²  ]
/// (zero when both bodies are static).
fn solve_point((ma, ia, mb, ib): (f32, f32, f32, f32), ra: Vec2, rb: Vec2, rhs: Vec2) -> Vec2 {
    let k11 = ma + mb + ra.y * ra.y * ia + rb.y * rb.y * ib;
    let k12 = -ra.y * ra.x * ia - rb.y * rb.x * ib;
    let k22 = ma + mb + ra.x * ra.x * ia + rb.x * rb.x * ib;
    let det = k11 * k22 - k12 * k12;
    let inv_det = if det != 0.0 { 1.0 / det } else { 0.0 };
    Vec2::new(inv_det * (k22 * rhs.x - k12 * rhs.y), inv_det * (k11 * rhs.y - k12 * rhs.x))
}

fn masses(bodies: &[Body], a: usize, b: usize) -> (f32, f32, f32, f32) {
    (bodies[a].inv_mass, bodies[a].inv_inertia, bodies[b].inv_mass, bodies[b].inv_inertia)
}
