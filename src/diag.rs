//! Located diagnostics: every error a user can cause points at `file:line:col`,
//! says what was expected and, where we can, how to fix it.

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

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

    /// The span of byte `offset` in `text`, which was read from `file`.
    pub fn from_offset(file: &Arc<PathBuf>, text: &str, offset: usize) -> Self {
        let mut offset = offset.min(text.len());
        // A byte offset inside a multi-byte character (found by fuzzing: a BOM) points at
        // that character.
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        // Line starts of the last text seen, so that a parser locating every element of a
        // large file does not rescan it from the start each time (that was quadratic: found
        // by fuzzing).
        thread_local! {
            static LINES: std::cell::RefCell<(usize, usize, Vec<usize>)> = const { std::cell::RefCell::new((0, 0, Vec::new())) };
        }
        let (line_index, line_start) = LINES.with(|cache| {
            let mut cache = cache.borrow_mut();
            let key = (text.as_ptr() as usize, text.len());
            if (cache.0, cache.1) != key || cache.2.is_empty() {
                let mut starts = vec![0];
                starts.extend(
                    text.bytes()
                        .enumerate()
                        .filter(|&(_, b)| b == b'\n')
                        .map(|(i, _)| i + 1),
                );
                *cache = (key.0, key.1, starts);
            }
            let i = cache.2.partition_point(|&s| s <= offset) - 1;
            (i, cache.2[i])
        });
        let col = text[line_start..offset].chars().count() as u32 + 1;
        Span {
            file: file.clone(),
            line: line_index as u32 + 1,
            col,
        }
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
}

impl Diagnostic {
    pub fn new(message: impl Into<String>) -> Self {
        Diagnostic {
            span: None,
            message: message.into(),
            hint: None,
            source_line: None,
        }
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
    let text = std::fs::read_to_string(span.path()).ok()?;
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
