//! Pictures of results: a run's per-step service rate and fleet CO2, and learning curves.
use plotters::prelude::*;
use star_closed_loop::metrics::StepRecord;
use std::path::Path;

/// The legend of every chart here: its labelled series on a translucent white box.
pub fn draw_legend<'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, SVGBackend<'a>, CT>,
) -> anyhow::Result<()> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

/// Writes an SVG with two panels sharing the time axis (simulated hours since the start).
pub fn write_steps_svg(path: &Path, steps: &[StepRecord], title: &str) -> anyhow::Result<()> {
    let Some(first) = steps.first() else {
        return Ok(());
    };
    let start = first.time_s - 90.0;
    let hours = |t: f64| (t - start) / 3600.0;
    let span = hours(steps.last().map_or(first.time_s, |s| s.time_s)).max(1e-3);
    let rate = |s: &StepRecord| {
        star_domain::service_rate(s.requests_served, s.requests_received).unwrap_or(0.0)
    };
    let co2_max = steps
        .iter()
        .map(|s| s.fleet_co2_kg)
        .fold(0.0, f64::max)
        .max(1e-3)
        * 1.05;
    let root = SVGBackend::new(path, (900, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 20))?;
    let (top, bottom) = root.split_vertically(290);
    let mut chart = ChartBuilder::on(&top)
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..span, 0.0..1.05)?;
    chart
        .configure_mesh()
        .y_desc("service rate (cumulative)")
        .draw()?;
    chart.draw_series(LineSeries::new(
        steps.iter().map(|s| (hours(s.time_s), rate(s))),
        &BLUE,
    ))?;
    let mut chart = ChartBuilder::on(&bottom)
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..span, 0.0..co2_max)?;
    chart
        .configure_mesh()
        .x_desc("simulated hours")
        .y_desc("fleet CO2 (kg, cumulative)")
        .draw()?;
    chart.draw_series(LineSeries::new(
        steps.iter().map(|s| (hours(s.time_s), s.fleet_co2_kg)),
        &RED,
    ))?;
    root.present()?;
    Ok(())
}

/// Writes an SVG of one line per series over an integer x (epochs, episodes); NaN points
/// are left out.
pub fn write_lines_svg<const N: usize>(
    path: &Path,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    names: &[&str; N],
    points: &[(usize, [f64; N])],
) -> anyhow::Result<()> {
    let Some(last) = points.last() else {
        return Ok(());
    };
    let finite = || {
        points
            .iter()
            .flat_map(|(_, ys)| ys.iter().copied())
            .filter(|y| y.is_finite())
    };
    let (low, high) = (
        finite().fold(f64::INFINITY, f64::min),
        finite().fold(f64::NEG_INFINITY, f64::max),
    );
    if !low.is_finite() {
        return Ok(());
    }
    let pad = ((high - low) * 0.05).max(1e-6);
    let root = SVGBackend::new(path, (900, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(
            points[0].0 as f64..(last.0 as f64).max(points[0].0 as f64 + 1.0),
            (low - pad)..(high + pad),
        )?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .draw()?;
    for (i, name) in names.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        chart
            .draw_series(LineSeries::new(
                points
                    .iter()
                    .filter(|(_, ys)| ys[i].is_finite())
                    .map(|(x, ys)| (*x as f64, ys[i])),
                color,
            ))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
    }
    draw_legend(&mut chart)?;
    root.present()?;
    Ok(())
}

/// Writes an SVG of stacked panels sharing an integer x axis, one series each; NaN points are
/// left out.
pub fn write_panels_svg(
    path: &Path,
    title: &str,
    x_desc: &str,
    panels: &[(&str, Vec<(usize, f64)>)],
) -> anyhow::Result<()> {
    let x_max = panels
        .iter()
        .flat_map(|(_, p)| p.iter().map(|(x, _)| *x))
        .max()
        .unwrap_or(0) as f64;
    let root = SVGBackend::new(path, (900, 260 * panels.len().max(1) as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 20))?;
    for ((name, points), area) in panels
        .iter()
        .zip(root.split_evenly((panels.len().max(1), 1)))
    {
        let finite = || points.iter().map(|(_, y)| *y).filter(|y| y.is_finite());
        let (low, high) = (
            finite().fold(f64::INFINITY, f64::min),
            finite().fold(f64::NEG_INFINITY, f64::max),
        );
        let (low, high) = if low.is_finite() {
            (low, high)
        } else {
            (0.0, 1.0)
        };
        let pad = ((high - low) * 0.1).max(1e-3);
        let mut chart = ChartBuilder::on(&area)
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..x_max.max(1.0), (low - pad)..(high + pad))?;
        chart.configure_mesh().x_desc(x_desc).y_desc(*name).draw()?;
        chart.draw_series(LineSeries::new(
            points
                .iter()
                .filter(|(_, y)| y.is_finite())
                .map(|(x, y)| (*x as f64, *y)),
            &BLUE,
        ))?;
        chart.draw_series(
            points
                .iter()
                .filter(|(_, y)| y.is_finite())
                .map(|(x, y)| Circle::new((*x as f64, *y), 3, BLUE.filled())),
        )?;
    }
    root.present()?;
    Ok(())
}

