//! Mesh files (PLY, serialized), cylinder, shapegroup/instance, the orthographic and thin
//! lens sensors, stratified/multijitter samplers and the upgrade of pre-2.0 scenes.

mod common;

use spektral::format::mitsuba::load_file;
use spektral::geometry::{TriMesh, serialized};
use spektral::ir::{SamplerKind, SensorKind, ShapeKind};
use std::path::{Path, PathBuf};

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("spektral-shapes-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

const QUAD_OBJ: &str =
    "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n";

const QUAD_PLY: &str = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n\
property float z\nproperty float u\nproperty float v\nelement face 1\nproperty list uchar int vertex_indices\n\
end_header\n-1 -1 0 0 0\n1 -1 0 1 0\n1 1 0 1 1\n-1 1 0 0 1\n4 0 1 2 3\n";

fn quad_mesh() -> TriMesh {
    spektral::geometry::ply::parse_ply(QUAD_PLY.as_bytes()).unwrap()
}

fn scene_with(shape: &str) -> String {
    format!(
        r#"<scene version="3.0.0">
  <sensor type="perspective">
    <float name="fov" value="60"/>
    <transform name="to_world"><lookat origin="0, 0, 3" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="4"/></sampler>
    <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/></film>
  </sensor>
  <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
  {shape}
</scene>"#
    )
}

fn write_scene(dir: &Path, name: &str, xml: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, xml).unwrap();
    p
}

