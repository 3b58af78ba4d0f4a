//! Wavefront OBJ meshes: spektral's own reader, one pass over the bytes.
//!
//! What it reads, and how it meets what spektral read before through `tobj` (the same
//! vertices in the same order, so images stay the same bits) and what Mitsuba 3.9.1 reads:
//! - `v x y z`, optionally `w` (divides x, y, z; 0 is an error) or `r g b` (ignored);
//!   `vt u v` (a third number and anything after are ignored, as by Mitsuba); `vn x y z`
//!   (likewise). A position or normal that is NaN or infinite is an error (Mitsuba's too).
//! - `f` with corners `v`, `v/vt`, `v//vn`, `v/vt/vn`: 1-based indices, or negative ones
//!   counting back from the last element defined so far (which Mitsuba refuses). Every index
//!   must name an element defined above the face. A polygon is a fan around its first corner,
//!   (0, 1, 2), (0, 2, 3), … as Mitsuba and tobj triangulate it; faces of one or two corners
//!   are ignored, as are `l` and `p` (polylines and points, which Mitsuba ignores too).
//! - Vertices are the distinct (v, vt, vn) triples of the whole file in order of first use:
//!   faces of different `o` or `g` groups that name the same triple share its vertex, as in
//!   Mitsuba 3.9.1 (one mesh per file, so normals computed on load are smooth across the
//!   groups' seams; tobj, which spektral read through before, made vertices per group). A
//!   file some of whose corners lack normals drops all of them (normals are then computed
//!   on load; Mitsuba leaves such vertices' normals unwritten). Corners without a texture coordinate in a file where
//!   other corners have one get uv (0, 0): Mitsuba 3.9.1 leaves their uv unwritten (zeros
//!   or garbage, measured), and spektral no longer drops the uvs the other corners give.
//! - `#` starts a comment anywhere. A `\` ending a line of a `v`, `vt`, `vn`, `f`, `l` or `p`
//!   statement continues it on the next line (the OBJ specification's rule; tobj refused
//!   such lines, Mitsuba misread them). Everything else (`mtllib`, `usemtl`, `s`, …) is
//!   ignored: materials come from the scene file.
//!
//! Numbers parse as Rust's `f32::from_str` does (correctly rounded): short decimals exactly by
//! one IEEE operation (Clinger's fast path), everything else by the standard library.
//! Errors are located (`line:col` in the OBJ file) and never panic.

use super::mesh::TriMesh;
use glam::{Vec2, Vec3};

/// A located error in an OBJ file.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjError {
    pub line: u32,
    pub col: u32,
    pub message: String,
    pub hint: &'static str,
}

/// No element: a corner without a texture coordinate or normal, an empty chain.
const NONE: u32 = u32::MAX;

/// The mesh of an OBJ file's bytes.
pub fn parse(bytes: &[u8]) -> Result<TriMesh, ObjError> {
    let mut r = Reader::new(bytes);
    if let Err(e) = std::str::from_utf8(bytes) {
        let at = e.valid_up_to();
        let (line, col) = r.locate(at);
        return Err(ObjError {
            line,
            col,
            message: format!("the OBJ file is not UTF-8 text (byte offset {at})"),
            hint: "an OBJ file is text; is this a binary file (PLY, serialized)?",
        });
    }
    r.run()?;
    Ok(r.out)
}

#[derive(Clone, Copy)]
struct Binding {
    vt: u32,
    vn: u32,
    out: u32,
    next: u32,
}

struct Reader<'a> {
    b: &'a [u8],
    pos: usize,
    /// 1-based line of `pos`, and the offset where that line starts.
    line: u32,
    line_start: usize,
    positions: Vec<Vec3>,
    texcoords: Vec<Vec2>,
    normals: Vec<Vec3>,
    /// Per position: the first of its (vt, vn) bindings.
    head: Vec<u32>,
    bindings: Vec<Binding>,
    /// The (v, vt, vn) of the face being read.
    corners: Vec<[u32; 3]>,
    out: TriMesh,
}

impl<'a> Reader<'a> {
    fn new(b: &'a [u8]) -> Self {
        let guess = b.len() / 64;
        Reader {
            b,
            pos: 0,
            line: 1,
            line_start: 0,
            positions: Vec::with_capacity(guess),
            texcoords: Vec::new(),
            normals: Vec::new(),
            head: Vec::with_capacity(guess),
            bindings: Vec::with_capacity(guess),
            corners: Vec::new(),
            out: TriMesh::default(),
        }
    }

