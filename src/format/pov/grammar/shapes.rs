//! The shapes read as a list of values with keywords among them (rules `lathe`, `sor` and
//! `blob` of grammar/pov.ebnf); their values are checked where they are lowered.

use super::*;

/// The functions POV-Ray's julia_fractal names (quaternions take only sqr and cube).
const JULIA_FUNCTIONS: &[&str] = &[
    "sqr",
    "cube",
    "reciprocal",
    "exp",
    "ln",
    "sin",
    "asin",
    "cos",
    "acos",
    "tan",
    "atan",
    "sinh",
    "asinh",
    "cosh",
    "acosh",
    "tanh",
    "atanh",
    "pwr",
];

impl Interp {
    /// `lathe { [linear_spline | quadratic_spline | cubic_spline | bezier_spline] n, <p>… }`
    /// and `sor { n, <p>… }`, then `sturm`, `open` and the object's modifiers.
    pub(super) fn lathe(&mut self, w: &str, pos: Pos) -> Result<Object> {
        let sor = w == "sor";
        self.expect_sym('{', &format!("after `{w}`"))?;
        let mut spline = "linear_spline";
        if !sor {
            while let Some(k) = self.peek_word()? {
                spline = match k.as_str() {
                    "linear_spline" => "linear_spline",
                    "quadratic_spline" => "quadratic_spline",
                    "cubic_spline" => "cubic_spline",
                    "bezier_spline" => "bezier_spline",
                    _ => break,
                };
                self.next()?;
            }
        }
        let mut args = Vec::new();
        // `12, <0, 0>`: a `<` after a number starts the next point.
        self.no_less = true;
        let read = (|| -> Result<()> {
            while self.starts_expr()? {
                args.push(self.expr_node(&format!("in `{w}`"))?);
                self.eat_sym(',')?;
            }
            Ok(())
        })();
        self.no_less = false;
        read?;
        let mut mods = self.modifiers(w)?;
        self.expect_sym('}', &format!("or a modifier of `{w}`"))?;
        // `open` shapes the mesh (no caps): it is read here, not as a modifier.
        let open = mods.iter().any(|m| m.name == "open");
        mods.retain(|m| m.name != "open" && m.name != "sturm");
        Ok(Object {
            kind: ObjectKind::Lathe {
                sor,
                spline,
                args,
                open,
            },
            pos,
            mods,
        })
    }

    /// `blob { threshold T  sphere { c, r, [strength] s … }  cylinder { a, b, r, [strength]
    /// s … }  component s, r, <c>  sturm  hierarchy [bool]  modifiers }`
    pub(super) fn blob(&mut self, pos: Pos) -> Result<Object> {
        self.expect_sym('{', "after `blob`")?;
        let mut threshold = None;
        let mut components = Vec::new();
        while let Some(k) = self.peek_word()? {
            let at = self.here()?;
            match k.as_str() {
                "threshold" => {
                    self.next()?;
                    threshold = Some(self.expr_node("after `threshold`")?);
                }
                "sturm" | "hierarchy" => {
                    self.next()?;
                    if self.starts_expr()? {
                        self.expr_node("")?;
                    }
                }
                "component" => {
                    self.next()?;
                    let mut v = Vec::new();
                    for k in 0..3 {
                        v.push(self.expr_node("in `component` (strength, radius, <centre>)")?);
                        if k < 2 {
                            self.eat_sym(',')?;
                        }
                    }
                    let centre = v.pop().unwrap();
                    let radius = v.pop().unwrap();
                    let strength = v.pop().unwrap();
                    components.push(BlobComponent {
                        cylinder: false,
                        args: vec![centre, radius, strength],
                        mods: Vec::new(),
                        pos: at,
                    });
                }
                "sphere" | "cylinder" => {
                    self.next()?;
                    self.expect_sym('{', &format!("after `{k}` in a blob"))?;
                    let mut args = Vec::new();
                    loop {
                        if matches!(self.peek_word()?.as_deref(), Some("strength")) {
                            self.next()?;
                        }
                        if !self.starts_expr()? {
                            break;
                        }
                        args.push(self.expr_node(&format!("in a blob's `{k}`"))?);
                        self.eat_sym(',')?;
                    }
                    let mods = self.modifiers(&k)?;
                    self.expect_sym('}', &format!("or a modifier of the blob's `{k}`"))?;
                    components.push(BlobComponent {
                        cylinder: k == "cylinder",
                        args,
                        mods,
                        pos: at,
                    });
                }
                _ => break,
            }
        }
        let mods = self.modifiers("blob")?;
        self.expect_sym('}', "or a component or modifier of `blob`")?;
        Ok(Object {
            kind: ObjectKind::Blob {
                threshold,
                components,
            },
            pos,
            mods,
        })
    }

