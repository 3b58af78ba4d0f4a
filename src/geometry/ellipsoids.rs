//! Mitsuba's `ellipsoids` data: a PLY table with one row per ellipsoid, as Mitsuba 3.9.1
//! reads it (src/shapes/ellipsoids.h): every property a 32-bit float, the first six
//! `x y z nx ny nz`, the last seven `scale_0 scale_1 scale_2 rot_0 rot_1 rot_2 rot_3`,
//! anything between them extra attributes (3D Gaussian splats' colours and opacity,
//! which a surface renderer does not use). Scales are stored as logarithms (the
//! centre's scale is exp(scale_i), at least 10⁻⁶) and the rotation as a quaternion with
//! its real part first.

use glam::{DMat3, DMat4, DQuat, DVec3};

/// The names Mitsuba requires first and last in each row.
const FIRST: [&str; 6] = ["x", "y", "z", "nx", "ny", "nz"];
const LAST: [&str; 7] = [
    "scale_0", "scale_1", "scale_2", "rot_0", "rot_1", "rot_2", "rot_3",
];

/// The placement of each ellipsoid of `bytes` (a PLY file) in the shape's space: the
/// map of the unit sphere onto the ellipsoid drawn at `extent` times its scales.
///
/// `to_world` places the data as Mitsuba does: each centre through the whole transform,
/// the rotation part of its polar decomposition turning each ellipsoid and the mean of
/// its stretch's diagonal scaling it (the same as transforming the ellipsoids for a
/// rotation and uniform scale; Mitsuba keeps them ellipsoids this way under any other).
pub fn placements(
    bytes: &[u8],
    scale_factor: f64,
    extent: f64,
    to_world: DMat4,
) -> Result<Vec<DMat4>, String> {
    let (element, names, values) = super::ply::float_table(bytes)?;
    let n = names.len();
    if n < FIRST.len() + LAST.len() {
        return Err(format!(
            "element \"{element}\" has {n} properties; an ellipsoid needs at least 13 ({} … {})",
            FIRST.join(" "),
            LAST.join(" ")
        ));
    }
    let first_ok = names[..6].iter().zip(FIRST).all(|(a, b)| a == b);
    let last_ok = names[n - 7..].iter().zip(LAST).all(|(a, b)| a == b);
    if !first_ok || !last_ok {
        return Err(format!(
            "element \"{element}\" has properties {}; Mitsuba's ellipsoids need {} first and {} last",
            names.join(" "),
            FIRST.join(" "),
            LAST.join(" ")
        ));
    }
    let lin = DMat3::from_mat4(to_world);
    if !(lin.determinant() > 0.0) || !to_world.is_finite() {
        return Err("the ellipsoids' to_world must keep handedness and be invertible (Mitsuba turns each ellipsoid by the rotation of its polar decomposition)".into());
    }
    let (rotation, stretch) = polar(lin);
    let world_scale = (stretch.x_axis.x + stretch.y_axis.y + stretch.z_axis.z) / 3.0;
    let world_turn = DQuat::from_mat3(&rotation);
    let mut out = Vec::with_capacity(values.len() / n);
    for (row, v) in values.chunks_exact(n).enumerate() {
        if let Some(k) = v.iter().position(|x| !x.is_finite()) {
            return Err(format!(
                "{element} {row}: property \"{}\" is not finite",
                names[k]
            ));
        }
        let v: Vec<f64> = v.iter().map(|&x| x as f64).collect();
        let centre = to_world.transform_point3(DVec3::new(v[0], v[1], v[2]));
        let scale = DVec3::new(v[n - 7], v[n - 6], v[n - 5])
            .map(|s| (s as f32).exp().max(1e-6) as f64)
            * (scale_factor * world_scale * extent);
        // Stored as (r, i, j, k).
        let q = DQuat::from_xyzw(v[n - 3], v[n - 2], v[n - 1], v[n - 4]);
        if !(q.length() > 0.0) {
            return Err(format!("{element} {row}: the rotation quaternion is zero"));
        }
        let turn = (world_turn * q).normalize();
        let m = DMat4::from_translation(centre) * DMat4::from_quat(turn) * DMat4::from_scale(scale);
        if !m.is_finite() || !(DMat3::from_mat4(m).determinant().abs() > 0.0) {
            return Err(format!(
                "{element} {row}: the ellipsoid is degenerate or too large"
            ));
        }
        out.push(m);
    }
    Ok(out)
}

