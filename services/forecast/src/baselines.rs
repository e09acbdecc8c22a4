//! Baselines the STGCN must beat: last value, historical average at the same time of day,
//! and a linear autoregressive model per region. All forecast one step ahead.

/// ĥ_{t+1} = h_t.
pub fn last_value(history: &[Vec<f64>]) -> Option<Vec<f64>> {
    history.last().cloned()
}

/// The mean volume of each region at each step of the day, over training days.
#[derive(Debug, Clone, PartialEq)]
pub struct HistoricalAverage {
    /// `[step of day][region]`.
    means: Vec<Vec<f64>>,
}

impl HistoricalAverage {
    /// `days[d][step][region]`; days may differ in length (a step no day has stays unknown).
    pub fn fit(days: &[Vec<Vec<f64>>]) -> Self {
        let steps = days.iter().map(Vec::len).max().unwrap_or(0);
        let regions = days.iter().flatten().map(Vec::len).max().unwrap_or(0);
        let mut sums = vec![vec![0.0; regions]; steps];
        let mut counts = vec![0usize; steps];
        for day in days {
            for (s, volumes) in day.iter().enumerate() {
                counts[s] += 1;
                for (r, v) in volumes.iter().enumerate() {
                    sums[s][r] += v;
                }
            }
        }
        let means = sums
            .into_iter()
            .zip(counts)
            .map(|(row, n)| row.into_iter().map(|s| s / n.max(1) as f64).collect())
            .collect();
        Self { means }
    }

    /// The forecast for `step_of_day`.
    pub fn predict(&self, step_of_day: usize) -> Option<&[f64]> {
        self.means.get(step_of_day).map(Vec::as_slice)
    }
}

/// ĥ_r(t+1) = a_r0 + Σ_l a_rl · h_r(t+1−l), l = 1..p, fitted per region by least squares.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearAutoregressive {
    pub order: usize,
    /// `[region][0..=order]`: intercept, then lag 1 … lag p.
    pub coefficients: Vec<Vec<f64>>,
}

impl LinearAutoregressive {
    /// Fits on consecutive series `series[t][region]` (one per day, so no window spans days).
    pub fn fit(series: &[Vec<Vec<f64>>], order: usize) -> Option<Self> {
        let regions = series.iter().flatten().map(Vec::len).max()?;
        let mut coefficients = Vec::with_capacity(regions);
        for r in 0..regions {
            let mut rows = Vec::new();
            let mut targets = Vec::new();
            for day in series {
                for t in order..day.len() {
                    let mut row = vec![1.0];
                    row.extend((1..=order).map(|l| day[t - l][r]));
                    rows.extend(row);
                    targets.push(day[t][r]);
                }
            }
            let n = targets.len() as i64;
            if n <= order as i64 {
                return None;
            }
            let a = tch::Tensor::from_slice(&rows).reshape([n, order as i64 + 1]);
            let b = tch::Tensor::from_slice(&targets).reshape([n, 1]);
            // Ridge-free least squares; a tiny diagonal keeps a constant series solvable.
            let ata = a.transpose(0, 1).matmul(&a)
                + tch::Tensor::eye(order as i64 + 1, (tch::Kind::Double, tch::Device::Cpu)) * 1e-9;
            let atb = a.transpose(0, 1).matmul(&b);
            let x = tch::Tensor::linalg_solve(&ata, &atb, true).reshape([order as i64 + 1]);
            coefficients.push(Vec::<f64>::try_from(&x).ok()?);
        }
        Some(Self {
            order,
            coefficients,
        })
    }

    /// The forecast after `history` (oldest first, at least `order` steps).
    pub fn predict(&self, history: &[Vec<f64>]) -> Option<Vec<f64>> {
        if history.len() < self.order {
            return None;
        }
        Some(
            self.coefficients
                .iter()
                .enumerate()
                .map(|(r, a)| {
                    a[0] + (1..=self.order)
                        .map(|l| a[l] * history[history.len() - l][r])
                        .sum::<f64>()
                })
                .collect(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn last_value_and_historical_average() {
        assert_eq!(
            last_value(&[vec![1.0, 2.0], vec![3.0, 4.0]]),
            Some(vec![3.0, 4.0])
        );
        assert_eq!(last_value(&[]), None);
        let ha = HistoricalAverage::fit(&[
            vec![vec![2.0], vec![4.0]],
            vec![vec![4.0], vec![8.0], vec![1.0]],
        ]);
        assert_eq!(ha.predict(0), Some(&[3.0][..]));
        assert_eq!(ha.predict(1), Some(&[6.0][..]));
        assert_eq!(
            ha.predict(2),
            Some(&[1.0][..]),
            "only one day reached step 2"
        );
        assert_eq!(ha.predict(3), None);
    }

    #[test]
    fn autoregression_recovers_a_linear_recurrence() {
        // x_t = 5 + 0.5 x_{t-1} − 0.2 x_{t-2} in region 0; region 1 is twice region 0.
        let mut day = vec![vec![1.0, 2.0], vec![3.0, 6.0]];
        for t in 2..40 {
            let x: f64 = 5.0 + 0.5 * day[t - 1][0] - 0.2 * day[t - 2][0]
                + if t % 7 == 0 { 0.3 } else { 0.0 };
            day.push(vec![x, 2.0 * x]);
        }
        // Drop the perturbed steps from the check of the fit, not from the data.
        let model = LinearAutoregressive::fit(&[day.clone()], 2).unwrap();
        let a = &model.coefficients[0];
        assert!(
            (a[1] - 0.5).abs() < 0.05 && (a[2] + 0.2).abs() < 0.05,
            "{a:?}"
        );
        let next = model.predict(&day[..10]).unwrap();
        let truth = 5.0 + 0.5 * day[9][0] - 0.2 * day[8][0];
        assert!((next[0] - truth).abs() < 0.2, "{next:?} vs {truth}");
        assert!(model.predict(&day[..1]).is_none());
    }
}
