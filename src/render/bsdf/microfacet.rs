//! Microfacet normal distributions (Beckmann and GGX / Trowbridge–Reitz), isotropic or
//! anisotropic, as Mitsuba 3 defines them: the same D, the same Smith masking (for Beckmann
//! the rational fit Mitsuba uses, < 0.35 % from the exact Λ), roughness clamped below at
//! 10⁻⁴, and the same two samplers: visible normals (Heitz & d'Eon 2014, Mitsuba's default)
//! or plain D·cos θ. Directions are in the local frame, +z the macro normal.
//!
//! `alpha` is the RMS slope for Beckmann and the usual α for GGX (no remapping).

use crate::sample::square_to_uniform_disk_concentric;
use glam::{Vec2, Vec3};
use std::f32::consts::PI;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MicrofacetType {
    Beckmann,
    Ggx,
}

/// A distribution whose roughness may be a texture (Mitsuba's `alpha` or `alpha_u`/`alpha_v`
/// as floats or textures): the per-hit [`Microfacet`] is read at the shading point.
#[derive(Clone, Debug)]
pub struct TexturedMicrofacet {
    pub kind: MicrofacetType,
    pub alpha_u: crate::render::texture::Tex,
    /// None when isotropic: α_v is α_u, read once.
    pub alpha_v: Option<crate::render::texture::Tex>,
    pub sample_visible: bool,
}

impl TexturedMicrofacet {
    pub fn at(&self, sp: &super::ShadingPoint) -> Microfacet {
        let u = self.alpha_u.eval_1(sp);
        let v = self.alpha_v.as_ref().map_or(u, |t| t.eval_1(sp));
        Microfacet::new(self.kind, u, v, self.sample_visible)
    }
}

/// Mitsuba's smallest roughness; smaller ones are raised to it.
pub const MIN_ALPHA: f32 = 1e-4;

#[derive(Clone, Copy, Debug)]
pub struct Microfacet {
    pub kind: MicrofacetType,
    pub alpha_u: f32,
    pub alpha_v: f32,
    pub sample_visible: bool,
}

impl Microfacet {
    pub fn new(kind: MicrofacetType, alpha_u: f32, alpha_v: f32, sample_visible: bool) -> Self {
        // NaN roughness (a broken texture) becomes the clamp too, never a NaN downstream.
        let clamp = |a: f32| if a >= MIN_ALPHA { a } else { MIN_ALPHA };
        Microfacet {
            kind,
            alpha_u: clamp(alpha_u),
            alpha_v: clamp(alpha_v),
            sample_visible,
        }
    }

    pub fn isotropic(&self) -> bool {
        self.alpha_u == self.alpha_v
    }

    /// The distribution of normals D(m), per unit solid angle of m (∫ D cos θm dω = 1).
    pub fn d(&self, m: Vec3) -> f32 {
        let (au, av) = (self.alpha_u, self.alpha_v);
        let ct = m.z;
        let ct2 = ct * ct;
        let r = match self.kind {
            MicrofacetType::Beckmann => {
                let e = (-((m.x / au).powi(2) + (m.y / av).powi(2)) / ct2).exp();
                e / (PI * au * av * ct2 * ct2)
            }
            MicrofacetType::Ggx => {
                let t = (m.x / au).powi(2) + (m.y / av).powi(2) + ct2;
                1.0 / (PI * au * av * t * t)
            }
        };
        // Mitsuba zeroes tiny values (and so normals below the horizon and NaNs).
        if r * ct > 1e-20 { r } else { 0.0 }
    }

    /// Smith's masking G1(v, m); zero when v sees the back of m.
    pub fn g1(&self, v: Vec3, m: Vec3) -> f32 {
        if v.dot(m) * v.z <= 0.0 {
            return 0.0;
        }
        let xy = (self.alpha_u * v.x).powi(2) + (self.alpha_v * v.y).powi(2);
        if xy == 0.0 {
            return 1.0;
        }
        let tan2 = xy / (v.z * v.z);
        match self.kind {
            MicrofacetType::Beckmann => {
                let a = 1.0 / tan2.sqrt();
                if a >= 1.6 {
                    1.0
                } else {
                    let a2 = a * a;
                    (3.535 * a + 2.181 * a2) / (1.0 + 2.276 * a + 2.577 * a2)
                }
            }
            MicrofacetType::Ggx => 2.0 / (1.0 + (1.0 + tan2).sqrt()),
        }
    }

