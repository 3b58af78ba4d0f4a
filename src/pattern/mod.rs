//! Procedural 3-D patterns, format-neutral: a function of the point in pattern space that
//! POV-Ray's pigment patterns define (`checker`, `gradient`, `bozo`, `marble`, `wood`, ...),
//! with its turbulence and wave shaping, and the search of a colour map by the value. The
//! IR holds a [`Pattern`] as written; the renderer evaluates the same one per hit; writers
//! read it back. Imports nothing of the crate, so every layer may use it.
//!
//! The geometric patterns follow POV-Ray 3.7's documented definitions exactly (checker
//! parity, gradient ramps, radial angle, onion shells, hexagon and brick tilings); the noise
//! patterns use spektral's own solid noise (`noise`) with POV's documented sums over it.

pub mod cells;
pub mod colour;
mod cost;
pub mod fractal;
pub mod function;
mod internal;
pub mod noise;
pub mod normal;
pub mod shapes;
mod spiral;

use glam::DVec3;
use noise::Fbm;
use std::f64::consts::{PI, TAU};

/// How far below a cell boundary a point still counts as on it, in the checker and brick
/// tests. POV-Ray uses 1e-10 with its double-precision hits, so a floor `plane { y, 0 }`
/// lies in the cell above 0; spektral's hit points are f32 (about 1e-6 off), so the margin
/// is wider, or such a plane would flicker between two cells sample by sample.
const EPSILON: f64 = 1e-4;

/// What the pattern computes at a point.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    /// 0 or 1 by the parity of ⌊x⌋ + ⌊y⌋ + ⌊z⌋.
    Checker,
    /// 0, 1 or 2: regular hexagons of circumradius 1 in the xz plane, one centred at the
    /// origin with corners on ±x.
    Hexagon,
    /// 1 on bricks, 0 on mortar: bricks of `size` in running bond, `mortar` thick.
    Brick { size: DVec3, mortar: f64 },
    /// The point's projection on the vector, wrapped to [0, 1).
    Gradient(DVec3),
    /// The angle about +y: 0 (and 1) at +x, ¼ at −z, ½ at −x, ¾ at +z.
    Radial,
    /// The distance from the origin, wrapped to [0, 1).
    Onion,
    /// ((sin x + sin y + sin z) / 3)²: regular round spots.
    Leopard,
    /// Noise in [0, 1] (`bozo`, `spotted`, and `bumps` as a pigment).
    Bozo,
    /// noise³.
    Dents,
    /// A 1/f fractal sum of |noise| over six octaves of p·4.
    Granite,
    /// Ten octaves of noise at halving weights, halved.
    Wrinkles,
    /// x plus the scaled scalar turbulence (triangle wave by default).
    Marble,
    /// The distance from the z axis, its x and y wobbled by the turbulence (triangle wave by
    /// default).
    Wood,
    /// ½(sin(2π(1.3·agate_turb·turbulence + 1.1·z)) + 1)^0.77.
    Agate { turb: f64 },
    /// Concentric waves from ten fixed centres in the unit cube: ½(1 + mean sin).
    Ripples,
    /// As ripples, each centre with its own frequency and weight.
    Waves,
    /// 1 − |p|, 0 beyond 1 (`shapes.rs`, as the next three).
    Spherical,
    /// 1 − max(|x|, |y|, |z|), 0 beyond 1.
    Boxed,
    /// 1 − the distance from the y axis, 0 beyond 1.
    Cylindrical,
    /// 1 − |y|, 0 beyond 1.
    Planar,
    /// POV-Ray's `function { … }` pattern: a user function's value at the point (wrapped
    /// into [0, 1) as other continuous patterns are: POV-Ray's function { x } repeats its
    /// colour map once per unit).
    Function(std::sync::Arc<function::Function>),
    /// POV-Ray's `pigment_pattern { … }`: the grey of a pigment's colour at the point.
    Pigment(std::sync::Arc<colour::ColourFn>),
    /// POV-Ray's `crackle`: distances to the nearest cell nuclei (`cells.rs`).
    Crackle(cells::Crackle),
    /// POV-Ray's `cells`: one number per unit cube (`cells.rs`).
    Cells,
    /// `spiral1 arms` (`spiral.rs`; a triangle wave by default).
    Spiral1(f64),
    /// `spiral2 arms` (`spiral.rs`; a triangle wave by default).
    Spiral2(f64),
    /// `quilted` with its control0 and control1 (`spiral.rs`).
    Quilted { control0: f64, control1: f64 },
    /// `mandel` and `julia` (`fractal.rs`).
    Fractal(fractal::Fractal),
}

