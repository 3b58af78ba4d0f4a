//! Named spectra (illuminants, ColorChecker), spectrum files, Smits upsampling and
//! colorimetry (CIELAB, CIEDE2000, round trips, metamerism).
//!
//! `cargo test --test spectral_named -- --nocapture` prints the round-trip and metamerism
//! tables.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use proptest::prelude::*;
use spektral::spectral::Spectrum;
use spektral::spectral::colorimetry::{
    self, Upsampling, ciede2000, linear_srgb_to_lab, metamerism, round_trip_srgb,
    spectrum_to_xyz_under, xyz_to_lab, xyz_to_linear_srgb,
};
use spektral::spectral::named::{
    self, colorchecker, colorchecker_patches, illuminant, illuminant_names, illuminant_range,
    load_spectrum_file, lookup,
};
use spektral::spectral::smits::{self, smits_reflectance};

// ---------------------------------------------------------------------------------------
// Illuminants

#[test]
fn illuminant_names_complete_and_unique() {
    let names = illuminant_names();
    assert_eq!(names.len(), 59, "{names:?}");
    for want in [
        "A",
        "B",
        "C",
        "D50",
        "D55",
        "D60",
        "D65",
        "D75",
        "E",
        "FL1",
        "FL2",
        "FL11",
        "FL12",
        "FL3.1",
        "FL3.15",
        "HP1",
        "HP5",
        "LED-B1",
        "LED-B5",
        "LED-BH1",
        "LED-RGB1",
        "LED-V1",
        "LED-V2",
        "ID50",
        "ID65",
        "ISO 7589 Photographic Daylight",
    ] {
        assert!(names.contains(&want), "{want} missing");
    }
    // every name finds itself, and no two names share a lookup key
    for n in &names {
        let a = illuminant(n).unwrap();
        for m in &names {
            if m != n {
                assert_ne!(Some(a.clone()), illuminant(m), "{n} vs {m}");
            }
        }
    }
}

#[test]
fn illuminant_name_forms() {
    let d65 = illuminant("D65").unwrap();
    for alias in ["d65", " cie:D65", "CIE:d65", "D 65"] {
        assert_eq!(illuminant(alias), Some(d65.clone()), "{alias}");
    }
    assert_eq!(illuminant("led-b1"), illuminant("LED-B1"));
    assert_eq!(illuminant("LED B1"), illuminant("LED-B1"));
    assert_eq!(illuminant("fl3.15"), illuminant("FL3.15"));
    assert_ne!(illuminant("FL3.1"), illuminant("FL3.15"));
    assert_eq!(illuminant("a"), illuminant("A"));
    assert!(illuminant("iso 7589 photoflood").is_some());
    for bad in ["", "cie:", "D66", "FL13", "colorchecker:1", "cie:cie:D65"] {
        assert!(illuminant(bad).is_none(), "{bad}");
    }
    assert_eq!(illuminant_range("D65"), Some((300.0, 780.0)));
    assert_eq!(illuminant_range("FL11"), Some((380.0, 780.0)));
    assert_eq!(illuminant_range("E"), Some((360.0, 830.0)));
    assert_eq!(illuminant_range("cie:D60"), Some((300.0, 830.0)));
    assert_eq!(illuminant_range("nope"), None);
    // lookup dispatch
    assert_eq!(lookup("cie:FL11"), illuminant("FL11"));
    assert_eq!(lookup("FL11"), illuminant("FL11"));
    assert_eq!(lookup("colorchecker:dark skin"), colorchecker("1"));
    assert_eq!(
        lookup("ColorChecker:iso17321:19"),
        colorchecker("iso17321:white")
    );
    assert_eq!(lookup("colorchecker:"), None);
    assert_eq!(lookup("unknown"), None);
}

