//! Keyword blocks with property lists: camera, background, global_settings, transform,
//! texture, pigment, finish (with spektral's fluorescent), interior and material.

use super::*;

// ---------------------------------------------------------------------------------------
// Keyword blocks
// ---------------------------------------------------------------------------------------

/// How a property keyword inside a block takes its value.
#[derive(Clone, Copy)]
pub(super) enum Arg {
    Flag,
    Expr,
    OptExpr,
    /// A nested block parsed by this rule.
    Sub(for<'a> fn(&'a str) -> R<'a, Block>),
    /// `transform { ... }` or `transform Name`.
    Transform,
    /// `reflection 0.5` or `reflection { ... }`.
    Reflection,
    /// `checker c1, c2` (the colours are optional).
    List,
    /// `fluorescent "dye.bfc"` or `fluorescent { ... }`.
    Fluorescent,
    /// `reflectance 0.5`, `reflectance rgb <..>`, `reflectance spectrum "name"` or
    /// `reflectance spectrum { <λ, v>, ... }`.
    Reflectance,
    /// Outside the subset: skipped.
    Unsupported,
}

/// What may stand before the properties.
#[derive(Clone, Copy, PartialEq)]
pub(super) enum Base {
    None,
    /// An identifier to start from (`finish { F_Shiny phong 1 }`).
    Ident,
    /// An expression (a colour for `pigment` and `background`).
    Expr,
}

pub(super) const TRANSFORM_PROPS: &[(&str, Arg)] = &[
    ("translate", Arg::Expr),
    ("rotate", Arg::Expr),
    ("scale", Arg::Expr),
    ("matrix", Arg::Expr),
    ("transform", Arg::Transform),
];

/// Parses `keyword { [base] { prop } }` with the given property table (plus the transform
/// modifiers when `transforms`).
pub(super) fn block<'a>(
    i: &'a str,
    keyword: &'static str,
    base: Base,
    props: &[(&str, Arg)],
    transforms: bool,
) -> R<'a, Block> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = kw(keyword)(i)?;
    let (r, _) = expect_sym(r, '{', &format!("after `{keyword}`"))?;
    let (r, base) = match base {
        Base::None => (r, None),
        Base::Ident => match ident(r) {
            Ok((_, w)) if !is_keyword(w) => {
                let (r2, e) = primary(r)?;
                (r2, Some(e))
            }
            _ => (r, None),
        },
        Base::Expr => {
            if starts_expr(r)
                || matches!(
                    peek_word(r),
                    Some("color" | "colour" | "rgb" | "rgbf" | "rgbt" | "rgbft")
                )
            {
                let (r2, e) = required_expr(r, &format!("in `{keyword}`"))?;
                (r2, Some(e))
            } else {
                (r, None)
            }
        }
    };
    let (r, props) = prop_list(r, keyword, props, transforms)?;
    let (r, _) = expect_sym(r, '}', &format!("or a property of `{keyword}`"))?;
    Ok((
        r,
        Block {
            keyword,
            pos,
            base,
            props,
        },
    ))
}

/// Properties until `}` (not consumed). Unknown keywords are errors naming the block.
pub(super) fn prop_list<'a>(
    mut r: &'a str,
    keyword: &str,
    table: &[(&str, Arg)],
    transforms: bool,
) -> R<'a, Vec<Prop>> {
    let mut props = Vec::new();
    loop {
        let (r1, ()) = ws(r)?;
        r = r1;
        if r.starts_with('}') || r.is_empty() {
            return Ok((r, props));
        }
        let pos = Pos::of(r);
        let Some(w) = peek_word(r) else {
            return fail(
                r,
                format!(
                    "expected a property of `{keyword}` or `}}`, found {}",
                    found(r)
                ),
            );
        };
        let arg = table
            .iter()
            .chain(if transforms { TRANSFORM_PROPS } else { &[] })
            .find(|(n, _)| *n == w)
            .map(|(_, a)| *a);
        let Some(arg) = arg else {
            return fail(
                r,
                format!("`{w}` is not a property of `{keyword}` in spektral's POV subset"),
            );
        };
        let (r2, _) = ident(r)?;
        let (r2, value) = prop_value(r, r2, w, arg)?;
        props.push(Prop {
            name: w.to_string(),
            pos,
            value,
        });
        r = r2;
    }
}

