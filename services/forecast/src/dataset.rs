//! Sliding windows over logged region volumes, split by day, and the error measures the
//! model and its baselines are compared with.
use star_domain::RegionVolumes;

/// One training example: N_h steps in, the next N_p steps out (`[step][region]`).
#[derive(Debug, Clone, PartialEq)]
pub struct Window {
    pub input: Vec<Vec<f64>>,
    pub target: Vec<Vec<f64>>,
    /// Index within its day of the first target step (for the same-time-of-day average).
    pub target_step_of_day: usize,
}

/// A day (one simulated episode) of volumes, in step order.
#[derive(Debug, Clone, PartialEq)]
pub struct Day {
    pub volumes: Vec<Vec<f64>>,
}

impl Day {
    /// From a run's logged volumes (any order); steps are sorted, gaps are not filled.
    pub fn from_logged(mut logged: Vec<RegionVolumes>) -> Self {
        logged.sort_by_key(|v| v.step);
        Self {
            volumes: logged.into_iter().map(|v| v.volumes).collect(),
        }
    }

    /// Every window of `history` steps followed by `horizon` steps.
    pub fn windows(&self, history: usize, horizon: usize) -> Vec<Window> {
        if self.volumes.len() < history + horizon {
            return Vec::new();
        }
        (history..=self.volumes.len() - horizon)
            .map(|t| Window {
                input: self.volumes[t - history..t].to_vec(),
                target: self.volumes[t..t + horizon].to_vec(),
                target_step_of_day: t,
            })
            .collect()
    }
}

/// Whole days to training, validation and test, in order: the last `test` days are the test
/// set, the `validation` days before them validate, the rest train.
pub fn split_by_day(
    days: &[Day],
    validation: usize,
    test: usize,
) -> Option<(&[Day], &[Day], &[Day])> {
    if days.len() < validation + test + 1 {
        return None;
    }
    let train_end = days.len() - validation - test;
    Some((
        &days[..train_end],
        &days[train_end..train_end + validation],
        &days[train_end + validation..],
    ))
}

/// MAE, RMSE and MAPE (over truths above zero, in %) of forecasts against truths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Errors {
    pub mae: f64,
    pub rmse: f64,
    pub mape: f64,
}

pub fn errors<'a>(pairs: impl IntoIterator<Item = (&'a [f64], &'a [f64])>) -> Option<Errors> {
    let (mut abs, mut sq, mut pct, mut n, mut n_pct) = (0.0, 0.0, 0.0, 0usize, 0usize);
    for (forecast, truth) in pairs {
        for (f, t) in forecast.iter().zip(truth) {
            let e = f - t;
            abs += e.abs();
            sq += e * e;
            n += 1;
            if *t > 0.0 {
                pct += (e / t).abs();
                n_pct += 1;
            }
        }
    }
    (n > 0).then(|| Errors {
        mae: abs / n as f64,
        rmse: (sq / n as f64).sqrt(),
        mape: if n_pct > 0 {
            100.0 * pct / n_pct as f64
        } else {
            f64::NAN
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn windows_cover_every_position_and_split_keeps_days_whole() {
        let day = Day::from_logged(
            (0..6)
                .rev()
                .map(|s| RegionVolumes {
                    step: s,
                    time_s: s as f64 * 90.0,
                    volumes: vec![s as f64],
                })
                .collect(),
        );
        let w = day.windows(3, 1);
        assert_eq!(w.len(), 3);
        assert_eq!(w[0].input, vec![vec![0.0], vec![1.0], vec![2.0]]);
        assert_eq!(
            (w[0].target.clone(), w[0].target_step_of_day),
            (vec![vec![3.0]], 3)
        );
        assert_eq!(w[2].target, vec![vec![5.0]]);
        assert!(day.windows(6, 1).is_empty());

        let days = vec![day.clone(), day.clone(), day.clone(), day];
        let (train, val, test) = split_by_day(&days, 1, 1).unwrap();
        assert_eq!((train.len(), val.len(), test.len()), (2, 1, 1));
        assert!(split_by_day(&days[..2], 1, 1).is_none());
    }

    #[test]
    fn error_measures() {
        let f = [1.0, 2.0, 4.0];
        let t = [2.0, 2.0, 0.0];
        let e = errors([(&f[..], &t[..])]).unwrap();
        assert!((e.mae - 5.0 / 3.0).abs() < 1e-12);
        assert!((e.rmse - (17.0f64 / 3.0).sqrt()).abs() < 1e-12);
        // MAPE skips the zero truth: (|−1/2| + 0) / 2.
        assert!((e.mape - 25.0).abs() < 1e-12);
        assert!(errors(std::iter::empty()).is_none());
    }
}
