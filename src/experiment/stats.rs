//! Intervals by the bootstrap over route × seed: every record (one route driven with
//! one traffic seed) is a unit, resampled with replacement; the interval is the 2.5th
//! and 97.5th percentile of the statistic over the resamples (the percentile
//! bootstrap). Seeded (ChaCha8), so the same records give the same bits.
//!
//! Paired comparisons resample *pairs*: the records of two models on the same route
//! and seed stay together, so route difficulty and traffic cancel out of the
//! difference.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

/// The share of resamples inside an interval.
pub const CONFIDENCE: f64 = 0.95;

/// A statistic on all records and its bootstrap interval.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Estimate {
    /// The statistic on the records themselves.
    pub value: f64,
    /// The interval's ends.
    pub lo: f64,
    pub hi: f64,
}

/// `stat` on the records `0..n` and its percentile interval over `resamples` sets of
/// `n` indices drawn with replacement. Resamples where `stat` is not finite (a rate
/// over no kilometres) are left out; `None` when `n` is 0 or the statistic itself is
/// not finite.
pub fn bootstrap(
    n: usize,
    resamples: usize,
    seed: u64,
    stat: impl Fn(&[usize]) -> f64,
) -> Option<Estimate> {
    if n == 0 {
        return None;
    }
    let all: Vec<usize> = (0..n).collect();
    let value = stat(&all);
    if !value.is_finite() {
        return None;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut idx = vec![0usize; n];
    let mut stats = Vec::with_capacity(resamples);
    for _ in 0..resamples {
        for i in idx.iter_mut() {
            *i = rng.gen_range(0..n);
        }
        let s = stat(&idx);
        if s.is_finite() {
            stats.push(s);
        }
    }
    stats.sort_by(f64::total_cmp);
    let tail = (1.0 - CONFIDENCE) / 2.0;
    Some(Estimate {
        value,
        lo: quantile(&stats, tail).unwrap_or(value),
        hi: quantile(&stats, 1.0 - tail).unwrap_or(value),
    })
}

/// The `q` quantile of sorted values, interpolating linearly between the two nearest
/// (Hyndman & Fan's type 7, NumPy's default).
pub fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    let n = sorted.len();
    if n == 0 {
        return None;
    }
    let h = (n - 1) as f64 * q.clamp(0.0, 1.0);
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    Some(sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo]))
}

/// The mean of `xs` with its interval.
pub fn mean(xs: &[f64], resamples: usize, seed: u64) -> Option<Estimate> {
    bootstrap(xs.len(), resamples, seed, |idx| {
        idx.iter().map(|&i| xs[i]).sum::<f64>() / idx.len() as f64
    })
}

/// A rate Σ count / Σ km with its interval (records resampled whole, so a record's
/// count and kilometres stay together).
pub fn rate(counts: &[f64], km: &[f64], resamples: usize, seed: u64) -> Option<Estimate> {
    debug_assert_eq!(counts.len(), km.len());
    bootstrap(counts.len(), resamples, seed, |idx| ratio(counts, km, idx))
}

fn ratio(counts: &[f64], km: &[f64], idx: &[usize]) -> f64 {
    let c: f64 = idx.iter().map(|&i| counts[i]).sum();
    let k: f64 = idx.iter().map(|&i| km[i]).sum();
    if k > 0.0 {
        c / k
    } else {
        f64::NAN
    }
}

/// The paired difference of means, mean(a − b), with its interval; `a[i]` and `b[i]`
/// are the same route and seed.
pub fn paired_mean(a: &[f64], b: &[f64], resamples: usize, seed: u64) -> Option<Estimate> {
    debug_assert_eq!(a.len(), b.len());
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    mean(&d, resamples, seed)
}

/// The paired difference of rates, rate(a) − rate(b), with its interval: both rates on
/// the same resampled pairs.
pub fn paired_rate(
    a: (&[f64], &[f64]),
    b: (&[f64], &[f64]),
    resamples: usize,
    seed: u64,
) -> Option<Estimate> {
    debug_assert_eq!(a.0.len(), b.0.len());
    bootstrap(a.0.len(), resamples, seed, |idx| {
        ratio(a.0, a.1, idx) - ratio(b.0, b.1, idx)
    })
}

/// What the interval of a difference says about a claim that the difference is
/// positive (`higher_is_better`) or negative.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Verdict {
    /// The whole interval is on the claimed side of zero.
    #[serde(rename = "holds")]
    Holds,
    /// The whole interval is on the other side.
    #[serde(rename = "does not hold")]
    DoesNotHold,
    /// The interval spans zero (or touches it).
    #[serde(rename = "can't tell")]
    CantTell,
}

