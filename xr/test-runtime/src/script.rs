//! The test script: the interaction profile, the frame count and the input values from a
//! frame on.

use std::collections::HashMap;

pub(crate) const DEFAULT_PROFILE: &str = "/interaction_profiles/oculus/touch_controller";

/// The parsed script.
#[derive(Clone, Debug)]
pub(crate) struct Script {
    pub(crate) profile: String,
    pub(crate) frames: u64,
    /// `(frame, path, values)` in file order.
    pub(crate) entries: Vec<(u64, String, Vec<f32>)>,
}

impl Default for Script {
    fn default() -> Self {
        Script {
            profile: DEFAULT_PROFILE.to_owned(),
            frames: 300,
            entries: Vec::new(),
        }
    }
}

impl Script {
    pub(crate) fn parse(text: &str) -> Result<Script, String> {
        let mut s = Script::default();
        for (n, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            let words: Vec<&str> = line.split_whitespace().collect();
            let bad = || format!("script line {}: cannot read {line:?}", n + 1);
            match words.as_slice() {
                [] => {}
                ["profile", p] => s.profile = (*p).to_owned(),
                ["frames", f] => s.frames = f.parse().map_err(|_| bad())?,
                ["at", f, path, values @ ..] if !values.is_empty() => {
                    let frame = f.parse().map_err(|_| bad())?;
                    let v: Result<Vec<f32>, _> = values.iter().map(|x| x.parse()).collect();
                    s.entries
                        .push((frame, (*path).to_owned(), v.map_err(|_| bad())?));
                }
                _ => return Err(bad()),
            }
        }
        Ok(s)
    }

    /// Every input's values at `frame`.
    pub(crate) fn at(&self, frame: u64) -> HashMap<String, Vec<f32>> {
        let mut out = HashMap::new();
        let mut e: Vec<&(u64, String, Vec<f32>)> =
            self.entries.iter().filter(|e| e.0 <= frame).collect();
        e.sort_by_key(|e| e.0);
        for (_, path, v) in e {
            out.insert(path.clone(), v.clone());
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn script_values_hold_until_changed() {
        let s = Script::parse(
            "profile /interaction_profiles/khr/simple_controller\nframes 10\n\
             at 0 /a 1\nat 5 /a 0 # comment\n",
        )
        .unwrap();
        assert_eq!(s.frames, 10);
        assert_eq!(s.at(4)["/a"], vec![1.0]);
        assert_eq!(s.at(5)["/a"], vec![0.0]);
        assert!(Script::parse("at x /a 1").is_err());
    }
}
