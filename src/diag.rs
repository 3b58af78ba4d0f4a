//! Located diagnostics: every error a user can cause points at `file:line:col`,
//! says what was expected and, where we can, how to fix it.

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The line starts of one text, so that locating every element of a large file does not
/// rescan it from the start each time (that was quadratic: found by fuzzing). It belongs to
/// the text's owner: a cache keyed by the text's address once handed out the lines of a
/// freed file to the next file allocated at the same place (found when two corpus files of
/// the same length were read one after the other).
#[derive(Clone, Debug)]
pub struct LineIndex {
    starts: Vec<usize>,
}

impl LineIndex {
    pub fn new(text: &str) -> Self {
        let mut starts = vec![0];
        starts.extend(
            text.bytes()
                .enumerate()
                .filter(|&(_, b)| b == b'\n')
                .map(|(i, _)| i + 1),
        );
        LineIndex { starts }
    }

    /// The span of byte `offset` in `text` (the text this index was made from).
    pub fn span(&self, file: &Arc<PathBuf>, text: &str, offset: usize) -> Span {
        let mut offset = offset.min(text.len());
        // A byte offset inside a multi-byte character (found by fuzzing: a BOM) points at
        // that character.
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let i = self.starts.partition_point(|&s| s <= offset).max(1) - 1;
        let line_start = self.starts[i].min(offset);
        let col = text[line_start..offset].chars().count() as u32 + 1;
        Span {
            file: file.clone(),
            line: i as u32 + 1,
            col,
        }
    }
}

/// A position in a source file (1-based line and column, columns count characters).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Span {
    pub file: Arc<PathBuf>,
    pub line: u32,
    pub col: u32,
}

impl Span {
    pub fn new(file: Arc<PathBuf>, line: u32, col: u32) -> Self {
        Span { file, line, col }
    }

    /// The span of byte `offset` in `text`, which was read from `file`. Scans `text`: a
    /// parser that locates many offsets of one text keeps a [`LineIndex`] instead.
    pub fn from_offset(file: &Arc<PathBuf>, text: &str, offset: usize) -> Self {
        LineIndex::new(text).span(file, text, offset)
    }

    /// A span for things that come from the command line or from code, not a file.
    pub fn synthetic(what: &str) -> Self {
        Span {
            file: Arc::new(PathBuf::from(what)),
            line: 0,
            col: 0,
        }
    }

    pub fn path(&self) -> &Path {
        &self.file
    }
}

impl fmt::Display for Span {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}", self.file.display())
        } else {
            write!(f, "{}:{}:{}", self.file.display(), self.line, self.col)
        }
    }
}

/// One user-facing error: where, what, and a hint. Rendered as
/// `file:line:col: error: message`, the source line with a caret, then `hint: ...`.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_inside_a_character_point_at_it() {
        let file = Arc::new(PathBuf::from("t.xml"));
        let text = "\u{feff}<scene>\né";
        assert_eq!(
            Span::from_offset(&file, text, 1),
            Span::new(file.clone(), 1, 1)
        );
        assert_eq!(
            Span::from_offset(&file, text, text.len() - 1),
            Span::new(file.clone(), 2, 1)
        );
        assert_eq!(Span::from_offset(&file, text, 10_000).line, 2);
    }
}

#[derive(Clone, Debug)]
pub struct Diagnostic {
    pub span: Option<Span>,
    pub message: String,
    pub hint: Option<String>,
    /// The text of the source line the span points into, for the caret display.
    pub source_line: Option<String>,
    /// A bug in spektral rather than in its input: the CLI exits 1 instead of 2.
    pub internal: bool,
}

impl Diagnostic {
    pub fn new(message: impl Into<String>) -> Self {
        Diagnostic {
            span: None,
            message: message.into(),
            hint: None,
            source_line: None,
            internal: false,
        }
    }

    /// An error that is spektral's fault, not the input's.
    pub fn internal(message: impl Into<String>) -> Self {
        let mut d = Diagnostic::new(format!("internal error: {}", message.into()));
        d.internal = true;
        d.hint = Some("this is a bug in spektral; please report it with the input".into());
        d
    }

    pub fn at(span: &Span, message: impl Into<String>) -> Self {
        let mut d = Diagnostic::new(message);
        d.span = Some(span.clone());
        d.source_line = read_source_line(span);
        d
    }

    pub fn with_hint(mut self, hint: impl Into<String>) -> Self {
        self.hint = Some(hint.into());
        self
    }
}

/// Reads the line a span points at, so that errors found after parsing (a missing mesh,
/// a bad value during binding) still show the offending text.
fn read_source_line(span: &Span) -> Option<String> {
    if span.line == 0 {
        return None;
    }
    // Capped: a span may point into a device or a huge file (the file was read with a cap).
    use std::io::Read;
    let mut bytes = Vec::new();
    std::fs::File::open(span.path())
        .ok()?
        .take(1 << 28)
        .read_to_end(&mut bytes)
        .ok()?;
    let text = String::from_utf8(bytes).ok()?;
    text.lines()
        .nth(span.line as usize - 1)
        .map(|l| l.to_string())
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.span {
            Some(span) => write!(f, "{span}: error: {}", self.message)?,
            None => write!(f, "error: {}", self.message)?,
        }
        if let (Some(span), Some(line)) = (&self.span, &self.source_line) {
            let shown: String = line
                .chars()
                .map(|c| if c == '\t' { ' ' } else { c })
                .collect();
            let caret_pad = " ".repeat(span.col.saturating_sub(1) as usize);
            write!(f, "\n    | {shown}\n    | {caret_pad}^")?;
        }
        if let Some(hint) = &self.hint {
            write!(f, "\n  hint: {hint}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostic {}

pub type Result<T> = std::result::Result<T, Diagnostic>;

/// Shorthand for `Err(Diagnostic::at(span, msg))`.
pub fn error_at<T>(span: &Span, message: impl Into<String>) -> Result<T> {
    Err(Diagnostic::at(span, message))
}

#[cfg(test)]
mod line_index_tests {
    use super::*;

    /// Two texts of the same length read one after the other (a freed buffer is often
    /// reused at the same address) are located each by its own lines.
    #[test]
    fn same_length_texts_are_located_by_their_own_lines() {
        let file = Arc::new(PathBuf::from("t"));
        for (text, offset, line, col) in [("ab\ncd\nef", 7, 3, 2), ("abcdef\ngh", 7, 2, 1)] {
            let owned = text.to_string();
            let s = Span::from_offset(&file, &owned, offset);
            assert_eq!((s.line, s.col), (line, col), "{text:?}");
            drop(owned);
        }
        let idx = LineIndex::new("x\ny");
        assert_eq!(
            idx.span(&file, "x\ny", 99).line,
            2,
            "offsets past the end clamp"
        );
    }
}