    /// G1(wi, m)·G1(wo, m).
    pub fn g(&self, wi: Vec3, wo: Vec3, m: Vec3) -> f32 {
        self.g1(wi, m) * self.g1(wo, m)
    }

    /// Density of `sample`'s normal m given wi, per unit solid angle of m.
    pub fn pdf(&self, wi: Vec3, m: Vec3) -> f32 {
        let d = self.d(m);
        if self.sample_visible {
            d * self.g1(wi, m) * wi.dot(m).abs() / wi.z
        } else {
            d * m.z
        }
    }

    /// Density of the reflected direction wo = reflect(wi, m) when `sample` picks m (wi
    /// above the surface; not checked for finiteness). With visible normals it is written
    /// D·G1/(4 cos θi), which `pdf`/(4 wo·m) equals, as Mitsuba writes it.
    pub fn reflection_pdf(&self, wi: Vec3, wo: Vec3, m: Vec3) -> f32 {
        if self.sample_visible {
            self.d(m) * self.g1(wi, m) / (4.0 * wi.z)
        } else {
            self.pdf(wi, m) / (4.0 * wo.dot(m))
        }
    }

    /// A normal m and its density. `wi` must lie above the macro surface (z > 0).
    pub fn sample(&self, wi: Vec3, u: Vec2) -> (Vec3, f32) {
        if self.sample_visible {
            self.sample_visible_normal(wi, u)
        } else {
            self.sample_d_cos(u)
        }
    }

    fn sample_d_cos(&self, u: Vec2) -> (Vec3, f32) {
        let (au, av) = (self.alpha_u, self.alpha_v);
        let (sin_phi, cos_phi, alpha2) = if self.isotropic() {
            let (s, c) = (2.0 * PI * u.y).sin_cos();
            (s, c, au * au)
        } else {
            // φ from the anisotropic marginal: tan φ = (αv/αu) tan 2πu, in u's quadrant.
            let t = av / au * (2.0 * PI * u.y).tan();
            let c = (1.0 / (t * t + 1.0).sqrt()).copysign((u.y - 0.5).abs() - 0.25);
            let s = c * t;
            (s, c, 1.0 / ((c / au).powi(2) + (s / av).powi(2)))
        };
        let (tan2, cos_theta, pdf) = match self.kind {
            MicrofacetType::Beckmann => {
                let tan2 = -alpha2 * (1.0 - u.x).ln();
                let ct = 1.0 / (1.0 + tan2).sqrt();
                let ct3 = (ct * ct * ct).max(1e-20);
                (tan2, ct, (1.0 - u.x) / (PI * au * av * ct3))
            }
            MicrofacetType::Ggx => {
                let tan2 = alpha2 * u.x / (1.0 - u.x);
                let ct = 1.0 / (1.0 + tan2).sqrt();
                let t = 1.0 + tan2 / alpha2;
                let ct3 = (ct * ct * ct).max(1e-20);
                (tan2, ct, 1.0 / (PI * au * av * ct3 * t * t))
            }
        };
        // sin θ from tan θ, not √(1 − cos²θ): at α ~ 1e-4, cos θ rounds to 1 in f32 and the
        // normal would collapse onto the pole (where D/pdf is off by the lobe's peak ratio).
        let st = tan2.sqrt() * cos_theta;
        let st = if st.is_finite() { st.min(1.0) } else { 1.0 };
        (
            Vec3::new(cos_phi * st, sin_phi * st, cos_theta),
            if pdf.is_finite() { pdf } else { 0.0 },
        )
    }

