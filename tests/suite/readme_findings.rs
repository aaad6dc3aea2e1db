//! The README's study findings are the committed study's: the section between the
//! `findings` markers must be exactly what `sph::study::findings::markdown` makes of
//! `docs/study/study.csv` (and the front table what `sph study report` writes), so no figure
//! there is typed by hand. After a new study, `sph study report --out docs/study` and paste
//! `docs/study/findings.md` into the README.

use sph::study::{findings, record, summary};
use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn between<'a>(text: &'a str, begin: &str, end: &str) -> &'a str {
    let a = text
        .find(begin)
        .unwrap_or_else(|| panic!("README has no `{begin}`"));
    let b = text[a..]
        .find(end)
        .unwrap_or_else(|| panic!("README has no `{end}` after `{begin}`"));
    text[a + begin.len()..a + b].trim()
}

#[test]
fn the_readme_findings_are_read_from_the_committed_study() {
    let rows = record::read(&Path::new(ROOT).join("docs/study/study.csv")).unwrap();
    assert!(!rows.is_empty(), "docs/study/study.csv has no rows");
    let readme = std::fs::read_to_string(Path::new(ROOT).join("README.md")).unwrap();
    let findings = between(&readme, "<!-- findings:begin -->", "<!-- findings:end -->");
    assert_eq!(
        findings,
        findings::markdown(&rows).trim(),
        "the README's findings differ from the committed study.csv"
    );
    let front = between(&readme, "<!-- front:begin -->", "<!-- front:end -->");
    assert_eq!(
        front,
        summary::front_markdown(&rows).trim(),
        "the README's Pareto fronts differ from the committed study.csv"
    );
    for file in ["findings.md", "pareto_front.md"] {
        let written = std::fs::read_to_string(Path::new(ROOT).join("docs/study").join(file))
            .unwrap_or_else(|e| panic!("docs/study/{file}: {e}"));
        let expected = if file == "findings.md" {
            findings::markdown(&rows)
        } else {
            summary::front_markdown(&rows)
        };
        assert_eq!(
            written, expected,
            "docs/study/{file} is stale: run `sph study report`"
        );
    }
}
