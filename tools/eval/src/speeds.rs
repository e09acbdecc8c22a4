//! How fast the traffic of bare SUMO runs moves, half hour by half hour: the calibration
//! check of a congested world against a measured street speed. A folder holds runs
//! `trips-RUN.xml` (SUMO's `--tripinfo-output`), `stats-RUN.xml` (`--statistic-output`, written
//! at the run's end, so a run without it is still going and left out) and optionally
//! `summary-RUN.xml` (`--summary-output`: vehicles on the network per second).
//!
//! Speed of a half hour = total route length / total duration of the trips departing in it (a
//! long trip weighs by its length); travel-time index = duration / (duration − time loss). The
//! "L1" speeds measure simulated trips the way taxi records measure real ones: the Manhattan
//! distance between the departure and arrival lanes on the street grid rotated by
//! [`MANHATTAN_GRID_ANGLE_DEG`] over the duration, a trip-weighted harmonic mean of trips
//! longer than 50 m (needs the network the runs drove). Only trips that arrived count, so
//! where many are still driving at the end the last half hours read too fast.
//!
//! A run named `xK` had its background scaled by K, `xK-fF` also drove at F times the speed
//! limit; any other name is a named scenario's own files ("as built").
use crate::error::{ReportError, Result};
use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};
use std::collections::{BTreeMap, HashMap};
use star_sumo_bridge::tripinfo::{attribute, number};
use std::fmt::Write as _;
use std::io::BufRead;
use std::path::{Path, PathBuf};

pub const MPS_TO_MPH: f64 = 2.236_936;
/// The rotation that makes Manhattan's avenues run north (pyhailing's, for its trip speeds).
pub const MANHATTAN_GRID_ANGLE_DEG: f64 = 29.0;
const SLOT_S: f64 = 1800.0;
const MIN_L1_M: f64 = 50.0;

/// The check's settings: the window, and the measured speed with its tolerance.
#[derive(Debug, Clone)]
pub struct SpeedCheck {
    pub begin_s: f64,
    pub end_s: f64,
    pub target_mph: f64,
    /// Tolerance as a share of the target (0.15: ± 15 %).
    pub band: f64,
}

impl SpeedCheck {
    pub fn band_mph(&self) -> (f64, f64) {
        (self.target_mph * (1.0 - self.band), self.target_mph * (1.0 + self.band))
    }

    fn slot(&self, time_s: f64) -> i64 {
        ((time_s - self.begin_s) / SLOT_S).floor() as i64
    }

    /// `HH:MM` of the start of half hour `slot` of the window.
    pub fn slot_label(&self, slot: i64) -> String {
        let start = self.begin_s + slot as f64 * SLOT_S;
        let minutes = (start / 60.0).round() as i64;
        format!("{:02}:{:02}", minutes.div_euclid(60), minutes.rem_euclid(60))
    }
}

/// The trips that departed in one half hour.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Slot {
    pub length_m: f64,
    pub duration_s: f64,
    pub time_loss_s: f64,
    pub trips: u64,
    /// Σ duration / L1 distance over the trips with one, and their number.
    pub pace_s_per_m: f64,
    pub l1_trips: u64,
}

impl Slot {
    pub fn mph(&self) -> Option<f64> {
        (self.duration_s > 0.0).then(|| self.length_m / self.duration_s * MPS_TO_MPH)
    }

    pub fn l1_mph(&self) -> Option<f64> {
        (self.pace_s_per_m > 0.0).then(|| self.l1_trips as f64 / self.pace_s_per_m * MPS_TO_MPH)
    }
}

/// One run: its trips by half hour and what SUMO's statistics say about its end.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSpeeds {
    pub name: String,
    pub slots: BTreeMap<i64, Slot>,
    /// (all teleports, those out of a jam).
    pub teleports: Option<(u64, u64)>,
    /// Vehicles still driving at the end, and not yet inserted.
    pub running_waiting: Option<(u64, u64)>,
    /// Simulated time the run ended at (earlier than the window's end: it was stopped).
    pub ended_s: Option<f64>,
    /// Mean vehicles on the network per half hour, where a summary was written.
    pub on_network: Option<BTreeMap<i64, f64>>,
}