    /// Visible normals: stretch wi to the α = 1 configuration, sample a slope there for an
    /// incident direction in the xz-plane, rotate it back by wi's azimuth, unstretch.
    fn sample_visible_normal(&self, wi: Vec3, u: Vec2) -> (Vec3, f32) {
        let (ws, sin_phi, cos_phi) = self.stretched(wi);
        let s = match self.kind {
            MicrofacetType::Beckmann => beckmann_visible_slope(ws.z, u),
            MicrofacetType::Ggx => ggx_visible_slope(ws.z, u),
        };
        let m = self.unstretch_slope(s, sin_phi, cos_phi);
        if !m.is_finite() {
            return (Vec3::Z, 0.0);
        }
        let pdf = self.d(m) * self.g1(wi, m) * wi.dot(m).abs() / wi.z;
        (m, if pdf.is_finite() { pdf } else { 0.0 })
    }

    /// wi stretched to the α = 1 configuration, and its azimuth (sin φ, cos φ).
    fn stretched(&self, wi: Vec3) -> (Vec3, f32, f32) {
        let ws = Vec3::new(self.alpha_u * wi.x, self.alpha_v * wi.y, wi.z).normalize();
        let st2 = ws.x * ws.x + ws.y * ws.y;
        let (sin_phi, cos_phi) = if st2 <= 4.0 * f32::EPSILON {
            (0.0, 1.0)
        } else {
            let r = 1.0 / st2.sqrt();
            ((ws.y * r).clamp(-1.0, 1.0), (ws.x * r).clamp(-1.0, 1.0))
        };
        (ws, sin_phi, cos_phi)
    }

    /// The normal of the α = 1 slope `s` (sampled for wi's azimuth φ), rotated back by φ
    /// and unstretched.
    fn unstretch_slope(&self, s: Vec2, sin_phi: f32, cos_phi: f32) -> Vec3 {
        let (au, av) = (self.alpha_u, self.alpha_v);
        let sx = (cos_phi * s.x - sin_phi * s.y) * au;
        let sy = (sin_phi * s.x + cos_phi * s.y) * av;
        Vec3::new(-sx, -sy, 1.0).normalize()
    }

    /// The visible normals `sample(wi, (ux[i], uy[j]))` would give, for every i and j
    /// (row-major in i), without their pdfs. Beckmann's slope splits into an x part that
    /// depends on ux alone (a Newton inversion) and a y part on uy alone, so each is
    /// solved once per node instead of once per pair: what makes roughplastic's coating
    /// tables cheap.
    pub fn visible_normals_on_grid(&self, wi: Vec3, ux: &[f32], uy: &[f32]) -> Vec<Vec3> {
        let mut out = Vec::with_capacity(ux.len() * uy.len());
        let visible = Microfacet {
            sample_visible: true,
            ..*self
        };
        if self.kind != MicrofacetType::Beckmann {
            for &x in ux {
                for &y in uy {
                    out.push(visible.sample(wi, Vec2::new(x, y)).0);
                }
            }
            return out;
        }
        let (ws, sin_phi, cos_phi) = self.stretched(wi);
        let ys: Vec<f32> = uy.iter().map(|&y| beckmann_slope_y(y)).collect();
        for &x in ux {
            let sx = beckmann_slope_x(ws.z, x);
            for &sy in &ys {
                let m = self.unstretch_slope(Vec2::new(sx, sy), sin_phi, cos_phi);
                out.push(if m.is_finite() { m } else { Vec3::Z });
            }
        }
        out
    }
}

/// GGX with α = 1 seen from θi (in the xz-plane): sample the projected hemisphere (a disk
/// squeezed on one side, Heitz 2018) and return the normal's slope (−nx/nz, −ny/nz).
fn ggx_visible_slope(cos_theta_i: f32, u: Vec2) -> Vec2 {
    let p = square_to_uniform_disk_concentric(u);
    let s = 0.5 * (1.0 + cos_theta_i);
    let t1 = p.x;
    let h = (1.0 - t1 * t1).max(0.0).sqrt();
    let t2 = h + s * (p.y - h);
    let z = (1.0 - t1 * t1 - t2 * t2).max(0.0).sqrt();
    let sin_theta_i = (1.0 - cos_theta_i * cos_theta_i).max(0.0).sqrt();
    // Normal = t1·(0,1,0) + t2·(−cos θi, 0, sin θi) + z·(sin θi, 0, cos θi).
    let nx = z * sin_theta_i - t2 * cos_theta_i;
    let nz = t2 * sin_theta_i + z * cos_theta_i;
    Vec2::new(-nx / nz, -t1 / nz)
}

