//! The parameter keys Python dicts use, and which are optional, from one table.

use super::QuadParams;

/// The names of `fields`, or of the optional ones only, in order; a count other than `N`
/// fails to compile.
const fn field_names<const N: usize, const M: usize>(
    fields: &[(&'static str, bool); M],
    optional_only: bool,
) -> [&'static str; N] {
    let mut out = [""; N];
    let (mut i, mut k) = (0, 0);
    while i < M {
        if !optional_only || fields[i].1 {
            out[k] = fields[i].0;
            k += 1;
        }
        i += 1;
    }
    assert!(k == N, "the name count does not match the array length");
    out
}

impl QuadParams {
    /// Every field by the name Python dicts use (`to_dict`, `from_dict`), in declaration
    /// order, and whether a parameter set may leave it out: the effects beyond the paper's
    /// ideal rotor (motor lag, body drag, ground effect, rotor drag, per-motor scale, thrust
    /// curve, voltage cap, battery) are each off unless given; the other fields describe
    /// the airframe itself, which has no neutral default.
    const FIELDS: [(&'static str, bool); 20] = [
        ("mass", false),
        ("inertia", false),
        ("arm_length", false),
        ("k1", false),
        ("k2", false),
        ("gravity", false),
        ("max_motor_speed", false),
        ("motor_time_constant", true),
        ("drag", true),
        ("layout", false),
        ("ground_effect", true),
        ("rotor_radius", true),
        ("rotor_drag", true),
        ("motor_scale", true),
        ("thrust_curve", true),
        ("motor_kv", true),
        ("battery_capacity", true),
        ("battery_resistance", true),
        ("battery_ocv", true),
        ("power_draw", true),
    ];

    /// The fields by the names Python dicts use, in declaration order.
    pub const KEYS: [&'static str; 20] = field_names(&Self::FIELDS, false);

    /// The keys of [`QuadParams::KEYS`] a parameter set may leave out (see `FIELDS`).
    pub const OPTIONAL_KEYS: [&'static str; 12] = field_names(&Self::FIELDS, true);
}
