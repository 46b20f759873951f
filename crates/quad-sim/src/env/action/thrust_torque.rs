//! Action mode `thrust_torque`: collective thrust and body torques, held for the env step
//! and turned into motor commands once per step by the inverse mixer (`allocate.rs`),
//! which produces the commanded torque exactly unless a rotor saturates.

use super::allocate::Allocator;
use crate::batch::QuadBatch;
use crate::lanes::LANES;
use crate::params::QuadParams;

/// The default torque of action +1 per axis, N m: the largest torque the nominal rotors of
/// `params` (allocator `alloc`) can add at hover thrust.
pub(super) fn default_max_torque(alloc: &Allocator, params: &QuadParams) -> [f64; 3] {
    alloc.torque_room(params.hover_thrust())
}

/// Holds the motor commands of the first `lanes` instances of block `b` of `batch` for
/// their lane-major setpoints `sp` (thrust N in `sp[0]`, torque N m in `sp[1..4]`).
#[inline(always)]
pub(super) fn command_block(
    alloc: &Allocator,
    batch: &mut QuadBatch,
    b: usize,
    sp: &[[f64; LANES]; 4],
    lanes: usize,
) {
    let mut cmd = [[0.0; LANES]; 4];
    alloc.speeds_block(sp, lanes, &mut cmd);
    batch.set_command_block(b, &cmd, lanes);
}