/// Beckmann with α = 1 seen from θi: the x-slope has density ∝ (1 − x tan θi)·e^(−x²) for
/// x < cot θi, whose CDF (1 + erf x + tan θi e^(−x²)/√π, up to normalisation) is inverted by
/// safeguarded Newton iteration; the y-slope is an independent Gaussian.
fn beckmann_visible_slope(cos_theta_i: f32, u: Vec2) -> Vec2 {
    Vec2::new(beckmann_slope_x(cos_theta_i, u.x), beckmann_slope_y(u.y))
}

/// The y part of [`beckmann_visible_slope`]: a Gaussian.
fn beckmann_slope_y(uy: f32) -> f32 {
    let uy = uy.clamp(1e-6, 1.0 - 1e-6);
    erfinv(2.0 * uy as f64 - 1.0) as f32
}

/// The x part of [`beckmann_visible_slope`].
fn beckmann_slope_x(cos_theta_i: f32, ux: f32) -> f32 {
    let ux = ux.clamp(1e-6, 1.0 - 1e-6);
    let ct = (cos_theta_i as f64).clamp(1e-7, 1.0);
    let tan_t = (1.0 - ct * ct).max(0.0).sqrt() / ct;
    const INV_SQRT_PI: f64 = 0.564_189_583_547_756_3;
    let cdf = |x: f64| 1.0 + erf(x) + INV_SQRT_PI * tan_t * (-x * x).exp();
    // Above x = 6 (or cot θi) nothing is left: the tail is below f64's resolution of the CDF.
    let hi = if tan_t > 0.0 {
        (1.0 / tan_t).min(6.0)
    } else {
        6.0
    };
    let target = ux as f64 * cdf(hi);
    let (mut lo, mut up) = (-6.0f64, hi);
    let mut x = 0.5 * (lo + up).clamp(-3.0, 3.0);
    for _ in 0..60 {
        let f = cdf(x) - target;
        if f.abs() < 1e-12 {
            break;
        }
        if f > 0.0 {
            up = x;
        } else {
            lo = x;
        }
        let d = 2.0 * INV_SQRT_PI * (-x * x).exp() * (1.0 - x * tan_t);
        let mut nx = x - f / d;
        if !(nx > lo && nx < up) || !nx.is_finite() {
            nx = 0.5 * (lo + up);
        }
        if (nx - x).abs() < 1e-10 {
            x = nx;
            break;
        }
        x = nx;
    }
    x as f32
}

/// erf to ~1e-15: cubic Hermite interpolation in a table of erf and its derivative
/// (2/√π·e^(−x²)) on [0, 6] at 2⁻¹² steps, whose error bound h⁴/384·max|erf⁽⁴⁾| is ~5e-17.
/// (Beckmann's visible-normal sampling inverts a CDF built on erf by Newton iteration, and
/// roughplastic's coating tables do that a million times when a scene loads: the series
/// below costs ~40 terms per call, the table a few multiplications.)
pub fn erf(x: f64) -> f64 {
    const STEPS_PER_UNIT: f64 = 4096.0;
    const N: usize = 6 * 4096;
    static TABLE: std::sync::OnceLock<Vec<[f64; 2]>> = std::sync::OnceLock::new();
    let ax = x.abs();
    if ax.is_nan() {
        return x;
    }
    if ax >= 6.0 {
        return 1.0f64.copysign(x);
    }
    let table = TABLE.get_or_init(|| {
        (0..=N)
            .map(|i| {
                let t = i as f64 / STEPS_PER_UNIT;
                [
                    erf_series(t),
                    std::f64::consts::FRAC_2_SQRT_PI * (-t * t).exp(),
                ]
            })
            .collect()
    });
    let p = ax * STEPS_PER_UNIT;
    let i = (p as usize).min(N - 1);
    let t = p - i as f64;
    let h = 1.0 / STEPS_PER_UNIT;
    let ([f0, d0], [f1, d1]) = (table[i], table[i + 1]);
    let (t2, t3) = (t * t, t * t * t);
    let r = (2.0 * t3 - 3.0 * t2 + 1.0) * f0
        + (t3 - 2.0 * t2 + t) * h * d0
        + (-2.0 * t3 + 3.0 * t2) * f1
        + (t3 - t2) * h * d1;
    r.copysign(x)
}

