//! BSDF plugins, one file per plugin holding both directions (`read`: properties → `ir::Bsdf`,
//! `write`: `ir::Bsdf` → XML) with the plugin's README row as its doc comment; `common`
//! holds what several of them share.
//!
//! Adding a BSDF: its file here with `read` and `write`, one line in [`PLUGINS`] (its XML
//! name, which is also what the parser accepts and `supported_plugins` lists), one arm in
//! [`write`] for its IR variant, and its README row.

mod blendbsdf;
mod bumpmap;
mod circular;
mod common;
mod conductor;
mod dielectric;
mod diffuse;
mod fluorescent;
mod hair;
mod mask;
mod normalmap;
mod null;
mod plastic;
mod polarizer;
mod pplastic;
mod principled;
mod principledthin;
mod retarder;
mod roughconductor;
mod roughdielectric;
mod roughplastic;
mod thindielectric;
mod twosided;

use super::props::Props;
use super::write::Writer;
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// The BSDF types spektral reads, by XML name (in the order error hints list them).
pub(crate) const PLUGINS: &[(&str, fn(&Props) -> Result<Bsdf>)] = &[
    ("diffuse", diffuse::read),
    ("dielectric", dielectric::read),
    ("conductor", conductor::read),
    ("twosided", twosided::read),
    ("mask", mask::read),
    ("bumpmap", bumpmap::read),
    ("normalmap", normalmap::read),
    ("roughconductor", roughconductor::read),
    ("roughdielectric", roughdielectric::read),
    ("thindielectric", thindielectric::read),
    ("plastic", plastic::read),
    ("roughplastic", roughplastic::read),
    ("pplastic", pplastic::read),
    ("blendbsdf", blendbsdf::read),
    ("polarizer", polarizer::read),
    ("retarder", retarder::read),
    ("fluorescent", fluorescent::read),
    ("principled", principled::read),
    ("principledthin", principledthin::read),
    ("null", null::read),
    ("hair", hair::read),
    ("circular", circular::read),
];

/// Writes a BSDF: each IR variant to the plugin that writes it.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    match b {
        Bsdf::Diffuse { .. } => diffuse::write(w, b, span),
        Bsdf::Dielectric { .. } => dielectric::write(w, b, span),
        Bsdf::Hair(_) => hair::write(w, b, span),
        Bsdf::Circular { .. } => circular::write(w, b, span),
        Bsdf::Conductor { .. } => conductor::write(w, b, span),
        Bsdf::TwoSided { .. } => twosided::write(w, b, span),
        Bsdf::Mask { .. } => mask::write(w, b, span),
        Bsdf::BumpMap { .. } => bumpmap::write(w, b, span),
        Bsdf::NormalMap { .. } => normalmap::write(w, b, span),
        Bsdf::PatternNormal {
            normal,
            span: at,
            nested,
            ..
        } => {
            // A baked bump map would need the object's uv, which POV shapes do not carry.
            w.note(
                at,
                format!(
                    "POV-Ray's `normal {{ {} }}` is left out: Mitsuba has no procedural 3-D bump map (its bumpmap reads a uv texture); the surface is smooth",
                    normal.pattern.name()
                ),
            );
            write(w, nested, span)
        }
        Bsdf::RoughConductor { .. } => roughconductor::write(w, b, span),
        Bsdf::RoughDielectric { .. } => roughdielectric::write(w, b, span),
        Bsdf::ThinDielectric { .. } => thindielectric::write(w, b, span),
        Bsdf::Plastic { .. } => plastic::write(w, b, span),
        Bsdf::RoughPlastic { .. } => roughplastic::write(w, b, span),
        Bsdf::PolarizedPlastic { .. } => pplastic::write(w, b, span),
        Bsdf::Blend { .. } => blendbsdf::write(w, b, span),
        Bsdf::Polarizer { .. } => polarizer::write(w, b, span),
        Bsdf::Retarder { .. } => retarder::write(w, b, span),
        Bsdf::Fluorescent(_) => fluorescent::write(w, b, span),
        Bsdf::Principled(_) => principled::write(w, b, span),
        Bsdf::PrincipledThin(_) => principledthin::write(w, b, span),
        Bsdf::Null => null::write(w, b, span),
    }
}
