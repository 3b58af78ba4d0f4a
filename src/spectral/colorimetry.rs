//! Colorimetry on whole spectra (not the film's 4-wavelength estimator): tristimulus values
//! of a reflectance under an illuminant, CIELAB, CIEDE2000, RGB → spectrum → RGB round trips
//! and metamerism checks.
//!
//! Integration: 1 nm steps over 360–830 nm, trapezoidal weights, CIE 1931 2° from
//! [`cie::cmf`] (Mitsuba's 5 nm table, linearly interpolated), accumulated in f64.

use super::{Spectrum, cie, color, named, smits};

/// Integration grid: 360..=830 nm at 1 nm.
const STEP_NM: usize = 1;

/// Σ w(λ)·f(λ) over the integration grid (trapezoidal weights).
fn integrate(mut f: impl FnMut(f32) -> [f64; 3]) -> [f64; 3] {
    let (lo, hi) = (cie::CMF_MIN as usize, cie::CMF_MAX as usize);
    let mut acc = [0.0f64; 3];
    for l in (lo..=hi).step_by(STEP_NM) {
        let w = if l == lo || l == hi { 0.5 } else { 1.0 } * STEP_NM as f64;
        let v = f(l as f32);
        for k in 0..3 {
            acc[k] += w * v[k];
        }
    }
    acc
}

fn cmf64(l: f32) -> [f64; 3] {
    cie::cmf(l).map(f64::from)
}

/// ∫ S(λ) ȳ(λ) dλ over 360–830 nm (1 nm trapezoid), unnormalised.
pub fn luminance_integral(s: &Spectrum) -> f64 {
    integrate(|l| {
        let v = s.eval_at(l) as f64 * cmf64(l)[1];
        [v, 0.0, 0.0]
    })[0]
}

/// CIE XYZ of `reflectance` lit by `illuminant`, normalised so that a perfect white
/// (reflectance 1) has Y = 1. A zero illuminant gives zeros.
pub fn spectrum_to_xyz_under(reflectance: &Spectrum, illuminant: &Spectrum) -> [f64; 3] {
    let mut norm = 0.0f64;
    let xyz = integrate(|l| {
        let e = illuminant.eval_at(l) as f64;
        let c = cmf64(l);
        norm += e
            * c[1]
            * if l == cie::CMF_MIN || l == cie::CMF_MAX {
                0.5
            } else {
                1.0
            };
        let r = reflectance.eval_at(l) as f64 * e;
        c.map(|v| v * r)
    });
    if norm > 0.0 {
        xyz.map(|v| v / norm)
    } else {
        [0.0; 3]
    }
}

/// XYZ of the perfect white under `illuminant` (Y = 1): the reference white for CIELAB.
pub fn white_xyz(illuminant: &Spectrum) -> [f64; 3] {
    spectrum_to_xyz_under(&Spectrum::Constant(1.0), illuminant)
}

/// CIE 1976 L*a*b* of `xyz` relative to `white_xyz`.
pub fn xyz_to_lab(xyz: [f64; 3], white_xyz: [f64; 3]) -> [f64; 3] {
    const D: f64 = 6.0 / 29.0;
    let f = |t: f64| {
        if t > D * D * D {
            t.cbrt()
        } else {
            t / (3.0 * D * D) + 4.0 / 29.0
        }
    };
    let [fx, fy, fz] = [0, 1, 2].map(|k| f(xyz[k] / white_xyz[k]));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// The CIEDE2000 colour difference ΔE00 (kL = kC = kH = 1), after Sharma, Wu & Dalal,
/// "The CIEDE2000 color-difference formula: implementation notes, supplementary test data,
/// and mathematical observations" (Color Res. Appl. 30(1), 2005).
pub fn ciede2000(lab1: [f64; 3], lab2: [f64; 3]) -> f64 {
    let [l1, a1, b1] = lab1;
    let [l2, a2, b2] = lab2;
    let pow7 = |x: f64| x.powi(7);
    let p25 = pow7(25.0);
    let c_bar = (a1.hypot(b1) + a2.hypot(b2)) / 2.0;
    let g = 0.5 * (1.0 - (pow7(c_bar) / (pow7(c_bar) + p25)).sqrt());
    let (a1p, a2p) = ((1.0 + g) * a1, (1.0 + g) * a2);
    let (c1p, c2p) = (a1p.hypot(b1), a2p.hypot(b2));
    let hue = |b: f64, a: f64| {
        if a == 0.0 && b == 0.0 {
            0.0
        } else {
            b.atan2(a).to_degrees().rem_euclid(360.0)
        }
    };
    let (h1p, h2p) = (hue(b1, a1p), hue(b2, a2p));

    let dl = l2 - l1;
    let dc = c2p - c1p;
    let chroma_zero = c1p * c2p == 0.0;
    let dh = if chroma_zero {
        0.0
    } else {
        let d = h2p - h1p;
        if d > 180.0 {
            d - 360.0
        } else if d < -180.0 {
            d + 360.0
        } else {
            d
        }
    };
    let d_hh = 2.0 * (c1p * c2p).sqrt() * (dh.to_radians() / 2.0).sin();

    let l_bar = (l1 + l2) / 2.0;
    let c_bar_p = (c1p + c2p) / 2.0;
    let h_bar = if chroma_zero {
        h1p + h2p
    } else if (h1p - h2p).abs() <= 180.0 {
        (h1p + h2p) / 2.0
    } else if h1p + h2p < 360.0 {
        (h1p + h2p + 360.0) / 2.0
    } else {
        (h1p + h2p - 360.0) / 2.0
    };
    let cosd = |x: f64| x.to_radians().cos();
    let t =
        1.0 - 0.17 * cosd(h_bar - 30.0) + 0.24 * cosd(2.0 * h_bar) + 0.32 * cosd(3.0 * h_bar + 6.0)
            - 0.20 * cosd(4.0 * h_bar - 63.0);
    let d_theta = 30.0 * (-((h_bar - 275.0) / 25.0).powi(2)).exp();
    let rc = 2.0 * (pow7(c_bar_p) / (pow7(c_bar_p) + p25)).sqrt();
    let l50 = (l_bar - 50.0).powi(2);
    let sl = 1.0 + 0.015 * l50 / (20.0 + l50).sqrt();
    let sc = 1.0 + 0.045 * c_bar_p;
    let sh = 1.0 + 0.015 * c_bar_p * t;
    let rt = -(2.0 * d_theta).to_radians().sin() * rc;
    let (x, y, z) = (dl / sl, dc / sc, d_hh / sh);
    (x * x + y * y + z * z + rt * y * z).max(0.0).sqrt()
}

/// How an RGB colour becomes a reflectance spectrum.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Upsampling {
    /// Jakob & Hanika 2019 sigmoid ([`Spectrum::srgb_reflectance`], Mitsuba's `srgb`).
    #[default]
    JakobHanika,
    /// Smits 1999 ([`smits::smits_reflectance`]).
    Smits,
}