/// erf to ~1e-15 (series for small |x|, continued fraction for the complement otherwise):
/// the values [`erf`] interpolates.
fn erf_series(x: f64) -> f64 {
    let ax = x.abs();
    let r = if ax < 2.5 {
        // Maclaurin series: erf x = 2/√π Σ (−1)ⁿ x^(2n+1) / (n! (2n+1)).
        let mut term = ax;
        let mut sum = ax;
        let x2 = ax * ax;
        let mut n = 0.0;
        loop {
            n += 1.0;
            term *= -x2 / n;
            let add = term / (2.0 * n + 1.0);
            sum += add;
            if add.abs() <= 1e-17 * sum.abs() || n > 200.0 {
                break;
            }
        }
        sum * std::f64::consts::FRAC_2_SQRT_PI
    } else if ax > 6.0 {
        1.0
    } else {
        // erfc by Lentz's continued fraction: erfc x = e^(−x²)/√π · 1/(x + (1/2)/(x + 1/(x + ...))).
        let tiny = 1e-300;
        let mut f = ax;
        let mut c = ax;
        let mut d = 0.0;
        for k in 1..200 {
            let a = k as f64 * 0.5;
            d = ax + a * d;
            d = if d.abs() < tiny { tiny } else { d };
            c = ax + a / c;
            c = if c.abs() < tiny { tiny } else { c };
            d = 1.0 / d;
            let delta = c * d;
            f *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        1.0 - (-ax * ax).exp() / (f * std::f64::consts::PI.sqrt())
    };
    r.copysign(x)
}

/// Inverse of `erf` on (−1, 1): Giles' single-precision fit, polished by Newton steps.
pub fn erfinv(y: f64) -> f64 {
    if y <= -1.0 {
        return f64::NEG_INFINITY;
    }
    if y >= 1.0 {
        return f64::INFINITY;
    }
    let w = -((1.0 - y) * (1.0 + y)).ln();
    let mut x = if w < 5.0 {
        let w = w - 2.5;
        let mut p = 2.810_226_36e-08;
        for c in [
            3.432_739_39e-07,
            -3.523_387_7e-06,
            -4.391_506_54e-06,
            0.000_218_580_87,
            -0.001_253_725_03,
            -0.004_177_681_64,
            0.246_640_727,
            1.501_409_41,
        ] {
            p = c + p * w;
        }
        p * y
    } else {
        let w = w.sqrt() - 3.0;
        let mut p = -0.000_200_214_257;
        for c in [
            0.000_100_950_558,
            0.001_349_343_22,
            -0.003_673_428_44,
            0.005_739_507_73,
            -0.007_622_461_3,
            0.009_438_870_47,
            1.001_674_06,
            2.832_976_82,
        ] {
            p = c + p * w;
        }
        p * y
    };
    for _ in 0..2 {
        let e = erf(x) - y;
        x -= e / (std::f64::consts::FRAC_2_SQRT_PI * (-x * x).exp());
    }
    x
}

/// Gauss–Legendre nodes and weights on [−1, 1].
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut nodes = vec![0.0; n];
    let mut weights = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            // Legendre P_n(x) and its derivative by the three-term recurrence.
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let k = k as f64;
                let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 0 { 1.0 } else { p1 };
            let pn1 = if n == 1 { 1.0 } else { p0 };
            dp = n as f64 * (x * pn - pn1) / (x * x - 1.0);
            let step = pn / dp;
            x -= step;
            if step.abs() < 1e-15 {
                break;
            }
        }
        nodes[i] = -x;
        nodes[n - 1 - i] = x;
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        weights[i] = w;
        weights[n - 1 - i] = w;
    }
    (nodes, weights)
}

