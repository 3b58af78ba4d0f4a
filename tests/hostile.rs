//! Hostile inputs aimed at the constructs of POV functions, pigment functions, height-field
//! functions, image maps, fog, the POV language's strings and arrays, PFM environment maps
//! and outputs named like inputs: each is refused with one located diagnostic and a hint,
//! exit code 2, no file changed, in bounded CPU time (the child's, read with `wait4`).
//! Every case here once panicked, hung, ran out of memory or dropped every sample.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

#[path = "common/measured_run.rs"]
mod measured_run;
use measured_run::Run;

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("hostile")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs spektral in `dir` to its end and reaps it with `wait4` for its CPU time.
fn run_in(dir: &Path, args: &[&str]) -> Run {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_spektral"));
    cmd.current_dir(dir).args(args);
    measured_run::run(cmd)
}

/// Every file under `dir` with its bytes.
fn files(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .filter(|e| e.path().is_file())
        .map(|e| (e.path(), std::fs::read(e.path()).unwrap()))
        .collect();
    out.sort();
    out
}

/// Writes `file` with `text` in `dir` and runs `args` (the file's name stands for `{}`):
/// exit 2, one diagnostic located in `file` holding `needle` and a hint, no file of `dir`
/// changed or added, and at most `cpu` of CPU time.
fn refused(dir: &Path, file: &str, text: &[u8], args: &[&str], needle: &str, cpu: Duration) {
    std::fs::write(dir.join(file), text).unwrap();
    let args: Vec<&str> = args
        .iter()
        .map(|a| if *a == "{}" { file } else { a })
        .collect();
    let before = files(dir);
    let r = run_in(dir, &args);
    assert_eq!(r.code, Some(2), "{file}: {}", r.stderr);
    assert_eq!(
        r.stderr.matches("error:").count(),
        1,
        "{file}: {}",
        r.stderr
    );
    assert!(
        r.stderr.contains(needle),
        "{file}: expected '{needle}' in:\n{}",
        r.stderr
    );
    assert!(
        r.stderr.starts_with(&format!("{file}:")),
        "{file}: not located in the scene: {}",
        r.stderr
    );
    assert!(
        r.stderr.contains("\n  hint: "),
        "{file}: no hint: {}",
        r.stderr
    );
    assert!(r.cpu < cpu, "{file}: {:?} of CPU", r.cpu);
    assert!(files(dir) == before, "{file}: files changed");
}

const CAMERA: &str = "camera { location <0, 0, -5> look_at 0 }\nlight_source { <5, 5, -5> rgb 1 }\nsphere { 0, 1 pigment { rgb 1 } }\n";

fn pov(body: &str) -> Vec<u8> {
    format!("{CAMERA}{body}\n").into_bytes()
}

#[test]
fn pov_strings_stop_before_memory_does() {
    let dir = scratch("strings");
    let info = ["info", "{}"];
    let second = Duration::from_secs(10);
    // A string doubled in an endless loop (it once ran out of memory).
    let doubling = "#declare S = \"ab\";\n#while (1) #declare S = concat(S, S); #end";
    refused(
        &dir,
        "concat.pov",
        &pov(doubling),
        &info,
        "bytes long",
        second,
    );
    let plus = "#declare S = \"ab\";\n#while (1) #declare S = S + S; #end";
    refused(&dir, "plus.pov", &pov(plus), &info, "bytes long", second);
    // str() with a huge width or precision (it once panicked or asked for a petabyte).
    for (name, call) in [
        ("width.pov", "str(1, 1e15, 0)"),
        ("zeros.pov", "str(1, -1e15, 0)"),
        ("decimals.pov", "str(1, 0, 1e15)"),
        ("vstr.pov", "vstr(3, <1, 2, 3>, \",\", 0, 1e15)"),
    ] {
        let text = pov(&format!("#declare S = {call};"));
        refused(&dir, name, &text, &info, "decimals", second);
    }
}

