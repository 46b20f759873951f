//! Per-instance state of a [`QuadBatch`]: get, set and check a state, reset, battery charge,
//! bulk reads and writes by [`Quantity`], and which instances are finite.

use super::blocks::{at, transpose};
use super::{QuadBatch, Quantity, ROTATION_TOL};
use crate::dynamics::State;
use crate::error::{check_finite, Result, SimError};
use crate::so3::{det, orthonormality_error};

impl QuadBatch {
    pub(super) fn check_env(&self, i: usize) -> Result<()> {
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

    pub(super) fn put_state(&mut self, i: usize, s: &State<f64>) {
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
    /// speeds `s.m` as the command and no external force (its external torque is kept: the
    /// env core holds one through resets): for the env core's resets, which
    /// draw `s` from a validated config. [`set_state`](Self::set_state) checks what it is
    /// given.
    pub(crate) fn put_start(&mut self, i: usize, s: &State<f64>) {
        debug_assert!(i < self.n && Self::check_state(s, i).is_ok());
        self.put_state(i, s);
        self.put_cmd(i, s.m);
        self.put_force(i, [0.0; 3]);
        self.charge[i] = 1.0;
    }

    /// Puts instance `i` back to [`QuadBatch::hover_state`] with hover commands, no force or
    /// torque and a full battery.
    pub fn reset_env(&mut self, i: usize) -> Result<()> {
        self.check_env(i)?;
        let p = self.params(i).clone();
        self.put_state(i, &Self::hover_state(&p));
        self.put_cmd(i, p.hover_speeds());
        self.put_force(i, [0.0; 3]);
        self.put_torque(i, [0.0; 3]);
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
