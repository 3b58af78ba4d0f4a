//! Re-radiation (Donaldson) matrices: the BFC-450 text format of bispectral fluorescence
//! measurements, and a parametric model a scene can ship without a file.
//!
//! A matrix `M[e][x]` gives, for light arriving at excitation wavelength `x` (a bin of
//! width Δx), the radiance factor leaving at emission wavelength `e`. The diagonal
//! (`x == e`) is the ordinary reflectance; off-diagonal entries are fluorescence
//! (re-emission at another wavelength). Under an illuminant `S`, the total radiance factor
//! is `β(e) = Σ_x M[e][x] S(x) / S(e)`.
//!
//! The BFC-450 layout: free header lines (the first two name the format), then a line
//! `e_min e_max e_step n_x x_min x_step` (emission range and step, number of excitation
//! columns, excitation start and step), a line `r:c:` followed by the `n_x` excitation
//! wavelengths, and one row per emission wavelength: the wavelength, then `n_x` values.
//! A line `EOD` ends the data. Small negative values are measurement noise and are
//! clamped to 0.

use std::fmt;

/// The largest matrix accepted (rows × columns), checked before allocating.
const MAX_CELLS: usize = 1 << 20;

/// The most excitation columns (and emission rows) accepted: every shading call walks the
/// columns of a row, so a 1 × 2^20 matrix made an 8×8 render take seconds. 1024 columns is a
/// 0.5 nm grid over the visible range, finer than any measured matrix.
pub const MAX_SIDE: usize = 1024;

/// A re-radiation matrix on regular emission and excitation grids (wavelengths in nm).
#[derive(Debug, Clone, PartialEq)]
pub struct Reradiation {
    pub emission_min: f32,
    pub emission_step: f32,
    pub n_emission: usize,
    pub excitation_min: f32,
    pub excitation_step: f32,
    pub n_excitation: usize,
    /// Row-major `[emission][excitation]`, every entry ≥ 0.
    pub m: Vec<f32>,
}

/// A malformed BFC file: where (1-based line and column) and what.
#[derive(Debug, Clone, PartialEq)]
pub struct BfcError {
    pub line: usize,
    pub col: usize,
    pub message: String,
}

impl fmt::Display for BfcError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}: {}", self.line, self.col, self.message)
    }
}

impl std::error::Error for BfcError {}

/// Whitespace-separated tokens of a line with their 1-based columns (in characters).
fn tokens(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start: Option<(usize, usize)> = None; // (byte, col)
    for (col0, (byte, ch)) in line.char_indices().enumerate() {
        if ch.is_whitespace() {
            if let Some((b, c)) = start.take() {
                out.push((c, &line[b..byte]));
            }
        } else if start.is_none() {
            start = Some((byte, col0 + 1));
        }
    }
    if let Some((b, c)) = start {
        out.push((c, &line[b..]));
    }
    out
}

fn number(line: usize, col: usize, tok: &str, what: &str) -> Result<f64, BfcError> {
    match tok.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(BfcError {
            line,
            col,
            message: format!("malformed number `{tok}` for {what}"),
        }),
    }
}