impl RunSpeeds {
    /// (background scale K, friction F) of a run named `xK` or `xK-fF`.
    pub fn scale(&self) -> Option<(f64, Option<f64>)> {
        let rest = self.name.strip_prefix('x')?;
        match rest.split_once("-f") {
            Some((k, f)) => Some((k.parse().ok()?, Some(f.parse().ok()?))),
            None => Some((rest.parse().ok()?, None)),
        }
    }

    pub fn label(&self) -> String {
        match self.scale() {
            Some((k, None)) => format!("× {k}"),
            Some((k, Some(f))) => format!("× {k}, friction {f}"),
            None => format!("{} as built", self.name),
        }
    }

    /// Order of the table: by friction (none = 1), then scale; named scenarios as × 1.
    fn order(&self) -> (f64, f64) {
        self.scale().map_or((1.0, 1.0), |(k, f)| (f.unwrap_or(1.0), k))
    }

    fn mph(&self) -> Vec<f64> {
        self.slots.values().filter_map(Slot::mph).collect()
    }

    fn stopped_early(&self, check: &SpeedCheck) -> Option<f64> {
        self.ended_s.filter(|end| *end < check.end_s - 1.0)
    }

    /// Every half hour within the band, and the run not stopped before the window's end.
    pub fn in_band(&self, check: &SpeedCheck) -> bool {
        let (lo, hi) = check.band_mph();
        self.mph().iter().all(|v| (lo..=hi).contains(v)) && self.stopped_early(check).is_none()
    }
}

