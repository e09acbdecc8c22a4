//! The paper's Fig. 5 as numbers: how STAR's attention weight of a vehicle relates to its
//! region's congestion and to its distance from the nearest open request, over every
//! `attention.csv` of an evaluation (a STAR run writes one). Pearson's and Spearman's
//! correlation of the relative weight (α_v · n, 1 = uniform) with each; a mixer that learned
//! credit assignment would show weights that move with them, |r| < 0.1 is no structure.
use crate::error::{ReportError, Result};
use crate::eval_dir::{name, subdirs};
use std::fmt::Write as _;
use std::path::Path;

/// The `attention.csv` columns this report reads.
#[derive(Debug, serde::Deserialize)]
struct AttentionRow {
    relative_weight: f64,
    agents: u64,
    relative_congestion: f64,
    /// Empty when no request was open.
    nearest_request_m: Option<f64>,
}

/// One policy folder's decisions.
#[derive(Debug, Clone, PartialEq)]
pub struct AttentionSummary {
    pub fleet: u64,
    pub policy: String,
    /// Vehicles' weights counted (in steps with at least two agents).
    pub decisions: usize,
    pub pearson_congestion: f64,
    pub spearman_congestion: f64,
    pub pearson_distance: f64,
    pub spearman_distance: f64,
}

/// Pearson's r (NaN for fewer than 3 values or a constant series).
pub fn pearson(xs: &[f64], ys: &[f64]) -> f64 {
    let n = xs.len();
    if n < 3 || ys.len() != n {
        return f64::NAN;
    }
    let (mx, my) = (
        xs.iter().sum::<f64>() / n as f64,
        ys.iter().sum::<f64>() / n as f64,
    );
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (x, y) in xs.iter().zip(ys) {
        sxy += (x - mx) * (y - my);
        sxx += (x - mx).powi(2);
        syy += (y - my).powi(2);
    }
    if sxx > 0.0 && syy > 0.0 {
        sxy / (sxx * syy).sqrt()
    } else {
        f64::NAN
    }
}

/// Ranks from 0, ties given their mean rank.
pub fn ranks(xs: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..xs.len()).collect();
    order.sort_by(|&a, &b| xs[a].total_cmp(&xs[b]));
    let mut ranks = vec![0.0; xs.len()];
    let mut i = 0;
    while i < order.len() {
        let mut j = i;
        while j + 1 < order.len() && xs[order[j + 1]] == xs[order[i]] {
            j += 1;
        }
        for &k in &order[i..=j] {
            ranks[k] = (i + j) as f64 / 2.0;
        }
        i = j + 1;
    }
    ranks
}

/// Spearman's ρ: Pearson's r of the ranks.
pub fn spearman(xs: &[f64], ys: &[f64]) -> f64 {
    pearson(&ranks(xs), &ranks(ys))
}

/// Every policy folder of `root/fleet-F/` whose name is in `policies` (default: every `star*`
/// one), over all its seeds' attention.csv; a row that does not parse is an error naming the
/// file and line.
pub fn summaries(root: &Path, policies: &[String]) -> Result<Vec<AttentionSummary>> {
    let mut out = Vec::new();
    for fleet_dir in subdirs(root)? {
        let Some(fleet) = name(&fleet_dir).strip_prefix("fleet-").and_then(|f| f.parse().ok())
        else {
            continue;
        };
        for policy_dir in subdirs(&fleet_dir)? {
            let policy = name(&policy_dir);
            let wanted = if policies.is_empty() {
                policy.starts_with("star")
            } else {
                policies.contains(&policy)
            };
            if !wanted {
                continue;
            }
            let (mut weight, mut congestion, mut distance) = (Vec::new(), Vec::new(), Vec::new());
            for seed_dir in subdirs(&policy_dir)? {
                let file = seed_dir.join("attention.csv");
                if !file.exists() {
                    continue;
                }
                let bad = |e| ReportError::csv(&file, "not an attention.csv row", e);
                let mut reader = csv::Reader::from_path(&file).map_err(bad)?;
                for row in reader.deserialize::<AttentionRow>() {
                    let row = row.map_err(bad)?;
                    // One agent: its weight is 1 whatever it learned.
                    let Some(nearest) = row.nearest_request_m else {
                        continue;
                    };
                    let values = [row.relative_weight, row.relative_congestion, nearest];
                    if row.agents < 2 || !values.iter().all(|v| v.is_finite()) {
                        continue;
                    }
                    weight.push(values[0]);
                    congestion.push(values[1]);
                    distance.push(values[2]);
                }
            }
            out.push(AttentionSummary {
                fleet,
                policy,
                decisions: weight.len(),
                pearson_congestion: pearson(&weight, &congestion),
                spearman_congestion: spearman(&weight, &congestion),
                pearson_distance: pearson(&weight, &distance),
                spearman_distance: spearman(&weight, &distance),
            });
        }
    }
    Ok(out)
}