/// `before` starts at the keyword `w`, `r` just after it.
pub(super) fn prop_value<'a>(before: &'a str, r: &'a str, w: &str, arg: Arg) -> R<'a, PropValue> {
    Ok(match arg {
        Arg::Flag => (r, PropValue::Flag),
        Arg::Expr => {
            let (r, e) = required_expr(r, &format!("after `{w}`"))?;
            (r, PropValue::Expr(e))
        }
        Arg::OptExpr => {
            if starts_expr(r) {
                let (r, e) = expr(r)?;
                (r, PropValue::Expr(e))
            } else {
                (r, PropValue::Flag)
            }
        }
        Arg::Sub(f) => {
            // The sub-rule reads its keyword itself.
            let (r, b) = f(before)?;
            (r, PropValue::Block(b))
        }
        Arg::Transform => {
            if let Ok((r2, name)) = ident(r) {
                if !is_keyword(name) {
                    return Ok((r2, PropValue::Ident(name.to_string())));
                }
            }
            let (r, b) = transform(before)?;
            (r, PropValue::Block(b))
        }
        Arg::Reflection => {
            if skip_ws_lenient(r).starts_with('{') {
                let (r, b) = reflection(r)?;
                (r, PropValue::Block(b))
            } else {
                let (r, e) = required_expr(r, "after `reflection`")?;
                (r, PropValue::Expr(e))
            }
        }
        Arg::List => {
            let mut list = Vec::new();
            let mut r = r;
            while starts_expr(r)
                || matches!(
                    peek_word(r),
                    Some("color" | "colour" | "rgb" | "rgbf" | "rgbt" | "rgbft")
                )
            {
                let (r2, e) = expr(r)?;
                list.push(e);
                r = opt(sym(',')).parse(r2)?.0;
            }
            (r, PropValue::List(list))
        }
        Arg::Fluorescent => {
            if skip_ws_lenient(r).starts_with('{') {
                let (r, b) = fluorescent(r)?;
                (r, PropValue::Block(b))
            } else {
                let (r, e) =
                    required_expr(r, "after `fluorescent` (a quoted BFC file name or `{`)")?;
                (r, PropValue::Expr(e))
            }
        }
        Arg::Reflectance => reflectance(r)?,
        Arg::Unsupported => {
            let (r, ()) = skip_unsupported_args(r)?;
            (r, PropValue::Unsupported)
        }
    })
}

/// camera = "camera" "{" [ ident ] { camera_item } "}" ;
/// camera_item = "perspective" | ( "location" | "look_at" | "angle" | "right" | "up"
///             | "direction" | "sky" ) expr | transform_item
///             | ( "orthographic" | "fisheye" | "panoramic" | "spherical" | "cylinder"
///             | "aperture" | "blur_samples" | "focal_point" ) unsupported ;
pub fn camera(i: &str) -> R<'_, Block> {
    block(
        i,
        "camera",
        Base::Ident,
        &[
            ("perspective", Arg::Flag),
            ("location", Arg::Expr),
            ("look_at", Arg::Expr),
            ("angle", Arg::Expr),
            ("right", Arg::Expr),
            ("up", Arg::Expr),
            ("direction", Arg::Expr),
            ("sky", Arg::Expr),
            ("orthographic", Arg::Unsupported),
            ("fisheye", Arg::Unsupported),
            ("panoramic", Arg::Unsupported),
            ("spherical", Arg::Unsupported),
            ("cylinder", Arg::Unsupported),
            ("ultra_wide_angle", Arg::Unsupported),
            ("omnimax", Arg::Unsupported),
            ("aperture", Arg::Unsupported),
            ("blur_samples", Arg::Unsupported),
            ("focal_point", Arg::Unsupported),
            ("normal", Arg::Unsupported),
        ],
        true,
    )
}

/// background = "background" "{" colour "}" ;
pub fn background(i: &str) -> R<'_, Block> {
    block(i, "background", Base::Expr, &[], false)
}