/// The polar decomposition M = Q·S (Q a rotation, S symmetric) by Newton's iteration
/// Q ← (Q + Q⁻ᵀ)/2, 25 steps as Mitsuba's `transform_decompose` takes.
fn polar(m: DMat3) -> (DMat3, DMat3) {
    let mut q = m;
    for _ in 0..25 {
        let next = (q + q.inverse().transpose()) * 0.5;
        if next.abs_diff_eq(q, 1e-15) {
            q = next;
            break;
        }
        q = next;
    }
    (q, q.transpose() * m)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ply(rows: &[[f32; 13]]) -> Vec<u8> {
        let mut out = format!(
            "ply\nformat binary_little_endian 1.0\nelement vertex {}\n",
            rows.len()
        );
        for name in FIRST.iter().chain(&LAST) {
            out += &format!("property float {name}\n");
        }
        out += "end_header\n";
        let mut bytes = out.into_bytes();
        for r in rows {
            for v in r {
                bytes.extend_from_slice(&v.to_le_bytes());
            }
        }
        bytes
    }

    /// The sphere's points land on the ellipsoid with the file's centre, exp(scales)
    /// times the extent as semi-axes, turned by the quaternion (real part first).
    #[test]
    fn rows_place_the_unit_sphere_on_their_ellipsoid() {
        let (a, b, c) = (0.3f32, 0.1f32, 0.2f32);
        // 90° about z: (cos 45°, 0, 0, sin 45°) as (r, i, j, k).
        let h = std::f32::consts::FRAC_1_SQRT_2;
        let row = [
            1.0,
            2.0,
            3.0,
            0.0,
            0.0,
            0.0,
            a.ln(),
            b.ln(),
            c.ln(),
            h,
            0.0,
            0.0,
            h,
        ];
        let m = placements(&ply(&[row]), 1.0, 3.0, DMat4::IDENTITY).unwrap();
        let x = m[0].transform_point3(DVec3::X);
        // The x semi-axis 3·0.3 turned onto +y.
        assert!((x - DVec3::new(1.0, 2.9, 3.0)).length() < 1e-6, "{x}");
        let z = m[0].transform_point3(DVec3::Z);
        assert!((z - DVec3::new(1.0, 2.0, 3.6)).length() < 1e-6, "{z}");
        // A rotating, uniformly scaling to_world moves the centre and scales the axes.
        let w = DMat4::from_scale(DVec3::splat(2.0)) * DMat4::from_rotation_x(0.5);
        let m2 = placements(&ply(&[row]), 0.5, 3.0, w).unwrap();
        // Centre: through the whole transform; axes: turned, scaled by 2 · 0.5.
        assert!((m2[0].w_axis - w * m[0].w_axis).length() < 1e-6);
        let expect = DMat3::from_rotation_x(0.5) * DMat3::from_mat4(m[0]);
        let diff = DMat3::from_mat4(m2[0]) - expect;
        assert!(
            diff.to_cols_array().iter().all(|d| d.abs() < 1e-6),
            "{diff}"
        );
    }

    #[test]
    fn malformed_tables_are_refused() {
        let mut good = [0.0; 13];
        good[9] = 1.0;
        let mut nan = good;
        nan[2] = f32::NAN;
        let err = placements(&ply(&[good, nan]), 1.0, 3.0, DMat4::IDENTITY).unwrap_err();
        assert!(err.contains("vertex 1") && err.contains("\"z\""), "{err}");
        let mut zero_q = good;
        zero_q[9] = 0.0;
        let err = placements(&ply(&[zero_q]), 1.0, 3.0, DMat4::IDENTITY).unwrap_err();
        assert!(err.contains("quaternion"), "{err}");
        let text = b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n";
        let err = placements(text, 1.0, 3.0, DMat4::IDENTITY).unwrap_err();
        assert!(err.contains("at least 13"), "{err}");
        let typed = b"ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nend_header\n0\n";
        let err = placements(typed, 1.0, 3.0, DMat4::IDENTITY).unwrap_err();
        assert!(err.contains("not a float"), "{err}");
        let mirror = DMat4::from_scale(DVec3::new(-1.0, 1.0, 1.0));
        let err = placements(&ply(&[good]), 1.0, 3.0, mirror).unwrap_err();
        assert!(err.contains("handedness"), "{err}");
        // A truncated body.
        let mut short = ply(&[good]);
        short.truncate(short.len() - 4);
        assert!(placements(&short, 1.0, 3.0, DMat4::IDENTITY).is_err());
    }
}
