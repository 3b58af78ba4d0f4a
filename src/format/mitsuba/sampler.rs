//! Sampler plugins: `independent`, `stratified`, `multijitter`, `orthogonal` and `ldsampler`
//! (with Mitsuba's rounding of the sample count), and the sampler of a sensor that has none.
//! spektral renders each with its own pattern (`sample::Pattern`).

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
    ("orthogonal", |p, _| sampler(p, "orthogonal")),
    ("ldsampler", |p, _| sampler(p, "ldsampler")),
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
    let kind = match ty {
        "stratified" | "multijitter" | "orthogonal" => {
            reads.push("jitter");
            let jitter = props.boolean("jitter", true)?;
            match ty {
                "stratified" => SamplerKind::Stratified { jitter },
                "multijitter" => SamplerKind::MultiJitter { jitter },
                _ => {
                    // Mitsuba's orthogonal sampler reads `strength`; spektral builds the
                    // strength-2 array (Mitsuba's default) only.
                    reads.push("strength");
                    let strength = props.int_in("strength", 2, 2, 2)?;
                    debug_assert_eq!(strength, 2);
                    SamplerKind::Orthogonal { jitter }
                }
            }
        }
        "ldsampler" => SamplerKind::LowDiscrepancy,
        _ => SamplerKind::Independent,
    };
    let sample_count = u32::try_from(kind.round_sample_count(requested)).map_err(|_| {
        Diagnostic::at(
            &props.span,
            format!("sample_count {requested} is too large"),
        )
    })?;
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
            SamplerKind::Orthogonal { .. } => self.open("<sampler type=\"orthogonal\">"),
            SamplerKind::LowDiscrepancy => self.open("<sampler type=\"ldsampler\">"),
            // Mitsuba has no Sobol sampler: its (0,2)-sequence sampler is the nearest.
            SamplerKind::Sobol => self.open("<sampler type=\"ldsampler\">"),
        }
        if let SamplerKind::Stratified { jitter: false }
        | SamplerKind::MultiJitter { jitter: false }
        | SamplerKind::Orthogonal { jitter: false } = sm.kind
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
