//! RGB → spectrum after B. Smits, "An RGB-to-Spectrum Conversion for Reflectances"
//! (Journal of Graphics Tools 4(4), 1999).
//!
//! A colour is white, plus one of cyan/magenta/yellow, plus one of red/green/blue: take as
//! much white as the smallest channel allows, then as much of the secondary colour as the
//! middle channel allows, and the rest with the primary of the largest channel.
//!
//! Basis: Smits' seven spectra at 10 bin centres 380, 417.8, …, 720 nm
//! (`data/spectra/smits1999_basis.csv`, via colour-science's `SDS_SMITS1999`; see
//! `data/spectra/README.md`). The result is **linearly interpolated** between the 10 bin
//! centres (as colour-science evaluates the basis) and extended to 360–830 nm (and beyond)
//! by the nearest end value (380 nm below, 720 nm above).
//!
//! Smits optimised the basis for reflectances only and published a single set, so there is
//! no separate illuminant variant here: to make an emitter, multiply by an illuminant (as
//! Mitsuba does with D65 for RGB emitters). The basis was fitted for Smits' own primaries,
//! not sRGB; used with linear sRGB it is only approximately colour preserving (see
//! `tests/spectral_named.rs` for the round-trip errors).

use std::sync::OnceLock;

use super::Spectrum;

const BASIS_CSV: &str = include_str!("../../data/spectra/smits1999_basis.csv");

/// Number of bins.
pub const N_BINS: usize = 10;

/// The basis: bin centres (nm), then white, cyan, magenta, yellow, red, green, blue.
pub struct Basis {
    pub lambdas: [f32; N_BINS],
    pub white: [f64; N_BINS],
    pub cyan: [f64; N_BINS],
    pub magenta: [f64; N_BINS],
    pub yellow: [f64; N_BINS],
    pub red: [f64; N_BINS],
    pub green: [f64; N_BINS],
    pub blue: [f64; N_BINS],
}

/// The embedded basis (parsed once).
pub fn basis() -> &'static Basis {
    static B: OnceLock<Basis> = OnceLock::new();
    B.get_or_init(|| {
        let mut cols = [[0.0f64; N_BINS]; 8];
        let mut n = 0;
        for (i, line) in BASIS_CSV.lines().enumerate().skip(1) {
            if line.trim().is_empty() {
                continue;
            }
            let v: Vec<f64> = line
                .split(',')
                .map(|x| x.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .unwrap_or_else(|e| panic!("smits1999_basis.csv line {}: {e}", i + 1));
            assert!(
                v.len() == 8 && n < N_BINS,
                "smits1999_basis.csv line {}",
                i + 1
            );
            for k in 0..8 {
                cols[k][n] = v[k];
            }
            n += 1;
        }
        assert_eq!(n, N_BINS, "smits1999_basis.csv: expected {N_BINS} bins");
        Basis {
            lambdas: cols[0].map(|l| l as f32),
            white: cols[1],
            cyan: cols[2],
            magenta: cols[3],
            yellow: cols[4],
            red: cols[5],
            green: cols[6],
            blue: cols[7],
        }
    })
}

/// The 10 bin values of Smits' spectrum for `rgb` (non-finite channels count as 0; negative
/// bin values, possible only for negative input, are clamped to 0).
pub fn smits_bins(rgb: [f64; 3]) -> [f64; N_BINS] {
    let [r, g, b] = rgb.map(|v| if v.is_finite() { v } else { 0.0 });
    let s = basis();
    let mut out = [0.0; N_BINS];
    let mut add = |w: f64, spec: &[f64; N_BINS]| {
        for i in 0..N_BINS {
            out[i] += w * spec[i];
        }
    };
    if r <= g && r <= b {
        add(r, &s.white);
        if g <= b {
            add(g - r, &s.cyan);
            add(b - g, &s.blue);
        } else {
            add(b - r, &s.cyan);
            add(g - b, &s.green);
        }
    } else if g <= r && g <= b {
        add(g, &s.white);
        if r <= b {
            add(r - g, &s.magenta);
            add(b - r, &s.blue);
        } else {
            add(b - g, &s.magenta);
            add(r - b, &s.red);
        }
    } else {
        add(b, &s.white);
        if r <= g {
            add(r - b, &s.yellow);
            add(g - r, &s.green);
        } else {
            add(g - b, &s.yellow);
            add(r - g, &s.red);
        }
    }
    out.map(|v| v.max(0.0))
}

/// Smits' reflectance spectrum for a linear RGB colour (meant for 0 ≤ rgb ≤ 1), linear
/// between the bin centres and constant beyond the end bins.
pub fn smits_reflectance(rgb: [f64; 3]) -> Spectrum {
    let bins = smits_bins(rgb);
    Spectrum::pointwise_clamped(basis().lambdas.to_vec(), bins.map(|v| v as f32).to_vec())
        .unwrap_or(Spectrum::Constant(0.0))
}
