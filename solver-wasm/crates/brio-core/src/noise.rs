//! Seeded smooth noise for the Liveliness properties: our own 1-D gradient ("Perlin") noise.
//!
//! At every integer lattice point `i` a pseudo-random slope `gᵢ ∈ [−1, 1]` is drawn from
//! `hash(seed, i)`; between lattice points the two slope lines are blended with the quintic fade
//! `6u⁵ − 15u⁴ + 10u³`, giving a C²-smooth signal that is 0 at every lattice point, with one bump
//! (half a cycle) per cell. Time is therefore mapped to lattice units at `2 · frequency` cells per
//! second, so `frequency` reads as cycles per second; the output is scaled to about `[−1, 1]`.
//! Same seed, same time → bit-identical value on every platform (only `+ − × floor` and integer hashing).

use crate::random::mix;

/// The slope at lattice point `i`, in `[−1, 1]`.
#[inline]
fn slope(seed: u64, i: i64) -> f64 {
    let h = mix(seed ^ (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    (h >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// Gradient noise at lattice coordinate `s`, in about `[−1, 1]`.
pub fn gradient_noise(seed: u64, s: f64) -> f64 {
    let cell = s.floor();
    let u = s - cell;
    let i = cell as i64;
    let (a, b) = (slope(seed, i) * u, slope(seed, i.wrapping_add(1)) * (u - 1.0));
    let fade = u * u * u * (u * (u * 6.0 - 15.0) + 10.0);
    2.0 * (a + fade * (b - a))
}

/// Smooth noise of time with a given frequency (cycles per second) and seed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeNoise {
    pub seed: u64,
    pub frequency: f64,
}

impl TimeNoise {
    /// Noise value at `time` seconds.
    #[inline]
    pub fn at(&self, time: f64) -> f64 {
        gradient_noise(self.seed, time * 2.0 * self.frequency)
    }

    /// The change of the noise from `time − dt` to `time`.
    #[inline]
    pub fn increment(&self, time: f64, dt: f64) -> f64 {
        self.at(time) - self.at(time - dt)
    }

    /// `count` independent channels derived from one seed (e.g. x, y, z).
    pub fn channels<const N: usize>(seed: u64, frequency: f64) -> [TimeNoise; N] {
        std::array::from_fn(|k| TimeNoise { seed: mix(seed.wrapping_add(k as u64 + 1)), frequency })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(n: TimeNoise, rate: f64, count: usize) -> Vec<f64> {
        (0..count).map(|i| n.at(i as f64 / rate)).collect()
    }

    #[test]
    fn same_seed_is_bit_identical_and_another_seed_differs() {
        let (a, b, c) = (TimeNoise { seed: 5, frequency: 0.7 }, TimeNoise { seed: 5, frequency: 0.7 }, TimeNoise { seed: 6, frequency: 0.7 });
        let (sa, sb, sc) = (series(a, 60.0, 600), series(b, 60.0, 600), series(c, 60.0, 600));
        assert!(sa.iter().zip(&sb).all(|(x, y)| x.to_bits() == y.to_bits()));
        assert!(sa.iter().zip(&sc).filter(|(x, y)| x != y).count() > 500);
    }

    #[test]
    fn smooth_bounded_and_zero_mean() {
        let s = series(TimeNoise { seed: 1, frequency: 1.0 }, 600.0, 60_000);
        assert!(s.iter().all(|v| v.abs() <= 1.0));
        let mean = s.iter().sum::<f64>() / s.len() as f64;
        assert!(mean.abs() < 0.1, "mean {mean}");
        let biggest_jump = s.windows(2).map(|w| (w[1] - w[0]).abs()).fold(0.0, f64::max);
        assert!(biggest_jump < 0.03, "no jumps at 600 Hz sampling: {biggest_jump}");
    }

    /// The power spectrum's centroid lies near the requested frequency.
    #[test]
    fn spectrum_is_centred_on_the_frequency() {
        for frequency in [0.5, 2.0] {
            let rate = 50.0;
            let n = 2048;
            let s = series(TimeNoise { seed: 9, frequency }, rate, n);
            let (mut weighted, mut total) = (0.0, 0.0);
            for k in 1..n / 2 {
                let (mut re, mut im) = (0.0, 0.0);
                for (i, v) in s.iter().enumerate() {
                    let a = -2.0 * std::f64::consts::PI * (k * i) as f64 / n as f64;
                    re += v * a.cos();
                    im += v * a.sin();
                }
                let power = re * re + im * im;
                weighted += power * k as f64 * rate / n as f64;
                total += power;
            }
            let centroid = weighted / total;
            assert!(centroid > 0.6 * frequency && centroid < 1.5 * frequency, "f {frequency}: centroid {centroid}");
        }
    }
}
