//! Reading SUMO person files: the paper's real requests, and clear errors for broken files.
use star_scenarios::load_person_requests;
use std::path::PathBuf;

fn real_file() -> Option<PathBuf> {
    let path = std::env::var_os("STAR_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"))
        .join("lower-manhattan/requests-days00-20.person.xml");
    if path.exists() {
        return Some(path);
    }
    assert!(
        std::env::var_os("STAR_REQUIRE_DATA").is_none(),
        "missing {}",
        path.display()
    );
    eprintln!("skipping: {} not found", path.display());
    None
}

#[test]
fn reads_the_real_requests_and_the_paper_window() {
    let Some(path) = real_file() else { return };
    let all = load_person_requests(&path, None).unwrap();
    assert_eq!(all.len(), 6438);
    let first = &all[0];
    assert_eq!(
        (
            first.id.as_str(),
            first.depart_s,
            first.from_edge.as_str(),
            first.to_edge.as_str()
        ),
        ("p_46", 706.0, "46349386#5", "46334605#6")
    );
    assert!((first.depart_pos_m - 12.262993928216115).abs() < 1e-12);
    // The paper's 3-hour window holds the 52 requests the reference code used.
    let window = load_person_requests(&path, Some((806_400.0, 817_200.0))).unwrap();
    assert_eq!(window.len(), 52);
    assert!(
        window
            .iter()
            .all(|r| (806_400.0..817_200.0).contains(&r.depart_s))
    );
}

#[test]
fn broken_files_name_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.person.xml");
    std::fs::write(&file, "<routes>\n<person id=\"p1\" depart=\"10\">\n  <ride from=\"a\" to=\"b\"/>\n</person>\n<person id=\"p2\" depart=\"soon\">\n</person>\n</routes>\n").unwrap();
    let err = load_person_requests(&file, None).unwrap_err().to_string();
    assert!(
        err.contains("bad.person.xml")
            && err.contains("line 5")
            && err.contains("'depart' is not a number: 'soon'"),
        "{err}"
    );
    std::fs::write(
        &file,
        "<routes>\n<person id=\"p1\" depart=\"1\">\n  <ride to=\"b\"/>\n</person>\n</routes>\n",
    )
    .unwrap();
    let err = load_person_requests(&file, None).unwrap_err().to_string();
    assert!(
        err.contains("line 3") && err.contains("without 'from'"),
        "{err}"
    );
    let err = load_person_requests(&dir.path().join("missing.xml"), None)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("missing.xml") && err.contains("cannot read"),
        "{err}"
    );
}