/// How a pattern's value is reshaped after `frequency` and `phase`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Wave {
    Ramp,
    Triangle,
    Sine,
    Scallop,
    Cubic,
    Poly(f64),
}

/// `turbulence <x, y, z>` with its octaves, omega and lambda.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turbulence {
    pub amount: DVec3,
    pub fbm: Fbm,
}

/// A pattern as written: the function, its turbulence and its wave shaping.
#[derive(Clone, Debug, PartialEq)]
pub struct Pattern {
    pub kind: Kind,
    pub turbulence: Option<Turbulence>,
    pub wave: Wave,
    pub frequency: f64,
    pub phase: f64,
    /// POV-Ray's `noise_generator` 1, 2 or 3 (2 is POV-Ray 3.7's default).
    pub noise_generator: u8,
}

impl Pattern {
    /// A pattern with POV-Ray's defaults for its kind (marble and wood have a triangle wave).
    pub fn new(kind: Kind) -> Pattern {
        let wave = match kind {
            Kind::Marble | Kind::Wood | Kind::Spiral1(_) | Kind::Spiral2(_) => Wave::Triangle,
            _ => Wave::Ramp,
        };
        Pattern {
            kind,
            turbulence: None,
            wave,
            frequency: 1.0,
            phase: 0.0,
            noise_generator: 2,
        }
    }

    /// Patterns whose values are indices into a list of colours (0, 1 or 0, 1, 2), which
    /// frequency, phase and waves do not reshape.
    pub fn is_discrete(&self) -> bool {
        matches!(
            self.kind,
            Kind::Checker | Kind::Hexagon | Kind::Brick { .. }
        )
    }

    /// How many entries a discrete pattern picks from (0 for continuous patterns).
    pub fn list_len(&self) -> usize {
        match self.kind {
            Kind::Checker | Kind::Brick { .. } => 2,
            Kind::Hexagon => 3,
            _ => 0,
        }
    }