/// global_settings = "global_settings" "{" { ( "assumed_gamma" | "ambient_light"
///                 | "max_trace_level" | "adc_bailout" | "number_of_waves" ) expr
///                 | ( "radiosity" | "photons" | "subsurface" ) unsupported } "}" ;
pub fn global_settings(i: &str) -> R<'_, Block> {
    block(
        i,
        "global_settings",
        Base::None,
        &[
            ("assumed_gamma", Arg::Expr),
            ("ambient_light", Arg::Expr),
            ("max_trace_level", Arg::Expr),
            ("adc_bailout", Arg::Expr),
            ("number_of_waves", Arg::Expr),
            ("charset", Arg::Unsupported),
            ("radiosity", Arg::Unsupported),
            ("photons", Arg::Unsupported),
            ("subsurface", Arg::Unsupported),
            ("irid_wavelength", Arg::Unsupported),
        ],
        false,
    )
}

/// transform = "transform" "{" [ ident ] { transform_item | "inverse" } "}" ;
/// transform_item = "translate" expr | "rotate" expr | "scale" expr | "matrix" expr
///                | "transform" ( ident | transform ) ;
pub fn transform(i: &str) -> R<'_, Block> {
    block(i, "transform", Base::Ident, &[("inverse", Arg::Flag)], true)
}

/// texture = "texture" "{" [ ident ] { "pigment" pigment | "finish" finish
///         | transform_item | "normal" unsupported } "}" ;
pub fn texture(i: &str) -> R<'_, Block> {
    block(
        i,
        "texture",
        Base::Ident,
        &[
            ("pigment", Arg::Sub(pigment)),
            ("finish", Arg::Sub(finish)),
            ("normal", Arg::Unsupported),
            ("uv_mapping", Arg::Unsupported),
        ],
        true,
    )
}

/// pigment = "pigment" "{" [ colour | ident ] { "checker" [ colour [ "," ] colour ]
///         | "quick_color" colour | "spectrum" string | transform_item
///         | pattern unsupported } "}" ;
/// pattern = "gradient" | "bozo" | "marble" | "agate" | "image_map" | "color_map" | ... ;
pub fn pigment(i: &str) -> R<'_, Block> {
    block(
        i,
        "pigment",
        Base::Expr,
        &[
            ("checker", Arg::List),
            ("quick_color", Arg::Expr),
            ("spectrum", Arg::Expr),
            ("quick_colour", Arg::Expr),
            ("color_map", Arg::Unsupported),
            ("colour_map", Arg::Unsupported),
            ("pigment_map", Arg::Unsupported),
            ("image_map", Arg::Unsupported),
            ("gradient", Arg::Unsupported),
            ("bozo", Arg::Unsupported),
            ("spotted", Arg::Unsupported),
            ("marble", Arg::Unsupported),
            ("agate", Arg::Unsupported),
            ("granite", Arg::Unsupported),
            ("wood", Arg::Unsupported),
            ("leopard", Arg::Unsupported),
            ("onion", Arg::Unsupported),
            ("hexagon", Arg::Unsupported),
            ("brick", Arg::Unsupported),
            ("radial", Arg::Unsupported),
            ("wrinkles", Arg::Unsupported),
            ("bumps", Arg::Unsupported),
            ("ripples", Arg::Unsupported),
            ("waves", Arg::Unsupported),
            ("crackle", Arg::Unsupported),
            ("turbulence", Arg::Unsupported),
            ("warp", Arg::Unsupported),
            ("uv_mapping", Arg::Unsupported),
        ],
        true,
    )
}