    /// `julia_fractal { <c>  quaternion | hypercomplex  sqr | cube | exp | … | pwr(x, y)
    /// max_iteration N  precision P  slice <n>, d  modifiers }`
    pub(super) fn julia_fractal(&mut self, pos: Pos) -> Result<Object> {
        self.expect_sym('{', "after `julia_fractal`")?;
        let c = self.expr_node("(the 4-D Julia parameter)")?;
        let mut algebra = "quaternion";
        let mut function = ("sqr", pos);
        let (mut max_iteration, mut precision, mut slice) = (None, None, None);
        while let Some(k) = self.peek_word()? {
            let at = self.here()?;
            let name = JULIA_FUNCTIONS.iter().find(|f| **f == k);
            match k.as_str() {
                "quaternion" | "hypercomplex" => {
                    algebra = if k == "quaternion" {
                        "quaternion"
                    } else {
                        "hypercomplex"
                    };
                    self.next()?;
                }
                "max_iteration" => {
                    self.next()?;
                    max_iteration = Some(self.expr_node("after `max_iteration`")?);
                }
                "precision" => {
                    self.next()?;
                    precision = Some(self.expr_node("after `precision`")?);
                }
                "slice" => {
                    self.next()?;
                    let n = self.expr_node("after `slice` (a 4-D normal)")?;
                    self.eat_sym(',')?;
                    let d = self.expr_node("after the slice's normal (its distance)")?;
                    slice = Some((n, d));
                }
                _ if name.is_some() => {
                    self.next()?;
                    function = (name.unwrap(), at);
                    if k == "pwr" {
                        // pwr(re, im): the exponent; the function is refused where lowered.
                        self.expect_sym('(', "after `pwr`")?;
                        self.expr_node("in `pwr(`")?;
                        self.eat_sym(',')?;
                        self.expr_node("in `pwr(`")?;
                        self.expect_sym(')', "after `pwr`'s exponent")?;
                    }
                }
                _ => break,
            }
        }
        let mods = self.modifiers("julia_fractal")?;
        self.expect_sym('}', "or a modifier of `julia_fractal`")?;
        Ok(Object {
            kind: ObjectKind::Julia {
                c,
                algebra,
                function,
                max_iteration,
                precision,
                slice,
            },
            pos,
            mods,
        })
    }

    /// `bicubic_patch { type T [flatness F] [u_steps U] [v_steps V] [accuracy A]
    /// [uv_vectors c1 c2 c3 c4] p00, p01, … p33  modifiers }` (commas optional).
    pub(super) fn bicubic_patch(&mut self, pos: Pos) -> Result<Object> {
        self.expect_sym('{', "after `bicubic_patch`")?;
        let (mut u_steps, mut v_steps) = (None, None);
        let mut points = Vec::new();
        // `v_steps 8 <0, 0, 2>`: a `<` after a number starts the first point.
        self.no_less = true;
        let read = (|| -> Result<()> {
            while let Some(k) = self.peek_word()? {
                match k.as_str() {
                    "type" | "flatness" | "accuracy" => {
                        self.next()?;
                        self.expr_node(&format!("after `{k}`"))?;
                    }
                    "u_steps" => {
                        self.next()?;
                        u_steps = Some(self.expr_node("after `u_steps`")?);
                    }
                    "v_steps" => {
                        self.next()?;
                        v_steps = Some(self.expr_node("after `v_steps`")?);
                    }
                    // The texture's corners for uv_mapping: read over (spektral's
                    // patterns do not follow uv).
                    "uv_vectors" => {
                        self.next()?;
                        for _ in 0..4 {
                            self.expr_node("in `uv_vectors` (four <u, v> corners)")?;
                            self.eat_sym(',')?;
                        }
                    }
                    _ => break,
                }
                self.eat_sym(',')?;
            }
            while self.starts_expr()? {
                points.push(self.expr_node("in `bicubic_patch`")?);
                self.eat_sym(',')?;
            }
            Ok(())
        })();
        self.no_less = false;
        read?;
        let mods = self.modifiers("bicubic_patch")?;
        self.expect_sym('}', "or a modifier of `bicubic_patch`")?;
        Ok(Object {
            kind: ObjectKind::BicubicPatch {
                points,
                u_steps,
                v_steps,
            },
            pos,
            mods,
        })
    }
}

