//! The glass catalogue (`spektral::spectral::glass`): the embedded Schott Sellmeier laws
//! against their own catalogue n_d and V_d, spot checks, the Cauchy law from (n_d, V_d),
//! and the Zemax AGF importer on a real Schott catalogue (test fixture in
//! `../shared/data/glass`, not part of the project) and on broken inputs.

use proptest::prelude::*;
use spektral::spectral::glass::{
    self, Dispersion, Glass, LAMBDA_C, LAMBDA_D, LAMBDA_F, cauchy, cauchy_from_abbe, parse_agf,
    schott, schott_catalogue, schott_names,
};

const AGF_FIXTURE: &str = "../shared/data/glass/schott_2013-04-24_zemaxglass.agf";

fn fixture() -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(AGF_FIXTURE);
    std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "test fixture {} (shared data, beside the repo): {e}",
            path.display()
        )
    })
}

#[test]
fn n_bk7_nd_and_abbe() {
    let g = schott("N-BK7").expect("N-BK7 in the catalogue");
    assert_eq!(g.nd, Some(1.5168));
    assert_eq!(g.vd, Some(64.17));
    assert!((g.n_d() - 1.5168).abs() < 5e-5, "n_d {}", g.n_d());
    assert!((g.abbe() - 64.17).abs() < 0.02, "V_d {}", g.abbe());
    assert_eq!(g.range_nm, (300.0, 2500.0));
    assert!(matches!(g.law, Dispersion::Sellmeier { .. }));
}

#[test]
fn spot_checks() {
    for (name, nd) in [
        ("N-BK7", 1.51680),
        ("N-SF11", 1.78472),
        ("F2", 1.62004),
        ("SF10", 1.72825),
        ("N-LASF9", 1.85025),
    ] {
        let g = schott(name).unwrap_or_else(|| panic!("{name} missing"));
        assert!(
            (g.n_d() - nd).abs() < 1e-5,
            "{name}: n_d {} vs {nd}",
            g.n_d()
        );
    }
}

/// The worst |computed − catalogue| over the catalogue for a property, with its glass.
fn worst(f: impl Fn(&Glass) -> Option<(f64, f64)>) -> (f64, String, usize) {
    let mut w = (0.0, String::new(), 0);
    for g in schott_catalogue() {
        if let Some((computed, catalogue)) = f(g) {
            let d = (computed - catalogue).abs();
            w.2 += 1;
            if d > w.0 {
                w = (d, g.name.clone(), w.2);
            }
        }
    }
    w
}

#[test]
fn every_glass_reproduces_its_catalogue_nd() {
    // Glasses with a catalogue n_d whose law covers the d line (all of them do).
    let (d, name, count) = worst(|g| g.nd.map(|nd| (g.n_d(), nd)));
    eprintln!("n_d: worst deviation {d:.3e} ({name}) over {count} glasses");
    assert!(count >= 155, "only {count} glasses with a catalogue n_d");
    assert!(d < 2e-5, "worst n_d deviation {d:e} ({name})");
}

#[test]
fn every_glass_reproduces_its_catalogue_abbe_number() {
    // Tolerance, measured: Schott publishes V_d rounded to 2 decimals, and 159 of the 160
    // glasses with a catalogue V_d reproduce it to within that rounding (|ΔV_d| ≤ 0.005;
    // the Sellmeier law is what the catalogue V_d was computed from). The one exception is
    // SF6G05 (radiation-resistant SF6), off by 0.0087: its V_d does not come from its
    // law. So: half a unit of the last published digit (+1e-4 for float noise) for every
    // glass, 0.01 for SF6G05. A wrong line wavelength (e.g. sodium D 589.3 nm instead of
    // helium d) or a swapped F/C line would exceed this by far.
    const EXCEPTIONS: &[(&str, f64)] = &[("SF6G05", 0.01)];
    let mut worst = (0.0, String::new());
    let mut count = 0;
    for g in schott_catalogue() {
        let Some(vd) = g.vd else { continue };
        count += 1;
        let d = (g.abbe() - vd).abs();
        let tol = EXCEPTIONS
            .iter()
            .find(|e| e.0 == g.name)
            .map_or(0.005 + 1e-4, |e| e.1);
        assert!(
            d <= tol,
            "{}: V_d {} vs catalogue {vd} (|Δ| {d:.4} > {tol})",
            g.name,
            g.abbe()
        );
        if d > worst.0 {
            worst = (d, g.name.clone());
        }
    }
    eprintln!(
        "V_d: worst deviation {:.4} ({}) over {count} glasses",
        worst.0, worst.1
    );
    assert!(count >= 155);
}

