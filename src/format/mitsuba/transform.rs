//! Transforms: Mitsuba's translate, scale, rotate, matrix and lookat, and the `<transform>`
//! element that composes them in file order.

use super::props::{attr_number, parse_numbers, parse_vec_attr, parse_xyz, required};
use super::xml::{Node, check_attrs};
use crate::diag::{Diagnostic, Result};
use glam::{DMat3, DMat4, DVec3, DVec4};

/// `translate`.
pub fn translate(v: DVec3) -> DMat4 {
    DMat4::from_translation(v)
}

/// `scale`.
pub fn scale(v: DVec3) -> DMat4 {
    DMat4::from_scale(v)
}

/// `rotate` about `axis` by `angle_deg`, as Mitsuba builds it: Rodrigues' formula
/// c·I + s·[a]ₓ + (1 − c)·a·aᵀ with the axis as given (Mitsuba does not normalise it).
pub fn rotate(axis: DVec3, angle_deg: f64) -> DMat4 {
    let (s, c) = angle_deg.to_radians().sin_cos();
    let a = axis;
    let m = 1.0 - c;
    let rows = [
        [
            a.x * a.x * m + c,
            a.x * a.y * m - a.z * s,
            a.x * a.z * m + a.y * s,
        ],
        [
            a.y * a.x * m + a.z * s,
            a.y * a.y * m + c,
            a.y * a.z * m - a.x * s,
        ],
        [
            a.z * a.x * m - a.y * s,
            a.z * a.y * m + a.x * s,
            a.z * a.z * m + c,
        ],
    ];
    let r = DMat3::from_cols(
        DVec3::new(rows[0][0], rows[1][0], rows[2][0]),
        DVec3::new(rows[0][1], rows[1][1], rows[2][1]),
        DVec3::new(rows[0][2], rows[1][2], rows[2][2]),
    );
    DMat4::from_mat3(r)
}

/// A 4×4 matrix from 16 numbers in row-major order.
pub fn matrix_row_major(v: &[f64; 16]) -> DMat4 {
    DMat4::from_cols_array(v).transpose()
}

/// Mitsuba's `coordinate_system` (Duff et al. 2017): the first tangent of a frame around `n`.
pub(crate) fn coordinate_system_first(n: DVec3) -> DVec3 {
    let sign = 1f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    DVec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x)
}

/// `lookat`: columns left = normalize(up × dir), up' = dir × left, dir, origin. `None` if
/// the frame is degenerate (target = origin, or up parallel to the view direction).
pub fn look_at(origin: DVec3, target: DVec3, up: Option<DVec3>) -> Option<DMat4> {
    let dir = (target - origin).try_normalize()?;
    let up = match up {
        Some(u) => u,
        None => coordinate_system_first(dir),
    };
    let left = up.cross(dir).try_normalize()?;
    let new_up = dir.cross(left);
    Some(DMat4::from_cols(
        left.extend(0.0),
        new_up.extend(0.0),
        dir.extend(0.0),
        DVec4::new(origin.x, origin.y, origin.z, 1.0),
    ))
}

