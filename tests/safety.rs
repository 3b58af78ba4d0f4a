//! Hostile input and output safety (issue 17), through the command line as a user meets
//! it: every user-caused failure exits 2 with one diagnostic and leaves every file that was
//! there before byte for byte, and no temporary beside it. One test per class: CLI limits,
//! the file system (outputs as one transaction, no output over an input), parser budgets,
//! numeric range, loaders (capped reads, located decoding errors, zlib bombs); plus forward
//! `<ref>`s, which resolve as Mitsuba resolves them.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

#[path = "common/measured_run.rs"]
mod measured_run;
use measured_run::{Run, run};

fn spektral() -> Command {
    Command::new(env!("CARGO_BIN_EXE_spektral"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("safety")
        .join(name);
    if dir.exists() {
        make_writable(&dir);
        let _ = std::fs::remove_dir_all(&dir);
    }
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn make_writable(dir: &Path) {
    use std::os::unix::fs::PermissionsExt;
    let _ = std::fs::set_permissions(dir, std::fs::Permissions::from_mode(0o755));
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            if e.path().is_dir() {
                make_writable(&e.path());
            }
        }
    }
}

/// A tiny scene: 8×8 pixels, 4 spp, renders in milliseconds.
fn tiny_scene(emitter: &str) -> String {
    format!(
        r#"<scene version="3.0.0">
    <sensor type="perspective">
        <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film>
        <sampler type="independent"><integer name="sample_count" value="4"/></sampler>
    </sensor>
    <shape type="sphere"><bsdf type="diffuse"/></shape>
    {emitter}
</scene>
"#
    )
}

/// Every file and folder under `dir` with its bytes (folders as None).
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Option<Vec<u8>>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap().flatten() {
            let p = e.path();
            let rel = p.strip_prefix(dir).unwrap().to_path_buf();
            let meta = std::fs::symlink_metadata(&p).unwrap();
            if meta.is_dir() {
                out.insert(rel, None);
                stack.push(p);
            } else if meta.file_type().is_symlink() {
                out.insert(
                    rel,
                    Some(
                        std::fs::read_link(&p)
                            .unwrap()
                            .to_string_lossy()
                            .as_bytes()
                            .to_vec(),
                    ),
                );
            } else {
                out.insert(rel, Some(std::fs::read(&p).unwrap()));
            }
        }
    }
    out
}

fn run_in(dir: &Path, args: &[&str]) -> Run {
    let mut cmd = spektral();
    cmd.current_dir(dir).args(args);
    run(cmd)
}

/// Asserts a failed run: exit 2, exactly one diagnostic (one `error:`), containing
/// `needle`, and nothing under `dir` changed.
fn assert_refused(dir: &Path, args: &[&str], needle: &str) -> Run {
    let before = snapshot(dir);
    let r = run_in(dir, args);
    assert_eq!(r.code, Some(2), "{args:?}: {}", r.stderr);
    assert_eq!(
        r.stderr.matches("error:").count(),
        1,
        "{args:?}: one diagnostic expected:\n{}",
        r.stderr
    );
    assert!(
        r.stderr.to_lowercase().contains(&needle.to_lowercase()),
        "{args:?}: expected '{needle}' in:\n{}",
        r.stderr
    );
    let after = snapshot(dir);
    let changed: Vec<_> = after
        .iter()
        .filter(|(p, v)| before.get(*p) != Some(v))
        .map(|(p, _)| p.display().to_string())
        .chain(
            before
                .keys()
                .filter(|p| !after.contains_key(*p))
                .map(|p| format!("{} (removed)", p.display())),
        )
        .collect();
    assert!(
        changed.is_empty(),
        "{args:?} changed or left behind: {changed:?}\n{}",
        r.stderr
    );
    r
}