#[test]
fn catalogue_names_and_lookup() {
    let names = schott_names();
    assert_eq!(names.len(), 162);
    for n in &names {
        let g = schott(n).unwrap();
        assert_eq!(&g.name, n);
        assert_eq!(schott(&format!("schott:{}", n.to_lowercase())).unwrap(), g);
        let (lo, hi) = g.range_nm;
        assert!(lo > 0.0 && lo < hi, "{n}: range {lo}–{hi}");
        for l in [lo, (lo + hi) / 2.0, hi] {
            let v = g.n(l);
            assert!(v.is_finite() && v > 1.0 && v < 2.5, "{n}: n({l}) = {v}");
        }
    }
    // The renderer's visible range: which glasses need their law extended there.
    let extended: Vec<&str> = names
        .iter()
        .copied()
        .filter(|n| schott(n).unwrap().extends_range(360.0, 830.0))
        .collect();
    eprintln!(
        "{} glasses extended over 360–830 nm: {extended:?}",
        extended.len()
    );
    assert!(extended.contains(&"N-SF11"));
    assert!(!extended.contains(&"N-BK7"));
}

#[test]
fn glass_extension_is_the_nearest_end_value() {
    let g = schott("LF7").unwrap(); // 334–700 nm
    assert_eq!(g.range_nm, (334.0, 700.0));
    assert!(g.extends_range(360.0, 830.0));
    assert_eq!(g.n(830.0), g.law.n(700.0));
    assert_eq!(g.n(200.0), g.law.n(334.0));
    assert_eq!(g.n(500.0), g.law.n(500.0));
}

#[test]
fn cauchy_from_abbe_is_exact() {
    for (nd, vd) in [
        (1.5168, 64.17),
        (1.78472, 25.68),
        (1.33, 55.0),
        (2.0, 20.0),
        (1.4585, 67.82),
    ] {
        let g = cauchy_from_abbe(nd, vd);
        let Dispersion::Cauchy { a, b } = g.law else {
            panic!("not a Cauchy law")
        };
        let n = |nm: f64| a + b / (nm * 1e-3 * (nm * 1e-3));
        assert!((n(LAMBDA_D) - nd).abs() < 1e-12, "n_d {}", n(LAMBDA_D));
        assert!((n(LAMBDA_F) - n(LAMBDA_C) - (nd - 1.0) / vd).abs() < 1e-12);
        assert!((g.n_d() - nd).abs() < 1e-12);
        assert!((g.abbe() - vd).abs() < 1e-9 * vd);
        assert_eq!((g.nd, g.vd), (Some(nd), Some(vd)));
        assert!(!g.extends_range(360.0, 830.0));
    }
    // The lines are the Fraunhofer d, F, C lines as rounded in the brief.
    assert_eq!((LAMBDA_D * 10.0).round() / 10.0, 587.6);
    assert_eq!((LAMBDA_F * 10.0).round() / 10.0, 486.1);
    assert_eq!((LAMBDA_C * 10.0).round() / 10.0, 656.3);
    // A Cauchy fit of N-BK7 stays within 1e-3 of its Sellmeier law over the visible range.
    let bk7 = schott("N-BK7").unwrap();
    let c = cauchy_from_abbe(1.5168, 64.17);
    let dev = (400..=700)
        .map(|l| (c.n(l as f64) - bk7.n(l as f64)).abs())
        .fold(0.0, f64::max);
    eprintln!("Cauchy(nd, Vd) vs Sellmeier N-BK7, 400–700 nm: max |Δn| {dev:.2e}");
    assert!(dev < 1e-3);
    let g = cauchy(1.5, 4200.0e-6);
    assert!((g.n(1000.0) - 1.5042).abs() < 1e-12);
}