/// finish = "finish" "{" [ ident ] { finish_item } "}" ;
/// finish_item = ( "ambient" | "diffuse" | "emission" | "specular" | "roughness" | "phong"
///             | "phong_size" | "brilliance" ) expr | "metallic" [ expr ]
///             | "reflection" ( expr | reflection ) | "conserve_energy"
///             | "conductor" string | "fluorescent" fluorescent
///             | ( "irid" | "crand" | "subsurface" ) unsupported ;
pub fn finish(i: &str) -> R<'_, Block> {
    block(
        i,
        "finish",
        Base::Ident,
        &[
            ("ambient", Arg::Expr),
            ("diffuse", Arg::Expr),
            ("emission", Arg::Expr),
            ("specular", Arg::Expr),
            ("roughness", Arg::Expr),
            ("phong", Arg::Expr),
            ("phong_size", Arg::Expr),
            ("brilliance", Arg::Expr),
            ("metallic", Arg::OptExpr),
            ("reflection", Arg::Reflection),
            ("conserve_energy", Arg::Flag),
            ("conductor", Arg::Expr),
            ("fluorescent", Arg::Fluorescent),
            ("irid", Arg::Unsupported),
            ("crand", Arg::Unsupported),
            ("subsurface", Arg::Unsupported),
        ],
        false,
    )
}

/// fluorescent = string
///             | "{" { ( "excitation" | "excitation_width" | "emission" | "emission_width"
///             | "quantum_yield" ) expr | "reflectance" reflectance } "}" ;
/// (after the keyword `fluorescent`; spektral extension: a BFC-450 file, or the
/// parametric re-radiation model with the parameters of the XML `fluorescent` bsdf. The
/// string form is read by the caller as an expression.)
pub fn fluorescent(i: &str) -> R<'_, Block> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = expect_sym(i, '{', "after `fluorescent`")?;
    let (r, props) = prop_list(
        r,
        "fluorescent",
        &[
            ("excitation", Arg::Expr),
            ("excitation_width", Arg::Expr),
            ("emission", Arg::Expr),
            ("emission_width", Arg::Expr),
            ("quantum_yield", Arg::Expr),
            ("reflectance", Arg::Reflectance),
        ],
        false,
    )?;
    let (r, _) = expect_sym(r, '}', "or a property of `fluorescent`")?;
    Ok((
        r,
        Block {
            keyword: "fluorescent",
            pos,
            base: None,
            props,
        },
    ))
}

/// reflectance = expr | "spectrum" ( string | "{" expr { [ "," ] expr } "}" ) ;
/// (after the keyword `reflectance`: a float or colour is an `Expr`; the `spectrum`
/// forms are a `List`, of one string (a catalogue name) or of `<λ, value>` points.)
pub(super) fn reflectance(i: &str) -> R<'_, PropValue> {
    if peek_word(i) != Some("spectrum") {
        let (r, e) = required_expr(i, "after `reflectance`")?;
        return Ok((r, PropValue::Expr(e)));
    }
    let (r, _) = kw("spectrum")(i)?;
    if !skip_ws_lenient(r).starts_with('{') {
        let (r, e) = required_expr(
            r,
            "after `spectrum` (a quoted name or `{ <λ, value>, ... }`)",
        )?;
        return Ok((r, PropValue::List(vec![e])));
    }
    let (mut r, _) = expect_sym(r, '{', "after `spectrum`")?;
    let mut points = Vec::new();
    loop {
        if skip_ws_lenient(r).starts_with('}') {
            break;
        }
        let (r2, e) = required_expr(r, "in `spectrum { }` (points `<λ, value>`)")?;
        points.push(e);
        r = opt(sym(',')).parse(r2)?.0;
    }
    let (r, _) = expect_sym(r, '}', "after the points of `spectrum { }`")?;
    Ok((r, PropValue::List(points)))
}

/// reflection = "{" colour [ [ "," ] colour ] { "metallic" [ expr ] | "fresnel" expr
///            | "falloff" expr | "exponent" expr } "}" ;
/// (the block form, after the keyword `reflection`)
pub fn reflection(i: &str) -> R<'_, Block> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = expect_sym(i, '{', "after `reflection`")?;
    let (r, first) = required_expr(r, "in `reflection { }`")?;
    let (r, _) = opt(sym(',')).parse(r)?;
    let mut props = Vec::new();
    let mut r = r;
    if starts_expr(r)
        || matches!(
            peek_word(r),
            Some("color" | "colour" | "rgb" | "rgbf" | "rgbt" | "rgbft")
        )
    {
        // `reflection { min, max }`: the second colour is the one seen at grazing angles.
        let p = Pos::of(skip_ws_lenient(r));
        let (r2, e) = expr(r)?;
        props.push(Prop {
            name: "max".into(),
            pos: p,
            value: PropValue::Expr(e),
        });
        r = r2;
    }
    let (r, mut more) = prop_list(
        r,
        "reflection",
        &[
            ("metallic", Arg::OptExpr),
            ("fresnel", Arg::Expr),
            ("falloff", Arg::Expr),
            ("exponent", Arg::Expr),
        ],
        false,
    )?;
    props.append(&mut more);
    let (r, _) = expect_sym(r, '}', "or a property of `reflection`")?;
    Ok((
        r,
        Block {
            keyword: "reflection",
            pos,
            base: Some(first),
            props,
        },
    ))
}

