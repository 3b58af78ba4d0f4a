//! Dispersion against Snell's law with the Sellmeier n(λ) of Schott glasses.
//!
//! The camera sits inside a large block of glass and looks out through its flat face at a
//! far-away slit emitter that emits only a 10 nm band. The slit lies at angle α from the
//! face normal in air, so inside the glass it appears at θ(λ) = asin(sin α / n(λ)); each
//! band lands at its own place in the image, and where it lands gives n(λ).

mod common;
use common::*;
use glam::Vec2;
use spektral::ir::PixelFormat;
use spektral::spectral::{cie, glass};

const ALPHA_DEG: f64 = 40.0;

fn scene(glass_name: &str, band_lo: f64, look_deg: f64) -> String {
    let band_hi = band_lo + 10.0;
    // Slit 1e4 away (parallax from where a ray leaves the face is < 1e-5 degrees).
    let (s, c) = (ALPHA_DEG.to_radians().sin(), ALPHA_DEG.to_radians().cos());
    let (dx, dz) = (1e4 * s, 1.0 + 1e4 * c);
    let (ls, lc) = (look_deg.to_radians().sin(), look_deg.to_radians().cos());
    format!(
        r#"<scene version="3.0.0">
            <integrator type="path"><integer name="max_depth" value="3"/></integrator>
            <sensor type="perspective">
                <float name="fov" value="4"/>
                <transform name="to_world"><lookat origin="0, 0, 0" target="{ls}, 0, {lc}" up="0, 1, 0"/></transform>
                <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
                <film type="hdrfilm"><integer name="width" value="800"/><integer name="height" value="2"/>
                    <rfilter type="box"/></film>
            </sensor>
            <shape type="cube">
                <transform name="to_world"><scale value="100"/><translate z="-99"/></transform>
                <bsdf type="dielectric"><string name="int_ior" value="{glass_name}"/><string name="ext_ior" value="vacuum"/></bsdf>
            </shape>
            <shape type="rectangle">
                <transform name="to_world"><scale x="1" y="200"/><rotate y="1" angle="{rot}"/><translate x="{dx}" z="{dz}"/></transform>
                <emitter type="area"><spectrum name="radiance" value="{band_lo}:100, {band_hi}:100"/></emitter>
            </shape>
        </scene>"#,
        rot = ALPHA_DEG + 180.0
    )
}

/// The Y-weighted mean of θ(λ) over the band (the centroid the film should show).
fn predicted_angle(g: &glass::Glass, band_lo: f64) -> f64 {
    let (mut sum, mut wsum) = (0.0, 0.0);
    for i in 0..1000 {
        let l = band_lo + (i as f64 + 0.5) * 0.01;
        let w = cie::cmf(l as f32)[1] as f64;
        let theta = (ALPHA_DEG.to_radians().sin() / g.n(l)).asin().to_degrees();
        sum += w * theta;
        wsum += w;
    }
    sum / wsum
}

#[test]
fn refraction_angle_per_band_follows_sellmeier() {
    for glass_name in ["N-BK7", "N-SF11"] {
        let g = glass::schott(glass_name).unwrap();
        let mut measured = Vec::new();
        // Aim at where green should appear; the 4° view holds all three bands.
        let look = predicted_angle(&g, 545.0);
        for band_lo in [445.0, 545.0, 645.0] {
            let s = load_xml(&scene(glass_name, band_lo, look));
            let (world, r) = render_scene(&s, 256, 11);
            assert_eq!(r.stats.nonfinite, 0);
            let (_, y) = r.image.develop(PixelFormat::Luminance);
            let w = r.image.width as usize;
            let (mut sum, mut wsum) = (0.0f64, 0.0f64);
            for x in 0..w {
                let ray = world
                    .camera
                    .generate_ray(Vec2::new(x as f32 + 0.5, 1.0), Vec2::ZERO);
                let angle = (ray.d.x as f64).atan2(ray.d.z as f64).to_degrees();
                let v: f64 = (0..r.image.height as usize)
                    .map(|row| y[row * w + x][0] as f64)
                    .sum();
                sum += v * angle;
                wsum += v;
            }
            assert!(
                wsum > 0.0,
                "{glass_name} {band_lo} nm: the slit is not in view"
            );
            let theta = sum / wsum;
            let expected = predicted_angle(&g, band_lo);
            eprintln!(
                "{glass_name} band {band_lo}–{} nm: slit at {theta:.4}°, Snell + Sellmeier {expected:.4}° (n = {:.5})",
                band_lo + 10.0,
                g.n(band_lo + 5.0)
            );
            assert!(
                (theta - expected).abs() < 0.05,
                "{glass_name} {band_lo} nm: {theta}° vs {expected}°"
            );
            measured.push(theta);
        }
        // Normal dispersion: blue bends most, so it appears closest to the normal.
        assert!(
            measured[0] < measured[1] && measured[1] < measured[2],
            "{measured:?}"
        );
    }
}