#[test]
fn agf_fixture_parses_and_matches_the_csv() {
    let glasses = parse_agf(&fixture()).expect("fixture parses");
    eprintln!("AGF fixture: {} glasses", glasses.len());
    assert_eq!(glasses.len(), 156);
    let agf = glasses
        .iter()
        .find(|g| g.name == "N-BK7")
        .expect("N-BK7 in the AGF");
    assert_eq!(agf.range_nm, (300.0, 2500.0));
    assert_eq!((agf.nd, agf.vd), (Some(1.5168), Some(64.17)));
    let csv = schott("N-BK7").unwrap();
    let dev = (400..=700)
        .map(|l| (agf.n(l as f64) - csv.n(l as f64)).abs())
        .fold(0.0, f64::max);
    eprintln!("N-BK7 AGF 2013 vs CSV 2017, 400–700 nm: max |Δn| {dev:.2e}");
    assert!(dev < 1e-5);

    // Every AGF glass reproduces its own n_d; and where the 2017 CSV has the same glass,
    // the two catalogues agree at the d line.
    let mut worst_nd: (f64, &str) = (0.0, "");
    let mut worst_cross: (f64, &str) = (0.0, "");
    let mut shared = 0;
    for g in &glasses {
        let d = (g.n_d() - g.nd.unwrap()).abs();
        if d > worst_nd.0 {
            worst_nd = (d, &g.name);
        }
        if let Some(c) = schott(&g.name) {
            shared += 1;
            let d = (g.n_d() - c.n_d()).abs();
            if d > worst_cross.0 {
                worst_cross = (d, &g.name);
            }
        }
    }
    eprintln!(
        "AGF: worst own n_d deviation {:.2e} ({}); {shared} glasses also in the CSV, worst n_d difference {:.2e} {:?}",
        worst_nd.0, worst_nd.1, worst_cross.0, worst_cross.1
    );
    assert!(worst_nd.0 < 2e-5);
    assert!(shared >= 100);
}

const SNIPPET: &str = "\
CC small catalogue
NM N-BK7 2 517642.251 1.5168 64.17 0 1
GC
ED 7.1 8.3 2.51 -0.0009 0
CD 1.03961212E+00 6.00069867E-03 2.31792344E-01 2.00179144E-02 1.01046945E+00 1.03560653E+02 0 0 0 0
TD 1.86E-06 1.31E-08 -1.37E-11 4.34E-07 6.27E-10 1.70E-01 2.00E+01
OD 1 0 1 1 1 1
LD 3.00E-01 2.50E+00
IT 3.00E-01 2.80E-01 1.00E+01
NM F2 2 620364.360 1.62004 36.37 0 1
CD 1.34533359E+00 9.97743871E-03 2.09073176E-01 4.70450767E-02 9.37357162E-01 1.11886764E+02 0 0 0 0
LD 3.20E-01 2.50E+00
";

#[test]
fn agf_snippet_parses() {
    let g = parse_agf(SNIPPET).unwrap();
    assert_eq!(
        g.iter().map(|g| g.name.as_str()).collect::<Vec<_>>(),
        ["N-BK7", "F2"]
    );
    assert!((g[1].n_d() - 1.62004).abs() < 1e-5);
    // CRLF line ends and a byte-order mark are fine too.
    let crlf = format!("\u{feff}{}", SNIPPET.replace('\n', "\r\n"));
    assert_eq!(parse_agf(&crlf).unwrap(), g);
    assert_eq!(parse_agf("").unwrap(), vec![]);
}