/// Parses BFC-450 text.
pub fn parse_bfc(text: &str) -> Result<Reradiation, BfcError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let lines: Vec<&str> = text.lines().collect();
    let err = |line: usize, col: usize, message: String| BfcError { line, col, message };
    // The size line: the first line of exactly six numbers.
    let mut size_at = None;
    for (i, l) in lines.iter().enumerate() {
        let t = tokens(l);
        if t.len() == 6 && t.iter().all(|(_, s)| s.parse::<f64>().is_ok()) {
            size_at = Some(i);
            break;
        }
        if t.first().is_some_and(|(_, s)| s.starts_with("r:c:")) {
            return Err(err(
                i + 1,
                1,
                "`r:c:` before the size line `e_min e_max e_step n_x x_min x_step`".into(),
            ));
        }
    }
    let Some(si) = size_at else {
        return Err(err(
            lines.len().max(1),
            1,
            "no size line `e_min e_max e_step n_x x_min x_step`".into(),
        ));
    };
    let ln = si + 1;
    let t = tokens(lines[si]);
    let v: Vec<f64> = t
        .iter()
        .map(|(c, s)| number(ln, *c, s, "the size line"))
        .collect::<Result<_, _>>()?;
    let (e_min, e_max, e_step, n_x, x_min, x_step) = (v[0], v[1], v[2], v[3], v[4], v[5]);
    if !(e_step > 0.0) || e_max < e_min {
        return Err(err(
            ln,
            t[2].0,
            "emission step must be > 0 and max ≥ min".into(),
        ));
    }
    if !(x_step > 0.0) {
        return Err(err(ln, t[5].0, "excitation step must be > 0".into()));
    }
    if n_x < 1.0 || n_x.fract() != 0.0 || n_x > MAX_CELLS as f64 {
        return Err(err(ln, t[3].0, format!("bad excitation count {n_x}")));
    }
    let n_x = n_x as usize;
    let n_e_f = ((e_max - e_min) / e_step).round() + 1.0;
    if n_e_f * n_x as f64 > MAX_CELLS as f64 {
        return Err(err(
            ln,
            1,
            format!("matrix {n_e_f} × {n_x} is larger than {MAX_CELLS} cells"),
        ));
    }
    if n_x > MAX_SIDE {
        return Err(err(
            ln,
            t[3].0,
            format!("{n_x} excitation columns, more than the {MAX_SIDE} spektral accepts"),
        ));
    }
    if n_e_f > MAX_SIDE as f64 {
        return Err(err(
            ln,
            t[0].0,
            format!("{n_e_f} emission rows, more than the {MAX_SIDE} spektral accepts"),
        ));
    }
    // Wavelengths are kept in f32: refuse what would overflow it (or mean nothing).
    for k in [0, 1, 2, 4, 5] {
        if v[k].abs() > 1e6 {
            return Err(err(
                ln,
                t[k].0,
                format!("wavelength {} nm is out of range (at most 1e6)", t[k].1),
            ));
        }
    }
    let n_e = n_e_f as usize;
    // The `r:c:` line.
    let mut i = si + 1;
    while i < lines.len() && tokens(lines[i]).is_empty() {
        i += 1;
    }
    if i >= lines.len() {
        return Err(err(i.max(1), 1, "missing `r:c:` line".into()));
    }
    let t = tokens(lines[i]);
    if !t[0].1.starts_with("r:c:") {
        return Err(err(
            i + 1,
            t[0].0,
            format!("expected `r:c:`, found `{}`", t[0].1),
        ));
    }
    let mut xs: Vec<(usize, &str)> = Vec::new();
    let rest = &t[0].1[4..];
    if !rest.is_empty() {
        xs.push((t[0].0 + 4, rest));
    }
    xs.extend_from_slice(&t[1..]);
    if xs.len() != n_x {
        return Err(err(
            i + 1,
            1,
            format!(
                "`r:c:` lists {} excitation wavelengths, the size line says {n_x}",
                xs.len()
            ),
        ));
    }
    for (k, (c, s)) in xs.iter().enumerate() {
        let x = number(i + 1, *c, s, "an excitation wavelength")?;
        let want = x_min + k as f64 * x_step;
        if (x - want).abs() > 1e-3 * x_step {
            return Err(err(
                i + 1,
                *c,
                format!("excitation wavelength {x} should be {want} (start + k·step)"),
            ));
        }
    }
    let mut m = vec![0.0f32; n_e * n_x];
    let mut row = 0;
    for (j, l) in lines.iter().enumerate().skip(i + 1) {
        let t = tokens(l);
        if t.is_empty() {
            continue;
        }
        if t[0].1.eq_ignore_ascii_case("EOD") {
            break;
        }
        if row >= n_e {
            return Err(err(j + 1, t[0].0, format!("more than {n_e} emission rows")));
        }
        let e = number(j + 1, t[0].0, t[0].1, "an emission wavelength")?;
        let want = e_min + row as f64 * e_step;
        if (e - want).abs() > 1e-3 * e_step {
            return Err(err(
                j + 1,
                t[0].0,
                format!("emission wavelength {e} should be {want}"),
            ));
        }
        if t.len() != n_x + 1 {
            return Err(err(
                j + 1,
                t.last().map_or(1, |x| x.0),
                format!("row has {} values, expected {n_x}", t.len() - 1),
            ));
        }
        for (k, (c, s)) in t[1..].iter().enumerate() {
            let v = number(j + 1, *c, s, "a matrix entry")?;
            if !(v.abs() <= super::MAX_VALUE) {
                return Err(err(
                    j + 1,
                    *c,
                    format!(
                        "matrix entry {s} is outside what spektral computes with (at most {:e} in size)",
                        super::MAX_VALUE
                    ),
                ));
            }
            m[row * n_x + k] = v.max(0.0) as f32;
        }
        row += 1;
    }
    if row != n_e {
        return Err(err(
            lines.len().max(1),
            1,
            format!("{row} emission rows, expected {n_e}"),
        ));
    }
    Ok(Reradiation {
        emission_min: e_min as f32,
        emission_step: e_step as f32,
        n_emission: n_e,
        excitation_min: x_min as f32,
        excitation_step: x_step as f32,
        n_excitation: n_x,
        m,
    })
}