    /// Line and column (in characters) of byte `at`.
    fn locate(&self, at: usize) -> (u32, u32) {
        let at = at.min(self.b.len());
        let start = self.b[..at]
            .iter()
            .rposition(|&c| c == b'\n')
            .map_or(0, |i| i + 1);
        let line = 1 + self.b[..start].iter().filter(|&&c| c == b'\n').count() as u32;
        (line, col_of(&self.b[start..at]))
    }

    fn error(&self, at: usize, message: String, hint: &'static str) -> ObjError {
        // `at` is on the current line, or on an earlier one of a continued statement.
        let (line, col) = if at >= self.line_start {
            (self.line, col_of(&self.b[self.line_start..at]))
        } else {
            self.locate(at)
        };
        ObjError {
            line,
            col,
            message,
            hint,
        }
    }

    fn run(&mut self) -> Result<(), ObjError> {
        while self.pos < self.b.len() {
            match self.token(false) {
                None => {}
                Some((s, e)) => match &self.b[s..e] {
                    b"v" => self.vertex()?,
                    b"vt" => self.texcoord()?,
                    b"vn" => self.normal()?,
                    b"f" => self.face()?,
                    b"l" | b"p" => while self.token(true).is_some() {},
                    // `o` and `g` (and everything else) do not split the mesh.
                    _ => {}
                },
            }
            self.next_line();
        }
        if self.out.normals.len() != self.out.positions.len() {
            self.out.normals.clear();
        }
        // Corners without a texture coordinate, in a file where others have one, get
        // (0, 0) (see `bind`).
        if !self.out.uvs.is_empty() {
            self.out.uvs.resize(self.out.positions.len(), Vec2::ZERO);
        }
        Ok(())
    }

    /// Skips the rest of the line and its newline.
    fn next_line(&mut self) {
        match memchr(b'\n', &self.b[self.pos..]) {
            Some(i) => {
                self.pos += i + 1;
                self.line += 1;
                self.line_start = self.pos;
            }
            None => self.pos = self.b.len(),
        }
    }

    /// The next token of the statement (start and end offsets), or None at its end (a
    /// newline, a `#` or the end of the file; the position is left there). With `continued`,
    /// a `\` before the newline joins the next line.
    #[inline]
    fn token(&mut self, continued: bool) -> Option<(usize, usize)> {
        let b = self.b;
        loop {
            while self.pos < b.len() && CLASS[b[self.pos] as usize] == SPACE {
                self.pos += 1;
            }
            let Some(&c) = b.get(self.pos) else {
                return None;
            };
            if c == b'\n' || c == b'#' {
                return None;
            }
            if continued && c == b'\\' {
                let mut k = self.pos + 1;
                while k < b.len() && matches!(b[k], b' ' | b'\t' | b'\r') {
                    k += 1;
                }
                if k >= b.len() {
                    self.pos = k;
                    return None;
                }
                if b[k] == b'\n' {
                    self.pos = k + 1;
                    self.line += 1;
                    self.line_start = self.pos;
                    continue;
                }
            }
            let s = self.pos;
            while self.pos < b.len() && CLASS[b[self.pos] as usize] == WORD {
                self.pos += 1;
            }
            return Some((s, self.pos));
        }
    }

    /// The next number of a `v`, `vt` or `vn` statement, or None at its end.
    fn number(&mut self, what: &str, hint: &'static str) -> Result<Option<f32>, ObjError> {
        let Some((s, e)) = self.token(true) else {
            return Ok(None);
        };
        match parse_f32(&self.b[s..e]) {
            Some(v) => Ok(Some(v)),
            None => Err(self.error(
                s,
                format!("{what}: `{}` is not a number", show(&self.b[s..e])),
                hint,
            )),
        }
    }

    /// `count` numbers of a statement that starts at `at`.
    fn numbers<const N: usize>(
        &mut self,
        what: &str,
        hint: &'static str,
    ) -> Result<[f32; N], ObjError> {
        let mut v = [0.0; N];
        for (k, slot) in v.iter_mut().enumerate() {
            match self.number(what, hint)? {
                Some(x) => *slot = x,
                None => {
                    return Err(self.error(
                        self.pos,
                        format!("{what} needs {N} numbers, found {k}"),
                        hint,
                    ));
                }
            }
        }
        Ok(v)
    }

