//! Sampler plugins: `independent`, `stratified`, `multijitter` (with Mitsuba's rounding of
//! the sample count), and the sampler of a sensor that has none.

use super::defaults::DEFAULT_SAMPLE_COUNT;
use super::props::Props;
use super::scene::Reader;
use super::write::Writer;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{Sampler, SamplerKind};

/// The sampler types spektral reads, by XML name.
pub(crate) const PLUGINS: &[(&str, Reader<Sampler>)] = &[
    ("independent", |p, _| sampler(p, "independent")),
    ("stratified", |p, _| sampler(p, "stratified")),
    ("multijitter", |p, _| sampler(p, "multijitter")),
];

pub(crate) fn default_sampler() -> Sampler {
    Sampler {
        kind: SamplerKind::Independent,
        sample_count: DEFAULT_SAMPLE_COUNT,
        seed: 0,
    }
}

fn sampler(props: &Props, ty: &str) -> Result<Sampler> {
    let requested = props.int_in(
        "sample_count",
        DEFAULT_SAMPLE_COUNT as i64,
        1,
        u32::MAX as i64,
    )? as u32;
    let seed = props.int_in("seed", 0, 0, i64::MAX)? as u64;
    let mut reads = vec!["sample_count", "seed"];
    let (kind, sample_count) = match ty {
        "stratified" | "multijitter" => {
            reads.push("jitter");
            let jitter = props.boolean("jitter", true)?;
            let n = requested as u64;
            let rounded = if ty == "stratified" {
                // Mitsuba rounds up to the next square.
                let r = (n as f64).sqrt().ceil() as u64;
                let r = if (r - 1) * (r - 1) >= n { r - 1 } else { r };
                r * r
            } else {
                // Mitsuba: ⌊√n⌋ columns, as many rows as needed.
                let a = ((n as f64).sqrt().floor() as u64).max(1);
                let a = if (a + 1) * (a + 1) <= n { a + 1 } else { a };
                n.div_ceil(a) * a
            };
            let rounded = u32::try_from(rounded).map_err(|_| {
                Diagnostic::at(&props.span, format!("sample_count {n} is too large"))
            })?;
            let kind = if ty == "stratified" {
                SamplerKind::Stratified { jitter }
            } else {
                SamplerKind::MultiJitter { jitter }
            };
            (kind, rounded)
        }
        _ => (SamplerKind::Independent, requested),
    };
    props.finish(&reads)?;
    Ok(Sampler {
        kind,
        sample_count,
        seed,
    })
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    /// The sampler, inside the sensor (`span`, where its errors point).
    pub(crate) fn sampler(&mut self, sm: &Sampler, span: &Span) -> Result<()> {
        match sm.kind {
            SamplerKind::Independent => self.open("<sampler type=\"independent\">"),
            SamplerKind::Stratified { .. } => self.open("<sampler type=\"stratified\">"),
            SamplerKind::MultiJitter { .. } => self.open("<sampler type=\"multijitter\">"),
        }
        if let SamplerKind::Stratified { jitter: false }
        | SamplerKind::MultiJitter { jitter: false } = sm.kind
        {
            self.line("<boolean name=\"jitter\" value=\"false\"/>");
        }
        self.line(&format!(
            "<integer name=\"sample_count\" value=\"{}\"/>",
            sm.sample_count
        ));
        if sm.seed > u32::MAX as u64 {
            return Err(Diagnostic::at(
                span,
                format!(
                    "sampler seed {} is out of Mitsuba's range [0, {}]",
                    sm.seed,
                    u32::MAX
                ),
            ));
        }
        self.line(&format!("<integer name=\"seed\" value=\"{}\"/>", sm.seed));
        self.close("sampler");
        Ok(())
    }
}
