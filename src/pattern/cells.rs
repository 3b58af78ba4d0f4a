//! POV-Ray's cell patterns, with POV-Ray's own cell points so the same cells appear:
//!
//! - `crackle`: one nucleus in every unit cube; the value is `form` weighing the distances
//!   (by `metric`, plus `offset`) to the nearest three nuclei of the 81 cubes around the
//!   point's own (the 5×5×5 block without the cubes two away along two or three axes), or
//!   with `solid` the noise at the nearest nucleus (a flat colour per cell);
//! - `cells`: one value per unit cube.
//!
//! The placement is POV-Ray 3.7's, as its documentation and source describe it: a cube's
//! three numbers come from a 4096-entry permutation (the identity shuffled from the top by
//! POV-Ray's LCG `r ← r·1812433253 + 12345`, seed 0, swapping entry i with
//! ((r >> 16) & 0x7fff) mod 4096), hashed through the cube's integer coordinates
//! (T[T[T[x] ^ y] ^ z], each masked to 12 bits); the hash indexes a table of 32768 uniform
//! doubles in [0, 1) drawn from MT19937 with its default seed 5489 (one 32-bit output over
//! 2³² each), the nucleus at the cube's corner plus table[h], table[h + 1], table[h + 2].
//! The code is spektral's.

use glam::DVec3;
use std::sync::OnceLock;

/// How many uniform doubles POV-Ray's pattern table holds.
const RANDS: usize = 32768;

/// POV-Ray's lattice permutation of 0..4096.
fn permutation() -> &'static [u16; 4096] {
    static T: OnceLock<[u16; 4096]> = OnceLock::new();
    T.get_or_init(|| {
        let mut t: [u16; 4096] = std::array::from_fn(|i| i as u16);
        let mut r: u32 = 0;
        for i in (0..4096).rev() {
            r = r.wrapping_mul(1_812_433_253).wrapping_add(12345);
            let j = (((r >> 16) & 0x7fff) % 4096) as usize;
            t.swap(i, j);
        }
        t
    })
}

/// The 32768 doubles of POV-Ray's pattern table: MT19937 (seed 5489) outputs over 2³².
fn rands() -> &'static [f64; RANDS] {
    static R: OnceLock<Box<[f64; RANDS]>> = OnceLock::new();
    R.get_or_init(|| {
        let mut mt = Mt19937::new(5489);
        let v: Vec<f64> = (0..RANDS)
            .map(|_| mt.next() as f64 / 4_294_967_296.0)
            .collect();
        v.into_boxed_slice().try_into().unwrap()
    })
}

/// The Mersenne Twister MT19937 (Matsumoto and Nishimura 1998), 32-bit outputs.
struct Mt19937 {
    state: [u32; 624],
    index: usize,
}

impl Mt19937 {
    fn new(seed: u32) -> Mt19937 {
        let mut state = [0u32; 624];
        state[0] = seed;
        for i in 1..624 {
            let prev = state[i - 1];
            state[i] = 1_812_433_253u32
                .wrapping_mul(prev ^ (prev >> 30))
                .wrapping_add(i as u32);
        }
        Mt19937 { state, index: 624 }
    }

    fn next(&mut self) -> u32 {
        if self.index >= 624 {
            for i in 0..624 {
                let y = (self.state[i] & 0x8000_0000) | (self.state[(i + 1) % 624] & 0x7fff_ffff);
                let mut v = self.state[(i + 397) % 624] ^ (y >> 1);
                if y & 1 != 0 {
                    v ^= 0x9908_b0df;
                }
                self.state[i] = v;
            }
            self.index = 0;
        }
        let mut y = self.state[self.index];
        self.index += 1;
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c_5680;
        y ^= (y << 15) & 0xefc6_0000;
        y ^ (y >> 18)
    }
}

/// The hash of an integer cube, an index into the pattern table (0..4096).
fn hash3(x: i32, y: i32, z: i32) -> usize {
    let t = permutation();
    let a = t[(x & 0xfff) as usize] as usize;
    let b = t[a ^ (y & 0xfff) as usize] as usize;
    t[b ^ (z & 0xfff) as usize] as usize
}