    /// POV-Ray's keyword for the pattern.
    pub fn name(&self) -> &'static str {
        match self.kind {
            Kind::Checker => "checker",
            Kind::Hexagon => "hexagon",
            Kind::Brick { .. } => "brick",
            Kind::Gradient(_) => "gradient",
            Kind::Radial => "radial",
            Kind::Onion => "onion",
            Kind::Leopard => "leopard",
            Kind::Bozo => "bozo",
            Kind::Dents => "dents",
            Kind::Granite => "granite",
            Kind::Wrinkles => "wrinkles",
            Kind::Marble => "marble",
            Kind::Wood => "wood",
            Kind::Agate { .. } => "agate",
            Kind::Ripples => "ripples",
            Kind::Waves => "waves",
            Kind::Spherical => "spherical",
            Kind::Boxed => "boxed",
            Kind::Cylindrical => "cylindrical",
            Kind::Planar => "planar",
            Kind::Function(_) => "function",
            Kind::Pigment(_) => "pigment_pattern",
            Kind::Crackle(_) => "crackle",
            Kind::Cells => "cells",
            Kind::Spiral1(_) => "spiral1",
            Kind::Spiral2(_) => "spiral2",
            Kind::Quilted { .. } => "quilted",
            Kind::Fractal(f) => {
                if f.julia.is_some() {
                    "julia"
                } else {
                    "mandel"
                }
            }
        }
    }

    /// Patterns that read the turbulence themselves instead of displacing the point by it.
    fn own_turbulence(&self) -> bool {
        matches!(
            self.kind,
            Kind::Marble | Kind::Wood | Kind::Agate { .. } | Kind::Spiral1(_) | Kind::Spiral2(_)
        )
    }

    /// The pattern's value at `p` in pattern space: in [0, 1] for continuous patterns, an
    /// index for discrete ones.
    pub fn value(&self, p: DVec3) -> f64 {
        self.value_displaced(self.displace(p))
    }

    /// The point moved by the turbulence (POV-Ray's warp of the point before the pattern
    /// reads it); marble, wood and agate read their turbulence themselves and keep it.
    pub fn displace(&self, p: DVec3) -> DVec3 {
        match &self.turbulence {
            Some(t) if !self.own_turbulence() => p + t.amount * noise::dturbulence(p, &t.fbm),
            _ => p,
        }
    }

    /// The value at a point already moved by [`Pattern::displace`].
    pub fn value_displaced(&self, p: DVec3) -> f64 {
        let raw = self.raw(p);
        if self.is_discrete() {
            return raw;
        }
        let mut v = raw;
        if self.frequency != 0.0 && !matches!(self.kind, Kind::Ripples | Kind::Waves) {
            // POV-Ray wraps at 1.00001 so that a value of exactly 1 keeps the map's top.
            v = (v * self.frequency + self.phase) % 1.00001;
        }
        if v < 0.0 {
            v -= v.floor();
        }
        match self.wave {
            Wave::Ramp => v,
            Wave::Triangle => triangle(v),
            Wave::Sine => 0.5 * (1.0 + (v * TAU).sin()),
            Wave::Scallop => (v * 0.5 * TAU).sin().abs(),
            Wave::Cubic => v * v * (3.0 - 2.0 * v),
            Wave::Poly(e) => v.max(0.0).powf(e),
        }
    }

    fn turb_fbm(&self) -> Fbm {
        self.turbulence.map(|t| t.fbm).unwrap_or_default()
    }

    fn raw(&self, p: DVec3) -> f64 {
        let g = self.noise_generator;
        match &self.kind {
            Kind::Checker => {
                let s = (p.x + EPSILON).floor() + (p.y + EPSILON).floor() + (p.z + EPSILON).floor();
                if (s as i64).rem_euclid(2) == 1 {
                    1.0
                } else {
                    0.0
                }
            }
            Kind::Hexagon => hexagon(p.x, p.z),
            Kind::Brick { size, mortar } => brick(p, *size, *mortar),
            Kind::Gradient(d) => {
                let r = p.dot(*d);
                if r > 1.0 { r % 1.0 } else { r }
            }
            Kind::Radial => {
                if p.x.abs() < 0.001 && p.z.abs() < 0.001 {
                    0.25
                } else {
                    0.25 + (p.x.atan2(p.z) + PI) / TAU
                }
            }
            Kind::Onion => p.length() % 1.0,
            Kind::Leopard => {
                let s = (p.x.sin() + p.y.sin() + p.z.sin()) / 3.0;
                s * s
            }
            Kind::Bozo => noise::noise(p),
            Kind::Crackle(c) => c.value(p, noise::noise),
            Kind::Cells => cells::cells(p, EPSILON),
            Kind::Spiral1(arms) | Kind::Spiral2(arms) => {
                let t = match &self.turbulence {
                    Some(t) => t.amount.x * noise::turbulence(p, &t.fbm, g),
                    None => 0.0,
                };
                if matches!(self.kind, Kind::Spiral1(_)) {
                    spiral::spiral1(p, *arms, t)
                } else {
                    spiral::spiral2(p, *arms, t)
                }
            }
            Kind::Quilted { control0, control1 } => spiral::quilted(p, *control0, *control1),
            Kind::Fractal(f) => f.value(p.x, p.y),
            Kind::Spherical => shapes::spherical(p),
            Kind::Boxed => shapes::boxed(p),
            Kind::Cylindrical => shapes::cylindrical(p),
            Kind::Planar => shapes::planar(p),
            Kind::Pigment(c) => colour::Channel::Gray.of(c.at(p)),
            Kind::Function(f) => {
                let v = f.at(p);
                // A NaN (sqrt of a negative) reads as 0, as an infinity at the map's ends.
                if v.is_nan() {
                    0.0
                } else {
                    v.clamp(-1e15, 1e15)
                }
            }
            Kind::Dents => noise::noise(p).powi(3),
            Kind::Granite => {
                let mut sum = 0.0;
                let mut freq = 1.0;
                for _ in 0..6 {
                    let n = noise::noise(p * 4.0 * freq);
                    let t = if g <= 1 {
                        (0.5 - n).abs()
                    } else {
                        (1.0 - 2.0 * n).abs().min(0.5)
                    };
                    sum += t / freq;
                    freq *= 2.0;
                }
                sum
            }
            Kind::Wrinkles => {
                let one = |q: DVec3| {
                    let n = noise::noise(q);
                    if g <= 1 {
                        n
                    } else {
                        (2.0 * n - 0.5).clamp(0.0, 1.0)
                    }
                };
                let mut value = one(p);
                let (mut lambda, mut omega) = (2.0, 0.5);
                for _ in 1..10 {
                    value += omega * one(p * lambda);
                    lambda *= 2.0;
                    omega *= 0.5;
                }
                value / 2.0
            }
            Kind::Marble => {
                let t = match &self.turbulence {
                    Some(t) => t.amount.x * noise::turbulence(p, &t.fbm, g),
                    None => 0.0,
                };
                p.x + t
            }
            Kind::Wood => {
                let (mut x, mut y) = (p.x, p.y);
                if let Some(t) = &self.turbulence {
                    let d = noise::dturbulence(p, &t.fbm);
                    x += ((p.x + d.x) * t.amount.x * TAU).sin();
                    y += ((p.y + d.y) * t.amount.y * TAU).sin();
                }
                (x * x + y * y).sqrt()
            }
            Kind::Agate { turb } => {
                let t = turb * noise::turbulence(p, &self.turb_fbm(), g);
                let n = 0.5 * (((1.3 * t + 1.1 * p.z) * TAU).sin() + 1.0);
                if n < 0.0 { 0.0 } else { n.min(1.0).powf(0.77) }
            }
            Kind::Ripples | Kind::Waves => {
                let waves = matches!(self.kind, Kind::Waves);
                let mut sum = 0.0;
                for (c, f) in wave_sources() {
                    let mut len = (p - c).length();
                    if len == 0.0 {
                        len = 1.0;
                    }
                    if waves {
                        sum += ((len * self.frequency * f + self.phase) * TAU).sin() / f;
                    } else {
                        sum += ((len * self.frequency + self.phase) * TAU).sin();
                    }
                }
                let mean = sum / WAVE_SOURCES as f64;
                if waves {
                    0.2 * (2.5 + mean)
                } else {
                    0.5 * (1.0 + mean)
                }
            }
        }
    }
}

