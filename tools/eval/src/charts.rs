//! The sweep's charts: bars of CO2 per passenger and service rate, and the trade-off scatter.
use crate::stats::mean_std;
use crate::tables::{Cell, metric};
use plotters::prelude::*;
use std::path::Path;

/// CO2 per passenger and service rate per policy, grouped by fleet size, with ±1 std bars.
pub fn write_bars(path: &Path, results: &[Cell]) -> anyhow::Result<()> {
    let root = SVGBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((2, 1));
    let groups: Vec<usize> = results
        .iter()
        .map(|(f, _, _)| *f)
        .fold(Vec::new(), |mut v, f| {
            if !v.contains(&f) {
                v.push(f);
            }
            v
        });
    let policies: Vec<&str> =
        results
            .iter()
            .map(|(_, p, _)| p.as_str())
            .fold(Vec::new(), |mut v, p| {
                if !v.contains(&p) {
                    v.push(p);
                }
                v
            });
    for ((name, title), area) in [
        ("co2_per_passenger_kg", "CO2 per passenger (kg)"),
        ("service_rate", "service rate"),
    ]
    .into_iter()
    .zip(panels)
    {
        let bars: Vec<(usize, usize, f64, f64)> = results
            .iter()
            .filter_map(|(f, p, runs)| {
                let (m, s, _) =
                    mean_std(&runs.iter().map(|r| metric(r, name)).collect::<Vec<_>>())?;
                Some((
                    groups.iter().position(|g| g == f)?,
                    policies.iter().position(|q| q == p)?,
                    m,
                    s,
                ))
            })
            .collect();
        let top = bars
            .iter()
            .map(|(_, _, m, s)| m + s)
            .fold(0.0, f64::max)
            .max(1e-3)
            * 1.1;
        let width = policies.len() as f64 + 1.0;
        let mut chart = ChartBuilder::on(&area)
            .caption(title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..width * groups.len() as f64, 0.0..top)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(groups.len() * 2)
            .x_label_formatter(&|x| {
                let g = (*x / width).floor() as usize;
                groups
                    .get(g)
                    .map_or(String::new(), |f| format!("fleet {f}"))
            })
            .draw()?;
        for (g, p, m, s) in &bars {
            let x0 = *g as f64 * width + *p as f64 + 0.5;
            let color = Palette99::pick(*p).to_rgba();
            chart.draw_series(std::iter::once(Rectangle::new(
                [(x0, 0.0), (x0 + 0.8, *m)],
                color.filled(),
            )))?;
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(x0 + 0.4, (m - s).max(0.0)), (x0 + 0.4, m + s)],
                BLACK,
            )))?;
        }
        for (p, policy) in policies.iter().enumerate() {
            let color = Palette99::pick(p).to_rgba();
            chart
                .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())?
                .label(*policy)
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 10, y + 5)], color.filled())
                });
        }
        crate::plot::draw_legend(&mut chart)?;
    }
    root.present()?;
    Ok(())
}

/// The trade-off: each policy × fleet as one point, service rate against CO2 per passenger,
/// with ±1 std bars both ways (down and right is better). An eco-weight sweep run as
/// `star@eco-W` variants shows as a curve of points beside the baselines.
pub fn write_tradeoff(path: &Path, results: &[Cell]) -> anyhow::Result<()> {
    let points: Vec<Point> = results
        .iter()
        .filter_map(|(fleet, policy, runs)| {
            let of = |name| mean_std(&runs.iter().map(|r| metric(r, name)).collect::<Vec<_>>());
            let (sr, sr_std, _) = of("service_rate")?;
            let (co2, co2_std, _) = of("co2_per_passenger_kg")?;
            Some(Point {
                label: format!("{policy} (fleet {fleet})"),
                x: (sr, sr - sr_std, sr + sr_std),
                y: (co2, co2 - co2_std, co2 + co2_std),
            })
        })
        .collect();
    write_points(
        path,
        "CO2 per passenger against service rate (mean ± std over seeds)",
        ("service rate", "CO2 per passenger (kg)"),
        &points,
    )
}

/// A labelled point with a bar each way: (value, low, high) on each axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    pub label: String,
    pub x: (f64, f64, f64),
    pub y: (f64, f64, f64),
}

/// Points with their bars on one chart, a colour and legend entry each (nothing for none).
/// A bar end that is not finite (a single run's interval) is drawn at the point.
pub fn write_points(
    path: &Path,
    caption: &str,
    (x_desc, y_desc): (&str, &str),
    points: &[Point],
) -> anyhow::Result<()> {
    if points.is_empty() {
        return Ok(());
    }
    let bar = |(v, lo, hi): (f64, f64, f64)| {
        let end = |e: f64| if e.is_finite() { e } else { v };
        (v, end(lo), end(hi))
    };
    let points: Vec<Point> = points
        .iter()
        .map(|p| Point {
            label: p.label.clone(),
            x: bar(p.x),
            y: bar(p.y),
        })
        .collect();
    let span = |lo: f64, hi: f64| {
        let pad = ((hi - lo) * 0.1).max(1e-3);
        (lo - pad)..(hi + pad)
    };
    let range = |axis: fn(&Point) -> (f64, f64, f64)| {
        points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(axis(p).1), hi.max(axis(p).2))
            })
    };
    let (x_lo, x_hi) = range(|p| p.x);
    let (y_lo, y_hi) = range(|p| p.y);
    let root = SVGBackend::new(path, (900, 650)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(span(x_lo, x_hi), span(y_lo, y_hi))?;
    chart.configure_mesh().x_desc(x_desc).y_desc(y_desc).draw()?;
    for (i, p) in points.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        let ((x, x_lo, x_hi), (y, y_lo, y_hi)) = (p.x, p.y);
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(x_lo, y), (x_hi, y)],
            color,
        )))?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(x, y_lo), (x, y_hi)],
            color,
        )))?;
        chart
            .draw_series(std::iter::once(Circle::new((x, y), 5, color.filled())))?
            .label(p.label.as_str())
            .legend(move |(x, y)| Circle::new((x + 5, y), 4, color.filled()));
    }
    crate::plot::draw_legend(&mut chart)?;
    root.present()?;
    Ok(())
}