#[test]
fn ply_and_serialized_load_like_obj() {
    let dir = temp_dir("mesh");
    std::fs::write(dir.join("quad.obj"), QUAD_OBJ).unwrap();
    std::fs::write(dir.join("quad.ply"), QUAD_PLY).unwrap();
    let m = quad_mesh();
    std::fs::write(
        dir.join("quad.serialized"),
        serialized::write_serialized(&[&m, &m]),
    )
    .unwrap();
    let mut worlds = Vec::new();
    for shape in [
        r#"<shape type="obj"><string name="filename" value="quad.obj"/></shape>"#,
        r#"<shape type="ply"><string name="filename" value="quad.ply"/></shape>"#,
        r#"<shape type="serialized"><string name="filename" value="quad.serialized"/><integer name="shape_index" value="1"/></shape>"#,
    ] {
        let path = write_scene(&dir, "s.xml", &scene_with(shape));
        let scene = load_file(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
        let world = spektral::render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(world.triangle_count, 2, "{shape}");
        worlds.push(scene);
    }
    common::assert_same_image("ply vs obj", &worlds[0], &worlds[1], 64);
    common::assert_same_image("serialized vs obj", &worlds[0], &worlds[2], 64);
}

#[test]
fn malformed_mesh_files_are_located_errors() {
    let dir = temp_dir("bad");
    let bad = QUAD_PLY.replace("4 0 1 2 3", "4 0 1 2 7");
    std::fs::write(dir.join("bad.ply"), bad).unwrap();
    let huge = "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n\
                property float y\nproperty float z\nend_header\n";
    std::fs::write(dir.join("huge.ply"), huge).unwrap();
    std::fs::write(dir.join("junk.serialized"), b"\x1c\x04\x04\x00not zlib").unwrap();
    for (file, ty, want) in [
        (
            "bad.ply",
            "ply",
            "line 16: face 0 refers to vertex 7, but there are 4 vertices",
        ),
        ("huge.ply", "ply", "promises at least 12000000000000 bytes"),
        ("junk.serialized", "serialized", "zlib stream is corrupt"),
    ] {
        let shape =
            format!(r#"<shape type="{ty}"><string name="filename" value="{file}"/></shape>"#);
        let path = write_scene(&dir, "s.xml", &scene_with(&shape));
        let scene = load_file(&path, &[]).unwrap();
        let err = match spektral::render::bind(&scene) {
            Ok(_) => panic!("{file} should not load"),
            Err(e) => e.to_string(),
        };
        // The XML element's file:line:col, then what is wrong where in the mesh file.
        assert!(err.contains("s.xml:9:3"), "{err}");
        assert!(err.contains(want), "{err}");
    }
}

#[test]
fn ply_attributes_are_kept_as_mitsuba_names_them() {
    let text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n\
                property float r\nproperty float g\nproperty float b\nelement face 1\n\
                property list uchar int vertex_indices\nproperty float weight\nproperty float albedo_r\n\
                property float albedo_g\nproperty float albedo_b\nend_header\n\
                0 0 0 1 0 0\n1 0 0 0 1 0\n0 1 0 0 0 1\n3 0 1 2 0.5 0.1 0.2 0.3\n";
    let m = spektral::geometry::ply::parse_ply(text.as_bytes()).unwrap();
    let names: Vec<&str> = m.attributes.iter().map(|a| a.name.as_str()).collect();
    // `weight` has no postfix: Mitsuba ignores it (with a warning); `albedo_{r,g,b}` is a colour.
    assert_eq!(names, ["vertex_color", "face_albedo_color"]);
    assert_eq!(m.attributes[1].data, [0.1, 0.2, 0.3]);
}

#[test]
fn cylinder_shapegroup_and_instances() {
    let xml = scene_with(
        r#"<shape type="shapegroup" id="g">
    <shape type="cylinder"><point name="p0" value="0, 0, 0"/><point name="p1" value="0, 1, 0"/><float name="radius" value="0.25"/></shape>
    <shape type="sphere"><float name="radius" value="0.1"/></shape>
  </shape>
  <shape type="instance"><ref id="g"/><transform name="to_world"><translate x="-0.5"/></transform></shape>
  <shape type="instance"><ref id="g"/><transform name="to_world"><translate x="0.5"/></transform></shape>"#,
    );
    let scene = common::load_xml(&xml);
    // The group itself is only a definition; each instance brings both of its shapes.
    assert_eq!(scene.shapes.len(), 4);
    assert_eq!(scene.shapes[0].kind, ShapeKind::Cylinder);
    let c = scene.shapes[2].to_world;
    assert!((c.w_axis.x - 0.5).abs() < 1e-12);
    assert!((c.transform_vector3(glam::DVec3::Z) - glam::DVec3::Y).length() < 1e-12);
    let world = spektral::render::bind(&scene).unwrap();
    assert_eq!(world.accel.primitives().len(), 4);
    let nested = scene_with(
        r#"<shape type="shapegroup" id="g"><shape type="sphere"/></shape>
  <shape type="shapegroup" id="h"><shape type="instance"><ref id="g"/></shape></shape>"#,
    );
    let e = spektral::format::mitsuba::load_str(&nested, Path::new("n.xml"), &[]).unwrap_err();
    assert!(e.to_string().contains("nested instancing"), "{e}");
}

#[test]
fn samplers_round_their_sample_count_like_mitsuba() {
    // Mitsuba 3.9.1's sample_count() after loading, for these requests.
    let cases = [
        (
            "stratified",
            [
                (1, 1),
                (2, 4),
                (5, 9),
                (10, 16),
                (17, 25),
                (26, 36),
                (127, 144),
            ],
        ),
        (
            "multijitter",
            [
                (1, 1),
                (3, 3),
                (5, 6),
                (7, 8),
                (10, 12),
                (26, 30),
                (127, 132),
            ],
        ),
        (
            "orthogonal",
            [
                (1, 4),
                (5, 9),
                (10, 25),
                (32, 49),
                (64, 121),
                (128, 169),
                (1000, 1369),
            ],
        ),
        (
            "ldsampler",
            [
                (1, 4),
                (5, 16),
                (16, 16),
                (17, 64),
                (100, 256),
                (256, 256),
                (1000, 1024),
            ],
        ),
    ];
    for (ty, pairs) in cases {
        for (n, want) in pairs {
            let xml = format!(
                r#"<scene version="3.0.0"><sensor type="perspective"><sampler type="{ty}"><integer name="sample_count" value="{n}"/><integer name="seed" value="3"/></sampler></sensor></scene>"#
            );
            let s = common::load_xml(&xml);
            assert_eq!(s.sensor.sampler.sample_count, want, "{ty} {n}");
            assert_eq!(s.sensor.sampler.seed, 3);
            let kind_ok = match ty {
                "stratified" => matches!(
                    s.sensor.sampler.kind,
                    SamplerKind::Stratified { jitter: true }
                ),
                "orthogonal" => matches!(
                    s.sensor.sampler.kind,
                    SamplerKind::Orthogonal { jitter: true }
                ),
                "ldsampler" => s.sensor.sampler.kind == SamplerKind::LowDiscrepancy,
                _ => matches!(
                    s.sensor.sampler.kind,
                    SamplerKind::MultiJitter { jitter: true }
                ),
            };
            assert!(kind_ok, "{ty}: {:?}", s.sensor.sampler.kind);
        }
    }
}

#[test]
fn old_scenes_get_snake_case_names() {
    let body = |version: &str, names: [&str; 5]| {
        format!(
            r#"<scene version="{version}">
  <integrator type="path"><integer name="{}" value="3"/></integrator>
  <sensor type="perspective"><float name="fov" value="40"/><string name="{}" value="y"/>
    <sampler type="independent"><integer name="{}" value="7"/></sampler></sensor>
  <shape type="sphere"><bsdf type="dielectric"><float name="{}" value="1.7"/><string name="{}" value="air"/></bsdf></shape>
</scene>"#,
            names[0], names[1], names[2], names[3], names[4]
        )
    };
    let old = common::load_xml(&body(
        "0.6.0",
        ["maxDepth", "fovAxis", "sampleCount", "intIOR", "extIOR"],
    ));
    let new = common::load_xml(&body(
        "3.0.0",
        [
            "max_depth",
            "fov_axis",
            "sample_count",
            "int_ior",
            "ext_ior",
        ],
    ));
    assert_eq!(format!("{:?}", old.shapes), format!("{:?}", new.shapes));
    assert_eq!(old.integrator, new.integrator);
    assert_eq!(old.sensor.sampler, new.sensor.sampler);
    assert_eq!(old.sensor.kind, new.sensor.kind);
    // From 2.0 on, names are taken as written (Mitsuba: "fooBar" stays unreferenced).
    let e = spektral::format::mitsuba::load_str(
        &body(
            "2.0.0",
            ["maxDepth", "fov_axis", "sample_count", "int_ior", "ext_ior"],
        ),
        Path::new("v2.xml"),
        &[],
    )
    .unwrap_err();
    assert!(e.to_string().contains("maxDepth"), "{e}");
    use spektral::format::mitsuba::xml::camel_to_snake;
    for (a, b) in [
        ("intIOR", "int_ior"),
        ("toWorld", "to_world"),
        ("fooBAR2Baz", "foo_bar2Baz"),
        ("fooBARbaz", "foo_barbaz"),
        ("ABCdef", "ABCdef"),
        ("ior2Name", "ior2Name"),
        ("x_Yz", "x_Yz"),
    ] {
        assert_eq!(camel_to_snake(a), b);
    }
}

#[test]
fn orthographic_and_thinlens_lower_and_bind() {
    let xml = r#"<scene version="3.0.0">
  <sensor type="orthographic">
    <transform name="to_world"><scale x="2" y="2"/><lookat origin="0, 0, 3" target="0, 0, 0" up="0, 1, 0"/></transform>
    <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="8"/></film>
  </sensor>
  <shape type="rectangle"><transform name="to_world"><translate x="-1"/></transform>
    <emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>
</scene>"#;
    let scene = common::load_xml(xml);
    assert_eq!(scene.sensor.kind, SensorKind::Orthographic);
    // The view spans x ∈ [-2, 2]: the emitter covers the half of the image at world x < 0,
    // the left half (camera +x, the image's left, is world −x when looking down −z).
    let (_, r) = common::render_scene(&scene, 4, 1);
    let (_, rgb) = r.image.develop(spektral::ir::PixelFormat::Rgb);
    let at = |x: usize, y: usize| rgb[y * 16 + x][1];
    assert!(
        at(3, 4) > 0.5 && at(12, 4) == 0.0,
        "{} {}",
        at(3, 4),
        at(12, 4)
    );

    let thin = r#"<scene version="3.0.0"><sensor type="thinlens"><float name="fov" value="45"/>
      <float name="aperture_radius" value="0.2"/><float name="focus_distance" value="4"/></sensor></scene>"#;
    let s = common::load_xml(thin);
    let SensorKind::ThinLens {
        aperture_radius,
        focus_distance,
        ..
    } = s.sensor.kind
    else {
        panic!("{:?}", s.sensor.kind)
    };
    assert_eq!((aperture_radius, focus_distance), (0.2, 4.0));
    let no_aperture = r#"<scene version="3.0.0"><sensor type="thinlens"/></scene>"#;
    let e = spektral::format::mitsuba::load_str(no_aperture, Path::new("t.xml"), &[]).unwrap_err();
    assert!(e.to_string().contains("aperture_radius"), "{e}");
}

/// Mirroring to_worlds as Mitsuba 3.9.1 renders them (probed with its Python bindings:
/// `si.n` and `si.sh_frame.n` of a ray cast at each shape). A quad facing the camera, one-sided
/// diffuse of albedo ½ under a constant environment of 1: it reads ½ where Mitsuba's shading
/// normal faces the camera and 0 where it faces away. Given vertex normals go through the
/// inverse transpose (mirroring x keeps +z, mirroring z turns it); normals Mitsuba computes
/// on load and face normals follow the world-space winding, which a mirror turns over; a
/// mirrored sphere points inward.
#[test]
fn mirroring_to_worlds_shade_as_in_mitsuba() {
    let dir = temp_dir("mirror");
    let quad_vn =
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n";
    std::fs::write(dir.join("quad_vn.obj"), quad_vn).unwrap();
    std::fs::write(dir.join("quad.obj"), QUAD_OBJ).unwrap();
    let shape = |file: &str, scale: &str, extra: &str| {
        format!(
            r#"<shape type="obj"><string name="filename" value="{file}"/>{extra}
  <transform name="to_world"><scale {scale}/></transform>
  <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>"#
        )
    };
    let cases = [
        ("unmirrored", shape("quad_vn.obj", r#"value="10""#, ""), 0.5),
        ("x mirrored, file normals", shape("quad_vn.obj", r#"x="-10" y="10" z="10""#, ""), 0.5),
        ("z mirrored, file normals", shape("quad_vn.obj", r#"x="10" y="10" z="-10""#, ""), 0.0),
        ("point mirrored, file normals", shape("quad_vn.obj", r#"value="-10""#, ""), 0.0),
        (
            "point mirrored, flip_normals",
            shape("quad_vn.obj", r#"value="-10""#, r#"<boolean name="flip_normals" value="true"/>"#),
            0.5,
        ),
        ("x mirrored, computed normals", shape("quad.obj", r#"x="-10" y="10" z="10""#, ""), 0.0),
        (
            "x mirrored, face normals",
            shape("quad_vn.obj", r#"x="-10" y="10" z="10""#, r#"<boolean name="face_normals" value="true"/>"#),
            0.0,
        ),
        (
            "mirrored sphere",
            r#"<shape type="sphere"><transform name="to_world"><scale x="-1" y="1" z="1"/></transform>
  <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>"#
                .to_string(),
            -1.0,
        ),
        (
            "mirrored disk (normal by the inverse transpose)",
            r#"<shape type="disk"><transform name="to_world"><scale x="-20" y="20" z="1"/></transform>
  <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>"#
                .to_string(),
            0.5,
        ),
        (
            "mirrored rectangle",
            r#"<shape type="rectangle"><transform name="to_world"><scale x="10" y="-10" z="1"/></transform>
  <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>"#
                .to_string(),
            0.5,
        ),
    ];
    for (name, shape, expected) in cases {
        let path = write_scene(&dir, "m.xml", &scene_with(&shape));
        let scene = load_file(&path, &[]).unwrap_or_else(|e| panic!("{name}: {e}"));
        let (_, r) = common::render_scene(&scene, 64, 5);
        assert_eq!(r.stats.nonfinite, 0, "{name}");
        if expected > 0.0 {
            common::assert_matches_constant(name, &r.image, [expected; 3]);
        } else {
            // Black where the surface is (the sphere: its silhouette; the environment
            // around it is 1), as Mitsuba's one-sided diffuse gives from behind.
            let m = common::image_mean_rgb(&r.image);
            let limit = if expected < 0.0 { 0.75 } else { 1e-6 };
            for (c, (mean, _)) in m.iter().enumerate() {
                assert!(*mean <= limit, "{name}: channel {c} mean {mean}");
            }
            if expected < 0.0 {
                // The sphere's centre pixel is black (its inside-facing normal).
                let (planes, _) = common::rgb_planes(&r.image);
                let w = 16;
                let centre = (8 * w + 8) * 3;
                assert!(planes[centre] < 1e-6, "{name}: centre {}", planes[centre]);
            }
        }
    }
}

/// sdfgrid: bad properties and bad `.vol` files are located errors; `info` lists the shape;
/// the grid is read once for all instances of a group.
#[test]
fn sdfgrid_errors_are_located_and_info_lists_it() {
    use spektral::geometry::sdfgrid::{SdfGrid, write_vol};
    let dir = temp_dir("sdfgrid");
    let g = SdfGrid::from_fn([6, 6, 6], |p| (p - glam::DVec3::splat(0.5)).length() - 0.3);
    std::fs::write(dir.join("ball.vol"), write_vol(&g)).unwrap();
    let mut truncated = write_vol(&g);
    truncated.truncate(100);
    std::fs::write(dir.join("short.vol"), truncated).unwrap();
    let empty = SdfGrid::from_fn([3, 3, 3], |_| 1.0);
    std::fs::write(dir.join("empty.vol"), write_vol(&empty)).unwrap();
    let sdf = |file: &str, extra: &str| {
        format!(r#"<shape type="sdfgrid"><string name="filename" value="{file}"/>{extra}</shape>"#)
    };
    let fails = |shape: String, what: &str| {
        let path = write_scene(&dir, "e.xml", &scene_with(&shape));
        let err = load_file(&path, &[])
            .and_then(|s| spektral::render::bind(&s).map(|_| ()))
            .expect_err(what)
            .to_string();
        assert!(err.contains(what), "{err}");
        assert!(err.contains("e.xml:"), "not located: {err}");
    };
    fails(
        sdf("ball.vol", r#"<boolean name="flip_normals" value="true"/>"#),
        "no flip_normals",
    );
    fails(
        sdf("ball.vol", r#"<string name="normals" value="phong"/>"#),
        "sdfgrid normals \"phong\"",
    );
    fails(
        sdf("ball.vol", r#"<emitter type="area"/>"#),
        "cannot carry an area emitter",
    );
    fails(sdf("missing.vol", ""), "not found");
    fails(sdf("short.vol", ""), "takes 912 bytes, the file has 100");
    fails(
        sdf("empty.vol", ""),
        "no voxel of the SDF grid changes sign",
    );

    let group = format!(
        r#"<shape type="shapegroup" id="g">{}</shape>
  <shape type="instance"><ref id="g"/></shape>
  <shape type="instance"><ref id="g"/><transform name="to_world"><translate x="2"/></transform></shape>"#,
        sdf("ball.vol", r#"<string name="normals" value="analytic"/>"#)
    );
    let path = write_scene(&dir, "ok.xml", &scene_with(&group));
    let scene = load_file(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
    assert!(matches!(
        scene.shapes[0].kind,
        ShapeKind::SdfGrid { smooth: false, .. }
    ));
    let world = spektral::render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
    let info = spektral::info::describe(&scene, &world);
    assert!(info.contains("sdfgrid"), "{info}");
    let voxels = g.occupied_voxels().len();
    assert_eq!(world.accel.primitives().len(), 2 * voxels);
}

/// The golden grid against Mitsuba 3.9.1 ray for ray (tests/corpus/sdfgrid-rays.json, made
/// by tools/sdfgrid_rays.py): the same rays hit and miss, at the same distance, with the
/// same geometric and shading normals, smooth and analytic, also on the sphere that the
/// grid boundary cuts open.
#[test]
fn sdfgrid_hits_match_mitsuba_ray_for_ray() {
    use spektral::geometry::Ray;
    use spektral::geometry::sdfgrid::{SdfShape, SdfVoxel, load_vol};
    use std::sync::Arc;
    let data: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string("tests/corpus/sdfgrid-rays.json").unwrap())
            .unwrap();
    let grid = Arc::new(load_vol(Path::new(data["vol"].as_str().unwrap())).unwrap());
    let v3 = |v: &serde_json::Value| {
        let a: Vec<f32> = v
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap() as f32)
            .collect();
        glam::Vec3::new(a[0], a[1], a[2])
    };
    let (mut hits, mut worst_t, mut worst_n, mut worst_ns) = (0, 0f32, 0f32, 0f32);
    for smooth in [true, false] {
        let sdf = Arc::new(SdfShape::new(
            grid.clone(),
            glam::DAffine3::IDENTITY,
            smooth,
            0,
        ));
        let voxels: Vec<SdfVoxel> = grid
            .occupied_voxels()
            .into_iter()
            .map(|corner| SdfVoxel {
                sdf: sdf.clone(),
                corner,
            })
            .collect();
        let mode = if smooth { "smooth" } else { "analytic" };
        for r in data["rays"].as_array().unwrap() {
            if r["normals"] != mode {
                continue;
            }
            let ray = Ray::new(v3(&r["o"]), v3(&r["d"]), f32::INFINITY);
            let ours = voxels
                .iter()
                .map(|v| (v.intersect(&ray), v))
                .filter(|(t, _)| t.is_finite())
                .min_by(|a, b| a.0.total_cmp(&b.0));
            match (ours, r.get("t")) {
                (None, None) => {}
                (Some((t, v)), Some(tm)) => {
                    let h = v.surface_hit(&ray, t);
                    hits += 1;
                    worst_t = worst_t.max((t - tm.as_f64().unwrap() as f32).abs());
                    worst_n = worst_n.max(1.0 - h.ng.dot(v3(&r["n"])));
                    worst_ns = worst_ns.max(1.0 - h.frame.n.dot(v3(&r["ns"])));
                }
                (a, b) => panic!(
                    "{mode}: spektral {:?}, Mitsuba {b:?} for {r}",
                    a.map(|x| x.0)
                ),
            }
        }
    }
    eprintln!(
        "{hits} hits; worst |Δt| {worst_t}, 1 − cos: geometric {worst_n}, shading {worst_ns}"
    );
    assert!(hits > 300);
    assert!(worst_t < 1e-4, "|Δt| {worst_t}");
    assert!(worst_n < 1e-5 && worst_ns < 1e-5, "{worst_n} {worst_ns}");
}

/// The conductor RGB clamping note comes once per value, however many materials use it.
#[test]
fn conductor_rgb_clamp_noted_once_per_value() {
    let shape = |eta: &str| {
        format!(
            "<shape type=\"sphere\"><bsdf type=\"conductor\"><rgb name=\"eta\" value=\"{eta}\"/><rgb name=\"k\" value=\"3.9, 2.4, 2.1\"/></bsdf></shape>"
        )
    };
    let xml = format!(
        "<scene version=\"3.0.0\">{}{}{}</scene>",
        shape("0.2, 0.9, 1.1"),
        shape("0.2, 0.9, 1.1"),
        shape("0.2, 0.9, 1.1")
    );
    let scene =
        spektral::format::mitsuba::load_str(&xml, std::path::Path::new("clamp.xml"), &[]).unwrap();
    let world = spektral::render::bind(&scene).unwrap();
    let clamped: Vec<_> = world
        .notes
        .iter()
        .filter(|n| n.contains("clamped"))
        .collect();
    // One for the shared η, one for the shared k.
    assert_eq!(clamped.len(), 2, "{clamped:#?}");
}

/// The `aov` integrator: the shape index counts the scene's shapes from 1 in file order (as
/// Mitsuba 3.9.1's JIT variants number them; its scalar variants number them in whatever
/// order they were built, so the golden scene leaves this AOV out), the triangle index
/// counts in the mesh, 0 where the ray meets nothing; and the film's image is the first
/// nested integrator's, sample for sample the image it renders on its own.
#[test]
fn aov_indices_count_shapes_from_one_and_film_is_the_nested_image() {
    let shapes = r#"
  <shape type="sphere"><point name="center" x="-1.2" y="0" z="0"/><float name="radius" value="0.5"/></shape>
  <shape type="cube"><transform name="to_world"><scale value="0.5"/><translate x="1.2"/></transform></shape>"#;
    let aov = scene_with(shapes).replace(
        "<sensor",
        r#"<integrator type="aov"><string name="aovs" value="si:shape_index, pi:prim_index"/>
             <integrator type="path" name="pt"/></integrator><sensor"#,
    );
    let aov = aov.replace("</film>", r#"<rfilter type="box"/></film>"#);
    let plain = aov.replace(
        "<string name=\"aovs\" value=\"si:shape_index, pi:prim_index\"/>",
        "",
    );
    let plain = plain.replace(
        r#"<integrator type="aov">
             <integrator type="path" name="pt"/></integrator>"#,
        r#"<integrator type="path"/>"#,
    );
    assert!(!plain.contains("aov"), "{plain}");
    let (_, r) = common::render_scene(&common::load_xml(&aov), 4, 7);
    let (_, p) = common::render_scene(&common::load_xml(&plain), 4, 7);
    let (names, rows) = r.develop(spektral::ir::PixelFormat::Rgb);
    assert_eq!(
        names,
        [
            "R", "G", "B", "pt.R", "pt.G", "pt.B", "pt.A", "si.I", "pi.I"
        ]
    );
    let (_, plain_rows) = p.develop(spektral::ir::PixelFormat::Rgb);
    for (a, b) in rows.iter().zip(&plain_rows) {
        assert_eq!(
            &a[..3],
            &b[..3],
            "the film is the nested path tracer's image"
        );
        assert_eq!(&a[..3], &a[3..6], "pt.R/G/B repeat the film's");
    }
    // Pixel centres: row 8 of 16 crosses both shapes.
    let at = |x: usize| &rows[8 * 16 + x];
    let (left, centre, right) = (at(3), at(8), at(12));
    // The camera looks down −z from +z, so world +x is on the image's right.
    assert_eq!(left[7], 1.0, "sphere, the first shape: {left:?}");
    assert_eq!(right[7], 2.0, "cube, the second shape: {right:?}");
    assert_eq!(centre[7], 0.0, "nothing between them: {centre:?}");
    assert_eq!(left[8], 0.0, "a sphere has one primitive");
    assert!(
        right[8] == right[8].round() && (0.0..12.0).contains(&right[8]),
        "a cube triangle: {right:?}"
    );
}

/// linearcurve and bsplinecurve: bad properties and bad curve files are located errors (a
/// file's errors at its own line and column); `info` lists the shapes; a shape's to_world
/// moves the points but keeps the radii (as Mitsuba), an instance's uniform scale scales
/// them; an instance that scales unevenly is refused.
#[test]
fn curve_errors_are_located_and_to_world_keeps_radii() {
    use spektral::geometry::Ray;
    let dir = temp_dir("curves");
    std::fs::write(dir.join("two.txt"), "0 0 0 0.5\n2 0 0 0.5\n").unwrap();
    std::fs::write(
        dir.join("four.txt"),
        "0 0 0 0.2\n1 0 0 0.2\n2 0 0 0.2\n3 0 0 0.2\n",
    )
    .unwrap();
    std::fs::write(dir.join("bad.txt"), "0 0 0 0.5\n1 oops 0 0.5\n").unwrap();
    std::fs::write(dir.join("nan.txt"), "0 0 0 0.5\n1 0 NaN 0.5\n").unwrap();
    std::fs::write(dir.join("one.txt"), "0 0 0 0.5\n\n1 0 0 1\n2 0 0 1\n").unwrap();
    let curve = |ty: &str, file: &str, extra: &str| {
        format!(r#"<shape type="{ty}"><string name="filename" value="{file}"/>{extra}</shape>"#)
    };
    let fails = |shape: String, what: &str, at: &str| {
        let path = write_scene(&dir, "e.xml", &scene_with(&shape));
        let err = load_file(&path, &[])
            .and_then(|s| spektral::render::bind(&s).map(|_| ()))
            .expect_err(what)
            .to_string();
        assert!(err.contains(what), "{err}");
        assert!(err.contains(at), "not located at {at}: {err}");
    };
    fails(
        curve("linearcurve", "missing.txt", ""),
        "not found",
        "e.xml:",
    );
    fails(
        curve("linearcurve", "bad.txt", ""),
        "expected a number (y",
        "bad.txt:2:3",
    );
    fails(
        curve("bsplinecurve", "nan.txt", ""),
        "z of the control point is NaN",
        "nan.txt:2:5",
    );
    fails(
        curve("linearcurve", "one.txt", ""),
        "needs at least 2",
        "one.txt:1:1",
    );
    fails(
        curve("bsplinecurve", "two.txt", ""),
        "needs at least 4",
        "two.txt:1:1",
    );
    fails(
        curve(
            "linearcurve",
            "two.txt",
            r#"<boolean name="flip_normals" value="true"/>"#,
        ),
        "no flip_normals",
        "e.xml:",
    );
    fails(
        curve("bsplinecurve", "four.txt", r#"<emitter type="area"/>"#),
        "cannot carry an area emitter",
        "e.xml:",
    );
    fails(
        r#"<shape type="linearcurve"/>"#.to_string(),
        "needs a filename",
        "e.xml:",
    );
    let uneven = format!(
        r#"<shape type="shapegroup" id="g">{}</shape>
  <shape type="instance"><ref id="g"/><transform name="to_world"><scale x="2"/></transform></shape>"#,
        curve("linearcurve", "two.txt", "")
    );
    fails(uneven, "scales it unevenly", "e.xml:");

    // The camera stands at (0, 0, 3): bind recentres the world there.
    let hit_t = |shapes: &str, o: glam::Vec3| {
        let path = write_scene(&dir, "ok.xml", &scene_with(shapes));
        let scene = load_file(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
        let world = spektral::render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
        let ray = Ray::new(
            o - glam::Vec3::new(0.0, 0.0, 3.0),
            glam::Vec3::Y,
            f32::INFINITY,
        );
        (
            world.accel.intersect(&ray).map(|h| h.t),
            spektral::info::describe(&scene, &world),
        )
    };
    let scaled = curve(
        "linearcurve",
        "two.txt",
        r#"<transform name="to_world"><scale value="2"/></transform>"#,
    );
    let (t, info) = hit_t(&scaled, glam::Vec3::new(2.0, -5.0, 0.0));
    assert!(
        (t.unwrap() - 4.5).abs() < 1e-4,
        "{t:?}: the radius must stay 0.5"
    );
    assert!(info.contains("1 linearcurve"), "{info}");
    let instanced = format!(
        r#"<shape type="shapegroup" id="g">{}</shape>
  <shape type="instance"><ref id="g"/><transform name="to_world"><scale value="2"/></transform></shape>"#,
        curve("linearcurve", "two.txt", "")
    );
    let (t, _) = hit_t(&instanced, glam::Vec3::new(2.0, -5.0, 0.0));
    assert!(
        (t.unwrap() - 4.0).abs() < 1e-4,
        "{t:?}: the instance scales the radius to 1"
    );
    // A point light nested in a curve lights the scene on its own (as in any shape).
    let (_, info) = hit_t(
        &curve(
            "linearcurve",
            "two.txt",
            r#"<emitter type="point"><point name="position" value="0, 3, 0"/></emitter>"#,
        ),
        glam::Vec3::ZERO,
    );
    assert!(info.contains("1 point"), "{info}");
    let (t, info) = hit_t(
        &curve("bsplinecurve", "four.txt", ""),
        glam::Vec3::new(1.5, -5.0, 0.0),
    );
    assert!((t.unwrap() - 4.8).abs() < 1e-4, "{t:?}");
    assert!(info.contains("1 bsplinecurve"), "{info}");
}

/// Mitsuba's `ellipsoids`: a ray from outside meets the near side at the scaled and
/// turned semi-axes, a ray from inside passes through (back faces culled); bad tables and
/// properties are located errors (in the scene, or in the table's file).
#[test]
fn ellipsoids_are_met_from_outside_and_bad_tables_are_located() {
    use spektral::geometry::Ray;
    let dir = temp_dir("ellipsoids");
    let names = "x y z nx ny nz scale_0 scale_1 scale_2 rot_0 rot_1 rot_2 rot_3";
    let table = |rows: &str, names: &str| {
        let mut h = "ply\nformat ascii 1.0\nelement vertex ".to_string();
        h += &format!("{}\n", rows.lines().count());
        for n in names.split(' ') {
            h += &format!("property float {n}\n");
        }
        h + "end_header\n" + rows
    };
    // Semi-axes exp(ln 0.5) = 0.5 (x), 0.25 (y), 0.1 (z), drawn at extent 2, turned 90°
    // about z (x onto y): a ray along −y from y = 5 meets it at y = 1.
    let h = std::f32::consts::FRAC_1_SQRT_2;
    let row = format!(
        "0 0 0 0 0 0 {} {} {} {h} 0 0 {h}\n",
        0.5f32.ln(),
        0.25f32.ln(),
        0.1f32.ln()
    );
    std::fs::write(dir.join("one.ply"), table(&row, names)).unwrap();
    std::fs::write(
        dir.join("nan.ply"),
        table("0 0 nan 0 0 0 0 0 0 1 0 0 0\n", names),
    )
    .unwrap();
    std::fs::write(dir.join("short.ply"), table("0 0 0\n", "x y z")).unwrap();
    let shape = |file: &str, extra: &str| {
        format!(
            r#"<shape type="ellipsoids"><string name="filename" value="{file}"/><float name="extent" value="2"/>{extra}</shape>"#
        )
    };
    let path = write_scene(&dir, "ok.xml", &scene_with(&shape("one.ply", "")));
    let scene = load_file(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
    let world = spektral::render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
    // bind recentres the world on the camera at (0, 0, 3).
    let camera = glam::Vec3::new(0.0, 0.0, 3.0);
    let t = |o: glam::Vec3, d: glam::Vec3| {
        world
            .accel
            .intersect(&Ray::new(o - camera, d, f32::INFINITY))
            .map(|h| h.t)
    };
    let down = t(glam::Vec3::new(0.0, 5.0, 0.0), -glam::Vec3::Y).expect("a hit from outside");
    assert!((down - 4.0).abs() < 1e-4, "{down}");
    let along_z = t(glam::Vec3::new(0.0, 0.0, 5.0), -glam::Vec3::Z).expect("a hit");
    assert!((along_z - 4.8).abs() < 1e-4, "{along_z}");
    assert_eq!(
        t(glam::Vec3::ZERO, glam::Vec3::Y),
        None,
        "no hit from inside"
    );
    let info = spektral::info::describe(&scene, &world);
    assert!(info.contains("1 ellipsoids"), "{info}");

    let fails = |xml: String, what: &str, at: &str| {
        let path = write_scene(&dir, "e.xml", &scene_with(&xml));
        let err = load_file(&path, &[])
            .and_then(|s| spektral::render::bind(&s).map(|_| ()))
            .expect_err(what)
            .to_string();
        assert!(err.contains(what), "{err}");
        assert!(err.contains(at), "not located at {at}: {err}");
    };
    fails(shape("missing.ply", ""), "not found", "e.xml:");
    fails(shape("nan.ply", ""), "\"z\" is not finite", "nan.ply:");
    fails(shape("short.ply", ""), "at least 13", "short.ply:");
    fails(
        shape("one.ply", r#"<boolean name="flip_normals" value="true"/>"#),
        "no flip_normals",
        "e.xml:",
    );
    fails(
        shape("one.ply", r#"<emitter type="area"/>"#),
        "cannot carry an area emitter",
        "e.xml:",
    );
    fails(
        shape("one.ply", r#"<float name="scale_factor" value="-1"/>"#),
        "must be > 0",
        "e.xml:",
    );
    fails(
        shape(
            "one.ply",
            r#"<transform name="to_world"><scale x="-1"/></transform>"#,
        ),
        "handedness",
        "one.ply:",
    );
    fails(
        r#"<shape type="ellipsoids"/>"#.to_string(),
        "needs a filename",
        "e.xml:",
    );
}
