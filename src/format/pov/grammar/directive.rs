//! The file and its directives: `file`, `item`, `#declare`/`#local`, `#include`, `#version`,
//! and the skipping of constructs outside the subset (recorded as `Unsupported`).

use super::*;

/// Skips from `{` (after white space) to its matching `}`, over strings and comments.
pub(super) fn skip_braces(i: &str) -> R<'_, ()> {
    let (i, ()) = ws(i)?;
    let start = i;
    let Some(mut r) = i.strip_prefix('{') else {
        return backtrack(i);
    };
    let mut depth = 1usize;
    loop {
        let (r2, ()) = ws(r)?;
        r = r2;
        let mut chars = r.chars();
        match chars.next() {
            None => return fail(start, "this `{` is never closed"),
            Some('"') => {
                r = string(r)?.0;
                continue;
            }
            Some('{') => depth += 1,
            Some('}') => {
                depth -= 1;
                if depth == 0 {
                    return Ok((chars.as_str(), ()));
                }
            }
            Some(_) => {}
        }
        r = chars.as_str();
    }
}

/// Skips an unsupported keyword's arguments: everything up to and including a brace block,
/// or, without braces, the expressions that follow.
pub(super) fn skip_unsupported_args(i: &str) -> R<'_, ()> {
    if let Ok(x) = skip_braces(i) {
        return Ok(x);
    }
    let mut r = i;
    loop {
        if let Ok((r2, _)) = sym(',')(r) {
            r = r2;
            continue;
        }
        if starts_expr(r) {
            r = expr(r)?.0;
            continue;
        }
        return Ok((r, ()));
    }
}

/// Skips a block directive (`#macro`, `#if`, ...) to its matching `#end`.
pub(super) fn skip_to_end<'a>(start: &'a str, mut r: &'a str) -> R<'a, ()> {
    let mut depth = 1usize;
    loop {
        let (r2, ()) = ws(r)?;
        r = r2;
        let mut chars = r.chars();
        match chars.next() {
            None => {
                return fail(start, "this directive has no matching #end");
            }
            Some('"') => {
                r = string(r)?.0;
                continue;
            }
            Some('#') => {
                let (r3, w) = opt(ident).parse(chars.as_str())?;
                match w {
                    Some(w) if BLOCK_DIRECTIVES.contains(&w) => depth += 1,
                    Some("end") => {
                        depth -= 1;
                        if depth == 0 {
                            return Ok((r3, ()));
                        }
                    }
                    _ => {}
                }
                r = r3;
                continue;
            }
            Some(_) => {}
        }
        r = chars.as_str();
    }
}

// ---------------------------------------------------------------------------------------
// Items
// ---------------------------------------------------------------------------------------

/// file = { item } ;
pub fn file_rule(i: &str) -> R<'_, File> {
    let mut items = Vec::new();
    let mut r = i;
    loop {
        let (r2, ()) = ws(r)?;
        if r2.is_empty() {
            return Ok((r2, File { items }));
        }
        let (r3, it) = item(r2)?;
        items.push(it);
        r = r3;
    }
}

/// item = directive | camera | background | global_settings | object | unsupported_item ;
/// unsupported_item = ( "fog" | "media" | "rainbow" | "sky_sphere" | "photons" | "radiosity" | ... ) "{" ... "}" ;
pub fn item(i: &str) -> R<'_, Item> {
    let (i, ()) = ws(i)?;
    if i.starts_with('#') {
        return directive(i);
    }
    match peek_word(i) {
        Some("camera") => camera(i).map(|(r, b)| (r, Item::Camera(b))),
        Some("background") => background(i).map(|(r, b)| (r, Item::Background(b))),
        Some("global_settings") => global_settings(i).map(|(r, b)| (r, Item::GlobalSettings(b))),
        Some(w) if is_object_start(w) => {
            let (r, o) = object(i)?;
            Ok((r, Item::Object(o)))
        }
        Some(w) => fail(
            i,
            format!(
                "unknown `{w}`: expected an object, camera, light_source, background, global_settings or a directive"
            ),
        ),
        None => fail(
            i,
            format!(
                "expected an object, camera, light_source or a directive, found {}",
                found(i)
            ),
        ),
    }
}

pub(super) fn is_object_start(w: &str) -> bool {
    PRIMITIVES.contains(&w)
        || UNSUPPORTED_OBJECTS.contains(&w)
        || matches!(
            w,
            "union" | "merge" | "mesh" | "mesh2" | "light_source" | "object"
        )
}

/// directive = declare | include | version | unsupported_directive ;
pub fn directive(i: &str) -> R<'_, Item> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = char('#').parse(i)?;
    let Ok((r, w)) = ident(r) else {
        return fail(i, "expected a directive name after `#`");
    };
    match w {
        "declare" | "local" => declare(r, w, pos),
        "include" => include(r, pos),
        "version" => version(r, pos),
        w => unsupported_directive(i, r, w, pos),
    }
}

