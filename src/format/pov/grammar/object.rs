//! Top-level items and objects (rules `item`, `camera`, `object`, `primitive`, `union`,
//! `csg`, `mesh`, `mesh2`, `light_source`, `object_ref` of grammar/pov.ebnf).

use super::block::{Arg, Base, finish, interior, material, pigment, texture};
use super::*;
use crate::format::pov::lex::Tok;

const PRIMITIVES: &[&str] = &[
    "sphere",
    "box",
    "plane",
    "cylinder",
    "cone",
    "torus",
    "disc",
    "triangle",
    "smooth_triangle",
    "quadric",
    "cubic",
    "quartic",
    "poly",
    "superellipsoid",
    "polygon",
];

/// Objects POV-Ray has and spektral reads over (and reports where they are used).
pub const UNSUPPORTED_OBJECTS: &[&str] = &[
    "sphere_sweep",
    "polynomial",
    "parametric",
    "ovus",
    "lemon",
    "light_group",
];

/// Scene items other than objects that spektral reads over and reports.
const UNSUPPORTED_ITEMS: &[&str] = &["rainbow", "photons", "radiosity"];

pub fn is_object_start(w: &str) -> bool {
    PRIMITIVES.contains(&w)
        || UNSUPPORTED_OBJECTS.contains(&w)
        || matches!(
            w,
            "union"
                | "merge"
                | "difference"
                | "intersection"
                | "mesh"
                | "mesh2"
                | "text"
                | "prism"
                | "lathe"
                | "sor"
                | "blob"
                | "isosurface"
                | "height_field"
                | "bicubic_patch"
                | "julia_fractal"
                | "light_source"
                | "object"
        )
}

pub(super) const MODIFIERS: &[(&str, Arg)] = &[
    ("texture", Arg::Sub(texture)),
    ("interior_texture", Arg::Sub(texture)),
    ("pigment", Arg::Sub(pigment)),
    ("finish", Arg::Sub(finish)),
    ("interior", Arg::Sub(interior)),
    ("material", Arg::Sub(material)),
    ("no_shadow", Arg::Flag),
    ("hollow", Arg::OptExpr),
    ("open", Arg::Flag),
    ("sturm", Arg::OptExpr),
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
    ("inside_vector", Arg::Expr),
    ("normal", Arg::Sub(super::block::normal)),
    // Read and left out with a note (see eval::note).
    ("area_light", Arg::Noted),
    ("adaptive", Arg::Noted),
    ("jitter", Arg::Noted),
    ("circular", Arg::Noted),
    ("orient", Arg::Noted),
    ("area_illumination", Arg::Noted),
    ("looks_like", Arg::Objects),
    ("photons", Arg::Noted),
    ("radiosity", Arg::Noted),
    ("no_image", Arg::Noted),
    ("no_reflection", Arg::Noted),
    ("no_radiosity", Arg::Noted),
    ("double_illuminate", Arg::Noted),
    ("bounded_by", Arg::Objects),
    ("clipped_by", Arg::Objects),
    ("inverse", Arg::Flag),
    ("split_union", Arg::Noted),
    ("uv_mapping", Arg::Noted),
];

pub fn camera(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.block(
        "camera",
        pos,
        Base::Ident,
        &[
            ("perspective", Arg::Flag),
            ("location", Arg::Expr),
            ("look_at", Arg::Expr),
            ("angle", Arg::List),
            ("fisheye", Arg::Flag),
            ("ultra_wide_angle", Arg::Flag),
            ("omnimax", Arg::Flag),
            ("panoramic", Arg::Flag),
            ("spherical", Arg::Flag),
            ("cylinder", Arg::Expr),
            ("right", Arg::Expr),
            ("up", Arg::Expr),
            ("direction", Arg::Expr),
            ("sky", Arg::Expr),
            ("orthographic", Arg::Flag),
            ("focal_point", Arg::Expr),
            ("aperture", Arg::Expr),
            ("blur_samples", Arg::Noted),
            ("variance", Arg::Noted),
            ("confidence", Arg::Noted),
        ],
        true,
    )
}

