//! Joint names normalised across naming conventions: namespaces (`mixamorig:`, `Armature|`)
//! and known prefixes (`Bip01 `, `DEF-`, `CC_Base_`, `Character1_`, `J_Bip_`, ...) are dropped;
//! the side is read from a `Left`/`Right` word or prefix, an `L`/`R` token (`_l`, `.L`, ` L `),
//! or a capital or lowercase `L`/`R` glued before a capitalised word (`LHipJoint`, `lShldr`) or
//! a capital after one (`HandL`); what is left, lowercased without separators, trailing digits
//! and `bend` / `twist`, is the *core* (`forearm`, `upleg`, `spine`).

use super::Side;

/// A normalised joint name: side and core (see the module docs).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JointKey {
    /// Side read from the name, if any.
    pub side: Option<Side>,
    /// Lowercase name without prefixes, side markers and separators (digits kept).
    pub core: String,
    /// [`JointKey::core`] without trailing digits and a trailing `bend`/`twist`.
    pub base: String,
}

const PREFIXES: [&str; 12] = [
    "def-",
    "org-",
    "mch-",
    "cc_base_",
    "j_bip_",
    "valvebiped.",
    "jnt_",
    "b_",
    "bip001",
    "bip01",
    "bip02",
    "character",
];

fn side_word(w: &str) -> Option<Side> {
    match w.to_ascii_lowercase().as_str() {
        "l" | "left" | "lft" => Some(Side::Left),
        "r" | "right" | "rgt" | "rt" => Some(Side::Right),
        _ => None,
    }
}

/// Normalises a joint name into side and core (see the module docs).
pub fn normalise_joint_name(name: &str) -> JointKey {
    let mut s = name.trim();
    if let Some(i) = s.rfind([':', '|']) {
        s = &s[i + 1..];
    }
    // drop known prefixes (repeatedly), and "Character1_"-style numbered prefixes
    loop {
        let lower = s.to_ascii_lowercase();
        let Some(p) = PREFIXES.iter().find(|p| lower.starts_with(*p)) else {
            break;
        };
        let mut rest = &s[p.len()..];
        if *p == "character" {
            let digits = rest.len() - rest.trim_start_matches(|c: char| c.is_ascii_digit()).len();
            if digits == 0 || !rest[digits..].starts_with(['_', ' ']) {
                break;
            }
            rest = &rest[digits..];
        }
        if *p == "b_" && rest.is_empty() {
            break;
        }
        s = rest.trim_start_matches([' ', '_', '-', '.']);
        if s.is_empty() {
            break;
        }
    }
    let mut side = None;
    let mut pieces: Vec<String> = Vec::new();
    for tok in s.split([' ', '_', '-', '.', ':']).filter(|t| !t.is_empty()) {
        if let Some(sd) = side_word(tok) {
            side = side.or(Some(sd));
            continue;
        }
        let lower = tok.to_ascii_lowercase();
        let has_lower = tok.chars().any(|c| c.is_ascii_lowercase());
        let b = tok.as_bytes();
        let mut piece: &str = tok;
        if let Some(rest) = strip_ci(&lower, "left") {
            side = side.or(Some(Side::Left));
            piece = &tok[tok.len() - rest.len()..];
        } else if let Some(rest) = strip_ci(&lower, "right") {
            side = side.or(Some(Side::Right));
            piece = &tok[tok.len() - rest.len()..];
        } else if has_lower
            && b.len() >= 2
            && matches!(b[0], b'L' | b'R' | b'l' | b'r')
            && b[1].is_ascii_uppercase()
        {
            side = side.or(Some(if b[0].eq_ignore_ascii_case(&b'l') {
                Side::Left
            } else {
                Side::Right
            }));
            piece = &tok[1..];
        } else if has_lower
            && b.len() >= 2
            && matches!(b[b.len() - 1], b'L' | b'R')
            && b[b.len() - 2].is_ascii_lowercase()
        {
            side = side.or(Some(if b[b.len() - 1] == b'L' {
                Side::Left
            } else {
                Side::Right
            }));
            piece = &tok[..tok.len() - 1];
        } else if lower.len() > 5 && lower.ends_with("right") {
            side = side.or(Some(Side::Right));
            piece = &tok[..tok.len() - 5];
        } else if lower.len() > 4 && lower.ends_with("left") {
            side = side.or(Some(Side::Left));
            piece = &tok[..tok.len() - 4];
        }
        pieces.push(piece.to_ascii_lowercase());
    }
    let core: String = pieces.concat();
    let mut base = core
        .trim_end_matches(|c: char| c.is_ascii_digit())
        .to_string();
    for suffix in ["bend", "twist"] {
        if base.len() > suffix.len() && base.ends_with(suffix) {
            base.truncate(base.len() - suffix.len());
            base = base
                .trim_end_matches(|c: char| c.is_ascii_digit())
                .to_string();
        }
    }
    JointKey { side, core, base }
}

/// `word` with the prefix `prefix` removed when `word` is longer than it.
fn strip_ci<'a>(word: &'a str, prefix: &str) -> Option<&'a str> {
    if word.len() > prefix.len() {
        word.strip_prefix(prefix)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(name: &str) -> (Option<Side>, String) {
        let k = normalise_joint_name(name);
        (k.side, k.base)
    }

    #[test]
    fn normalises_common_naming() {
        use Side::*;
        let cases: &[(&str, Option<Side>, &str)] = &[
            ("mixamorig:LeftForeArm", Some(Left), "forearm"),
            ("mixamorig1:RightUpLeg", Some(Right), "upleg"),
            ("Bip01 L UpperArm", Some(Left), "upperarm"),
            ("Bip01 R Calf", Some(Right), "calf"),
            ("Bip001 L Forearm", Some(Left), "forearm"),
            ("upperarm_l", Some(Left), "upperarm"),
            ("calf_r", Some(Right), "calf"),
            ("DEF-upper_arm.L", Some(Left), "upperarm"),
            ("DEF-forearm.R.001", Some(Right), "forearm"),
            ("CC_Base_L_Upperarm", Some(Left), "upperarm"),
            ("lShldr", Some(Left), "shldr"),
            ("rForeArm", Some(Right), "forearm"),
            ("lShldrBend", Some(Left), "shldr"),
            ("lForearmTwist", Some(Left), "forearm"),
            ("LHipJoint", Some(Left), "hipjoint"),
            ("RThumb", Some(Right), "thumb"),
            ("LeftUpLeg", Some(Left), "upleg"),
            ("LowerBack", None, "lowerback"),
            ("Spine1", None, "spine"),
            ("spine_01", None, "spine"),
            ("L_Knee", Some(Left), "knee"),
            ("Character1_LeftHand", Some(Left), "hand"),
            ("J_Bip_R_LowerLeg", Some(Right), "lowerleg"),
            ("HandL", Some(Left), "hand"),
            ("Left Arm", Some(Left), "arm"),
            ("Armature|mixamorig:Head", None, "head"),
            ("Hips", None, "hips"),
            ("Root", None, "root"),
            ("RIGHTARM", Some(Right), "arm"),
            ("LOWERBACK", None, "lowerback"),
        ];
        for (name, side, base) in cases {
            assert_eq!(key(name), (*side, base.to_string()), "{name}");
        }
    }
}
