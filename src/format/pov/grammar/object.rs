//! Objects: primitives, union/merge, mesh and mesh2, light sources and object references.

use super::*;

/// modifier = transform_item | "texture" texture | "pigment" pigment | "finish" finish
///          | "interior" interior | "material" material | "no_shadow" | "hollow" [ expr ]
///          | "open" | "sturm" [ expr ] | light_item | "inside_vector" expr
///          | ( "normal" | "photons" | "clipped_by" | "bounded_by" | "no_image" | ... ) unsupported ;
/// light_item = "spotlight" | "parallel" | "shadowless" | ( "point_at" | "radius" | "falloff"
///            | "tightness" | "fade_distance" | "fade_power" ) expr
///            | ( "area_light" | "looks_like" | "projected_through" ) unsupported ;
pub(super) fn modifiers<'a>(r: &'a str, keyword: &str) -> R<'a, Vec<Prop>> {
    prop_list(r, keyword, MODIFIERS, true)
}

/// object = primitive | union | mesh | mesh2 | light_source | object_ref | unsupported_object ;
/// unsupported_object = ( "difference" | "intersection" | "isosurface" | "text" | "blob"
///                    | "lathe" | "sor" | "prism" | "height_field" | ... ) "{" ... "}" ;
pub fn object(i: &str) -> R<'_, Object> {
    let _depth = nest(i)?;
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let Some(w) = peek_word(i) else {
        return fail(i, format!("expected an object, found {}", found(i)));
    };
    match w {
        w if PRIMITIVES.contains(&w) => primitive(i),
        "union" | "merge" => union(i),
        "mesh" => mesh(i),
        "mesh2" => mesh2(i),
        "light_source" => light_source(i),
        "object" => object_ref(i),
        w if UNSUPPORTED_OBJECTS.contains(&w) => {
            let (r, _) = ident(i)?;
            let (r, ()) = skip_unsupported_args(r)?;
            Ok((
                r,
                Object {
                    kind: ObjectKind::Unsupported(w.to_string()),
                    pos,
                    mods: Vec::new(),
                },
            ))
        }
        w => fail(i, format!("expected an object, found `{w}`")),
    }
}

/// primitive = ( "sphere" | "box" | "plane" | "cylinder" | "cone" | "torus" | "disc"
///           | "triangle" | "smooth_triangle" ) "{" expr { [ "," ] expr } { modifier } "}" ;
pub fn primitive(i: &str) -> R<'_, Object> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, w) = ident(i)?;
    let name = *PRIMITIVES
        .iter()
        .find(|p| **p == w)
        .ok_or_else(|| nom::Err::Error(PErr { at: i, msg: None }))?;
    let (mut r, _) = expect_sym(r, '{', &format!("after `{name}`"))?;
    let mut args = Vec::new();
    while starts_expr(r) {
        let (r2, e) = expr(r)?;
        args.push(e);
        r = opt(sym(',')).parse(r2)?.0;
    }
    let (r, mods) = modifiers(r, name)?;
    let (r, _) = expect_sym(r, '}', &format!("or a modifier of `{name}`"))?;
    Ok((
        r,
        Object {
            kind: ObjectKind::Primitive { name, args },
            pos,
            mods,
        },
    ))
}

/// union = ( "union" | "merge" ) "{" { object } { modifier } "}" ;
pub fn union(i: &str) -> R<'_, Object> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, w) = ident(i)?;
    let (mut r, _) = expect_sym(r, '{', &format!("after `{w}`"))?;
    let mut children = Vec::new();
    while let Some(c) = peek_word(r).filter(|c| is_object_start(c)) {
        let _ = c;
        let (r2, o) = object(r)?;
        children.push(o);
        r = r2;
    }
    let (r, mods) = modifiers(r, w)?;
    let (r, _) = expect_sym(r, '}', &format!("or an object or modifier in `{w}`"))?;
    Ok((
        r,
        Object {
            kind: ObjectKind::Union {
                merge: w == "merge",
                children,
            },
            pos,
            mods,
        },
    ))
}

/// mesh = "mesh" "{" { triangle | smooth_triangle } { modifier } "}" ;
pub fn mesh(i: &str) -> R<'_, Object> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = kw("mesh")(i)?;
    let (mut r, _) = expect_sym(r, '{', "after `mesh`")?;
    let mut tris = Vec::new();
    while matches!(peek_word(r), Some("triangle" | "smooth_triangle")) {
        let (r2, t) = primitive(r)?;
        tris.push(t);
        r = r2;
    }
    let (r, mods) = modifiers(r, "mesh")?;
    let (r, _) = expect_sym(r, '}', "or a triangle or modifier in `mesh`")?;
    Ok((
        r,
        Object {
            kind: ObjectKind::Mesh(tris),
            pos,
            mods,
        },
    ))
}

