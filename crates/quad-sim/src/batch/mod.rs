//! `QuadBatch`: N quadcopters as struct-of-arrays, stepped in parallel.
//!
//! Storage: one contiguous `Vec<f64>` per quantity (position, velocity, rotation, body rates,
//! motor speeds, battery state of charge, commands, external force, coefficients; the
//! external torque once one is set). Inside each buffer instances are
//! grouped in blocks of [`LANES`]: component `c` of instance `i` lives at
//! `((i / LANES) * dim + c) * LANES + i % LANES`, so one component of eight neighbouring
//! instances is one contiguous SIMD vector. The tail of the last block is padding that holds a
//! hovering quadcopter and is never reported.
//!
//! Shared parameters: while every instance has the same airframe (no domain randomisation),
//! the batch keeps one copy of the parameters and one block of coefficients, read by every
//! block: 832 bytes less per instance and coefficient loads that stay in L1. The first
//! [`QuadBatch::set_params`] with different parameters gives every instance its own copy.
//! Both layouts hold the same numbers, so trajectories do not depend on which is in use.
//!
//! Determinism: every instance is computed by the same sequence of IEEE operations whatever
//! its lane, block, chunk or thread (no FMA contraction, no reductions across instances), so
//! trajectories are bitwise independent of N and of the thread count.

/// The batch's whole buffers as [`Chunks`](blocks::Chunks), built from field borrows so that
/// the pool and coefficients can be borrowed beside them (a method would borrow all of
/// `self`).
macro_rules! whole_chunks {
    ($s:ident, $rows:expr) => {
        $crate::batch::blocks::Chunks {
            p: &mut $s.pos,
            v: &mut $s.vel,
            r: &mut $s.rot,
            w: &mut $s.omega,
            m: &mut $s.motor,
            q: &mut $s.charge,
            u: &mut $s.cmd,
            f: $crate::batch::blocks::forces(&$s.force, $s.any_force),
            t: &$s.torque,
            rows: $rows,
        }
    };
}

mod blocks;
mod commands;
mod quantity;
mod state;
pub(crate) use blocks::StateBlock;
pub use quantity::Quantity;
pub(crate) use state::check_rotation;

use crate::dynamics::{Coeffs, Model, State, NUM_COEFFS};
use crate::error::{try_vec, Finite, Result, SimError};
use crate::integrator::Integrator;
use crate::kernel::select_kernel;
use crate::lanes::LANES;
use crate::params::QuadParams;
use crate::pool::Pool;
use blocks::{at, Chunks};
use commands::put_commands;

/// Blocks per part of the parallel step (the pool's unit): 16 blocks = 128 instances, large
/// enough to amortise handing a part to a thread.
const CHUNK_BLOCKS: usize = 16;

/// Components per instance of the state, command and force buffers (position, velocity,
/// rotation, body rates, motor speeds, state of charge, command, force).
const STATE_COMPONENTS: usize = 3 + 3 + 9 + 3 + 4 + 1 + 4 + 3;

/// Tolerance on `|R^T R - I|` for rotations given by users.
pub const ROTATION_TOL: f64 = 1e-6;

/// N quadcopters stepped together.
#[derive(Debug)]
pub struct QuadBatch {
    n: usize,
    dt: f64,
    model: Model,
    integrator: Integrator,
    /// One entry when `shared`, else one per instance.
    params: Vec<QuadParams>,
    /// All instances have `params[0]`; `coef` is then a single block.
    shared: bool,
    any_air: bool,
    /// Some instance has the motor model on ([`QuadParams::has_motor_effects`]).
    any_motor: bool,
    /// Some instance was given an external force other than +0.0 (see `blocks::forces`).
    any_force: bool,
    pos: Vec<f64>,
    vel: Vec<f64>,
    rot: Vec<f64>,
    omega: Vec<f64>,
    motor: Vec<f64>,
    /// Battery state of charge in `[0, 1]`, one component per instance.
    charge: Vec<f64>,
    /// Coefficients: one block of `NUM_COEFFS * LANES` when `shared`, else per instance.
    coef: Vec<f64>,
    cmd: Vec<f64>,
    force: Vec<f64>,
    /// External torque, body frame, N m: empty until a torque other than zero is set (the
    /// kernels then read a block of [`NO_TORQUE`](crate::dynamics::NO_TORQUE)), then one
    /// lane-major buffer like `force`, zeros stored as `-0.0` (see `commands.rs`).
    torque: Vec<f64>,
    time: f64,
    pool: Pool,
}

