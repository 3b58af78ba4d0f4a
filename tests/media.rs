//! Participating media against closed forms (volpath and volpathmis), judged by the
//! per-value and image-mean tests of design.md §5: a furnace (a camera inside an albedo-1
//! medium behind a null boundary reads the environment), the transmittance of a chromatic
//! slab per wavelength, single scattering in a thin slab against its integral, no NaN at
//! σt = 0 or 10⁶, and located errors for bad grids.

mod common;
use common::*;
use spektral::spectral::Spectrum;
use std::path::Path;

const INTEGRATORS: [&str; 2] = ["volpath", "volpathmis"];

/// A chromatic extinction, zero outside 400–700 nm (Mitsuba's `<spectrum>` rule).
const SIGMA: &str = "400:0.4, 550:2.5, 700:1.0";

fn sigma_curve() -> Spectrum {
    Spectrum::pointwise(vec![400.0, 550.0, 700.0], vec![0.4, 2.5, 1.0]).unwrap()
}

/// A camera at the centre of a null sphere of radius 2 holding an albedo-1 medium (its σt
/// chromatic), under a uniform environment of radiance 1: light is only redirected, so
/// every pixel reads the environment exactly (Russian roulette off: its rare heavy
/// survivors skew low-spp pixel estimates beyond what a normal test can judge). With an extinction that is zero outside
/// 400–700 nm only volpathmis passes: Mitsuba's volpath (reproduced) never scatters when
/// the hero wavelength has no extinction, and loses the other wavelengths' light.
#[test]
fn furnace_inside_a_scattering_sphere_reads_the_environment() {
    furnace("volpath", "<float name=\"sigma_t\" value=\"0.7\"/>", true);
    furnace("volpathmis", CHROMATIC, true);
    let zero_outside = format!("<spectrum name=\"sigma_t\" value=\"{SIGMA}\"/>");
    furnace("volpathmis", &zero_outside, true);
    furnace("volpath", &zero_outside, false);
}

const CHROMATIC: &str = "<rgb name=\"sigma_t\" value=\"0.2, 0.9, 0.5\"/>";

/// The furnace with a chromatic σt: the spectral MIS of volpathmis has far less colour noise
/// than volpath's hero-only weights (whose products over many scatterings are heavy-tailed).
/// Prints both variances; volpathmis must be at least 4 times less noisy.
#[test]
fn spectral_mis_cuts_the_colour_noise_of_chromatic_media() {
    let noise = |integrator: &str| {
        let r = furnace_render(integrator, CHROMATIC);
        let (_, var) = rgb_planes(&r.image);
        var.iter().sum::<f64>() / var.len() as f64
    };
    let (hero, mis) = (noise("volpath"), noise("volpathmis"));
    eprintln!(
        "mean variance of the pixel mean: volpath {hero:.3e}, volpathmis {mis:.3e} ({:.1}×)",
        hero / mis
    );
    assert!(
        hero > 4.0 * mis,
        "volpath {hero:.3e} vs volpathmis {mis:.3e}"
    );
}

fn furnace(integrator: &str, sigma_t: &str, unbiased: bool) {
    let r = furnace_render(integrator, sigma_t);
    assert_eq!(r.stats.nonfinite, 0);
    let name = format!("furnace ({integrator}, {sigma_t})");
    if unbiased {
        assert_matches_constant(&name, &r.image, expected_srgb(|_| 1.0));
    } else {
        let m = mean_test_against_constant(&r.image, expected_srgb(|_| 1.0));
        assert!(
            m.iter().any(|t| t.mean_a < t.mean_b && t.sigmas > 8.0),
            "{name}: {m:?}"
        );
    }
}

