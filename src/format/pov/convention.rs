//! POV-Ray's conventions and their physical counterparts, in one place for the reader
//! and the writer: the handedness flip, POV's rotate and matrix forms, the spotlight
//! profile and its Mitsuba cone, and how POV light colours map to intensities. The writer
//! inverts what the reader applies, so both import these (see the conventions in `mod.rs`).

use glam::{DMat4, DVec3, DVec4};
use std::f64::consts::PI;

/// POV-Ray 3.7's spotlight profile at angle `theta` (degrees) off the axis:
/// cos^tightness θ, times a cubic smoothstep in cos θ from 0 at `falloff` to 1 at `radius`.
pub fn pov_spot_profile(radius: f64, falloff: f64, tightness: f64, theta: f64) -> f64 {
    let falloff = falloff.max(radius);
    let c = theta.to_radians().cos();
    let (lo, hi) = (falloff.to_radians().cos(), radius.to_radians().cos());
    if c < lo || c <= 0.0 {
        return 0.0;
    }
    let mut a = if tightness > 0.0 {
        c.powf(tightness)
    } else {
        1.0
    };
    if c < hi {
        let t = (c - lo) / (hi - lo);
        a *= t * t * (3.0 - 2.0 * t);
    }
    a
}

/// Mitsuba `spot` cone (beam_width, cutoff_angle) for a POV spotlight: the cutoff is the
/// falloff (or, for a tight light, where cos^tightness θ drops below 10⁻³ if that comes
/// first), and the beam is placed so that the linear ramp halves at the angle where POV-Ray's
/// profile halves: beam = 2·θ½ − cutoff, clamped to [0, cutoff].
pub fn spot_cone(radius: f64, falloff: f64, tightness: f64) -> (f64, f64) {
    let falloff = falloff.max(radius);
    let mut cutoff = falloff;
    if tightness > 0.0 {
        cutoff = cutoff.min(1e-3f64.powf(1.0 / tightness).acos().to_degrees());
    }
    if cutoff <= 0.0 {
        return (0.0, 1e-6);
    }
    if falloff == radius && tightness == 0.0 {
        return (cutoff, cutoff);
    }
    let (mut lo, mut hi) = (0.0, cutoff);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if pov_spot_profile(radius, falloff, tightness, mid) > 0.5 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let half = 0.5 * (lo + hi);
    ((2.0 * half - cutoff).clamp(0.0, cutoff), cutoff)
}

/// The POV spotlight `radius` (falloff = cutoff, tightness 0) whose profile halves where
/// Mitsuba's linear ramp from `beam` to `cutoff` does, at (beam + cutoff)/2: the inverse of
/// the POV front end's `spot_cone`. A ramp wider than POV's widest (radius 0) gets radius 0.
pub fn pov_radius_for(beam: f64, cutoff: f64) -> f64 {
    if beam >= cutoff {
        return cutoff;
    }
    let half = 0.5 * (beam + cutoff);
    let (mut lo, mut hi) = (0.0, cutoff);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if pov_spot_profile(mid, cutoff, 0.0, half) > 0.5 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

/// F = diag(1, 1, −1): POV's left-handed coordinates ↔ the IR's right-handed ones.
fn flip() -> DMat4 {
    DMat4::from_diagonal(DVec4::new(1.0, 1.0, -1.0, 1.0))
}

/// A point or vector between POV's left-handed and the IR's right-handed coordinates:
/// z negated (F is its own inverse).
pub fn flip_z(v: DVec3) -> DVec3 {
    DVec3::new(v.x, v.y, -v.z)
}

/// POV's `rotate <a,b,c>` in POV coordinates: about x, then y, then z (degrees).
pub fn pov_rotate(deg: DVec3) -> DMat4 {
    DMat4::from_rotation_z(deg.z.to_radians())
        * DMat4::from_rotation_y(deg.y.to_radians())
        * DMat4::from_rotation_x(deg.x.to_radians())
}

/// POV's `matrix <a,b,c, d,e,f, g,h,i, j,k,l>` (row form: x' = a·x + d·y + g·z + j).
pub fn pov_matrix(m: &[f64; 12]) -> DMat4 {
    DMat4::from_cols(
        DVec4::new(m[0], m[1], m[2], 0.0),
        DVec4::new(m[3], m[4], m[5], 0.0),
        DVec4::new(m[6], m[7], m[8], 0.0),
        DVec4::new(m[9], m[10], m[11], 1.0),
    )
}

/// A POV-space transform as the IR's right-handed one: F·M·F.
pub fn to_right_handed(m: DMat4) -> DMat4 {
    flip() * m * flip()
}

// ---------------------------------------------------------------------------------------
// Light intensities
// ---------------------------------------------------------------------------------------

/// The intensity per unit of POV colour of a point light at `distance` from the camera's
/// look_at point: I = π·c·d² gives a diffuse surface there POV-Ray's brightness (POV:
/// pigment·diffuse·c·cosθ; physical: (ρ/π)·I·cosθ/d²).
pub fn point_light_scale(distance: f64) -> f64 {
    PI * distance * distance
}

/// The inverse of [`point_light_scale`]: the POV colour c = I / (π·d²) of a light of
/// intensity `intensity` at squared distance `distance_squared` from the look_at point.
pub fn point_light_colour(intensity: [f64; 3], distance_squared: f64) -> [f64; 3] {
    intensity.map(|v| v / (PI * distance_squared))
}

/// POV-Ray's light fading at `distance` with `fade_distance` fd and `fade_power` p:
/// 2 / (1 + (d/fd)^p).
pub fn pov_fade(distance: f64, fade_distance: f64, fade_power: f64) -> f64 {
    2.0 / (1.0 + (distance / fade_distance).powf(fade_power))
}

/// The irradiance E = π·c of a `parallel` light of colour c: what a point light of the same
/// colour gives at the look_at distance.
pub fn parallel_irradiance(colour: [f64; 3]) -> [f64; 3] {
    colour.map(|c| c * PI)
}

/// The inverse of [`parallel_irradiance`]: c = E / π.
pub fn parallel_colour(irradiance: [f64; 3]) -> [f64; 3] {
    irradiance.map(|v| v / PI)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spot_cone_round_trips_through_pov() {
        // A ramp wider than POV's widest (radius 0) cannot be matched: radius 0 is nearest.
        assert!(pov_radius_for(10.0, 35.0) < 1e-6);
        for (beam, cutoff) in [(15.0, 20.0), (25.0, 35.0), (12.0, 12.0), (8.0, 10.0)] {
            let r = pov_radius_for(beam, cutoff);
            let (b2, c2) = spot_cone(r, cutoff, 0.0);
            assert!(
                (c2 - cutoff).abs() < 1e-9 && (b2 - beam).abs() < 1e-6,
                "{beam} {cutoff}: {r} → {b2} {c2}"
            );
        }
    }
}
