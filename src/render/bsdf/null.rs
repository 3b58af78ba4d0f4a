//! `null`: no surface. Sampling passes straight through (a delta event of weight 1); it
//! has nothing to evaluate. Also here: what the volumetric integrator asks of any BSDF
//! on a shadow ray, [`null_transmission`] (Mitsuba's `eval_null_transmission`: the part of
//! the light that passes a surface unchanged in direction), and whether a sample was such
//! a pass-through ([`is_pass_through`]), which does not count as a bounce there.

use super::{Bsdf, BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::geometry::Frame;
use crate::render::polarization::MuellerSpectrum;
use crate::render::polarization::bsdf::{LocalMueller, PolarizedModel, s_axis};
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// A straight pass-through is a delta transmission.
pub const FLAGS: BsdfFlags = BsdfFlags::DELTA_TRANSMISSION;

/// The `null` BSDF (it has no parameters).
#[derive(Clone, Copy, Debug)]
pub struct Null;

impl BsdfModel for Null {
    fn flags(&self) -> BsdfFlags {
        FLAGS
    }

    delta_lobes_only!();

    /// Straight through, polarization unchanged.
    fn polarized_model(
        &self,
        _sp: &ShadingPoint,
        _frame: &Frame,
        wi: Vec3,
        wo: Vec3,
        _wl: &Wavelengths,
    ) -> PolarizedModel {
        PolarizedModel::Normalised(LocalMueller {
            m: MuellerSpectrum::IDENTITY,
            in_basis: s_axis(-wo),
            out_basis: s_axis(wi),
        })
    }

    fn sample(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        _u_lobe: f32,
        _u_dir: Vec2,
        _wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        Some(BsdfSample {
            wo: -wi,
            pdf: 1.0,
            weight: SampledSpectrum::ONE,
            delta: true,
            eta: 1.0,
        })
    }
}

/// True when the sample `bs` taken for `wi` continued the path straight on through the
/// surface: Mitsuba's `Null` lobes (`null`, the pass-through of `mask`, the transmission of
/// `thindielectric`), which `volpath` crosses without counting a bounce.
pub fn is_pass_through(bs: &BsdfSample, wi: Vec3) -> bool {
    bs.delta && bs.eta == 1.0 && bs.wo == -wi
}

/// The light a surface passes straight on along `-wi` (`wi` local, toward where the ray
/// came from): 1 for `null`, the slab's T' for `thindielectric`, the transparent part of a
/// `mask`, a blend's mix; 0 for every surface that stops a shadow ray.
pub fn null_transmission(
    bsdf: &Bsdf,
    sp: &ShadingPoint,
    wi: Vec3,
    wl: &Wavelengths,
) -> SampledSpectrum {
    match bsdf {
        Bsdf::Null => SampledSpectrum::ONE,
        Bsdf::ThinDielectric(b) => {
            let r = b.reflectance_per_lambda(wi.z.abs(), wl);
            (SampledSpectrum::ONE - r) * b.transmittance.eval(sp, wl)
        }
        Bsdf::Mask { opacity, nested } => {
            let a = opacity.eval_1(sp);
            let a = if a.is_nan() { 0.0 } else { a.clamp(0.0, 1.0) };
            let through = if a > 0.0 {
                null_transmission(nested, sp, wi, wl) * a
            } else {
                SampledSpectrum::ZERO
            };
            SampledSpectrum::splat(1.0 - a) + through
        }
        Bsdf::Blend(b) => {
            let w = b.weight.eval_1(sp).clamp(0.0, 1.0);
            null_transmission(&b.first, sp, wi, wl) * (1.0 - w)
                + null_transmission(&b.second, sp, wi, wl) * w
        }
        Bsdf::TwoSided { front, back } => {
            if wi.z >= 0.0 {
                null_transmission(front, sp, wi, wl)
            } else {
                null_transmission(back, sp, -wi, wl)
            }
        }
        _ => SampledSpectrum::ZERO,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::bsdf::thindielectric::ThinDielectric;
    use crate::render::texture::Tex;

    const SP: ShadingPoint = ShadingPoint::FLAT;

    #[test]
    fn null_passes_everything_straight_on() {
        let wl = Wavelengths::sample_visible(0.3);
        let wi = Vec3::new(0.3, -0.2, 0.9).normalize();
        let s = Bsdf::Null
            .sample(&SP, wi, 0.7, Vec2::ZERO, &mut wl.clone())
            .unwrap();
        assert_eq!(s.wo, -wi);
        assert_eq!(s.weight, SampledSpectrum::ONE);
        assert!(is_pass_through(&s, wi));
        assert!(Bsdf::Null.is_delta());
        assert_eq!(
            null_transmission(&Bsdf::Null, &SP, wi, &wl),
            SampledSpectrum::ONE
        );
        // An opaque surface stops shadow rays.
        let d = Bsdf::Diffuse {
            reflectance: Tex::constant(0.5),
        };
        assert!(null_transmission(&d, &SP, wi, &wl).is_black());
    }

    #[test]
    fn thin_dielectric_passes_one_minus_its_slab_reflectance() {
        let wl = Wavelengths::sample_visible(0.6);
        let b = ThinDielectric {
            eta: 1.5,
            dispersion: None,
            reflectance: Tex::constant(1.0),
            transmittance: Tex::constant(1.0),
        };
        // Normal incidence: R = 0.04, R' = 2R/(1+R), T' = 1 − R'.
        let t = null_transmission(
            &Bsdf::ThinDielectric(Box::new(b.clone())),
            &SP,
            Vec3::Z,
            &wl,
        );
        let r = 0.04f32;
        assert!((t.0[2] - (1.0 - 2.0 * r / (1.0 + r))).abs() < 1e-5, "{t:?}");
        // Its transmission lobe is a pass-through, its reflection not.
        let bsdf = Bsdf::ThinDielectric(Box::new(b));
        let wi = Vec3::new(0.0, 0.6, 0.8);
        let through = bsdf
            .sample(&SP, wi, 0.99, Vec2::ZERO, &mut wl.clone())
            .unwrap();
        assert!(is_pass_through(&through, wi));
        let mirror = bsdf
            .sample(&SP, wi, 0.0, Vec2::ZERO, &mut wl.clone())
            .unwrap();
        assert!(!is_pass_through(&mirror, wi));
    }
}