/// POV-Ray's triangle wave: 0 → 1 → 0 over each unit.
fn triangle(v: f64) -> f64 {
    let f = v - v.floor();
    if f > 0.5 { 2.0 * (1.0 - f) } else { 2.0 * f }
}

const WAVE_SOURCES: usize = 10;

/// Ten fixed wave centres in the unit cube about the origin, each with a frequency in
/// [0.5, 1.5) (spektral's own; POV-Ray draws its own at random).
fn wave_sources() -> [(DVec3, f64); WAVE_SOURCES] {
    let mut s: u32 = 0x2026_1224;
    let mut next = || {
        // xorshift32
        s ^= s << 13;
        s ^= s >> 17;
        s ^= s << 5;
        s as f64 / u32::MAX as f64
    };
    std::array::from_fn(|_| {
        let c = DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5);
        (c, 0.5 + next())
    })
}

/// Which of three colours a point of the xz plane takes: the hexagon lattice has centres
/// a·(1.5, √3/2) + b·(0, √3) (neighbours √3 apart, circumradius 1), coloured (b − a) mod 3.
fn hexagon(x: f64, z: f64) -> f64 {
    let s3 = 3f64.sqrt();
    // Lattice coordinates: a = x / 1.5, b = (z − a·√3/2) / √3.
    let a = x / 1.5;
    let b = (z - a * s3 / 2.0) / s3;
    let (a0, b0) = (a.floor(), b.floor());
    let mut best = (f64::INFINITY, 0.0, 0.0);
    for da in 0..2 {
        for db in 0..2 {
            let (ca, cb) = (a0 + da as f64, b0 + db as f64);
            let cx = 1.5 * ca;
            let cz = ca * s3 / 2.0 + cb * s3;
            let d = (x - cx).powi(2) + (z - cz).powi(2);
            if d < best.0 {
                best = (d, ca, cb);
            }
        }
    }
    ((best.2 - best.1) as i64).rem_euclid(3) as f64
}