#[test]
fn every_illuminant_finite_nonnegative_and_at_d65_luminance() {
    let reference = colorimetry::luminance_integral(&Spectrum::d65(1.0));
    let mut with_zeros = Vec::new();
    for name in illuminant_names() {
        let s = illuminant(name).unwrap();
        let mut zero = false;
        for l in 360..=830 {
            let v = s.eval_at(l as f32);
            assert!(v.is_finite() && v >= 0.0, "{name} at {l} nm: {v}");
            zero |= v == 0.0;
        }
        if zero {
            with_zeros.push(name);
        }
        let y = colorimetry::luminance_integral(&s);
        assert!(
            (y / reference - 1.0).abs() < 1e-5,
            "{name}: {y} vs {reference}"
        );
    }
    // Zeros only where the tabulated data has them: FL3.7/FL3.9/FL3.11 at 780 nm (so the
    // nearest-value extension to 830 nm is 0 as well), FL3.10 at 385–395 and 765–780 nm,
    // the LED-B*/BH1/RGB1 tables at 380–390 nm (so 360–380 nm too), the ISO 7589 printer
    // response at 350–370 nm. All other illuminants are positive over 360–830 nm.
    println!("illuminants with zeros in 360-830 nm: {with_zeros:?}");
    assert_eq!(
        with_zeros,
        [
            "FL3.7",
            "FL3.9",
            "FL3.10",
            "FL3.11",
            "LED-B1",
            "LED-B2",
            "LED-B3",
            "LED-B4",
            "LED-B5",
            "LED-BH1",
            "LED-RGB1",
            "ISO 7589 Sensitometric Printer"
        ]
    );
    for name in [
        "A", "D50", "D65", "E", "FL1", "FL11", "HP1", "LED-V1", "ID65",
    ] {
        let s = illuminant(name).unwrap();
        assert!((360..=830).all(|l| s.eval_at(l as f32) > 0.0), "{name}");
    }
}

#[test]
fn d65_matches_mitsuba_d65() {
    let ours = illuminant("D65").unwrap();
    let mitsuba = Spectrum::d65(1.0);
    // colour-science's D65 table ends at 780 nm; Mitsuba's goes on to 830 nm.
    let mut worst_tail = 0.0f64;
    for l in (360..=830).step_by(5) {
        let (a, b) = (
            ours.eval_at(l as f32) as f64,
            mitsuba.eval_at(l as f32) as f64,
        );
        let rel = (a / b - 1.0).abs();
        if l <= 780 {
            assert!(rel < 1e-4, "{l} nm: {a} vs {b}");
        } else {
            worst_tail = worst_tail.max(rel);
        }
    }
    println!(
        "D65 beyond 780 nm (nearest-value extension vs CIE table): max rel. diff {worst_tail:.4}"
    );
    // and in between the 5 nm nodes too (both linear on the same nodes)
    for i in 0..=4200 {
        let l = 360.0 + i as f32 * 0.1;
        let (a, b) = (ours.eval_at(l), mitsuba.eval_at(l));
        assert!((a / b - 1.0).abs() < 1e-4, "{l} nm: {a} vs {b}");
    }
}

#[test]
fn fl11_has_narrow_lines() {
    let s = illuminant("FL11").unwrap();
    let mut v: Vec<f32> = (380..=780)
        .step_by(5)
        .map(|l| s.eval_at(l as f32))
        .collect();
    let peak = v.iter().cloned().fold(0.0, f32::max);
    v.sort_by(f32::total_cmp);
    let median = v[v.len() / 2];
    println!("FL11 peak/median = {:.2}", peak / median);
    assert!(peak / median > 5.0, "{peak} / {median}");
    // the tri-phosphor lines sit near 435, 545 and 610 nm
    let at = |l: f32| s.eval_at(l);
    assert!(at(545.0) > 3.0 * at(530.0) && at(545.0) > 3.0 * at(560.0));
    assert!(at(610.0) > 2.0 * at(590.0));
    // and a smooth one does not
    let a = illuminant("A").unwrap();
    let mut w: Vec<f32> = (380..=780)
        .step_by(5)
        .map(|l| a.eval_at(l as f32))
        .collect();
    let p = w.iter().cloned().fold(0.0, f32::max);
    w.sort_by(f32::total_cmp);
    assert!(p / w[w.len() / 2] < 3.0);
}

#[test]
fn illuminant_white_points() {
    // CIE 1931 2° chromaticities of the standard illuminants (CIE 015): our 1 nm
    // integration of the 5 nm tables lands within a few 1e-4.
    for (name, x, y) in [
        ("D65", 0.31271, 0.32902),
        ("D50", 0.34567, 0.35850),
        ("A", 0.44757, 0.40745),
        ("E", 1.0 / 3.0, 1.0 / 3.0),
        ("FL2", 0.37208, 0.37529),
        ("FL11", 0.38052, 0.37713),
    ] {
        let w = colorimetry::white_xyz(&illuminant(name).unwrap());
        let s = w[0] + w[1] + w[2];
        let (cx, cy) = (w[0] / s, w[1] / s);
        assert!((w[1] - 1.0).abs() < 1e-12);
        assert!(
            (cx - x).abs() < 1e-3 && (cy - y).abs() < 1e-3,
            "{name}: ({cx:.5}, {cy:.5}) vs ({x}, {y})"
        );
    }
}