/// Writes an SVG of scatter panels side by side, y shared in meaning (each panel its own axes).
pub fn write_scatter_panels_svg(
    path: &Path,
    title: &str,
    panels: &[(&str, Vec<(f64, f64)>)],
) -> anyhow::Result<()> {
    let root = SVGBackend::new(path, (500 * panels.len().max(1) as u32, 450)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 16))?;
    for ((name, points), area) in panels
        .iter()
        .zip(root.split_evenly((1, panels.len().max(1))))
    {
        let range = |pick: fn(&(f64, f64)) -> f64| {
            let (lo, hi) = points
                .iter()
                .map(pick)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                });
            if lo.is_finite() {
                (
                    lo - (hi - lo).max(1e-3) * 0.05,
                    hi + (hi - lo).max(1e-3) * 0.05,
                )
            } else {
                (0.0, 1.0)
            }
        };
        let ((x0, x1), (y0, y1)) = (range(|p| p.0), range(|p| p.1));
        let mut chart = ChartBuilder::on(&area)
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc(*name)
            .y_desc("relative attention weight")
            .draw()?;
        chart.draw_series(
            points
                .iter()
                .map(|(x, y)| Circle::new((*x, *y), 2, BLUE.mix(0.5).filled())),
        )?;
    }
    root.present()?;
    Ok(())
}

/// Writes an SVG of stacked panels sharing an integer x axis labelled by `x_labels`, one line
/// per named series in each panel (a legend in the first); NaN points are left out.
pub fn write_series_panels_svg(
    path: &Path,
    title: &str,
    x_desc: &str,
    x_labels: &std::collections::BTreeMap<usize, String>,
    panels: &[(&str, Vec<(String, Vec<(usize, f64)>)>)],
) -> anyhow::Result<()> {
    let (Some(first), Some(last)) = (x_labels.keys().next(), x_labels.keys().next_back()) else {
        return Ok(());
    };
    let x_range = (*first as f64 - 0.2)..(*last as f64 + 0.2);
    let root = SVGBackend::new(path, (900, 320 * panels.len().max(1) as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 18))?;
    for (i, ((y_desc, series), area)) in panels
        .iter()
        .zip(root.split_evenly((panels.len().max(1), 1)))
        .enumerate()
    {
        let finite = || {
            series
                .iter()
                .flat_map(|(_, p)| p.iter().map(|(_, y)| *y))
                .filter(|y| y.is_finite())
        };
        let (low, high) = (
            finite().fold(f64::INFINITY, f64::min),
            finite().fold(f64::NEG_INFINITY, f64::max),
        );
        let (low, high) = if low.is_finite() { (low, high) } else { (0.0, 1.0) };
        let pad = ((high - low) * 0.1).max(1e-3);
        let mut chart = ChartBuilder::on(&area)
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(60)
            .build_cartesian_2d(x_range.clone(), (low - pad)..(high + pad))?;
        let label = |x: &f64| {
            let k = x.round();
            match x_labels.get(&(k as usize)) {
                Some(text) if (x - k).abs() < 1e-6 && k >= 0.0 => text.clone(),
                _ => String::new(),
            }
        };
        chart
            .configure_mesh()
            .x_labels(x_labels.len() * 2 + 1)
            .x_label_formatter(&label)
            .x_desc(x_desc)
            .y_desc(*y_desc)
            .draw()?;
        for (j, (name, points)) in series.iter().enumerate() {
            let color = Palette99::pick(j).to_rgba();
            let finite = points.iter().filter(|(_, y)| y.is_finite());
            let drawn = chart.draw_series(LineSeries::new(
                finite.clone().map(|(x, y)| (*x as f64, *y)),
                color.stroke_width(2),
            ))?;
            if i == 0 {
                drawn
                    .label(name.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
            }
            chart.draw_series(finite.map(|(x, y)| Circle::new((*x as f64, *y), 3, color.filled())))?;
        }
        if i == 0 {
            draw_legend(&mut chart)?;
        }
    }
    root.present()?;
    Ok(())
}

/// A run's own pictures in its output folder: steps.svg and, with attention records,
/// attention.svg (each vehicle's weight against its region's congestion and the nearest request).
pub fn write_run_plots(out: &Path, report: &star_closed_loop::RunReport) -> anyhow::Result<()> {
    let title = format!(
        "{} — policy {}, seed {}",
        report.scenario, report.policy, report.seed
    );
    write_steps_svg(&out.join("steps.svg"), &report.steps, &title)?;
    if !report.attention.is_empty() {
        let points =
            |x: &dyn Fn(&star_closed_loop::AttentionRecord) -> Option<f64>| {
                report
                    .attention
                    .iter()
                    .filter(|a| a.agents > 1)
                    .filter_map(|a| Some((x(a)?, a.relative_weight)))
                    .collect::<Vec<_>>()
            };
        write_scatter_panels_svg(
            &out.join("attention.svg"),
            &format!("{title}: attention weight × agents (1 = uniform), steps with 2+ agents"),
            &[
                (
                    "congestion of the vehicle's region / mean",
                    points(&|a| Some(a.relative_congestion).filter(|c| c.is_finite())),
                ),
                (
                    "distance to the nearest open request (m)",
                    points(&|a| a.nearest_request_m),
                ),
            ],
        )?;
    }
    Ok(())
}