impl QuadBatch {
    /// `n` copies of `params` hovering at the origin. `dt` is the physics step in s;
    /// `num_threads = 0` uses one thread per core.
    pub fn new(
        params: &QuadParams,
        n: usize,
        dt: f64,
        model: Model,
        integrator: Integrator,
        num_threads: usize,
    ) -> Result<Self> {
        params.validate()?;
        if n == 0 {
            return Err(SimError::InvalidValue {
                arg: "n",
                expected: "at least 1 quadcopter".into(),
                got: "0".into(),
            });
        }
        if !(dt.is_finite() && dt > 0.0 && dt <= 0.1) {
            return Err(SimError::InvalidValue {
                arg: "dt",
                expected: "a physics step in (0, 0.1] s".into(),
                got: format!("{dt}"),
            });
        }
        let nb = n.div_ceil(LANES);
        let bytes = Self::state_bytes(n)?;
        let oom = |_| SimError::OutOfMemory {
            arg: "n",
            got: format!("{n} quadcopters"),
            bytes: bytes as u128,
        };
        let len = |dim: usize| try_vec(nb * dim * LANES, 0.0).map_err(oom);
        let mut b = Self {
            n,
            dt,
            model,
            integrator,
            params: vec![params.clone()],
            shared: true,
            any_air: params.has_air_effects(),
            any_motor: params.has_motor_effects(),
            any_force: false,
            pos: len(3)?,
            vel: len(3)?,
            rot: len(9)?,
            omega: len(3)?,
            motor: len(4)?,
            charge: try_vec(nb * LANES, 1.0).map_err(oom)?,
            coef: vec![0.0; NUM_COEFFS * LANES],
            cmd: len(4)?,
            force: len(3)?,
            torque: Vec::new(),
            time: 0.0,
            pool: Pool::new(num_threads),
        };
        // Padding lanes are filled too, so they hover harmlessly.
        for i in 0..LANES {
            b.write_coeffs(i, params);
        }
        for i in 0..nb * LANES {
            b.put_state(i, &Self::hover_state(params));
            b.put_cmd(i, params.hover_speeds());
        }
        Ok(b)
    }

    /// Bytes of the state, command and force buffers of `n` quadcopters (the padding of
    /// the last block included; an external torque, once set, adds 24 more each), or an
    /// error naming `n` when that does not fit in the address space.
    pub fn state_bytes(n: usize) -> Result<usize> {
        const PER_INSTANCE: usize = STATE_COMPONENTS * std::mem::size_of::<f64>();
        n.div_ceil(LANES)
            .checked_mul(LANES * PER_INSTANCE)
            .filter(|&b| b <= isize::MAX as usize)
            .ok_or_else(|| SimError::InvalidValue {
                arg: "n",
                expected: format!(
                    "a batch whose {PER_INSTANCE} bytes per quadcopter fit in the address space \
                     (at most {} quadcopters)",
                    isize::MAX as usize / PER_INSTANCE / LANES * LANES
                ),
                got: n.to_string(),
            })
    }

    /// Number of quadcopters.
    pub fn len(&self) -> usize {
        self.n
    }
    /// Always false: a batch holds at least one quadcopter.
    pub fn is_empty(&self) -> bool {
        false
    }
    /// Physics step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }
    /// Rotational model.
    pub fn model(&self) -> Model {
        self.model
    }
    /// Integrator.
    pub fn integrator(&self) -> Integrator {
        self.integrator
    }
    /// Simulated time since construction, s.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Worker threads used by [`QuadBatch::step`].
    pub fn num_threads(&self) -> usize {
        self.pool.num_threads()
    }
    /// Sets the worker threads (`0` = one per core). Results do not depend on it.
    pub fn set_num_threads(&mut self, num_threads: usize) {
        self.pool.set_num_threads(num_threads);
    }
    /// Parameters of instance `i`.
    pub fn params(&self, i: usize) -> &QuadParams {
        &self.params[if self.shared { 0 } else { i }]
    }
    /// True while all instances share one airframe (one copy of parameters and coefficients
    /// is stored); see the module docs.
    pub fn shares_params(&self) -> bool {
        self.shared
    }