/// Mitsuba's `eval_reflectance`: the fraction of light from `wi` that a rough interface of
/// relative index `eta` reflects once (Fresnel × masking), by Gauss–Legendre quadrature over
/// the visible-normal sample space (32² nodes for η > 1, 128² otherwise).
pub fn rough_reflectance(distr: &Microfacet, wi: Vec3, eta: f32) -> f32 {
    rough_quadrature(distr, wi, eta, false)
}

/// Mitsuba's `eval_transmittance`: the fraction transmitted once (1 − Fresnel, masked).
pub fn rough_transmittance(distr: &Microfacet, wi: Vec3, eta: f32) -> f32 {
    rough_quadrature(distr, wi, eta, true)
}

fn rough_quadrature(distr: &Microfacet, wi: Vec3, eta: f32, transmit: bool) -> f32 {
    use crate::optics::fresnel::fresnel_dielectric;
    let visible = Microfacet {
        sample_visible: true,
        ..*distr
    };
    let n = if eta > 1.0 { 32 } else { 128 };
    let (nodes, weights) = gauss_legendre(n);
    let mut sum = 0.0f64;
    if wi.z <= 0.0 {
        return 0.0;
    }
    let u: Vec<f32> = nodes.iter().map(|&x| (x * 0.5 + 0.5) as f32).collect();
    let normals = visible.visible_normals_on_grid(wi, &u, &u);
    for i in 0..n {
        for j in 0..n {
            let m = normals[i * n + j];
            let f = fresnel_dielectric(wi.dot(m), eta);
            let w = weights[i] * weights[j] * 0.25;
            let v = if transmit {
                let c = wi.dot(m);
                let wo = m * (c * f.eta_ti + f.cos_theta_t) - wi * f.eta_ti;
                if wo.z * wi.z >= 0.0 {
                    0.0
                } else {
                    visible.g1(wo, m) * (1.0 - f.reflectance)
                }
            } else {
                let wo = 2.0 * wi.dot(m) * m - wi;
                if wo.z <= 0.0 {
                    0.0
                } else {
                    visible.g1(wo, m) * f.reflectance
                }
            };
            if v.is_finite() {
                sum += v as f64 * w;
            }
        }
    }
    sum as f32
}