// ---------------------------------------------------------------------------------------
// ColorChecker

#[test]
fn colorchecker_names_and_numbers() {
    let p = colorchecker_patches();
    assert_eq!(p.len(), 24);
    assert_eq!(p[0], "dark skin");
    assert_eq!(p[2], "blue sky");
    assert_eq!(p[18], "white 9.5 (.05 D)");
    assert_eq!(p[23], "black 2 (1.5 D)");
    for (i, name) in p.iter().enumerate() {
        let by_num = colorchecker(&(i + 1).to_string()).unwrap();
        assert_eq!(colorchecker(name), Some(by_num.clone()), "{name}");
        assert_eq!(colorchecker(&name.to_uppercase()), Some(by_num.clone()));
        assert_eq!(
            colorchecker(&format!("babelcolor:{name}")),
            Some(by_num.clone())
        );
        assert_eq!(colorchecker(&format!("#{}", i + 1)), Some(by_num.clone()));
        let iso = colorchecker(&format!("iso17321:{}", i + 1)).unwrap();
        assert_ne!(iso, by_num);
        assert_eq!(colorchecker(&format!("ISO17321: {name}")), Some(iso));
    }
    assert_eq!(colorchecker("DarkSkin"), colorchecker("1"));
    assert_eq!(colorchecker("  blue   sky "), colorchecker("3"));
    assert_eq!(colorchecker("white"), colorchecker("19"));
    assert_eq!(colorchecker("white 9.5"), colorchecker("19"));
    assert_eq!(colorchecker("neutral 8"), colorchecker("20"));
    assert_eq!(colorchecker("neutral 3.5"), colorchecker("23"));
    assert_eq!(colorchecker("black"), colorchecker("24"));
    assert_eq!(colorchecker("blue"), colorchecker("13"));
    for bad in [
        "0",
        "25",
        "-1",
        "",
        "neutral",
        "dark",
        "babelcolor:",
        "xrite:1",
        "1.5",
    ] {
        assert_eq!(colorchecker(bad), None, "{bad}");
    }
}

/// Linear sRGB of each BabelColor patch under (Mitsuba's) D65, clamped to [0, 1].
fn patch_srgb() -> Vec<(&'static str, Spectrum, [f64; 3])> {
    let d65 = Spectrum::d65(1.0);
    colorchecker_patches()
        .into_iter()
        .map(|name| {
            let s = colorchecker(name).unwrap();
            let rgb =
                xyz_to_linear_srgb(spectrum_to_xyz_under(&s, &d65)).map(|v| v.clamp(0.0, 1.0));
            (name, s, rgb)
        })
        .collect()
}

fn decode8(v: f64) -> f64 {
    let e = v / 255.0;
    if e <= 0.04045 {
        e / 12.92
    } else {
        ((e + 0.055) / 1.055).powf(2.4)
    }
}

fn encode8(v: f64) -> f64 {
    let e = if v <= 0.0031308 {
        12.92 * v
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    };
    (e.clamp(0.0, 1.0) * 255.0).round()
}