impl Interp {
    /// One top-level item: a camera, background, global settings, or an object.
    pub(super) fn item(&mut self) -> Result<()> {
        let t = self.need("")?;
        let pos = t.pos;
        let Tok::Word(w) = &t.tok else {
            let f = describe(&t.tok);
            return Err(self.err(
                pos,
                format!("expected an object, camera, light or directive, found {f}"),
            ));
        };
        let item = match w.as_str() {
            "camera" => Item::Camera(camera(self, pos)?),
            // Directives may be written without `#` in old scenes; only `default` is seen
            // at the top level.
            "default" => {
                self.default_block(pos)?;
                return Ok(());
            }
            "background" => {
                Item::Background(self.block("background", pos, Base::Expr, &[], false)?)
            }
            "global_settings" => Item::GlobalSettings(self.block(
                "global_settings",
                pos,
                Base::None,
                &[
                    ("assumed_gamma", Arg::Expr),
                    ("ambient_light", Arg::Expr),
                    ("max_trace_level", Arg::Expr),
                    ("adc_bailout", Arg::Expr),
                    ("number_of_waves", Arg::Expr),
                    ("radiosity", Arg::Noted),
                    ("photons", Arg::Noted),
                    ("charset", Arg::Noted),
                    ("max_intersections", Arg::Noted),
                    ("noise_generator", Arg::Noted),
                    ("irid_wavelength", Arg::Noted),
                    ("hf_gray_16", Arg::Noted),
                ],
                false,
            )?),
            "fog" => Item::Fog(super::block::fog(self, pos)?),
            "media" => Item::Media(super::block::media(self, pos)?),
            "sky_sphere" => Item::SkySphere(super::block::sky_sphere(self, pos)?),
            w if UNSUPPORTED_ITEMS.contains(&w) => {
                let what = w.to_string();
                self.skip_args()?;
                Item::Unsupported { what, pos }
            }
            w if is_object_start(w) => {
                self.unread(t);
                Item::Object(self.object()?)
            }
            w => {
                let w = w.to_string();
                let msg = match self.lookup(&w) {
                    Some(v) => format!("`{w}` is a {} and cannot stand alone here", v.kind()),
                    None if super::block::is_reserved(&w) => {
                        format!("`{w}` cannot stand at the top level of a scene")
                    }
                    None => format!("unknown keyword `{w}`"),
                };
                let hint = if matches!(self.lookup(&w), Some(Val::Decl { kind: "object", .. })) {
                    format!("write object {{ {w} }} to place a declared object")
                } else {
                    GRAMMAR_HINT.to_string()
                };
                return Err(self.err(pos, msg).with_hint(hint));
            }
        };
        self.items.push(item);
        Ok(())
    }

    pub(super) fn object(&mut self) -> Result<Object> {
        let t = self.need("where an object was expected")?;
        let pos = t.pos;
        let w = match &t.tok {
            Tok::Word(w) if is_object_start(w) => w.clone(),
            other => {
                let f = describe(other);
                return Err(self.err(pos, format!("expected an object, found {f}")));
            }
        };
        self.enter(pos)?;
        let r = self.object_body(&w, pos);
        self.leave();
        r
    }

    pub(super) fn modifiers(&mut self, keyword: &str) -> Result<Vec<Prop>> {
        self.prop_list(keyword, MODIFIERS, true)
    }

