//! Volume plugins, both directions: `constvolume` (`value`: a float, `<rgb>` or
//! `<spectrum>`, default 1; `to_world` places the unit cube that bounds it) and
//! `gridvolume` (`filename` of a Mitsuba `.vol` grid, read when the scene is bound;
//! `filter_type` trilinear|nearest, `wrap_mode` clamp|repeat|mirror, `use_grid_bbox`,
//! `raw`, `max_value`, `to_world`; `accel` is read and has no effect on the CPU).
//!
//! Reference scenes: Mitsuba's participating_media suite (test_hetero_*), golden/media-grid.
//! (README.md, the plugin table, rows `volume | ...`.)

use super::medium::check_non_negative;
use super::props::{Props, SpecUse};
use super::scene::{Reader, Site};
use super::write::{Use, Writer};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{GridVolume, GridWrap, Volume};
use glam::DMat4;

/// The volume types spektral reads, by XML name.
pub(crate) const PLUGINS: &[(&str, Reader<Volume>)] =
    &[("constvolume", constvolume), ("gridvolume", gridvolume)];

fn to_world(props: &Props) -> Result<DMat4> {
    Ok(props
        .transform("to_world")?
        .map_or(DMat4::IDENTITY, |(m, _)| m))
}

fn constvolume(props: &Props, site: &Site) -> Result<Volume> {
    let value = props.spectrum("value", 1.0, SpecUse::Reflectance)?;
    check_non_negative(&value, props, "value")?;
    let to_world = to_world(props)?;
    props.finish(&["value", "to_world"])?;
    Ok(Volume::Const {
        value,
        to_world,
        span: site.node.span.clone(),
    })
}

fn gridvolume(props: &Props, site: &Site) -> Result<Volume> {
    let Some((name, p)) = props.string("filename")? else {
        return Err(
            Diagnostic::at(&props.span, "volume \"gridvolume\" needs a filename").with_hint(
                "add <string name=\"filename\" value=\"density.vol\"/> (a Mitsuba grid volume)",
            ),
        );
    };
    let path = super::xml::resolve_file(name, &p.base_dir, site.search_paths).ok_or_else(|| {
        Diagnostic::at(
            &p.value_span,
            format!("grid volume file \"{name}\" not found"),
        )
        .with_hint(super::xml::looked_in(name, &p.base_dir, site.search_paths))
    })?;
    let trilinear = match props.string("filter_type")? {
        None | Some(("trilinear", _)) => true,
        Some(("nearest", _)) => false,
        Some((other, p)) => {
            return Err(Diagnostic::at(
                &p.value_span,
                format!("gridvolume filter_type \"{other}\""),
            )
            .with_hint("Mitsuba's filters: trilinear (the default), nearest"));
        }
    };
    let wrap = match props.string("wrap_mode")? {
        None | Some(("clamp", _)) => GridWrap::Clamp,
        Some(("repeat", _)) => GridWrap::Repeat,
        Some(("mirror", _)) => GridWrap::Mirror,
        Some((other, p)) => {
            return Err(
                Diagnostic::at(&p.value_span, format!("gridvolume wrap_mode \"{other}\""))
                    .with_hint("Mitsuba's modes: clamp (the default), repeat, mirror"),
            );
        }
    };
    let use_grid_bbox = props.boolean("use_grid_bbox", false)?;
    let raw = props.boolean("raw", false)?;
    let _accel = props.boolean("accel", true)?;
    let max_value = props.float("max_value")?.map(|(v, _)| v);
    let to_world = to_world(props)?;
    props.finish(&[
        "filename",
        "filter_type",
        "wrap_mode",
        "use_grid_bbox",
        "raw",
        "accel",
        "max_value",
        "to_world",
    ])?;
    Ok(Volume::Grid(Box::new(GridVolume {
        path,
        to_world,
        trilinear,
        wrap,
        use_grid_bbox,
        raw,
        max_value,
        span: site.node.span.clone(),
    })))
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    /// A volume-valued property `name` of a medium.
    pub(crate) fn volume(&mut self, name: &str, v: &Volume, span: &Span) -> Result<()> {
        match v {
            Volume::Value(s) => self.spectrum(name, s, Use::Reflectance, span)?,
            Volume::Const {
                value, to_world, ..
            } => {
                self.open(&format!("<volume type=\"constvolume\" name=\"{name}\">"));
                self.spectrum("value", value, Use::Reflectance, span)?;
                if *to_world != DMat4::IDENTITY {
                    self.matrix("to_world", to_world, span, "the volume's to_world")?;
                }
                self.close("volume");
            }
            Volume::Grid(g) => {
                self.open(&format!("<volume type=\"gridvolume\" name=\"{name}\">"));
                let file = self.file_name(&g.path, span)?;
                self.line(&format!(
                    "<string name=\"filename\" value=\"{}\"/>",
                    super::write::esc(&file)
                ));
                if !g.trilinear {
                    self.line("<string name=\"filter_type\" value=\"nearest\"/>");
                }
                if g.wrap != GridWrap::Clamp {
                    self.line(&format!(
                        "<string name=\"wrap_mode\" value=\"{}\"/>",
                        g.wrap.name()
                    ));
                }
                if g.use_grid_bbox {
                    self.line("<boolean name=\"use_grid_bbox\" value=\"true\"/>");
                }
                if g.raw {
                    self.line("<boolean name=\"raw\" value=\"true\"/>");
                }
                if let Some(m) = g.max_value {
                    self.float("max_value", m, span, "max_value")?;
                }
                if g.to_world != DMat4::IDENTITY {
                    self.matrix("to_world", &g.to_world, span, "the volume's to_world")?;
                }
                self.close("volume");
            }
            Volume::Density(d) => {
                // `convert` bakes these into grids first (bake/density.rs).
                return Err(crate::diag::Diagnostic::at(
                    &d.span,
                    "a POV-Ray media density has no Mitsuba plugin unless baked into a gridvolume",
                )
                .with_hint("spektral convert bakes it; to_mitsuba_xml alone does not"));
            }
        }
        Ok(())
    }
}