#[test]
fn colorchecker_under_d65_looks_like_the_chart() {
    let d65 = illuminant("D65").unwrap();
    let y = |n: &str| spectrum_to_xyz_under(&colorchecker(n).unwrap(), &d65)[1];
    let (white, black) = (y("19"), y("24"));
    println!("Y white = {white:.4}, Y black = {black:.4}");
    assert!((white - 0.90).abs() < 0.03, "{white}");
    assert!((black - 0.031).abs() < 0.01, "{black}");
    // the grey scale is grey and descends
    let greys: Vec<f64> = (19..=24).map(|i| y(&i.to_string())).collect();
    assert!(greys.windows(2).all(|w| w[0] > w[1]), "{greys:?}");
    // BabelColor's published 8-bit sRGB values (D50 data adapted to D65); ours come from
    // the spectra under D65 directly, so they agree only roughly.
    let published: [[f64; 3]; 24] = [
        [115., 82., 68.],
        [194., 150., 130.],
        [98., 122., 157.],
        [87., 108., 67.],
        [133., 128., 177.],
        [103., 189., 170.],
        [214., 126., 44.],
        [80., 91., 166.],
        [193., 90., 99.],
        [94., 60., 108.],
        [157., 188., 64.],
        [224., 163., 46.],
        [56., 61., 150.],
        [70., 148., 73.],
        [175., 54., 60.],
        [231., 199., 31.],
        [187., 86., 149.],
        [8., 133., 161.],
        [243., 243., 242.],
        [200., 200., 200.],
        [160., 160., 160.],
        [122., 122., 121.],
        [85., 85., 85.],
        [52., 52., 52.],
    ];
    let (mut worst, mut de_sum, mut de_max) = (0.0f64, 0.0, 0.0f64);
    for ((name, _, rgb), want) in patch_srgb().iter().zip(published) {
        let got = rgb.map(encode8);
        let d = (0..3).map(|k| (got[k] - want[k]).abs()).fold(0.0, f64::max);
        let de = de_srgb(*rgb, want.map(decode8));
        worst = worst.max(d);
        de_sum += de;
        de_max = de_max.max(de);
        println!("  {name:<22} {got:?} vs published {want:?}  dE00 {de:.2}");
        assert!(
            d <= 16.0 && de < 4.0,
            "{name}: {got:?} vs {want:?} (dE00 {de})"
        );
    }
    println!(
        "vs published sRGB: max 8-bit difference {worst}, dE00 mean {:.2} max {de_max:.2}",
        de_sum / 24.0
    );
    assert!(de_sum / 24.0 < 1.5);
}

// ---------------------------------------------------------------------------------------
// Colorimetry

#[test]
fn lab_of_white_and_grey() {
    let w = [0.95047, 1.0, 1.08883];
    let lab = xyz_to_lab(w, w);
    assert!((lab[0] - 100.0).abs() < 1e-12 && lab[1].abs() < 1e-12 && lab[2].abs() < 1e-12);
    let g = xyz_to_lab(w.map(|v| v * 0.18), w);
    assert!((g[0] - 49.496).abs() < 1e-3, "{g:?}");
    let dark = xyz_to_lab(w.map(|v| v * 0.001), w);
    assert!((dark[0] - 0.9033).abs() < 1e-4, "{dark:?}"); // linear segment: 903.3·Y
    // a perfect white under any illuminant has Y = 1
    for name in ["A", "FL11", "LED-B1", "E"] {
        let e = illuminant(name).unwrap();
        let xyz = spectrum_to_xyz_under(&Spectrum::constant(1.0), &e);
        assert!((xyz[1] - 1.0).abs() < 1e-12, "{name}");
        let half = spectrum_to_xyz_under(&Spectrum::constant(0.5), &e);
        assert!((half[1] - 0.5).abs() < 1e-7, "{name}");
    }
    assert_eq!(
        spectrum_to_xyz_under(&Spectrum::constant(1.0), &Spectrum::constant(0.0)),
        [0.0; 3]
    );
}