    fn vertex(&mut self) -> Result<(), ObjError> {
        const HINT: &str = "a vertex is `v x y z`, optionally followed by w or by r g b";
        let start = self.pos;
        let [x, y, z] = self.numbers::<3>("`v`", HINT)?;
        let mut p = Vec3::new(x, y, z);
        // Then nothing, w, or r g b (ignored).
        let mut extra = 0;
        let mut w = None;
        while let Some((s, e)) = self.token(true) {
            extra += 1;
            if extra == 1 {
                w = Some((s, parse_f32(&self.b[s..e])));
            }
            if extra > 3 {
                return Err(self.error(s, "`v` has more than 6 values".into(), HINT));
            }
        }
        match (extra, w) {
            (1, Some((s, None))) => {
                return Err(self.error(
                    s,
                    format!("`v`: w `{}` is not a number", show(self.word_at(s))),
                    HINT,
                ));
            }
            (1, Some((s, Some(w)))) => {
                if w == 0.0 {
                    return Err(self.error(s, "`v` has w = 0".into(), HINT));
                }
                p /= w;
            }
            (2, _) => {
                return Err(self.error(
                    self.pos,
                    "`v` has 5 values: r g b needs three".into(),
                    HINT,
                ));
            }
            _ => {}
        }
        if !p.is_finite() {
            return Err(self.error(
                start,
                format!("vertex {} is NaN or infinite", self.positions.len() + 1),
                "every position must be a finite number",
            ));
        }
        self.positions.push(p);
        self.head.push(NONE);
        Ok(())
    }

    fn texcoord(&mut self) -> Result<(), ObjError> {
        let [u, v] = self.numbers::<2>("`vt`", "a texture coordinate is `vt u v`")?;
        while self.token(true).is_some() {}
        self.texcoords.push(Vec2::new(u, v));
        Ok(())
    }

    fn normal(&mut self) -> Result<(), ObjError> {
        let start = self.pos;
        let [x, y, z] = self.numbers::<3>("`vn`", "a normal is `vn x y z`")?;
        while self.token(true).is_some() {}
        let n = Vec3::new(x, y, z);
        if !n.is_finite() {
            return Err(self.error(
                start,
                format!("normal {} is NaN or infinite", self.normals.len() + 1),
                "every normal must be a finite number",
            ));
        }
        self.normals.push(n);
        Ok(())
    }

    fn word_at(&self, s: usize) -> &[u8] {
        let e = self.b[s..]
            .iter()
            .position(|c| c.is_ascii_whitespace())
            .map_or(self.b.len(), |i| s + i);
        &self.b[s..e]
    }

    fn face(&mut self) -> Result<(), ObjError> {
        let mut corners = std::mem::take(&mut self.corners);
        corners.clear();
        while let Some((s, e)) = self.token(true) {
            corners.push(self.corner(s, e)?);
        }
        // Vertices are made only for faces that make triangles.
        if corners.len() >= 3 {
            let [a, mut b] = [0, 1].map(|k| {
                let [v, vt, vn] = corners[k];
                self.bind(v, vt, vn)
            });
            for &[v, vt, vn] in &corners[2..] {
                let c = self.bind(v, vt, vn);
                self.out.indices.extend_from_slice(&[a, b, c]);
                b = c;
            }
        }
        self.corners = corners;
        Ok(())
    }

