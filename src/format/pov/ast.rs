//! The scene as `grammar` leaves it: directives have run, macros are expanded, and every
//! expression is a value (a number, a vector, a string, or the name of a declared object,
//! texture, ... emitted before as a `Declare` item). `eval` and the lowering modules turn it
//! into the IR.
//!
//! Positions are [`Pos`]: global byte offsets into the files read (`source::Sources`), so a
//! node made by a macro in an include file points at that file's line.

/// Where a node starts: a global offset (see `source::Sources`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pos(pub usize);

#[derive(Clone, Debug, PartialEq)]
pub struct File {
    pub items: Vec<Item>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    Declare {
        name: String,
        local: bool,
        value: DeclValue,
        pos: Pos,
    },
    /// `#default { texture / pigment / finish }`: what objects without one get.
    Default(Block),
    Camera(Block),
    Background(Block),
    /// `sky_sphere { pigment { ... } }`.
    SkySphere(Block),
    GlobalSettings(Block),
    /// `fog { ... }`: POV-Ray's fog along camera rays (`fog.rs`).
    Fog(Block),
    /// `media { ... }` at the top level: the atmosphere, a medium around the camera.
    Media(Block),
    Object(Object),
    /// A construct outside the subset, skipped over by the parser so that `eval` can
    /// report it (or, with `skip_unsupported`, warn and go on).
    Unsupported {
        what: String,
        pos: Pos,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub enum DeclValue {
    Object(Object),
    Texture(Block),
    Pigment(Block),
    Normal(Block),
    Finish(Block),
    Interior(Block),
    Media(Block),
    Material(Block),
    Transform(Block),
    Camera(Block),
    /// `sky_sphere { ... }`, lowered where it is used (a later `sky_sphere { Name ... }`
    /// adds to it).
    SkySphere(Block),
    Expr(Expr),
    Unsupported {
        what: String,
        pos: Pos,
    },
}

/// A keyword block such as `finish { ambient 1 diffuse 0 }`: an optional leading value
/// (an identifier to start from, a colour, a light's position), then properties in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    pub keyword: &'static str,
    pub pos: Pos,
    pub base: Option<Expr>,
    pub props: Vec<Prop>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Prop {
    pub name: String,
    pub pos: Pos,
    pub value: PropValue,
}

#[derive(Clone, Debug, PartialEq)]
pub enum PropValue {
    /// A bare keyword (`no_shadow`, `open`, `spotlight`, `metallic` without a number).
    Flag,
    Expr(Expr),
    /// Several expressions (`checker c1, c2`; `reflection { c1, c2 }`).
    List(Vec<Expr>),
    Block(Block),
    /// `transform Name` without braces.
    Ident(String),
    /// `color_map`, `pigment_map`, `texture_map`: (value, entry) in order; a colour map's
    /// entries are blocks named `color` whose base is the colour.
    Map(Vec<(f64, Block)>),
    /// A POV construct spektral reads and leaves out with a note (bump mapping, radiosity
    /// settings, ...): `eval` says what is lost.
    Noted,
    /// The objects of `clipped_by { }` / `bounded_by { }`.
    Objects(Vec<Object>),
    /// A pattern in `normal { }`: its own argument (gradient's vector), the normals listed
    /// after checker, hexagon or brick, and the bump size written after it.
    NormalPattern {
        arg: Option<Expr>,
        normals: Vec<Block>,
        bump_size: Option<Expr>,
    },
    /// `function { … }` as a pattern (`pigment { function { x } color_map { … } }`),
    /// compiled where it is read.
    Function(std::sync::Arc<crate::pattern::function::Function>),
    Unsupported,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    pub kind: ObjectKind,
    pub pos: Pos,
    /// Modifiers in the order written: transforms, texture, pigment, finish, ...
    pub mods: Vec<Prop>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ObjectKind {
    /// sphere, box, plane, cylinder, cone, torus, disc, triangle, smooth_triangle with their
    /// comma-separated arguments (their count is checked by `object`).
    Primitive { name: &'static str, args: Vec<Expr> },
    /// `object { Name ... }`
    Ident(String),
    /// union and merge (a merge is lowered as a CSG region: its inner surfaces removed).
    Union { merge: bool, children: Vec<Object> },
    /// `difference` and `intersection` (`op`), with their members in order.
    Csg {
        op: &'static str,
        children: Vec<Object>,
    },
    /// `mesh { triangle {..} smooth_triangle {..} ... }`
    Mesh(Vec<Object>),
    /// `prism { [sweep] [spline] height1, height2, n, points… }`; `open` leaves out the caps.
    Prism {
        conic: bool,
        spline: &'static str,
        args: Vec<Expr>,
        open: bool,
    },
    /// `lathe { [spline] n, points… }` or `sor { n, points… }` (`sor` true); `open` leaves
    /// out a sor's caps.
    Lathe {
        sor: bool,
        spline: &'static str,
        args: Vec<Expr>,
        open: bool,
    },
    /// `bicubic_patch { type T [flatness F] [u_steps U] [v_steps V] 16 points }`: the
    /// points row by row, and the steps as written.
    BicubicPatch {
        points: Vec<Expr>,
        u_steps: Option<Expr>,
        v_steps: Option<Expr>,
    },
    /// `blob { threshold T  sphere {…} cylinder {…} component … }`
    Blob {
        threshold: Option<Expr>,
        components: Vec<BlobComponent>,
    },
    Mesh2 {
        vertices: Vec<Expr>,
        normals: Vec<Expr>,
        faces: Vec<Expr>,
        normal_indices: Vec<Expr>,
        /// `texture_list`, and each face's indices into it (one, or one per corner),
        /// empty when no face has any.
        textures: Vec<Block>,
        face_textures: Vec<Vec<Expr>>,
    },
    /// `text { ttf "font" "string" thickness, offset }` with the font file found.
    Text {
        font: std::path::PathBuf,
        text: String,
        thickness: Expr,
        offset: Expr,
    },
    /// `isosurface { function { … } contained_by { … } threshold … }`.
    Isosurface(Box<Isosurface>),
    /// `height_field { [png | pgm | ppm | tga | jpeg | …] "file"  [smooth]  [water_level W] }`
    /// with the image file found (beside the scene or on POV-Ray's library path), or
    /// `height_field { function W, H { … } … }` with its function compiled.
    HeightField {
        source: crate::ir::HeightSource,
        smooth: bool,
        water_level: Option<Expr>,
    },
    /// `julia_fractal { <c> [algebra] [function] [max_iteration N] [precision P]
    /// [slice <n>, d] }`: the algebra and function as named (with the function's place).
    Julia {
        c: Expr,
        algebra: &'static str,
        function: (&'static str, Pos),
        max_iteration: Option<Expr>,
        precision: Option<Expr>,
        slice: Option<(Expr, Expr)>,
    },
    /// `light_source { position, colour, modifiers }`; the colour is the first modifier.
    Light { position: Expr },
    /// A construct outside the subset (difference, isosurface, ...), skipped.
    Unsupported(String),
}

/// An isosurface as read: its function compiled (`grammar/function.rs`), its container
/// (a box or sphere object, `None`: POV-Ray's box {-1, 1}) and its settings as written.
#[derive(Clone, Debug, PartialEq)]
pub struct Isosurface {
    pub function: std::sync::Arc<crate::pattern::function::Function>,
    pub function_pos: Pos,
    pub container: Option<Object>,
    pub threshold: Option<Expr>,
    pub accuracy: Option<Expr>,
    pub max_gradient: Option<Expr>,
    /// `evaluate P0, P1, P2` (POV-Ray's adaptive max_gradient), where it was written.
    pub evaluate: Option<Pos>,
    pub open: bool,
}

/// One component of a blob: `sphere { centre, radius, [strength] s  modifiers }` (args
/// centre, radius, strength) or `cylinder { end1, end2, radius, [strength] s  modifiers }`.
#[derive(Clone, Debug, PartialEq)]
pub struct BlobComponent {
    pub cylinder: bool,
    pub args: Vec<Expr>,
    pub mods: Vec<Prop>,
    pub pos: Pos,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorKw {
    /// `color <..>` or `color Name`: up to 5 components r, g, b, filter, transmit.
    Plain,
    Rgb,
    Rgbf,
    Rgbt,
    Rgbft,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub pos: Pos,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    Num(f64),
    /// `"N-BK7"`: a string, for spektral's catalogue names (interior ior, pigment spectrum,
    /// finish conductor).
    Str(String),
    Vector(Vec<Expr>),
    Ident(String),
    Neg(Box<Expr>),
    Bin(BinOp, Box<Expr>, Box<Expr>),
    Call(String, Vec<Expr>),
    /// `.x`, `.y`, `.z`, `.red`, ... of a vector or colour.
    Dot(Box<Expr>, String),
    /// `rgb <..>`, `color Red filter 0.5`, ...: components override after the value.
    Color {
        kw: ColorKw,
        value: Option<Box<Expr>>,
        overrides: Vec<(String, Expr)>,
    },
}