impl Upsampling {
    pub fn name(self) -> &'static str {
        match self {
            Upsampling::JakobHanika => "Jakob-Hanika",
            Upsampling::Smits => "Smits",
        }
    }
}

/// The reflectance spectrum of a linear sRGB colour (components clamped to [0, 1]).
pub fn upsample(rgb: [f64; 3], method: Upsampling) -> Spectrum {
    let rgb = rgb.map(|v| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) });
    match method {
        Upsampling::JakobHanika => Spectrum::srgb_reflectance(rgb),
        Upsampling::Smits => smits::smits_reflectance(rgb),
    }
}

fn mul64(m: &[[f32; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|r| (0..3).map(|c| m[r][c] as f64 * v[c]).sum())
}

/// Linear sRGB (Mitsuba's matrix) of CIE XYZ.
pub fn xyz_to_linear_srgb(xyz: [f64; 3]) -> [f64; 3] {
    mul64(&color::XYZ_TO_SRGB, xyz)
}

/// CIE XYZ of linear sRGB (Mitsuba's matrix).
pub fn linear_srgb_to_xyz(rgb: [f64; 3]) -> [f64; 3] {
    mul64(&color::SRGB_TO_XYZ, rgb)
}

/// CIELAB of a linear sRGB colour, relative to the sRGB white (1, 1, 1).
pub fn linear_srgb_to_lab(rgb: [f64; 3]) -> [f64; 3] {
    xyz_to_lab(linear_srgb_to_xyz(rgb), linear_srgb_to_xyz([1.0; 3]))
}

/// linear sRGB → reflectance spectrum (`method`) → XYZ under Mitsuba's D65 (perfect white
/// Y = 1) → linear sRGB. White (1, 1, 1) comes back as ≈ (1, 1, 1) (the D65 white point
/// through Mitsuba's matrix; exactly for Jakob–Hanika's flat white, to ~0.1 % for Smits).
pub fn round_trip_srgb(rgb: [f64; 3], method: Upsampling) -> [f64; 3] {
    let s = upsample(rgb, method);
    xyz_to_linear_srgb(spectrum_to_xyz_under(&s, &Spectrum::d65(1.0)))
}

/// The illuminants [`metamerism`] compares under.
pub const METAMERISM_ILLUMINANTS: [&str; 3] = ["D65", "A", "FL11"];

/// ΔE00 between reflectances `a` and `b` under D65, A and FL11 (each in CIELAB relative to
/// that illuminant's own white). A pair that matches under D65 but not under A/FL11 is a
/// metameric pair.
pub fn metamerism(a: &Spectrum, b: &Spectrum) -> Vec<(&'static str, f64)> {
    METAMERISM_ILLUMINANTS
        .iter()
        .map(|&name| {
            let e = named::illuminant(name).expect("built-in illuminant");
            let w = white_xyz(&e);
            let la = xyz_to_lab(spectrum_to_xyz_under(a, &e), w);
            let lb = xyz_to_lab(spectrum_to_xyz_under(b, &e), w);
            (name, ciede2000(la, lb))
        })
        .collect()
}
