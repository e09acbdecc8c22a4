//! Peak resident memory of a process, from /proc: what a run costs in memory at city scale.

/// Peak resident set size (MiB) of process `pid` so far; `None` where /proc cannot tell.
#[cfg(target_os = "linux")]
pub fn peak_rss_mib(pid: u32) -> Option<f64> {
    let process = procfs::process::Process::new(i32::try_from(pid).ok()?).ok()?;
    let kib = process.status().ok()?.vmhwm?;
    Some(kib as f64 / 1024.0)
}

#[cfg(not(target_os = "linux"))]
pub fn peak_rss_mib(_pid: u32) -> Option<f64> {
    None
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    #[test]
    fn the_peak_covers_memory_this_process_touched() {
        let before = peak_rss_mib(std::process::id()).expect("this process has a status");
        // 64 MiB written page by page is resident at once, so the peak is at least that.
        let block = vec![1u8; 64 << 20];
        let after = peak_rss_mib(std::process::id()).expect("this process has a status");
        assert!(block.iter().step_by(4096).all(|b| *b == 1));
        assert!(after >= 64.0 && after >= before, "{before} → {after} MiB");
        assert_eq!(peak_rss_mib(u32::MAX), None, "no such process");
    }
}
