//! Stanford PLY meshes (ASCII, binary little and big endian), read the way Mitsuba 3's `ply`
//! plugin reads them:
//!
//! - `vertex`: `x y z` (required), `nx ny nz`, texture coordinates as `u v`, `texture_u
//!   texture_v`, `s t` or `texture_s texture_t`, as stored (the shape's `flip_tex_coords`,
//!   default false as in Mitsuba's `ply`, is applied by bind);
//! - `face`: the list `vertex_indices` (or `vertex_index`); polygons with more than three
//!   corners are fanned into triangles (spektral's extension: Mitsuba 3.9 rejects them);
//! - every other scalar property of `vertex`/`face` becomes a mesh attribute, grouped as
//!   Mitsuba groups them: `r g b [a]` or `red green blue [alpha]` → `vertex_color` /
//!   `face_color`; `{p}_x {p}_y {p}_z` (or `_0 _1 _2`, `_1 _2 _3`) → `vertex_{p}`, 1 or 3
//!   components; `{p}_r {p}_g {p}_b` → `vertex_{p}_color`. Integer values are taken as they
//!   are (Mitsuba 3.9 does not normalise them). Other properties and elements are skipped.
//!
//! Hostile input: the header's element counts are checked against the file's size before
//! anything is allocated, indices against the vertex count, and every error names the
//! line (ASCII) or byte offset (binary) where the file stops making sense.

use super::mesh::{MeshAttribute, TriMesh};
use glam::{Vec2, Vec3};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    I64,
    U64,
    F16,
    F32,
    F64,
}

impl Scalar {
    fn parse(name: &str) -> Option<Scalar> {
        Some(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "long" | "int64" => Scalar::I64,
            "ulong" | "uint64" => Scalar::U64,
            "half" | "float16" => Scalar::F16,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 | Scalar::F16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::I64 | Scalar::U64 | Scalar::F64 => 8,
        }
    }

    fn is_float(self) -> bool {
        matches!(self, Scalar::F16 | Scalar::F32 | Scalar::F64)
    }
}

#[derive(Clone, Debug)]
enum Kind {
    Scalar(Scalar),
    List { count: Scalar, item: Scalar },
}

#[derive(Clone, Debug)]
struct Property {
    name: String,
    kind: Kind,
}

#[derive(Clone, Debug)]
struct Element {
    name: String,
    count: u64,
    props: Vec<Property>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Ascii,
    Little,
    Big,
}

/// The most corners a polygon may have (a fan of this many triangles).
const MAX_POLYGON: usize = 1 << 16;
/// The header must end within this many bytes.
const MAX_HEADER: usize = 1 << 20;

/// Reads a PLY file (regular files up to `mesh::MAX_MESH_FILE_BYTES`).
pub fn load_ply(path: &std::path::Path) -> Result<TriMesh, String> {
    let bytes = super::mesh::read_mesh_file(path, "PLY")?;
    parse_ply(&bytes).map_err(|e| format!("PLY file '{}': {e}", path.display()))
}