/// Calls `each` with every element start of an XML file (gzip-compressed if it ends in .gz).
fn each_element(path: &Path, mut each: impl FnMut(&BytesStart<'_>)) -> Result<()> {
    let file = std::fs::File::open(path).map_err(ReportError::read(path))?;
    let input: Box<dyn BufRead> = if path.extension().is_some_and(|e| e == "gz") {
        Box::new(std::io::BufReader::new(flate2::read::GzDecoder::new(file)))
    } else {
        Box::new(std::io::BufReader::new(file))
    };
    let mut reader = Reader::from_reader(input);
    let mut buf = Vec::new();
    loop {
        match reader.read_event_into(&mut buf) {
            Ok(Event::Start(e) | Event::Empty(e)) => each(&e),
            Ok(Event::Eof) => return Ok(()),
            Ok(_) => {}
            Err(e) => {
                return Err(ReportError::Xml {
                    path: path.to_owned(),
                    position: reader.error_position(),
                    message: e.to_string(),
                });
            }
        }
        buf.clear();
    }
}

/// Each lane's first and last shape point on the rotated street grid.
pub fn lane_ends(net: &Path) -> Result<HashMap<String, [(f64, f64); 2]>> {
    let a = MANHATTAN_GRID_ANGLE_DEG.to_radians();
    let rotate = |(x, y): (f64, f64)| (x * a.cos() - y * a.sin(), x * a.sin() + y * a.cos());
    let point = |p: &str| {
        let mut xy = p.split(',').map(|v| v.parse::<f64>().ok());
        Some((xy.next()??, xy.next()??))
    };
    let mut ends = HashMap::new();
    each_element(net, |e| {
        if e.name().as_ref() != b"lane" {
            return;
        }
        let (Some(id), Some(shape)) = (attribute(e, "id"), attribute(e, "shape")) else {
            return;
        };
        let points: Vec<_> = shape.split_whitespace().filter_map(point).collect();
        if let (Some(first), Some(last)) = (points.first(), points.last()) {
            ends.insert(id, [rotate(*first), rotate(*last)]);
        }
    })?;
    Ok(ends)
}

/// The trips of a tripinfo file by half hour of departure.
pub fn half_hours(trips: &Path, ends: &HashMap<String, [(f64, f64); 2]>, check: &SpeedCheck) -> Result<BTreeMap<i64, Slot>> {
    let mut slots: BTreeMap<i64, Slot> = BTreeMap::new();
    let mut bad = None;
    each_element(trips, |e| {
        if e.name().as_ref() != b"tripinfo" || bad.is_some() {
            return;
        }
        let (Some(depart), Some(duration)) = (number(e, "depart"), number(e, "duration")) else {
            bad = attribute(e, "id").or(Some(String::new()));
            return;
        };
        // Only the window's departures: a run driven past its end (so that its last half
        // hour's trips can arrive) does not count the trips that left after it.
        if !(check.begin_s..check.end_s).contains(&depart) {
            return;
        }
        let slot = slots.entry(check.slot(depart)).or_default();
        slot.length_m += number(e, "routeLength").unwrap_or(0.0);
        slot.duration_s += duration;
        slot.time_loss_s += number(e, "timeLoss").unwrap_or(0.0);
        slot.trips += 1;
        let start = attribute(e, "departLane").and_then(|l| ends.get(&l));
        let end = attribute(e, "arrivalLane").and_then(|l| ends.get(&l));
        if let (Some(start), Some(end)) = (start, end) {
            let ((x0, y0), (x1, y1)) = (start[0], end[1]);
            let l1 = (x1 - x0).abs() + (y1 - y0).abs();
            if duration > 0.0 && l1 > MIN_L1_M {
                slot.pace_s_per_m += duration / l1;
                slot.l1_trips += 1;
            }
        }
    })?;
    match bad {
        Some(id) => Err(ReportError::Nothing(format!(
            "{}: tripinfo '{id}' has no depart or duration (not SUMO's --tripinfo-output?)",
            trips.display()
        ))),
        None => Ok(slots),
    }
}

/// Mean vehicles running per half hour of the window (SUMO's summary: a `<step>` per step).
pub fn on_network(summary: &Path, check: &SpeedCheck) -> Result<BTreeMap<i64, f64>> {
    let mut sums: BTreeMap<i64, (f64, u64)> = BTreeMap::new();
    let slots = ((check.end_s - check.begin_s) / SLOT_S).round() as i64;
    each_element(summary, |e| {
        if e.name().as_ref() != b"step" {
            return;
        }
        if let (Some(time), Some(running)) = (number(e, "time"), number(e, "running")) {
            let s = sums.entry(check.slot(time)).or_default();
            s.0 += running;
            s.1 += 1;
        }
    })?;
    Ok(sums
        .into_iter()
        .filter(|(s, (_, n))| *n > 0 && (0..slots).contains(s))
        .map(|(s, (sum, n))| (s, sum / n as f64))
        .collect())
}

/// What SUMO's statistics file says: teleports, vehicles left, end time; None while the run
/// is still going (SUMO writes the file at its end).
fn statistics(stats: &Path) -> Result<Option<(Option<(u64, u64)>, Option<(u64, u64)>, Option<f64>)>> {
    if !stats.exists() {
        return Ok(None);
    }
    let (mut finished, mut teleports, mut left, mut ended) = (false, None, None, None);
    let count = |e: &BytesStart<'_>, k| number(e, k).map(|v| v as u64);
    each_element(stats, |e| match e.name().as_ref() {
        b"vehicleTripStatistics" => finished = true,
        b"teleports" => teleports = count(e, "total").zip(count(e, "jam")),
        b"vehicles" => left = count(e, "running").zip(count(e, "waiting")),
        b"performance" => ended = number(e, "end"),
        _ => {}
    })?;
    Ok(finished.then_some((teleports, left, ended)))
}

/// Every finished run in `dir`, in the table's order. `net`: the network the runs drove, for
/// the L1 speeds.
pub fn read_runs(dir: &Path, net: &Path, check: &SpeedCheck) -> Result<Vec<RunSpeeds>> {
    let mut found: Vec<(String, PathBuf)> = crate::eval_dir::entries(dir)?
        .into_iter()
        .filter_map(|p| {
            let name = p.file_name()?.to_str()?.strip_prefix("trips-")?.strip_suffix(".xml")?.to_owned();
            Some((name, p))
        })
        .collect();
    found.sort();
    let mut runs = Vec::new();
    let mut ends = None;
    for (name, trips) in found {
        let Some((teleports, running_waiting, ended_s)) = statistics(&dir.join(format!("stats-{name}.xml")))? else {
            continue; // still running
        };
        if ends.is_none() {
            ends = Some(lane_ends(net)?);
        }
        let summary = dir.join(format!("summary-{name}.xml"));
        runs.push(RunSpeeds {
            slots: half_hours(&trips, ends.as_ref().expect("read above"), check)?,
            on_network: summary.exists().then(|| on_network(&summary, check)).transpose()?,
            name,
            teleports,
            running_waiting,
            ended_s,
        });
    }
    if runs.is_empty() {
        return Err(ReportError::Nothing(format!(
            "{}: no finished run (trips-RUN.xml with SUMO's stats-RUN.xml beside it)",
            dir.display()
        )));
    }
    runs.sort_by(|a, b| a.order().partial_cmp(&b.order()).unwrap_or(std::cmp::Ordering::Equal));
    Ok(runs)
}

/// The calibration rule: among the runs in the band in every half hour without a teleport out
/// of a jam, the one nearest the target (mean absolute difference over the half hours), the
/// smaller background scale on a tie. A run stopped before the window's end has not had
/// every half hour, so it does not qualify. None when no run qualifies.
pub fn pick<'a>(runs: &'a [RunSpeeds], check: &SpeedCheck) -> Option<&'a RunSpeeds> {
    let distance = |r: &RunSpeeds| {
        let mph = r.mph();
        mph.iter().map(|v| (v - check.target_mph).abs()).sum::<f64>() / mph.len() as f64
    };
    runs.iter()
        .filter(|r| !r.mph().is_empty() && r.in_band(check))
        .filter(|r| r.teleports.is_some_and(|(_, jam)| jam == 0))
        .min_by(|a, b| {
            let key = |r: &RunSpeeds| (distance(r), r.scale().map_or(1.0, |(k, _)| k));
            key(a).partial_cmp(&key(b)).unwrap_or(std::cmp::Ordering::Equal)
        })
}