    /// Index of coefficient `k` of instance `i` in `coef`.
    #[inline(always)]
    fn coef_at(&self, i: usize, k: usize) -> usize {
        if self.shared {
            at(i % LANES, k, NUM_COEFFS)
        } else {
            at(i, k, NUM_COEFFS)
        }
    }

    /// Gives every instance its own parameters and coefficients (a copy of the shared ones);
    /// nothing changes when they cannot be allocated.
    fn unshare(&mut self) -> Result<()> {
        if self.shared {
            let nb = self.n.div_ceil(LANES);
            let per = NUM_COEFFS * std::mem::size_of::<f64>() + std::mem::size_of::<QuadParams>();
            let oom = || SimError::OutOfMemory {
                arg: "n",
                got: format!("{} quadcopters with their own parameters", self.n),
                bytes: (nb * LANES) as u128 * per as u128,
            };
            let mut coef = Vec::new();
            coef.try_reserve_exact(nb * self.coef.len())
                .map_err(|_| oom())?;
            for _ in 0..nb {
                coef.extend_from_slice(&self.coef);
            }
            let params = try_vec(self.n, self.params[0].clone()).map_err(|_| oom())?;
            self.coef = coef;
            self.params = params;
            self.shared = false;
        }
        Ok(())
    }

    /// Resting state at the origin with level attitude and motors at hover speed.
    pub fn hover_state(params: &QuadParams) -> State<f64> {
        State {
            p: [0.0; 3],
            v: [0.0; 3],
            r: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            w: [0.0; 3],
            m: params.hover_speeds(),
        }
    }

    /// Replaces the parameters of instance `i` (domain randomisation); state is kept.
    pub fn set_params(&mut self, i: usize, params: &QuadParams) -> Result<()> {
        self.check_env(i)?;
        params.validate()?;
        if self.shared {
            if *params == self.params[0] {
                return Ok(());
            }
            self.unshare()?;
        }
        self.any_air |= params.has_air_effects();
        self.any_motor |= params.has_motor_effects();
        self.write_coeffs(i, params);
        self.params[i] = params.clone();
        Ok(())
    }

    fn write_coeffs(&mut self, i: usize, p: &QuadParams) {
        let a = Coeffs::new(p, self.dt).to_array();
        for (k, v) in a.iter().enumerate() {
            let j = self.coef_at(i, k);
            self.coef[j] = *v;
        }
    }

    /// Advances every instance by `substeps` physics steps of `dt` under the held commands.
    pub fn step(&mut self, substeps: usize) {
        self.step_rows(&[], substeps);
    }

    /// [`set_commands`](Self::set_commands) then [`step`](Self::step), with the commands
    /// written by the threads that step them rather than before, on the calling thread
    /// alone (a tenth of a one-substep call at N = 4096). Nothing changes on an error.
    pub fn step_with_commands(&mut self, w: &[f64], substeps: usize) -> Result<()> {
        self.check_commands(w)?;
        self.step_rows(w, substeps);
        Ok(())
    }

    /// [`step_with_commands`](Self::step_with_commands) for commands checked while they
    /// were copied ([`Finite::copy`]): their length is checked, not their values.
    pub fn step_with_finite_commands(&mut self, w: Finite<'_, f64>, substeps: usize) -> Result<()> {
        let w = w.values();
        if w.len() != self.n * 4 {
            return self.check_commands(w);
        }
        self.step_rows(w, substeps);
        Ok(())
    }

    /// `step`, first holding the commands `rows` unless empty (already checked).
    fn step_rows(&mut self, rows: &[f64], substeps: usize) {
        let (dt, gyro) = (self.dt, self.model == Model::Rigid);
        let kernel = select_kernel(self.integrator, gyro, self.any_air, self.any_motor);
        let chunk = CHUNK_BLOCKS * LANES;
        let (coef, shared) = (&self.coef[..], self.shared);
        let run = move |first: usize, mut c: Chunks<'_>| -> std::result::Result<(), ()> {
            let b0 = first / LANES;
            if !c.rows.is_empty() {
                put_commands(c.u, c.rows, coef, shared, b0);
            }
            for b in 0..c.p.len() / (3 * LANES) {
                c.step_block(kernel, coef, shared, b0, b, substeps, dt);
            }
            Ok(())
        };
        let chunks = whole_chunks!(self, rows);
        // Chunks of `chunk` instances, so small batches skip the pool handshake, which
        // costs more than their work.
        let _ = self.pool.run(chunks, chunk, &run);
        self.time += substeps as f64 * dt;
    }
}