    fn object_body(&mut self, w: &str, pos: Pos) -> Result<Object> {
        if let Some(name) = PRIMITIVES.iter().find(|p| **p == w) {
            self.expect_sym('{', &format!("after `{name}`"))?;
            let mut args = Vec::new();
            // Polynomial shapes take one long vector of coefficients.
            self.long_vector = matches!(*name, "cubic" | "quartic" | "poly");
            // `poly { 4 <…> }`: `<` after an argument opens the next vector (POV-Ray
            // compares with `<` only inside parentheses).
            let no_less = std::mem::replace(&mut self.no_less, true);
            let read = (|| -> Result<()> {
                while self.starts_expr()? {
                    args.push(self.expr_node("")?);
                    self.eat_sym(',')?;
                }
                Ok(())
            })();
            self.long_vector = false;
            self.no_less = no_less;
            read?;
            let mods = self.modifiers(name)?;
            self.expect_sym('}', &format!("or a modifier of `{name}`"))?;
            return Ok(Object {
                kind: ObjectKind::Primitive { name, args },
                pos,
                mods,
            });
        }
        match w {
            "union" | "merge" | "difference" | "intersection" => {
                self.expect_sym('{', &format!("after `{w}`"))?;
                let mut children = Vec::new();
                while let Some(c) = self.peek_word()? {
                    if !is_object_start(&c) {
                        break;
                    }
                    children.push(self.object()?);
                }
                let mods = self.modifiers(w)?;
                self.expect_sym('}', &format!("or an object or modifier in `{w}`"))?;
                let kind = match w {
                    "union" | "merge" => ObjectKind::Union {
                        merge: w == "merge",
                        children,
                    },
                    "difference" => ObjectKind::Csg {
                        op: "difference",
                        children,
                    },
                    _ => ObjectKind::Csg {
                        op: "intersection",
                        children,
                    },
                };
                Ok(Object { kind, pos, mods })
            }
            "mesh" => {
                self.expect_sym('{', "after `mesh`")?;
                let mut tris = Vec::new();
                while matches!(
                    self.peek_word()?.as_deref(),
                    Some("triangle" | "smooth_triangle")
                ) {
                    tris.push(self.object()?);
                }
                let mods = self.modifiers("mesh")?;
                self.expect_sym('}', "or a triangle or modifier in `mesh`")?;
                Ok(Object {
                    kind: ObjectKind::Mesh(tris),
                    pos,
                    mods,
                })
            }
            "mesh2" => self.mesh2(pos),
            "lathe" | "sor" => self.lathe(w, pos),
            "blob" => self.blob(pos),
            "isosurface" => self.isosurface(pos),
            "height_field" => self.height_field(pos),
            "bicubic_patch" => self.bicubic_patch(pos),
            "julia_fractal" => self.julia_fractal(pos),
            "prism" => {
                self.expect_sym('{', "after `prism`")?;
                let (mut conic, mut spline) = (false, "linear_spline");
                while let Some(w) = self.peek_word()? {
                    match w.as_str() {
                        "linear_sweep" => conic = false,
                        "conic_sweep" => conic = true,
                        "linear_spline" => spline = "linear_spline",
                        "quadratic_spline" => spline = "quadratic_spline",
                        "cubic_spline" => spline = "cubic_spline",
                        "bezier_spline" => spline = "bezier_spline",
                        _ => break,
                    }
                    self.next()?;
                }
                let mut args = Vec::new();
                self.no_less = true;
                let read = (|| -> Result<()> {
                    while self.starts_expr()? {
                        args.push(self.expr_node("in `prism`")?);
                        self.eat_sym(',')?;
                    }
                    Ok(())
                })();
                self.no_less = false;
                read?;
                let mut mods = self.modifiers("prism")?;
                self.expect_sym('}', "or a modifier of `prism`")?;
                // `open` shapes the mesh (no caps): it is read here, not as a modifier.
                let open = mods.iter().any(|m| m.name == "open");
                mods.retain(|m| m.name != "open");
                Ok(Object {
                    kind: ObjectKind::Prism {
                        conic,
                        spline,
                        args,
                        open,
                    },
                    pos,
                    mods,
                })
            }
            "text" => {
                self.expect_sym('{', "after `text`")?;
                let t = self.need("`ttf` after `text {`")?;
                if !matches!(&t.tok, Tok::Word(w) if w == "ttf") {
                    return Err(self
                        .err(t.pos, format!("expected `ttf`, found {}", describe(&t.tok)))
                        .with_hint("text { ttf \"timrom.ttf\" \"Hello\" 0.2, 0 }"));
                }
                let fp = self.here()?;
                let name = self.string_expr()?;
                self.eat_sym(',')?;
                // POV-Ray adds `.ttf` to a font named without it.
                let found = self
                    .find_file(&name)
                    .or_else(|| self.find_file(&format!("{name}.ttf")));
                let Some(font) = found else {
                    return Err(self
                        .err(fp, format!("font \"{name}\" not found in the scene's folder or POV-Ray's library path"))
                        .with_hint("install POV-Ray's fonts (Debian: fonts-povray, povray-includes) or give -L with the folder that holds the font"));
                };
                let text = self.string_expr()?;
                self.eat_sym(',')?;
                let thickness = self.expr_node("as the text's thickness")?;
                self.eat_sym(',')?;
                let offset = self.expr_node("as the text's offset")?;
                let mods = self.modifiers("text")?;
                self.expect_sym('}', "or a modifier of `text`")?;
                Ok(Object {
                    kind: ObjectKind::Text {
                        font,
                        text,
                        thickness,
                        offset,
                    },
                    pos,
                    mods,
                })
            }
            "light_source" => {
                self.expect_sym('{', "after `light_source`")?;
                let position = self.expr_node("(the light's position)")?;
                self.eat_sym(',')?;
                let mut mods = Vec::new();
                if self.starts_expr()? {
                    let cp = self.here()?;
                    let c = self.expr_node("")?;
                    mods.push(Prop {
                        name: "color".into(),
                        pos: cp,
                        value: PropValue::Expr(c),
                    });
                }
                mods.extend(self.modifiers("light_source")?);
                self.expect_sym('}', "or a modifier of `light_source`")?;
                Ok(Object {
                    kind: ObjectKind::Light { position },
                    pos,
                    mods,
                })
            }
            "object" => {
                self.expect_sym('{', "after `object`")?;
                let kind = match self.peek_word()? {
                    Some(n) if matches!(self.lookup(&n), Some(Val::Decl { .. } | Val::Arr(_))) => {
                        let p = self.here()?;
                        match self.value()? {
                            Val::Decl {
                                name,
                                kind: "object",
                            } => ObjectKind::Ident(name),
                            Val::Decl { name, kind } => {
                                return Err(
                                    self.err(p, format!("`{name}` is a {kind}, not an object"))
                                );
                            }
                            o => {
                                return Err(self
                                    .err(p, format!("expected an object, found a {}", o.kind())));
                            }
                        }
                    }
                    Some(n) if is_object_start(&n) => {
                        let o = self.object()?;
                        ObjectKind::Union {
                            merge: false,
                            children: vec![o],
                        }
                    }
                    _ => {
                        let p = self.here()?;
                        let found = match self.peek()? {
                            Some(t) => describe(&t.tok),
                            None => "the end of the file".into(),
                        };
                        return Err(self.err(
                            p,
                            format!("expected the name of a declared object, found {found}"),
                        ));
                    }
                };
                let mods = self.modifiers("object")?;
                self.expect_sym('}', "or a modifier of `object`")?;
                Ok(Object { kind, pos, mods })
            }
            _ => {
                // An object outside the subset: read over, reported where it is used.
                self.skip_args()?;
                Ok(Object {
                    kind: ObjectKind::Unsupported(w.to_string()),
                    pos,
                    mods: Vec::new(),
                })
            }
        }
    }

