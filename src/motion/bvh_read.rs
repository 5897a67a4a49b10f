//! BVH reader: the `HIERARCHY` (any channel count and order per joint, `End Site`s, names with
//! spaces) and the `MOTION` section, tolerant of tabs, CRLF, odd spacing and trailing blank
//! lines, strict about counts and numbers.
//!
//! Every error names the source and the 1-based line. The checks: each `CHANNELS n` lists
//! exactly `n` known channels without repeats, every frame line holds exactly as many values
//! as the hierarchy declares channels, every value is a finite number, the number of frame
//! lines equals `Frames:`, `Frame Time:` is positive, and `Frames: 0` is an empty motion.

use std::path::Path;

use nalgebra::Vector3;
use rayon::prelude::*;

use super::units::{detect_unit, detect_up_axis};
use super::{Channel, Joint, LengthUnit, Motion, MotionError, Skeleton, UpAxis};

/// How to interpret a BVH file's lengths and axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BvhOptions {
    /// Length unit of the file; `None` (default) detects it from the rest skeleton (rule in
    /// [`super::units`]).
    pub unit: Option<LengthUnit>,
    /// Up axis of the file; `None` (default) detects it (Y unless the rest skeleton clearly
    /// extends along Z).
    pub up: Option<UpAxis>,
}

/// Reads a BVH file, detecting its unit and up axis.
///
/// # Errors
/// [`MotionError::Io`] when the file cannot be read; [`MotionError::Parse`] (with the line)
/// or [`MotionError::EmptyMotion`] when it is malformed.
pub fn read_bvh(path: &Path) -> Result<Motion, MotionError> {
    read_bvh_with(path, &BvhOptions::default())
}

/// Reads a BVH file with explicit unit and up-axis choices.
///
/// # Errors
/// As [`read_bvh`].
pub fn read_bvh_with(path: &Path, options: &BvhOptions) -> Result<Motion, MotionError> {
    let bytes = std::fs::read(path).map_err(|source| MotionError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let text = String::from_utf8_lossy(&bytes);
    parse_bvh(&text, &path.display().to_string(), options)
}

/// Parses BVH text. `source` names the text in messages and becomes [`Motion::source`].
///
/// # Errors
/// [`MotionError::Parse`] with the line for malformed text, [`MotionError::EmptyMotion`] for a
/// motion with no frames.
pub fn parse_bvh(text: &str, source: &str, options: &BvhOptions) -> Result<Motion, MotionError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let lines: Vec<&str> = text
        .split('\n')
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .collect();
    let mut cur = Cursor {
        lines: &lines,
        line: 0,
        pos: 0,
        source,
    };
    let (skeleton, motion_line) = parse_hierarchy(&mut cur)?;
    let (frames, frame_time) = parse_motion(&lines, motion_line, &skeleton, source)?;
    let up = options.up.unwrap_or_else(|| detect_up_axis(&skeleton));
    let unit = options.unit.unwrap_or_else(|| detect_unit(&skeleton, up));
    Motion::new(skeleton, frames, frame_time, unit, up, source)
}

/// A position in the text, handing out whitespace-separated tokens (`{` and `}` are always
/// tokens of their own) with their line numbers.
struct Cursor<'a> {
    lines: &'a [&'a str],
    /// 0-based line index.
    line: usize,
    /// Byte position within the current line.
    pos: usize,
    source: &'a str,
}

impl<'a> Cursor<'a> {
    fn err(&self, line: usize, message: impl Into<String>) -> MotionError {
        MotionError::Parse {
            source_name: self.source.to_string(),
            line,
            message: message.into(),
        }
    }

    /// 1-based number of the last line that holds any text (for end-of-file errors).
    fn last_line(&self) -> usize {
        self.lines
            .iter()
            .rposition(|l| !l.trim().is_empty())
            .map_or(1, |i| i + 1)
    }

    /// The next token and its 1-based line, or `None` at the end of the text.
    fn next(&mut self) -> Option<(&'a str, usize)> {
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
    fn expect_any(&mut self, what: &str) -> Result<(&'a str, usize), MotionError> {
        match self.next() {
            Some(t) => Ok(t),
            None => Err(self.err(
                self.last_line(),
                format!("unexpected end of file: expected {what}"),
            )),
        }
    }

    /// Consumes the rest of the current line and returns it trimmed.
    fn rest_of_line(&mut self) -> &'a str {
        let Some(line) = self.lines.get(self.line) else {
            return "";
        };
        let rest = &line[self.pos..];
        self.pos = line.len();
        rest.trim()
    }

