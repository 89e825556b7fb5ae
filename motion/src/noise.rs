//! The one normal draw of every seeded source (the operator's misses, tremor and marker noise;
//! the simulated arm's sensor noise), so a seed gives the same numbers wherever it is used.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// One draw of N(0, 1) (Box–Muller; two uniforms per draw).
pub fn gauss(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = rng.gen::<f64>().max(f64::MIN_POSITIVE);
    let u2: f64 = rng.gen::<f64>();
    (-2.0 * u1.ln()).sqrt() * (2.0 * core::f64::consts::PI * u2).cos()
}