/// The parametric model: Gaussian excitation and emission bands, quantum yield, plus
/// an ordinary diffuse reflectance on the diagonal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parametric {
    /// Excitation band centre and standard deviation, nm.
    pub excitation: f32,
    pub excitation_width: f32,
    /// Emission band centre and standard deviation, nm (Stokes-shifted: > excitation).
    pub emission: f32,
    pub emission_width: f32,
    /// Fraction of absorbed energy re-emitted, in [0, 1].
    pub quantum_yield: f32,
}

/// The `fluorescent` bsdf's defaults (XML and POV): a near-UV band re-emitted as blue.
impl Default for Parametric {
    fn default() -> Self {
        Parametric {
            excitation: 380.0,
            excitation_width: 10.0,
            emission: 450.0,
            emission_width: 20.0,
            quantum_yield: 0.8,
        }
    }
}

/// The default diagonal reflectance of the parametric model.
pub const DEFAULT_REFLECTANCE: f64 = 0.5;

/// The grid the parametric model is built on (nm): 2 nm steps over the visible range.
pub const PARAMETRIC_MIN: f32 = 360.0;
pub const PARAMETRIC_MAX: f32 = 830.0;
pub const PARAMETRIC_STEP: f32 = 2.0;

impl Parametric {
    /// Checks the ranges; the message names the offending parameter.
    pub fn validate(&self) -> Result<(), String> {
        let finite = [
            self.excitation,
            self.excitation_width,
            self.emission,
            self.emission_width,
            self.quantum_yield,
        ]
        .iter()
        .all(|x| x.is_finite());
        if !finite {
            return Err("fluorescence parameters must be finite".into());
        }
        if !(self.excitation_width > 0.0) || !(self.emission_width > 0.0) {
            return Err("excitation_width and emission_width must be > 0".into());
        }
        if !(0.0..=1.0).contains(&self.quantum_yield) {
            return Err(format!(
                "quantum_yield must be in [0, 1], got {}",
                self.quantum_yield
            ));
        }
        if self.emission <= self.excitation {
            return Err(format!(
                "emission ({}) must be Stokes-shifted to a longer wavelength than excitation ({})",
                self.emission, self.excitation
            ));
        }
        Ok(())
    }

    /// Absorptance shape at λ (peak 1 at the excitation centre).
    pub fn absorption(&self, lambda: f32) -> f32 {
        let d = (lambda - self.excitation) / self.excitation_width;
        (-0.5 * d * d).exp()
    }

    /// Builds the matrix on the parametric grid with `reflectance(λ)` on the diagonal. For
    /// every excitation column, the re-emitted energy Σ_e M[e][x]·Δe/Δx is
    /// `q·a(x)·(1 − r(x))` ≤ `q·(1 − r(x))`: energy absorbed (not reflected) is at most
    /// re-emitted, times the quantum yield. Emission only goes to λ_e > λ_x (Stokes).
    pub fn matrix(&self, reflectance: impl Fn(f32) -> f32) -> Reradiation {
        let step = PARAMETRIC_STEP;
        let n = ((PARAMETRIC_MAX - PARAMETRIC_MIN) / step).round() as usize + 1;
        let lam = |k: usize| PARAMETRIC_MIN + k as f32 * step;
        let emission_shape: Vec<f32> = (0..n)
            .map(|k| {
                let d = (lam(k) - self.emission) / self.emission_width;
                (-0.5 * d * d).exp()
            })
            .collect();
        let mut m = vec![0.0f32; n * n];
        for x in 0..n {
            let r = reflectance(lam(x)).clamp(0.0, 1.0);
            m[x * n + x] = r;
            let budget = self.quantum_yield * self.absorption(lam(x)) * (1.0 - r);
            // Normalise the emission band over the wavelengths longer than λ_x.
            let total: f32 = emission_shape[x + 1..].iter().sum();
            if total <= 0.0 || budget <= 0.0 {
                continue;
            }
            for e in x + 1..n {
                // Equal grids: Δe/Δx = 1, so the column sum is the energy fraction.
                m[e * n + x] = budget * emission_shape[e] / total;
            }
        }
        Reradiation {
            emission_min: PARAMETRIC_MIN,
            emission_step: step,
            n_emission: n,
            excitation_min: PARAMETRIC_MIN,
            excitation_step: step,
            n_excitation: n,
            m,
        }
    }
}

