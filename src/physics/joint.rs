//! Revolute joints: a point constraint, optional angle limits, and an
//! optional PD servo, solved as soft velocity constraints (Box2D v3).

use crate::math::{cross, cross_sv, wrap_angle, Rot, Vec2, PI};
use crate::physics::body::{Body, BodyId, State};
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

    /// What the substeps need of this joint, computed once a step (Box2D
    /// v3's joint prepare): the bodies' masses, and the servo's and the
    /// limits' coefficients for substep `h`.
    pub(crate) fn prepare(&self, bodies: &[Body], h: f32) -> Prepared {
        let (a, b) = self.ids();
        let (ma, ia, mb, ib) = masses(bodies, a, b);
        let m = &self.motor;
        let servo = if m.max_torque <= 0.0 {
            Servo::Off
        } else {
            match m.model {
                MotorModel::ExplicitPd => Servo::Explicit,
                MotorModel::StablePd => {
                    // ia + ib: the axial inverse inertia, 1/I_parent + 1/I_child.
                    let d = m.kd + h * m.kp;
                    Servo::Stable { d, denominator: 1.0 + h * (ia + ib) * d }
                }
                MotorModel::JointSpring => {
                    let damping = m.kd + h * m.kp;
                    if damping > 0.0 && ia + ib > 0.0 {
                        let compliance = 1.0 / (h * damping);
                        Servo::Spring {
                            rate: m.kp / damping,
                            compliance,
                            denominator: ia + ib + compliance,
                            cap: m.max_torque * h,
                        }
                    } else {
                        Servo::Off
                    }
                }
            }
        };
        let limits = self.def.limits.map(|(lower, upper)| Limits {
            lower,
            upper,
            mid: 0.5 * (lower + upper),
            axial_mass: if ia + ib > 0.0 { 1.0 / (ia + ib) } else { 0.0 },
        });
        Prepared { a, b, ma, ia, mb, ib, servo, limits }
    }

    /// `angle` carried through a position update of substep `h`: the
    /// joint's angle now, without the atan2 (`angle` recomputes it).
    pub(crate) fn turned(&self, p: &Prepared, states: &[State], angle: f32, h: f32) -> f32 {
        wrap_angle(angle + Rot::integrated_angle(h * states[p.b].w) - Rot::integrated_angle(h * states[p.a].w))
    }

    /// The joint's anchors and point-constraint mass at the bodies' current
    /// poses: valid until they next move.
    #[inline]
    pub(crate) fn frame(&self, bodies: &[Body], p: &Prepared) -> Frame {
        let ra = bodies[p.a].q.rotate(self.def.local_anchor_a);
        let rb = bodies[p.b].q.rotate(self.def.local_anchor_b);
        Frame { ra, rb, k: PointMass::new((p.ma, p.ia, p.mb, p.ib), ra, rb) }
    }

    /// Applies the explicit and stable PD laws' torque ahead of the solve
    /// (the spring is solved in it); `angle` is this joint's current angle.
    pub(crate) fn apply_motor(&self, p: &Prepared, states: &mut [State], angle: f32, h: f32) {
        let m = &self.motor;
        let error = || wrap_angle(m.target_angle - angle);
        let q_dot = states[p.b].w - states[p.a].w;
        let tau = match p.servo {
            Servo::Explicit => m.kp * error() - m.kd * q_dot,
            Servo::Stable { d, denominator } => (m.kp * error() - d * q_dot) / denominator,
            Servo::Off | Servo::Spring { .. } => return,
        }
        .clamp(-m.max_torque, m.max_torque);
        states[p.a].w -= h * p.ia * tau;
        states[p.b].w += h * p.ib * tau;
    }

    /// Applies last substep's impulses again at the frame's anchors.
    pub(crate) fn warm_start(&self, p: &Prepared, states: &mut [State], f: &Frame) {
        let imp = self.linear_impulse;
        let axial = self.lower_impulse - self.upper_impulse + self.spring_impulse;
        states[p.a].v -= p.ma * imp;
        states[p.a].w -= p.ia * (cross(f.ra, imp) + axial);
        states[p.b].v += p.mb * imp;
        states[p.b].w += p.ib * (cross(f.rb, imp) + axial);
    }

    /// One sequential-impulse pass over the servo's spring, the limits and
    /// the point constraint; `angle` and `f` are at the bodies' current poses.
    pub(crate) fn solve(
        &mut self,
        p: &Prepared,
        states: &mut [State],
        ctx: &StepContext,
        angle: f32,
        f: &Frame,
        use_bias: bool,
    ) {
        let (ia, ib) = (p.ia, p.ib);
        let (mut va, mut wa) = (states[p.a].v, states[p.a].w);
        let (mut vb, mut wb) = (states[p.b].v, states[p.b].w);

        if let Servo::Spring { rate, compliance, denominator, cap } = p.servo {
            let c = -wrap_angle(self.motor.target_angle - angle);
            let impulse = -(wb - wa + rate * c + compliance * self.spring_impulse) / denominator;
            let total = (self.spring_impulse + impulse).clamp(-cap, cap);
            let applied = total - self.spring_impulse;
            self.spring_impulse = total;
            wa -= ia * applied;
            wb += ib * applied;
        } else {
            self.spring_impulse = 0.0;
        }

        if let Some(l) = p.limits {
            let angle = unwrapped_about(angle, l.mid);
            // Lower limit: C = angle − lower ≥ 0. Upper: C = upper − angle ≥ 0.
            let applied = limit_row(&l, ctx, use_bias, angle - l.lower, wb - wa, &mut self.lower_impulse);
            wa -= ia * applied;
            wb += ib * applied;
            let applied = limit_row(&l, ctx, use_bias, l.upper - angle, -(wb - wa), &mut self.upper_impulse);
            wa += ia * applied;
            wb -= ib * applied;
        }

        // Point constraint: the anchors move together. Solved rigid (no soft
        // bias): a soft point constraint keeps a separation that grows with the
        // load, and a 60 kg body standing on a 1 kg foot is a big load. What
        // drift the velocity solve leaves, `project_positions` removes.
        let cdot = vb + cross_sv(wb, f.rb) - va - cross_sv(wa, f.ra);
        let impulse = -f.k.solve(cdot);
        self.linear_impulse += impulse;
        va -= p.ma * impulse;
        wa -= ia * cross(f.ra, impulse);
        vb += p.mb * impulse;
        wb += ib * cross(f.rb, impulse);

        states[p.a].v = va;
        states[p.a].w = wa;
        states[p.b].v = vb;
        states[p.b].w = wb;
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
        let p = -PointMass::new((ma, ia, mb, ib), ra, rb).solve(c);
        bodies[a].p -= ma * p;
        bodies[a].q = bodies[a].q.integrate(-ia * cross(ra, p));
        bodies[b].p += mb * p;
        bodies[b].q = bodies[b].q.integrate(ib * cross(rb, p));
        separation
    }
}

