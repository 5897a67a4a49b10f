//! BVH reader: the `HIERARCHY` (any channel count and order per joint, `End Site`s, names with
//! spaces) and the `MOTION` section, tolerant of tabs, CRLF, odd spacing and trailing blank
//! lines, strict about counts and numbers.
//!
//! Every error names the source and the 1-based line. The checks: each `CHANNELS n` lists
//! exactly `n` known channels without repeats, every frame line holds exactly as many values
//! as the hierarchy declares channels, every value is a finite number, there are at least as
//! many frame lines as `Frames:` declares (fewer means the file is cut short), `Frame Time:` is
//! positive, and `Frames: 0` is an empty motion. More frame lines than declared are all read,
//! with a warning in [`Motion::warnings`] (as Blender reads them).

use std::path::Path;

use nalgebra::Vector3;
use rayon::prelude::*;

use super::bvh_tokens::{parse_error, parse_finite, Cursor};
use super::units::{detect_unit, detect_up_axis};
use super::{Channel, Joint, LengthUnit, Motion, MotionError, Skeleton, UpAxis};
use crate::units::is_positive_finite;

/// How to interpret a BVH file's lengths and axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BvhOptions {
    /// Length unit of the file; `None` (default) detects it from the rest skeleton (rule in
    /// [`super::units`]).
    pub unit: Option<LengthUnit>,
    /// Up axis of the file; `None` (default) detects it (Y unless the rest skeleton clearly
    /// extends along Z).
    pub up: Option<UpAxis>,
    /// Keep a leading reference frame (a rest pose before the take, as the CMU conversions
    /// have); `false` (default) leaves it out with a note (see
    /// [`Motion::without_reference_frame`]).
    pub keep_reference_frame: bool,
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
/// A leading reference frame is left out (with a note in [`Motion::warnings`]) unless
/// `options.keep_reference_frame` is set; more frame lines than declared are read with a
/// warning.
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
    let section = parse_motion(&lines, motion_line, &skeleton, source)?;
    let up = options.up.unwrap_or_else(|| detect_up_axis(&skeleton));
    let unit = options.unit.unwrap_or_else(|| detect_unit(&skeleton, up));
    let mut motion = Motion::new(
        skeleton,
        section.frames,
        section.frame_time,
        unit,
        up,
        source,
    )?;
    for w in section.warnings {
        motion = motion.with_warning(w);
    }
    if !options.keep_reference_frame {
        motion = motion.without_reference_frame();
    }
    Ok(motion)
}

/// What is open on the hierarchy stack.
struct Open {
    joint: usize,
    line: usize,
    has_offset: bool,
    has_channels: bool,
}

/// The hierarchy read so far: the joints and the blocks still open.
#[derive(Default)]
struct Hierarchy {
    joints: Vec<Joint>,
    stack: Vec<Open>,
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
    let mut h = Hierarchy::default();
    loop {
        let Some((tok, line)) = cur.next() else {
            return Err(cur.err(cur.last_line(), h.end_of_file_message()));
        };
        let upper = tok.to_ascii_uppercase();
        match upper.as_str() {
            "ROOT" | "JOINT" => h.open_joint(cur, tok, line)?,
            "END" => h.open_end_site(cur, line)?,
            "OFFSET" => h.offset(cur, line)?,
            "CHANNELS" => h.channels(cur, line)?,
            "}" => h.close(cur, line)?,
            "MOTION" if h.stack.is_empty() => {
                if h.joints.is_empty() {
                    return Err(cur.err(line, "'MOTION' before any 'ROOT'"));
                }
                let rest = cur.rest_of_line();
                if !rest.is_empty() {
                    return Err(cur.err(line, format!("unexpected '{rest}' after 'MOTION'")));
                }
                let joints = h.joints;
                let skeleton = Skeleton {
                    joints,
                    part_overrides: Vec::new(),
                };
                return Ok((skeleton, cur.line + 1));
            }
            _ => return Err(cur.err(line, h.unexpected_message(tok))),
        }
    }
}

impl Hierarchy {
    /// What the end of the text interrupted.
    fn end_of_file_message(&self) -> String {
        match self.stack.last() {
            Some(open) => format!(
                "unexpected end of file: joint '{}' opened on line {} is not closed",
                self.joints[open.joint].name, open.line
            ),
            None if self.joints.is_empty() => "unexpected end of file: expected 'ROOT'".into(),
            None => "unexpected end of file: expected 'MOTION'".into(),
        }
    }

