//! The README's table of supported Mitsuba plugins is kept true: every plugin the parser
//! accepts has exactly one row and every row is a plugin the parser accepts; every row names
//! at least one reference scene, and each of them exists, uses the plugin (`type="NAME"` in
//! the scene or a file it includes), and has Mitsuba's image: `golden/NAME` and `scene/NAME`
//! in reference/manifest.json, `suite/GROUP/FILE` a scene of Mitsuba's own suite (in
//! ../shared, beside the checkout) with its spectral reference.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

const SUITE: &str = "../shared/mitsuba-suite/tests/scenes";

/// Plugins Mitsuba does not have: only these may name a `spektral/NAME` scene (without a
/// Mitsuba image) as their reference.
const SPEKTRAL_ONLY: &[&str] = &["fluorescent"];

struct Row {
    line: usize,
    element: String,
    plugin: String,
    references: Vec<String>,
}

fn table() -> Vec<Row> {
    let readme = std::fs::read_to_string("README.md").expect("README.md");
    let begin = readme
        .find("<!-- plugin table: begin -->")
        .expect("README has the plugin table markers");
    let end = readme
        .find("<!-- plugin table: end -->")
        .expect("end marker");
    let first_line = readme[..begin].lines().count() + 1;
    readme[begin..end]
        .lines()
        .enumerate()
        .filter(|(_, l)| {
            l.starts_with('|') && !l.starts_with("|---") && !l.starts_with("| element")
        })
        .map(|(i, l)| {
            let cells: Vec<&str> = l.trim_matches('|').split('|').map(str::trim).collect();
            assert_eq!(
                cells.len(),
                5,
                "README line {}: expected 5 cells: {l}",
                first_line + i
            );
            Row {
                line: first_line + i,
                element: cells[0].to_string(),
                plugin: cells[1].to_string(),
                references: cells[4].split_whitespace().map(String::from).collect(),
            }
        })
        .collect()
}

/// The scene file a reference names, and whether Mitsuba's image for it is there.
fn reference(name: &str, manifest: &serde_json::Value) -> Result<PathBuf, String> {
    let in_manifest = |n: &str| manifest["scenes"].get(n).is_some();
    if let Some(n) = name.strip_prefix("golden/") {
        if !in_manifest(n) {
            return Err(format!("{name}: no entry in reference/manifest.json"));
        }
        return Ok(PathBuf::from(format!("scenes/golden/{n}.xml")));
    }
    if let Some(n) = name.strip_prefix("scene/") {
        if !in_manifest(n) {
            return Err(format!("{name}: no entry in reference/manifest.json"));
        }
        return Ok(PathBuf::from(format!("scenes/{n}.xml")));
    }
    // spektral's own plugins (no Mitsuba counterpart, so no Mitsuba image): a scene in
    // scenes/ that uses them; their closed-form tests live in tests/.
    if let Some(n) = name.strip_prefix("spektral/") {
        return Ok(PathBuf::from(format!("scenes/{n}.xml")));
    }
    if let Some(n) = name.strip_prefix("suite/") {
        let file = Path::new(SUITE).join(format!("{n}.xml"));
        let (group, stem) = n
            .split_once('/')
            .ok_or(format!("{name}: expected suite/GROUP/FILE"))?;
        let base = stem.rsplit_once('_').map_or(stem, |(b, _)| b);
        let reference = Path::new(SUITE)
            .join(group)
            .join("refs")
            .join(format!("{base}_ref_spectral.exr"));
        if !reference.is_file() {
            return Err(format!(
                "{name}: Mitsuba's reference {} is missing (../shared comes with the checkout)",
                reference.display()
            ));
        }
        return Ok(file);
    }
    Err(format!(
        "{name}: a reference is golden/NAME, scene/NAME, suite/GROUP/FILE or (spektral-only plugins) spektral/NAME"
    ))
}

/// The scene's text and that of the files it includes (one level is what the scenes use).
fn scene_text(file: &Path) -> String {
    let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    let mut all = text.clone();
    for part in text.split("<include filename=\"").skip(1) {
        if let Some(end) = part.find('"') {
            let inc = file.parent().unwrap().join(&part[..end]);
            all += &std::fs::read_to_string(&inc).unwrap_or_default();
        }
    }
    all
}

#[test]
fn readme_plugin_table_matches_the_parser_and_the_references() {
    let manifest: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string("reference/manifest.json").expect("reference/manifest.json"),
    )
    .expect("manifest is JSON");
    let rows = table();
    let mut problems = Vec::new();
    let supported: BTreeSet<(String, String)> = spektral::format::mitsuba::supported_plugins()
        .iter()
        .flat_map(|(el, ps)| ps.iter().map(move |p| (el.to_string(), p.to_string())))
        .collect();
    let mut listed = BTreeSet::new();
    for r in &rows {
        let key = (r.element.clone(), r.plugin.clone());
        if !listed.insert(key.clone()) {
            problems.push(format!(
                "README:{}: {} {} is listed twice",
                r.line, r.element, r.plugin
            ));
        }
        if !supported.contains(&key) {
            problems.push(format!(
                "README:{}: {} {} is not a plugin the parser accepts",
                r.line, r.element, r.plugin
            ));
        }
        if r.references.is_empty() {
            problems.push(format!(
                "README:{}: {} {} names no reference scene",
                r.line, r.element, r.plugin
            ));
        }
        for name in &r.references {
            if name.starts_with("spektral/") && !SPEKTRAL_ONLY.contains(&r.plugin.as_str()) {
                problems.push(format!(
                    "README:{}: {} {} exists in Mitsuba: its reference {name} needs Mitsuba's image (golden/, scene/ or suite/)",
                    r.line, r.element, r.plugin
                ));
            }
            match reference(name, &manifest) {
                Ok(file) => {
                    let text = scene_text(&file);
                    if !text.contains(&format!("type=\"{}\"", r.plugin))
                        && !text.contains(&format!("type='{}'", r.plugin))
                    {
                        problems.push(format!(
                            "README:{}: {name} ({}) does not use {} {}",
                            r.line,
                            file.display(),
                            r.element,
                            r.plugin
                        ));
                    }
                }
                Err(e) => problems.push(format!("README:{}: {e}", r.line)),
            }
        }
    }
    for (el, p) in supported.difference(&listed) {
        problems.push(format!(
            "the parser accepts {el} {p}, but the README table has no row for it"
        ));
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    eprintln!("{} plugin rows, all with reference scenes", rows.len());
}