fn replace_line(text: &str, line: usize, with: &str) -> String {
    let mut lines: Vec<&str> = text.lines().collect();
    lines[line - 1] = with;
    lines.join("\n")
}

#[test]
fn agf_malformed_number_names_the_line() {
    let bad = replace_line(
        SNIPPET,
        5,
        "CD 1.039 6.0E-03 2.3l792344E-01 2.0E-02 1.01 103.56 0 0 0 0",
    );
    let e = parse_agf(&bad).unwrap_err();
    assert_eq!(e.line, 5, "{e}");
    assert!(
        e.message.contains("2.3l792344E-01") && e.message.contains("N-BK7"),
        "{e}"
    );

    let bad = replace_line(SNIPPET, 10, "NM F2 2 620364.360 1,62004 36.37 0 1");
    let e = parse_agf(&bad).unwrap_err();
    assert_eq!(e.line, 10, "{e}");
    assert!(e.message.contains("nd"), "{e}");

    let bad = replace_line(SNIPPET, 12, "LD 3.20E-01 x");
    assert_eq!(parse_agf(&bad).unwrap_err().line, 12);

    let bad = replace_line(SNIPPET, 12, "LD 2.5 0.3");
    assert_eq!(parse_agf(&bad).unwrap_err().line, 12);

    let bad = replace_line(SNIPPET, 11, "CD 1.3 0.0099 0.2");
    let e = parse_agf(&bad).unwrap_err();
    assert_eq!(e.line, 11);
    assert!(e.message.contains("6 coefficients"), "{e}");

    let bad = replace_line(SNIPPET, 10, "NM F2 2");
    assert_eq!(parse_agf(&bad).unwrap_err().line, 10);
}

#[test]
fn agf_cd_before_nm_names_the_line() {
    let bad = SNIPPET.lines().skip(2).collect::<Vec<_>>().join("\n"); // drop CC and first NM
    let e = parse_agf(&bad).unwrap_err();
    assert_eq!(e.line, 3, "{e}"); // the CD line, now third
    assert!(e.message.contains("CD") && e.message.contains("NM"), "{e}");
}

#[test]
fn agf_unsupported_formula_names_glass_formula_and_line() {
    for (formula, label) in [
        (1, "Schott"),
        (3, "Herzberger"),
        (5, "Conrady"),
        (12, "Extended 2"),
        (99, "unknown"),
    ] {
        let bad = replace_line(
            SNIPPET,
            10,
            &format!("NM F2 {formula} 620364.360 1.62004 36.37 0 1"),
        );
        let e = parse_agf(&bad).unwrap_err();
        assert_eq!(e.line, 10, "{e}");
        assert!(e.message.contains("F2"), "{e}");
        assert!(
            e.message.contains(&format!("formula {formula} ({label})")),
            "{e}"
        );
        assert!(e.message.contains("not supported"), "{e}");
        assert_eq!(e.to_string(), format!("AGF line 10: {}", e.message));
    }
}

#[test]
fn agf_glass_without_cd_is_an_error_at_its_nm() {
    let bad = replace_line(SNIPPET, 11, "GC no coefficients");
    let e = parse_agf(&bad).unwrap_err();
    assert_eq!(e.line, 10, "{e}");
    assert!(
        e.message.contains("F2") && e.message.contains("no CD"),
        "{e}"
    );
}

