//! Mitsuba 3's own render test suite (../shared/mitsuba-suite, beside the checkout; never
//! copied into the project), judged exactly as Mitsuba judges itself (`spektral::suite`):
//! per-value Z-test against its spectral references, Šidák α, at most 0.25% of values
//! rejected; and the image mean within 4 standard errors (stricter than Mitsuba). Every
//! scene runs: the 29 outside `participating_media/` in one test, the 12 media scenes
//! (volpath, volpathmis) in another, so the two can run side by side.
//!
//! `NOT_YET` lists the scenes spektral cannot pass yet, each with the reason; the test
//! asserts that the list is the truth both ways: a listed scene must still fail (when it
//! starts to pass, take it off the list), an unlisted one must pass. Run one scene by hand
//! with `spektral suite ../shared/mitsuba-suite --only NAME`.

use spektral::suite;
use std::path::Path;

const ROOT: &str = "../shared/mitsuba-suite";

/// Largest image-mean difference accepted, in standard errors of spektral's mean: 41 scenes
/// × 3 channels are 123 tests, and Šidák at a family-wise 1% gives 4.0 SE; 4 as in the rest
/// of the project (src/reference.rs). The largest seen on the current suite is 3.3 (Z of
/// texturedprincipledthin; 3.1 for the media scenes, Y of test_hetero_spectral_sigmat).
const MEAN_SIGMAS: f64 = 4.0;

/// Scenes that do not pass yet, and why.
const NOT_YET: &[(&str, &str)] = &[];

#[test]
fn mitsuba_render_suite_outside_participating_media() {
    let scenes = scenes(|group| group != "participating_media");
    assert!(scenes.len() >= 29, "found only {} scenes", scenes.len());
    judge(&scenes);
}

#[test]
fn mitsuba_render_suite_participating_media() {
    let scenes = scenes(|group| group == "participating_media");
    assert!(
        scenes.len() >= 12,
        "found only {} media scenes",
        scenes.len()
    );
    judge(&scenes);
}

/// The suite's scenes whose group `keep` accepts.
fn scenes(keep: impl Fn(&str) -> bool) -> Vec<suite::SuiteScene> {
    let root = Path::new(ROOT);
    assert!(
        root.join("tests/scenes").is_dir(),
        "Mitsuba's render suite is missing at {ROOT} (it comes with the checkout's ../shared)"
    );
    let mut scenes = suite::discover(root, &[]).expect("read the suite");
    scenes.retain(|s| keep(&s.group));
    scenes
}

/// Renders and judges `scenes`; fails on any scene whose outcome disagrees with NOT_YET.
fn judge(scenes: &[suite::SuiteScene]) {
    for (name, _) in NOT_YET {
        assert!(
            suite::discover(Path::new(ROOT), &[])
                .expect("read the suite")
                .iter()
                .any(|s| s.name == *name),
            "NOT_YET names {name}, which is not in the suite"
        );
    }
    let mut wrong = Vec::new();
    let (mut passed, mut seconds) = (0, 0.0);
    for sc in scenes {
        let outcome = suite::run(sc, 1);
        let line = match &outcome {
            Ok(r) => {
                seconds += r.seconds;
                format!(
                    "{}/{}: {} spp, rejected {} of {} (allowed {}), {:.2} s, {} NaN/Inf, Y mean {:.5} vs {:.5} ({:+.1} SE; X {:+.1}, Z {:+.1}){}",
                    sc.group,
                    sc.name,
                    r.spp,
                    r.rejected,
                    r.values,
                    r.allowed,
                    r.seconds,
                    r.nonfinite,
                    r.mean_xyz[1],
                    r.reference_mean_xyz[1],
                    r.mean_sigmas[1],
                    r.mean_sigmas[0],
                    r.mean_sigmas[2],
                    if r.passed { "" } else { "  FAIL" }
                )
            }
            Err(e) => format!(
                "{}/{}: cannot render: {}",
                sc.group,
                sc.name,
                e.to_string().lines().next().unwrap_or("")
            ),
        };
        eprintln!("{line}");
        // Mitsuba's criterion, and, stricter than Mitsuba, the image mean within MEAN_SIGMAS
        // standard errors per XYZ channel: the per-value test alone passed a directional light that
        // cast no shadow (+10.8 SE on Y) and a 2% brighter reference.
        let ok = matches!(&outcome, Ok(r) if r.passed && r.nonfinite == 0
            && r.mean_sigmas.iter().all(|z| z.abs() <= MEAN_SIGMAS));
        passed += ok as usize;
        match (NOT_YET.iter().find(|(n, _)| *n == sc.name), ok) {
            (None, false) => wrong.push(format!("{line}: expected to pass")),
            (Some((_, why)), true) => wrong.push(format!(
                "{}: passes now; take it off NOT_YET (was: {why})",
                sc.name
            )),
            _ => {}
        }
    }
    eprintln!(
        "{passed} of {} scenes pass ({} not yet supported), {seconds:.1} s of rendering",
        scenes.len(),
        NOT_YET.len()
    );
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
