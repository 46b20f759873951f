//! The optimiser step: the gradient's global norm clipped, then Adam.

/// Adam's moment estimates (torch's `Adam` with betas 0.9 / 0.999).
#[derive(Clone, Debug)]
pub struct Adam {
    m: Vec<f32>,
    v: Vec<f32>,
    step: u64,
    /// Denominator offset, `eps`.
    pub eps: f32,
}

impl Adam {
    const BETA1: f32 = 0.9;
    const BETA2: f32 = 0.999;

    /// Zero moments for `n` parameters.
    pub fn new(n: usize, eps: f32) -> Self {
        Self {
            m: vec![0.0; n],
            v: vec![0.0; n],
            step: 0,
            eps,
        }
    }

    /// Steps taken so far.
    pub fn steps(&self) -> u64 {
        self.step
    }

    /// One step of size `lr` along `grad`, in torch's arithmetic.
    pub fn step(&mut self, params: &mut [f32], grad: &[f32], lr: f32) {
        self.step += 1;
        let t = self.step as i32;
        let bc1 = 1.0 - Self::BETA1.powi(t);
        let bc2_sqrt = (1.0 - Self::BETA2.powi(t)).sqrt();
        let step_size = lr / bc1;
        for (((p, g), m), v) in params
            .iter_mut()
            .zip(grad)
            .zip(&mut self.m)
            .zip(&mut self.v)
        {
            *m = Self::BETA1 * *m + (1.0 - Self::BETA1) * g;
            *v = Self::BETA2 * *v + (1.0 - Self::BETA2) * g * g;
            let denom = v.sqrt() / bc2_sqrt + self.eps;
            *p -= step_size * *m / denom;
        }
    }
}

/// Scales `grad` to global L2 norm `max_norm` when above it, as
/// `torch.nn.utils.clip_grad_norm_`.
pub(super) fn clip_norm(grad: &mut [f32], max_norm: f32) {
    let norm = grad
        .iter()
        .map(|&g| f64::from(g) * f64::from(g))
        .sum::<f64>()
        .sqrt() as f32;
    let coef = max_norm / (norm + 1e-6);
    if coef < 1.0 {
        grad.iter_mut().for_each(|g| *g *= coef);
    }
}