#[test]
fn ciede2000_sharma_wu_dalal_pairs() {
    // Sharma, Wu & Dalal (2005), Table 1: pair number, L1 a1 b1, L2 a2 b2, ΔE00.
    #[rustfmt::skip]
    let pairs: [(u32, [f64; 3], [f64; 3], f64); 17] = [
        (1, [50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485], 2.0425),
        (4, [50.0, -1.3802, -84.2814], [50.0, 0.0, -82.7485], 1.0000),
        (7, [50.0, 0.0, 0.0], [50.0, -1.0, 2.0], 2.3669),
        (9, [50.0, 2.4900, -0.0010], [50.0, -2.4900, 0.0009], 7.1792),
        (10, [50.0, 2.4900, -0.0010], [50.0, -2.4900, 0.0010], 7.1792),
        (11, [50.0, 2.4900, -0.0010], [50.0, -2.4900, 0.0011], 7.2195),
        (13, [50.0, -0.0010, 2.4900], [50.0, 0.0009, -2.4900], 4.8045),
        (15, [50.0, -0.0010, 2.4900], [50.0, 0.0011, -2.4900], 4.7461),
        (16, [50.0, 2.5, 0.0], [50.0, 0.0, -2.5], 4.3065),
        (17, [50.0, 2.5, 0.0], [73.0, 25.0, -18.0], 27.1492),
        (19, [50.0, 2.5, 0.0], [56.0, -27.0, -3.0], 31.9030),
        (22, [50.0, 2.5, 0.0], [50.0, 3.2972, 0.0], 1.0000),
        (25, [60.2574, -34.0099, 36.2677], [60.4626, -34.1751, 39.4387], 1.2644),
        (27, [61.2901, 3.7196, -5.3901], [61.4292, 2.2480, -4.9620], 1.8731),
        (30, [36.4612, 47.8580, 18.3852], [36.2715, 50.5065, 21.2231], 1.4146),
        (32, [90.9257, -0.5406, -0.9208], [88.6381, -0.8985, -0.7239], 1.5381),
        (34, [2.0776, 0.0795, -1.1350], [0.9033, -0.0636, -0.5514], 0.9082),
    ];
    for (n, a, b, want) in pairs {
        let got = ciede2000(a, b);
        assert!((got - want).abs() < 5e-5, "pair {n}: {got:.5} vs {want}");
        assert!(
            (ciede2000(b, a) - got).abs() < 1e-12,
            "pair {n} not symmetric"
        );
    }
    assert_eq!(ciede2000([50.0, 10.0, -5.0], [50.0, 10.0, -5.0]), 0.0);
    assert_eq!(ciede2000([0.0; 3], [0.0; 3]), 0.0);
}

// ---------------------------------------------------------------------------------------
// Smits

#[test]
fn smits_basis_and_shape() {
    let b = smits::basis();
    assert_eq!(b.lambdas[0], 380.0);
    assert_eq!(b.lambdas[9], 720.0);
    assert_eq!(b.cyan[0], 0.971);
    // white → the white basis (≈ 1); grey scales it
    let w = smits_reflectance([1.0; 3]);
    let g = smits_reflectance([0.25; 3]);
    for l in (360..=830).step_by(10) {
        let v = w.eval_at(l as f32);
        assert!((v - 1.0).abs() < 1e-3, "{l}: {v}");
        assert!((g.eval_at(l as f32) - 0.25 * v).abs() < 1e-6);
    }
    // constant beyond the end bins, linear in between
    let r = smits_reflectance([1.0, 0.0, 0.0]);
    assert_eq!(r.eval_at(360.0), r.eval_at(380.0));
    assert_eq!(r.eval_at(830.0), r.eval_at(720.0));
    let mid = 0.5 * (b.lambdas[0] + b.lambdas[1]);
    assert!((r.eval_at(mid) as f64 - 0.5 * (b.red[0] + b.red[1])).abs() < 1e-6);
    // black and junk input
    assert!(smits_reflectance([0.0; 3]).eval_at(550.0) == 0.0);
    let nan = smits_reflectance([f64::NAN, 0.5, f64::INFINITY]);
    assert!(nan.eval_at(550.0).is_finite());
}

fn de_srgb(a: [f64; 3], b: [f64; 3]) -> f64 {
    ciede2000(linear_srgb_to_lab(a), linear_srgb_to_lab(b))
}

#[test]
fn smits_round_trip_primaries_and_greys() {
    println!("Smits round trips (linear sRGB -> spectrum -> D65 -> linear sRGB):");
    for rgb in [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 1.0, 1.0],
        [1.0, 0.0, 1.0],
        [1.0, 1.0, 0.0],
    ] {
        let back = round_trip_srgb(rgb, Upsampling::Smits);
        let de = de_srgb(rgb, back);
        println!(
            "  {rgb:?} -> [{:.4}, {:.4}, {:.4}]  dE00 {de:.3}",
            back[0], back[1], back[2]
        );
        assert!(de.is_finite() && de < 25.0, "{rgb:?}: {de}");
    }
    for v in [1.0, 0.5, 0.18, 0.05] {
        let rgb = [v; 3];
        let back = round_trip_srgb(rgb, Upsampling::Smits);
        let de = de_srgb(rgb, back);
        println!(
            "  grey {v}: -> [{:.5}, {:.5}, {:.5}]  dE00 {de:.4}",
            back[0], back[1], back[2]
        );
        assert!(de < 0.5, "grey {v}: {back:?} ({de})");
        let jh = round_trip_srgb(rgb, Upsampling::JakobHanika);
        assert!(de_srgb(rgb, jh) < 0.05, "JH grey {v}: {jh:?}");
    }
}