/// `<transform>`: operations composed in file order, each applied after the previous ones.
pub(crate) fn transform(node: &Node) -> Result<DMat4> {
    let mut m = DMat4::IDENTITY;
    for op in &node.children {
        let t = match op.tag.as_str() {
            "translate" => {
                check_attrs(op, &["value", "x", "y", "z"])?;
                translate(parse_xyz(op, Some(0.0), false)?)
            }
            "scale" => {
                check_attrs(op, &["value", "x", "y", "z"])?;
                scale(parse_xyz(op, Some(1.0), true)?)
            }
            "rotate" => {
                check_attrs(op, &["value", "x", "y", "z", "angle"])?;
                let axis = parse_xyz(op, Some(0.0), false)?;
                let angle = attr_number(op, "angle")?.ok_or_else(|| {
                    Diagnostic::at(&op.span, "<rotate> needs an \"angle\" attribute (degrees)")
                })?;
                if axis == DVec3::ZERO {
                    return Err(Diagnostic::at(&op.span, "<rotate> needs a non-zero axis")
                        .with_hint("e.g. <rotate y=\"1\" angle=\"45\"/>"));
                }
                rotate(axis, angle)
            }
            "matrix" => {
                check_attrs(op, &["value"])?;
                let a = required(op, "value")?;
                let v = parse_numbers(a)?;
                match v.len() {
                    16 => matrix_row_major(&v.try_into().unwrap()),
                    9 => {
                        let r = DMat3::from_cols_array(&v.try_into().unwrap()).transpose();
                        DMat4::from_mat3(r)
                    }
                    n => {
                        return Err(Diagnostic::at(
                            &a.span,
                            format!(
                                "<matrix>: \"value\" must hold 16 numbers (row-major 4×4) or 9 (3×3), found {n}"
                            ),
                        ));
                    }
                }
            }
            "lookat" => {
                check_attrs(op, &["origin", "target", "up"])?;
                let origin = parse_vec_attr(required(op, "origin")?)?;
                let target = parse_vec_attr(required(op, "target")?)?;
                let up = op.attr("up").map(parse_vec_attr).transpose()?;
                look_at(origin, target, up).ok_or_else(|| {
                    Diagnostic::at(&op.span, "<lookat>: degenerate frame")
                        .with_hint("target must differ from origin, and up must not be parallel to target − origin")
                })?
            }
            other => {
                return Err(Diagnostic::at(
                    &op.span,
                    format!("unknown transform operation <{other}>"),
                )
                .with_hint("a <transform> holds translate, rotate, scale, matrix and lookat"));
            }
        };
        m = t * m;
    }
    if !m.is_finite() {
        return Err(Diagnostic::at(&node.span, "the transform is not finite"));
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn translate_then_rotate_z90() {
        // <translate x="1"/><rotate z="1" angle="90"/>: M = R · T.
        let m = rotate(DVec3::Z, 90.0) * translate(DVec3::X);
        let p = m.transform_point3(DVec3::ZERO);
        assert!(p.distance(DVec3::new(0.0, 1.0, 0.0)) < 1e-12, "{p}");
        let q = m.transform_point3(DVec3::X);
        assert!(q.distance(DVec3::new(0.0, 2.0, 0.0)) < 1e-12, "{q}");
    }

    #[test]
    fn rotate_axis_is_not_normalised() {
        // Mitsuba: rotate([0,0,2], 90) = [[0,-2,0],[2,0,0],[0,0,4]].
        let m = rotate(DVec3::new(0.0, 0.0, 2.0), 90.0);
        let c = m.to_cols_array_2d();
        assert!(
            close(c[1][0], -2.0, 1e-12) && close(c[0][1], 2.0, 1e-12) && close(c[2][2], 4.0, 1e-12)
        );
    }

    #[test]
    fn lookat_matches_mitsuba() {
        // Mitsuba 3.9, lookat origin (1,2,3) target 0 up y.
        let m = look_at(DVec3::new(1.0, 2.0, 3.0), DVec3::ZERO, Some(DVec3::Y)).unwrap();
        let want = [
            [-0.948683, -0.169031, -0.267261, 1.0],
            [0.0, 0.845154, -0.534522, 2.0],
            [0.316228, -0.507093, -0.801784, 3.0],
        ];
        for (r, row) in want.iter().enumerate() {
            for (c, &v) in row.iter().enumerate() {
                assert!(
                    close(m.row(r)[c], v, 1e-6),
                    "({r},{c}) {} vs {v}",
                    m.row(r)[c]
                );
            }
        }
        // Without up: origin (0,0,5) → 0 gives columns (0,1,0), (1,0,0), (0,0,-1).
        let m = look_at(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, None).unwrap();
        assert!(m.x_axis.truncate().distance(DVec3::Y) < 1e-12);
        assert!(m.y_axis.truncate().distance(DVec3::X) < 1e-12);
    }
}