/// POV-Ray's brick: mortar layers between courses, and head joints offset by half a brick in
/// every other course, on both the x and z faces.
fn brick(p: DVec3, size: DVec3, mortar: f64) -> f64 {
    let fudge = EPSILON + mortar;
    let q = p + DVec3::splat(fudge);
    let frac = |v: f64| v - v.floor();
    let m = DVec3::splat(mortar) / size;
    if frac(q.y / size.y) <= m.y {
        return 0.0;
    }
    let odd = frac(q.y / size.y * 0.5) <= 0.5;
    let x_joint = if odd {
        frac(q.x / size.x)
    } else {
        frac(q.x / size.x + 0.5)
    };
    if x_joint <= m.x {
        return 0.0;
    }
    let z_joint = if odd {
        frac(q.z / size.z + 0.5)
    } else {
        frac(q.z / size.z)
    };
    if z_joint <= m.z {
        return 0.0;
    }
    1.0
}

/// Where `v` falls in a map whose entry values ascend: the two entries to blend and the
/// second one's weight. Below the first entry the first, above the last the last, at an
/// entry's own value that entry (POV-Ray's blend-map search).
pub fn search(values: &[f64], v: f64) -> (usize, usize, f64) {
    let n = values.len();
    if n == 0 {
        return (0, 0, 0.0);
    }
    if v >= values[n - 1] {
        return (n - 1, n - 1, 0.0);
    }
    let mut j = 0;
    while v > values[j] {
        j += 1;
    }
    if j == 0 || v == values[j] {
        return (j, j, 0.0);
    }
    let i = j - 1;
    let w = (v - values[i]) / (values[j] - values[i]);
    (i, j, w)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(kind: Kind, x: f64, y: f64, z: f64) -> f64 {
        Pattern::new(kind).value(DVec3::new(x, y, z))
    }

    #[test]
    fn checker_is_the_parity_of_the_unit_cells() {
        assert_eq!(v(Kind::Checker, 0.5, 0.5, 0.5), 0.0);
        assert_eq!(v(Kind::Checker, 1.5, 0.5, 0.5), 1.0);
        assert_eq!(v(Kind::Checker, 1.5, 1.5, 0.5), 0.0);
        assert_eq!(v(Kind::Checker, -0.5, 0.5, 0.5), 1.0);
        assert_eq!(v(Kind::Checker, -0.5, -0.5, -0.5), 1.0);
        assert_eq!(v(Kind::Checker, -1.5, 0.2, 7.3), 1.0);
        // A point a hair below an integer counts as on it (a floor plane at y = 0 with
        // f32 hit points lands within 1e-6 of it on either side).
        assert_eq!(v(Kind::Checker, 1.0 - 1e-12, 0.5, 0.5), 1.0);
        assert_eq!(v(Kind::Checker, 0.5, -2e-6, 0.5), 0.0);
        assert_eq!(v(Kind::Checker, 0.5, -2e-3, 0.5), 1.0);
    }

    #[test]
    fn gradient_ramps_and_wraps() {
        let g = |x: f64| v(Kind::Gradient(DVec3::X), x, 9.0, 9.0);
        assert!((g(0.25) - 0.25).abs() < 1e-12);
        assert!((g(1.75) - 0.75).abs() < 1e-12);
        assert!((g(-0.25) - 0.75).abs() < 1e-12);
        // Exactly 1 keeps the top of the map (POV wraps at 1.00001).
        assert_eq!(g(1.0), 1.0);
        let d = v(Kind::Gradient(DVec3::new(0.0, 2.0, 0.0)), 0.0, 0.2, 0.0);
        assert!((d - 0.4).abs() < 1e-12);
    }

    #[test]
    fn radial_and_onion_by_hand() {
        // 0.25 + (atan2(x, z) + π) / 2π, wrapped to [0, 1).
        let r = |x: f64, z: f64| v(Kind::Radial, x, 0.0, z);
        assert!((r(1.0, 0.0) - 0.0).abs() < 1e-4 || (r(1.0, 0.0) - 1.0).abs() < 1e-4);
        // 1.25 wraps at 1.00001 (POV-Ray's modulus), a hair below ¼.
        assert!((r(0.0, -1.0) - 0.25).abs() < 1e-4);
        assert!((r(-1.0, 0.0) - 0.5).abs() < 1e-9);
        assert!((r(0.0, 1.0) - 0.75).abs() < 1e-9);
        assert!((v(Kind::Onion, 0.75, 1.0, 0.0) - 0.25).abs() < 1e-9); // |p| = 1.25
        assert!((v(Kind::Onion, 1.2, 0.0, 1.6) - 0.0).abs() < 1e-9); // |p| = 2 → 0
        assert!((v(Kind::Onion, 0.0, 2.5, 0.0) - 0.5).abs() < 1e-9);
    }

    #[test]
    fn hexagon_colours_the_lattice() {
        let h = |x: f64, z: f64| v(Kind::Hexagon, x, 0.0, z);
        let s3 = 3f64.sqrt();
        assert_eq!(h(0.0, 0.0), 0.0);
        assert_eq!(h(0.9, 0.0), 0.0); // inside: the corner is at x = 1
        assert_eq!(h(0.0, s3), 1.0);
        assert_eq!(h(0.0, 2.0 * s3), 2.0);
        assert_eq!(h(1.5, s3 / 2.0), 2.0);
        assert_eq!(h(1.5, 1.5 * s3), 0.0);
        assert_eq!(h(-1.5, s3 / 2.0), 2.0); // mirror-symmetric about x = 0
        assert_eq!(h(0.0, -s3), 2.0);
        // Edge between the centres (0,0) and (0,√3) lies at z = √3/2.
        assert_eq!(h(0.2, s3 / 2.0 - 0.01), 0.0);
        assert_eq!(h(0.2, s3 / 2.0 + 0.01), 1.0);
    }

    #[test]
    fn brick_courses_and_joints() {
        let b = |x: f64, y: f64, z: f64| {
            v(
                Kind::Brick {
                    size: DVec3::new(8.0, 3.0, 4.5),
                    mortar: 0.5,
                },
                x,
                y,
                z,
            )
        };
        // Bed joint: y + 0.5 in [0, 0.5] mod 3.
        assert_eq!(b(3.0, -0.2, 2.0), 0.0);
        assert_eq!(b(3.0, 2.6, 2.0), 0.0);
        assert_eq!(b(3.0, 1.0, 1.0), 1.0);
        // Course 0 (y + 0.5 in (0.5, 3)): head joint where x + 0.5 mod 8 ≤ 0.5.
        assert_eq!(b(-0.2, 1.0, 2.0), 0.0);
        assert_eq!(b(7.8, 1.0, 2.0), 0.0);
        // Course 1 (y + 0.5 in (3.5, 6)): joints shifted by half a brick.
        assert_eq!(b(-0.2, 4.0, 2.0), 1.0);
        assert_eq!(b(3.8, 4.0, 2.0), 0.0);
        // The z face: course 0 has its joints at z + 0.5 + 2.25 ≡ 0 mod 4.5.
        assert_eq!(b(3.0, 1.0, 1.9), 0.0);
        assert_eq!(b(3.0, 4.0, -0.2), 0.0);
    }

    #[test]
    fn waves_and_frequency() {
        let mut p = Pattern::new(Kind::Gradient(DVec3::X));
        p.frequency = 2.0;
        p.phase = 0.1;
        assert!((p.value(DVec3::new(0.2, 0.0, 0.0)) - 0.5).abs() < 1e-9);
        p.wave = Wave::Triangle;
        assert!((p.value(DVec3::new(0.2, 0.0, 0.0)) - 1.0).abs() < 1e-9);
        p.wave = Wave::Sine;
        assert!((p.value(DVec3::new(0.2, 0.0, 0.0)) - 0.5).abs() < 1e-9);
        p.wave = Wave::Cubic;
        assert!((p.value(DVec3::new(0.05, 0.0, 0.0)) - 0.2 * 0.2 * 2.6).abs() < 1e-9);
        // Marble's default triangle wave: x = 0.25 → 0.5, x = 0.75 → 0.5, x = 0.5 → 1.
        let m = Pattern::new(Kind::Marble);
        assert!((m.value(DVec3::new(0.25, 0.0, 0.0)) - 0.5).abs() < 1e-9);
        assert!((m.value(DVec3::new(0.5, 3.0, 1.0)) - 1.0).abs() < 1e-9);
        // Wood without turbulence: rings about z.
        let w = Pattern::new(Kind::Wood);
        assert!((w.value(DVec3::new(0.3, 0.4, 9.0)) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn turbulence_is_deterministic_and_moves_the_point() {
        let mut p = Pattern::new(Kind::Checker);
        p.turbulence = Some(Turbulence {
            amount: DVec3::splat(0.8),
            fbm: Fbm::default(),
        });
        let pts: Vec<DVec3> = (0..400)
            .map(|i| DVec3::new(i as f64 * 0.173, 0.31, i as f64 * 0.057))
            .collect();
        let a: Vec<f64> = pts.iter().map(|&q| p.value(q)).collect();
        let b: Vec<f64> = pts.iter().map(|&q| p.value(q)).collect();
        assert_eq!(a, b);
        let plain = Pattern::new(Kind::Checker);
        let differ = pts
            .iter()
            .filter(|&&q| p.value(q) != plain.value(q))
            .count();
        assert!(differ > 40, "turbulence changed only {differ} of 400");
    }

    #[test]
    fn noise_patterns_stay_in_range() {
        for kind in [
            Kind::Bozo,
            Kind::Dents,
            Kind::Granite,
            Kind::Wrinkles,
            Kind::Agate { turb: 1.0 },
            Kind::Ripples,
            Kind::Waves,
            Kind::Leopard,
        ] {
            let p = Pattern::new(kind.clone());
            for i in 0..500 {
                let q = DVec3::new(i as f64 * 0.37, i as f64 * 0.11 - 3.0, i as f64 * 0.23);
                let x = p.value(q);
                assert!(
                    x.is_finite() && (0.0..=1.00001).contains(&x),
                    "{kind:?}: {x}"
                );
            }
        }
    }

    #[test]
    fn map_search_clamps_and_blends() {
        let vals = [0.2, 0.5, 0.5, 0.9];
        assert_eq!(search(&vals, 0.0), (0, 0, 0.0));
        assert_eq!(search(&vals, 0.2), (0, 0, 0.0));
        let (i, j, w) = search(&vals, 0.35);
        assert_eq!((i, j), (0, 1));
        assert!((w - 0.5).abs() < 1e-12);
        // At a repeated value the first of them; just above it the second's run.
        assert_eq!(search(&vals, 0.5), (1, 1, 0.0));
        let (i, j, w) = search(&vals, 0.7);
        assert_eq!((i, j), (2, 3));
        assert!((w - 0.5).abs() < 1e-12);
        assert_eq!(search(&vals, 1.0), (3, 3, 0.0));
        assert_eq!(search(&[0.0, 1.0], 1.0), (1, 1, 0.0));
    }
}
