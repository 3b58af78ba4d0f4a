//! Honest image comparison (design.md §5): per-value Z/t-tests with a Šidák correction,
//! image-mean tests from independent sub-images, relMSE for time-vs-error curves.

/// Outcome of the per-value test over n values.
#[derive(Clone, Debug)]
pub struct ValueTestReport {
    pub n: usize,
    /// Values whose p-value fell at or below the Šidák-corrected α (NaN counts as rejected).
    pub rejected: usize,
    /// Rejections allowed: 0.25% of n.
    pub allowed: usize,
    pub alpha: f64,
    pub passed: bool,
}

/// Compares estimates `a` and `b` with variances of their means `va`, `vb`, each estimated
/// from `ka`, `kb` independent sub-images (`None` = known exactly, e.g. a closed form with
/// zero variance). Uses Welch's t with Satterthwaite's degrees of freedom per value.
///
/// Differences below what float32 accumulation resolves are no evidence of bias: each
/// value's variance gets a floor of (4e-7·max(|a|, |b|))² + (1e-6·mean|b|)², a few ulps of
/// the value and a millionth of the image's scale. (Without it, pixels that read exactly
/// 0 or 1 in every batch, with variances near 1e-18, fail on rounding alone.)
pub fn value_test(
    a: &[f64],
    va: &[f64],
    ka: Option<u32>,
    b: &[f64],
    vb: &[f64],
    kb: Option<u32>,
) -> ValueTestReport {
    let n = a.len();
    let alpha = 1.0 - 0.99f64.powf(1.0 / n as f64);
    let scale = b
        .iter()
        .filter(|v| v.is_finite())
        .map(|v| v.abs())
        .sum::<f64>()
        / n.max(1) as f64;
    let mut rejected = 0;
    for i in 0..n {
        let resolution = 4e-7 * a[i].abs().max(b[i].abs());
        let var = va[i] + vb[i] + resolution * resolution + (1e-6 * scale).powi(2);
        let diff = a[i] - b[i];
        let p = if !(diff.is_finite() && var.is_finite()) {
            0.0
        } else if var <= 0.0 {
            if diff == 0.0 { 1.0 } else { 0.0 }
        } else {
            let t = diff.abs() / var.sqrt();
            let dof_term =
                |v: f64, k: Option<u32>| k.map_or(0.0, |k| v * v / (k.max(2) - 1) as f64);
            let denom = dof_term(va[i], ka) + dof_term(vb[i], kb);
            if denom > 0.0 {
                student_t_two_sided_p(t, var * var / denom)
            } else {
                normal_two_sided_p(t)
            }
        };
        if p <= alpha {
            rejected += 1;
        }
    }
    let allowed = (n as f64 * 0.0025) as usize;
    ValueTestReport {
        n,
        rejected,
        allowed,
        alpha,
        passed: rejected <= allowed,
    }
}

/// The image-mean test: the difference of two means must lie within `bound` (4) standard
/// errors, the standard errors coming from the spread of independent sub-image means.
#[derive(Clone, Debug)]
pub struct MeanTestReport {
    pub mean_a: f64,
    pub mean_b: f64,
    pub standard_error: f64,
    pub sigmas: f64,
    pub passed: bool,
}

///
/// The images are float32, so means closer than float32's resolution of them are equal: the
/// standard error is at least one float32 epsilon of the larger mean (a channel that is 1 in
/// every pixel, such as an alpha, has a spread of rounding noise only: 1 − 1.2e-8 in
/// Mitsuba's image against spektral's 1 is no difference).
pub fn mean_test(mean_a: f64, se_a: f64, mean_b: f64, se_b: f64, bound: f64) -> MeanTestReport {
    let resolution = f32::EPSILON as f64 * mean_a.abs().max(mean_b.abs());
    let se = (se_a * se_a + se_b * se_b).sqrt().max(resolution);
    let sigmas = if se > 0.0 {
        (mean_a - mean_b).abs() / se
    } else if mean_a == mean_b {
        0.0
    } else {
        f64::INFINITY
    };
    MeanTestReport {
        mean_a,
        mean_b,
        standard_error: se,
        sigmas,
        passed: sigmas <= bound,
    }
}

/// Mean and standard error of a set of independent sub-image means.
pub fn mean_and_standard_error(batch_means: &[f64]) -> (f64, f64) {
    let k = batch_means.len() as f64;
    let mean = batch_means.iter().sum::<f64>() / k;
    if k < 2.0 {
        return (mean, f64::NAN);
    }
    let var = batch_means.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (k - 1.0);
    (mean, (var / k).sqrt())
}