/// mesh2 = "mesh2" "{" "vertex_vectors" list [ "normal_vectors" list ]
///         "face_indices" list [ "normal_indices" list ] { modifier } "}" ;
pub fn mesh2(i: &str) -> R<'_, Object> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = kw("mesh2")(i)?;
    let (mut r, _) = expect_sym(r, '{', "after `mesh2`")?;
    let mut lists: [Option<Vec<Expr>>; 4] = [None, None, None, None];
    const NAMES: [&str; 4] = [
        "vertex_vectors",
        "normal_vectors",
        "face_indices",
        "normal_indices",
    ];
    loop {
        let Some(w) = peek_word(r) else { break };
        if let Some(k) = NAMES.iter().position(|n| *n == w) {
            let at = skip_ws_lenient(r);
            if lists[k].is_some() {
                return fail(at, format!("`{w}` is given twice in this mesh2"));
            }
            let (r2, _) = ident(r)?;
            let (r2, l) = list(r2, w)?;
            lists[k] = Some(l);
            r = r2;
        } else if matches!(w, "uv_vectors" | "uv_indices" | "texture_list") {
            let at = skip_ws_lenient(r);
            let (r2, _) = ident(r)?;
            let (r2, ()) = skip_braces(r2)?;
            let _ = r2;
            return fail(
                at,
                format!("`{w}` is not in spektral's POV subset; see grammar/pov.ebnf"),
            );
        } else {
            break;
        }
    }
    let [v, n, f, ni] = lists;
    let Some(v) = v else {
        return fail(skip_ws_lenient(r), "a mesh2 needs vertex_vectors");
    };
    let Some(f) = f else {
        return fail(skip_ws_lenient(r), "a mesh2 needs face_indices");
    };
    let (r, mods) = modifiers(r, "mesh2")?;
    let (r, _) = expect_sym(r, '}', "or a modifier in `mesh2`")?;
    Ok((
        r,
        Object {
            kind: ObjectKind::Mesh2 {
                vertices: v,
                normals: n.unwrap_or_default(),
                faces: f,
                normal_indices: ni.unwrap_or_default(),
            },
            pos,
            mods,
        },
    ))
}

/// list = "{" expr { "," expr } "}" ;   (the first expr is the count)
/// (after the list's keyword `w`, which names it in errors)
pub(super) fn list<'a>(r: &'a str, w: &str) -> R<'a, Vec<Expr>> {
    let (mut r, _) = expect_sym(r, '{', &format!("after `{w}`"))?;
    let mut items = Vec::new();
    loop {
        if let Ok((r2, _)) = sym('}')(r) {
            return Ok((r2, items));
        }
        let (r2, e) = required_expr(r, &format!("in `{w}`"))?;
        items.push(e);
        r = r2;
        if let Ok((r2, _)) = sym(',')(r) {
            r = r2;
        } else {
            let (r2, _) = expect_sym(r, '}', &format!("or `,` in `{w}`"))?;
            return Ok((r2, items));
        }
    }
}

/// light_source = "light_source" "{" expr [ "," ] colour { modifier } "}" ;
pub fn light_source(i: &str) -> R<'_, Object> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = kw("light_source")(i)?;
    let (r, _) = expect_sym(r, '{', "after `light_source`")?;
    let (r, position) = required_expr(r, "(the light's position)")?;
    let (r, _) = opt(sym(',')).parse(r)?;
    let mut mods = Vec::new();
    let at = skip_ws_lenient(r);
    let r = if starts_expr(r)
        || matches!(
            peek_word(r),
            Some("color" | "colour" | "rgb" | "rgbf" | "rgbt" | "rgbft")
        ) {
        let (r2, c) = expr(r)?;
        mods.push(Prop {
            name: "color".into(),
            pos: Pos::of(at),
            value: PropValue::Expr(c),
        });
        r2
    } else {
        r
    };
    let (r, mut more) = modifiers(r, "light_source")?;
    mods.append(&mut more);
    let (r, _) = expect_sym(r, '}', "or a modifier of `light_source`")?;
    Ok((
        r,
        Object {
            kind: ObjectKind::Light { position },
            pos,
            mods,
        },
    ))
}

/// object_ref = "object" "{" ident { modifier } "}" ;
pub fn object_ref(i: &str) -> R<'_, Object> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = kw("object")(i)?;
    let (r, _) = expect_sym(r, '{', "after `object`")?;
    let (r, kind) = match ident(r) {
        Ok((r2, w)) if !is_keyword(w) => (r2, ObjectKind::Ident(w.to_string())),
        Ok((_, w)) if is_object_start(w) => {
            // `object { sphere { ... } modifiers }` wraps an object.
            let (r2, o) = object(r)?;
            (
                r2,
                ObjectKind::Union {
                    merge: false,
                    children: vec![o],
                },
            )
        }
        _ => {
            let at = skip_ws_lenient(r);
            return fail(
                at,
                format!(
                    "expected the name of a declared object, found {}",
                    found(at)
                ),
            );
        }
    };
    let (r, mods) = modifiers(r, "object")?;
    let (r, _) = expect_sym(r, '}', "or a modifier of `object`")?;
    Ok((r, Object { kind, pos, mods }))
}
