//! `QuadBatch`: N quadcopters as struct-of-arrays, stepped in parallel.
//!
//! Storage: one contiguous `Vec<f64>` per quantity (position, velocity, rotation, body rates,
//! motor speeds, battery state of charge, commands, external force, coefficients). Inside each buffer instances are
//! grouped in blocks of [`LANES`]: component `c` of instance `i` lives at
//! `((i / LANES) * dim + c) * LANES + i % LANES`, so one component of eight neighbouring
//! instances is one contiguous SIMD vector. The tail of the last block is padding that holds a
//! hovering quadcopter and is never reported.
//!
//! Shared parameters: while every instance has the same airframe (no domain randomisation),
//! the batch keeps one copy of the parameters and one block of coefficients, read by every
//! block: 760 bytes less per instance and coefficient loads that stay in L1. The first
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
            rows: $rows,
        }
    };
}

mod blocks;
pub(crate) use blocks::StateBlock;

use crate::dynamics::{Coeffs, Model, State, MAX_SPEED_COEF, NUM_COEFFS};
use crate::error::{check_finite, try_vec, Finite, Result, SimError};
use crate::integrator::Integrator;
use crate::kernel::select_kernel;
use crate::lanes::LANES;
use crate::params::QuadParams;
use crate::pool::Pool;
use crate::so3::{det, orthonormality_error};
use blocks::{at, limit_block, transpose, Chunks};

/// Blocks per part of the parallel step (the pool's unit): 16 blocks = 128 instances, large
/// enough to amortise handing a part to a thread.
const CHUNK_BLOCKS: usize = 16;

/// Components per instance of the state, command and force buffers (position, velocity,
/// rotation, body rates, motor speeds, state of charge, command, force).
const STATE_COMPONENTS: usize = 3 + 3 + 9 + 3 + 4 + 1 + 4 + 3;

/// Tolerance on `|R^T R - I|` for rotations given by users.
pub const ROTATION_TOL: f64 = 1e-6;

/// A state quantity and its number of components per instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Position, world frame, m (3).
    Position,
    /// Velocity, world frame, m/s (3).
    Velocity,
    /// Rotation body to world, row-major (9).
    Rotation,
    /// Body rates, body frame, rad/s (3).
    BodyRates,
    /// Signed motor speeds, rad/s (4).
    MotorSpeeds,
}

impl Quantity {
    /// Every quantity, in the order of the state's layout and of `get_state`.
    pub const ALL: [Quantity; 5] = [
        Quantity::Position,
        Quantity::Velocity,
        Quantity::Rotation,
        Quantity::BodyRates,
        Quantity::MotorSpeeds,
    ];

