//! Where a Mitsuba scene's `<include>`s, `<path>`s and plugin files are looked for, and the
//! `-D` parameters a scene never uses: what Mitsuba 3.9.1's `mi.load_file` did with each of
//! these layouts (run on 2026-12-25; the scenes are made here, each file's identity is the
//! number of primitives it holds, read back from `spektral info`).
//!
//! Mitsuba's rules, as observed: an `<include>` is looked for beside the file that names it,
//! then in the file resolver, which holds (front first) the folders of the included files
//! being read, the `<path>` folders, the scene's folder and the current folder; an included
//! file's folder and the `<path>`s inside it are dropped after it. A file a plugin reads (a
//! mesh, an image) is looked for in what the main scene leaves in the resolver: its
//! `<path>` folders, the scene's folder, the current folder — not beside the included file
//! that names it.

use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("file_resolver")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn scene(body: &str) -> String {
    format!("<scene version=\"3.0.0\">{body}</scene>")
}

/// `n` spheres: a file whose identity is its primitive count.
fn spheres(n: usize) -> String {
    scene(
        &(0..n)
            .map(|k| {
                format!(
                    "<shape type=\"sphere\"><point name=\"center\" x=\"{}\" y=\"0\" z=\"0\"/></shape>",
                    3 * k
                )
            })
            .collect::<String>(),
    )
}

/// An OBJ of `n` triangles.
fn obj(n: usize) -> String {
    format!("v 0 0 0\nv 1 0 0\nv 0 1 0\n{}", "f 1 2 3\n".repeat(n))
}

fn obj_shape() -> &'static str {
    "<shape type=\"obj\"><string name=\"filename\" value=\"m.obj\"/></shape>"
}

fn layout(name: &str, files: &[(&str, String)]) -> PathBuf {
    let dir = scratch(name);
    for (path, text) in files {
        let p = dir.join(path);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, text).unwrap();
    }
    dir
}

