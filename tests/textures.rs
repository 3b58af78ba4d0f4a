//! Texture binding: what Mitsuba refuses is a located error here too, and bitmaps read the
//! way Mitsuba's `bitmap` does (checked against values Mitsuba 3.9.1 printed).

use std::path::{Path, PathBuf};

fn scene_file(name: &str, body: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("spektral-textures-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let golden = std::fs::canonicalize("scenes/golden/textures").unwrap();
    let text = format!(
        "<scene version=\"3.0.0\"><path value=\"{}\"/><shape type=\"sphere\">{body}</shape></scene>",
        golden.display()
    );
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn bind_error(path: &Path) -> String {
    let scene = spektral::load_scene(path, &[]).unwrap_or_else(|e| panic!("{e}"));
    match spektral::render::bind::bind(&scene) {
        Ok(_) => panic!("{}: binds, but should not", path.display()),
        Err(e) => e.to_string(),
    }
}

#[test]
fn what_mitsuba_refuses_is_an_error() {
    let cases = [
        (
            "normalmap_not_raw.xml",
            r#"<bsdf type="normalmap"><texture type="bitmap" name="normalmap"><string name="filename" value="normals.png"/></texture><bsdf type="diffuse"/></bsdf>"#,
            "a normal map must be read raw",
        ),
        (
            "opacity_rgb.xml",
            r#"<bsdf type="mask"><texture type="bitmap" name="opacity"><string name="filename" value="asym.png"/></texture><bsdf type="diffuse"/></bsdf>"#,
            "reads one number per texel",
        ),
        (
            "raw_rgb_reflectance.xml",
            r#"<bsdf type="diffuse"><texture type="bitmap" name="reflectance"><string name="filename" value="asym.png"/><boolean name="raw" value="true"/></texture></bsdf>"#,
            "a raw RGB bitmap cannot be read as a spectrum",
        ),
        (
            "rawconstant3_reflectance.xml",
            r#"<bsdf type="diffuse"><texture type="rawconstant" name="reflectance"><vector name="value" value="1, 2, 3"/></texture></bsdf>"#,
            "three-valued rawconstant",
        ),
    ];
    for (name, body, want) in cases {
        let e = bind_error(&scene_file(name, body));
        assert!(e.contains(want), "{name}: {e}");
        assert!(e.contains(name), "{name}: the error is not located: {e}");
    }
}

#[test]
fn grey_and_raw_bitmaps_bind_for_scalar_readings() {
    let p = scene_file(
        "ok.xml",
        r#"<bsdf type="mask"><texture type="bitmap" name="opacity"><string name="filename" value="opacity.png"/></texture>
           <bsdf type="bumpmap"><texture type="bitmap"><string name="filename" value="asym.png"/><boolean name="raw" value="true"/></texture>
           <bsdf type="diffuse"><texture type="bitmap" name="reflectance"><string name="filename" value="asym.png"/></texture></bsdf></bsdf></bsdf>"#,
    );
    let scene = spektral::load_scene(&p, &[]).unwrap();
    spektral::render::bind::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
}

fn ply_scene_file(name: &str, bsdf: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("spektral-textures-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mesh = std::fs::canonicalize("scenes/golden/meshes/attributes.ply").unwrap();
    let text = format!(
        "<scene version=\"3.0.0\"><shape type=\"ply\"><string name=\"filename\" value=\"{}\"/>{bsdf}</shape></scene>",
        mesh.display()
    );
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn mesh_attributes_that_cannot_be_read_are_errors() {
    let on_sphere = bind_error(&scene_file(
        "attr_on_sphere.xml",
        r#"<bsdf type="diffuse"><texture type="mesh_attribute" name="reflectance"><string name="name" value="vertex_color"/></texture></bsdf>"#,
    ));
    assert!(on_sphere.contains("has no mesh attributes"), "{on_sphere}");
    let cases = [
        (
            "attr_missing.xml",
            r#"<bsdf type="diffuse"><texture type="mesh_attribute" name="reflectance"><string name="name" value="vertex_nope"/></texture></bsdf>"#,
            "the mesh has no attribute \"vertex_nope\"",
        ),
        (
            "attr_three_as_weight.xml",
            r#"<bsdf type="blendbsdf"><texture type="mesh_attribute" name="weight"><string name="name" value="face_color"/></texture><bsdf type="diffuse"/><bsdf type="diffuse"/></bsdf>"#,
            "has 3 components, but a single number is read here",
        ),
    ];
    for (name, bsdf, want) in cases {
        let e = bind_error(&ply_scene_file(name, bsdf));
        assert!(e.contains(want), "{name}: {e}");
        assert!(e.contains(name), "{name}: the error is not located: {e}");
    }
    // A name that is neither vertex_ nor face_ is refused when the scene is read.
    let p = ply_scene_file(
        "attr_bad_name.xml",
        r#"<bsdf type="diffuse"><texture type="mesh_attribute" name="reflectance"><string name="name" value="color"/></texture></bsdf>"#,
    );
    let e = spektral::load_scene(&p, &[]).unwrap_err().to_string();
    assert!(
        e.contains("must start with \"vertex_\" or \"face_\""),
        "{e}"
    );
}

/// Emitters take any texture where Mitsuba takes one (a spot's texture, an area
/// radiance), and none where Mitsuba wants a value that does not vary in space (a point
/// light's intensity): a located error there.
#[test]
fn emitters_take_textures_where_mitsuba_does() {
    let dir = std::env::temp_dir().join(format!("spektral-textures-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("spot_checker.xml");
    std::fs::write(
        &p,
        r#"<scene version="3.0.0"><emitter type="spot"><texture type="checkerboard" name="texture"/></emitter><shape type="sphere"/></scene>"#,
    )
    .unwrap();
    let scene = spektral::load_scene(&p, &[]).unwrap();
    spektral::render::bind(&scene).unwrap();
    let p = dir.join("point_checker.xml");
    std::fs::write(
        &p,
        r#"<scene version="3.0.0"><emitter type="point"><texture type="checkerboard" name="intensity"/></emitter></scene>"#,
    )
    .unwrap();
    let e = spektral::load_scene(&p, &[]).unwrap_err().to_string();
    assert!(
        e.contains("\"intensity\" of emitter \"point\" takes no texture"),
        "{e}"
    );
    assert!(e.contains("point_checker.xml:1:"), "not located: {e}");
}