/// A folder with a scene, a texture it reads and outputs from an earlier run.
fn workspace(name: &str) -> PathBuf {
    let dir = scratch(name);
    std::fs::write(
        dir.join("scene.xml"),
        tiny_scene(r#"<emitter type="constant"/>"#),
    )
    .unwrap();
    for (f, bytes) in [
        ("out.exr", "old exr"),
        ("out.png", "old png"),
        ("var.exr", "old variance"),
    ] {
        std::fs::write(dir.join(f), bytes).unwrap();
    }
    dir
}

#[test]
fn every_error_exit_leaves_every_output_as_it_was() {
    let dir = workspace("error-exits");
    std::fs::create_dir(dir.join("folder.exr")).unwrap();
    std::fs::create_dir(dir.join("pngdir")).unwrap();
    std::fs::create_dir(dir.join("pngdir/out.png")).unwrap();
    std::fs::write(dir.join("pngdir/out.exr"), "old exr in pngdir").unwrap();
    std::fs::write(
        dir.join("bad.xml"),
        "<scene version=\"3.0.0\"><shape type=\"nope\"/></scene>",
    )
    .unwrap();
    let r = "render";
    let cases: &[(&[&str], &str)] = &[
        // an input named as an output
        (
            &[r, "scene.xml", "-o", "out.exr", "--variance", "scene.xml"],
            "replace an input",
        ),
        (
            &[
                r,
                "scene.xml",
                "-o",
                "out.exr",
                "--variance",
                "./sub/../scene.xml",
            ],
            "folder",
        ),
        (
            &[r, "scene.xml", "-o", "out.exr", "--variance", "out.png"],
            "same file as output",
        ),
        (
            &[r, "scene.xml", "-o", "out.png", "--variance", "out.png"],
            "same file as output",
        ),
        // a folder where an output goes
        (
            &[r, "scene.xml", "-o", "out.exr", "--variance", "folder.exr"],
            "is a folder",
        ),
        (&[r, "scene.xml", "-o", "pngdir/out.exr"], "is a folder"),
        (&[r, "scene.xml", "-o", "folder.exr"], "is a folder"),
        (&[r, "scene.xml", "-o", "missing/out.exr"], "missing"),
        // bad input, bad limits
        (
            &[r, "bad.xml", "-o", "out.exr", "--variance", "var.exr"],
            "unknown shape type",
        ),
        (
            &[r, "scene.xml", "-o", "out.exr", "--threads", "0"],
            "1 to 1024",
        ),
        (
            &[
                r,
                "scene.xml",
                "-o",
                "out.exr",
                "--width",
                "8192",
                "--height",
                "8192",
            ],
            "--max-film-memory",
        ),
        (
            &[r, "scene.xml", "-o", "out.exr", "--illuminant", "nope"],
            "unknown illuminant",
        ),
        (
            &[r, "scene.xml", "-o", "out.tiff"],
            "must end in .exr or .png",
        ),
        (
            &[
                "--materials",
                "nothing.toml",
                r,
                "scene.xml",
                "-o",
                "out.exr",
            ],
            "nothing.toml",
        ),
        (
            &["compare", "out.exr", "var.exr", "--map", "out.exr"],
            "replace an input",
        ),
        (
            &["convert", "scene.xml", "-o", "scene.xml"],
            "replace an input",
        ),
        (
            &["convert", "scene.xml", "-o", "scene.xml/x.xml"],
            "scene.xml",
        ),
    ];
    for (args, needle) in cases {
        let run = assert_refused(&dir, args, needle);
        assert!(
            run.cpu < Duration::from_secs(20),
            "{args:?} took {:?}",
            run.cpu
        );
    }
}

#[test]
fn a_failed_write_replaces_no_output() {
    use std::os::unix::fs::PermissionsExt;
    let dir = workspace("read-only");
    let ro = dir.join("ro");
    std::fs::create_dir(&ro).unwrap();
    std::fs::write(ro.join("var.exr"), "old variance in ro").unwrap();
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o555)).unwrap();
    // Root writes into read-only folders: then the write succeeds, and the transaction's
    // other half is what can be checked (every output replaced together).
    let privileged = std::fs::write(ro.join(".probe"), b"").is_ok();
    let _ = std::fs::remove_file(ro.join(".probe"));
    let args = [
        "render",
        "scene.xml",
        "-o",
        "out.exr",
        "--variance",
        "ro/var.exr",
    ];
    if privileged {
        let r = run_in(&dir, &args);
        assert_eq!(r.code, Some(0), "{}", r.stderr);
        for f in ["out.exr", "out.png", "ro/var.exr"] {
            assert!(
                !std::fs::read(dir.join(f)).unwrap().starts_with(b"old"),
                "{f} not replaced"
            );
        }
    } else {
        assert_refused(&dir, &args, "ro/var.exr");
    }
    make_writable(&dir);
}