    fn mesh2(&mut self, pos: Pos) -> Result<Object> {
        self.expect_sym('{', "after `mesh2`")?;
        let mut lists: [Option<Vec<Expr>>; 4] = [None, None, None, None];
        let mut textures: Option<Vec<Block>> = None;
        const NAMES: [&str; 4] = [
            "vertex_vectors",
            "normal_vectors",
            "face_indices",
            "normal_indices",
        ];
        while let Some(w) = self.peek_word()? {
            if let Some(k) = NAMES.iter().position(|n| *n == w) {
                let at = self.here()?;
                if lists[k].is_some() {
                    return Err(self.err(at, format!("`{w}` is given twice in this mesh2")));
                }
                self.next()?;
                lists[k] = Some(self.list(&w)?);
            } else if w == "texture_list" {
                let at = self.here()?;
                if textures.is_some() {
                    return Err(self.err(at, "`texture_list` is given twice in this mesh2"));
                }
                self.next()?;
                textures = Some(self.texture_list()?);
            } else if matches!(w.as_str(), "uv_vectors" | "uv_indices" | "inside_vector") {
                self.next()?;
                if w == "inside_vector" {
                    self.value()?;
                } else {
                    self.skip_braces()?;
                }
            } else {
                break;
            }
        }
        let [v, n, f, ni] = lists;
        let Some(v) = v else {
            let p = self.here()?;
            return Err(self.err(p, "a mesh2 needs vertex_vectors"));
        };
        let Some(f) = f else {
            let p = self.here()?;
            return Err(self.err(p, "a mesh2 needs face_indices"));
        };
        // Texture indices follow their face: split them off (a face keeps the count
        // and its vector; its indices go beside it).
        let mut faces = Vec::with_capacity(f.len());
        let mut face_textures: Vec<Vec<Expr>> = Vec::new();
        for (k, e) in f.into_iter().enumerate() {
            if k > 0 && !matches!(e.kind, ExprKind::Vector(_)) {
                let Some(last) = face_textures.last_mut() else {
                    return Err(self.err(e.pos, "a texture index before the first face"));
                };
                last.push(e);
                continue;
            }
            if k > 0 {
                face_textures.push(Vec::new());
            }
            faces.push(e);
        }
        let with_indices = face_textures.iter().any(|t| !t.is_empty());
        if with_indices && textures.is_none() {
            let p = face_textures.iter().flatten().next().unwrap().pos;
            return Err(self
                .err(
                    p,
                    "texture indices in face_indices, but this mesh2 has no texture_list",
                )
                .with_hint(
                    "give the textures first: texture_list { 2, texture { ... } texture { ... } }",
                ));
        }
        let mods = self.modifiers("mesh2")?;
        self.expect_sym('}', "or a modifier in `mesh2`")?;
        Ok(Object {
            kind: ObjectKind::Mesh2 {
                vertices: v,
                normals: n.unwrap_or_default(),
                faces,
                normal_indices: ni.unwrap_or_default(),
                textures: textures.unwrap_or_default(),
                face_textures: if with_indices {
                    face_textures
                } else {
                    Vec::new()
                },
            },
            pos,
            mods,
        })
    }

