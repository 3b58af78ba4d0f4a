//! POV-Ray's `normal { }`: a pattern that tilts the shading normal (bump mapping without a
//! height field), as POV-Ray 3.7 documents and computes it:
//!
//! - the normal is carried into the pattern's space (as a normal: by the inverse transpose
//!   of the point map) and made unit there, perturbed, carried back and made unit again,
//!   so a bump's depth does not change with `scale` (`no_bump_scale` keeps the lengths);
//! - `bumps`, `dents`, `wrinkles`, `ripples` and `waves` have their own normal functions:
//!   vector noise, vector noise weighted by noise³, a ten-octave sum of |vector noise|, and
//!   the waves' radial slopes (sin of the distance to each wave centre, along the offset);
//! - any other pattern is read as a height: four samples at the corners of a regular
//!   tetrahedron `accuracy` around the point give its slope, which tilts the normal by
//!   bump_size · 5 · 0.02/accuracy times the samples along the corner directions (about
//!   −2/15 of bump_size times the gradient); `slope_map` reshapes the value into heights and slopes
//!   (Hermite between entries);
//! - `normal_map` (and the normals listed after checker, hexagon, brick) picks normals by
//!   the pattern's value and blends the two tilted normals linearly.
//!
//! The noise is spektral's (`noise`), so the bumps fall elsewhere than POV-Ray's but their
//! statistics match (`DNOISE_SPREAD`).

use super::{Kind, Pattern, WAVE_SOURCES, noise, search, wave_sources};
use glam::{DMat3, DMat4, DVec3};
use std::f64::consts::TAU;

/// Scales spektral's vector noise to POV-Ray's `DNoise` for the normal functions: measured
/// on a lit plane with `normal { bumps }` rendered by POV-Ray against spektral's
/// (tests/pov_crosscheck.rs, `normals_match_povray`: the spread of the shading).
pub const DNOISE_SPREAD: f64 = 1.0;

/// POV-Ray's default bump_size.
pub const DEFAULT_AMOUNT: f64 = 0.5;

/// POV-Ray's default `accuracy` (the sample spacing of a pattern's slope).
pub const DEFAULT_ACCURACY: f64 = 0.02;

/// How the normal's pattern tilts the normal.
#[derive(Clone, Debug, PartialEq)]
pub enum Perturb {
    /// The pattern's own normal function (bumps, dents, wrinkles, ripples, waves).
    Own,
    /// The pattern's value as a height: its slope from four samples `accuracy` around the
    /// point; `slope_map` entries are (value, height, slope), values ascending.
    Slope {
        accuracy: f64,
        slope_map: Vec<(f64, f64, f64)>,
    },
    /// `normal_map` or listed normals: (value, normal), values ascending.
    Map(Vec<(f64, Normal)>),
}

/// A `normal { }` as written.
#[derive(Clone, Debug, PartialEq)]
pub struct Normal {
    /// The pattern (for `bumps` its kind is `Bozo`; for the map the picking pattern).
    pub pattern: Pattern,
    pub perturb: Perturb,
    /// bump_size.
    pub amount: f64,
    /// The enclosing space → this normal's pattern space (a normal_map entry's enclosing
    /// space is the map's pattern space).
    pub to_pattern: DMat4,
    /// POV-Ray's default: the normal is made unit before and after its transforms;
    /// `no_bump_scale` turns that off.
    pub bump_scale: bool,
}

/// The corners of a regular tetrahedron around the origin (unit distance), whose sum is 0
/// and whose outer products sum to 4/3 of the identity.
const TETRAHEDRON: [DVec3; 4] = [
    DVec3::new(0.942_809_041_582_063_4, -1.0 / 3.0, 0.0),
    DVec3::new(-0.471_404_520_791_031_7, -1.0 / 3.0, 0.816_496_580_927_726),
    DVec3::new(-0.471_404_520_791_031_7, -1.0 / 3.0, -0.816_496_580_927_726),
    DVec3::new(0.0, 1.0, 0.0),
];

impl Normal {
    /// A normal with POV-Ray's defaults around `pattern`.
    pub fn new(pattern: Pattern, perturb: Perturb) -> Normal {
        Normal {
            pattern,
            perturb,
            amount: DEFAULT_AMOUNT,
            to_pattern: DMat4::IDENTITY,
            bump_scale: true,
        }
    }

    /// Whether POV-Ray gives the pattern a normal function of its own.
    pub fn has_own_function(kind: &Kind) -> bool {
        matches!(
            kind,
            Kind::Bozo | Kind::Dents | Kind::Wrinkles | Kind::Ripples | Kind::Waves
        )
    }

    /// The tilted normal at point `p`, both in the enclosing space (`n` of any length).
    /// The result is unit unless `no_bump_scale` was given.
    pub fn perturb(&self, n: DVec3, p: DVec3) -> DVec3 {
        self.perturb_both([n, n], p)[0]
    }