#[test]
fn cli_limits_are_checked_and_documented() {
    let dir = workspace("cli");
    for t in ["0", "1025", "3000", "100000", "-1"] {
        let arg = format!("--threads={t}");
        assert_refused(
            &dir,
            &["render", "scene.xml", "-o", "x.exr", &arg],
            "threads",
        );
    }
    let r = run_in(
        &dir,
        &["render", "scene.xml", "-o", "t.exr", "--threads", "3"],
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    // The film budget counts bytes: 256×256 needs more than 8 MiB, less than 32 MiB.
    let small = [
        "render",
        "scene.xml",
        "-o",
        "b.exr",
        "--width",
        "256",
        "--height",
        "256",
        "--spp",
        "1",
    ];
    let refused = assert_refused(
        &dir,
        &[&small[..], &["--max-film-memory", "8M"]].concat(),
        "8 MiB",
    );
    assert!(refused.stderr.contains("needs"), "{}", refused.stderr);
    let r = run_in(&dir, &[&small[..], &["--max-film-memory", "32M"]].concat());
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert_refused(
        &dir,
        &[&small[..], &["--max-film-memory", "lots"]].concat(),
        "size",
    );
    let help = spektral().args(["render", "--help"]).output().unwrap();
    let help = String::from_utf8_lossy(&help.stdout);
    assert!(
        help.contains("--max-film-memory") && help.contains("1 to 1024"),
        "{help}"
    );
}

#[test]
fn a_successful_render_replaces_all_its_outputs_and_leaves_no_temporary() {
    let dir = workspace("success");
    let r = run_in(
        &dir,
        &[
            "render",
            "scene.xml",
            "-o",
            "out.exr",
            "--variance",
            "var.exr",
        ],
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let names: Vec<_> = snapshot(&dir)
        .keys()
        .map(|p| p.display().to_string())
        .collect();
    assert_eq!(names, ["out.exr", "out.png", "scene.xml", "var.exr"]);
    for f in ["out.exr", "out.png", "var.exr"] {
        assert!(
            !std::fs::read(dir.join(f)).unwrap().starts_with(b"old"),
            "{f}"
        );
    }
}

#[test]
fn glass_plot_leaves_no_temporary() {
    let dir = scratch("glass");
    std::fs::create_dir(dir.join("plot.svg")).unwrap();
    assert_refused(
        &dir,
        &["glass", "N-BK7", "--plot", "plot.svg"],
        "is a folder",
    );
    let r = run_in(&dir, &["glass", "N-BK7", "--plot", "n.svg"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let names: Vec<_> = snapshot(&dir)
        .keys()
        .map(|p| p.display().to_string())
        .collect();
    assert_eq!(names, ["n.svg", "plot.svg"]);
}

/// `convert` writes the mesh files and the scene as one transaction.
#[test]
fn convert_writes_meshes_and_scene_together() {
    let dir = scratch("convert");
    std::fs::write(
        dir.join("m.pov"),
        "camera { location <0, 0, -5> look_at 0 }\nlight_source { <0, 5, -5> rgb 1 }\n\
         mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } pigment { rgb 1 } }\n",
    )
    .unwrap();
    std::fs::create_dir(dir.join("out.xml")).unwrap();
    assert_refused(&dir, &["convert", "m.pov", "-o", "out.xml"], "is a folder");
    // Into a folder that does not exist yet: created with everything, or not at all.
    let r = run_in(&dir, &["convert", "m.pov", "-o", "new/scene.xml"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let names: Vec<_> = snapshot(&dir.join("new"))
        .keys()
        .map(|p| p.display().to_string())
        .collect();
    assert_eq!(names, ["scene.xml", "scene_mesh0.obj"], "{}", r.stderr);
    // The scene over its own input: refused before anything is written.
    assert_refused(
        &dir,
        &["convert", "m.pov", "-o", "m.pov"],
        "replace an input",
    );
}

#[test]
fn parser_budgets_stop_exponential_scenes_quickly() {
    let dir = scratch("budgets");
    // Each file includes the next one twice: 2^20 parses without a budget.
    for k in 0..20 {
        let body = if k == 19 {
            String::new()
        } else {
            format!(
                "<include filename=\"i{}.xml\"/><include filename=\"i{}.xml\"/>",
                k + 1,
                k + 1
            )
        };
        std::fs::write(
            dir.join(format!("i{k}.xml")),
            format!("<scene version=\"3.0.0\">{body}</scene>"),
        )
        .unwrap();
    }
    let r = assert_refused(&dir, &["info", "i0.xml"], "includes");
    assert!(r.cpu < Duration::from_secs(10), "{:?}", r.cpu);
    assert!(r.stderr.starts_with("i"), "located: {}", r.stderr);
    // References that each use the one before twice, forwards and backwards.
    let mut chain = vec![
        "<scene version=\"3.0.0\">".to_string(),
        "<bsdf type=\"diffuse\" id=\"b0\"/>".into(),
    ];
    for k in 1..48 {
        chain.push(format!(
            "<bsdf type=\"blendbsdf\" id=\"b{k}\"><float name=\"weight\" value=\"0.5\"/><ref id=\"b{}\"/><ref id=\"b{}\"/></bsdf>",
            k - 1,
            k - 1
        ));
    }
    let mut backwards = chain.clone();
    backwards[1..].reverse();
    for (name, lines) in [("chain.xml", chain), ("backwards.xml", backwards)] {
        let text =
            lines.join("\n") + "\n<shape type=\"sphere\"><ref id=\"b47\"/></shape></scene>\n";
        std::fs::write(dir.join(name), text).unwrap();
        let r = assert_refused(&dir, &["info", name], "expands to more than");
        assert!(r.cpu < Duration::from_secs(2), "{name}: {:?}", r.cpu);
    }
    // twosided with one child copies it to both sides: nested 60 deep.
    let nest = format!(
        "<scene version=\"3.0.0\"><shape type=\"sphere\">{}<bsdf type=\"diffuse\"/>{}</shape></scene>",
        "<bsdf type=\"twosided\">".repeat(60),
        "</bsdf>".repeat(60)
    );
    std::fs::write(dir.join("nest.xml"), nest).unwrap();
    let r = assert_refused(&dir, &["info", "nest.xml"], "twosided");
    assert!(r.cpu < Duration::from_secs(2), "{:?}", r.cpu);
    // Many small copies are fine: 3000 shapes sharing one material by reference.
    let shapes: String = (0..3000)
        .map(|_| "<shape type=\"sphere\"><ref id=\"mat\"/></shape>\n")
        .collect();
    std::fs::write(
        dir.join("shared.xml"),
        format!("<scene version=\"3.0.0\"><bsdf type=\"blendbsdf\" id=\"mat\"><float name=\"weight\" value=\"0.5\"/><bsdf type=\"diffuse\"/><bsdf type=\"conductor\"/></bsdf>{shapes}</scene>"),
    )
    .unwrap();
    let r = run_in(&dir, &["info", "shared.xml"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    // 80,000 attributes, the last repeating the first: found in linear time.
    let attrs: String = (0..80_000).map(|k| format!(" a{k}=\"\"")).collect();
    std::fs::write(
        dir.join("attrs.xml"),
        format!("<scene version=\"3.0.0\"><shape type=\"sphere\"{attrs} a0=\"\"/></scene>"),
    )
    .unwrap();
    let r = assert_refused(&dir, &["info", "attrs.xml"], "given twice");
    assert!(r.cpu < Duration::from_secs(5), "{:?}", r.cpu);
}

/// Mitsuba resolves a `<ref>` to an object defined anywhere in the scene, also later in the
/// file, nested inside another object, or in an include; spektral renders such a scene as
/// the same scene written in definition order.
#[test]
fn forward_refs_render_like_the_scene_in_definition_order() {
    let dir = scratch("forward-refs");
    let head = r#"<scene version="3.0.0">
    <sensor type="perspective">
        <transform name="to_world"><lookat origin="0, 0, 6" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="12"/></film>
        <sampler type="independent"><integer name="sample_count" value="8"/></sampler>
    </sensor>
    <emitter type="constant"/>"#;
    let defs_file = r#"<scene version="3.0.0"><bsdf type="conductor" id="metal"/></scene>"#;
    std::fs::write(dir.join("defs.xml"), defs_file).unwrap();
    let uses = r#"
    <shape type="sphere"><ref id="red"/><transform name="to_world"><translate x="-1.5"/></transform></shape>
    <shape type="sphere"><ref name="bsdf" id="inner"/><transform name="to_world"><translate x="1.5"/></transform></shape>
    <shape type="sphere"><ref id="metal"/><float name="radius" value="0.5"/><transform name="to_world"><translate y="1.5"/></transform></shape>"#;
    let red = r#"
    <bsdf type="diffuse" id="red"><rgb name="reflectance" value="0.8, 0.1, 0.1"/></bsdf>"#;
    let holder = r#"
    <shape type="rectangle"><bsdf type="twosided"><bsdf type="diffuse" id="inner"><rgb name="reflectance" value="0.1, 0.7, 0.2"/></bsdf></bsdf>
        <transform name="to_world"><scale value="4"/><translate z="-1"/></transform></shape>"#;
    let include = "\n    <include filename=\"defs.xml\"/>";
    // Definitions after their uses (the rectangle holding `inner` also comes later).
    std::fs::write(
        dir.join("forward.xml"),
        format!("{head}{uses}{red}{holder}{include}\n</scene>\n"),
    )
    .unwrap();
    // Definitions first; the rectangle keeps its place in the shape order after the spheres.
    let in_order = format!(
        "{head}{include}{red}\n    <bsdf type=\"diffuse\" id=\"inner_first\"><rgb name=\"reflectance\" value=\"0.1, 0.7, 0.2\"/></bsdf>{}{}\n</scene>\n",
        uses.replace("id=\"inner\"", "id=\"inner_first\""),
        holder.replace("id=\"inner\"", "id=\"inner2\"")
    );
    std::fs::write(dir.join("ordered.xml"), in_order).unwrap();
    for name in ["forward", "ordered"] {
        let r = run_in(
            &dir,
            &[
                "render",
                &format!("{name}.xml"),
                "-o",
                &format!("{name}.exr"),
                "--seed",
                "3",
            ],
        );
        assert_eq!(r.code, Some(0), "{name}: {}", r.stderr);
    }
    let (a, b) = (
        std::fs::read(dir.join("forward.exr")).unwrap(),
        std::fs::read(dir.join("ordered.exr")).unwrap(),
    );
    assert!(
        a == b,
        "forward references render differently from the same scene in order"
    );
    // What Mitsuba refuses: circular references, and a reference to no object.
    std::fs::write(
        dir.join("circular.xml"),
        "<scene version=\"3.0.0\">\n<bsdf type=\"twosided\" id=\"x\"><ref id=\"y\"/></bsdf>\n<bsdf type=\"twosided\" id=\"y\"><ref id=\"x\"/></bsdf>\n<shape type=\"sphere\"><ref id=\"x\"/></shape>\n</scene>\n",
    )
    .unwrap();
    let r = assert_refused(
        &dir,
        &["info", "circular.xml"],
        "circular reference: x → y → x",
    );
    assert!(r.stderr.starts_with("circular.xml:3:"), "{}", r.stderr);
    std::fs::write(dir.join("self.xml"), "<scene version=\"3.0.0\">\n<shape type=\"sphere\" id=\"s\"><ref id=\"s\"/></shape>\n</scene>\n").unwrap();
    assert_refused(&dir, &["info", "self.xml"], "circular reference: s → s");
    std::fs::write(dir.join("missing.xml"), "<scene version=\"3.0.0\">\n<shape type=\"sphere\"><ref id=\"nope\"/></shape>\n<bsdf type=\"diffuse\" id=\"other\"/>\n</scene>\n").unwrap();
    let r = assert_refused(&dir, &["info", "missing.xml"], "no object with id \"nope\"");
    assert!(
        r.stderr.contains("other"),
        "the hint lists the ids: {}",
        r.stderr
    );
    std::fs::write(dir.join("dup.xml"), "<scene version=\"3.0.0\">\n<shape type=\"sphere\"><ref id=\"m\"/></shape>\n<bsdf type=\"diffuse\" id=\"m\"/>\n<bsdf type=\"conductor\" id=\"m\"/>\n</scene>\n").unwrap();
    let r = assert_refused(&dir, &["info", "dup.xml"], "duplicate id");
    assert!(r.stderr.starts_with("dup.xml:4:"), "{}", r.stderr);
}

#[test]
fn values_past_f32_are_located_errors_saying_what_works() {
    let dir = scratch("numeric");
    let cases = [
        (
            "radiance-1e39",
            r#"<emitter type="constant"><rgb name="radiance" value="1e39"/></emitter>"#,
        ),
        (
            "radiance-3e38",
            r#"<emitter type="constant"><rgb name="radiance" value="3e38"/></emitter>"#,
        ),
        (
            "intensity-1e300",
            r#"<emitter type="constant"/><emitter type="point"><spectrum name="intensity" value="1e300"/></emitter>"#,
        ),
        (
            "spectrum-1e35",
            r#"<emitter type="constant"><spectrum name="radiance" value="400:1, 500:1e35, 600:1"/></emitter>"#,
        ),
    ];
    for (name, emitter) in cases {
        let file = format!("{name}.xml");
        std::fs::write(dir.join(&file), tiny_scene(emitter)).unwrap();
        let r = assert_refused(&dir, &["render", &file, "-o", "x.exr"], "1e30");
        assert!(
            r.stderr.starts_with(&format!("{file}:")),
            "{name}: not located: {}",
            r.stderr
        );
    }
    // POV: an emission past f32.
    std::fs::write(
        dir.join("emit.pov"),
        "camera { location <0, 0, -5> look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } finish { emission 1e39 } }\n",
    )
    .unwrap();
    let r = assert_refused(&dir, &["render", "emit.pov", "-o", "x.exr"], "1e30");
    assert!(r.stderr.starts_with("emit.pov:"), "{}", r.stderr);
    // A BFC matrix entry past f32, located in the matrix file.
    std::fs::write(
        dir.join("m.bfc"),
        "VEC_01\t1\nBFC-450 Matrix File\n;x\n400\t420\t10\t3\t390\t10\nr:c:\t390\t400\t410\n400\t0\t0.5\t0\n410\t0\t0\t1e300\n420\t0\t0\t0\nEOD\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("bfc.xml"),
        tiny_scene(r#"<emitter type="constant"/><shape type="rectangle"><bsdf type="fluorescent"><string name="filename" value="m.bfc"/></bsdf></shape>"#),
    )
    .unwrap();
    let r = assert_refused(&dir, &["render", "bfc.xml", "-o", "x.exr"], "1e30");
    assert!(
        r.stderr.contains("m.bfc:7:"),
        "located in the matrix: {}",
        r.stderr
    );
    // The largest value that works renders with no dropped sample.
    std::fs::write(
        dir.join("big.xml"),
        tiny_scene(r#"<emitter type="constant"><rgb name="radiance" value="1e30"/></emitter>"#),
    )
    .unwrap();
    let r = run_in(&dir, &["render", "big.xml", "-o", "big.exr"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert!(
        r.stderr.contains(" 0 NaN/Inf samples dropped") && !r.stderr.contains("warning"),
        "{}",
        r.stderr
    );
}

/// A BFC matrix of 1 × 2^20 columns is refused (every shading call walked its columns).
#[test]
fn a_huge_bfc_matrix_is_refused_at_its_size_line() {
    let dir = scratch("bfc-size");
    let cols = 1 << 20;
    std::fs::write(
        dir.join("wide.bfc"),
        format!("VEC_01\t1\nBFC-450 Matrix File\n;x\n400\t400\t10\t{cols}\t390\t0.0001\n"),
    )
    .unwrap();
    std::fs::write(
        dir.join("s.xml"),
        tiny_scene(r#"<emitter type="constant"/><shape type="rectangle"><bsdf type="fluorescent"><string name="filename" value="wide.bfc"/></bsdf></shape>"#),
    )
    .unwrap();
    let r = assert_refused(
        &dir,
        &["render", "s.xml", "-o", "x.exr"],
        "more than the 1024",
    );
    assert!(r.stderr.contains("wide.bfc:4:"), "{}", r.stderr);
}

#[test]
fn loaders_read_with_caps_and_locate_bad_text() {
    let dir = scratch("loaders");
    std::os::unix::fs::symlink("/dev/zero", dir.join("zero.xml")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", dir.join("zero.toml")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", dir.join("zero.agf")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", dir.join("zero.exr")).unwrap();
    std::fs::write(
        dir.join("s.xml"),
        tiny_scene(r#"<emitter type="constant"/>"#),
    )
    .unwrap();
    let r = assert_refused(&dir, &["info", "zero.xml"], "past the 256 MiB");
    assert!(r.cpu < Duration::from_secs(20), "{:?}", r.cpu);
    assert_refused(
        &dir,
        &["--materials", "zero.toml", "info", "s.xml"],
        "past the 256 MiB",
    );
    assert_refused(
        &dir,
        &["--glass-catalog", "zero.agf", "info", "s.xml"],
        "past the 256 MiB",
    );
    // compare reads the magic number only.
    let r = assert_refused(&dir, &["compare", "zero.exr", "zero.exr"], "not an OpenEXR");
    assert!(r.cpu < Duration::from_secs(2), "{:?}", r.cpu);
    // Invalid UTF-8 and UTF-16 are located at their line and column.
    std::fs::write(
        dir.join("u8.xml"),
        b"<scene version=\"3.0.0\">\n  <shape type=\"sph\xffere\"/>\n</scene>\n",
    )
    .unwrap();
    let r = assert_refused(&dir, &["info", "u8.xml"], "not valid UTF-8");
    assert!(r.stderr.starts_with("u8.xml:2:19:"), "{}", r.stderr);
    let mut u16 = vec![0xFF, 0xFE];
    for u in "<scene version=\"3.0.0\">\n<shape type=\""
        .encode_utf16()
        .chain([0xDC00])
        .chain("\"/></scene>".encode_utf16())
    {
        u16.extend(u.to_le_bytes());
    }
    std::fs::write(dir.join("u16.xml"), u16).unwrap();
    let r = assert_refused(&dir, &["info", "u16.xml"], "not valid UTF-16");
    assert!(r.stderr.starts_with("u16.xml:2:14:"), "{}", r.stderr);
    std::fs::write(
        dir.join("u8.pov"),
        b"camera { location <0, 0, -5> look_at 0 }\n// \xc3\x28\n",
    )
    .unwrap();
    let r = assert_refused(&dir, &["info", "u8.pov"], "not valid UTF-8");
    assert!(r.stderr.starts_with("u8.pov:2:4:"), "{}", r.stderr);
    // A valid UTF-16 scene loads, as Mitsuba's parser reads it.
    let good: Vec<u8> = [0xFE, 0xFF]
        .into_iter()
        .chain(
            tiny_scene(r#"<emitter type="constant"/>"#)
                .encode_utf16()
                .flat_map(|u| u.to_be_bytes()),
        )
        .collect();
    std::fs::write(dir.join("good16.xml"), good).unwrap();
    let r = run_in(&dir, &["info", "good16.xml"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
}

/// A serialized mesh that claims more than 1 GiB once inflated is a zlib bomb: refused
/// before anything is decompressed, saying so.
#[test]
fn a_serialized_zlib_bomb_is_reported_as_such() {
    use std::io::Write;
    let dir = scratch("zlib-bomb");
    let mut header = Vec::new();
    header.extend(0u32.to_le_bytes()); // flags: positions only, single precision
    header.extend(100_000_000u64.to_le_bytes()); // vertices: 1.2 GB
    header.extend(1u64.to_le_bytes()); // triangles
    let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
    z.write_all(&header).unwrap();
    let mut file = vec![0x1C, 0x04, 3, 0];
    file.extend(z.finish().unwrap());
    // Enough compressed bytes that DEFLATE's ratio alone would allow it.
    file.extend(std::iter::repeat_n(0x5Au8, 1_200_000));
    std::fs::write(dir.join("bomb.serialized"), file).unwrap();
    std::fs::write(
        dir.join("s.xml"),
        tiny_scene(r#"<emitter type="constant"/><shape type="serialized"><string name="filename" value="bomb.serialized"/></shape>"#),
    )
    .unwrap();
    let r = assert_refused(&dir, &["info", "s.xml"], "zlib bomb");
    assert!(r.cpu < Duration::from_secs(5), "{:?}", r.cpu);
}

/// 60,000 identical triangles and 20,000 identical spheres: the BVH build must not be
/// quadratic (225 s and 19.5 s before).
#[test]
fn coincident_primitives_build_fast() {
    let dir = scratch("coincident");
    let tris: String = (0..60_000)
        .map(|_| "v 0 0 0\nv 1 0 0\nv 0 1 0\n")
        .collect::<String>()
        + &(0..60_000)
            .map(|k| format!("f {} {} {}\n", 3 * k + 1, 3 * k + 2, 3 * k + 3))
            .collect::<String>();
    std::fs::write(dir.join("same.obj"), tris).unwrap();
    std::fs::write(
        dir.join("tris.xml"),
        tiny_scene(r#"<emitter type="constant"/><shape type="obj"><string name="filename" value="same.obj"/></shape>"#),
    )
    .unwrap();
    let spheres: String = (0..20_000).map(|_| "<shape type=\"sphere\"/>\n").collect();
    std::fs::write(
        dir.join("spheres.xml"),
        tiny_scene(&format!("<emitter type=\"constant\"/>{spheres}")),
    )
    .unwrap();
    for name in ["tris.xml", "spheres.xml"] {
        let r = run_in(&dir, &["info", name]);
        assert_eq!(r.code, Some(0), "{name}: {}", r.stderr);
        assert!(r.cpu < Duration::from_secs(15), "{name}: {:?}", r.cpu);
    }
}

/// Every subcommand that takes `--threads` bounds it; a panic would exit 1 ("internal"),
/// never 2, and never 101.
#[test]
fn threads_are_bounded_on_every_command() {
    let dir = workspace("threads");
    for cmd in [
        &["bench", "scene.xml", "--spp", "1", "--repeat", "1"][..],
        &["suite", "."][..],
    ] {
        let args = [cmd, &["--threads", "5000"]].concat();
        assert_refused(&dir, &args, "1 to 1024");
    }
}

mod properties {
    use proptest::prelude::*;
    use spektral::files::{Encodings, decode_text};
    use std::path::{Path, PathBuf};
    use std::sync::Arc;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        /// A byte that starts no UTF-8 character, anywhere in any text, is reported at
        /// its own line and column (counted in characters).
        #[test]
        fn an_invalid_byte_is_located(lines in prop::collection::vec("[a-zé✓ <>=\"]{0,12}", 1..8), at_line in 0usize..8, at_col in 0usize..13) {
            let at_line = at_line % lines.len();
            let line = &lines[at_line];
            let chars: Vec<char> = line.chars().collect();
            let at_col = at_col.min(chars.len());
            let mut bytes = Vec::new();
            for (k, l) in lines.iter().enumerate() {
                if k == at_line {
                    let prefix: String = chars[..at_col].iter().collect();
                    let rest: String = chars[at_col..].iter().collect();
                    bytes.extend(prefix.as_bytes());
                    bytes.push(0xFF);
                    bytes.extend(rest.as_bytes());
                } else {
                    bytes.extend(l.as_bytes());
                }
                bytes.push(b'\n');
            }
            let file = Arc::new(PathBuf::from("p.xml"));
            let e = decode_text(bytes, &file, "scene file", Encodings::Utf8OrUtf16).unwrap_err();
            let span = e.span.expect("located");
            prop_assert_eq!((span.line, span.col), (at_line as u32 + 1, at_col as u32 + 1));
        }

        /// Attributes repeated anywhere in a long list are found, and only then.
        #[test]
        fn repeated_attributes_are_found(names in prop::collection::vec(0u32..400, 1..300)) {
            let attrs: String = names.iter().map(|n| format!(" a{n}=\"\"")).collect();
            let text = format!("<scene version=\"3.0.0\"><shape type=\"sphere\"{attrs}/></scene>");
            let r = spektral::format::mitsuba::xml::parse_str(&text, Path::new("p.xml"), &[]);
            let mut sorted = names.clone();
            sorted.sort_unstable();
            sorted.dedup();
            let repeated = sorted.len() < names.len();
            match r {
                Err(e) => prop_assert_eq!(e.message.contains("is given twice"), repeated, "{}", e),
                Ok(_) => prop_assert!(!repeated),
            }
        }
    }
}

/// `compare --references --report DIR` writes its page and images as one transaction: a
/// report that cannot be written whole (here `index.html` is a folder) leaves every image
/// the folder held as it was; a report folder that is a file is refused before rendering.
#[test]
fn the_comparison_report_is_one_transaction() {
    let dir = scratch("report");
    let refs = dir.join("reference");
    std::fs::create_dir_all(refs.join("direct")).unwrap();
    std::fs::create_dir_all(dir.join("scenes/golden")).unwrap();
    std::fs::copy(
        "scenes/golden/direct.xml",
        dir.join("scenes/golden/direct.xml"),
    )
    .unwrap();
    for f in ["mean.exr", "var.exr"] {
        std::fs::copy(
            Path::new("reference/direct").join(f),
            refs.join("direct").join(f),
        )
        .unwrap();
    }
    let mut manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string("reference/manifest.json").unwrap()).unwrap();
    let only = manifest["scenes"]["direct"].clone();
    manifest["scenes"] = serde_json::json!({ "direct": only });
    std::fs::write(refs.join("manifest.json"), manifest.to_string()).unwrap();

    let report = dir.join("report");
    let compare = || {
        spektral()
            .args(["compare", "--spp", "4", "--references"])
            .arg(&refs)
            .arg("--report")
            .arg(&report)
            .output()
            .unwrap()
    };
    std::fs::create_dir_all(report.join("index.html")).unwrap();
    let old = report.join("direct-spektral.png");
    std::fs::write(&old, b"an earlier report's image").unwrap();
    let out = compare();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{err}");
    assert!(
        err.contains("index.html") && err.contains("folder"),
        "{err}"
    );
    assert_eq!(std::fs::read(&old).unwrap(), b"an earlier report's image");
    let names: Vec<_> = std::fs::read_dir(&report)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(names.len(), 2, "only what was there before: {names:?}");

    // With the folder in order the whole report is written.
    std::fs::remove_dir(report.join("index.html")).unwrap();
    let out = compare();
    assert!(
        report.join("index.html").is_file(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_ne!(std::fs::read(&old).unwrap(), b"an earlier report's image");

    // A report "folder" that is a file: refused at once, the file kept.
    let file = dir.join("report.txt");
    std::fs::write(&file, b"notes").unwrap();
    let mut cmd = spektral();
    cmd.args(["compare", "--references"])
        .arg(&refs)
        .arg("--report")
        .arg(&file);
    let r = run(cmd);
    assert_eq!(r.code, Some(2), "{}", r.stderr);
    assert!(r.stderr.contains("is a file"), "{}", r.stderr);
    assert!(r.cpu < Duration::from_secs(5), "refused before rendering");
    assert_eq!(std::fs::read(&file).unwrap(), b"notes");
}

/// The film budget counts every image an integrator keeps: `moment` keeps the image and its
/// second moments (two), `stokes` four; `info` reports the same number the budget checks.
#[test]
fn film_memory_counts_every_image_an_integrator_keeps() {
    let scene = |integrator: &str| {
        let xml = format!(
            r#"<scene version="3.0.0">{integrator}
                <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="256"/>
                <integer name="height" value="256"/></film></sensor></scene>"#
        );
        spektral::format::mitsuba::load_str(&xml, Path::new("m.xml"), &[]).unwrap()
    };
    let path = spektral::film_memory(&scene(r#"<integrator type="path"/>"#), 64, 16);
    let moment = spektral::film_memory(
        &scene(r#"<integrator type="moment"><integrator type="path"/></integrator>"#),
        64,
        16,
    );
    let stokes = spektral::film_memory(
        &scene(r#"<integrator type="stokes"><integrator type="path"/></integrator>"#),
        64,
        16,
    );
    // The statistics of a second image (the output rows are shared).
    assert!(moment > path * 3 / 2, "{moment} vs {path}");
    // Stokes keeps three more images (S1..S3) and twelve more channels than the film.
    assert!(stokes > moment, "{stokes} vs {moment}");
}
