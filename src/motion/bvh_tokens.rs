//! Tokens of BVH text: a cursor over its lines handing out whitespace-separated tokens with
//! their line numbers, and the finite-number check, for the reader in `bvh_read.rs`.

use super::MotionError;

/// A parse error of the text named `source` at 1-based `line`.
pub(super) fn parse_error(source: &str, line: usize, message: impl Into<String>) -> MotionError {
    MotionError::Parse {
        source_name: source.to_string(),
        line,
        message: message.into(),
    }
}

/// A position in the text, handing out whitespace-separated tokens (`{` and `}` are always
/// tokens of their own) with their line numbers.
pub(super) struct Cursor<'a> {
    /// The text's lines, without line ends.
    pub(super) lines: &'a [&'a str],
    /// 0-based line index.
    pub(super) line: usize,
    /// Byte position within the current line.
    pub(super) pos: usize,
    /// Name of the text, for messages.
    pub(super) source: &'a str,
}

impl<'a> Cursor<'a> {
    /// A parse error of this text at 1-based `line`.
    pub(super) fn err(&self, line: usize, message: impl Into<String>) -> MotionError {
        parse_error(self.source, line, message)
    }

    /// 1-based number of the last line that holds any text (for end-of-file errors).
    pub(super) fn last_line(&self) -> usize {
        self.lines
            .iter()
            .rposition(|l| !l.trim().is_empty())
            .map_or(1, |i| i + 1)
    }

    /// The next token and its 1-based line, or `None` at the end of the text.
    pub(super) fn next(&mut self) -> Option<(&'a str, usize)> {
        loop {
            let line = *self.lines.get(self.line)?;
            let rest = &line[self.pos..];
            let trimmed = rest.trim_start();
            if trimmed.is_empty() {
                self.line += 1;
                self.pos = 0;
                continue;
            }
            let start = self.pos + (rest.len() - trimmed.len());
            let first = trimmed.as_bytes()[0];
            let len = if first == b'{' || first == b'}' {
                1
            } else {
                trimmed
                    .find(|c: char| c.is_whitespace() || c == '{' || c == '}')
                    .unwrap_or(trimmed.len())
            };
            self.pos = start + len;
            return Some((&line[start..start + len], self.line + 1));
        }
    }

    /// Like [`Cursor::next`], but the end of the text is an error saying what was expected.
    pub(super) fn expect_any(&mut self, what: &str) -> Result<(&'a str, usize), MotionError> {
        match self.next() {
            Some(t) => Ok(t),
            None => Err(self.err(
                self.last_line(),
                format!("unexpected end of file: expected {what}"),
            )),
        }
    }

    /// Consumes the rest of the current line and returns it trimmed.
    pub(super) fn rest_of_line(&mut self) -> &'a str {
        let Some(line) = self.lines.get(self.line) else {
            return "";
        };
        let rest = &line[self.pos..];
        self.pos = line.len();
        rest.trim()
    }

    /// Consumes a `{` that must follow `owner`.
    pub(super) fn expect_open(&mut self, owner: &str) -> Result<(), MotionError> {
        let (tok, line) = self.expect_any(&format!("'{{' after {owner}"))?;
        if tok == "{" {
            Ok(())
        } else {
            Err(self.err(line, format!("expected '{{' after {owner}, found '{tok}'")))
        }
    }

    /// The next token as a finite number; `what` says what was expected.
    pub(super) fn number(&mut self, what: &str) -> Result<f64, MotionError> {
        let (tok, line) = self.expect_any(what)?;
        parse_finite(tok).map_err(|m| self.err(line, m))
    }
}

/// Parses a finite number, or says why not.
pub(super) fn parse_finite(tok: &str) -> Result<f64, String> {
    match tok.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!("value '{tok}' is not a finite number")),
        Err(_) => Err(format!("expected a number, found '{tok}'")),
    }
}