    /// Two normals tilted at the same point, the pattern read once: POV-Ray tilts the
    /// normal turned towards the ray, so a surface seen from both sides needs `n` and −n.
    pub fn perturb_both(&self, n: [DVec3; 2], p: DVec3) -> [DVec3; 2] {
        let unit = |v: DVec3| {
            if self.bump_scale {
                v.try_normalize().unwrap_or(v)
            } else {
                v
            }
        };
        let l = DMat3::from_mat4(self.to_pattern);
        let q = self.to_pattern.transform_point3(p);
        // Normals go by the inverse transpose of the map that moves points.
        let to_pattern = l.inverse().transpose();
        let mut np = n.map(|v| unit(to_pattern * unit(v)));
        match &self.perturb {
            Perturb::Own => {
                let t = self.own(self.pattern.displace(q));
                np = np.map(|v| v + t);
            }
            Perturb::Slope {
                accuracy,
                slope_map,
            } => {
                let centre = self.pattern.displace(q);
                let k = -5.0 * self.amount * DEFAULT_ACCURACY / accuracy;
                let mut t = DVec3::ZERO;
                for v in TETRAHEDRON {
                    let at = centre + *accuracy * v;
                    t += (slope_height(self.pattern.value_displaced(at), slope_map) * k) * v;
                }
                np = np.map(|v| v + t);
            }
            Perturb::Map(entries) => {
                let values: Vec<f64> = entries.iter().map(|e| e.0).collect();
                let (i, j, w) = search(&values, self.pattern.value(q));
                if let Some((_, a)) = entries.get(i) {
                    let na = a.perturb_both(np, q);
                    np = match entries.get(j) {
                        Some((_, b)) if j != i && w > 0.0 => {
                            let nb = b.perturb_both(np, q);
                            [0, 1].map(|k| na[k] * (1.0 - w) + nb[k] * w)
                        }
                        _ => na,
                    };
                }
            }
        }
        [0, 1].map(|k| {
            let out = unit(l.transpose() * unit(np[k]));
            if out.is_finite() { out } else { n[k] }
        })
    }

    /// The tilt of the normal functions of bumps, dents, wrinkles, ripples and waves at
    /// `c` (pattern space, turbulence applied).
    fn own(&self, c: DVec3) -> DVec3 {
        let a = self.amount;
        let dn = |p: DVec3| DNOISE_SPREAD * noise::dnoise(p);
        match self.pattern.kind {
            Kind::Bozo => a * dn(c),
            Kind::Dents => {
                // POV-Ray's vector noise is built on the scalar noise's lattice: its x
                // component is the scalar noise itself before the shift into [0, 1]. So
                // where `dents` weighs the tilt by noise³, the x tilt grows with the same
                // noise, not independently of it (without that the tilt spreads 2/3 as
                // much as POV-Ray's and its mean shading is off by 0.03).
                let g = noise::gradient_noise(c);
                let mut d = dn(c);
                d.x = DNOISE_SPREAD * g;
                a * noise::noise(c).powi(3) * d
            }
            Kind::Wrinkles => {
                let mut sum = DVec3::ZERO;
                let mut scale = 1.0;
                for _ in 0..10 {
                    sum += dn(c * scale).abs() / scale;
                    scale *= 2.0;
                }
                a * sum
            }
            Kind::Ripples | Kind::Waves => {
                let waves = matches!(self.pattern.kind, Kind::Waves);
                let (freq, phase) = (self.pattern.frequency, self.pattern.phase);
                let mut sum = DVec3::ZERO;
                for (centre, f) in wave_sources() {
                    let d = c - centre;
                    let mut len = d.length();
                    if len == 0.0 {
                        len = 1.0;
                    }
                    let s = if waves {
                        ((len * freq * f + phase) * TAU).sin() * a / f
                    } else {
                        ((len * freq + phase) * TAU).sin() * a
                    };
                    sum += d * (s / (len * WAVE_SOURCES as f64));
                }
                sum
            }
            _ => DVec3::ZERO,
        }
    }
}