fn header(bytes: &[u8]) -> Result<(Format, Vec<Element>, usize), String> {
    let mut pos = 0;
    let mut line_no = 0;
    let mut format = None;
    let mut elements: Vec<Element> = Vec::new();
    loop {
        if pos >= bytes.len() || pos > MAX_HEADER {
            return Err(if pos > MAX_HEADER {
                "the header does not end within 1 MiB (no end_header)".into()
            } else {
                "the file ends inside the header (no end_header)".into()
            });
        }
        let end = bytes[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |k| pos + k);
        let raw = &bytes[pos..end];
        pos = end + 1;
        line_no += 1;
        let line = String::from_utf8_lossy(raw);
        let mut words = line.split_whitespace();
        let at = |msg: String| format!("line {line_no}: {msg}");
        let Some(first) = words.next() else {
            if line_no == 1 {
                return Err(at("not a PLY file (the first line must be \"ply\")".into()));
            }
            continue;
        };
        if line_no == 1 {
            if first != "ply" || words.next().is_some() {
                return Err(at("not a PLY file (the first line must be \"ply\")".into()));
            }
            continue;
        }
        match first {
            "comment" | "obj_info" => {}
            "format" => {
                if format.is_some() {
                    return Err(at("a second \"format\" line".into()));
                }
                let f = match words.next() {
                    Some("ascii") => Format::Ascii,
                    Some("binary_little_endian") => Format::Little,
                    Some("binary_big_endian") => Format::Big,
                    other => {
                        return Err(at(format!(
                            "unknown format {:?} (ascii, binary_little_endian or binary_big_endian)",
                            other.unwrap_or("")
                        )));
                    }
                };
                match words.next() {
                    Some("1.0") => {}
                    v => {
                        return Err(at(format!(
                            "unknown PLY version {:?} (1.0 expected)",
                            v.unwrap_or("")
                        )));
                    }
                }
                format = Some(f);
            }
            "element" => {
                let (Some(name), Some(count)) = (words.next(), words.next()) else {
                    return Err(at("\"element\" needs a name and a count".into()));
                };
                let count: u64 = count.parse().map_err(|_| {
                    at(format!(
                        "element count \"{count}\" is not a non-negative integer"
                    ))
                })?;
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    props: Vec::new(),
                });
            }
            "property" => {
                if format.is_none() {
                    return Err(at("\"property\" before \"format\"".into()));
                }
                let Some(el) = elements.last_mut() else {
                    return Err(at("\"property\" before any \"element\"".into()));
                };
                let ty = words.next().unwrap_or("");
                let scalar = |t: Option<&str>| {
                    let t = t.unwrap_or("");
                    Scalar::parse(t).ok_or_else(|| at(format!("unknown property type \"{t}\"")))
                };
                let kind = if ty == "list" {
                    let count = scalar(words.next())?;
                    let item = scalar(words.next())?;
                    if count.is_float() {
                        return Err(at("a list's count type must be an integer type".into()));
                    }
                    Kind::List { count, item }
                } else {
                    Kind::Scalar(scalar(Some(ty))?)
                };
                let Some(name) = words.next() else {
                    return Err(at("\"property\" needs a name".into()));
                };
                if el.props.iter().any(|p| p.name == name) {
                    return Err(at(format!("property \"{name}\" is given twice")));
                }
                el.props.push(Property {
                    name: name.to_string(),
                    kind,
                });
            }
            "end_header" => break,
            other => return Err(at(format!("unknown header keyword \"{other}\""))),
        }
        if words.next().is_some() && !matches!(first, "comment" | "obj_info") {
            return Err(at(format!("extra words after \"{first}\"")));
        }
    }
    let format = format.ok_or("the header has no \"format\" line")?;
    Ok((format, elements, pos))
}

/// The body reader: whitespace-separated numbers (with line numbers) or packed binary.
struct Body<'a> {
    bytes: &'a [u8],
    pos: usize,
    format: Format,
    line: usize,
}