/// One wavelength-changing scattering choice at an emission wavelength.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExcitationSample {
    /// The wavelength the path continues at (λ_o itself for plain reflection).
    pub lambda: f32,
    /// M(λ_o, λ_i)/p(λ_i) (with the bin density); equals the row total.
    pub weight: f32,
    /// Whether the sample is the diagonal (plain reflection, wavelength unchanged).
    pub reflected: bool,
}

impl Reradiation {
    pub fn at(&self, e: usize, x: usize) -> f32 {
        self.m[e * self.n_excitation + x]
    }

    pub fn emission_lambda(&self, e: usize) -> f32 {
        self.emission_min + e as f32 * self.emission_step
    }

    pub fn excitation_lambda(&self, x: usize) -> f32 {
        self.excitation_min + x as f32 * self.excitation_step
    }

    /// The excitation column of the diagonal of emission row `e`, if any.
    fn diagonal_column(&self, e: usize) -> Option<usize> {
        let l = self.emission_lambda(e);
        let k = ((l - self.excitation_min) / self.excitation_step).round();
        if k < 0.0 || k >= self.n_excitation as f32 {
            return None;
        }
        let k = k as usize;
        ((self.excitation_lambda(k) - l).abs() < 1e-3 * self.excitation_step).then_some(k)
    }

    /// The two emission rows around λ and the interpolation weight of the second.
    fn rows(&self, lambda: f32) -> (usize, usize, f32) {
        let t = ((lambda - self.emission_min) / self.emission_step)
            .clamp(0.0, (self.n_emission - 1) as f32);
        let a = (t.floor() as usize).min(self.n_emission - 1);
        let b = (a + 1).min(self.n_emission - 1);
        (a, b, t - a as f32)
    }

    /// The ordinary reflectance at λ (the diagonal, interpolated; clamped at the ends).
    pub fn reflectance(&self, lambda: f32) -> f32 {
        let (a, b, t) = self.rows(lambda);
        let d = |e| self.diagonal_column(e).map_or(0.0, |x| self.at(e, x));
        d(a) * (1.0 - t) + d(b) * t
    }

    /// Whether λ lies inside the emission range (outside, only the clamped diagonal
    /// reflectance applies).
    fn in_emission_range(&self, lambda: f32) -> bool {
        let max = self.emission_lambda(self.n_emission - 1);
        lambda >= self.emission_min - 0.5 * self.emission_step
            && lambda <= max + 0.5 * self.emission_step
    }

    /// The fluorescent (off-diagonal) weight of excitation column `x` at λ.
    fn fluor(&self, lambda: f32, x: usize) -> f32 {
        if !self.in_emission_range(lambda) {
            return 0.0;
        }
        let (a, b, t) = self.rows(lambda);
        let off = |e: usize| {
            if self.diagonal_column(e) == Some(x) {
                0.0
            } else {
                self.at(e, x)
            }
        };
        off(a) * (1.0 - t) + off(b) * t
    }

    /// Total radiance factor of the row at λ: reflectance plus every fluorescent column.
    pub fn row_total(&self, lambda: f32) -> f32 {
        self.reflectance(lambda)
            + (0..self.n_excitation)
                .map(|x| self.fluor(lambda, x))
                .sum::<f32>()
    }