#[test]
fn round_trip_table_colorchecker() {
    println!("ColorChecker (BabelColor) sRGB round trips, dE00:");
    println!(
        "  {:>2} {:<22} {:>22}   {:>8} {:>8}",
        "#", "patch", "linear sRGB", "JH", "Smits"
    );
    let mut jh_all = Vec::new();
    let mut sm_all = Vec::new();
    for (i, (name, _, rgb)) in patch_srgb().into_iter().enumerate() {
        let jh = de_srgb(rgb, round_trip_srgb(rgb, Upsampling::JakobHanika));
        let sm = de_srgb(rgb, round_trip_srgb(rgb, Upsampling::Smits));
        println!(
            "  {:>2} {:<22} [{:.4}, {:.4}, {:.4}]   {jh:>8.4} {sm:>8.4}",
            i + 1,
            name,
            rgb[0],
            rgb[1],
            rgb[2]
        );
        assert!(jh.is_finite() && sm.is_finite());
        jh_all.push(jh);
        sm_all.push(sm);
    }
    let stats = |v: &[f64]| {
        (
            v.iter().sum::<f64>() / v.len() as f64,
            v.iter().cloned().fold(0.0, f64::max),
        )
    };
    let (jm, jx) = stats(&jh_all);
    let (sm, sx) = stats(&sm_all);
    println!("  mean: JH {jm:.4}  Smits {sm:.4};  max: JH {jx:.4}  Smits {sx:.4}");
    assert!(jm < 0.5, "JH mean {jm}");
    assert!(jx < 1.0, "JH max {jx}");
    assert!(sm < 10.0 && sx.is_finite(), "Smits mean {sm}");
}

#[test]
fn metamerism_of_dark_skin_and_its_upsampled_colour() {
    let patch = lookup("colorchecker:dark skin").unwrap();
    let rgb = patch_srgb()[0].2;
    let jh = Spectrum::srgb_reflectance(rgb);
    let sm = smits_reflectance(rgb);
    let m_jh = metamerism(&patch, &jh);
    let m_sm = metamerism(&patch, &sm);
    println!("dark skin, linear sRGB {rgb:?}");
    println!("  measured vs JH:    {m_jh:?}");
    println!("  measured vs Smits: {m_sm:?}");
    assert_eq!(
        m_jh.iter().map(|p| p.0).collect::<Vec<_>>(),
        ["D65", "A", "FL11"]
    );
    // a match under D65 (the colour was taken there) …
    assert!(m_jh[0].1 < 0.1, "{m_jh:?}");
    // … that need not hold under the others
    for (_, d) in m_jh.iter().chain(&m_sm) {
        assert!(d.is_finite() && *d < 10.0);
    }
    // identical spectra are never metameric
    assert!(metamerism(&patch, &patch).iter().all(|p| p.1 == 0.0));
}

// ---------------------------------------------------------------------------------------
// Spectrum files