pub fn markdown(rows: &[AttentionSummary]) -> String {
    let mut md = String::from(
        "| fleet | policy | decisions (multi-agent steps) | r(weight, congestion) | ρ | r(weight, nearest request m) | ρ |\n|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        if r.decisions == 0 {
            let _ = writeln!(md, "| {} | {} | 0 | — | — | — | — |", r.fleet, r.policy);
            continue;
        }
        let _ = writeln!(
            md,
            "| {} | {} | {} | {:+.3} | {:+.3} | {:+.3} | {:+.3} |",
            r.fleet,
            r.policy,
            r.decisions,
            r.pearson_congestion,
            r.spearman_congestion,
            r.pearson_distance,
            r.spearman_distance
        );
    }
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn correlations_are_pearsons_and_spearmans_with_ties_ranked_by_their_mean() {
        assert_eq!(ranks(&[3.0, 1.0, 3.0, 2.0]), [2.5, 0.0, 2.5, 1.0]);
        assert!((pearson(&[1.0, 2.0, 3.0], &[2.0, 4.0, 6.0]) - 1.0).abs() < 1e-12);
        assert!((pearson(&[1.0, 2.0, 3.0], &[3.0, 2.0, 1.0]) + 1.0).abs() < 1e-12);
        // Monotone but not linear: ρ = 1, r < 1.
        let (x, y) = ([1.0, 2.0, 3.0, 4.0], [1.0, 4.0, 9.0, 100.0]);
        assert!((spearman(&x, &y) - 1.0).abs() < 1e-12);
        assert!(pearson(&x, &y) < 0.95);
        assert!(pearson(&[1.0, 1.0, 1.0], &[1.0, 2.0, 3.0]).is_nan());
        assert!(pearson(&[1.0, 2.0], &[1.0, 2.0]).is_nan());
    }

    #[test]
    fn star_folders_are_summarised_over_their_seeds_and_single_agent_steps_left_out() {
        let dir = tempfile::tempdir().unwrap();
        let header = "step,vehicle,relative_weight,agents,relative_congestion,nearest_request_m\n";
        let star = dir.path().join("fleet-10/star/seed-1");
        std::fs::create_dir_all(&star).unwrap();
        std::fs::write(
            star.join("attention.csv"),
            format!("{header}1,a,0.5,2,0.5,100\n1,b,1.5,2,1.5,300\n2,a,1.0,3,1.0,200\n3,c,9.0,1,0.1,5\n4,a,7.0,2,0.7,\n"),
        )
        .unwrap();
        std::fs::create_dir_all(dir.path().join("fleet-10/none/seed-1")).unwrap();
        let rows = summaries(dir.path(), &[]).unwrap();
        assert_eq!(rows.len(), 1, "only star* folders by default");
        assert_eq!((rows[0].policy.as_str(), rows[0].decisions), ("star", 3));
        assert!((rows[0].pearson_congestion - 1.0).abs() < 1e-12);
        assert!((rows[0].spearman_distance - 1.0).abs() < 1e-12);
        let md = markdown(&rows);
        assert!(md.contains("| 10 | star | 3 | +1.000 | +1.000 | +1.000 | +1.000 |"), "{md}");
        let none = summaries(dir.path(), &["none".to_owned()]).unwrap();
        assert!(markdown(&none).contains("| 10 | none | 0 | — |"));
        std::fs::write(star.join("attention.csv"), format!("{header}1,a,heavy,2,0.5,100\n")).unwrap();
        let e = summaries(dir.path(), &[]).unwrap_err();
        assert!(matches!(e, ReportError::Csv { line: 2, .. }), "{e:?}");
        assert!(e.to_string().contains("attention.csv:2: not an attention.csv row"), "{e}");
    }
}