impl Interp {
    /// `isosurface { function { … } | F  [contained_by { box {…} | sphere {…} }]
    /// [threshold T] [accuracy A] [max_gradient G] [evaluate P0, P1, P2] [open]
    /// [max_trace N | all_intersections] [polarity] modifiers }`, the settings in any order.
    pub(super) fn isosurface(&mut self, pos: Pos) -> Result<Object> {
        self.expect_sym('{', "after `isosurface`")?;
        let mut function = None;
        let mut container = None;
        let (mut threshold, mut accuracy, mut max_gradient) = (None, None, None);
        let mut evaluate = None;
        let mut open = false;
        let mut mods = Vec::new();
        loop {
            let at = self.here()?;
            match self.peek_word()?.as_deref() {
                Some("function") => {
                    self.next()?;
                    let Val::Func(f) = self.function_value(at)? else {
                        unreachable!("function_value gives a function")
                    };
                    function = Some((f, at));
                }
                Some("contained_by") => {
                    self.next()?;
                    self.expect_sym('{', "after `contained_by`")?;
                    container = Some(self.object()?);
                    self.expect_sym('}', "after the container of `contained_by`")?;
                }
                Some(k @ ("threshold" | "accuracy" | "max_gradient" | "max_trace")) => {
                    let k = k.to_string();
                    self.next()?;
                    let e = self.expr_node(&format!("after `{k}`"))?;
                    match k.as_str() {
                        "threshold" => threshold = Some(e),
                        "accuracy" => accuracy = Some(e),
                        "max_gradient" => max_gradient = Some(e),
                        // Every crossing is found anyway (CSG walks them all).
                        _ => {}
                    }
                }
                Some("evaluate") => {
                    self.next()?;
                    for k in 0..3 {
                        self.expr_node("in `evaluate P0, P1, P2`")?;
                        if k < 2 {
                            self.eat_sym(',')?;
                        }
                    }
                    evaluate = Some(at);
                }
                Some("all_intersections" | "polarity") => {
                    self.next()?;
                }
                Some("open") => {
                    self.next()?;
                    open = true;
                }
                _ => {
                    let m = self.modifiers("isosurface")?;
                    if m.is_empty() {
                        break;
                    }
                    mods.extend(m);
                }
            }
        }
        self.expect_sym('}', "or a setting or modifier of `isosurface`")?;
        if mods.iter().any(|m| m.name == "open") {
            open = true;
            mods.retain(|m| m.name != "open");
        }
        let Some((f, fpos)) = function else {
            return Err(self
                .err(pos, "an isosurface needs a `function { … }`")
                .with_hint("isosurface { function { x*x + y*y + z*z - 1 } }"));
        };
        self.keep_warnings(f.deferred.clone());
        let function = match &f.compiled {
            Ok(c) => c.clone(),
            Err(e) => return Err(e.clone()),
        };
        Ok(Object {
            kind: ObjectKind::Isosurface(Box::new(Isosurface {
                function,
                function_pos: fpos,
                container,
                threshold,
                accuracy,
                max_gradient,
                evaluate,
                open,
            })),
            pos,
            mods,
        })
    }
}

/// The image types POV-Ray's height_field names before the file (`sys`: the system's
/// format, read here by the file's content).
const HF_TYPES: &[&str] = &[
    "png", "pgm", "ppm", "tga", "gif", "jpeg", "tiff", "sys", "exr", "hdr", "iff", "pot", "bmp",
];

impl Interp {
    /// `height_field { [type] "file" | function W, H { … }  [smooth] [water_level W]
    /// [hierarchy B] modifiers }`, the settings in any order.
    pub(super) fn height_field(&mut self, pos: Pos) -> Result<Object> {
        self.expect_sym('{', "after `height_field`")?;
        let mut kind = None;
        if let Some(w) = self.peek_word()? {
            if w == "function" {
                let fp = self.next()?.map_or(pos, |t| t.pos);
                let source = self.height_function(fp)?;
                return self.height_field_rest(pos, source);
            }
            if HF_TYPES.contains(&w.as_str()) {
                self.next()?;
                kind = Some(w);
            }
        }
        let fp = self.here()?;
        let name = self.string_expr()?;
        if matches!(kind.as_deref(), Some("gif" | "tiff" | "iff" | "pot")) {
            return Err(self
                .err(fp, format!("a {} height field is not in spektral's POV subset", kind.unwrap_or_default()))
                .with_hint("convert the image to PNG (8 or 16 bit grey) and use height_field { png \"…\" }"));
        }
        let Some(file) = self.find_file(&name) else {
            return Err(self
                .err(fp, format!("height field image \"{name}\" not found in the scene's folder or POV-Ray's library path"))
                .with_hint("check the file name, or give -L with the folder that holds it"));
        };
        self.height_field_rest(pos, crate::ir::HeightSource::Image(file))
    }

    /// A height field's settings and modifiers after its source, and its `}`.
    fn height_field_rest(&mut self, pos: Pos, source: crate::ir::HeightSource) -> Result<Object> {
        let mut smooth = false;
        let mut water_level = None;
        let mut mods = Vec::new();
        loop {
            match self.peek_word()?.as_deref() {
                Some("smooth") => {
                    self.next()?;
                    smooth = true;
                }
                Some("water_level") => {
                    self.next()?;
                    water_level = Some(self.expr_node("after `water_level`")?);
                }
                Some("hierarchy") => {
                    self.next()?;
                    if self.starts_expr()? {
                        self.expr_node("after `hierarchy`")?;
                    }
                }
                _ => {
                    let m = self.modifiers("height_field")?;
                    if m.is_empty() {
                        break;
                    }
                    mods.extend(m);
                }
            }
        }
        self.expect_sym('}', "or a setting or modifier of `height_field`")?;
        Ok(Object {
            kind: ObjectKind::HeightField {
                source,
                smooth,
                water_level,
            },
            pos,
            mods,
        })
    }
}