/// The speed table, and the vehicles on the network where summaries were written.
pub fn markdown(runs: &[RunSpeeds], check: &SpeedCheck) -> String {
    let (lo, hi) = check.band_mph();
    let slots: Vec<i64> = runs
        .iter()
        .flat_map(|r| r.slots.keys().copied())
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    let labels: Vec<String> = slots.iter().map(|s| check.slot_label(*s)).collect();
    let mut out = format!(
        "Mean trip speed (mph) of background trips by half hour of departure; target {} mph ± {:.0}% ({lo:.1}–{hi:.1}).\n\n",
        check.target_mph,
        100.0 * check.band
    );
    let _ = writeln!(
        out,
        "| run | trips | {} | L1 {} | travel-time index | teleports (jam) | still driving at the end | not yet in | in the band |",
        labels.join(" | "),
        labels.join(" | L1 ")
    );
    let _ = writeln!(out, "{}|", "|---".repeat(2 * slots.len() + 7));
    let cell = |v: Option<f64>| v.map_or("–".to_owned(), |v| format!("{v:.1}"));
    for r in runs {
        let stopped = r.stopped_early(check).map_or(String::new(), |at| {
            let minutes = (at / 60.0) as i64;
            format!(" (stopped at {:02}:{:02})", minutes / 60, minutes % 60)
        });
        let total = |f: fn(&Slot) -> f64| r.slots.values().map(f).sum::<f64>();
        let (duration, loss) = (total(|s| s.duration_s), total(|s| s.time_loss_s));
        let speeds: Vec<String> = slots.iter().map(|s| cell(r.slots.get(s).and_then(Slot::mph))).collect();
        let l1: Vec<String> = slots.iter().map(|s| cell(r.slots.get(s).and_then(Slot::l1_mph))).collect();
        let _ = writeln!(
            out,
            "| {}{stopped} | {} | {} | {} | {:.2} | {} | {} | {} |",
            r.label(),
            r.slots.values().map(|s| s.trips).sum::<u64>(),
            speeds.join(" | "),
            l1.join(" | "),
            duration / (duration - loss),
            r.teleports.map_or("–".to_owned(), |(t, j)| format!("{t} ({j})")),
            r.running_waiting.map_or("– | –".to_owned(), |(r, w)| format!("{r} | {w}")),
            if r.in_band(check) { "yes" } else { "no" }
        );
    }
    let with_summary: Vec<(&RunSpeeds, &BTreeMap<i64, f64>)> =
        runs.iter().filter_map(|r| Some((r, r.on_network.as_ref()?))).collect();
    if !with_summary.is_empty() {
        out.push_str("\nMean vehicles on the network in each half hour (SUMO's summary output).\n\n");
        let _ = writeln!(out, "| run | {} |", labels.join(" | "));
        let _ = writeln!(out, "{}|", "|---".repeat(slots.len() + 1));
        for (r, by) in with_summary {
            let cells: Vec<String> = slots
                .iter()
                .map(|s| by.get(s).map_or("–".to_owned(), |v| thousands(v.round() as u64)))
                .collect();
            let _ = writeln!(out, "| {} | {} |", r.label(), cells.join(" | "));
        }
    }
    out
}