fn furnace_render(integrator: &str, sigma_t: &str) -> spektral::render::RenderResult {
    {
        let xml = format!(
            r#"<scene version="3.0.0">
                <integrator type="{integrator}"><integer name="rr_depth" value="1000"/></integrator>
                <medium type="homogeneous" id="fog">
                    {sigma_t}
                    <float name="scale" value="2"/>
                    <float name="albedo" value="1"/>
                    <phase type="hg"><float name="g" value="0.5"/></phase>
                </medium>
                <sensor type="perspective">
                    <float name="fov" value="90"/>
                    <ref id="fog" name="medium"/>
                    <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
                    <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/>
                        <rfilter type="box"/></film>
                </sensor>
                <emitter type="constant"><spectrum name="radiance" value="1"/></emitter>
                <shape type="sphere">
                    <float name="radius" value="2"/>
                    <bsdf type="null"/>
                    <ref id="fog" name="interior"/>
                </shape>
            </scene>"#
        );
        render_scene(&load_xml(&xml), 256, 3).1
    }
}

/// An orthographic camera looks through a null slab of thickness d holding a purely
/// absorbing chromatic medium at a uniform environment: each wavelength arrives with
/// exp(−σt(λ)·d), and the film reads the colour of that spectrum.
#[test]
fn slab_transmittance_is_beer_lambert_per_wavelength() {
    let d = 0.6f32;
    for integrator in INTEGRATORS {
        let xml = format!(
            r#"<scene version="3.0.0">
                <integrator type="{integrator}"/>
                <sensor type="orthographic">
                    <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
                    <sampler type="independent"><integer name="sample_count" value="16"/></sampler>
                    <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/>
                        <rfilter type="box"/></film>
                </sensor>
                <emitter type="constant"><spectrum name="radiance" value="1"/></emitter>
                <medium type="homogeneous" id="ink">
                    <spectrum name="sigma_t" value="{SIGMA}"/>
                    <float name="albedo" value="0"/>
                </medium>
                <shape type="cube">
                    <transform name="to_world"><scale x="3" y="3" z="{}"/></transform>
                    <bsdf type="null"/>
                    <ref id="ink" name="interior"/>
                </shape>
            </scene>"#,
            d / 2.0
        );
        let (_, r) = render_scene(&load_xml(&xml), 32, 5);
        let sigma = sigma_curve();
        assert_matches_constant(
            &format!("slab ({integrator})"),
            &r.image,
            expected_srgb(|l| (-sigma.eval_at(l) * d).exp()),
        );
    }
}

/// Single scattering in a slab of thickness h lit from behind by a directional light of
/// irradiance E along the view axis: with max_depth 2 only one scattering counts, and
/// every scattering depth sees the same path length h inside, so
/// L = E·σs·p(0)·h·exp(−σt·h), p the HG density straight on.
#[test]
fn single_scattering_in_a_thin_slab_matches_its_integral() {
    let (h, sigma_t, albedo, g, e) = (0.3f64, 1.5f64, 0.6f64, 0.4f64, 2.0f64);
    let p0 = (1.0 - g * g) / (4.0 * std::f64::consts::PI * (1.0 - g).powi(3));
    let expected = e * sigma_t * albedo * p0 * h * (-sigma_t * h).exp();
    for integrator in INTEGRATORS {
        let xml = format!(
            r#"<scene version="3.0.0">
                <integrator type="{integrator}"><integer name="max_depth" value="2"/></integrator>
                <sensor type="orthographic">
                    <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
                    <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
                    <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/>
                        <rfilter type="box"/></film>
                </sensor>
                <emitter type="directional">
                    <vector name="direction" x="0" y="0" z="1"/>
                    <spectrum name="irradiance" value="{e}"/>
                </emitter>
                <medium type="homogeneous" id="haze">
                    <float name="sigma_t" value="{sigma_t}"/>
                    <float name="albedo" value="{albedo}"/>
                    <phase type="hg"><float name="g" value="{g}"/></phase>
                </medium>
                <shape type="cube">
                    <transform name="to_world"><scale x="3" y="3" z="{}"/></transform>
                    <bsdf type="null"/>
                    <ref id="haze" name="interior"/>
                </shape>
            </scene>"#,
            h / 2.0
        );
        let (_, r) = render_scene(&load_xml(&xml), 64, 9);
        assert_matches_constant(
            &format!("single scattering ({integrator})"),
            &r.image,
            expected_srgb(|_| expected as f32),
        );
    }
}

