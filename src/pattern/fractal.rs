//! POV-Ray's fractal patterns `mandel` and `julia`, projected on the xy plane as POV-Ray
//! 3.7 documents them: z starts at the point (x + iy) and repeats z ← zⁿ + c (c the point
//! for mandel, the given coordinate for julia) until |z|² > 4 or the iterations run out.
//! An escaping point takes the `exterior` colour of (type, factor), one still inside the
//! `interior` colour; POV-Ray's defaults are exterior 1, 1 (iterations done over the limit)
//! and interior 0, 1.

/// A `mandel` or `julia` pattern as written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fractal {
    /// julia's constant c (None: mandel, c is the point).
    pub julia: Option<[f64; 2]>,
    pub iterations: u32,
    /// The power n of z ← zⁿ + c (2 by default).
    pub exponent: u32,
    /// (type 0–6, factor).
    pub interior: (u8, f64),
    /// (type 0–8, factor).
    pub exterior: (u8, f64),
}

impl Fractal {
    pub fn new(julia: Option<[f64; 2]>, iterations: u32) -> Fractal {
        Fractal {
            julia,
            iterations,
            exponent: 2,
            interior: (0, 1.0),
            exterior: (1, 1.0),
        }
    }

    /// The pattern's value at (x, y).
    pub fn value(&self, x: f64, y: f64) -> f64 {
        let (cr, ci) = match self.julia {
            Some([r, i]) => (r, i),
            None => (x, y),
        };
        let (mut a, mut b) = (x, y);
        let mut mindist2 = a * a + b * b;
        for col in 0..self.iterations {
            (a, b) = power(a, b, self.exponent.max(2));
            a += cr;
            b += ci;
            let dist2 = a * a + b * b;
            mindist2 = mindist2.min(dist2);
            if dist2 > 4.0 {
                return self.exterior_value(col, a, b);
            }
        }
        self.interior_value(a, b, mindist2)
    }

    fn exterior_value(&self, iters: u32, a: f64, b: f64) -> f64 {
        let (kind, f) = self.exterior;
        match kind {
            0 => f,
            1 => iters as f64 / self.iterations.max(1) as f64,
            2 => a * f,
            3 => b * f,
            4 => a * a * f,
            5 => b * b * f,
            6 => (a * a + b * b).sqrt() * f,
            7 => {
                let m = f as u32;
                if m == 0 { 0.0 } else { (iters % m) as f64 / f }
            }
            8 => (iters % (1 + f as u32)) as f64 / f,
            _ => 0.0,
        }
    }

    fn interior_value(&self, a: f64, b: f64, mindist2: f64) -> f64 {
        let (kind, f) = self.interior;
        match kind {
            0 => f,
            1 => mindist2.sqrt() * f,
            2 => a * f,
            3 => b * f,
            4 => a * a * f,
            5 => b * b * f,
            // POV-Ray scales only b² here (its formula reads a² + b²·factor).
            6 => a * a + b * b * f,
            _ => 0.0,
        }
    }
}

/// (a + ib)ⁿ.
fn power(a: f64, b: f64, n: u32) -> (f64, f64) {
    match n {
        2 => (a * a - b * b, 2.0 * a * b),
        3 => (a * a * a - 3.0 * a * b * b, 3.0 * a * a * b - b * b * b),
        4 => {
            let (a2, b2) = (a * a, b * b);
            (
                a2 * a2 - 6.0 * a2 * b2 + b2 * b2,
                4.0 * (a2 * a * b - a * b2 * b),
            )
        }
        _ => {
            let (mut r, mut i) = (a, b);
            for _ in 1..n {
                (r, i) = (r * a - i * b, r * b + i * a);
            }
            (r, i)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inside_and_outside_the_mandelbrot_set() {
        let m = Fractal::new(None, 50);
        // The origin and −1 never escape: interior type 0, factor 1.
        assert_eq!(m.value(0.0, 0.0), 1.0);
        assert_eq!(m.value(-1.0, 0.0), 1.0);
        // 1 + 0i: 1 → 2 → 5 escapes at the second step (col 1): 1/50.
        assert!((m.value(1.0, 0.0) - 1.0 / 50.0).abs() < 1e-12);
        // Far outside: escapes at once.
        assert_eq!(m.value(3.0, 0.0), 0.0);
    }

    #[test]
    fn julia_uses_its_constant_and_powers_agree() {
        let j = Fractal::new(Some([0.0, 0.0]), 30);
        // z ← z²: inside the unit disc stays, outside escapes.
        assert_eq!(j.value(0.5, 0.5), 1.0);
        assert!(j.value(1.2, 0.3) < 1.0);
        for n in 2..=6 {
            let (a, b) = (0.3, -0.7);
            let (r, i) = power(a, b, n);
            let (mut er, mut ei) = (1.0, 0.0);
            for _ in 0..n {
                (er, ei) = (er * a - ei * b, er * b + ei * a);
            }
            assert!((r - er).abs() < 1e-12 && (i - ei).abs() < 1e-12, "{n}");
        }
    }
}