impl Verdict {
    pub fn of(diff: &Estimate, higher_is_better: bool) -> Verdict {
        let (lo, hi) = if higher_is_better {
            (diff.lo, diff.hi)
        } else {
            (-diff.hi, -diff.lo)
        };
        if lo > 0.0 {
            Verdict::Holds
        } else if hi < 0.0 {
            Verdict::DoesNotHold
        } else {
            Verdict::CantTell
        }
    }

    pub fn as_str(self) -> &'static str {
        match self {
            Verdict::Holds => "holds",
            Verdict::DoesNotHold => "does not hold",
            Verdict::CantTell => "can't tell",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_interpolate_as_numpy() {
        let v = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(quantile(&v, 0.0), Some(1.0));
        assert_eq!(quantile(&v, 1.0), Some(4.0));
        assert_eq!(quantile(&v, 0.5), Some(2.5));
        // numpy.quantile([1, 2, 3, 4], 0.025) = 1.075
        assert!((quantile(&v, 0.025).unwrap() - 1.075).abs() < 1e-12);
        assert_eq!(quantile(&[], 0.5), None);
    }

    #[test]
    fn the_bootstrap_is_seeded_and_brackets_the_mean() {
        let xs: Vec<f64> = (0..50).map(|i| (i * 37 % 101) as f64).collect();
        let m = xs.iter().sum::<f64>() / 50.0;
        let a = mean(&xs, 2000, 7).unwrap();
        assert_eq!(a.value, m);
        assert!(a.lo < m && m < a.hi, "{a:?}");
        // Same seed, same bits; another seed, another interval.
        assert_eq!(mean(&xs, 2000, 7).unwrap(), a);
        assert_ne!(mean(&xs, 2000, 8).unwrap(), a);
        // The interval of a mean is about ±1.96 standard errors.
        let sd = (xs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / 49.0).sqrt();
        let se = sd / 50f64.sqrt();
        assert!(
            ((a.hi - a.lo) / (2.0 * 1.96 * se) - 1.0).abs() < 0.15,
            "{a:?} se {se}"
        );
        // One record, no spread; none, no estimate.
        assert_eq!(
            mean(&[3.0], 100, 0).unwrap(),
            Estimate {
                value: 3.0,
                lo: 3.0,
                hi: 3.0
            }
        );
        assert_eq!(mean(&[], 100, 0), None);
    }

    #[test]
    fn pairing_removes_what_the_pairs_share() {
        // Route difficulty varies a lot; b is always 1 below a: the paired interval
        // is exactly 1, the unpaired means' intervals overlap widely.
        let a: Vec<f64> = (0..30).map(|i| (i * 13 % 29) as f64 * 3.0).collect();
        let b: Vec<f64> = a.iter().map(|x| x - 1.0).collect();
        let d = paired_mean(&a, &b, 1000, 1).unwrap();
        assert_eq!((d.value, d.lo, d.hi), (1.0, 1.0, 1.0));
        assert_eq!(Verdict::of(&d, true), Verdict::Holds);
        assert_eq!(Verdict::of(&d, false), Verdict::DoesNotHold);
        let (ma, mb) = (mean(&a, 1000, 1).unwrap(), mean(&b, 1000, 1).unwrap());
        assert!(ma.lo < mb.hi, "unpaired intervals overlap: {ma:?} {mb:?}");
        let spans = Estimate {
            value: 0.5,
            lo: -0.1,
            hi: 1.0,
        };
        assert_eq!(Verdict::of(&spans, true), Verdict::CantTell);
        assert_eq!(Verdict::of(&spans, false), Verdict::CantTell);
    }

    #[test]
    fn rates_divide_totals_and_skip_resamples_without_kilometres() {
        let counts = [2.0, 0.0, 1.0];
        let km = [1.0, 0.0, 2.0];
        let r = rate(&counts, &km, 500, 3).unwrap();
        assert_eq!(r.value, 1.0);
        assert!(
            r.lo >= 0.0 && r.hi <= 2.0 && r.lo <= 1.0 && r.hi >= 1.0,
            "{r:?}"
        );
        assert_eq!(rate(&[1.0], &[0.0], 100, 0), None);
        let d = paired_rate((&counts, &km), (&counts, &km), 200, 0).unwrap();
        assert_eq!((d.value, d.lo, d.hi), (0.0, 0.0, 0.0));
    }
}