    /// The 0-based (v, vt, vn) of the corner `s..e`, NONE for an absent vt or vn.
    #[inline]
    fn corner(&self, s: usize, e: usize) -> Result<[u32; 3], ObjError> {
        const HINT: &str = "a face corner is v, v/vt, v//vn or v/vt/vn, each index 1-based from the first element or negative from the last one defined above the face";
        let word = &self.b[s..e];
        // The parts between slashes (start, end), read in one pass.
        let mut parts = [(0usize, 0usize); 3];
        let mut k = 0;
        let mut from = 0;
        for (i, &c) in word.iter().enumerate() {
            if c == b'/' {
                if k == 2 {
                    return Err(self.error(
                        s,
                        format!("face corner `{}` has more than 3 indices", show(word)),
                        HINT,
                    ));
                }
                parts[k] = (from, i);
                k += 1;
                from = i + 1;
            }
        }
        parts[k] = (from, word.len());
        let mut out = [NONE; 3];
        for (k, &(a, z)) in parts[..=k].iter().enumerate() {
            let part = &word[a..z];
            if part.is_empty() {
                if k == 0 {
                    return Err(self.error(
                        s,
                        format!("face corner `{}` has no vertex index", show(word)),
                        HINT,
                    ));
                }
                continue;
            }
            let count = match k {
                0 => self.positions.len(),
                1 => self.texcoords.len(),
                _ => self.normals.len(),
            };
            let index = parse_index(part);
            let resolved = match index {
                Some(i) if i < 0 => count as i64 + i,
                Some(i) => i - 1,
                None => -1,
            };
            if resolved < 0 || resolved >= count as i64 {
                let what = ["vertex", "texture coordinate", "normal"][k];
                let message = match index {
                    None => format!("face index `{}` is not a whole number", show(part)),
                    Some(i) => {
                        format!("face refers to {what} {i}, past the {count} defined above it")
                    }
                };
                return Err(self.error(s + a, message, HINT));
            }
            out[k] = resolved as u32;
        }
        Ok(out)
    }

    /// The output vertex of (v, vt, vn), made on first use.
    #[inline]
    fn bind(&mut self, v: u32, vt: u32, vn: u32) -> u32 {
        let vi = v as usize;
        let mut at = self.head[vi];
        while at != NONE {
            let b = self.bindings[at as usize];
            if b.vt == vt && b.vn == vn {
                return b.out;
            }
            at = b.next;
        }
        let out = self.out.positions.len() as u32;
        self.bindings.push(Binding {
            vt,
            vn,
            out,
            next: self.head[vi],
        });
        self.head[vi] = self.bindings.len() as u32 - 1;
        self.out.positions.push(self.positions[vi]);
        if vt != NONE {
            // Mitsuba 3.9.1 gives every vertex a uv slot once the file has any `vt`, and
            // leaves the slots of corners without one unwritten (fresh memory: zeros, or
            // garbage); spektral keeps the uvs given and writes (0, 0) in those slots.
            if self.out.uvs.len() < out as usize {
                self.out.uvs.resize(out as usize, Vec2::ZERO);
            }
            self.out.uvs.push(self.texcoords[vt as usize]);
        }
        if vn != NONE {
            self.out.normals.push(self.normals[vn as usize]);
        }
        out
    }
}

const WORD: u8 = 0;
const SPACE: u8 = 1;
const END: u8 = 2;
/// Each byte's class: blanks between words, newlines (which end words and statements),
/// and the rest (a word's bytes; a `#` or `\\` counts only where a word starts).
static CLASS: [u8; 256] = {
    let mut c = [WORD; 256];
    c[b' ' as usize] = SPACE;
    c[b'\t' as usize] = SPACE;
    c[b'\r' as usize] = SPACE;
    c[0x0b] = SPACE;
    c[0x0c] = SPACE;
    c[b'\n' as usize] = END;
    c
};

/// The column (1-based, in characters) after `before`, the line's bytes before it.
fn col_of(before: &[u8]) -> u32 {
    1 + before.iter().filter(|&&c| c & 0xc0 != 0x80).count() as u32
}

/// A word of the file as shown in a message (shortened).
fn show(word: &[u8]) -> String {
    let s = String::from_utf8_lossy(word);
    if s.chars().count() > 40 {
        format!("{}…", s.chars().take(40).collect::<String>())
    } else {
        s.into_owned()
    }
}

fn memchr(c: u8, b: &[u8]) -> Option<usize> {
    b.iter().position(|&x| x == c)
}

/// An index as `isize::from_str` reads it (an optional sign, decimal digits).
fn parse_index(s: &[u8]) -> Option<i64> {
    let (neg, digits) = match s.first()? {
        b'-' => (true, &s[1..]),
        b'+' => (false, &s[1..]),
        _ => (false, s),
    };
    if digits.is_empty() || digits.len() > 18 {
        return None;
    }
    let mut v: i64 = 0;
    for &c in digits {
        if !c.is_ascii_digit() {
            return None;
        }
        v = v * 10 + (c - b'0') as i64;
    }
    Some(if neg { -v } else { v })
}

