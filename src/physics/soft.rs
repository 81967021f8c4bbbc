//! Soft constraints (Box2D v3's `b2MakeSoft`, after Catto's "Solver2D").
//!
//! A constraint C with stiffness given as a frequency and a damping ratio
//! becomes three coefficients for one substep of length h:
//!   ω = 2π·hertz,  a1 = 2ζ + hω,  a2 = hω·a1,  a3 = 1 / (1 + a2)
//!   bias_rate = ω / a1,  mass_scale = a2·a3,  impulse_scale = a3
//! and the impulse is  λ = −m_eff·mass_scale·(Ċ + bias_rate·C) − impulse_scale·λ_acc.
//! None of them depends on the bodies' masses, so one setting suits a 60 kg
//! torso and a 1 kg foot alike.

use crate::math::PI;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Softness {
    pub bias_rate: f32,
    pub mass_scale: f32,
    pub impulse_scale: f32,
}

impl Softness {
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