/// declare = ( "#declare" | "#local" ) ident "=" decl_value [ ";" ] ;
/// (after the directive word `w`, "declare" or "local")
pub(super) fn declare<'a>(r: &'a str, w: &str, pos: Pos) -> R<'a, Item> {
    let Ok((r, name)) = ident(r) else {
        let at = skip_ws_lenient(r);
        return fail(
            at,
            format!("expected a name after #{w}, found {}", found(at)),
        );
    };
    if is_keyword(name) || FUNCTIONS.contains(&name) || matches!(name, "x" | "y" | "z" | "pi") {
        return fail(
            skip_ws_lenient(r),
            format!("`{name}` is a POV-Ray keyword and cannot be declared"),
        );
    }
    let (r, _) = expect_sym(r, '=', &format!("after `#{w} {name}`"))?;
    let (r, value) = decl_value(r)?;
    let (r, _) = opt(sym(';')).parse(r)?;
    Ok((
        r,
        Item::Declare {
            name: name.to_string(),
            local: w == "local",
            value,
            pos,
        },
    ))
}

/// include = "#include" string ;
/// (after the directive word)
pub(super) fn include(r: &str, pos: Pos) -> R<'_, Item> {
    let Ok((r, file)) = string(r) else {
        let at = skip_ws_lenient(r);
        return fail(
            at,
            format!(
                "expected a file name in quotes after #include, found {}",
                found(at)
            ),
        );
    };
    Ok((r, Item::Include { file, pos }))
}

/// version = "#version" expr [ ";" ] ;
/// (after the directive word)
pub(super) fn version(r: &str, pos: Pos) -> R<'_, Item> {
    let (r, _) = required_expr(r, "after #version")?;
    let (r, _) = opt(sym(';')).parse(r)?;
    Ok((r, Item::Version(pos)))
}

/// unsupported_directive = ( "#macro" | "#while" | "#if" | "#ifdef" | "#ifndef" | "#for" | "#switch" ) ... "#end"
///                       | "#" ident ... ;
/// (`i` at the `#`, `r` after the directive word `w`)
pub(super) fn unsupported_directive<'a>(i: &'a str, r: &'a str, w: &str, pos: Pos) -> R<'a, Item> {
    if BLOCK_DIRECTIVES.contains(&w) {
        let (r, ()) = skip_to_end(i, r)?;
        Ok((
            r,
            Item::Unsupported {
                what: format!("#{w}"),
                pos,
            },
        ))
    } else {
        // Other directives (#debug, #undef, #default, ...): skip a brace block or the
        // rest of the line.
        let r = match skip_braces(r) {
            Ok((r, ())) => r,
            Err(nom::Err::Failure(e)) => return Err(nom::Err::Failure(e)),
            Err(_) => r.find('\n').map_or("", |n| &r[n..]),
        };
        Ok((
            r,
            Item::Unsupported {
                what: format!("#{w}"),
                pos,
            },
        ))
    }
}

/// decl_value = object | texture | pigment | finish | interior | material | transform
///            | camera | expr ;
pub fn decl_value(i: &str) -> R<'_, DeclValue> {
    let (i, ()) = ws(i)?;
    match peek_word(i) {
        Some(w) if is_object_start(w) => object(i).map(|(r, o)| (r, DeclValue::Object(o))),
        Some("texture") => texture(i).map(|(r, b)| (r, DeclValue::Texture(b))),
        Some("pigment") => pigment(i).map(|(r, b)| (r, DeclValue::Pigment(b))),
        Some("finish") => finish(i).map(|(r, b)| (r, DeclValue::Finish(b))),
        Some("interior") => interior(i).map(|(r, b)| (r, DeclValue::Interior(b))),
        Some("material") => material(i).map(|(r, b)| (r, DeclValue::Material(b))),
        Some("transform") => transform(i).map(|(r, b)| (r, DeclValue::Transform(b))),
        Some("camera") => camera(i).map(|(r, b)| (r, DeclValue::Camera(b))),
        Some(
            w @ ("normal" | "function" | "spline" | "array" | "color_map" | "colour_map"
            | "pigment_map" | "density"),
        ) => {
            let pos = Pos::of(i);
            let (r, _) = ident(i)?;
            let (r, ()) = skip_unsupported_args(r)?;
            Ok((
                r,
                DeclValue::Unsupported {
                    what: w.to_string(),
                    pos,
                },
            ))
        }
        _ => {
            let (r, e) = required_expr(i, "after `=`")?;
            Ok((r, DeclValue::Expr(e)))
        }
    }
}