    fn expect_open(&mut self, owner: &str) -> Result<(), MotionError> {
        let (tok, line) = self.expect_any(&format!("'{{' after {owner}"))?;
        if tok == "{" {
            Ok(())
        } else {
            Err(self.err(line, format!("expected '{{' after {owner}, found '{tok}'")))
        }
    }

    fn number(&mut self, what: &str) -> Result<f64, MotionError> {
        let (tok, line) = self.expect_any(what)?;
        parse_finite(tok).map_err(|m| self.err(line, m))
    }
}

/// Parses a finite number, or says why not.
fn parse_finite(tok: &str) -> Result<f64, String> {
    match tok.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!("value '{tok}' is not a finite number")),
        Err(_) => Err(format!("expected a number, found '{tok}'")),
    }
}

/// What is open on the hierarchy stack.
struct Open {
    joint: usize,
    line: usize,
    has_offset: bool,
    has_channels: bool,
}

/// Parses from `HIERARCHY` up to and including the `MOTION` keyword; returns the skeleton and
/// the 0-based index of the line after `MOTION`.
fn parse_hierarchy(cur: &mut Cursor<'_>) -> Result<(Skeleton, usize), MotionError> {
    let (tok, line) = match cur.next() {
        Some(t) => t,
        None => return Err(cur.err(1, "the file is empty (expected 'HIERARCHY')")),
    };
    if !tok.eq_ignore_ascii_case("HIERARCHY") {
        return Err(cur.err(line, format!("expected 'HIERARCHY', found '{tok}'")));
    }
    let mut joints: Vec<Joint> = Vec::new();
    let mut stack: Vec<Open> = Vec::new();
    loop {
        let Some((tok, line)) = cur.next() else {
            let msg = match stack.last() {
                Some(open) => format!(
                    "unexpected end of file: joint '{}' opened on line {} is not closed",
                    joints[open.joint].name, open.line
                ),
                None if joints.is_empty() => "unexpected end of file: expected 'ROOT'".into(),
                None => "unexpected end of file: expected 'MOTION'".into(),
            };
            return Err(cur.err(cur.last_line(), msg));
        };
        let upper = tok.to_ascii_uppercase();
        match upper.as_str() {
            "ROOT" | "JOINT" => {
                if upper == "ROOT" && !stack.is_empty() {
                    return Err(cur.err(line, "'ROOT' inside a joint (expected 'JOINT')"));
                }
                if upper == "ROOT" && !joints.is_empty() {
                    return Err(cur.err(
                        line,
                        "a second 'ROOT': only one skeleton per file is supported",
                    ));
                }
                if upper == "JOINT" && stack.is_empty() {
                    return Err(cur.err(
                        line,
                        "'JOINT' outside any joint (expected 'ROOT' or 'MOTION')",
                    ));
                }
                let parent = stack.last().map(|o| o.joint);
                if let Some(p) = parent {
                    if joints[p].is_end_site {
                        return Err(cur.err(line, "an End Site cannot have child joints"));
                    }
                }
                let raw = cur.rest_of_line();
                let (name, brace) = match raw.strip_suffix('{') {
                    Some(n) => (n.trim(), true),
                    None => (raw, false),
                };
                if name.is_empty() || name.contains(['{', '}']) {
                    return Err(cur.err(line, format!("'{tok}' needs a joint name")));
                }
                if !brace {
                    cur.expect_open(&format!("joint '{name}'"))?;
                }
                joints.push(Joint {
                    name: name.to_string(),
                    parent,
                    offset: Vector3::zeros(),
                    channels: Vec::new(),
                    is_end_site: false,
                });
                stack.push(Open {
                    joint: joints.len() - 1,
                    line,
                    has_offset: false,
                    has_channels: false,
                });
            }
            "END" => {
                let Some(top) = stack.last() else {
                    return Err(cur.err(line, "'End Site' outside any joint"));
                };
                let parent = top.joint;
                if joints[parent].is_end_site {
                    return Err(cur.err(line, "an End Site cannot hold another End Site"));
                }
                let raw = cur.rest_of_line();
                let rest = raw.strip_suffix('{').map(str::trim);
                let word = rest.unwrap_or(raw);
                if !word.eq_ignore_ascii_case("Site") {
                    return Err(cur.err(line, format!("expected 'End Site', found 'End {word}'")));
                }
                if rest.is_none() {
                    cur.expect_open("'End Site'")?;
                }
                joints.push(Joint {
                    name: format!("{} End", joints[parent].name),
                    parent: Some(parent),
                    offset: Vector3::zeros(),
                    channels: Vec::new(),
                    is_end_site: true,
                });
                stack.push(Open {
                    joint: joints.len() - 1,
                    line,
                    has_offset: false,
                    has_channels: false,
                });
            }
            "OFFSET" => {
                let Some(top) = stack.last_mut() else {
                    return Err(cur.err(line, "'OFFSET' outside any joint"));
                };
                if top.has_offset {
                    let name = &joints[top.joint].name;
                    return Err(cur.err(line, format!("a second OFFSET in joint '{name}'")));
                }
                top.has_offset = true;
                let j = top.joint;
                let x = cur.number("3 OFFSET values")?;
                let y = cur.number("3 OFFSET values")?;
                let z = cur.number("3 OFFSET values")?;
                joints[j].offset = Vector3::new(x, y, z);
            }
            "CHANNELS" => {
                let Some(top) = stack.last_mut() else {
                    return Err(cur.err(line, "'CHANNELS' outside any joint"));
                };
                let j = top.joint;
                if joints[j].is_end_site {
                    return Err(cur.err(line, "an End Site cannot have CHANNELS"));
                }
                if top.has_channels {
                    let name = &joints[j].name;
                    return Err(cur.err(line, format!("a second CHANNELS in joint '{name}'")));
                }
                top.has_channels = true;
                let (count_tok, count_line) = cur.expect_any("the channel count")?;
                let count: usize = count_tok.parse().map_err(|_| {
                    cur.err(
                        count_line,
                        format!("expected a channel count, found '{count_tok}'"),
                    )
                })?;
                // the channel names are the rest of the CHANNELS line
                let names: Vec<&str> = cur.rest_of_line().split_whitespace().collect();
                let mut channels = Vec::with_capacity(names.len());
                for name in &names {
                    let Some(ch) = Channel::from_bvh_name(name) else {
                        return Err(cur.err(
                            line,
                            format!(
                                "unknown channel '{name}' (expected Xposition, Yposition, \
                                 Zposition, Xrotation, Yrotation or Zrotation)"
                            ),
                        ));
                    };
                    if channels.contains(&ch) {
                        return Err(cur.err(line, format!("channel '{name}' listed twice")));
                    }
                    channels.push(ch);
                }
                if channels.len() != count {
                    return Err(cur.err(
                        line,
                        format!(
                            "CHANNELS declares {count} channels but lists {} ({})",
                            channels.len(),
                            names.join(" ")
                        ),
                    ));
                }
                joints[j].channels = channels;
            }
            "}" => {
                let Some(open) = stack.pop() else {
                    return Err(cur.err(line, "'}' without a matching '{'"));
                };
                if !open.has_offset {
                    let name = &joints[open.joint].name;
                    return Err(cur.err(line, format!("joint '{name}' has no OFFSET")));
                }
            }
            "MOTION" if stack.is_empty() => {
                if joints.is_empty() {
                    return Err(cur.err(line, "'MOTION' before any 'ROOT'"));
                }
                let rest = cur.rest_of_line();
                if !rest.is_empty() {
                    return Err(cur.err(line, format!("unexpected '{rest}' after 'MOTION'")));
                }
                return Ok((Skeleton { joints }, cur.line + 1));
            }
            _ => {
                let msg = match stack.last() {
                    Some(open) => format!(
                        "unexpected '{tok}' in joint '{}' (expected OFFSET, CHANNELS, JOINT, \
                         End Site or '}}')",
                        joints[open.joint].name
                    ),
                    None if joints.is_empty() => format!("expected 'ROOT', found '{tok}'"),
                    None => format!("expected 'MOTION', found '{tok}'"),
                };
                return Err(cur.err(line, msg));
            }
        }
    }
}

