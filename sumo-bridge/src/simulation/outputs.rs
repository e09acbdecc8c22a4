//! metrics.json, steps.csv, trips.csv and attention.csv.
use super::*;

pub(super) fn write_outputs(out: &Path, report: &RunReport) -> anyhow::Result<()> {
    let json = serde_json::to_string_pretty(report)?;
    std::fs::write(out.join("metrics.json"), json + "\n")
        .with_context(|| format!("cannot write {}", out.join("metrics.json").display()))?;
    crate::metrics::write_steps_csv(out, &report.steps)?;
    let mut trips =
        String::from("request,wait_s,planned_wait_s,ride_s,direct_s,direct_free_flow_s,delay_s\n");
    for (id, t) in &report.trips {
        let ride = t.ride_s.map_or(String::new(), |r| format!("{r:.1}"));
        let delay = t
            .ride_s
            .map_or(String::new(), |r| format!("{:.1}", r - t.direct_s));
        let planned = t
            .planned_wait_s
            .map_or(String::new(), |w| format!("{w:.1}"));
        trips.push_str(&format!(
            "{id},{:.1},{planned},{ride},{:.1},{:.1},{delay}\n",
            t.wait_s, t.direct_s, t.direct_free_flow_s
        ));
    }
    std::fs::write(out.join("trips.csv"), trips)?;
    if !report.attention.is_empty() {
        let mut csv = String::from(
            "step,vehicle,relative_weight,agents,relative_congestion,nearest_request_m\n",
        );
        for a in &report.attention {
            let nearest = a
                .nearest_request_m
                .map_or(String::new(), |m| format!("{m:.1}"));
            csv.push_str(&format!(
                "{},{},{:.5},{},{:.5},{nearest}\n",
                a.step, a.vehicle, a.relative_weight, a.agents, a.relative_congestion
            ));
        }
        std::fs::write(out.join("attention.csv"), csv)?;
    }
    Ok(())
}