/// No extinction at all, and an extreme one (10⁶ per unit, homogeneous and as a constant
/// heterogeneous volume): nothing non-finite reaches the film, σt = 0 is invisible and the
/// dense media are bounded by their albedo.
#[test]
fn zero_and_huge_extinction_stay_finite() {
    for (kind, sigma) in [
        ("homogeneous", 0.0),
        ("homogeneous", 1e6),
        ("heterogeneous", 0.0),
        ("heterogeneous", 1e6),
    ] {
        for integrator in INTEGRATORS {
            let xml = format!(
                r#"<scene version="3.0.0">
                    <integrator type="{integrator}"><integer name="max_depth" value="20"/></integrator>
                    <sensor type="perspective">
                        <float name="fov" value="40"/>
                        <transform name="to_world"><lookat origin="0.5, 0.5, 3" target="0.5, 0.5, 0.5" up="0, 1, 0"/></transform>
                        <sampler type="independent"><integer name="sample_count" value="8"/></sampler>
                        <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/>
                            <rfilter type="box"/></film>
                    </sensor>
                    <emitter type="constant"><spectrum name="radiance" value="1"/></emitter>
                    <medium type="{kind}" id="m">
                        <float name="sigma_t" value="{sigma}"/>
                        <float name="albedo" value="0.5"/>
                    </medium>
                    <shape type="cube">
                        <!-- inside [0, 1]³, where a heterogeneous medium's bare value lives -->
                        <transform name="to_world"><scale value="0.4"/><translate x="0.5" y="0.5" z="0.5"/></transform>
                        <bsdf type="null"/>
                        <ref id="m" name="interior"/>
                    </shape>
                </scene>"#
            );
            let (_, r) = render_scene(&load_xml(&xml), 32, 1);
            let name = format!("{kind} σt = {sigma} ({integrator})");
            assert_eq!(r.stats.nonfinite, 0, "{name}: NaN/Inf reached the film");
            let m = image_mean_rgb(&r.image);
            if sigma == 0.0 {
                assert_matches_constant(&name, &r.image, expected_srgb(|_| 1.0));
            } else {
                // A dense medium of albedo ½ reflects well under half the light: darker
                // than the environment around it, and never negative.
                assert!(
                    m.iter().all(|(v, _)| (0.0..0.999).contains(v)),
                    "{name}: image mean {m:?}"
                );
            }
        }
    }
}