/// Exact powers of ten in f32 (5^10 < 2^24).
const POW10: [f32; 11] = [1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10];

/// A number as `f32::from_str` reads it. A decimal whose digits make an integer m ≤ 2^24
/// with a power of ten 10^e, |e| ≤ 10, is m·10^e or m/10^−e: both exact operands, one
/// rounding, so the correctly rounded value (Clinger). Anything else goes to the standard
/// library.
#[inline]
pub(crate) fn parse_f32(s: &[u8]) -> Option<f32> {
    let (neg, body) = match s.first()? {
        b'-' => (true, &s[1..]),
        b'+' => (false, &s[1..]),
        _ => (false, s),
    };
    let mut m: u64 = 0;
    let mut digits = 0usize;
    let mut frac_digits = 0i32;
    let mut i = 0;
    while i < body.len() && body[i].is_ascii_digit() {
        m = m.wrapping_mul(10).wrapping_add((body[i] - b'0') as u64);
        digits += 1;
        i += 1;
    }
    if i < body.len() && body[i] == b'.' {
        i += 1;
        while i < body.len() && body[i].is_ascii_digit() {
            m = m.wrapping_mul(10).wrapping_add((body[i] - b'0') as u64);
            digits += 1;
            frac_digits += 1;
            i += 1;
        }
    }
    let mut exp: i32 = 0;
    if i < body.len() && (body[i] == b'e' || body[i] == b'E') && digits > 0 {
        i += 1;
        let eneg = match body.get(i) {
            Some(b'-') => {
                i += 1;
                true
            }
            Some(b'+') => {
                i += 1;
                false
            }
            _ => false,
        };
        let start = i;
        while i < body.len() && body[i].is_ascii_digit() && i - start < 6 {
            exp = exp * 10 + (body[i] - b'0') as i32;
            i += 1;
        }
        if i == start {
            return slow_f32(s);
        }
        if eneg {
            exp = -exp;
        }
    }
    if i != body.len() || digits == 0 || digits > 19 {
        return slow_f32(s);
    }
    let e = exp - frac_digits;
    let v = if m == 0 {
        0.0
    } else if m <= 1 << 24 && (-10..=10).contains(&e) {
        if e >= 0 {
            m as f32 * POW10[e as usize]
        } else {
            m as f32 / POW10[(-e) as usize]
        }
    } else {
        return slow_f32(s);
    };
    Some(if neg { -v } else { v })
}

