//! Means, sample standard deviations and 95 % intervals (Student's t), plain and paired by seed.

/// t_{0.975, df}: the two-sided 95 % quantile of Student's t (df ≥ 1; 1.96 beyond 30).
pub fn t_975(df: usize) -> f64 {
    const TABLE: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042,
    ];
    match df {
        0 => f64::NAN,
        1..=30 => TABLE[df - 1],
        _ => 1.96,
    }
}

/// Half-width of the 95 % confidence interval of a mean of `n` values with sample standard
/// deviation `std` (NaN for one value).
pub fn ci95_half_width(std: f64, n: usize) -> f64 {
    if n < 2 {
        return f64::NAN;
    }
    t_975(n - 1) * std / (n as f64).sqrt()
}

/// A policy against a baseline on the same seeds (same demand, starts and background): the
/// mean of the per-seed differences (policy − baseline), their standard deviation, the 95 %
/// interval of that mean, and the seeds that had both values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Paired {
    pub mean: f64,
    pub std: f64,
    pub low: f64,
    pub high: f64,
    pub n: usize,
}

impl Paired {
    /// `policy[i]` and `baseline[i]` are the same seed's values.
    pub fn of(policy: &[Option<f64>], baseline: &[Option<f64>]) -> Option<Self> {
        let diffs: Vec<f64> = policy
            .iter()
            .zip(baseline)
            .filter_map(|(a, b)| Some((*a)? - (*b)?))
            .collect();
        Self::of_values(&diffs)
    }

    /// The mean of `values` themselves with its 95 % interval: differences already taken
    /// seed by seed, or a level (None without any value).
    pub fn of_values(values: &[f64]) -> Option<Self> {
        let known: Vec<Option<f64>> = values.iter().copied().map(Some).collect();
        let (mean, std, n) = mean_std(&known)?;
        let half = ci95_half_width(std, n);
        Some(Self {
            mean,
            std,
            low: mean - half,
            high: mean + half,
            n,
        })
    }

    /// `+m [+lo, +hi]` with `digits` decimals, and `*` after it when `mark` and the interval
    /// excludes 0; the mean alone for one value.
    pub fn signed_text(&self, digits: usize, mark: bool) -> String {
        if self.n < 2 {
            return format!("{:+.digits$}", self.mean);
        }
        let star = if mark && self.significant() { "*" } else { "" };
        format!(
            "{:+.digits$} [{:+.digits$}, {:+.digits$}]{star}",
            self.mean, self.low, self.high
        )
    }

    /// `m [lo, hi]` of a quantity that is never negative; the mean alone for one value.
    pub fn level_text(&self, digits: usize) -> String {
        if self.n < 2 {
            return format!("{:.digits$}", self.mean);
        }
        format!("{:.digits$} [{:.digits$}, {:.digits$}]", self.mean, self.low, self.high)
    }

    /// Whether the interval excludes 0 (the difference is not chance at the 5 % level).
    pub fn significant(&self) -> bool {
        self.low > 0.0 || self.high < 0.0
    }
}

/// Mean and sample standard deviation of the defined values (None without any).
pub fn mean_std(values: &[Option<f64>]) -> Option<(f64, f64, usize)> {
    let known: Vec<f64> = values.iter().flatten().copied().collect();
    if known.is_empty() {
        return None;
    }
    let n = known.len() as f64;
    let mean = known.iter().sum::<f64>() / n;
    let var = if known.len() > 1 {
        known.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    Some((mean, var.sqrt(), known.len()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_and_sample_std_skip_undefined_runs() {
        let (m, s, n) = mean_std(&[Some(1.0), None, Some(3.0)]).unwrap();
        assert_eq!((m, n), (2.0, 2));
        assert!((s - std::f64::consts::SQRT_2).abs() < 1e-12);
        assert_eq!(mean_std(&[None]), None);
        assert_eq!(mean_std(&[Some(4.0)]), Some((4.0, 0.0, 1)));
    }

    #[test]
    fn a_paired_comparison_is_the_interval_of_the_per_seed_differences() {
        // Differences 2, 2.5, 3 (one seed lacks the baseline): mean 2.5, sd 0.5, t(2) = 4.303.
        let policy = [Some(12.0), Some(12.5), Some(13.0), Some(99.0)];
        let baseline = [Some(10.0), Some(10.0), Some(10.0), None];
        let p = Paired::of(&policy, &baseline).unwrap();
        assert_eq!((p.mean, p.std, p.n), (2.5, 0.5, 3));
        let half = 4.303 * 0.5 / 3f64.sqrt();
        assert!((p.low - (2.5 - half)).abs() < 1e-9 && (p.high - (2.5 + half)).abs() < 1e-9);
        assert!(p.significant());
        // Differences 1, 2, 3: mean 2 but sd 1 over three seeds, so the interval spans 0.
        let wide = Paired::of(&[Some(11.0), Some(12.0), Some(13.0)], &[Some(10.0); 3]).unwrap();
        assert!(wide.low < 0.0 && !wide.significant());
        // Same means seed by seed, but noise around them: not significant.
        let q = Paired::of(&[Some(1.0), Some(-1.0)], &[Some(0.0), Some(0.0)]).unwrap();
        assert_eq!(q.mean, 0.0);
        assert!(!q.significant());
        // Pairing matters: a constant offset on noisy seeds is significant paired.
        let noisy = [Some(5.0), Some(9.0), Some(2.0), Some(7.0)];
        let shifted: Vec<Option<f64>> = noisy.iter().map(|v| v.map(|x| x + 0.5)).collect();
        let r = Paired::of(&shifted, &noisy).unwrap();
        assert_eq!((r.mean, r.std), (0.5, 0.0));
        assert!(r.significant());
        assert_eq!(Paired::of(&[None], &[Some(1.0)]), None);
        assert_eq!(t_975(10), 2.228);
        assert_eq!(t_975(100), 1.96);
        assert!(ci95_half_width(1.0, 1).is_nan());
    }

    #[test]
    fn an_interval_of_values_is_printed_signed_or_as_a_level() {
        // 1, 2, 3: mean 2, sd 1, t(2) = 4.303, half-width 2.484.
        let p = Paired::of_values(&[1.0, 2.0, 3.0]).unwrap();
        assert_eq!(p.signed_text(2, true), "+2.00 [-0.48, +4.48]");
        assert_eq!(p.level_text(3), "2.000 [-0.484, 4.484]");
        let sure = Paired::of_values(&[1.0, 1.1, 0.9]).unwrap();
        assert_eq!(sure.signed_text(1, true), "+1.0 [+0.8, +1.2]*");
        assert_eq!(sure.signed_text(1, false), "+1.0 [+0.8, +1.2]");
        assert_eq!(Paired::of_values(&[-0.5]).unwrap().signed_text(3, true), "-0.500");
        assert_eq!(Paired::of_values(&[]), None);
    }
}
