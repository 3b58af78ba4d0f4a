//! A field of view as a scene file gives it: an angle along an axis, or a lens focal length
//! (Mitsuba's `fov`/`fov_axis`/`focal_length`), and its conversion to the horizontal angle
//! for an image of a given size. A projector keeps its field of view as written, because
//! its image (whose aspect decides the horizontal angle) is only read at bind time.

/// A field of view as written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Fov {
    /// `fov` degrees along `axis`.
    Angle { degrees: f64, axis: FovAxis },
    /// `focal_length` in millimetres on a 36 × 24 mm frame, along its diagonal.
    FocalLength { mm: f64 },
}

impl Fov {
    /// The horizontal field of view (degrees) for an image of `width` × `height` pixels.
    pub fn x_degrees(&self, width: u32, height: u32) -> f64 {
        match *self {
            Fov::Angle { degrees, axis } => fov_to_x(degrees, axis, width, height),
            Fov::FocalLength { mm } => fov_to_x(
                focal_length_to_diagonal_fov(mm),
                FovAxis::Diagonal,
                width,
                height,
            ),
        }
    }
}

/// Sensor frame of Mitsuba's `perspective` camera for `focal_length`.
const FRAME_MM: (f64, f64) = (36.0, 24.0);

/// The diagonal field of view (degrees) of a lens of `focal_mm` on a 36 × 24 mm frame.
pub fn focal_length_to_diagonal_fov(focal_mm: f64) -> f64 {
    let diag = (FRAME_MM.0 * FRAME_MM.0 + FRAME_MM.1 * FRAME_MM.1).sqrt();
    2.0 * (diag / (2.0 * focal_mm)).atan().to_degrees()
}

/// Mitsuba's `fov_axis` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FovAxis {
    X,
    Y,
    Diagonal,
    Smaller,
    Larger,
}

/// Converts a field of view along `axis` into the horizontal one, for a film of
/// `width` × `height` pixels (degrees in, degrees out).
pub fn fov_to_x(fov: f64, axis: FovAxis, width: u32, height: u32) -> f64 {
    let (w, h) = (width as f64, height as f64);
    let axis = match axis {
        FovAxis::Smaller => {
            if w <= h {
                FovAxis::X
            } else {
                FovAxis::Y
            }
        }
        FovAxis::Larger => {
            if w >= h {
                FovAxis::X
            } else {
                FovAxis::Y
            }
        }
        a => a,
    };
    let t = (fov.to_radians() * 0.5).tan();
    let tx = match axis {
        FovAxis::X => return fov,
        FovAxis::Y => t * w / h,
        FovAxis::Diagonal => t * w / (w * w + h * h).sqrt(),
        _ => unreachable!(),
    };
    2.0 * tx.atan().to_degrees()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn fov_conversions_match_mitsuba() {
        // x_fov measured from Mitsuba 3.9 (mi.traverse(sensor)['x_fov']).
        let d50 = focal_length_to_diagonal_fov(50.0);
        assert!(close(
            fov_to_x(d50, FovAxis::Diagonal, 768, 576),
            38.18484115600586,
            1e-4
        ));
        assert!(close(
            fov_to_x(d50, FovAxis::Diagonal, 128, 128),
            34.022056579589844,
            1e-4
        ));
        assert!(close(
            fov_to_x(d50, FovAxis::Diagonal, 100, 200),
            21.902137756347656,
            1e-4
        ));
        let d35 = focal_length_to_diagonal_fov(35.0);
        assert!(close(
            fov_to_x(d35, FovAxis::Diagonal, 768, 576),
            52.62254333496094,
            1e-4
        ));
        let cases = [
            (FovAxis::X, 200, 100, 40.0),
            (FovAxis::X, 100, 200, 40.0),
            (FovAxis::Y, 200, 100, 72.10477447509766),
            (FovAxis::Y, 100, 200, 20.628210067749023),
            (FovAxis::Diagonal, 200, 100, 36.064788818359375),
            (FovAxis::Diagonal, 100, 200, 18.49018669128418),
            (FovAxis::Smaller, 200, 100, 72.10477447509766),
            (FovAxis::Smaller, 100, 200, 40.0),
            (FovAxis::Larger, 200, 100, 40.0),
            (FovAxis::Larger, 100, 200, 20.628210067749023),
        ];
        for (axis, w, h, want) in cases {
            let got = fov_to_x(40.0, axis, w, h);
            assert!(close(got, want, 1e-4), "{axis:?} {w}x{h}: {got} vs {want}");
        }
    }
}