fn thousands(v: u64) -> String {
    let digits = v.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// Speed per half hour of departure, a line per run, the target band as two flat lines.
pub fn write_svg(path: &Path, runs: &[RunSpeeds], check: &SpeedCheck) -> Result<()> {
    let slots: std::collections::BTreeSet<usize> = runs
        .iter()
        .flat_map(|r| r.slots.keys().filter_map(|s| usize::try_from(*s).ok()))
        .collect();
    let labels: BTreeMap<usize, String> = slots.iter().map(|s| (*s, check.slot_label(*s as i64))).collect();
    let (lo, hi) = check.band_mph();
    let flat = |v: f64| slots.iter().map(|s| (*s, v)).collect::<Vec<_>>();
    let mut lines = vec![
        (format!("target {} mph − {:.0} %", check.target_mph, 100.0 * check.band), flat(lo)),
        (format!("target {} mph + {:.0} %", check.target_mph, 100.0 * check.band), flat(hi)),
    ];
    for r in runs {
        let points = r
            .slots
            .iter()
            .filter_map(|(s, slot)| Some((usize::try_from(*s).ok()?, slot.mph()?)))
            .collect();
        lines.push((format!("background {}", r.label()), points));
    }
    let title = format!(
        "Background trip speed by half hour of departure, {}–{}",
        check.slot_label(0),
        check.slot_label(((check.end_s - check.begin_s) / SLOT_S).round() as i64)
    );
    crate::plot::write_series_panels_svg(path, &title, "half hour of departure", &labels, &[("mean trip speed (mph)", lines)])
        .map_err(|e| ReportError::plot(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    const CHECK: SpeedCheck = SpeedCheck {
        begin_s: 28_800.0,
        end_s: 36_000.0,
        target_mph: 8.0,
        band: 0.15,
    };

    /// A network of two lanes 1 km apart along the (unrotated) x axis.
    fn net(dir: &Path) -> PathBuf {
        let file = dir.join("net.net.xml");
        std::fs::write(
            &file,
            r#"<net><edge id="a"><lane id="a_0" shape="0.00,0.00 10.00,0.00"/></edge>
<edge id="b"><lane id="b_0" shape="990.00,0.00 1000.00,0.00"/></edge></net>"#,
        )
        .unwrap();
        file
    }

    /// A run whose trips each drive 1 km in `durations[i]` seconds, departing in half hour i.
    fn write_run(dir: &Path, name: &str, durations: &[f64], jam: u64, end_s: f64) {
        let mut trips = String::from("<tripinfos>\n");
        for (i, d) in durations.iter().enumerate() {
            let depart = CHECK.begin_s + i as f64 * 1800.0 + 60.0;
            let _ = writeln!(
                trips,
                r#"<tripinfo id="t{i}" depart="{depart}" departLane="a_0" arrivalLane="b_0" duration="{d}" routeLength="1000.00" timeLoss="{}"/>"#,
                d / 2.0
            );
        }
        trips.push_str("</tripinfos>\n");
        std::fs::write(dir.join(format!("trips-{name}.xml")), trips).unwrap();
        std::fs::write(
            dir.join(format!("stats-{name}.xml")),
            format!(
                r#"<statistics><performance clockBegin="0" end="{end_s}"/><vehicles loaded="9" inserted="8" running="3" waiting="1"/><teleports total="{}" jam="{jam}"/><vehicleTripStatistics count="2"/></statistics>"#,
                jam + 2
            ),
        )
        .unwrap();
    }

    #[test]
    fn speeds_per_half_hour_the_band_and_the_calibration_pick() {
        let dir = tempfile::tempdir().unwrap();
        let net = net(dir.path());
        // 1 km in 280 s is 7.99 mph; in 200 s 11.2 mph (out of the band).
        write_run(dir.path(), "x1", &[200.0, 200.0], 0, 36_000.0);
        write_run(dir.path(), "x1-f0.5", &[280.0, 270.0], 0, 36_000.0);
        write_run(dir.path(), "x2-f0.5", &[279.0, 281.0], 0, 36_000.0);
        write_run(dir.path(), "x3-f0.5", &[280.0, 280.0], 4, 36_000.0);
        write_run(dir.path(), "x4-f0.5", &[280.0, 280.0], 0, 33_000.0);
        // A run still going: trips but no statistics yet.
        std::fs::write(dir.path().join("trips-x5.xml"), "<tripinfos>").unwrap();
        let runs = read_runs(dir.path(), &net, &CHECK).unwrap();
        let names: Vec<&str> = runs.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(names, ["x1-f0.5", "x2-f0.5", "x3-f0.5", "x4-f0.5", "x1"], "by friction, then scale");
        let slot = &runs[0].slots[&0];
        assert!((slot.mph().unwrap() - 1000.0 / 280.0 * MPS_TO_MPH).abs() < 1e-9);
        // The two lanes' ends are 990 m apart on the grid rotated by 29°: |dx| + |dy|.
        let a = MANHATTAN_GRID_ANGLE_DEG.to_radians();
        let l1 = 1000.0 * (a.cos().abs() + a.sin().abs());
        assert!((slot.l1_mph().unwrap() - l1 / 280.0 * MPS_TO_MPH).abs() < 1e-9);
        // A window that ends before the run did counts only the trips that left within it.
        let first_half_hour = SpeedCheck { end_s: 30_600.0, ..CHECK };
        let early = read_runs(dir.path(), &net, &first_half_hour).unwrap();
        assert_eq!(early[0].slots.keys().collect::<Vec<_>>(), [&0]);
        assert!(early[1].in_band(&first_half_hour), "x2-f0.5 ran past this window's end");
        assert!(!runs[4].in_band(&CHECK), "11.2 mph is outside 6.8–9.2");
        assert!(!runs[3].in_band(&CHECK), "stopped before the window's end");
        // x2-f0.5 is nearer 8 mph on average than x1-f0.5; x3 jammed; x4 would be nearest of
        // all but stopped early.
        assert_eq!(pick(&runs, &CHECK).unwrap().name, "x2-f0.5");
        assert!(pick(&runs[2..], &CHECK).is_none(), "x3 jammed, x4 stopped, x1 too fast");
        let text = markdown(&runs, &CHECK);
        assert!(text.contains("| × 1, friction 0.5 | 2 | 8.0 | 8.3 |"), "{text}");
        assert!(text.contains("| 2.00 | 2 (0) | 3 | 1 | yes |"), "travel-time index 2: {text}");
        assert!(text.contains("| × 4, friction 0.5 (stopped at 09:10) |"), "{text}");
        assert!(text.contains("08:00 | 08:30 | L1 08:00 | L1 08:30"), "{text}");
        write_svg(&dir.path().join("speeds.svg"), &runs, &CHECK).unwrap();
    }

    #[test]
    fn vehicles_on_the_network_are_averaged_per_half_hour_and_bad_files_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let summary = dir.path().join("summary.xml");
        std::fs::write(
            &summary,
            r#"<summary><step time="28800.00" running="1000"/><step time="28801.00" running="2000"/><step time="30600.00" running="10"/><step time="99999.00" running="5"/></summary>"#,
        )
        .unwrap();
        let by = on_network(&summary, &CHECK).unwrap();
        assert_eq!(by, BTreeMap::from([(0, 1500.0), (1, 10.0)]), "outside the window left out");
        assert_eq!(thousands(1_234_567), "1,234,567");
        std::fs::write(&summary, "<summary><step time=\"1\" running=\"2\"></oops>").unwrap();
        let e = on_network(&summary, &CHECK).unwrap_err().to_string();
        assert!(e.contains("summary.xml"), "{e}");
        let trips = dir.path().join("trips-x1.xml");
        std::fs::write(&trips, r#"<tripinfos><tripinfo id="v1" depart="1"/></tripinfos>"#).unwrap();
        let e = half_hours(&trips, &HashMap::new(), &CHECK).unwrap_err().to_string();
        assert!(e.contains("tripinfo 'v1' has no depart or duration"), "{e}");
    }
}