fn temp_dir() -> PathBuf {
    static N: AtomicUsize = AtomicUsize::new(0);
    let d = std::env::temp_dir().join(format!(
        "spektral-named-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    ));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(dir: &Path, name: &str, text: &[u8]) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn load_good_files() {
    let d = temp_dir();
    let spd = write(
        &d,
        "a.spd",
        b"# a comment\n400 0.1\n  500\t0.5   # trailing comment\n\n600 0.9\n",
    );
    let s = load_spectrum_file(&spd).unwrap();
    assert!((s.eval_at(450.0) - 0.3).abs() < 1e-6);
    assert_eq!(s.eval_at(399.0), 0.0);
    assert_eq!(s.eval_at(601.0), 0.0);
    let csv = write(
        &d,
        "b.CSV",
        b"\xef\xbb\xbfnm,value\r\n400,1\r\n450, 2\r\n600,4\r\n",
    );
    let c = load_spectrum_file(&csv).unwrap();
    assert!((c.eval_at(425.0) - 1.5).abs() < 1e-6);
    assert!((c.eval_at(525.0) - 3.0).abs() < 1e-6);
    let no_header = write(&d, "c.csv", b"# measured\n380,0.5\n780,0.25\n");
    assert!((load_spectrum_file(&no_header).unwrap().eval_at(580.0) - 0.375).abs() < 1e-6);
    // a Mitsuba conductor preset is a valid .spd
    let shared = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/data/metals/mitsuba_ior/Au.eta.spd");
    if shared.exists() {
        let au = load_spectrum_file(&shared).unwrap();
        assert!(au.eval_at(600.0) > 0.0);
    }
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn load_malformed_files() {
    let d = temp_dir();
    let cases: &[(&str, &[u8], &str)] = &[
        ("one.spd", b"500 1\n", "at least two"),
        ("empty.spd", b"", "found 0"),
        (
            "three.spd",
            b"400 1\n500 1 2\n",
            "line 2: expected two numbers",
        ),
        (
            "word.spd",
            b"400 1\nfive 2\n",
            "line 2: expected a wavelength",
        ),
        (
            "val.spd",
            b"400 1\n# c\n500 x\n",
            "line 3: expected a number",
        ),
        (
            "desc.spd",
            b"500 1\n400 2\n",
            "line 2: wavelengths must be strictly ascending",
        ),
        ("dup.spd", b"400 1\n400 2\n", "strictly ascending"),
        ("nan.spd", b"400 1\n500 nan\n", "line 2: value nan"),
        ("inf.spd", b"400 1\n500 1e39\n", "not a finite"),
        ("neg.spd", b"-400 1\n500 1\n", "line 1: wavelength -400"),
        ("bin.spd", b"400 1\n\xff\xfe\n", "not UTF-8"),
        (
            "comma.spd",
            b"400,1\n500,2\n",
            "line 1: expected two numbers",
        ),
        (
            "cols.csv",
            b"nm,value\n400,1\n500\n",
            "line 3: expected two comma-separated",
        ),
        (
            "hdr.csv",
            b"nm,value\n400,1\nnm,value\n",
            "line 3: expected a wavelength",
        ),
        ("bad1.csv", b"400,x\n500,1\n", "line 1: expected a number"),
        // (a non-numeric first line is taken for the optional header)
        (
            "semi.csv",
            b"400;1\n500;2\n",
            "line 2: expected two comma-separated",
        ),
        ("only_header.csv", b"wavelength,value\n", "found 0"),
        ("x.txt", b"400 1\n500 1\n", "unknown spectrum file type"),
        ("noext", b"400 1\n500 1\n", "unknown spectrum file type"),
    ];
    for (name, text, want) in cases {
        let p = write(&d, name, text);
        match load_spectrum_file(&p) {
            Ok(s) => panic!("{name}: accepted as {s:?}"),
            Err(e) => {
                assert!(e.contains(want), "{name}: {e:?} lacks {want:?}");
                assert!(e.contains(name), "{name}: {e:?} does not name the file");
            }
        }
    }
    let missing = d.join("missing.spd");
    assert!(
        load_spectrum_file(&missing)
            .unwrap_err()
            .contains("cannot read")
    );
    std::fs::remove_dir_all(&d).ok();
}

fn line_strategy() -> impl Strategy<Value = String> {
    prop_oneof![
        (-1e3f64..2e3, -10f64..10.0).prop_map(|(l, v)| format!("{l} {v}")),
        (300u32..900, 0f64..1.0).prop_map(|(l, v)| format!("{l},{v}")),
        Just("# comment".to_string()),
        Just(String::new()),
        Just("nm,value".to_string()),
        Just("1e400 nan".to_string()),
        "[0-9eE.,+ #\\-\t]{0,12}",
        any::<String>(),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 200,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn load_never_panics(bytes in proptest::collection::vec(any::<u8>(), 0..200),
                         lines in proptest::collection::vec(line_strategy(), 0..12)) {
        let d = temp_dir();
        let text = lines.join("\n");
        for (name, content) in [
            ("r.spd", &bytes[..]), ("r.csv", &bytes[..]),
            ("l.spd", text.as_bytes()), ("l.csv", text.as_bytes()),
        ] {
            let p = write(&d, name, content);
            if let Ok(s) = load_spectrum_file(&p) {
                // whatever loads evaluates without panicking
                for l in [f32::NAN, -1.0, 0.0, 360.0, 555.5, 830.0, 1e30] {
                    let _ = s.eval_at(l);
                }
            }
        }
        std::fs::remove_dir_all(&d).ok();
    }

    #[test]
    fn parse_never_panics(text in ".{0,300}", csv in any::<bool>()) {
        let _ = named::parse_spectrum_text(&text, csv);
    }
}
