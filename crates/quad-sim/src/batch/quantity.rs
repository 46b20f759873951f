//! Which state quantity a bulk read or write addresses, and its components per instance.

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