    /// Components per instance.
    pub fn dim(self) -> usize {
        match self {
            Quantity::Position | Quantity::Velocity | Quantity::BodyRates => 3,
            Quantity::Rotation => 9,
            Quantity::MotorSpeeds => 4,
        }
    }
    /// Argument name used in errors.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Position => "position",
            Quantity::Velocity => "velocity",
            Quantity::Rotation => "rotation",
            Quantity::BodyRates => "body_rates",
            Quantity::MotorSpeeds => "motor_speeds",
        }
    }
}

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
    /// the last block included), or an error naming `n` when that does not fit in the
    /// address space.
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

    fn check_env(&self, i: usize) -> Result<()> {
        if i < self.n {
            Ok(())
        } else {
            Err(SimError::EnvIndex {
                arg: "env_ids",
                n: self.n,
                got: i.to_string(),
            })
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

    /// State of instance `i`.
    pub fn state(&self, i: usize) -> State<f64> {
        let g = |buf: &[f64], c: usize, dim: usize| buf[at(i, c, dim)];
        State {
            p: std::array::from_fn(|c| g(&self.pos, c, 3)),
            v: std::array::from_fn(|c| g(&self.vel, c, 3)),
            r: std::array::from_fn(|c| g(&self.rot, c, 9)),
            w: std::array::from_fn(|c| g(&self.omega, c, 3)),
            m: std::array::from_fn(|c| g(&self.motor, c, 4)),
        }
    }

    fn put_state(&mut self, i: usize, s: &State<f64>) {
        for c in 0..3 {
            self.pos[at(i, c, 3)] = s.p[c];
            self.vel[at(i, c, 3)] = s.v[c];
            self.omega[at(i, c, 3)] = s.w[c];
        }
        for c in 0..9 {
            self.rot[at(i, c, 9)] = s.r[c];
        }
        for c in 0..4 {
            self.motor[at(i, c, 4)] = s.m[c];
        }
    }

    /// Checks a state before it enters the batch: finite values, `R` in SO(3).
    pub fn check_state(s: &State<f64>, env: usize) -> Result<()> {
        let fields: [(&'static str, &[f64]); 5] = [
            ("position", &s.p),
            ("velocity", &s.v),
            ("rotation", &s.r),
            ("body_rates", &s.w),
            ("motor_speeds", &s.m),
        ];
        for (arg, v) in fields {
            check_finite(arg, v)?;
        }
        check_rotation("rotation", &s.r, env)
    }

    /// Sets the full state of instance `i` (validated first; nothing changes on error).
    pub fn set_state(&mut self, i: usize, s: &State<f64>) -> Result<()> {
        self.check_env(i)?;
        Self::check_state(s, i)?;
        self.put_state(i, s);
        Ok(())
    }

    /// Starts instance `i` (in range) in state `s`, finite and a rotation, with its motor
    /// speeds `s.m` as the command and no external force: for the env core's resets, which
    /// draw `s` from a validated config. [`set_state`](Self::set_state) checks what it is
    /// given.
    pub(crate) fn put_start(&mut self, i: usize, s: &State<f64>) {
        debug_assert!(i < self.n && Self::check_state(s, i).is_ok());
        self.put_state(i, s);
        self.put_cmd(i, s.m);
        self.put_force(i, [0.0; 3]);
        self.charge[i] = 1.0;
    }

    /// Puts instance `i` back to [`QuadBatch::hover_state`] with hover commands, no force and
    /// a full battery.
    pub fn reset_env(&mut self, i: usize) -> Result<()> {
        self.check_env(i)?;
        let p = self.params(i).clone();
        self.put_state(i, &Self::hover_state(&p));
        self.put_cmd(i, p.hover_speeds());
        self.put_force(i, [0.0; 3]);
        self.charge[i] = 1.0;
        Ok(())
    }

    /// Battery state of charge of instance `i`, in `[0, 1]` (1 = full; it drains only with a
    /// `battery_capacity`, see `motor.rs`).
    pub fn charge(&self, i: usize) -> f64 {
        self.charge[i]
    }

    /// Copies every instance's state of charge into `out` (`n` long).
    pub fn read_charge(&self, out: &mut [f64]) {
        assert_eq!(out.len(), self.n, "out: wrong length");
        out.copy_from_slice(&self.charge[..self.n]);
    }

    /// Sets the state of charge of instance `i` (in `[0, 1]`); resets refill it.
    pub fn set_charge(&mut self, i: usize, q: f64) -> Result<()> {
        self.check_env(i)?;
        if !(q.is_finite() && (0.0..=1.0).contains(&q)) {
            return Err(SimError::InvalidValue {
                arg: "charge",
                expected: "a state of charge in [0, 1] (1 = full battery)".into(),
                got: format!("{q}"),
            });
        }
        self.charge[i] = q;
        Ok(())
    }

    /// Battery terminal voltage of instance `i` under the load of its current motor speeds,
    /// V, and the current drawn, A ([`QuadParams::battery_voltage`]).
    pub fn battery_voltage(&self, i: usize) -> (f64, f64) {
        self.params(i)
            .battery_voltage(self.charge[i], self.state(i).m)
    }

    /// Copies quantity `q` of all instances, row-major `(n, dim)`, into `out`.
    pub fn read(&self, q: Quantity, out: &mut [f64]) {
        let (buf, dim) = (self.buffer(q), q.dim());
        assert_eq!(out.len(), self.n * dim, "out: wrong length");
        match dim {
            3 => transpose::<3>(buf, out),
            4 => transpose::<4>(buf, out),
            9 => transpose::<9>(buf, out),
            _ => unreachable!("quantities have 3, 4 or 9 components"),
        }
    }

    /// Checks what [`QuadBatch::write`] would be given, without writing anything.
    pub fn check_write(&self, q: Quantity, envs: Option<&[usize]>, values: &[f64]) -> Result<()> {
        let dim = q.dim();
        let k = envs.map_or(self.n, <[usize]>::len);
        if values.len() != k * dim {
            return Err(SimError::Shape {
                arg: q.name(),
                expected: format!("{} values ({k}, {dim})", k * dim),
                got: format!("{}", values.len()),
            });
        }
        if let Some(e) = envs {
            self.check_env_list(e)?;
        }
        check_finite(q.name(), values)?;
        if q == Quantity::Rotation {
            for j in 0..k {
                let r: [f64; 9] = values[j * 9..j * 9 + 9].try_into().expect("length checked");
                check_rotation("rotation", &r, envs.map_or(j, |e| e[j]))?;
            }
        }
        if q == Quantity::MotorSpeeds {
            for j in 0..k {
                let lim = self.params(envs.map_or(j, |e| e[j])).max_motor_speed;
                if let Some(w) = values[j * 4..j * 4 + 4].iter().find(|w| w.abs() > lim) {
                    return Err(SimError::InvalidValue {
                        arg: "motor_speeds",
                        expected: format!("speeds within +-max_motor_speed = {lim} rad/s"),
                        got: format!("{w}"),
                    });
                }
            }
        }
        Ok(())
    }

    /// Overwrites quantity `q` of the instances `envs` (all when `None`) from row-major
    /// `values` of shape `(k, dim)`. Validates everything before writing anything.
    pub fn write(&mut self, q: Quantity, envs: Option<&[usize]>, values: &[f64]) -> Result<()> {
        self.check_write(q, envs, values)?;
        let dim = q.dim();
        let k = envs.map_or(self.n, <[usize]>::len);
        let buf = self.buffer_mut(q);
        for j in 0..k {
            let i = envs.map_or(j, |e| e[j]);
            for c in 0..dim {
                buf[at(i, c, dim)] = values[j * dim + c];
            }
        }
        Ok(())
    }

    /// Validates a list of env indices: in range, no repeats.
    pub fn check_env_list(&self, envs: &[usize]) -> Result<()> {
        for &i in envs {
            self.check_env(i)?;
        }
        // A sorted copy, not a flag per instance: its size is that of the list given.
        let mut sorted = envs.to_vec();
        sorted.sort_unstable();
        match sorted.windows(2).find(|w| w[0] == w[1]) {
            Some(w) => Err(SimError::EnvIndex {
                arg: "env_ids",
                n: self.n,
                got: format!("{} twice", w[0]),
            }),
            None => Ok(()),
        }
    }

    fn buffer(&self, q: Quantity) -> &[f64] {
        match q {
            Quantity::Position => &self.pos,
            Quantity::Velocity => &self.vel,
            Quantity::Rotation => &self.rot,
            Quantity::BodyRates => &self.omega,
            Quantity::MotorSpeeds => &self.motor,
        }
    }

    fn buffer_mut(&mut self, q: Quantity) -> &mut [f64] {
        match q {
            Quantity::Position => &mut self.pos,
            Quantity::Velocity => &mut self.vel,
            Quantity::Rotation => &mut self.rot,
            Quantity::BodyRates => &mut self.omega,
            Quantity::MotorSpeeds => &mut self.motor,
        }
    }

    fn put_cmd(&mut self, i: usize, w: [f64; 4]) {
        // Padding lanes have the speed limit too.
        let lim = self.coef[self.coef_at(i, MAX_SPEED_COEF)];
        for (c, v) in w.iter().enumerate() {
            self.cmd[at(i, c, 4)] = v.clamp(-lim, lim);
        }
    }

    fn put_force(&mut self, i: usize, f: [f64; 3]) {
        // Bits, not `!= 0.0`: a force of -0.0 is kept as it is.
        self.any_force |= f.iter().any(|v| v.to_bits() != 0);
        for (c, v) in f.iter().enumerate() {
            self.force[at(i, c, 3)] = *v;
        }
    }

    /// Sets the motor command of instance `i` (signed rad/s, clipped to the speed limit).
    /// Non-finite commands are rejected.
    pub fn set_command(&mut self, i: usize, w: [f64; 4]) -> Result<()> {
        self.check_env(i)?;
        check_finite("motor_speeds", &w)?;
        self.put_cmd(i, w);
        Ok(())
    }

    /// Sets all motor commands from row-major `(n, 4)` signed rad/s (clipped to the limit).
    pub fn set_commands(&mut self, w: &[f64]) -> Result<()> {
        self.check_commands(w)?;
        put_commands(&mut self.cmd, w, &self.coef, self.shared, 0);
        Ok(())
    }

    fn check_commands(&self, w: &[f64]) -> Result<()> {
        if w.len() != self.n * 4 {
            return Err(SimError::Shape {
                arg: "motor_speeds",
                expected: format!("(n, 4) = ({}, 4)", self.n),
                got: format!("{} values", w.len()),
            });
        }
        check_finite("motor_speeds", w)
    }

    /// Motor command of instance `i` after clipping, rad/s.
    pub fn command(&self, i: usize) -> [f64; 4] {
        std::array::from_fn(|c| self.cmd[at(i, c, 4)])
    }

    /// Sets the world-frame external force on instance `i` (N), held until changed.
    pub fn set_external_force(&mut self, i: usize, f: [f64; 3]) -> Result<()> {
        self.check_env(i)?;
        check_finite("force", &f)?;
        self.put_force(i, f);
        Ok(())
    }

    /// External force on instance `i`, world frame, N.
    pub fn external_force(&self, i: usize) -> [f64; 3] {
        std::array::from_fn(|c| self.force[at(i, c, 3)])
    }

    /// Writes into `out` (`n` long) whether each instance's state (position, velocity,
    /// rotation, body rates, motor speeds) is finite. Stepping never checks it: a raw batch
    /// driven hard enough diverges to inf and NaN without an error.
    pub fn finite(&self, out: &mut [bool]) -> Result<()> {
        if out.len() != self.n {
            return Err(SimError::Shape {
                arg: "out",
                expected: format!("(n,) = ({},)", self.n),
                got: format!("{} values", out.len()),
            });
        }
        out.fill(true);
        for (buf, dim) in [
            (&self.pos, 3),
            (&self.vel, 3),
            (&self.rot, 9),
            (&self.omega, 3),
            (&self.motor, 4),
        ] {
            for (i, ok) in out.iter_mut().enumerate() {
                for c in 0..dim {
                    *ok &= buf[at(i, c, dim)].is_finite();
                }
            }
        }
        Ok(())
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

/// Writes command rows `w` (`(m, 4)`, rad/s, checked) into the lane blocks `cmd` starting
/// at block `b0`, each clipped to its instance's speed limit. Block by block (see `read`).
fn put_commands(cmd: &mut [f64], w: &[f64], coef: &[f64], shared: bool, b0: usize) {
    for (b, (cmd, rows)) in cmd
        .chunks_exact_mut(4 * LANES)
        .zip(w.chunks(4 * LANES))
        .enumerate()
    {
        let lim = limit_block(coef, shared, b0 + b);
        for (l, row) in rows.chunks_exact(4).enumerate() {
            for (c, v) in row.iter().enumerate() {
                cmd[c * LANES + l] = v.clamp(-lim[l], lim[l]);
            }
        }
    }
}

pub(crate) fn check_rotation(arg: &'static str, r: &[f64; 9], env: usize) -> Result<()> {
    let err = orthonormality_error(r);
    let d = det(r);
    if err <= ROTATION_TOL && d > 0.0 {
        Ok(())
    } else {
        Err(SimError::NotRotation {
            arg,
            env,
            err,
            det: d,
            tol: ROTATION_TOL,
        })
    }
}
