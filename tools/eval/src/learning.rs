//! One column of several `star train` learning curves (`OUT/learning.csv`) against the
//! episode, a line per training: e.g. `mean_forecast_mae`, how far each joint training moved
//! its encoder's forecasts. Episodes whose value is empty are left out of their line.
use crate::error::{EntryFormatError, ReportError, Result};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// `LABEL=LEARNING_CSV` (a label may hold `=`: the file is after the last one).
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    pub label: String,
    pub file: PathBuf,
}

impl std::str::FromStr for Curve {
    type Err = EntryFormatError;

    fn from_str(text: &str) -> std::result::Result<Self, EntryFormatError> {
        match text.rsplit_once('=') {
            Some((label, file)) if !label.is_empty() && !file.is_empty() => Ok(Self {
                label: label.to_owned(),
                file: file.into(),
            }),
            _ => Err(EntryFormatError {
                text: text.to_owned(),
                expected: "LABEL=LEARNING_CSV",
            }),
        }
    }
}

/// (episode, value) of `column` in a learning.csv; an error names the file, and the line of a
/// value that is not a number, or the columns there are.
pub fn series(file: &Path, column: &str) -> Result<Vec<(usize, f64)>> {
    let bad = |e| ReportError::csv(file, "not a learning.csv row", e);
    let mut reader = csv::Reader::from_path(file).map_err(bad)?;
    let headers = reader.headers().map_err(bad)?.clone();
    let find = |name: &str| {
        headers
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| ReportError::NoColumn {
                path: file.to_owned(),
                column: name.to_owned(),
                columns: headers.iter().map(str::to_owned).collect(),
            })
    };
    let (episode, at) = (find("episode")?, find(column)?);
    let mut points = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let line = i + 2;
        let record = record.map_err(bad)?;
        let value = record.get(at).unwrap_or("").trim();
        if value.is_empty() {
            continue;
        }
        let number = |text: &str| {
            text.trim().parse::<f64>().map_err(|_| ReportError::NotANumber {
                path: file.to_owned(),
                line,
                text: text.to_owned(),
            })
        };
        points.push((number(record.get(episode).unwrap_or(""))? as usize, number(value)?));
    }
    if points.is_empty() {
        return Err(ReportError::Nothing(format!(
            "{}: column '{column}' is empty",
            file.display()
        )));
    }
    Ok(points)
}

/// Reads every curve's column and draws them on one chart (SVG).
pub fn write_svg(out: &Path, column: &str, title: &str, curves: &[Curve]) -> Result<()> {
    let mut lines = Vec::new();
    let mut episodes = BTreeMap::new();
    for c in curves {
        let points = series(&c.file, column)?;
        for (e, _) in &points {
            episodes.insert(*e, e.to_string());
        }
        lines.push((c.label.clone(), points));
    }
    crate::plot::write_series_panels_svg(out, title, "episode", &episodes, &[(column, lines)])
        .map_err(|e| ReportError::plot(out, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_column_is_read_by_episode_and_bad_files_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("learning.csv");
        std::fs::write(&file, "episode,reward,mean_forecast_mae\n1,-3.0,\n2,-2.0,0.50\n3,-1.0,0.25\n").unwrap();
        assert_eq!(series(&file, "mean_forecast_mae").unwrap(), [(2, 0.5), (3, 0.25)]);
        assert_eq!(series(&file, "reward").unwrap().len(), 3);
        let e = series(&file, "loss").unwrap_err().to_string();
        assert!(e.contains("no column 'loss' (columns: episode, reward, mean_forecast_mae)"), "{e}");
        let svg = dir.path().join("mae.svg");
        let curve: Curve = format!("λ=0.1={}", file.display()).parse().unwrap();
        assert_eq!(curve.label, "λ=0.1");
        write_svg(&svg, "mean_forecast_mae", "forecast MAE", &[curve]).unwrap();
        assert!(std::fs::read_to_string(&svg).unwrap().contains("λ=0.1"));
        std::fs::write(&file, "episode,reward\n1,low\n").unwrap();
        let e = series(&file, "reward").unwrap_err().to_string();
        assert!(e.contains("learning.csv:2: 'low' is not a number"), "{e}");
        assert!("nolabel".parse::<Curve>().is_err());
    }
}