    /// `texture_list { count, texture { … } … }` of mesh2.
    fn texture_list(&mut self) -> Result<Vec<Block>> {
        self.expect_sym('{', "after `texture_list`")?;
        let cp = self.here()?;
        let count = match self.value()? {
            Val::F(f) => f,
            o => {
                return Err(self.err(
                    cp,
                    format!(
                        "texture_list starts with the number of textures, found a {}",
                        o.kind()
                    ),
                ));
            }
        };
        self.eat_sym(',')?;
        let mut out = Vec::new();
        while matches!(self.peek_word()?.as_deref(), Some("texture")) {
            let tp = self.next()?.unwrap().pos;
            out.push(texture(self, tp)?);
            self.eat_sym(',')?;
        }
        self.expect_sym('}', "or a texture in `texture_list`")?;
        if count != out.len() as f64 {
            return Err(self.err(
                cp,
                format!("texture_list says {count} textures but lists {}", out.len()),
            ));
        }
        Ok(out)
    }

    /// `{ count, e, e, ... }` of mesh2 (the first expression is the count). A face of
    /// face_indices may carry texture indices after it, which are read over.
    fn list(&mut self, w: &str) -> Result<Vec<Expr>> {
        self.expect_sym('{', &format!("after `{w}`"))?;
        let mut items = Vec::new();
        loop {
            if self.eat_sym('}')? {
                return Ok(items);
            }
            // `14 <-1, -1, -1>`: after the count, `<` opens the first vector (POV-Ray
            // compares with `<` only inside parentheses).
            let no_less = std::mem::replace(&mut self.no_less, true);
            let item = self.expr_node(&format!("in `{w}`"));
            self.no_less = no_less;
            items.push(item?);
            if self.eat_sym(',')? {
                continue;
            }
            if self.starts_expr()? && (items.len() == 1 || (w == "face_indices" && items.len() > 1))
            {
                // The count needs no comma after it; nor do texture_list indices after a
                // face (`<a, b, c> tex`).
                continue;
            }
            self.expect_sym('}', &format!("or `,` in `{w}`"))?;
            return Ok(items);
        }
    }
}