impl<'a> Body<'a> {
    /// The body from byte `start`, its line counted for ASCII diagnostics.
    fn from(bytes: &'a [u8], start: usize, format: Format) -> Body<'a> {
        let line = 1 + bytes[..start.min(bytes.len())]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        Body {
            bytes,
            pos: start,
            format,
            line,
        }
    }

    fn at(&self, msg: impl std::fmt::Display) -> String {
        match self.format {
            Format::Ascii => format!("line {}: {msg}", self.line),
            _ => format!("byte {}: {msg}", self.pos),
        }
    }

    fn token(&mut self) -> Option<&str> {
        while self.pos < self.bytes.len() && self.bytes[self.pos].is_ascii_whitespace() {
            if self.bytes[self.pos] == b'\n' {
                self.line += 1;
            }
            self.pos += 1;
        }
        let start = self.pos;
        while self.pos < self.bytes.len() && !self.bytes[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        if start == self.pos {
            None
        } else {
            std::str::from_utf8(&self.bytes[start..self.pos]).ok()
        }
    }

    /// One value of type `s`, as f64 (integers up to 2^53 exactly; larger ones are only
    /// ever out of range anyway). `what` names the value for an error; it is only called
    /// then (formatting it per value would dominate the reading of a large mesh).
    fn value(&mut self, s: Scalar, what: impl Fn() -> String) -> Result<f64, String> {
        if self.format == Format::Ascii {
            let line = self.line;
            let Some(t) = self.token() else {
                return Err(format!(
                    "line {line}: the file ends where {} was expected",
                    what()
                ));
            };
            let t = t.to_string();
            let v = if s.is_float() {
                t.parse::<f64>().ok()
            } else {
                t.parse::<i64>().ok().map(|v| v as f64)
            };
            let Some(v) = v else {
                return Err(self.at(format!(
                    "\"{t}\" is not a valid {} for {}",
                    if s.is_float() { "number" } else { "integer" },
                    what()
                )));
            };
            let (lo, hi) = match s {
                Scalar::I8 => (-128.0, 127.0),
                Scalar::U8 => (0.0, 255.0),
                Scalar::I16 => (-32768.0, 32767.0),
                Scalar::U16 => (0.0, 65535.0),
                Scalar::I32 => (-2147483648.0, 2147483647.0),
                Scalar::U32 | Scalar::U64 => (0.0, f64::INFINITY),
                _ => (f64::NEG_INFINITY, f64::INFINITY),
            };
            if !s.is_float() && !(lo..=hi).contains(&v) {
                return Err(self.at(format!("{t} is out of range for {}", what())));
            }
            return Ok(v);
        }
        let n = s.size();
        if self.pos + n > self.bytes.len() {
            return Err(self.at(format!("the file ends where {} was expected", what())));
        }
        let mut b = [0u8; 8];
        b[..n].copy_from_slice(&self.bytes[self.pos..self.pos + n]);
        if self.format == Format::Big {
            b[..n].reverse();
        }
        self.pos += n;
        let v = match s {
            Scalar::I8 => b[0] as i8 as f64,
            Scalar::U8 => b[0] as f64,
            Scalar::I16 => i16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::U16 => u16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::F16 => half_to_f32(u16::from_le_bytes([b[0], b[1]])) as f64,
            Scalar::I32 => i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::I64 => i64::from_le_bytes(b) as f64,
            Scalar::U64 => u64::from_le_bytes(b) as f64,
            Scalar::F64 => f64::from_le_bytes(b),
        };
        Ok(v)
    }
}

fn half_to_f32(h: u16) -> f32 {
    let sign = if h & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exp = ((h >> 10) & 0x1f) as i32;
    let frac = (h & 0x3ff) as f32;
    sign * match exp {
        0 => frac * 2f32.powi(-24),
        31 => {
            if frac == 0.0 {
                f32::INFINITY
            } else {
                f32::NAN
            }
        }
        e => (1.0 + frac / 1024.0) * 2f32.powi(e - 15),
    }
}

/// One empty attribute per group of [`group_attributes`], with room for `n` vertices or
/// faces (`per_face`).
fn empty_attributes(
    groups: &[(String, Vec<usize>)],
    n: usize,
    per_face: bool,
) -> Vec<MeshAttribute> {
    groups
        .iter()
        .map(|(name, idx)| MeshAttribute {
            name: name.clone(),
            dim: idx.len(),
            per_face,
            data: Vec::with_capacity(n * idx.len()),
        })
        .collect()
}

/// Mitsuba's grouping of the other properties of an element into named attributes:
/// (attribute name, property indices).
fn group_attributes(
    prefix: &str,
    props: &[Property],
    reserved: &[&str],
) -> Vec<(String, Vec<usize>)> {
    let scalar = |i: usize| matches!(props[i].kind, Kind::Scalar(_));
    let find = |n: &str| {
        props
            .iter()
            .position(|p| p.name == n)
            .filter(|&i| scalar(i))
    };
    let mut out = Vec::new();
    let mut used = vec![false; props.len()];
    for (i, p) in props.iter().enumerate() {
        if reserved.contains(&p.name.as_str()) || !scalar(i) {
            used[i] = true;
        }
    }
    for names in [["r", "g", "b", "a"], ["red", "green", "blue", "alpha"]] {
        if let (Some(r), Some(g), Some(b)) = (find(names[0]), find(names[1]), find(names[2])) {
            let mut idx = vec![r, g, b];
            if let Some(a) = find(names[3]) {
                idx.push(a);
            }
            for &k in &idx {
                used[k] = true;
            }
            out.push((format!("{prefix}color"), idx));
            break;
        }
    }
    for n in ["r", "g", "b", "a"] {
        if let Some(k) = find(n) {
            used[k] = true;
        }
    }
    // Postfix families: x y z w | r g b a | 0 1 2 3 | 1 2 3 4.
    const FAMILIES: [&[u8; 4]; 4] = [b"xyzw", b"rgba", b"0123", b"1234"];
    let mut seen = std::collections::HashSet::new();
    let mut i = 0;
    while i < props.len() {
        if used[i] {
            i += 1;
            continue;
        }
        let Some((pre, post)) = props[i].name.rsplit_once('_') else {
            i += 1;
            continue;
        };
        let Some(fam) = (post.len() == 1)
            .then(|| FAMILIES.iter().position(|f| f[0] == post.as_bytes()[0]))
            .flatten()
        else {
            i += 1;
            continue;
        };
        let mut idx = vec![i];
        let mut j = i + 1;
        while j < props.len() && idx.len() < 4 && !used[j] {
            match props[j].name.rsplit_once('_') {
                Some((p2, s2)) if p2 == pre && s2.as_bytes() == [FAMILIES[fam][idx.len()]] => {
                    idx.push(j);
                    j += 1;
                }
                _ => break,
            }
        }
        if (idx.len() == 1 || idx.len() == 3) && seen.insert(pre.to_string()) {
            let suffix = if fam == 1 { "_color" } else { "" };
            out.push((format!("{prefix}{pre}{suffix}"), idx));
        }
        i = j;
    }
    out
}

/// Parses the bytes of a PLY file.
pub fn parse_ply(bytes: &[u8]) -> Result<TriMesh, String> {
    let (format, elements, start) = header(bytes)?;
    // Before any allocation: can the rest of the file hold what the header promises?
    let remaining = (bytes.len() - start.min(bytes.len())) as u128;
    let mut need: u128 = 0;
    for el in &elements {
        let per: u128 = el
            .props
            .iter()
            .map(|p| match (&p.kind, format) {
                (_, Format::Ascii) => 1,
                (Kind::Scalar(s), _) => s.size() as u128,
                (Kind::List { count, .. }, _) => count.size() as u128,
            })
            .sum();
        need += el.count as u128 * per;
    }
    if need > remaining {
        return Err(format!(
            "the header promises at least {need} bytes of data, but only {remaining} follow it"
        ));
    }
    let mut body = Body::from(bytes, start, format);
    let mut mesh = TriMesh::default();
    let mut seen_vertex = false;
    let mut face_counts: Vec<u32> = Vec::new();
    for el in &elements {
        match el.name.as_str() {
            "vertex" if !seen_vertex => {
                seen_vertex = true;
                read_vertices(el, &mut body, &mut mesh)?;
            }
            "face" if seen_vertex && face_counts.is_empty() && mesh.indices.is_empty() => {
                read_faces(el, &mut body, &mut mesh, &mut face_counts)?;
            }
            "face" if !seen_vertex => {
                return Err("the \"face\" element comes before \"vertex\"".into());
            }
            // An element without properties holds no data, whatever its count says (and
            // 10^12 empty rows must not take 10^12 steps).
            _ if el.props.is_empty() => {}
            _ => {
                for _ in 0..el.count {
                    for p in &el.props {
                        skip_property(&mut body, p, &el.name)?;
                    }
                }
            }
        }
    }
    if !seen_vertex {
        return Err("the file has no \"vertex\" element".into());
    }
    let trailing = match format {
        Format::Ascii => body.token().is_some(),
        _ => body.pos < bytes.len(),
    };
    if trailing {
        return Err(body.at("unexpected data after the last element"));
    }
    Ok(mesh)
}

/// The first element of a PLY file as a table: its property names and, row after row,
/// their values. Every property must be a 32-bit float scalar (what Mitsuba's ellipsoids
/// read, raw, from each row); the other elements are skipped.
pub fn float_table(bytes: &[u8]) -> Result<(String, Vec<String>, Vec<f32>), String> {
    let (format, elements, start) = header(bytes)?;
    let Some(el) = elements.first() else {
        return Err("the file declares no element".into());
    };
    if let Some(p) = el
        .props
        .iter()
        .find(|p| !matches!(p.kind, Kind::Scalar(Scalar::F32)))
    {
        return Err(format!(
            "property \"{}\" of {} is not a float (Mitsuba reads every property of the table as a 32-bit float)",
            p.name, el.name
        ));
    }
    let remaining = (bytes.len() - start.min(bytes.len())) as u128;
    let per: u128 = if format == Format::Ascii {
        2
    } else {
        4 * el.props.len() as u128
    };
    if el.count as u128 * per > remaining + 1 {
        return Err(format!(
            "the header promises {} rows of {}, more than the file holds",
            el.count, el.name
        ));
    }
    let mut body = Body::from(bytes, start, format);
    let mut values = Vec::with_capacity(el.count as usize * el.props.len());
    for row in 0..el.count {
        for p in &el.props {
            let v = body.value(Scalar::F32, || {
                format!("property \"{}\" of {} {row}", p.name, el.name)
            })?;
            values.push(v as f32);
        }
    }
    let names = el.props.iter().map(|p| p.name.clone()).collect();
    Ok((el.name.clone(), names, values))
}

fn skip_property(body: &mut Body, p: &Property, el: &str) -> Result<(), String> {
    let what = || format!("property \"{}\" of {el}", p.name);
    match p.kind {
        Kind::Scalar(s) => {
            body.value(s, what)?;
        }
        Kind::List { count, item } => {
            let n = body.value(count, what)?;
            if n < 0.0 || n > MAX_POLYGON as f64 {
                return Err(body.at(format!("list length {n} of {} is out of range", what())));
            }
            for _ in 0..n as usize {
                body.value(item, what)?;
            }
        }
    }
    Ok(())
}

fn read_vertices(el: &Element, body: &mut Body, mesh: &mut TriMesh) -> Result<(), String> {
    if el.count > u32::MAX as u64 {
        return Err(format!("{} vertices are more than 2^32", el.count));
    }
    let find = |n: &str| {
        el.props
            .iter()
            .position(|p| p.name == n && matches!(p.kind, Kind::Scalar(_)))
    };
    let (Some(x), Some(y), Some(z)) = (find("x"), find("y"), find("z")) else {
        return Err("the vertex element needs x, y and z properties".into());
    };
    let normal = match (find("nx"), find("ny"), find("nz")) {
        (Some(a), Some(b), Some(c)) => Some([a, b, c]),
        _ => None,
    };
    let uv = [
        ("u", "v"),
        ("texture_u", "texture_v"),
        ("s", "t"),
        ("texture_s", "texture_t"),
    ]
    .iter()
    .find_map(|(a, b)| Some([find(a)?, find(b)?]));
    let mut reserved = vec!["x", "y", "z", "nx", "ny", "nz"];
    if let Some([a, b]) = uv {
        reserved.push(el.props[a].name.as_str());
        reserved.push(el.props[b].name.as_str());
    }
    let groups = group_attributes("vertex_", &el.props, &reserved);
    let n = el.count as usize;
    mesh.positions.reserve_exact(n);
    if normal.is_some() {
        mesh.normals.reserve_exact(n);
    }
    if uv.is_some() {
        mesh.uvs.reserve_exact(n);
    }
    let mut attrs = empty_attributes(&groups, n, false);
    let mut row = vec![0f64; el.props.len()];
    for v in 0..n {
        for (k, p) in el.props.iter().enumerate() {
            match p.kind {
                Kind::Scalar(s) => {
                    row[k] = body.value(s, || format!("\"{}\" of vertex {v}", p.name))?;
                }
                Kind::List { .. } => skip_property(body, p, "vertex")?,
            }
        }
        let p = Vec3::new(row[x] as f32, row[y] as f32, row[z] as f32);
        if !p.is_finite() {
            return Err(body.at(format!("vertex {v} is NaN or infinite")));
        }
        mesh.positions.push(p);
        if let Some([a, b, c]) = normal {
            mesh.normals
                .push(Vec3::new(row[a] as f32, row[b] as f32, row[c] as f32));
        }
        if let Some([a, b]) = uv {
            mesh.uvs.push(Vec2::new(row[a] as f32, row[b] as f32));
        }
        for (attr, (_, idx)) in attrs.iter_mut().zip(&groups) {
            attr.data.extend(idx.iter().map(|&k| row[k] as f32));
        }
    }
    mesh.attributes.extend(attrs);
    Ok(())
}

fn read_faces(
    el: &Element,
    body: &mut Body,
    mesh: &mut TriMesh,
    counts: &mut Vec<u32>,
) -> Result<(), String> {
    let Some(list) = el.props.iter().position(|p| {
        matches!(p.kind, Kind::List { .. })
            && (p.name == "vertex_indices" || p.name == "vertex_index")
    }) else {
        return Err("the face element has no vertex_indices list".into());
    };
    let groups = group_attributes("face_", &el.props, &[]);
    let nv = mesh.positions.len() as f64;
    let n = el.count as usize;
    // At least one triangle per face; a fan only grows it as the file proves it is there.
    mesh.indices.reserve(3 * n);
    let mut attrs = empty_attributes(&groups, n, true);
    let mut row = vec![0f64; el.props.len()];
    let mut poly: Vec<u32> = Vec::new();
    // Little-endian faces that are only a list of 8-bit count and 32-bit indices (what
    // most exporters write) read their triangles straight from the bytes; any other face,
    // and any face the checks refuse, goes the general way (which words the error).
    let int_item = match el.props[list].kind {
        Kind::List {
            count: Scalar::U8 | Scalar::I8,
            item: item @ (Scalar::I32 | Scalar::U32),
        } if body.format == Format::Little && el.props.len() == 1 && groups.is_empty() => {
            Some(item == Scalar::I32)
        }
        _ => None,
    };
    for f in 0..n {
        if let Some(signed) = int_item
            && let Some(t) = body.bytes.get(body.pos..body.pos + 13)
            && t[0] == 3
        {
            let v = [1, 5, 9].map(|o| u32::from_le_bytes([t[o], t[o + 1], t[o + 2], t[o + 3]]));
            let valid = |i: u32| (!signed || (i as i32) >= 0) && (i as f64) < nv;
            if v.iter().all(|&i| valid(i)) {
                body.pos += 13;
                mesh.indices.extend_from_slice(&v);
                counts.push(1);
                continue;
            }
        }
        let mut tris = 0;
        for (k, p) in el.props.iter().enumerate() {
            match p.kind {
                Kind::Scalar(s) => {
                    row[k] = body.value(s, || format!("\"{}\" of face {f}", p.name))?;
                }
                Kind::List { count, item } if k == list => {
                    let c = body.value(count, || format!("the corner count of face {f}"))?;
                    if !(3.0..=MAX_POLYGON as f64).contains(&c) {
                        return Err(body.at(format!(
                            "face {f} has {c} corners (3 to {MAX_POLYGON} expected)"
                        )));
                    }
                    poly.clear();
                    for corner in 0..c as usize {
                        let i = body.value(item, || format!("corner {corner} of face {f}"))?;
                        if !(i >= 0.0 && i < nv && i.fract() == 0.0) {
                            return Err(body.at(format!(
                                "face {f} refers to vertex {i}, but there are {nv} vertices"
                            )));
                        }
                        poly.push(i as u32);
                    }
                    for t in 1..poly.len() - 1 {
                        mesh.indices
                            .extend_from_slice(&[poly[0], poly[t], poly[t + 1]]);
                    }
                    tris = poly.len() - 2;
                }
                Kind::List { .. } => skip_property(body, p, "face")?,
            }
        }
        counts.push(tris as u32);
        // A polygon's attribute value goes to each of its triangles.
        for (attr, (_, idx)) in attrs.iter_mut().zip(&groups) {
            for _ in 0..tris {
                attr.data.extend(idx.iter().map(|&k| row[k] as f32));
            }
        }
    }
    mesh.attributes.extend(attrs);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ascii(body: &str) -> String {
        format!(
            "ply\nformat ascii 1.0\ncomment test\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n\
             property float s\nproperty float t\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n\
             property float w_x\nproperty float w_y\nproperty float w_z\nproperty float k_0\n\
             element face 2\nproperty list uchar int vertex_indices\nproperty float f_r\nproperty float f_g\nproperty float f_b\n\
             end_header\n{body}"
        )
    }

    const BODY: &str = "0 0 0 0 0 255 0 0 1 2 3 7\n1 0 0 1 0 128 0 0 1 2 3 7\n1 1 0 1 1 0 0 0 1 2 3 7\n\
                        0 1 0 0 1 0 0 0 1 2 3 7\n3 0 1 2 0.1 0.2 0.3\n3 0 2 3 0.4 0.5 0.6\n";

    #[test]
    fn ascii_with_uvs_and_attributes_named_like_mitsuba() {
        let m = parse_ply(ascii(BODY).as_bytes()).unwrap();
        assert_eq!(m.positions.len(), 4);
        assert_eq!(m.indices, vec![0, 1, 2, 0, 2, 3]);
        assert_eq!(m.uvs[1], Vec2::new(1.0, 0.0));
        let names: Vec<(&str, usize)> = m
            .attributes
            .iter()
            .map(|a| (a.name.as_str(), a.dim))
            .collect();
        // As Mitsuba 3.9.1 names them for this file (checked with its Python bindings).
        assert_eq!(
            names,
            vec![
                ("vertex_color", 3),
                ("vertex_w", 3),
                ("vertex_k", 1),
                ("face_f_color", 3)
            ]
        );
        assert_eq!(m.attributes[0].data[3], 128.0); // not normalised, as in Mitsuba 3.9
        assert_eq!(m.attributes[3].data[3..6], [0.4, 0.5, 0.6]);
    }

    #[test]
    fn attributes_at_a_hit() {
        let m = parse_ply(ascii(BODY).as_bytes()).unwrap();
        // Face 1 is (0, 2, 3): its face colour, and vertex_w interpolated (all (1, 2, 3)).
        let f = m
            .attribute_at("face_f_color", 1, Vec2::new(0.2, 0.3))
            .unwrap();
        assert_eq!(f[..3], [0.4, 0.5, 0.6]);
        let c = m
            .attribute_at("vertex_color", 0, Vec2::new(0.5, 0.0))
            .unwrap();
        // Halfway between vertex 0 (255, 0, 0) and vertex 1 (128, 0, 0).
        assert!((c[0] - 191.5).abs() < 1e-4, "{c:?}");
        assert!(m.attribute_at("vertex_nope", 0, Vec2::ZERO).is_none());
    }

    #[test]
    fn binary_both_endians_and_quads_fanned() {
        for big in [false, true] {
            let mut b = format!(
                "ply\nformat binary_{}_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty double z\n\
                 element face 1\nproperty list uchar uint vertex_indices\nend_header\n",
                if big { "big" } else { "little" }
            )
            .into_bytes();
            let f32b = |v: f32| {
                if big {
                    v.to_be_bytes()
                } else {
                    v.to_le_bytes()
                }
            };
            let f64b = |v: f64| {
                if big {
                    v.to_be_bytes()
                } else {
                    v.to_le_bytes()
                }
            };
            for p in [
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.5],
                [1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
            ] {
                b.extend(f32b(p[0]));
                b.extend(f32b(p[1]));
                b.extend(f64b(p[2] as f64));
            }
            b.push(4);
            for i in [0u32, 1, 2, 3] {
                b.extend(if big {
                    i.to_be_bytes()
                } else {
                    i.to_le_bytes()
                });
            }
            let m = parse_ply(&b).unwrap();
            assert_eq!(m.positions[1], Vec3::new(1.0, 0.0, 0.5));
            assert_eq!(m.indices, vec![0, 1, 2, 0, 2, 3]);
        }
    }

    /// Little-endian triangles read straight from the bytes; a quad, a bad index, a
    /// negative one and a cut-off face between them go the general way.
    #[test]
    fn binary_triangles_read_directly_agree_with_the_general_way() {
        for item in ["int", "uint"] {
            let file = |faces: &[&[i64]], cut: usize| {
                let mut b = format!(
                    "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n\
                     element face {}\nproperty list uchar {item} vertex_indices\nend_header\n",
                    faces.len()
                )
                .into_bytes();
                for p in [
                    [0.0f32, 0.0, 0.0],
                    [1.0, 0.0, 0.0],
                    [1.0, 1.0, 0.0],
                    [0.0, 1.0, 0.0],
                ] {
                    p.iter().for_each(|v| b.extend(v.to_le_bytes()));
                }
                for f in faces {
                    b.push(f.len() as u8);
                    f.iter().for_each(|&i| b.extend((i as i32).to_le_bytes()));
                }
                b.truncate(b.len() - cut);
                parse_ply(&b)
            };
            let m = file(&[&[0, 1, 2], &[0, 1, 2, 3], &[3, 2, 1]], 0).unwrap();
            assert_eq!(m.indices, [0, 1, 2, 0, 1, 2, 0, 2, 3, 3, 2, 1]);
            let e = file(&[&[0, 1, 2], &[0, 4, 2]], 0).unwrap_err();
            assert!(
                e.contains("face 1 refers to vertex 4, but there are 4 vertices"),
                "{e}"
            );
            let e = file(&[&[0, -1, 2]], 0).unwrap_err();
            let want = if item == "int" {
                "vertex -1"
            } else {
                "vertex 4294967295"
            };
            assert!(e.contains(want), "{e}");
            let e = file(&[&[0, 1, 2], &[0, 1, 2]], 2).unwrap_err();
            assert!(
                e.contains("the file ends where corner 2 of face 1 was expected"),
                "{e}"
            );
        }
    }

    #[test]
    fn hostile_headers_are_clean_errors() {
        let huge = "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n\
                    property float y\nproperty float z\nend_header\n";
        let e = parse_ply(huge.as_bytes()).unwrap_err();
        assert!(e.contains("promises"), "{e}");
        let e = parse_ply(ascii(&BODY.replace("3 0 2 3", "3 0 2 9")).as_bytes()).unwrap_err();
        assert!(e.contains("line 28") && e.contains("vertex 9"), "{e}");
        let e = parse_ply(ascii(&BODY.replace("128", "1x8")).as_bytes()).unwrap_err();
        assert!(e.contains("line 24"), "{e}");
        let e = parse_ply(ascii(&format!("{BODY}7\n")).as_bytes()).unwrap_err();
        assert!(e.contains("after the last element"), "{e}");
        assert!(parse_ply(b"ply\nformat ascii 2.0\nend_header\n").is_err());
        // Empty elements with huge counts are skipped at once.
        let empty = "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n\
                     property float z\nelement junk 1000000000000000\nend_header\n";
        assert!(parse_ply(empty.as_bytes()).is_ok());
        assert!(parse_ply(b"PLY\n").is_err());
        assert!(parse_ply(b"").is_err());
    }
}