/// Finds the next line with text at or after `from` (0-based); returns its index.
fn next_text_line(lines: &[&str], from: usize) -> Option<usize> {
    (from..lines.len()).find(|&i| !lines[i].trim().is_empty())
}

/// Splits a header line such as `Frames: 12` or `Frame Time:\t0.01` into its value, checking
/// the keyword case-insensitively and ignoring spacing around the colon.
fn header_value<'a>(line: &'a str, keyword: &[&str]) -> Option<&'a str> {
    let mut rest = line.trim_start();
    for word in keyword {
        let head = rest.get(..word.len())?;
        if !head.eq_ignore_ascii_case(word) {
            return None;
        }
        rest = rest[word.len()..].trim_start();
    }
    let rest = rest.strip_prefix(':').unwrap_or(rest);
    Some(rest.trim())
}

/// Parses the MOTION section; `start` is the 0-based index of the first line after `MOTION`.
fn parse_motion(
    lines: &[&str],
    start: usize,
    skeleton: &Skeleton,
    source: &str,
) -> Result<(Vec<Vec<f64>>, f64), MotionError> {
    let err = |line: usize, message: String| MotionError::Parse {
        source_name: source.to_string(),
        line,
        message,
    };
    let last_text = lines
        .iter()
        .rposition(|l| !l.trim().is_empty())
        .map_or(1, |i| i + 1);

    let Some(fl) = next_text_line(lines, start) else {
        return Err(err(
            last_text,
            "unexpected end of file: expected 'Frames:'".into(),
        ));
    };
    let frames_line = fl + 1;
    let Some(value) = header_value(lines[fl], &["Frames"]) else {
        return Err(err(
            frames_line,
            format!("expected 'Frames:', found '{}'", lines[fl].trim()),
        ));
    };
    let declared: usize = value.parse().map_err(|_| {
        err(
            frames_line,
            format!("expected a whole number of frames, found '{value}'"),
        )
    })?;
    if declared == 0 {
        return Err(MotionError::EmptyMotion {
            source_name: source.to_string(),
            line: frames_line,
        });
    }

    let Some(tl) = next_text_line(lines, fl + 1) else {
        return Err(err(
            last_text,
            "unexpected end of file: expected 'Frame Time:'".into(),
        ));
    };
    let Some(value) = header_value(lines[tl], &["Frame", "Time"]) else {
        return Err(err(
            tl + 1,
            format!("expected 'Frame Time:', found '{}'", lines[tl].trim()),
        ));
    };
    let frame_time = match value.parse::<f64>() {
        Ok(t) if t.is_finite() && t > 0.0 => t,
        _ => {
            return Err(err(
                tl + 1,
                format!("Frame Time must be a positive number of seconds, found '{value}'"),
            ))
        }
    };

    let channel_count: usize = skeleton.joints.iter().map(|j| j.channels.len()).sum();
    if channel_count == 0 {
        return Err(err(
            frames_line,
            "the hierarchy declares no channels".into(),
        ));
    }

    let data: Vec<(usize, &str)> = (tl + 1..lines.len())
        .filter(|&i| !lines[i].trim().is_empty())
        .map(|i| (i + 1, lines[i]))
        .collect();
    if data.len() < declared {
        return Err(err(
            last_text,
            format!(
                "unexpected end of file: {} frame lines found but 'Frames:' on line {frames_line} \
                 declares {declared}",
                data.len()
            ),
        ));
    }
    if data.len() > declared {
        let (extra, _) = data[declared];
        return Err(err(
            extra,
            format!(
                "more frame lines than the {declared} declared by 'Frames:' on line {frames_line}"
            ),
        ));
    }

    let parsed: Vec<Result<Vec<f64>, MotionError>> = data
        .par_iter()
        .map(|&(line_no, text)| {
            let mut row = Vec::with_capacity(channel_count);
            for tok in text.split_whitespace() {
                if row.len() == channel_count {
                    let found = text.split_whitespace().count();
                    return Err(err(
                        line_no,
                        format!("expected {channel_count} channel values, found {found}"),
                    ));
                }
                row.push(parse_finite(tok).map_err(|m| err(line_no, m))?);
            }
            if row.len() != channel_count {
                return Err(err(
                    line_no,
                    format!(
                        "expected {channel_count} channel values, found {}",
                        row.len()
                    ),
                ));
            }
            Ok(row)
        })
        .collect();
    let frames = parsed.into_iter().collect::<Result<Vec<_>, _>>()?;
    Ok((frames, frame_time))
}