    /// Why `tok` does not belong where it stands.
    fn unexpected_message(&self, tok: &str) -> String {
        match self.stack.last() {
            Some(open) => format!(
                "unexpected '{tok}' in joint '{}' (expected OFFSET, CHANNELS, JOINT, \
                 End Site or '}}')",
                self.joints[open.joint].name
            ),
            None if self.joints.is_empty() => format!("expected 'ROOT', found '{tok}'"),
            None => format!("expected 'MOTION', found '{tok}'"),
        }
    }

    /// Adds a joint under the innermost open block and opens its block.
    fn push(&mut self, name: String, line: usize, is_end_site: bool) {
        self.joints.push(Joint {
            name,
            parent: self.stack.last().map(|o| o.joint),
            offset: Vector3::zeros(),
            channels: Vec::new(),
            is_end_site,
        });
        self.stack.push(Open {
            joint: self.joints.len() - 1,
            line,
            has_offset: false,
            has_channels: false,
        });
    }

    /// `ROOT name {` or `JOINT name {` (`tok` is the keyword as written, on line `line`).
    fn open_joint(
        &mut self,
        cur: &mut Cursor<'_>,
        tok: &str,
        line: usize,
    ) -> Result<(), MotionError> {
        let is_root = tok.eq_ignore_ascii_case("ROOT");
        if is_root && !self.stack.is_empty() {
            return Err(cur.err(line, "'ROOT' inside a joint (expected 'JOINT')"));
        }
        if is_root && !self.joints.is_empty() {
            return Err(cur.err(
                line,
                "a second 'ROOT': only one skeleton per file is supported",
            ));
        }
        if !is_root && self.stack.is_empty() {
            return Err(cur.err(
                line,
                "'JOINT' outside any joint (expected 'ROOT' or 'MOTION')",
            ));
        }
        if let Some(open) = self.stack.last() {
            if self.joints[open.joint].is_end_site {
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
        self.push(name.to_string(), line, false);
        Ok(())
    }

    /// `End Site {` on line `line`.
    fn open_end_site(&mut self, cur: &mut Cursor<'_>, line: usize) -> Result<(), MotionError> {
        let Some(top) = self.stack.last() else {
            return Err(cur.err(line, "'End Site' outside any joint"));
        };
        let parent = top.joint;
        if self.joints[parent].is_end_site {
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
        let name = format!("{} End", self.joints[parent].name);
        self.push(name, line, true);
        Ok(())
    }

    /// The joint of the innermost open block, for a `keyword` on line `line` that a block may
    /// hold once; `seen` picks the block's flag for it, which is then set.
    fn once_per_block(
        &mut self,
        cur: &Cursor<'_>,
        line: usize,
        keyword: &str,
        seen: fn(&mut Open) -> &mut bool,
    ) -> Result<usize, MotionError> {
        let Some(top) = self.stack.last_mut() else {
            return Err(cur.err(line, format!("'{keyword}' outside any joint")));
        };
        let joint = top.joint;
        let flag = seen(top);
        if *flag {
            let name = &self.joints[joint].name;
            return Err(cur.err(line, format!("a second {keyword} in joint '{name}'")));
        }
        *flag = true;
        Ok(joint)
    }

    /// `OFFSET x y z` on line `line`.
    fn offset(&mut self, cur: &mut Cursor<'_>, line: usize) -> Result<(), MotionError> {
        let j = self.once_per_block(cur, line, "OFFSET", |o| &mut o.has_offset)?;
        let x = cur.number("3 OFFSET values")?;
        let y = cur.number("3 OFFSET values")?;
        let z = cur.number("3 OFFSET values")?;
        self.joints[j].offset = Vector3::new(x, y, z);
        Ok(())
    }

    /// `CHANNELS n name...` on line `line`.
    fn channels(&mut self, cur: &mut Cursor<'_>, line: usize) -> Result<(), MotionError> {
        let j = self.once_per_block(cur, line, "CHANNELS", |o| &mut o.has_channels)?;
        if self.joints[j].is_end_site {
            return Err(cur.err(line, "an End Site cannot have CHANNELS"));
        }
        let (count_tok, count_line) = cur.expect_any("the channel count")?;
        let count: usize = count_tok.parse().map_err(|_| {
            cur.err(
                count_line,
                format!("expected a channel count, found '{count_tok}'"),
            )
        })?;
        // the channel names are the rest of the CHANNELS line
        let names: Vec<&str> = cur.rest_of_line().split_whitespace().collect();
        let channels = channel_list(cur, line, &names)?;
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
        self.joints[j].channels = channels;
        Ok(())
    }

    /// `}` on line `line`: closes the innermost block, which must have had an OFFSET.
    fn close(&mut self, cur: &Cursor<'_>, line: usize) -> Result<(), MotionError> {
        let Some(open) = self.stack.pop() else {
            return Err(cur.err(line, "'}' without a matching '{'"));
        };
        if !open.has_offset {
            let name = &self.joints[open.joint].name;
            return Err(cur.err(line, format!("joint '{name}' has no OFFSET")));
        }
        Ok(())
    }
}

/// The channels named on a `CHANNELS` line (line `line`): known names, none twice.
fn channel_list(
    cur: &Cursor<'_>,
    line: usize,
    names: &[&str],
) -> Result<Vec<Channel>, MotionError> {
    let mut channels = Vec::with_capacity(names.len());
    for name in names {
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
    Ok(channels)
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

/// What the MOTION section yields: the frame rows, the frame time and what to warn about.
struct MotionSection {
    frames: Vec<Vec<f64>>,
    frame_time: f64,
    warnings: Vec<String>,
}

/// The two header lines of the MOTION section.
struct MotionHeader {
    /// The frame count `Frames:` declares.
    declared: usize,
    /// 1-based line of `Frames:`.
    frames_line: usize,
    /// The `Frame Time:` value, seconds.
    frame_time: f64,
    /// 0-based index of the line after `Frame Time:`.
    data_start: usize,
}

/// Parses the MOTION section; `start` is the 0-based index of the first line after `MOTION`.
///
/// More frame lines than `Frames:` declares are all read, with a warning (Blender and other
/// readers do the same); fewer are an error, since the file is then cut short.
fn parse_motion(
    lines: &[&str],
    start: usize,
    skeleton: &Skeleton,
    source: &str,
) -> Result<MotionSection, MotionError> {
    let err = |line: usize, message: String| parse_error(source, line, message);
    let last_text = lines
        .iter()
        .rposition(|l| !l.trim().is_empty())
        .map_or(1, |i| i + 1);
    let header = parse_motion_header(lines, start, source, last_text)?;
    let (declared, frames_line) = (header.declared, header.frames_line);

    let channel_count = skeleton.channel_count();
    if channel_count == 0 {
        return Err(err(
            frames_line,
            "the hierarchy declares no channels".into(),
        ));
    }

    let data: Vec<(usize, &str)> = (header.data_start..lines.len())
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
    let mut warnings = Vec::new();
    if data.len() > declared {
        let (extra, _) = data[declared];
        warnings.push(format!(
            "{source}:{extra}: {} frame lines, more than the {declared} declared by 'Frames:' on \
             line {frames_line}; all {} are read",
            data.len(),
            data.len()
        ));
    }
    let frames = parse_frame_rows(&data, channel_count, source)?;
    Ok(MotionSection {
        frames,
        frame_time: header.frame_time,
        warnings,
    })
}

/// Parses the `Frames:` and `Frame Time:` lines, the first text lines at or after `start`
/// (0-based); `last_text` is the 1-based last line with text, for end-of-file errors.
fn parse_motion_header(
    lines: &[&str],
    start: usize,
    source: &str,
    last_text: usize,
) -> Result<MotionHeader, MotionError> {
    let err = |line: usize, message: String| parse_error(source, line, message);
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
        Ok(t) if is_positive_finite(t) => t,
        _ => {
            return Err(err(
                tl + 1,
                format!("Frame Time must be a positive number of seconds, found '{value}'"),
            ))
        }
    };
    Ok(MotionHeader {
        declared,
        frames_line,
        frame_time,
        data_start: tl + 1,
    })
}

/// Parses the frame lines (1-based line number and text each), in parallel: each must hold
/// exactly `channel_count` finite numbers.
fn parse_frame_rows(
    data: &[(usize, &str)],
    channel_count: usize,
    source: &str,
) -> Result<Vec<Vec<f64>>, MotionError> {
    let err = |line: usize, message: String| parse_error(source, line, message);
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
    parsed.into_iter().collect()
}
