//! Small numeric pieces several modules share, written here once: a stable hash
//! ([`Fnv1a`]), a seeded generator ([`SplitMix64`]), normal draws ([`box_muller`]) and
//! [`median`].
//!
//! The hash, the generator and the normal draw are ours, not std's or `rand`'s, because
//! their exact bits are part of the project's outputs: parameter names seed the models'
//! initial weights, ids seed colours, digests check re-rendered frames, and sensor noise
//! is replayed from seeds. std's `DefaultHasher` may change between releases, and
//! `rand_distr`'s `StandardNormal` is a ziggurat, not Box–Muller, so it would give other
//! numbers for the same seed (and other initial weights for the same model seed).

/// FNV-1a, 64 bit: a stable hash for digests, for seeding colours from ids and for
/// giving every model parameter name its own random stream.
#[derive(Clone, Copy, Debug)]
pub struct Fnv1a(u64);

impl Fnv1a {
    pub fn new() -> Self {
        Fnv1a(0xcbf2_9ce4_8422_2325)
    }

    pub fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    pub fn finish(&self) -> u64 {
        self.0
    }

    /// The hash of one string.
    pub fn of(s: &str) -> u64 {
        let mut h = Fnv1a::new();
        h.write(s.as_bytes());
        h.finish()
    }
}

impl Default for Fnv1a {
    fn default() -> Self {
        Self::new()
    }
}

/// SplitMix64 (Steele, Lea, Flood 2014): a tiny, fast, well-mixed generator; enough
/// for initial weights, dropout masks and test data, and it needs no dependency.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The generator's whole state: `SplitMix64::new(g.state())` goes on as `g`.
    pub fn state(&self) -> u64 {
        self.0
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Standard normal ([`box_muller`] of two uniforms, the first turned into (0, 1]).
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform(); // (0, 1]: ln stays finite
        let u2 = self.uniform();
        box_muller(u1, u2)
    }
}

/// A standard normal draw from two uniforms (Box–Muller, the cosine branch):
/// `u1` in (0, 1] (so its logarithm is finite), `u2` in [0, 1).
pub fn box_muller(u1: f64, u2: f64) -> f64 {
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// The median (the mean of the two middle values for an even count); `None` for no
/// values. NaNs sort last (`total_cmp`).
pub fn median(v: &[f64]) -> Option<f64> {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    match s.len() {
        0 => None,
        n if n % 2 == 1 => Some(s[n / 2]),
        n => Some((s[n / 2 - 1] + s[n / 2]) / 2.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_reference_values() {
        // The FNV-1a 64-bit test vectors (Fowler, Noll, Vo).
        assert_eq!(Fnv1a::of(""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(Fnv1a::of("a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(Fnv1a::of("foobar"), 0x8594_4171_f739_67e8);
        let mut h = Fnv1a::default();
        h.write(b"foo");
        h.write(b"bar");
        assert_eq!(h.finish(), Fnv1a::of("foobar"));
    }

    #[test]
    fn splitmix64_reference_values() {
        // The first outputs for seed 0 (Vigna's reference splitmix64.c).
        let mut r = SplitMix64::new(0);
        assert_eq!(r.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(r.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        let mut r = SplitMix64::new(7);
        for _ in 0..1000 {
            let u = r.uniform();
            assert!((0.0..1.0).contains(&u));
            assert!(r.normal().is_finite());
        }
    }

    #[test]
    fn box_muller_edges() {
        assert_eq!(box_muller(1.0, 0.0), 0.0);
        assert!((box_muller((-0.5f64).exp(), 0.0) - 1.0).abs() < 1e-15);
        assert!(box_muller(f64::MIN_POSITIVE, 0.5).is_finite());
    }

    #[test]
    fn median_of_odd_even_and_no_values() {
        assert_eq!(median(&[]), None);
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), Some(2.5));
        assert_eq!(median(&[5.0]), Some(5.0));
    }
}
