//! The inverse mixer with motor saturation, shared by the `ctbr` and `thrust_torque` action
//! modes: a collective thrust and a body torque to the four signed motor commands.
//!
//! Rotor thrusts `u_i = k2 w_i^2` (N, `>= 0` for a rotor turning its flight direction) give
//! `(T, tau) = A u` with `A` = [`QuadParams::allocation`] (docs/conventions.md), so
//! `u = A^-1 (T, tau)`. `A^-1 (T, 0, 0, 0) = T / 4` per rotor in both layouts, exactly, so
//! zero torque at the hover thrust commands the hover speeds bit for bit.
//!
//! Saturation, with `u_i` limited to `[0, k2 w_max^2]`: the collective thrust is kept as
//! commanded (the thrust maps keep it within `[0, 4 k2 w_max^2]`); the roll and pitch torque
//! is scaled by the largest factor in `[0, 1]` that fits beside it; the yaw torque is then
//! scaled by the largest factor that fits in the room left. Scaling keeps the direction of
//! the roll-pitch torque, which per-motor clipping would turn, and yaw goes first because
//! its authority is the weakest and attitude matters most.

use crate::lanes::LANES;
use crate::params::{QuadParams, THRUST_SIGN};
use nalgebra::Matrix4;

/// The nominal airframe's inverse mixer and motor limits (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Allocator {
    /// Rotor-thrust change per unit torque about body axis `j`, N per N m: `inv[j][i]` for
    /// motor `i` (columns 1..3 of `A^-1`).
    inv: [[f64; 4]; 3],
    /// Largest rotor thrust `k2 w_max^2`, N.
    u_max: f64,
    /// Thrust coefficient `k2`, N s^2.
    k2: f64,
}

impl Allocator {
    /// The allocator of `params` with nominal rotors (`motor_scale` ignored: a controller
    /// does not know of a weak rotor). `params` must be valid (its mixer is invertible).
    pub(crate) fn new(params: &QuadParams) -> Self {
        let mut p = params.clone();
        p.motor_scale = [1.0; 4];
        let a = p.allocation();
        let m = Matrix4::from_fn(|r, c| a[r][c]);
        // A valid airframe has positive arm length and k1, so A is invertible.
        let inv = m.try_inverse().unwrap_or_else(Matrix4::zeros);
        Self {
            inv: std::array::from_fn(|j| std::array::from_fn(|i| inv[(i, j + 1)])),
            u_max: p.max_rotor_thrust(),
            k2: p.k2,
        }
    }

    /// Largest collective thrust, all rotors at `max_motor_speed`, N.
    pub(crate) fn max_thrust(&self) -> f64 {
        4.0 * self.u_max
    }

    /// For each body axis, the largest torque (N m) the rotors can add to the collective
    /// thrust `thrust` (N) without one leaving `[0, u_max]`.
    pub(crate) fn torque_room(&self, thrust: f64) -> [f64; 3] {
        let base = [thrust / 4.0; 4];
        std::array::from_fn(|j| scale_to_fit(&base, &self.inv[j], self.u_max, f64::INFINITY))
    }

    /// Rotor thrusts (N, each in `[0, u_max]`) for collective thrust `thrust` (N, in
    /// `[0, max_thrust]`) and body torque `tau` (N m), saturated as the module docs say.
    #[inline(always)]
    pub(crate) fn rotor_thrusts(&self, thrust: f64, tau: [f64; 3]) -> [f64; 4] {
        let base = [thrust / 4.0; 4];
        let rp: [f64; 4] =
            std::array::from_fn(|i| self.inv[0][i] * tau[0] + self.inv[1][i] * tau[1]);
        let k = scale_to_fit(&base, &rp, self.u_max, 1.0);
        let u: [f64; 4] = std::array::from_fn(|i| base[i] + k * rp[i]);
        let yaw: [f64; 4] = std::array::from_fn(|i| self.inv[2][i] * tau[2]);
        let k = scale_to_fit(&u, &yaw, self.u_max, 1.0);
        std::array::from_fn(|i| (u[i] + k * yaw[i]).clamp(0.0, self.u_max))
    }

    /// Signed motor commands (rad/s) for rotor thrusts `u` (N, `>= 0`).
    #[inline(always)]
    pub(crate) fn speeds(&self, u: [f64; 4]) -> [f64; 4] {
        std::array::from_fn(|i| THRUST_SIGN[i] * (u[i] / self.k2).sqrt())
    }

