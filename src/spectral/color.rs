//! Colour spaces: CIE XYZ ↔ linear sRGB (the matrices Mitsuba 3 uses), the sRGB transfer
//! curve, and luminance.

/// XYZ → linear sRGB (D65 white), exactly Mitsuba's matrix.
pub const XYZ_TO_SRGB: [[f32; 3]; 3] = [
    [3.240479, -1.537150, -0.498535],
    [-0.969256, 1.875991, 0.041556],
    [0.055648, -0.204043, 1.057311],
];

/// Linear sRGB → XYZ, exactly Mitsuba's matrix (the rounded inverse of [`XYZ_TO_SRGB`]).
pub const SRGB_TO_XYZ: [[f32; 3]; 3] = [
    [0.412453, 0.357580, 0.180423],
    [0.212671, 0.715160, 0.072169],
    [0.019334, 0.119193, 0.950227],
];

#[inline]
fn mul(m: &[[f32; 3]; 3], v: [f32; 3]) -> [f32; 3] {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}

/// CIE XYZ → linear sRGB.
#[inline]
pub fn xyz_to_linear_srgb(xyz: [f32; 3]) -> [f32; 3] {
    mul(&XYZ_TO_SRGB, xyz)
}

/// Linear sRGB → CIE XYZ.
#[inline]
pub fn linear_srgb_to_xyz(rgb: [f32; 3]) -> [f32; 3] {
    mul(&SRGB_TO_XYZ, rgb)
}

/// The sRGB transfer curve (linear → encoded), IEC 61966-2-1, made odd-symmetric so that
/// out-of-gamut negative values keep their sign; NaN stays NaN.
#[inline]
pub fn srgb_encode(linear: f32) -> f32 {
    let a = linear.abs();
    let e = if a <= 0.003_130_8 {
        12.92 * a
    } else {
        1.055 * a.powf(1.0 / 2.4) - 0.055
    };
    e.copysign(linear)
}

/// Inverse of [`srgb_encode`] (encoded → linear).
#[inline]
pub fn srgb_decode(encoded: f32) -> f32 {
    let a = encoded.abs();
    let l = if a <= 0.040_45 {
        a / 12.92
    } else {
        ((a + 0.055) / 1.055).powf(2.4)
    };
    l.copysign(encoded)
}

/// Luminance Y of a linear sRGB colour (the Y row of [`SRGB_TO_XYZ`]).
#[inline]
pub fn luminance(rgb: [f32; 3]) -> f32 {
    SRGB_TO_XYZ[1][0] * rgb[0] + SRGB_TO_XYZ[1][1] * rgb[1] + SRGB_TO_XYZ[1][2] * rgb[2]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrices_are_inverse_to_six_digits() {
        for k in 0..3 {
            let mut e = [0.0f32; 3];
            e[k] = 1.0;
            let back = linear_srgb_to_xyz(xyz_to_linear_srgb(e));
            for j in 0..3 {
                let want = if j == k { 1.0 } else { 0.0 };
                assert!((back[j] - want).abs() < 2e-6, "{k},{j}: {}", back[j]);
            }
        }
    }

    #[test]
    fn white_is_d65() {
        let xyz = linear_srgb_to_xyz([1.0; 3]);
        assert!((xyz[0] - 0.950456).abs() < 1e-6, "{:?}", xyz);
        assert!((xyz[1] - 1.0).abs() < 1e-6);
        assert!((xyz[2] - 1.088754).abs() < 1e-6);
        assert!((luminance([1.0; 3]) - 1.0).abs() < 1e-6);
        assert_eq!(luminance([0.0, 1.0, 0.0]), 0.715160);
    }

    #[test]
    fn exact_matrix_entries() {
        assert_eq!(
            xyz_to_linear_srgb([1.0, 0.0, 0.0]),
            [3.240479, -0.969256, 0.055648]
        );
        assert_eq!(
            xyz_to_linear_srgb([0.0, 0.0, 1.0]),
            [-0.498535, 0.041556, 1.057311]
        );
        assert_eq!(
            linear_srgb_to_xyz([0.0, 1.0, 0.0]),
            [0.357580, 0.715160, 0.119193]
        );
    }

    #[test]
    fn transfer_curve() {
        assert_eq!(srgb_encode(0.0), 0.0);
        assert!((srgb_encode(1.0) - 1.0).abs() < 1e-6);
        assert!(
            (srgb_encode(0.18) - 0.461_356).abs() < 1e-5,
            "{}",
            srgb_encode(0.18)
        );
        assert_eq!(srgb_encode(0.002), 12.92 * 0.002);
        assert!((srgb_decode(0.5) - 0.214_041).abs() < 1e-5);
        assert_eq!(srgb_encode(-0.5), -srgb_encode(0.5));
        for i in 0..=1000 {
            let x = i as f32 / 1000.0;
            assert!((srgb_decode(srgb_encode(x)) - x).abs() < 2e-6, "{x}");
        }
        // continuous at the knee
        let k = 0.003_130_8f32;
        assert!((12.92 * k - (1.055 * k.powf(1.0 / 2.4) - 0.055)).abs() < 1e-6);
    }
}