/// Mirror `wi` about `m`.
#[inline]
pub fn reflect(wi: Vec3, m: Vec3) -> Vec3 {
    2.0 * wi.dot(m) * m - wi
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all_kinds() -> Vec<Microfacet> {
        let mut v = Vec::new();
        for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
            for (au, av) in [
                (1e-4, 1e-4),
                (0.01, 0.01),
                (0.1, 0.1),
                (0.5, 0.5),
                (1.0, 1.0),
            ] {
                v.push(Microfacet::new(kind, au, av, true));
            }
            v.push(Microfacet::new(kind, 0.1, 0.4, true));
            v.push(Microfacet::new(kind, 0.6, 0.05, true));
            v.push(Microfacet::new(kind, 0.3, 0.8, true));
        }
        v
    }

    /// ∫ D(m) cos θm dω over the hemisphere, in θ with a substitution that follows the
    /// lobe's width (so α = 1e-4 is resolved) and φ uniform.
    fn projected_area(d: &Microfacet) -> f64 {
        let a = d.alpha_u.max(d.alpha_v) as f64;
        let (nt, np) = (4000, 256);
        let mut sum = 0.0;
        // θ = atan(a·tan(πs/2)) maps s ∈ [0,1) onto [0, π/2) with nodes dense near the lobe.
        for i in 0..nt {
            let s = (i as f64 + 0.5) / nt as f64;
            let q = std::f64::consts::FRAC_PI_2 * s;
            let t = (a * q.tan()).atan();
            let dt_ds =
                a * std::f64::consts::FRAC_PI_2 / (q.cos().powi(2) * (1.0 + (a * q.tan()).powi(2)));
            for j in 0..np {
                let phi = 2.0 * std::f64::consts::PI * (j as f64 + 0.5) / np as f64;
                let m = Vec3::new(
                    (t.sin() * phi.cos()) as f32,
                    (t.sin() * phi.sin()) as f32,
                    t.cos() as f32,
                );
                sum += d.d(m) as f64 * t.cos() * t.sin() * dt_ds;
            }
        }
        sum / nt as f64 * 2.0 * std::f64::consts::PI / np as f64
    }

    #[test]
    fn d_integrates_to_one_over_projected_area() {
        for d in all_kinds() {
            let i = projected_area(&d);
            assert!((i - 1.0).abs() < 5e-3, "{d:?}: ∫D cos = {i}");
        }
    }

    #[test]
    fn alpha_is_clamped_like_mitsuba() {
        let d = Microfacet::new(MicrofacetType::Ggx, 0.0, f32::NAN, true);
        assert_eq!(d.alpha_u, MIN_ALPHA);
        assert_eq!(d.alpha_v, MIN_ALPHA);
    }

    /// The grid shortcut gives exactly the normals `sample` gives, node by node.
    #[test]
    fn visible_normals_on_grid_are_the_sampled_ones() {
        let u = [1e-7f32, 0.013, 0.31, 0.5, 0.77, 0.999_99];
        for m in all_kinds() {
            for wi in [
                Vec3::new(0.6, 0.0, 0.8),
                Vec3::new(-0.3, 0.5, 0.812_404),
                Vec3::new(0.0, 0.0, 1.0),
            ] {
                let grid = m.visible_normals_on_grid(wi, &u, &u);
                let visible = Microfacet {
                    sample_visible: true,
                    ..m
                };
                for (i, &x) in u.iter().enumerate() {
                    for (j, &y) in u.iter().enumerate() {
                        let want = visible.sample(wi, Vec2::new(x, y)).0;
                        assert_eq!(grid[i * u.len() + j], want, "{m:?} {wi} ({x}, {y})");
                    }
                }
            }
        }
    }

    #[test]
    fn erf_table_matches_the_series() {
        let mut worst = 0.0f64;
        for i in 0..20_000 {
            let x = -6.5 + 13.0 * (i as f64 + 0.37) / 20_000.0;
            worst = worst.max((erf(x) - erf_series(x)).abs());
        }
        assert!(worst < 1e-14, "{worst}");
    }

    #[test]
    fn erf_and_erfinv() {
        for (x, e) in [
            (0.0, 0.0),
            (0.5, 0.520_499_877_813_046_5),
            (1.0, 0.842_700_792_949_714_9),
            (2.0, 0.995_322_265_018_952_7),
            (3.0, 0.999_977_909_503_001_4),
        ] {
            assert!((erf(x) - e).abs() < 1e-13, "erf({x}) = {}", erf(x));
            assert!((erf(-x) + e).abs() < 1e-13);
        }
        for y in [-0.999, -0.5, 0.0, 0.1, 0.9, 0.999_99] {
            assert!((erf(erfinv(y)) - y).abs() < 1e-12, "{y}");
        }
    }

    #[test]
    fn gauss_legendre_integrates_polynomials() {
        let (x, w) = gauss_legendre(32);
        let s: f64 = w.iter().sum();
        assert!((s - 2.0).abs() < 1e-12);
        let x6: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(6)).sum();
        assert!((x6 - 2.0 / 7.0).abs() < 1e-12);
    }

    /// Visible normals: the pdf integrates to 1 over m, i.e. ∫ D G1 |wi·m| / cos θi dω = 1,
    /// and a histogram of samples agrees with the pdf.
    #[test]
    fn visible_sampling_matches_pdf() {
        let wis = [
            Vec3::new(0.0, 0.0, 1.0),
            Vec3::new(0.6, 0.0, 0.8),
            Vec3::new(0.3, -0.9, 0.2).normalize(),
        ];
        for d in all_kinds()
            .into_iter()
            .filter(|d| d.alpha_u.min(d.alpha_v) >= 0.01)
        {
            for visible in [true, false] {
                let d = Microfacet {
                    sample_visible: visible,
                    ..d
                };
                for wi in wis {
                    check_histogram(&d, wi);
                }
            }
        }
    }

    /// A χ²-style check: bins in (cos θ, φ) of m, expected counts from the pdf by midpoint
    /// quadrature, observed counts from `sample`; the relative error in populous bins is small.
    fn check_histogram(d: &Microfacet, wi: Vec3) {
        let (nt, np) = (16usize, 16usize);
        let n = 200_000u32;
        let mut hist = vec![0f64; nt * np];
        let mut rng = crate::sample::SampleStream::new(7, 1, 2);
        let mut bad = 0;
        for _ in 0..n {
            let (m, pdf) = d.sample(wi, rng.next_2d());
            if pdf <= 0.0 {
                bad += 1;
                continue;
            }
            // pdf returned by sample equals pdf().
            let p2 = d.pdf(wi, m);
            assert!(
                ((pdf - p2) / p2.max(1e-6)).abs() < 5e-3,
                "{d:?} {wi}: {pdf} vs {p2}"
            );
            let it = ((1.0 - m.z.clamp(0.0, 1.0)) * nt as f32).min(nt as f32 - 1.0) as usize;
            let phi = m.y.atan2(m.x).rem_euclid(2.0 * PI);
            let ip = ((phi / (2.0 * PI)) * np as f32).min(np as f32 - 1.0) as usize;
            hist[it * np + ip] += 1.0;
        }
        assert!(bad < n / 1000, "{bad} failed samples");
        // Expected: ∫ pdf dω over each bin, with ω parameterised by z = cos θ and φ.
        let sub = 16;
        let mut total = 0.0;
        for it in 0..nt {
            for ip in 0..np {
                let mut e = 0.0;
                for a in 0..sub {
                    for b in 0..sub {
                        let z = 1.0 - (it as f64 + (a as f64 + 0.5) / sub as f64) / nt as f64;
                        let phi = 2.0
                            * std::f64::consts::PI
                            * (ip as f64 + (b as f64 + 0.5) / sub as f64)
                            / np as f64;
                        let s = (1.0 - z * z).max(0.0).sqrt();
                        let m = Vec3::new((s * phi.cos()) as f32, (s * phi.sin()) as f32, z as f32);
                        e += d.pdf(wi, m) as f64;
                    }
                }
                let area = (1.0 / nt as f64) * (2.0 * std::f64::consts::PI / np as f64);
                let e = e / (sub * sub) as f64 * area * n as f64;
                total += e;
                let o = hist[it * np + ip];
                // Only lobes that the bins resolve (α ≥ 0.3); narrower ones are checked by
                // sample-vs-pdf consistency above.
                if e > 2000.0 && d.alpha_u.min(d.alpha_v) >= 0.3 {
                    assert!(
                        ((o - e) / e).abs() < 0.06,
                        "{d:?} wi={wi} bin ({it},{ip}): observed {o}, expected {e:.1}"
                    );
                }
            }
        }
        // (The midpoint rule resolves narrow lobes too coarsely for a total.)
        assert!(
            d.alpha_u.min(d.alpha_v) < 0.3 || (total / n as f64 - 1.0).abs() < 0.02,
            "{d:?} wi={wi}: pdf integrates to {}",
            total / n as f64
        );
    }

    #[test]
    fn smooth_limit_reflectance_is_fresnel() {
        // At tiny roughness the rough reflectance is the smooth Fresnel term.
        let d = Microfacet::new(MicrofacetType::Ggx, 1e-4, 1e-4, true);
        let wi = Vec3::new(0.6, 0.0, 0.8);
        let r = rough_reflectance(&d, wi, 1.5);
        let f = crate::optics::fresnel::fresnel_dielectric(0.8, 1.5).reflectance;
        assert!((r - f).abs() < 1e-3, "{r} vs {f}");
        let t = rough_transmittance(&d, wi, 1.5);
        assert!((t - (1.0 - f)).abs() < 1e-3, "{t}");
    }
}