#[test]
fn describe_and_plot_of_a_catalogue_glass() {
    let g = schott("N-SF11").unwrap();
    let d = glass::describe(&g);
    eprintln!("{d}");
    for s in [
        "N-SF11",
        "1.784",
        "486.1327",
        "587.5618",
        "656.2725",
        "370–2500 nm",
    ] {
        assert!(d.contains(s), "describe lacks {s:?}:\n{d}");
    }
    let svg = glass::plot_svg(&g, 360.0, 830.0);
    assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
    assert!(svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains("N-SF11: refractive index n(λ)"));
    assert!(svg.contains("wavelength (nm)"));
    assert!(svg.contains("outside the valid range")); // 360–370 nm is extended
    assert_eq!(svg.matches("<svg").count(), 1);
    // Names are escaped.
    let mut odd = cauchy(1.5, 0.004);
    odd.name = "a<b&c".into();
    let svg = glass::plot_svg(&odd, 400.0, 700.0);
    assert!(svg.contains("a&lt;b&amp;c") && !svg.contains("a<b"));
}

/// One edit of the snippet's text.
#[derive(Debug, Clone)]
enum Mutation {
    /// Replace the character at (index mod len) by this one.
    Replace(usize, char),
    /// Insert this text at (index mod len + 1), on a char boundary.
    Insert(usize, String),
    /// Delete up to n characters from (index mod len).
    Delete(usize, usize),
    /// Swap two lines.
    SwapLines(usize, usize),
    /// Duplicate a line.
    DupLine(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let token = prop_oneof![
        Just("NM ".to_string()),
        Just("CD ".to_string()),
        Just("LD ".to_string()),
        Just("\n".to_string()),
        Just(" 1e308 ".to_string()),
        Just(" -0 ".to_string()),
        Just(" nan ".to_string()),
        Just(" 9223372036854775808 ".to_string()),
        Just(" 2.5 ".to_string()),
        any::<String>(),
    ];
    prop_oneof![
        (any::<usize>(), any::<char>()).prop_map(|(i, c)| Mutation::Replace(i, c)),
        (any::<usize>(), token).prop_map(|(i, s)| Mutation::Insert(i, s)),
        (any::<usize>(), 0usize..40).prop_map(|(i, n)| Mutation::Delete(i, n)),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
        any::<usize>().prop_map(Mutation::DupLine),
    ]
}

fn apply(text: &str, m: &Mutation) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    let n = chars.len().max(1);
    match m {
        Mutation::Replace(i, c) => {
            if !chars.is_empty() {
                chars[i % n] = *c;
            }
            chars.into_iter().collect()
        }
        Mutation::Insert(i, s) => {
            let at = (i % n + 1).min(chars.len());
            chars.splice(at..at, s.chars());
            chars.into_iter().collect()
        }
        Mutation::Delete(i, k) => {
            let at = (i % n).min(chars.len());
            let end = (at + k).min(chars.len());
            chars.drain(at..end);
            chars.into_iter().collect()
        }
        Mutation::SwapLines(a, b) => {
            let mut lines: Vec<&str> = text.lines().collect();
            if !lines.is_empty() {
                let l = lines.len();
                lines.swap(a % l, b % l);
            }
            lines.join("\n")
        }
        Mutation::DupLine(a) => {
            let mut lines: Vec<&str> = text.lines().collect();
            if !lines.is_empty() {
                let i = a % lines.len();
                lines.insert(i, lines[i]);
            }
            lines.join("\n")
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 2000,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn agf_parser_never_panics(muts in proptest::collection::vec(mutation(), 1..8)) {
        let mut text = SNIPPET.to_string();
        for m in &muts {
            text = apply(&text, m);
        }
        match parse_agf(&text) {
            Ok(glasses) => {
                for g in &glasses {
                    // Whatever parsed is usable without panicking.
                    let _ = g.n(550.0);
                    let _ = g.abbe();
                    let _ = glass::describe(g);
                    prop_assert!(g.range_nm.0 <= g.range_nm.1);
                }
            }
            Err(e) => {
                let lines = text.lines().count().max(1);
                prop_assert!(e.line >= 1 && e.line <= lines, "line {} of {}: {}", e.line, lines, e);
                prop_assert!(!e.message.is_empty());
            }
        }
    }
}