#[test]
fn pov_arrays_are_read_without_copies() {
    let dir = scratch("arrays");
    // 20,000 reads of one element of a million-element array: each read once copied the
    // whole array (10¹⁰ element copies).
    let text = pov(
        "#declare A = array[1000000];\n#declare A[0] = 1;\n#declare I = 0;\n#while (I < 20000) #declare B = A[0]; #declare I = I + 1; #end\n#declare A[1] = 1;\n#declare C = A;\n#declare C[1] = 2;\n#if (A[1] != 1) sphere { written_through_a_copy } #end",
    );
    std::fs::write(dir.join("reads.pov"), text).unwrap();
    let r = run_in(&dir, &["info", "reads.pov"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert!(r.cpu < Duration::from_secs(20), "{:?}", r.cpu);
}

#[test]
fn pov_functions_and_pigments_that_double_are_refused_where_declared() {
    let dir = scratch("doubling");
    let info = ["info", "{}"];
    let fast = Duration::from_secs(10);
    // Each function calls the one before twice: 2⁴⁰ operations at every point (it once
    // rendered forever). Refused where it is used, located where it grew too costly.
    let mut f = String::from("#declare F0 = function { x }\n");
    for k in 1..=40 {
        f += &format!(
            "#declare F{k} = function {{ F{}(x, y, z) + F{}(y, z, x) }}\n",
            k - 1,
            k - 1
        );
    }
    f += "sphere { 0, 1 pigment { function { F40(x, y, z) } } }";
    refused(&dir, "calls.pov", &pov(&f), &info, "operations", fast);
    // Pigment functions, each of the one before: their evaluation nested past the render
    // threads' stacks.
    let mut chain = String::from("#declare G0 = function { pigment { checker rgb 1, rgb 0 } }\n");
    for k in 1..=3000 {
        chain += &format!(
            "#declare G{k} = function {{ pigment {{ function {{ G{}(x, y, z).red }} }} }}\n",
            k - 1
        );
    }
    chain += "sphere { 0, 1 pigment { function { G3000(x, y, z).red } } }";
    refused(&dir, "chain.pov", &pov(&chain), &info, "deep", fast);
    // Declared pigments and textures used twice in the next: 2⁴⁰ pigments (out of memory).
    let mut p = String::from("#declare P0 = pigment { checker rgb 1, rgb 0 }\n");
    for k in 1..=40 {
        p += &format!(
            "#declare P{k} = pigment {{ gradient x pigment_map {{ [0 P{}] [1 P{}] }} }}\n",
            k - 1,
            k - 1
        );
    }
    p += "sphere { 0, 1 pigment { P40 } }";
    refused(&dir, "pigments.pov", &pov(&p), &info, "pattern nodes", fast);
    let mut t = String::from("#declare T0 = texture { pigment { rgb 1 } }\n");
    for k in 1..=40 {
        t += &format!(
            "#declare T{k} = texture {{ checker texture {{ T{} }} texture {{ T{} scale 2 }} }}\n",
            k - 1,
            k - 1
        );
    }
    t += "sphere { 0, 1 texture { T40 } }";
    refused(&dir, "textures.pov", &pov(&t), &info, "pattern nodes", fast);
    // pigment_pattern of pigment_pattern, twenty thousand deep: a stack overflow.
    let mut pp = String::from("#declare Q0 = pigment { checker rgb 1, rgb 0 }\n");
    for k in 1..=20000 {
        pp += &format!(
            "#declare Q{k} = pigment {{ pigment_pattern {{ Q{} }} }}\n",
            k - 1
        );
    }
    pp += "sphere { 0, 1 pigment { Q20000 } }";
    refused(
        &dir,
        "nested.pov",
        &pov(&pp),
        &info,
        "deep",
        Duration::from_secs(30),
    );
}

#[test]
fn height_fields_are_bounded_before_their_mesh_is_built() {
    let dir = scratch("height-fields");
    // A 4001×4001 grey PNG (16 M pixels, a few KB compressed): 32 M triangles once built.
    let png = dir.join("big.png");
    image::GrayImage::from_pixel(4001, 4001, image::Luma([7]))
        .save(&png)
        .unwrap();
    refused(
        &dir,
        "image.pov",
        &pov("height_field { png \"big.png\" pigment { rgb 1 } }"),
        &[
            "render", "{}", "-o", "x.exr", "--width", "4", "--height", "4",
        ],
        "at most 16000000 pixels",
        Duration::from_secs(30),
    );
    // A function sampled on a grid whose work is past the budget.
    let mut f = String::from("#declare F0 = function { x * y }\n");
    for k in 1..=12 {
        f += &format!(
            "#declare F{k} = function {{ F{}(x, y, z) + F{}(y, x, z) }}\n",
            k - 1,
            k - 1
        );
    }
    f += "height_field { function 4000, 4000 { F12(x, y, z) } pigment { rgb 1 } }";
    refused(
        &dir,
        "work.pov",
        &pov(&f),
        &["info", "{}"],
        "operations",
        Duration::from_secs(10),
    );
}

/// A PFM environment map whose pixels are finite but too large for f32 once weighted: every
/// sample was dropped and the run still succeeded.
#[test]
fn a_huge_environment_map_is_a_located_error() {
    let dir = scratch("envmap");
    let mut pfm = b"PF\n4 4\n-1.0\n".to_vec();
    for _ in 0..48 {
        pfm.extend_from_slice(&3e38f32.to_le_bytes());
    }
    std::fs::write(dir.join("sky.pfm"), pfm).unwrap();
    let scene = r#"<scene version="3.0.0">
    <sensor type="perspective">
        <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film>
    </sensor>
    <shape type="sphere"/>
    <emitter type="envmap"><string name="filename" value="sky.pfm"/></emitter>
</scene>
"#;
    refused(
        &dir,
        "sky.xml",
        scene.as_bytes(),
        &["render", "{}", "-o", "x.exr"],
        "1e30",
        Duration::from_secs(10),
    );
}

/// An output that is an input under another name, a hard link: refused, the input intact.
#[test]
fn an_output_hard_linked_to_an_input_is_refused() {
    let dir = scratch("hard-link");
    let scene = "<scene version=\"3.0.0\"><shape type=\"sphere\"/></scene>\n";
    std::fs::write(dir.join("a.xml"), scene).unwrap();
    std::fs::hard_link(dir.join("a.xml"), dir.join("b.xml")).unwrap();
    let before = files(&dir);
    let r = run_in(&dir, &["convert", "a.xml", "-o", "b.xml"]);
    assert_eq!(r.code, Some(2), "{}", r.stderr);
    assert!(r.stderr.contains("would replace an input"), "{}", r.stderr);
    assert!(r.stderr.contains("\n  hint: "), "{}", r.stderr);
    assert!(files(&dir) == before);
}