/// relMSE = mean((a − b)² / (b² + 0.01)), the one number for time-vs-error curves.
pub fn relmse(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2) / (y * y + 0.01))
        .sum::<f64>()
        / a.len() as f64
}

/// P(|Z| ≥ z) for a standard normal.
pub fn normal_two_sided_p(z: f64) -> f64 {
    erfc(z / std::f64::consts::SQRT_2)
}

/// P(|T| ≥ t) for Student's t with `dof` degrees of freedom: I_{ν/(ν+t²)}(ν/2, ½).
pub fn student_t_two_sided_p(t: f64, dof: f64) -> f64 {
    if !dof.is_finite() || dof > 1e6 {
        return normal_two_sided_p(t);
    }
    regularized_incomplete_beta(dof / (dof + t * t), 0.5 * dof, 0.5)
}

/// Complementary error function with relative error below 1.2e-7 (Chebyshev fit).
pub fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 { r } else { 2.0 - r }
}

fn ln_gamma(x: f64) -> f64 {
    // Lanczos approximation (g = 7, n = 9).
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        return (std::f64::consts::PI / (std::f64::consts::PI * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + 7.5;
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// I_x(a, b) by Lentz's continued fraction.
pub fn regularized_incomplete_beta(x: f64, a: f64, b: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x >= 1.0 {
        return 1.0;
    }
    let front =
        (ln_gamma(a + b) - ln_gamma(a) - ln_gamma(b) + a * x.ln() + b * (1.0 - x).ln()).exp();
    if x > (a + 1.0) / (a + b + 2.0) {
        return 1.0 - regularized_incomplete_beta(1.0 - x, b, a);
    }
    let tiny = 1e-300;
    let mut f = 1.0;
    let mut c = 1.0;
    let mut d = 1.0 - (a + b) * x / (a + 1.0);
    if d.abs() < tiny {
        d = tiny;
    }
    d = 1.0 / d;
    f *= d;
    for m in 1..300 {
        let m = m as f64;
        let num = m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
        for num in [
            num,
            -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0)),
        ] {
            d = 1.0 + num * d;
            if d.abs() < tiny {
                d = tiny;
            }
            c = 1.0 + num / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            f *= c * d;
        }
        if (c * d - 1.0).abs() < 1e-15 {
            break;
        }
    }
    front * f / a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_tail_values() {
        assert!((normal_two_sided_p(1.959_964) - 0.05).abs() < 1e-6);
        assert!((normal_two_sided_p(5.0) / 5.733_031e-7 - 1.0).abs() < 1e-5);
    }

    #[test]
    fn student_t_tail_values() {
        // t = 2.039513 is the two-sided 5% point for 31 degrees of freedom.
        assert!((student_t_two_sided_p(2.039_513, 31.0) - 0.05).abs() < 1e-5);
        // One degree of freedom is Cauchy: P(|T| ≥ 1) = ½.
        assert!((student_t_two_sided_p(1.0, 1.0) - 0.5).abs() < 1e-9);
        // Heavier tails than the normal.
        assert!(student_t_two_sided_p(5.0, 31.0) > 20.0 * normal_two_sided_p(5.0));
    }

    #[test]
    fn value_test_rejects_a_shift_and_accepts_noise() {
        let n = 10_000;
        // Deterministic pseudo-noise with unit variance.
        let noise: Vec<f64> = (0..n)
            .map(|i| ((i as f64 * 0.618_033_988_75).fract() - 0.5) * 12f64.sqrt())
            .collect();
        let a: Vec<f64> = noise.iter().map(|e| 1.0 + 0.01 * e).collect();
        let var = vec![1e-4; n];
        let b = vec![1.0; n];
        let zero = vec![0.0; n];
        assert!(value_test(&a, &var, Some(32), &b, &zero, None).passed);
        let shifted: Vec<f64> = a.iter().map(|x| x + 0.08).collect();
        assert!(!value_test(&shifted, &var, Some(32), &b, &zero, None).passed);
        let mut with_nan = a.clone();
        for v in with_nan.iter_mut().take(100) {
            *v = f64::NAN;
        }
        assert!(!value_test(&with_nan, &var, Some(32), &b, &zero, None).passed);
    }
}
