//! The command line as a user meets it: bad input gives one located diagnostic and exit
//! code 2, and never creates or overwrites an output file.

use std::path::{Path, PathBuf};
use std::process::Command;

fn spektral() -> Command {
    Command::new(env!("CARGO_BIN_EXE_spektral"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("cli")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Each bad scene must fail with exit code 2, a file:line:col diagnostic, and leave an
/// existing output untouched (and create none where there was none).
#[test]
fn bad_scenes_give_located_errors_and_touch_no_output() {
    let cases = [
        ("malformed_mismatched", "malformed"),
        ("unknown_plugin", "unknown"),
        ("unused_property", "unused"),
        ("missing_mesh", "not found"),
        ("nan_transform", "finite"),
        ("negative_radius", "negative"),
    ];
    for (case, needle) in cases {
        let dir = scratch(case);
        let scene = Path::new("tests/corpus/mitsuba/err").join(format!("{case}.xml"));
        let good = dir.join("good.exr");
        std::fs::write(&good, b"a good image").unwrap();
        let out = spektral()
            .args(["render"])
            .arg(&scene)
            .arg("-o")
            .arg(&good)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{case}: {stderr}");
        let location = format!("{}:", scene.display());
        assert!(
            stderr.starts_with(&location),
            "{case}: no file:line:col in {stderr}"
        );
        let rest = &stderr[location.len()..];
        let mut parts = rest.splitn(3, ':');
        assert!(
            parts.next().unwrap().parse::<u32>().is_ok()
                && parts.next().unwrap().parse::<u32>().is_ok(),
            "{case}: {stderr}"
        );
        assert!(
            stderr.to_lowercase().contains(needle),
            "{case}: expected '{needle}' in {stderr}"
        );
        assert_eq!(
            stderr.matches("error:").count(),
            1,
            "{case}: one diagnostic expected: {stderr}"
        );
        assert_eq!(
            std::fs::read(&good).unwrap(),
            b"a good image",
            "{case}: output overwritten"
        );
        assert!(!dir.join("good.png").exists(), "{case}: PNG created");
        let entries = std::fs::read_dir(&dir).unwrap().count();
        assert_eq!(entries, 1, "{case}: stray files left in the output folder");
    }
}

#[test]
fn absurd_budgets_are_refused_before_rendering() {
    let dir = scratch("budget");
    for args in [
        &["--width", "1000000", "--height", "1000000"][..],
        &["--spp", "4000000000"][..],
    ] {
        let out = spektral()
            .args(["render", "scenes/cornell-box.xml", "-o"])
            .arg(dir.join("x.exr"))
            .args(args)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains("outside what spektral renders"), "{stderr}");
        assert!(!dir.join("x.exr").exists());
    }
}

#[test]
fn render_writes_exr_and_png_with_the_films_channels() {
    let dir = scratch("render");
    let out_path = dir.join("cb.exr");
    let out = spektral()
        .args([
            "render",
            "scenes/cornell-box.xml",
            "--spp",
            "2",
            "--width",
            "32",
            "--height",
            "24",
            "-o",
        ])
        .arg(&out_path)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("0 NaN/Inf"), "{stderr}");
    let img = spektral::image::read_exr(&out_path).unwrap();
    assert_eq!((img.width, img.height), (32, 24));
    let names: Vec<&str> = img.channels.iter().map(|c| c.0.as_str()).collect();
    assert_eq!(names, ["B", "G", "R"]);
    let png = image::open(dir.join("cb.png")).unwrap();
    assert_eq!((png.width(), png.height()), (32, 24));
}

#[test]
fn xyz_film_writes_xyz_channels() {
    let dir = scratch("xyz");
    let scene = dir.join("xyz.xml");
    let text = std::fs::read_to_string("scenes/cornell-box.xml").unwrap().replace(
        r#"<string name="component_format" value="float32"/>"#,
        r#"<string name="component_format" value="float16"/><string name="pixel_format" value="xyza"/>"#,
    );
    std::fs::write(&scene, text).unwrap();
    let out = spektral()
        .arg("render")
        .arg(&scene)
        .args(["--spp", "1", "--width", "8", "--height", "8"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let img = spektral::image::read_exr(&dir.join("xyz.exr")).unwrap();
    let names: Vec<&str> = img.channels.iter().map(|c| c.0.as_str()).collect();
    assert_eq!(names, ["A", "X", "Y", "Z"]);
}

#[test]
fn bare_render_makes_the_showcase() {
    let dir = scratch("showcase");
    let out = spektral()
        .args(["render", "--spp", "1", "--width", "16", "--height", "16"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(dir.join("showcase.exr").exists() && dir.join("showcase.png").exists());
}

#[test]
fn compare_reports_and_rejects_bad_input() {
    let dir = scratch("compare");
    let a = dir.join("a.exr");
    let small = dir.join("small.exr");
    let render = |out: &Path, w: &str| {
        let o = spektral()
            .args([
                "render",
                "scenes/cornell-box.xml",
                "--spp",
                "2",
                "--width",
                w,
                "--height",
                w,
                "--variance",
            ])
            .arg(out.with_extension("var.exr"))
            .arg("-o")
            .arg(out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    render(&a, "16");
    render(&small, "8");
    let ok = spektral()
        .arg("compare")
        .arg(&a)
        .arg(&a)
        .arg("--var-a")
        .arg(a.with_extension("var.exr"))
        .arg("--var-b")
        .arg(a.with_extension("var.exr"))
        .arg("--map")
        .arg(dir.join("err.png"))
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&ok.stdout);
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    assert!(
        text.contains("relMSE 0.0000e0") && text.contains("PASS"),
        "{text}"
    );
    assert!(dir.join("err.png").exists());
    let fails = [
        (vec![a.clone(), dir.join("missing.exr")], "does not exist"),
        (vec![a.clone(), small.clone()], "16×16 but image B is 8×8"),
        (
            vec![a.clone(), dir.join("small.png")],
            "not an OpenEXR file",
        ),
    ];
    for (args, needle) in fails {
        let o = spektral().arg("compare").args(&args).output().unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains(needle), "expected '{needle}' in {stderr}");
    }
    // Different channels: an XYZ image against an RGB one.
    let xyz_scene = dir.join("xyz.xml");
    std::fs::write(
        &xyz_scene,
        std::fs::read_to_string("scenes/cornell-box.xml")
            .unwrap()
            .replace(
                r#"<string name="component_format" value="float32"/>"#,
                r#"<string name="pixel_format" value="xyz"/>"#,
            ),
    )
    .unwrap();
    let xyz = dir.join("xyz.exr");
    assert!(
        spektral()
            .arg("render")
            .arg(&xyz_scene)
            .args(["--spp", "1", "--width", "16", "--height", "16", "-o"])
            .arg(&xyz)
            .status()
            .unwrap()
            .success()
    );
    let o = spektral()
        .arg("compare")
        .arg(&a)
        .arg(&xyz)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("channels"));
}

#[test]
fn compare_references_needs_a_manifest() {
    let dir = scratch("no-manifest");
    let o = spektral()
        .args(["compare", "--references"])
        .arg(&dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("manifest.json"), "{stderr}");
}

/// `convert` writes Mitsuba XML that spektral reads back to the same image, and refuses
/// formats it cannot write without touching the output.
#[test]
fn convert_writes_mitsuba_xml() {
    let dir = scratch("convert");
    let out = dir.join("cb.xml");
    let o = spektral()
        .args(["convert", "scenes/golden/dielectric-sphere.xml", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let a = spektral::load_scene(Path::new("scenes/golden/dielectric-sphere.xml"), &[]).unwrap();
    let b = spektral::load_scene(&out, &[]).unwrap();
    assert_eq!(a.shapes.len(), b.shapes.len());
    assert_eq!(a.sensor.film, b.sensor.film);
    let pov = dir.join("cb.pov");
    let o = spektral()
        .args(["convert", "scenes/cornell-box.xml", "-o"])
        .arg(&pov)
        .output()
        .unwrap();
    assert!(
        o.status.success() && spektral::load_scene(&pov, &[]).is_ok(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let bad = dir.join("x.pbrt");
    let o = spektral()
        .args(["convert", "scenes/cornell-box.xml", "-o"])
        .arg(&bad)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(!bad.exists());
}

#[test]
fn info_names_features_and_paths() {
    let o = spektral()
        .args(["info", "scenes/showcase.xml"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for needle in [
        "2 sphere",
        "conductor",
        "dielectric",
        "area",
        "all carried",
        "scalar spectra",
        "next-event estimation",
        "memory",
    ] {
        assert!(text.contains(needle), "'{needle}' missing from:\n{text}");
    }
    let dir = scratch("info");
    let glass = dir.join("glass.xml");
    std::fs::write(
        &glass,
        std::fs::read_to_string("scenes/showcase.xml")
            .unwrap()
            .replace(
                r#"<string name="int_ior" value="bk7"/>"#,
                r#"<string name="int_ior" value="N-BK7"/>"#,
            ),
    )
    .unwrap();
    let o = spektral().arg("info").arg(&glass).output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("dispersion: yes") && text.contains("only the hero wavelength"),
        "{text}"
    );
}

/// Hostile resource requests and malformed loader input: one diagnostic, exit code 2.
#[test]
fn hostile_inputs_are_refused_cleanly() {
    let dir = scratch("hostile");
    let bad_obj = dir.join("past_end.obj");
    std::fs::write(&bad_obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").unwrap();
    let nan_obj = dir.join("nan.obj");
    std::fs::write(&nan_obj, "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let garbage_obj = dir.join("garbage.obj");
    std::fs::write(&garbage_obj, [0xffu8, 0x00, 0x13, 0x37, b'f', b' ', b'x']).unwrap();
    let scene_with = |obj: &Path| {
        let p = dir.join(format!(
            "{}.xml",
            obj.file_stem().unwrap().to_string_lossy()
        ));
        std::fs::write(
            &p,
            format!(r#"<scene version="3.0.0"><shape type="obj"><string name="filename" value="{}"/></shape></scene>"#, obj.display()),
        )
        .unwrap();
        p
    };
    let cases: Vec<(Vec<std::ffi::OsString>, &str)> = vec![
        (
            vec![
                "render".into(),
                "tests/corpus/mitsuba/err/include_cycle.xml".into(),
            ],
            "include cycle",
        ),
        (
            vec![
                "render".into(),
                "scenes/cornell-box.xml".into(),
                "-D".into(),
                "spp=1000000000000".into(),
            ],
            "must lie in",
        ),
        (
            vec![
                "render".into(),
                "scenes/cornell-box.xml".into(),
                "--width".into(),
                "100000".into(),
                "--height".into(),
                "100000".into(),
            ],
            "outside what spektral renders",
        ),
        (vec!["render".into(), scene_with(&bad_obj).into()], "past"),
        (vec!["render".into(), scene_with(&nan_obj).into()], "NaN"),
        (
            vec!["render".into(), scene_with(&garbage_obj).into()],
            "OBJ",
        ),
    ];
    for (args, needle) in cases {
        let o = spektral()
            .args(&args)
            .arg("-o")
            .arg(dir.join("out.exr"))
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(
            stderr.contains(needle),
            "{args:?}: expected '{needle}' in {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        assert!(!dir.join("out.exr").exists());
    }
}

#[test]
fn pov_scenes_render_convert_and_skip_unsupported() {
    let dir = scratch("pov");
    let o = spektral()
        .args([
            "render",
            "scenes/pov-spheres.pov",
            "--spp",
            "1",
            "-D",
            "width=32",
            "-D",
            "height=24",
            "-o",
        ])
        .arg(dir.join("s.png"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = spektral()
        .args(["convert", "scenes/pov-spheres.pov", "-o"])
        .arg(dir.join("s.xml"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(spektral::load_scene(&dir.join("s.xml"), &[]).is_ok());
    let csg = dir.join("csg.pov");
    std::fs::write(&csg, "camera { location <0,1,-3> look_at <0,0,0> }\nlight_source { <2,4,-3> color rgb 1 }\nparametric { function { u } function { v } function { 0 } <0, 0>, <1, 1> contained_by { box { -1, 1 } } }\nsphere { <1,0,0>, 0.5 pigment { color rgb <1,0,0> } }\n").unwrap();
    let o = spektral()
        .arg("render")
        .arg(&csg)
        .args(["--spp", "1", "-o"])
        .arg(dir.join("c.png"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("csg.pov:3:1") && stderr.contains("parametric"),
        "{stderr}"
    );
    let o = spektral()
        .arg("render")
        .arg(&csg)
        .args(["--skip-unsupported", "--spp", "1", "-o"])
        .arg(dir.join("c.png"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(
        stderr.contains("warning:") && stderr.contains("parametric"),
        "{stderr}"
    );
}

/// `--glass-catalog` adds an AGF catalogue's glasses (test input: the Zemax catalogue in
/// ../shared, never shipped); a malformed catalogue is one located error.
#[test]
fn glass_catalog_from_agf() {
    let agf = Path::new("../shared/data/glass/schott_2013-04-24_zemaxglass.agf");
    assert!(
        agf.exists(),
        "test fixture {} is missing (it comes with ../shared)",
        agf.display()
    );
    let dir = scratch("agf");
    let scene = dir.join("glass.xml");
    std::fs::write(
        &scene,
        std::fs::read_to_string("scenes/showcase.xml")
            .unwrap()
            .replace(
                r#"<string name="int_ior" value="bk7"/>"#,
                r#"<string name="int_ior" value="SF57HT"/>"#,
            ),
    )
    .unwrap();
    let without = spektral().arg("info").arg(&scene).output().unwrap();
    assert_eq!(
        without.status.code(),
        Some(2),
        "SF57HT is not in the built-in catalogue"
    );
    let with = spektral()
        .arg("--glass-catalog")
        .arg(agf)
        .arg("info")
        .arg(&scene)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&with.stdout);
    assert!(
        with.status.success(),
        "{}",
        String::from_utf8_lossy(&with.stderr)
    );
    assert!(text.contains("dispersion: yes"), "{text}");
    let bad = dir.join("bad.agf");
    std::fs::write(&bad, "NM BAD 2 0 1.5 60 0 0 0\nCD 1 2 x\n").unwrap();
    let o = spektral()
        .arg("--glass-catalog")
        .arg(&bad)
        .args(["glass", "N-BK7"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr.contains("bad.agf:2:"), "{stderr}");
}

/// `--materials bind.toml` attaches measured materials by shape id; mistakes are located.
#[test]
fn materials_sidecar_binds_by_id() {
    let dir = scratch("bind");
    let scene = dir.join("s.xml");
    std::fs::write(
        &scene,
        r#"<scene version="3.0.0">
            <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film></sensor>
            <shape type="sphere" id="ball"/>
            <shape type="rectangle" id="lamp"><transform name="to_world"><translate z="3"/></transform></shape>
        </scene>"#,
    )
    .unwrap();
    let bind = dir.join("bind.toml");
    std::fs::write(
        &bind,
        "[shape.ball]\nglass = \"N-SF11\"\n\n[shape.lamp]\nemission = \"cie:FL11\"\n",
    )
    .unwrap();
    let o = spektral()
        .arg("--materials")
        .arg(&bind)
        .arg("info")
        .arg(&scene)
        .output()
        .unwrap();
    let (out, err) = (
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr),
    );
    assert!(o.status.success(), "{err}");
    assert!(
        out.contains("dispersion: yes") && out.contains("1 area"),
        "{out}"
    );
    assert!(err.contains("shape \"ball\": glass = \"N-SF11\""), "{err}");
    std::fs::write(
        &bind,
        "[shape.ball]\nglass = \"N-SF11\"\n\n[shape.lamp]\nemission = \"cie:XYZ99\"\n",
    )
    .unwrap();
    let o = spektral()
        .arg("--materials")
        .arg(&bind)
        .arg("info")
        .arg(&scene)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("bind.toml:5:1") && err.contains("unknown named spectrum"),
        "{err}"
    );
    std::fs::write(&bind, "[shape.nobody]\nconductor = \"Au\"\n").unwrap();
    let o = spektral()
        .arg("--materials")
        .arg(&bind)
        .arg("info")
        .arg(&scene)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("no shape with id \"nobody\"") && err.contains("ball, lamp"),
        "{err}"
    );
}

/// Exponential blow-ups found by fuzzing end in one located error, quickly.
#[test]
fn exponential_expansion_is_refused() {
    let dir = scratch("blowup");
    let xml = dir.join("defaults.xml");
    let mut text = String::from(
        "<scene version=\"3.0.0\">\n<default name=\"a0\" value=\"xxxxxxxxxxxxxxxx\"/>\n",
    );
    for i in 1..12 {
        let p = format!("$a{}", i - 1).repeat(8);
        text += &format!("<default name=\"a{i}\" value=\"{p}\"/>\n");
    }
    text += "<shape type=\"sphere\"><float name=\"radius\" value=\"$a11\"/></shape>\n</scene>\n";
    std::fs::write(&xml, text).unwrap();
    let pov = dir.join("unions.pov");
    let mut text = String::from("#declare A0 = sphere { <0,0,0>, 1 pigment { rgb 1 } }\n");
    for i in 1..40 {
        text += &format!(
            "#declare A{i} = union {{ object {{ A{} }} object {{ A{} translate x }} }}\n",
            i - 1,
            i - 1
        );
    }
    text += "object { A39 }\n";
    std::fs::write(&pov, text).unwrap();
    for (scene, needle) in [(&xml, "grows past"), (&pov, "has grown to")] {
        let start = std::time::Instant::now();
        let o = spektral().arg("info").arg(scene).output().unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains(needle), "{stderr}");
        assert!(start.elapsed().as_secs() < 20, "took {:?}", start.elapsed());
    }
}

/// Nesting deep enough to overflow a recursive parser's stack is a located error.
#[test]
fn deep_nesting_is_refused() {
    let dir = scratch("deep");
    let pov = dir.join("deep.pov");
    std::fs::write(
        &pov,
        format!(
            "camera {{ location <0,0,-3> look_at 0 }}\nsphere {{ 0, {}1{} }}\n",
            "(".repeat(3000),
            ")".repeat(3000)
        ),
    )
    .unwrap();
    let xml = dir.join("deep.xml");
    std::fs::write(
        &xml,
        format!(
            "<scene version=\"3.0.0\">{}{}</scene>",
            "<a>".repeat(3000),
            "</a>".repeat(3000)
        ),
    )
    .unwrap();
    for (scene, needle) in [(&pov, "nest more than"), (&xml, "nest more than")] {
        let o = spektral().arg("info").arg(scene).output().unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(
            o.status.code(),
            Some(2),
            "{}",
            &stderr[..stderr.len().min(300)]
        );
        assert!(stderr.contains(needle));
    }
}

/// `spektral glass --list | head -1`: the reader goes away first; spektral must end quietly
/// (as Unix tools do), not panic on the broken pipe.
#[test]
fn closed_stdout_pipe_ends_quietly() {
    use std::process::Stdio;
    let mut child = spektral()
        .args(["glass", "--list"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn spektral");
    drop(child.stdout.take()); // close the read end before spektral writes
    let out = child.wait_with_output().expect("wait");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(out.status.code(), Some(0), "{stderr}");
}