/// The nucleus of the unit cube with corner (x, y, z).
fn nucleus(x: i32, y: i32, z: i32) -> DVec3 {
    let r = rands();
    let h = hash3(x, y, z);
    DVec3::new(x as f64 + r[h], y as f64 + r[h + 1], z as f64 + r[h + 2])
}

/// The 81 cube offsets crackle searches, in POV-Ray's order.
fn cube_offsets() -> &'static [[i32; 3]; 81] {
    static C: OnceLock<[[i32; 3]; 81]> = OnceLock::new();
    C.get_or_init(|| {
        let mut out = [[0; 3]; 81];
        let mut n = 0;
        for x in -2..=2i32 {
            for y in -2..=2i32 {
                for z in -2..=2i32 {
                    let twos = [x, y, z].iter().filter(|v| v.abs() == 2).count();
                    if twos <= 1 {
                        out[n] = [x, y, z];
                        n += 1;
                    }
                }
            }
        }
        debug_assert_eq!(n, 81);
        out
    })
}

/// `crackle`'s settings: POV-Ray's defaults are form <-1, 1, 0>, metric 2, offset 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crackle {
    pub form: DVec3,
    pub metric: f64,
    pub offset: f64,
    pub solid: bool,
}

impl Default for Crackle {
    fn default() -> Self {
        Crackle {
            form: DVec3::new(-1.0, 1.0, 0.0),
            metric: 2.0,
            offset: 0.0,
            solid: false,
        }
    }
}

impl Crackle {
    /// The distance measure before its root: squared for metric 2, the sum of |d| for
    /// metric 1, the sum of |d|^metric otherwise.
    fn measure(&self, d: DVec3) -> f64 {
        if self.metric == 2.0 {
            d.length_squared()
        } else if self.metric == 1.0 {
            d.x.abs() + d.y.abs() + d.z.abs()
        } else {
            d.x.abs().powf(self.metric) + d.y.abs().powf(self.metric) + d.z.abs().powf(self.metric)
        }
    }

    fn root(&self, m: f64) -> f64 {
        if self.metric == 2.0 {
            m.sqrt()
        } else if self.metric == 1.0 {
            m
        } else {
            m.powf(1.0 / self.metric)
        }
    }

    /// The value at `p`, in [0, 1]; `noise` is the solid noise a `solid` crackle reads at
    /// the nearest nucleus.
    pub fn value(&self, p: DVec3, noise: impl Fn(DVec3) -> f64) -> f64 {
        // POV-Ray's cube: floor(p − ε) with its ε of 1e-10.
        let cell = (p - DVec3::splat(1e-10)).floor();
        if !cell.is_finite() || cell.abs().max_element() > 1e9 {
            return 0.0;
        }
        let (cx, cy, cz) = (cell.x as i32, cell.y as i32, cell.z as i32);
        let mut best = [f64::INFINITY; 3];
        let mut nearest = DVec3::ZERO;
        for o in cube_offsets() {
            let n = nucleus(cx + o[0], cy + o[1], cz + o[2]);
            let s = self.measure(n - p);
            if s < best[0] {
                best = [s, best[0], best[1]];
                nearest = n;
            } else if s < best[1] {
                best = [best[0], s, best[1]];
            } else if s < best[2] {
                best[2] = s;
            }
        }
        if self.offset != 0.0 {
            let add = if self.metric == 2.0 {
                self.offset * self.offset
            } else if self.metric == 1.0 {
                self.offset
            } else {
                self.offset.powf(self.metric)
            };
            for b in &mut best {
                *b += add;
            }
        }
        let v = if self.solid {
            noise(nearest)
        } else {
            self.form.x * self.root(best[0])
                + self.form.y * self.root(best[1])
                + self.form.z * self.root(best[2])
        };
        if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) }
    }
}