/// A grid with a negative voxel is a located error naming the voxel; so is a missing file.
#[test]
fn bad_grids_are_located_errors() {
    let dir = std::env::temp_dir().join(format!("spektral-media-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let grid = spektral::geometry::volgrid::VolumeGrid {
        dims: [2, 2, 1],
        channels: 1,
        bbox: ([0.0; 3], [1.0; 3]),
        values: vec![0.5, 1.0, -0.25, 0.0],
    };
    std::fs::write(
        dir.join("neg.vol"),
        spektral::geometry::volgrid::write(&grid),
    )
    .unwrap();
    let scene = |file: &str| {
        format!(
            r#"<scene version="3.0.0">
    <integrator type="volpath"/>
    <medium type="heterogeneous" id="smoke">
        <volume name="sigma_t" type="gridvolume">
            <string name="filename" value="{file}"/>
        </volume>
    </medium>
    <shape type="cube"><bsdf type="null"/><ref id="smoke" name="interior"/></shape>
</scene>"#
        )
    };
    let path = dir.join("scene.xml");
    std::fs::write(&path, scene("neg.vol")).unwrap();
    let ir = spektral::format::mitsuba::load_file(&path, &[]).unwrap();
    let e = spektral::render::bind(&ir)
        .err()
        .expect("a negative voxel")
        .to_string();
    assert!(e.contains("scene.xml:4:"), "{e}");
    assert!(e.contains("voxel (0, 1, 0)") && e.contains("-0.25"), "{e}");
    // NaN and infinite voxels (a broken simulation's output) are refused the same way, by
    // position, before any of them can reach a majorant or the film.
    for (bad, shown) in [(f32::NAN, "NaN"), (f32::INFINITY, "inf")] {
        let grid = spektral::geometry::volgrid::VolumeGrid {
            values: vec![0.5, 1.0, 0.0, bad],
            ..grid.clone()
        };
        std::fs::write(
            dir.join("bad.vol"),
            spektral::geometry::volgrid::write(&grid),
        )
        .unwrap();
        std::fs::write(&path, scene("bad.vol")).unwrap();
        let ir = spektral::format::mitsuba::load_file(&path, &[]).unwrap();
        let e = spektral::render::bind(&ir)
            .err()
            .unwrap_or_else(|| panic!("a {shown} voxel was accepted"))
            .to_string();
        assert!(e.contains("scene.xml:4:"), "{e}");
        assert!(
            e.contains("voxel (1, 1, 0)") && e.contains(shown) && e.contains("finite"),
            "{e}"
        );
    }
    std::fs::write(&path, scene("missing.vol")).unwrap();
    let e = spektral::format::mitsuba::load_file(&path, &[])
        .err()
        .expect("a missing grid")
        .to_string();
    assert!(
        e.contains("scene.xml:5:") && e.contains("missing.vol"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&dir);
    assert!(!Path::new(&dir).exists());
}

/// Media are refused with a located error where they cannot go.
#[test]
fn media_errors_are_located() {
    let cases = [
        (
            r#"<shape type="sphere"><ref id="m" name="inside"/></shape>"#,
            "interior or exterior",
        ),
        (
            r#"<shape type="sphere"><medium type="homogeneous" name="interior"><float name="sigma_t" value="-1"/></medium></shape>"#,
            "negative",
        ),
        (
            r#"<shape type="sphere"><medium type="homogeneous" name="interior"><phase type="hg"><float name="g" value="1"/></phase></medium></shape>"#,
            "(−1, 1)",
        ),
        (
            r#"<shape type="sphere"><medium type="homogeneous" name="interior"><volume type="gridvolume" name="sigma_t"><string name="filename" value="nope.vol"/></volume></medium></shape>"#,
            "not found",
        ),
    ];
    for (body, expect) in cases {
        let xml =
            format!(r#"<scene version="3.0.0"><medium type="homogeneous" id="m"/>{body}</scene>"#);
        let e = spektral::format::mitsuba::load_str(&xml, Path::new("media.xml"), &[])
            .err()
            .unwrap_or_else(|| panic!("{body}: accepted"))
            .to_string();
        assert!(
            e.contains("media.xml:1:") && e.contains(expect),
            "{body}: {e}"
        );
    }
}

/// `info` names the media and the estimator; a scene without media gets no media lines.
#[test]
fn info_names_media_and_estimator() {
    let xml = r#"<scene version="3.0.0">
        <integrator type="volpathmis"/>
        <medium type="homogeneous" id="m"><float name="sigma_t" value="2"/></medium>
        <shape type="sphere"><bsdf type="null"/><ref id="m" name="interior"/></shape>
    </scene>"#;
    let ir = load_xml(xml);
    let world = spektral::render::bind(&ir).unwrap();
    let report = spektral::info::describe(&ir, &world);
    assert!(report.contains("medium      homogeneous"), "{report}");
    assert!(report.contains("inside 1 shape(s)"), "{report}");
    assert!(report.contains("spectral MIS"), "{report}");
    let plain = load_xml(r#"<scene version="3.0.0"><shape type="sphere"/></scene>"#);
    let world = spektral::render::bind(&plain).unwrap();
    let report = spektral::info::describe(&plain, &world);
    assert!(!report.contains("medium"), "{report}");
}

/// Absorbing glass with dispersion: an orthographic camera looks at a uniform environment
/// through a slab of Schott N-SF11 (n(λ) from the catalogue, so the first refraction keeps
/// only the hero wavelength) holding a chromatic absorbing medium. At normal incidence each
/// wavelength reads R + T²τ/(1 − R²τ²), R = ((n−1)/(n+1))², T = 1 − R, τ = exp(−σt(λ)·d):
/// the front reflection plus every internal bounce (Beer–Lambert colour).
#[test]
fn absorbing_dispersive_glass_slab_matches_its_closed_form() {
    let d = 0.5f32;
    let glass = spektral::spectral::glass::schott("N-SF11").expect("N-SF11 in the catalogue");
    let sigma = sigma_curve();
    let expected = expected_srgb(|l| {
        let n = glass.n(l as f64) as f32;
        let r = ((n - 1.0) / (n + 1.0)).powi(2);
        let tau = (-sigma.eval_at(l) * d).exp();
        r + (1.0 - r).powi(2) * tau / (1.0 - r * r * tau * tau)
    });
    for integrator in INTEGRATORS {
        let xml = format!(
            r#"<scene version="3.0.0">
                <integrator type="{integrator}"><integer name="rr_depth" value="1000"/></integrator>
                <sensor type="orthographic">
                    <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
                    <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
                    <film type="hdrfilm"><integer name="width" value="6"/><integer name="height" value="6"/>
                        <rfilter type="box"/></film>
                </sensor>
                <emitter type="constant"><spectrum name="radiance" value="1"/></emitter>
                <medium type="homogeneous" id="tint">
                    <spectrum name="sigma_t" value="{SIGMA}"/>
                    <float name="albedo" value="0"/>
                </medium>
                <shape type="cube">
                    <transform name="to_world"><scale x="20" y="20" z="{}"/></transform>
                    <bsdf type="dielectric"><string name="int_ior" value="schott:N-SF11"/></bsdf>
                    <ref id="tint" name="interior"/>
                </shape>
            </scene>"#,
            d / 2.0
        );
        let (_, r) = render_scene(&load_xml(&xml), 256, 13);
        assert_eq!(r.stats.nonfinite, 0);
        assert_matches_constant(
            &format!("absorbing N-SF11 ({integrator})"),
            &r.image,
            expected,
        );
    }
}

/// `--materials bind.toml` can give a shape an absorbing interior: it becomes a
/// homogeneous medium of albedo 0 inside the shape; bad values are located errors.
#[test]
fn bindings_attach_an_absorbing_interior() {
    let mut scene = load_xml(
        r#"<scene version="3.0.0"><shape type="sphere" id="ball"><bsdf type="dielectric"/></shape></scene>"#,
    );
    let log = spektral::bindings::apply(
        &mut scene,
        "[shape.ball]\nglass = \"N-SF11\"\nabsorption = \"0.1, 0.6, 0.9\"\n",
        Path::new("bind.toml"),
    )
    .unwrap();
    assert_eq!(log.len(), 2, "{log:?}");
    let m = scene.shapes[0]
        .media
        .interior
        .as_ref()
        .expect("an interior medium");
    assert_eq!(
        m.sigma_t,
        spektral::ir::Volume::Value(spektral::ir::SpectrumDesc::Rgb([0.1, 0.6, 0.9]))
    );
    assert_eq!(
        m.albedo,
        spektral::ir::Volume::Value(spektral::ir::SpectrumDesc::Uniform(0.0))
    );
    let e = spektral::bindings::apply(
        &mut scene,
        "[shape.ball]\nabsorption = \"2, 0, 0\"\n",
        Path::new("bind.toml"),
    )
    .err()
    .unwrap()
    .to_string();
    assert!(
        e.contains("bind.toml:2:") && e.contains("absorption"),
        "{e}"
    );
}