#[cold]
fn slow_f32(s: &[u8]) -> Option<f32> {
    std::str::from_utf8(s).ok()?.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mesh(text: &str) -> TriMesh {
        parse(text.as_bytes()).unwrap_or_else(|e| panic!("{e:?}"))
    }

    fn err(text: &str) -> ObjError {
        match parse(text.as_bytes()) {
            Ok(_) => panic!("accepted: {text:?}"),
            Err(e) => e,
        }
    }

    #[test]
    fn numbers_parse_as_the_standard_library_does() {
        let mut s = 0x9e3779b9u32;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s
        };
        let mut words: Vec<String> = [
            "0",
            "-0",
            "+0",
            "0.0",
            "-0.000000",
            "1",
            "1.",
            ".5",
            "-.5",
            "1e5",
            "1E-5",
            "1.e3",
            "16777216",
            "16777217",
            "0.1",
            "3.4028235e38",
            "3.5e38",
            "1e-45",
            "1e-46",
            "123456789012345678901234",
            "0.000000000000000000000001",
            "nan",
            "NaN",
            "inf",
            "-infinity",
            "1e",
            "e5",
            ".",
            "-",
            "+",
            "1.2.3",
            "0x10",
            "1,5",
            "1e+",
            "5e-0",
            "00000000000000000000001.5",
            "1_0",
        ]
        .iter()
        .map(|w| w.to_string())
        .collect();
        for _ in 0..200_000 {
            let int = next() % 100_000;
            let frac = next() % 10_000_000;
            let places = (next() % 9) as usize;
            let sign = ["", "-", "+"][(next() % 3) as usize];
            let mut w = format!("{sign}{int}.{frac:07}");
            w.truncate(w.len() - 7 + places.min(7));
            if next() % 4 == 0 {
                w += &format!("e{}", next() as i32 % 40);
            }
            words.push(w);
        }
        for w in &words {
            let want = w.parse::<f32>().ok();
            let got = parse_f32(w.as_bytes());
            assert_eq!(
                got.map(f32::to_bits),
                want.map(f32::to_bits),
                "{w}: {got:?} vs {want:?}"
            );
        }
    }

    #[test]
    fn faces_are_fans_over_vertices_in_order_of_first_use() {
        let m = mesh("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 2 0\nf 4 3 2 1\nf 1 5 2\n");
        // Corners 4 3 2 1 become vertices 0..4, then vertex 5 the fifth.
        assert_eq!(m.indices, [0, 1, 2, 0, 2, 3, 3, 4, 2]);
        assert_eq!(m.positions[0], Vec3::new(0.0, 1.0, 0.0));
        assert_eq!(m.positions[4], Vec3::new(2.0, 2.0, 0.0));
        let pentagon = mesh("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 1 0\nf 1 2 3 4 5\n");
        assert_eq!(pentagon.indices, [0, 1, 2, 0, 2, 3, 0, 3, 4]);
    }

    #[test]
    fn corners_with_other_uvs_or_normals_are_other_vertices() {
        let m = mesh(
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nvn 0 0 -1\n\
             f 1/1/1 2/2/1 3/3/1\nf 1/1/2 3/3/2 2/2/2\nf 1/1/1 3/3/1 2/2/1\n",
        );
        assert_eq!(m.positions.len(), 6);
        assert_eq!(m.indices, [0, 1, 2, 3, 4, 5, 0, 2, 1]);
        assert_eq!(m.normals[3], Vec3::NEG_Z);
        assert_eq!(m.uvs[2], Vec2::new(0.0, 1.0));
    }

    #[test]
    fn negative_indices_count_back_from_the_last_element() {
        let m = mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -3 -1\n");
        assert_eq!(m.indices, [0, 1, 2, 0, 1, 3]);
        assert_eq!(m.positions[3], Vec3::splat(5.0));
    }

    #[test]
    fn groups_share_vertices_and_partial_normals_are_dropped() {
        // Mitsuba 3.9.1 loads this file as one mesh of 5 vertices, faces 0 1 2, 1 3 2, 4 3 2:
        // the (v, vt) pairs are shared across `o` and `g`.
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n\
                    o first\ng g1\nf 1/1 2/2 3/3\no second\ng g2\nf 2/2 4/4 3/3\ng g3\nf 2/1 4/4 3/3\n";
        let m = mesh(text);
        assert_eq!(m.positions.len(), 5);
        assert_eq!(m.indices, [0, 1, 2, 1, 3, 2, 4, 3, 2]);
        assert_eq!(m.uvs[4], Vec2::new(0.0, 0.0));
        assert_eq!(m.positions[4], Vec3::X);
        // A corner without a normal is another vertex, and the file's normals go.
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\no a\nf 1//1 2//1 3//1\ng b\nf 1 2 3\n";
        let m = mesh(text);
        assert_eq!(m.positions.len(), 6);
        assert!(m.normals.is_empty(), "the second group has no normals");
        let m = mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1 2 3\nf 1//1 2//1 3//1\n");
        assert_eq!(m.positions.len(), 6);
        assert!(m.normals.is_empty(), "some corners lack normals");
        let m = mesh("o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\no b\nf 1 2 3\nf 3 2 1\n");
        assert_eq!(m.positions.len(), 3);
    }

    #[test]
    fn corners_without_uvs_get_zero_and_the_others_keep_theirs() {
        // A textured quad, then an untextured one in the same group and a later group.
        let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n\
                    vt 0.25 0.5\nvt 0.75 0.5\nvt 0.75 1\nvt 0.25 1\n\
                    f 1 2 3\nf 1/1 2/2 3/3 4/4\nf 2 5 6 3\no b\nf 5 6 4\nf 4/1 5/2 6/3\n";
        let m = mesh(text);
        assert_eq!(m.uvs.len(), m.positions.len());
        // f 1 2 3 makes vertices 0..3 without uv; the textured quad 3..7.
        assert_eq!(m.uvs[0], Vec2::ZERO);
        assert_eq!(m.uvs[3], Vec2::new(0.25, 0.5));
        assert_eq!(m.uvs[6], Vec2::new(0.25, 1.0));
        assert_eq!(m.uvs[7], Vec2::ZERO, "vertex 5 of the untextured quad");
        let last = m.uvs.len() - 1;
        assert_eq!(m.uvs[last], Vec2::new(0.75, 1.0));
        assert_eq!(
            m.uvs[last - 3],
            Vec2::ZERO,
            "the second group's untextured face"
        );
        // No corner with a uv: no uvs at all (the mesh's own default mapping applies).
        let m = mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5 0.5\nf 1 2 3\n");
        assert!(m.uvs.is_empty());
    }

    #[test]
    fn w_divides_and_colours_are_ignored() {
        let m = mesh("v 2 4 6 2\nv 1 0 0 0.5 0.5 0.5\nv 0 1 0\nf 1 2 3\n");
        assert_eq!(m.positions[0], Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(m.positions[1], Vec3::X);
    }

    #[test]
    fn comments_continuations_and_crlf() {
        let m = mesh(
            "v 0 0 0 # origin\r\nv 1 \\\n 0 0\r\nv 0 1 0\r\nf 1 \\\r\n 2 3 # a face\r\n# f 3 2 1\r\n",
        );
        assert_eq!(m.positions, [Vec3::ZERO, Vec3::X, Vec3::Y]);
        assert_eq!(m.indices, [0, 1, 2]);
        // A continued line keeps counting lines: the error is on line 4.
        let e = err("v 0 0 0\nv 1 0 0\nf 1 \\\n 2 9\n");
        assert_eq!((e.line, e.col), (4, 4), "{e:?}");
    }

    #[test]
    fn points_lines_and_small_faces_make_no_triangles() {
        let m = mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\np 1\nf 1 2\nf\nf 1 2 3\n");
        assert_eq!(m.indices, [0, 1, 2]);
    }

    #[test]
    fn bad_input_is_located() {
        let cases: &[(&str, (u32, u32), &str)] = &[
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", (4, 7), "past"),
            ("v 0 0 0\nf 1 0 1\n", (2, 5), "vertex 0"),
            ("v 0 0 0\nf -2 1 1\n", (2, 3), "vertex -2"),
            ("v 0 0 0\nf 1/1 1 1\n", (2, 5), "texture coordinate 1"),
            ("v 0 0 0\nvn 0 0 1\nf 1//2 1 1\n", (3, 6), "normal 2"),
            ("v 0 0 0\nf 1/1/1/1 1 1\n", (2, 3), "more than 3"),
            ("v 0 0 0\nf /1 1 1\n", (2, 3), "no vertex"),
            ("v 0 0 0\nf 1 x 1\n", (2, 5), "not a whole number"),
            (
                "v 0 0 0\nf 1 99999999999999999999 1\n",
                (2, 5),
                "not a whole number",
            ),
            ("v 0 0 0\nv nan 0 0\n", (2, 2), "NaN"),
            ("v 1e39 0 0\n", (1, 2), "infinite"),
            ("v 1 0 0 0\n", (1, 9), "w = 0"),
            ("v 1 0 0 a\n", (1, 9), "not a number"),
            ("v 1 0\n", (1, 6), "needs 3"),
            ("v 1 0 0 1 1\n", (1, 12), "5 values"),
            ("v 1 0 0 1 1 1 1\n", (1, 15), "more than 6"),
            ("vt 0\n", (1, 5), "needs 2"),
            ("vn 0 0 inf\n", (1, 3), "NaN or infinite"),
            ("vn 0 0 z\n", (1, 8), "not a number"),
            ("# ok\n\u{e9} \u{e9} f 1\nv 0 0 x", (3, 7), "not a number"),
        ];
        for (text, at, needle) in cases {
            let e = err(text);
            assert_eq!((e.line, e.col), *at, "{text:?}: {e:?}");
            assert!(e.message.contains(needle), "{text:?}: {e:?}");
            assert!(!e.hint.is_empty());
        }
        let e = parse(&[b'v', b' ', 0xff, b'\n']).unwrap_err();
        assert_eq!((e.line, e.col, e.message.contains("UTF-8")), (1, 3, true));
    }
}