/// `spektral info root/scene.xml` run in `dir`: the primitive count, or the error text.
fn info(dir: &Path, args: &[&str]) -> Result<usize, String> {
    let o = Command::new(env!("CARGO_BIN_EXE_spektral"))
        .arg("info")
        .args(args)
        .arg("root/scene.xml")
        .current_dir(dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    if !o.status.success() {
        assert_eq!(o.status.code(), Some(2), "{stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        return Err(stderr);
    }
    let out = String::from_utf8_lossy(&o.stdout);
    let line = out
        .lines()
        .find(|l| l.starts_with("geometry"))
        .unwrap_or_else(|| panic!("no geometry line in {out}"));
    Ok(line.split_whitespace().nth(1).unwrap().parse().unwrap())
}

#[test]
fn includes_are_found_beside_their_file_then_in_the_resolver() {
    let inc = |f: &str| scene(&format!("<include filename=\"{f}\"/>"));
    let cases: Vec<(&str, Vec<(&str, String)>, usize)> = vec![
        // Beside the including file first, the scene's folder next.
        (
            "nested_both",
            vec![
                ("root/scene.xml", inc("sub/a.xml")),
                ("root/sub/a.xml", inc("b.xml")),
                ("root/sub/b.xml", spheres(1)),
                ("root/b.xml", spheres(2)),
            ],
            1,
        ),
        (
            "nested_scene_folder",
            vec![
                ("root/scene.xml", inc("sub/a.xml")),
                ("root/sub/a.xml", inc("b.xml")),
                ("root/b.xml", spheres(2)),
            ],
            2,
        ),
        // Three levels: the middle file's folder is still searched from the deepest one.
        (
            "middle_folder",
            vec![
                ("root/scene.xml", inc("sub/a.xml")),
                ("root/sub/a.xml", inc("deeper/g.xml")),
                ("root/sub/deeper/g.xml", inc("h.xml")),
                ("root/sub/h.xml", spheres(3)),
                ("root/h.xml", spheres(4)),
            ],
            3,
        ),
        // The current folder last: after the scene's folder.
        (
            "current_folder",
            vec![("root/scene.xml", inc("c.xml")), ("c.xml", spheres(5))],
            5,
        ),
        (
            "scene_folder_before_current",
            vec![
                ("root/scene.xml", inc("c.xml")),
                ("c.xml", spheres(5)),
                ("root/c.xml", spheres(6)),
            ],
            6,
        ),
        // A top-level <path>: after the scene file's own folder for includes.
        (
            "path_after_own_folder",
            vec![
                (
                    "root/scene.xml",
                    scene("<path value=\"lib\"/><include filename=\"e.xml\"/>"),
                ),
                ("root/lib/e.xml", spheres(7)),
                ("root/e.xml", spheres(8)),
            ],
            8,
        ),
        // A <path> relative to the current folder.
        (
            "path_in_current_folder",
            vec![
                (
                    "root/scene.xml",
                    scene("<path value=\"lib\"/><include filename=\"e.xml\"/>"),
                ),
                ("lib/e.xml", spheres(9)),
            ],
            9,
        ),
        // A <path> in an included file serves that file's includes.
        (
            "path_in_include",
            vec![
                ("root/scene.xml", inc("sub/a.xml")),
                (
                    "root/sub/a.xml",
                    scene("<path value=\"lib2\"/><include filename=\"f.xml\"/>"),
                ),
                ("root/sub/lib2/f.xml", spheres(10)),
            ],
            10,
        ),
    ];
    for (name, files, want) in cases {
        let dir = layout(name, &files);
        assert_eq!(info(&dir, &[]), Ok(want), "{name}");
    }
    // ... and is gone after it.
    let dir = layout(
        "path_scoped",
        &[
            (
                "root/scene.xml",
                scene("<include filename=\"sub/a.xml\"/><include filename=\"f.xml\"/>"),
            ),
            ("root/sub/a.xml", scene("<path value=\"lib2\"/>")),
            ("root/sub/lib2/f.xml", spheres(10)),
        ],
    );
    let err = info(&dir, &[]).unwrap_err();
    assert!(
        err.contains("root/scene.xml:1:") && err.contains("\"f.xml\" not found"),
        "{err}"
    );
}

#[test]
fn plugin_files_are_found_from_the_scene_folder_not_the_included_file() {
    let a = scene(obj_shape());
    let cases: Vec<(&str, Vec<(&str, String)>, usize)> = vec![
        (
            "obj_both",
            vec![
                ("root/scene.xml", scene("<include filename=\"sub/a.xml\"/>")),
                ("root/sub/a.xml", a.clone()),
                ("root/m.obj", obj(8)),
                ("root/sub/m.obj", obj(7)),
            ],
            8,
        ),
        // `../` from the scene's folder, not the included file's.
        (
            "obj_parent",
            vec![
                ("root/scene.xml", scene("<include filename=\"sub/a.xml\"/>")),
                (
                    "root/sub/a.xml",
                    scene(
                        "<shape type=\"obj\"><string name=\"filename\" value=\"../m.obj\"/></shape>",
                    ),
                ),
                ("root/m.obj", obj(4)),
                ("m.obj", obj(3)),
            ],
            3,
        ),
        // The scene's <path> folders before its own folder, wherever the <path> stands.
        (
            "path_after_shape",
            vec![
                (
                    "root/scene.xml",
                    scene(&format!("{}<path value=\"lib\"/>", obj_shape())),
                ),
                ("root/lib/m.obj", obj(9)),
                ("root/m.obj", obj(8)),
            ],
            9,
        ),
        (
            "current_folder",
            vec![("root/scene.xml", scene(obj_shape())), ("m.obj", obj(6))],
            6,
        ),
        (
            "scene_folder_before_current",
            vec![
                ("root/scene.xml", scene(obj_shape())),
                ("root/m.obj", obj(8)),
                ("m.obj", obj(6)),
            ],
            8,
        ),
    ];
    for (name, files, want) in cases {
        let dir = layout(name, &files);
        assert_eq!(info(&dir, &[]), Ok(want), "{name}");
    }
    // Beside the included file only: Mitsuba does not find it; the hint says where it is.
    let dir = layout(
        "obj_beside_include",
        &[
            ("root/scene.xml", scene("<include filename=\"sub/a.xml\"/>")),
            ("root/sub/a.xml", a),
            ("root/sub/m.obj", obj(7)),
        ],
    );
    let err = info(&dir, &[]).unwrap_err();
    assert!(
        err.contains("root/sub/a.xml:1:") && err.contains("mesh file \"m.obj\" not found"),
        "{err}"
    );
    assert!(err.contains("root/sub/m.obj exists"), "{err}");
    // A <path> inside an included file does not serve the plugins.
    let dir = layout(
        "path_in_include_for_mesh",
        &[
            ("root/scene.xml", scene("<include filename=\"sub/a.xml\"/>")),
            (
                "root/sub/a.xml",
                scene(&format!("<path value=\"meshes\"/>{}", obj_shape())),
            ),
            ("root/sub/meshes/m.obj", obj(5)),
        ],
    );
    assert!(info(&dir, &[]).unwrap_err().contains("not found"));
}

#[test]
fn a_parameter_the_scene_never_uses_is_refused_as_mitsuba_does() {
    let r = "<shape type=\"sphere\"><float name=\"radius\" value=\"$r\"/></shape>";
    let dir = layout(
        "unused",
        &[
            (
                "root/scene.xml",
                scene(&format!("<default name=\"r\" value=\"1\"/>{r}")),
            ),
            ("root/plain.xml", spheres(1)),
            (
                "root/only_default.xml",
                scene("<default name=\"r\" value=\"1\"/><shape type=\"sphere\"/>"),
            ),
            (
                "root/in_default.xml",
                scene("<default name=\"q\" value=\"$r\"/><shape type=\"sphere\"/>"),
            ),
            (
                "root/in_include.xml",
                scene("<include filename=\"inc.xml\"/>"),
            ),
            ("root/inc.xml", scene(r)),
        ],
    );
    let run = |file: &str, args: &[&str]| {
        let o = Command::new(env!("CARGO_BIN_EXE_spektral"))
            .arg("info")
            .args(args)
            .arg(format!("root/{file}"))
            .current_dir(&dir)
            .output()
            .unwrap();
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        )
    };
    assert_eq!(run("scene.xml", &["-D", "r=2"]).0, Some(0));
    // Used in an included file, or inside another <default>: used.
    assert_eq!(run("in_include.xml", &["-D", "r=2"]).0, Some(0));
    assert_eq!(run("in_default.xml", &["-D", "r=2"]).0, Some(0));
    for (file, args, names) in [
        ("scene.xml", vec!["-D", "r=2", "-D", "zzz=x"], "-D zzz=x"),
        (
            "plain.xml",
            vec!["-D", "a=1", "-D", "b=2"],
            "-D a=1, -D b=2",
        ),
        // A <default> of the same name is no use of it.
        ("only_default.xml", vec!["-D", "r=2"], "-D r=2"),
    ] {
        let (code, err) = run(file, &args);
        assert_eq!(code, Some(2), "{file}: {err}");
        assert!(err.contains(&format!("root/{file}:1:")), "{file}: {err}");
        assert!(
            err.contains("unused parameter") && err.contains(names),
            "{file}: {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
    }
}
