//! Seeded smooth noise for the Liveliness properties, normalised so that its span is the amplitude.
//!
//! **Definition.** A channel turns at a peak every half cycle, alternately above and below zero:
//! at lattice point `i` its value is `(−1)ⁱ · mᵢ` with a seeded magnitude `mᵢ ∈ [0.8, 1]`, and
//! between two lattice points it moves from one peak to the next along the quintic fade
//! `6u⁵ − 15u⁴ + 10u³` (zero velocity and acceleration at the peaks: C²-smooth). So the value stays
//! within `[−1, 1]`, and over any window holding a few half cycles its peak-to-peak span is between
//! 1.6 and 2 (over 10 s at 0.5 Hz, typically 1.9): scaled by an amplitude `a`, the noise wanders
//! over `±a`, which is what the designer sets. Time maps to lattice units at `2 · frequency` cells
//! per second (so `frequency` reads as cycles per second), with a seeded phase per channel (three
//! channels of one property never peak together) and a slow seeded warp of ±0.15 cell (gradient
//! noise at half the rate; the warp's rate stays below 0.4 of the base rate, so time never runs
//! backwards) that makes the half cycles unequal. Same seed, same time → bit-identical value on every
//! platform (only `+ − × floor` and integer hashing).

use crate::random::mix;

/// Smallest magnitude of a peak (the largest is 1).
const MIN_PEAK: f64 = 0.8;
/// Amplitude of the time warp, in cells.
const WARP: f64 = 0.15;

/// A uniform number in `[0, 1)` for lattice point `i`.
#[inline]
fn unit(seed: u64, i: i64) -> f64 {
    let h = mix(seed ^ (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    (h >> 11) as f64 / (1u64 << 53) as f64
}

#[inline]
fn fade(u: f64) -> f64 {
    u * u * u * (u * (u * 6.0 - 15.0) + 10.0)
}

/// The peak at lattice point `i`: `±mᵢ`, the sign alternating.
#[inline]
fn peak(seed: u64, i: i64) -> f64 {
    let m = MIN_PEAK + (1.0 - MIN_PEAK) * unit(seed, i);
    if i.rem_euclid(2) == 0 {
        m
    } else {
        -m
    }
}

/// 1-D gradient ("Perlin") noise at `s`, in `[−1, 1]`: 0 at every integer, a seeded slope there.
pub fn gradient_noise(seed: u64, s: f64) -> f64 {
    let cell = s.floor();
    let u = s - cell;
    let i = cell as i64;
    let (g0, g1) = (2.0 * unit(seed, i) - 1.0, 2.0 * unit(seed, i.wrapping_add(1)) - 1.0);
    let (a, b) = (g0 * u, g1 * (u - 1.0));
    a + fade(u) * (b - a)
}

/// The peak-to-peak noise at lattice coordinate `s` (no warp, no phase).
pub fn peak_noise(seed: u64, s: f64) -> f64 {
    let cell = s.floor();
    let i = cell as i64;
    let (a, b) = (peak(seed, i), peak(seed, i.wrapping_add(1)));
    a + (b - a) * fade(s - cell)
}

/// Smooth noise of time with a given frequency (cycles per second) and seed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeNoise {
    pub seed: u64,
    pub frequency: f64,
}

impl TimeNoise {
    /// Noise value at `time` seconds, in `[−1, 1]`.
    #[inline]
    pub fn at(&self, time: f64) -> f64 {
        let s = 2.0 * self.frequency * time;
        let phase = 2.0 * unit(mix(self.seed ^ 0x0A5E), 0);
        let warp = WARP * gradient_noise(mix(self.seed), 0.5 * s);
        peak_noise(self.seed, s + phase + warp)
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

    fn span(s: &[f64]) -> f64 {
        s.iter().copied().fold(f64::MIN, f64::max) - s.iter().copied().fold(f64::MAX, f64::min)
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
        assert!(mean.abs() < 0.05, "mean {mean}");
        let biggest_jump = s.windows(2).map(|w| (w[1] - w[0]).abs()).fold(0.0, f64::max);
        assert!(biggest_jump < 0.03, "no jumps at 600 Hz sampling: {biggest_jump}");
        let biggest_turn = s.windows(3).map(|w| (w[2] - 2.0 * w[1] + w[0]).abs()).fold(0.0, f64::max);
        assert!(biggest_turn < 1e-3, "no acceleration spikes: {biggest_turn}");
    }

    /// The definition of the amplitude: over every 10 s window the span is 1.6–2 (i.e. ±1).
    #[test]
    fn every_ten_second_window_spans_about_two() {
        for seed in 0..20 {
            for frequency in [0.25, 0.5, 2.0] {
                let s = series(TimeNoise { seed, frequency }, 60.0, 6000);
                for w in s.chunks(600) {
                    let span = span(w);
                    assert!((1.6..=2.0).contains(&span), "seed {seed}, {frequency} Hz: span {span}");
                }
            }
        }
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