/// `cells`: the unit cube's own number in [0, 1) (the cube by floor(p + ε), `epsilon` the
/// margin that keeps a plane on a cube face in one cube).
pub fn cells(p: DVec3, epsilon: f64) -> f64 {
    let c = (p + DVec3::splat(epsilon)).floor();
    if !c.is_finite() || c.abs().max_element() > 1e9 {
        return 0.0;
    }
    rands()[hash3(c.x as i32, c.y as i32, c.z as i32)].min(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mt19937_matches_its_published_sequence() {
        // The reference implementation's first outputs for seed 5489 (the C++ standard
        // library's default); the 10000th is the standard's check value.
        let mut mt = Mt19937::new(5489);
        assert_eq!(mt.next(), 3_499_211_612);
        assert_eq!(mt.next(), 581_869_302);
        assert_eq!(mt.next(), 3_890_346_734);
        let mut mt = Mt19937::new(5489);
        let mut last = 0;
        for _ in 0..10000 {
            last = mt.next();
        }
        assert_eq!(last, 4_123_659_995);
    }

    #[test]
    fn permutation_is_a_permutation() {
        let t = permutation();
        let mut seen = vec![false; 4096];
        for &v in t.iter() {
            assert!(!seen[v as usize]);
            seen[v as usize] = true;
        }
        assert!(
            t.iter()
                .enumerate()
                .filter(|(i, v)| *i == **v as usize)
                .count()
                < 20
        );
    }

    #[test]
    fn nuclei_lie_in_their_cubes_and_repeat() {
        for (x, y, z) in [(0, 0, 0), (-1, 3, -7), (4095, -4096, 12)] {
            let n = nucleus(x, y, z);
            let c = DVec3::new(x as f64, y as f64, z as f64);
            assert!((n - c).min_element() >= 0.0 && (n - c).max_element() < 1.0);
            assert_eq!(n, nucleus(x, y, z));
        }
        // The 12-bit hash repeats every 4096 cubes.
        assert_eq!(
            nucleus(5, 6, 7) - DVec3::new(5.0, 6.0, 7.0),
            nucleus(5 + 4096, 6, 7) - DVec3::new(5.0 + 4096.0, 6.0, 7.0)
        );
    }

    #[test]
    fn crackle_is_zero_on_the_walls_and_grows_inside() {
        let c = Crackle::default();
        let no_noise = |_: DVec3| 0.5;
        // At a nucleus: nearest 0, second nearest > 0 → value = second distance (clamped).
        let n = nucleus(2, 1, -3);
        let at = c.value(n, no_noise);
        assert!(at > 0.0, "{at}");
        // Midway between two neighbouring nuclei whose cells meet there: about 0.
        let m = nucleus(2, 1, -3);
        let mut low = f64::INFINITY;
        for o in cube_offsets() {
            let q = nucleus(2 + o[0], 1 + o[1], -3 + o[2]);
            let mid = 0.5 * (m + q);
            low = low.min(c.value(mid, no_noise));
        }
        assert!(low < 1e-9, "{low}");
        // Values stay in [0, 1] and solid crackle is constant across a cell's inside.
        let solid = Crackle {
            solid: true,
            ..Crackle::default()
        };
        let f = |q: DVec3| (q.x * 0.37 + q.y * 0.11).fract().abs();
        let a = solid.value(n + DVec3::splat(0.01), f);
        let b = solid.value(n - DVec3::splat(0.01), f);
        assert_eq!(a, b);
        for i in 0..300 {
            let p = DVec3::new(i as f64 * 0.173, -(i as f64) * 0.057, i as f64 * 0.031);
            let v = c.value(p, no_noise);
            assert!((0.0..=1.0).contains(&v), "{v}");
        }
    }

    #[test]
    fn cells_are_constant_per_cube() {
        let a = cells(DVec3::new(0.2, 0.3, 0.4), 1e-4);
        assert_eq!(a, cells(DVec3::new(0.9, 0.1, 0.7), 1e-4));
        assert_ne!(a, cells(DVec3::new(1.2, 0.3, 0.4), 1e-4));
        assert!((0.0..1.0).contains(&a));
    }
}
