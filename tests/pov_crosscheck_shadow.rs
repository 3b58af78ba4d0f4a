//! Cross-check of POV-Ray's `no_shadow` against POV-Ray 3.7 (needs `povray`; ignored by
//! default, and it fails, never skips, when POV-Ray is missing):
//!
//! - `no_shadow_matches_povray`: a red sphere with `no_shadow` above a grey floor under a
//!   parallel light, with a mirror behind it. POV-Ray and spektral both show the sphere and
//!   its reflection (silhouette IoU), and the floor where its shadow would fall is as bright
//!   as the open floor; the same scene without `no_shadow` (the control) has the shadow in
//!   both, so the test can fail. POV-Ray renders with radiosity, so that both renderers
//!   light the sphere's underside and the floor by the light between them (its radiosity
//!   rays see no_shadow objects, as spektral's indirect rays do).
//!
//!   cargo test --release --test pov_crosscheck_shadow -- --ignored

#[path = "common/pov_check.rs"]
mod pov_check;
use pov_check::{iou, luminance, povray_rgb, spektral_rgb, tmp_dir, write_mask_png};

const W: u32 = 160;
const H: u32 = 120;

/// The scene, with or without `no_shadow` on the sphere. The light comes from above, so
/// the sphere's top (seen directly and in the mirror) is lit; every finish has ambient 0
/// and the background is black.
fn scene(no_shadow: bool) -> String {
    format!(
        "global_settings {{ assumed_gamma 1.0\n\
           radiosity {{ count 400 error_bound 0.3 recursion_limit 3 nearest_count 10 }} }}\n\
         camera {{ location <0, 2.5, -7> look_at <0, 1.2, 0> angle 60 }}\n\
         light_source {{ <-3, 10, -1> color rgb 1 parallel point_at <0, 0, 0> }}\n\
         plane {{ y, 0 pigment {{ rgb 0.7 }} finish {{ diffuse 1 ambient 0 }} }}\n\
         sphere {{ <-1.6, 1.4, -1>, 0.8 pigment {{ rgb <0.9, 0.15, 0.1> }} finish {{ diffuse 1 ambient 0 }} {} }}\n\
         box {{ <-0.5, 0, -0.05>, <3.5, 3, 0.05> rotate y*30 translate <0.5, 0, 1.5>\n\
               pigment {{ rgb 1 }} finish {{ reflection 1 diffuse 0 ambient 0 }} }}\n",
        if no_shadow { "no_shadow" } else { "" }
    )
}

/// Red pixels between columns `from_x` and `to_x`: the sphere, seen directly (left of
/// the mirror) or in the mirror; the floor, grey with at most a reddish tint from the
/// sphere's bounce, is not.
fn red(rgb: &[f64], from_x: u32, to_x: u32) -> Vec<bool> {
    rgb.chunks_exact(3)
        .enumerate()
        .map(|(i, c)| {
            let x = i as u32 % W;
            (from_x..to_x).contains(&x) && c[0] > 0.03 && c[0] > 2.0 * c[1]
        })
        .collect()
}

/// The mean luminance over `mask`.
fn mean_over(lum: &[f64], mask: &[bool]) -> f64 {
    let (s, n) = lum
        .iter()
        .zip(mask)
        .filter(|(_, m)| **m)
        .fold((0.0, 0usize), |(s, n), (l, _)| (s + l, n + 1));
    s / n.max(1) as f64
}

#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --release --test pov_crosscheck_shadow -- --ignored"]
fn no_shadow_matches_povray() {
    let dir = tmp_dir("shadow", "no_shadow");
    let mut renders = Vec::new();
    for (name, flag) in [("no_shadow", true), ("control", false)] {
        let pov = dir.join(format!("{name}.pov"));
        std::fs::write(&pov, scene(flag)).unwrap();
        let want = povray_rgb(&dir, &pov, W, H, 3);
        let got = spektral_rgb(&pov, W, H, 64);
        renders.push((name, want, got));
    }
    let (_, pov_ns, spk_ns) = &renders[0];
    let (_, pov_ctl, spk_ctl) = &renders[1];

    // The sphere left of x = 70, its reflection right of it (the mirror's part of the image).
    let split = 70;
    let mut failures = Vec::new();
    for (what, from, to) in [("the sphere", 0, split), ("its reflection", split, W)] {
        let (a, b) = (red(pov_ns, from, to), red(spk_ns, from, to));
        let (j, inter, union) = iou(&a, &b);
        eprintln!("{what}: IoU {j:.3} ({inter}/{union} pixels)");
        if union < 40 || j < 0.85 {
            write_mask_png(
                &dir.join(format!("{}.png", what.replace(' ', "_"))),
                W,
                H,
                &a,
                &b,
            );
            failures.push(format!(
                "{what} with no_shadow: silhouette IoU {j:.3} over {union} pixels (want ≥ 0.85 over ≥ 40); masks in {}",
                dir.display()
            ));
        }
    }

    // Where POV-Ray's control has the shadow on the floor: floor pixels below the sphere's
    // part of the image, darker than half the open floor, not the sphere.
    let lum_ctl = luminance(pov_ctl);
    let sphere = red(pov_ns, 0, W);
    let open_floor: Vec<bool> = (0..(W * H) as usize)
        .map(|i| {
            let (x, y) = (i as u32 % W, i as u32 / W);
            y > 100 && x < split && !sphere[i]
        })
        .collect();
    let lit = mean_over(&lum_ctl, &open_floor);
    let shadow: Vec<bool> = (0..(W * H) as usize)
        .map(|i| {
            let (x, y) = (i as u32 % W, i as u32 / W);
            y > 40 && x < split && lum_ctl[i] < 0.5 * lit && !sphere[i]
        })
        .collect();
    let shadow_pixels = shadow.iter().filter(|&&s| s).count();
    assert!(
        shadow_pixels >= 100 && lit > 0.3,
        "the control's shadow is {shadow_pixels} pixels, the open floor {lit:.3}: the scene does not test a shadow"
    );
    // The floor's brightness where the shadow would fall, relative to the open floor. With
    // no_shadow both are near 1 (a uniform floor under a parallel light, plus the sphere's
    // red bounce) and agree within 0.1 (POV-Ray's radiosity interpolates its irradiance
    // cache: its bounce differs from the path-traced one by a few hundredths); the control
    // has the shadow, lit only by the bounce, in both.
    let ratio = |rgb: &[f64]| {
        let lum = luminance(rgb);
        mean_over(&lum, &shadow) / mean_over(&lum, &open_floor)
    };
    let (pov, spk) = (ratio(pov_ns), ratio(spk_ns));
    let (pov_c, spk_c) = (ratio(pov_ctl), ratio(spk_ctl));
    eprintln!(
        "shadow area / open floor: no_shadow POV-Ray {pov:.3}, spektral {spk:.3}; control POV-Ray {pov_c:.3}, spektral {spk_c:.3}"
    );
    if !(pov > 0.85 && spk > 0.85 && (pov - spk).abs() < 0.1) {
        failures.push(format!(
            "with no_shadow the floor where the shadow falls is at {pov:.3} (POV-Ray) and {spk:.3} (spektral) of the open floor (want both > 0.85, within 0.1)"
        ));
    }
    if !(pov_c < 0.5 && spk_c < 0.5 && (pov_c - spk_c).abs() < 0.1) {
        failures.push(format!(
            "the control's shadow is at {pov_c:.3} (POV-Ray) and {spk_c:.3} (spektral) of the open floor (want both < 0.5, within 0.1)"
        ));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