/// The height a slope map gives a pattern value (the value itself without a map): the
/// cubic Hermite curve through the two entries around it, with their slopes.
fn slope_height(v: f64, map: &[(f64, f64, f64)]) -> f64 {
    if map.is_empty() {
        return v;
    }
    let values: Vec<f64> = map.iter().map(|e| e.0).collect();
    let (i, j, t) = search(&values, v);
    let (_, h0, s0) = map[i];
    if i == j {
        return h0;
    }
    let (_, h1, s1) = map[j];
    let (t2, t3) = (t * t, t * t * t);
    h0 * (2.0 * t3 - 3.0 * t2 + 1.0)
        + s0 * (t3 - 2.0 * t2 + t)
        + h1 * (3.0 * t2 - 2.0 * t3)
        + s1 * (t3 - t2)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn slope(kind: Kind) -> Normal {
        Normal::new(
            Pattern::new(kind),
            Perturb::Slope {
                accuracy: DEFAULT_ACCURACY,
                slope_map: Vec::new(),
            },
        )
    }

    #[test]
    fn tetrahedron_sums_to_zero_and_spans_evenly() {
        let sum: DVec3 = TETRAHEDRON.iter().copied().sum();
        assert!(sum.length() < 1e-12);
        let mut m = DMat3::ZERO;
        for v in TETRAHEDRON {
            assert!((v.length() - 1.0).abs() < 1e-12);
            m += DMat3::from_cols(v * v.x, v * v.y, v * v.z);
        }
        assert!(m.abs_diff_eq(DMat3::IDENTITY * (4.0 / 3.0), 1e-12));
    }

    #[test]
    fn a_ramp_tilts_the_normal_against_its_gradient() {
        // gradient x rises along +x: the normal leans towards −x by 2/15 of bump_size
        // (5 · 0.02 · 4/3 per unit of slope), then is made unit.
        let mut g = slope(Kind::Gradient(DVec3::X));
        g.amount = 1.5;
        let n = g.perturb(DVec3::Z, DVec3::new(0.3, 0.2, 0.0));
        let want = DVec3::new(-1.5 * 5.0 * 0.02 * 4.0 / 3.0, 0.0, 1.0).normalize();
        assert!((n - want).length() < 1e-9, "{n} vs {want}");
        // A scale of the normal does not change the tilt of a linear ramp's bumps...
        g.to_pattern = DMat4::from_scale(DVec3::splat(0.25));
        let m = g.perturb(DVec3::Z, DVec3::new(1.2, 0.0, 0.0));
        assert!((m - want).length() < 1e-6, "{m}");
        // ...unless no_bump_scale: the pattern-space normal keeps its length (4 here), so
        // the same tilt is a quarter as steep (a height field stretched 4 times).
        g.bump_scale = false;
        let m = g.perturb(DVec3::Z, DVec3::new(1.2, 0.0, 0.0));
        assert!((m.x / m.z - 0.25 * want.x / want.z).abs() < 1e-6, "{m}");
    }

    #[test]
    fn onion_tilts_towards_its_centre_and_accuracy_does_not_scale_it() {
        let o = slope(Kind::Onion);
        let p = DVec3::new(0.5, 0.0, 0.0);
        let n = o.perturb(DVec3::Z, p);
        // Only the samples' curvature (second order in accuracy) leans it off the x axis.
        assert!(n.x < -0.05 && n.y.abs() < 1e-3, "{n}");
        let mut coarse = slope(Kind::Onion);
        coarse.perturb = Perturb::Slope {
            accuracy: 0.005,
            slope_map: Vec::new(),
        };
        let m = coarse.perturb(DVec3::Z, p);
        assert!((m - n).length() < 1e-3, "{m} vs {n}");
    }

    #[test]
    fn slope_map_is_hermite_through_its_entries() {
        let map = [(0.0, 0.0, 1.0), (0.5, 1.0, 0.0), (1.0, 0.0, -1.0)];
        assert_eq!(slope_height(0.0, &map), 0.0);
        assert!((slope_height(0.5, &map) - 1.0).abs() < 1e-12);
        assert!((slope_height(0.25, &map) - (0.125 + 0.5)).abs() < 1e-12);
        assert_eq!(slope_height(0.7, &[]), 0.7);
    }

    #[test]
    fn own_functions_stay_finite_and_tilt() {
        for kind in [
            Kind::Bozo,
            Kind::Dents,
            Kind::Wrinkles,
            Kind::Ripples,
            Kind::Waves,
        ] {
            let b = Normal::new(Pattern::new(kind.clone()), Perturb::Own);
            let mut tilted = 0;
            for i in 0..200 {
                let p = DVec3::new(i as f64 * 0.137, 0.0, i as f64 * 0.071);
                let n = b.perturb(DVec3::Y, p);
                assert!(n.is_finite() && (n.length() - 1.0).abs() < 1e-9, "{kind:?}");
                tilted += (n.y < 0.9999) as usize;
            }
            assert!(tilted > 100, "{kind:?} tilted {tilted} of 200");
        }
    }

    #[test]
    fn a_map_blends_its_normals_by_the_pattern() {
        let flat = Normal {
            amount: 0.0,
            ..slope(Kind::Onion)
        };
        let ramp = slope(Kind::Gradient(DVec3::X));
        let m = Normal::new(
            Pattern::new(Kind::Gradient(DVec3::Y)),
            Perturb::Map(vec![(0.0, flat), (1.0, ramp.clone())]),
        );
        let at = |y: f64| m.perturb(DVec3::Z, DVec3::new(0.3, y, 0.0));
        assert!((at(0.0) - DVec3::Z).length() < 1e-9);
        let full = ramp.perturb(DVec3::Z, DVec3::new(0.3, 0.999, 0.0));
        assert!((at(0.999) - full).length() < 1e-2);
        let half = at(0.5);
        assert!(half.x < 0.0 && half.x > full.x);
    }
}