    /// [`Allocator::rotor_thrusts`] then [`Allocator::speeds`] for the first `lanes` lanes
    /// of lane-major setpoints `sp` (thrust N in `sp[0]`, torque N m in `sp[1..4]`), into
    /// lane-major commands `cmd`.
    #[inline(always)]
    pub(crate) fn speeds_block(
        &self,
        sp: &[[f64; LANES]; 4],
        lanes: usize,
        cmd: &mut [[f64; LANES]; 4],
    ) {
        for l in 0..lanes {
            let u = self.rotor_thrusts(sp[0][l], [sp[1][l], sp[2][l], sp[3][l]]);
            let w = self.speeds(u);
            for (c, w) in w.iter().enumerate() {
                cmd[c][l] = *w;
            }
        }
    }
}

/// The largest `k` in `[0, cap]` with every `base[i] + k d[i]` in `[0, u_max]`, for `base`
/// within those bounds.
#[inline(always)]
fn scale_to_fit(base: &[f64; 4], d: &[f64; 4], u_max: f64, cap: f64) -> f64 {
    let mut k = cap;
    for i in 0..4 {
        if d[i] > 0.0 {
            k = k.min((u_max - base[i]) / d[i]);
        } else if d[i] < 0.0 {
            k = k.min(base[i] / -d[i]);
        }
    }
    k.max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Layout;

    /// `(T, tau)` that signed motor speeds `w` produce, by the airframe's mixer.
    fn wrench(p: &QuadParams, w: [f64; 4]) -> [f64; 4] {
        let m = p.mixer();
        std::array::from_fn(|r| (0..4).map(|i| m[r][i] * w[i].abs() * w[i]).sum())
    }

    #[test]
    fn unsaturated_torque_is_exact_in_both_layouts() {
        for layout in [Layout::Plus, Layout::X] {
            for p in [QuadParams::generic(), QuadParams::crazyflie()] {
                let p = QuadParams { layout, ..p };
                let a = Allocator::new(&p);
                let t = p.hover_thrust();
                let room = a.torque_room(t);
                let tau = [0.2 * room[0], -0.3 * room[1], 0.4 * room[2]];
                let got = wrench(&p, a.speeds(a.rotor_thrusts(t, tau)));
                for (g, want) in got.iter().zip([t, tau[0], tau[1], tau[2]]) {
                    assert!((g - want).abs() <= 1e-12 * t.max(1.0), "{got:?} vs {tau:?}");
                }
            }
        }
    }

    #[test]
    fn hover_thrust_without_torque_gives_the_hover_speeds_exactly() {
        for p in [QuadParams::generic(), QuadParams::crazyflie()] {
            let a = Allocator::new(&p);
            let w = a.speeds(a.rotor_thrusts(p.hover_thrust(), [0.0; 3]));
            assert_eq!(w, p.hover_speeds());
        }
    }

    #[test]
    fn saturation_keeps_thrust_and_limits_then_yaw_gives_way() {
        let p = QuadParams::generic();
        let a = Allocator::new(&p);
        let t = p.hover_thrust();
        let room = a.torque_room(t);
        // Twice the roll room: roll is halved, which stops motor 4; the yaw asked for would
        // slow motors 2 and 4, so it has no room left.
        let u = a.rotor_thrusts(t, [2.0 * room[0], 0.0, -10.0 * room[2]]);
        assert!(u.iter().all(|&u| (0.0..=a.u_max).contains(&u)));
        let w = wrench(&p, a.speeds(u));
        assert!((w[0] - t).abs() < 1e-12 * t, "thrust kept: {w:?}");
        assert!((w[1] - room[0]).abs() < 1e-9, "roll scaled to fit: {w:?}");
        assert!(w[3].abs() < 1e-9, "no room for yaw: {w:?}");
        // At full thrust no torque fits; the thrust stays.
        let u = a.rotor_thrusts(a.max_thrust(), [1.0, -1.0, 1.0]);
        assert_eq!(u, [a.u_max; 4]);
        let u = a.rotor_thrusts(0.0, [1.0, -1.0, 1.0]);
        assert_eq!(u, [0.0; 4]);
    }
}