/// interior = "interior" "{" [ ident ] { ( "ior" | "dispersion" | "dispersion_samples"
///          | "caustics" | "fade_distance" | "fade_power" | "fade_color" ) expr
///          | "ior" string | "media" unsupported } "}" ;
pub fn interior(i: &str) -> R<'_, Block> {
    block(
        i,
        "interior",
        Base::Ident,
        &[
            ("ior", Arg::Expr),
            ("dispersion", Arg::Expr),
            ("dispersion_samples", Arg::Expr),
            ("caustics", Arg::Expr),
            ("fade_distance", Arg::Expr),
            ("fade_power", Arg::Expr),
            ("fade_color", Arg::Expr),
            ("fade_colour", Arg::Expr),
            ("media", Arg::Unsupported),
        ],
        false,
    )
}

/// material = "material" "{" [ ident ] { "texture" texture | "interior" interior
///          | transform_item } "}" ;
pub fn material(i: &str) -> R<'_, Block> {
    block(
        i,
        "material",
        Base::Ident,
        &[
            ("texture", Arg::Sub(texture)),
            ("interior", Arg::Sub(interior)),
            ("interior_texture", Arg::Unsupported),
        ],
        true,
    )
}

// ---------------------------------------------------------------------------------------
// Objects
// ---------------------------------------------------------------------------------------

/// Object modifiers (and light_source properties).
pub(super) const MODIFIERS: &[(&str, Arg)] = &[
    ("texture", Arg::Sub(texture)),
    ("pigment", Arg::Sub(pigment)),
    ("finish", Arg::Sub(finish)),
    ("interior", Arg::Sub(interior)),
    ("material", Arg::Sub(material)),
    ("no_shadow", Arg::Flag),
    ("hollow", Arg::OptExpr),
    ("open", Arg::Flag),
    ("sturm", Arg::OptExpr),
    // light_source
    ("spotlight", Arg::Flag),
    ("parallel", Arg::Flag),
    ("shadowless", Arg::Flag),
    ("point_at", Arg::Expr),
    ("radius", Arg::Expr),
    ("falloff", Arg::Expr),
    ("tightness", Arg::Expr),
    ("fade_distance", Arg::Expr),
    ("fade_power", Arg::Expr),
    ("media_interaction", Arg::OptExpr),
    ("media_attenuation", Arg::OptExpr),
    ("area_light", Arg::Unsupported),
    ("adaptive", Arg::Unsupported),
    ("jitter", Arg::Unsupported),
    ("circular", Arg::Unsupported),
    ("orient", Arg::Unsupported),
    ("area_illumination", Arg::Unsupported),
    ("looks_like", Arg::Unsupported),
    ("projected_through", Arg::Unsupported),
    ("cylinder", Arg::Unsupported),
    // mesh
    ("inside_vector", Arg::Expr),
    // outside the subset
    ("normal", Arg::Unsupported),
    ("photons", Arg::Unsupported),
    ("radiosity", Arg::Unsupported),
    ("clipped_by", Arg::Unsupported),
    ("bounded_by", Arg::Unsupported),
    ("interior_texture", Arg::Unsupported),
    ("no_image", Arg::Unsupported),
    ("no_reflection", Arg::Unsupported),
    ("no_radiosity", Arg::Unsupported),
    ("double_illuminate", Arg::Unsupported),
    ("inverse", Arg::Unsupported),
    ("uv_mapping", Arg::Unsupported),
    ("split_union", Arg::Unsupported),
];
