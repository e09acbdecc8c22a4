//! The CO2–service frontier across evaluations: one policy of each of several `star eval`
//! runs (read from their `table3.csv`) as a point, service rate against CO2 per passenger
//! with its 95 % interval over seeds both ways — the trade-off that the yardsticks trace.
use crate::charts::{Point, write_points};
use crate::error::{EntryFormatError, ReportError, Result};
use std::path::{Path, PathBuf};

/// `LABEL=TABLE3_CSV:POLICY`: which policy of which evaluation, and its legend label.
#[derive(Debug, Clone, PartialEq)]
pub struct FrontierEntry {
    pub label: String,
    pub table: PathBuf,
    pub policy: String,
}

impl std::str::FromStr for FrontierEntry {
    type Err = EntryFormatError;

    fn from_str(text: &str) -> std::result::Result<Self, EntryFormatError> {
        let bad = || EntryFormatError {
            text: text.to_owned(),
            expected: "LABEL=TABLE3_CSV:POLICY",
        };
        let (label, rest) = text.split_once('=').ok_or_else(bad)?;
        let (table, policy) = rest.rsplit_once(':').ok_or_else(bad)?;
        if label.is_empty() || table.is_empty() || policy.is_empty() {
            return Err(bad());
        }
        Ok(Self {
            label: label.to_owned(),
            table: table.into(),
            policy: policy.to_owned(),
        })
    }
}

/// One row of a `table3.csv`, as [`crate::tables`] writes it.
#[derive(Debug, serde::Deserialize)]
struct TableRow {
    fleet: u64,
    policy: String,
    metric: String,
    mean: f64,
    ci95_low: f64,
    ci95_high: f64,
}

/// The entry's point at `fleet`: an error naming the file (and line, for a row that does not
/// parse) or the missing fleet and policy.
pub fn point(entry: &FrontierEntry, fleet: u64) -> Result<Point> {
    let file = &entry.table;
    let bad = |e| ReportError::csv(file, "not a table3.csv row", e);
    let mut reader = csv::Reader::from_path(file).map_err(bad)?;
    let (mut service, mut co2) = (None, None);
    for row in reader.deserialize::<TableRow>() {
        let row = row.map_err(bad)?;
        if row.fleet != fleet || row.policy != entry.policy {
            continue;
        }
        let value = Some((row.mean, row.ci95_low, row.ci95_high));
        match row.metric.as_str() {
            "service_rate" => service = value,
            "co2_per_passenger_kg" => co2 = value,
            _ => {}
        }
    }
    match (service, co2) {
        (Some(x), Some(y)) => Ok(Point {
            label: entry.label.clone(),
            x,
            y,
        }),
        _ => Err(ReportError::Nothing(format!(
            "{}: no fleet {fleet} rows of policy '{}' with both service_rate and co2_per_passenger_kg",
            file.display(),
            entry.policy
        ))),
    }
}

/// Reads every entry's point and draws them to `out` (SVG).
pub fn write(out: &Path, fleet: u64, entries: &[FrontierEntry]) -> Result<Vec<Point>> {
    let points = entries
        .iter()
        .map(|e| point(e, fleet))
        .collect::<Result<Vec<_>>>()?;
    write_points(
        out,
        &format!("Fleet {fleet}: mean and 95 % interval over seeds"),
        (
            "service rate (higher is better)",
            "CO2 per passenger, kg (lower is better)",
        ),
        &points,
    )
    .map_err(|e| ReportError::plot(out, e))?;
    Ok(points)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE: &str = "fleet,policy,metric,mean,std,runs,ci95_low,ci95_high\n\
        100,none,co2_per_passenger_kg,0.918000,0.010000,10,0.911000,0.925000\n\
        100,none,service_rate,0.799000,0.020000,10,0.785000,0.813000\n\
        100,oracle-eco,service_rate,0.850000,0.010000,1,NaN,NaN\n\
        100,oracle-eco,co2_per_passenger_kg,0.940000,0.000000,1,NaN,NaN\n\
        10,none,service_rate,0.5,0.1,10,0.4,0.6\n";

    #[test]
    fn a_point_is_the_policys_two_metrics_at_the_fleet_and_a_bad_entry_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let table = dir.path().join("table3.csv");
        std::fs::write(&table, TABLE).unwrap();
        let entry = |arg: &str| arg.parse::<FrontierEntry>().unwrap();
        let none = entry(&format!("none={}:none", table.display()));
        assert_eq!(none.policy, "none");
        let p = point(&none, 100).unwrap();
        assert_eq!((p.x, p.y), ((0.799, 0.785, 0.813), (0.918, 0.911, 0.925)));
        // Fleet 10 has no CO2 row.
        let e = point(&none, 10).unwrap_err().to_string();
        assert!(e.contains("no fleet 10 rows of policy 'none'"), "{e}");
        let svg = dir.path().join("frontier.svg");
        let oracle = entry(&format!("oracle={}:oracle-eco", table.display()));
        let points = write(&svg, 100, &[none, oracle]).unwrap();
        assert!(points[1].x.1.is_nan(), "a single run has no interval");
        let drawn = std::fs::read_to_string(&svg).unwrap();
        assert!(drawn.contains("<svg") && drawn.contains("oracle"), "{drawn}");
        for bad in ["none", "=t.csv:none", "none=t.csv", "none=:none"] {
            let e = bad.parse::<FrontierEntry>().unwrap_err().to_string();
            assert!(e.contains("expected LABEL=TABLE3_CSV:POLICY"), "{bad}: {e}");
        }
        std::fs::write(&table, format!("{TABLE}100,ha,service_rate,high,0,1,0,0\n")).unwrap();
        let ha = entry(&format!("ha={}:ha", table.display()));
        let e = point(&ha, 100).unwrap_err();
        assert!(matches!(e, ReportError::Csv { line: 7, .. }), "{e:?}");
        assert!(e.to_string().contains("table3.csv:7: not a table3.csv row"), "{e}");
        let e = point(&entry("x=nowhere.csv:none"), 100).unwrap_err();
        assert!(matches!(e, ReportError::Read { .. }), "{e:?}");
        assert!(e.to_string().starts_with("cannot read nowhere.csv"), "{e}");
    }
}