/// Scenes without dispersive materials keep all their wavelengths; with one they do not
/// (visible as the noise cost at equal spp).
#[test]
fn dispersion_terminates_secondary_wavelengths_only_when_needed() {
    let spd = |ior: &str| {
        let xml = format!(
            r#"<scene version="3.0.0">
                <integrator type="path"/>
                <sensor type="perspective"><float name="fov" value="30"/>
                    <transform name="to_world"><lookat origin="0, 0, -4" target="0, 0, 0" up="0, 1, 0"/></transform>
                    <film type="hdrfilm"><integer name="width" value="24"/><integer name="height" value="24"/></film></sensor>
                <emitter type="constant"><rgb name="radiance" value="0.8, 0.5, 0.3"/></emitter>
                <shape type="sphere"><bsdf type="dielectric"><string name="int_ior" value="{ior}"/></bsdf></shape>
            </scene>"#
        );
        render_scene(&load_xml(&xml), 64, 5).1
    };
    let constant = spd("bk7");
    let dispersive = spd("N-BK7");
    let noise = |r: &spektral::render::RenderResult| {
        let (_, v) = rgb_planes(&r.image);
        v.iter().sum::<f64>() / v.len() as f64
    };
    let (nc, nd) = (noise(&constant), noise(&dispersive));
    eprintln!(
        "mean variance of the mean at 64 spp: constant IOR {nc:.3e}, N-BK7 with termination {nd:.3e} ({:.2}×)",
        nd / nc
    );
    assert!(
        nd > 1.5 * nc,
        "terminating secondary wavelengths should cost visible noise"
    );
    // Same mean: the white environment seen through glass (image-mean test).
    let (mc, md) = (
        image_mean_rgb(&constant.image),
        image_mean_rgb(&dispersive.image),
    );
    for c in 0..3 {
        let t = spektral::film::stats::mean_test(mc[c].0, mc[c].1, md[c].0, md[c].1, 4.0);
        assert!(
            t.passed,
            "channel {c}: {} vs {} ({:.2} SE)",
            t.mean_a, t.mean_b, t.sigmas
        );
    }
}

/// POV scenes name catalogue glasses (`interior { ior "N-BK7" }`) and use POV-Ray's own
/// `ior I dispersion D`: both bind to dispersive interfaces, the first with the Sellmeier
/// n(λ), the second with n(G)/n(B) = D around the geometric middle I.
#[test]
fn pov_catalogue_glass_and_pov_dispersion_bind_dispersive() {
    use spektral::render::bsdf::Bsdf;
    let scene = spektral::load_scene(
        std::path::Path::new("tests/corpus/pov/ok/catalogue-names.pov"),
        &[],
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let world = spektral::render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
    let curve = |i: usize| match &world.shape_bsdf[i] {
        Bsdf::Dielectric {
            dispersion: Some(c),
            ..
        } => c.clone(),
        other => panic!("shape {i}: expected a dispersive dielectric, found {other:?}"),
    };
    let bk7 = curve(0);
    assert!(
        (bk7.eval_at(587.5618) - 1.5168).abs() < 2e-4,
        "{}",
        bk7.eval_at(587.5618)
    );
    let pov = curve(1);
    let ratio = pov.eval_at(430.78) / pov.eval_at(686.72);
    // The binding tabulates n(λ) at 1 nm: allow the table's interpolation error.
    assert!((ratio - 1.05).abs() < 1e-4, "n(G)/n(B) = {ratio}");
    assert!(
        (pov.eval_at(558.75) - 1.5).abs() < 1e-4,
        "{}",
        pov.eval_at(558.75)
    );
    assert!(
        pov.eval_at(450.0) > pov.eval_at(650.0),
        "normal dispersion: violet bends more"
    );
}
