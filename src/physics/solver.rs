//! The step's settings and what a step derives from them once: the world's
//! configuration, the per-step context (Box2D's `b2StepContext`) and soft
//! constraints (Box2D v3's `b2MakeSoft`, after Catto's "Solver2D").
//!
//! A constraint C with stiffness given as a frequency and a damping ratio
//! becomes three coefficients for one substep of length h:
//!   ω = 2π·hertz,  a1 = 2ζ + hω,  a2 = hω·a1,  a3 = 1 / (1 + a2)
//!   bias_rate = ω / a1,  mass_scale = a2·a3,  impulse_scale = a3
//! and the impulse is  λ = −m_eff·mass_scale·(Ċ + bias_rate·C) − impulse_scale·λ_acc.
//! None of them depends on the bodies' masses, so one setting suits a 60 kg
//! torso and a 1 kg foot alike.

use crate::math::{Vec2, PI};

/// A world's physical constants and solver settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldConfig {
    /// Gravitational acceleration, m/s².
    pub gravity: Vec2,
    /// The fixed step, seconds (the seed's 0.01 s).
    pub dt: f32,
    /// Solver substeps per step (at least one is taken).
    pub substeps: u32,
    /// Contact stiffness, Hz (capped at a quarter of the substep rate); soft
    /// joints get twice it. Box2D v3's default is 30 Hz; here 60.
    pub contact_hertz: f32,
    /// Contact damping ratio ζ (Box2D v3's default, 10).
    pub contact_damping_ratio: f32,
    /// Soft joints' damping ratio ζ (Box2D v3's default, 2).
    pub joint_damping_ratio: f32,
    /// Cap on the speed at which overlap is pushed out, m/s.
    pub max_push_out_speed: f32,
    /// Contacts are made this far ahead of touching (speculative margin), m.
    pub contact_margin: f32,
    /// Last-resort clamp on each body's speed so nothing explodes (seed §10), m/s.
    pub max_linear_speed: f32,
    /// The same clamp on angular speed, rad/s.
    pub max_angular_speed: f32,
    /// Per-body clamp on the force accumulated for one step (seed §9), N.
    pub max_force: f32,
    /// The same clamp on torque, N·m.
    pub max_torque: f32,
}

impl Default for WorldConfig {
    fn default() -> WorldConfig {
        WorldConfig {
            gravity: Vec2::new(0.0, -9.81),
            dt: crate::tick::DT,
            substeps: 4,
            contact_hertz: 60.0,
            contact_damping_ratio: 10.0,
            joint_damping_ratio: 2.0,
            max_push_out_speed: 3.0,
            contact_margin: 0.02,
            max_linear_speed: 50.0,
            max_angular_speed: 100.0,
            max_force: 20_000.0,
            max_torque: 2_000.0,
        }
    }
}

/// Everything a step derives from the config once (Box2D's `b2StepContext`).
pub struct StepContext {
    /// The substep's length, s.
    pub h: f32,
    /// Its inverse, 1/s.
    pub inv_h: f32,
    /// Contacts' softness at the (capped) contact stiffness.
    pub contact_soft: Softness,
    /// Soft joint constraints' softness, at twice the contact stiffness.
    pub joint_soft: Softness,
    /// Cap on the speed at which overlap is pushed out, m/s.
    pub max_push_out_speed: f32,
}

impl StepContext {
    pub(crate) fn new(config: &WorldConfig) -> StepContext {
        let substeps = config.substeps.max(1);
        let h = config.dt / substeps as f32;
        // Keep springs at or below a quarter of the substep rate.
        let contact_hertz = config.contact_hertz.min(0.25 / h);
        StepContext {
            h,
            inv_h: 1.0 / h,
            contact_soft: Softness::new(contact_hertz, config.contact_damping_ratio, h),
            joint_soft: Softness::new(2.0 * contact_hertz, config.joint_damping_ratio, h),
            max_push_out_speed: config.max_push_out_speed,
        }
    }
}

/// A soft constraint's three coefficients for one substep (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Softness {
    /// Velocity bias per unit of position error C (bias = bias_rate·C), 1/s.
    pub bias_rate: f32,
    /// Scales the effective mass (1 for a rigid constraint).
    pub mass_scale: f32,
    /// Scales the accumulated impulse taken off each iteration (0 for rigid).
    pub impulse_scale: f32,
}

impl Softness {
    /// The coefficients for stiffness `hertz` (Hz), damping ratio `zeta` and
    /// substep `h` (s); `hertz` ≤ 0 gives the rigid setting.
    pub fn new(hertz: f32, zeta: f32, h: f32) -> Softness {
        if hertz <= 0.0 {
            return Softness { bias_rate: 0.0, mass_scale: 1.0, impulse_scale: 0.0 };
        }
        let omega = 2.0 * PI * hertz;
        let a1 = 2.0 * zeta + h * omega;
        let a2 = h * omega * a1;
        let a3 = 1.0 / (1.0 + a2);
        Softness { bias_rate: omega / a1, mass_scale: a2 * a3, impulse_scale: a3 }
    }

    /// The rigid, bias-free setting used by the relax pass.
    pub const RIGID: Softness = Softness { bias_rate: 0.0, mass_scale: 1.0, impulse_scale: 0.0 };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stiffer_springs_push_harder_and_the_limits_are_sane() {
        let h = 0.0025;
        let soft = Softness::new(30.0, 10.0, h);
        let stiff = Softness::new(60.0, 2.0, h);
        assert!(stiff.bias_rate > soft.bias_rate);
        for s in [soft, stiff] {
            assert!(s.mass_scale > 0.0 && s.mass_scale < 1.0);
            assert!((s.mass_scale + s.impulse_scale - 1.0).abs() < 1e-6);
        }
    }
}