    /// Density f(λ_o, λ_i) per nm of excitation, off-diagonal part only.
    pub fn fluorescence_density(&self, lambda_o: f32, lambda_i: f32) -> f32 {
        let k = ((lambda_i - self.excitation_min) / self.excitation_step).round();
        if k < 0.0 || k >= self.n_excitation as f32 {
            return 0.0;
        }
        self.fluor(lambda_o, k as usize) / self.excitation_step
    }

    /// Samples the excitation wavelength for a path at emission wavelength λ_o, with `u`
    /// in [0, 1)² (one number picks the column, the other the position in its bin).
    pub fn sample_excitation(&self, lambda_o: f32, u: [f32; 2]) -> Option<ExcitationSample> {
        let total = self.row_total(lambda_o);
        if !(total > 0.0) {
            return None;
        }
        let mut target = u[0] * total;
        let r = self.reflectance(lambda_o);
        if target < r {
            return Some(ExcitationSample {
                lambda: lambda_o,
                weight: total,
                reflected: true,
            });
        }
        target -= r;
        let mut last = None;
        for x in 0..self.n_excitation {
            let w = self.fluor(lambda_o, x);
            if w <= 0.0 {
                continue;
            }
            last = Some(x);
            if target < w {
                break;
            }
            target -= w;
        }
        let x = last?;
        let lambda = self.excitation_lambda(x) + (u[1] - 0.5) * self.excitation_step;
        Some(ExcitationSample {
            lambda,
            weight: total,
            reflected: false,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMALL: &str = "VEC_01\t1\nBFC-450 Matrix File\n;x\n400\t420\t10\t3\t390\t10\n\
r:c:\t390\t400\t410\n400\t0.1\t0.5\t0.0\n410\t0.2\t-0.001\t0.6\n420\t0\t0.1\t0.05\n";

    #[test]
    fn parses_small_matrix_and_clamps_noise() {
        let m = parse_bfc(SMALL).unwrap();
        assert_eq!((m.n_emission, m.n_excitation), (3, 3));
        assert_eq!(m.at(1, 1), 0.0);
        assert_eq!(m.at(0, 1), 0.5);
        // Diagonal of row 400 is column 400.
        assert_eq!(m.reflectance(400.0), 0.5);
        assert_eq!(m.reflectance(410.0), 0.6);
        assert!((m.row_total(400.0) - 0.6).abs() < 1e-6);
    }

    #[test]
    fn errors_are_located() {
        let bad = SMALL.replace("0.6", "x6");
        let e = parse_bfc(&bad).unwrap_err();
        assert_eq!(e.line, 7);
        assert!(e.message.contains("x6"), "{e}");
        let e = parse_bfc("a\n400 420 10 3 390 10\nr:c: 390 400\n").unwrap_err();
        assert_eq!(e.line, 3);
        let e = parse_bfc("1 100000000 0.001 100000 0 1\n").unwrap_err();
        assert_eq!((e.line, e.col), (1, 1));
        assert!(parse_bfc("").is_err());
    }

    #[test]
    fn parametric_conserves_energy_per_column() {
        let p = Parametric {
            excitation: 380.0,
            excitation_width: 10.0,
            emission: 520.0,
            emission_width: 20.0,
            quantum_yield: 0.8,
        };
        p.validate().unwrap();
        let m = p.matrix(|_| 0.3);
        for x in 0..m.n_excitation {
            let col: f32 = (0..m.n_emission).map(|e| m.at(e, x)).sum();
            assert!(col <= 0.3 + 0.8 * 0.7 + 1e-5, "column {x}: {col}");
        }
        let col0: f32 = (0..m.n_emission)
            .filter(|&e| e != 10)
            .map(|e| m.at(e, 10))
            .sum();
        assert!((col0 - 0.8 * 0.7).abs() < 1e-4, "{col0}");
    }

    #[test]
    fn sampling_matches_row() {
        let m = parse_bfc(SMALL).unwrap();
        // Row 410: reflectance 0.6, fluorescence 0.2 from 390.
        let s = m.sample_excitation(410.0, [0.1, 0.5]).unwrap();
        assert!(s.reflected && s.lambda == 410.0);
        let s = m.sample_excitation(410.0, [0.9, 0.5]).unwrap();
        assert!(!s.reflected && (s.lambda - 390.0).abs() < 1e-4);
        assert!((s.weight - 0.8).abs() < 1e-6);
    }
}
