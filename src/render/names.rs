//! Settings given as words (`--floor matte`, `--material wood`): one parser for the choices
//! that are single words, and the error that names what would have been accepted.

use super::RenderError;

/// The error for `input`, which names none of the choices of `what` ("floor") described by
/// `expected` ("glossy, matte, none").
pub(super) fn unknown(what: &'static str, input: &str, expected: &str) -> RenderError {
    RenderError::Parse {
        what,
        input: input.to_string(),
        expected: expected.to_string(),
    }
}

/// The choice whose word is `s` (trimmed, any case) among `words`.
///
/// # Errors
/// [`RenderError::Parse`] (see [`unknown`]) when no word matches.
pub(super) fn parse_word<T: Copy>(
    s: &str,
    what: &'static str,
    words: &[(&str, T)],
    expected: &str,
) -> Result<T, RenderError> {
    let t = s.trim().to_ascii_lowercase();
    words
        .iter()
        .find(|(word, _)| *word == t)
        .map(|&(_, choice)| choice)
        .ok_or_else(|| unknown(what, s, expected))
}