/// One side of a joint's limits: C ≥ 0 closing at `cdot`, the side's
/// accumulated impulse `acc`; returns the impulse applied.
#[inline(always)]
fn limit_row(l: &Limits, ctx: &StepContext, use_bias: bool, c: f32, cdot: f32, acc: &mut f32) -> f32 {
    let impulse = if c > 0.0 {
        // Not yet at the limit: only stop it from crossing this substep.
        -l.axial_mass * (cdot + c * ctx.inv_h)
    } else {
        let s = if use_bias { ctx.joint_soft } else { Softness::RIGID };
        -l.axial_mass * s.mass_scale * (cdot + s.bias_rate * c) - s.impulse_scale * *acc
    };
    let new_acc = (*acc + impulse).max(0.0);
    let applied = new_acc - *acc;
    *acc = new_acc;
    applied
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

/// The point constraint's 2×2 effective mass matrix at one pair of anchors
///   K = [mA+mB+iA·rA.y²+iB·rB.y²,  −iA·rA.x·rA.y−iB·rB.x·rB.y]
///       [symmetric,                 mA+mB+iA·rA.x²+iB·rB.x²  ]
/// with its determinant's inverse (zero when both bodies are static).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct PointMass {
    k11: f32,
    k12: f32,
    k22: f32,
    inv_det: f32,
}

impl PointMass {
    fn new((ma, ia, mb, ib): (f32, f32, f32, f32), ra: Vec2, rb: Vec2) -> PointMass {
        let k11 = ma + mb + ra.y * ra.y * ia + rb.y * rb.y * ib;
        let k12 = -ra.y * ra.x * ia - rb.y * rb.x * ib;
        let k22 = ma + mb + ra.x * ra.x * ia + rb.x * rb.x * ib;
        let det = k11 * k22 - k12 * k12;
        PointMass { k11, k12, k22, inv_det: if det != 0.0 { 1.0 / det } else { 0.0 } }
    }

    /// K⁻¹·rhs.
    fn solve(&self, rhs: Vec2) -> Vec2 {
        let PointMass { k11, k12, k22, inv_det } = *self;
        Vec2::new(inv_det * (k22 * rhs.x - k12 * rhs.y), inv_det * (k11 * rhs.y - k12 * rhs.x))
    }
}

/// A joint as this step's substeps solve it (`Joint::prepare`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Prepared {
    a: usize,
    b: usize,
    ma: f32,
    ia: f32,
    mb: f32,
    ib: f32,
    servo: Servo,
    limits: Option<Limits>,
}

/// The servo's law with its coefficients for the substep.
#[derive(Clone, Copy, Debug)]
enum Servo {
    Off,
    Explicit,
    /// τ = (kp·error − d·q̇) / denominator.
    Stable {
        d: f32,
        denominator: f32,
    },
    /// See `MotorModel::JointSpring`: rate = kp/(kd + h·kp), compliance =
    /// 1/(h·(kd + h·kp)), cap = max_torque·h.
    Spring {
        rate: f32,
        compliance: f32,
        denominator: f32,
        cap: f32,
    },
}

#[derive(Clone, Copy, Debug)]
struct Limits {
    lower: f32,
    upper: f32,
    mid: f32,
    axial_mass: f32,
}

/// A joint's anchors relative to each body's centre, rotated as the bodies
/// are at one pose, and the point constraint's mass there.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Frame {
    ra: Vec2,
    rb: Vec2,
    k: PointMass,
}

fn masses(bodies: &[Body], a: usize, b: usize) -> (f32, f32, f32, f32) {
    (bodies[a].inv_mass, bodies[a].inv_inertia, bodies[b].inv_mass, bodies[b].inv_inertia)
}
