//! Lists of body parts as people write them (`--parts left-arm,head`): the part slugs and
//! the groups (`arms`, `legs`, `trunk`, ...).

use super::{BodyPart, MotionError};

/// Whether a group holds a part.
type HoldsPart = fn(BodyPart) -> bool;

/// Groups accepted by [`parse_parts`] besides the part slugs: each holds the parts of
/// [`BodyPart::ALL`] (in that order) for which its test is true.
const GROUPS: [(&str, HoldsPart); 11] = [
    ("all", |_| true),
    ("body", |_| true),
    ("arms", is_arm),
    ("legs", is_leg),
    ("left-arm", |p| is_arm(p) && p.is_left()),
    ("right-arm", |p| is_arm(p) && p.is_right()),
    ("left-leg", |p| is_leg(p) && p.is_left()),
    ("right-leg", |p| is_leg(p) && p.is_right()),
    ("hands", |p| {
        matches!(p, BodyPart::LeftHand | BodyPart::RightHand)
    }),
    ("feet", |p| {
        matches!(p, BodyPart::LeftFoot | BodyPart::RightFoot)
    }),
    ("trunk", |p| p.side().is_none() && p != BodyPart::Head),
];

/// Upper arm, forearm or hand, of either side.
fn is_arm(part: BodyPart) -> bool {
    use BodyPart::*;
    matches!(as_left(part), LeftUpperArm | LeftForearm | LeftHand)
}

/// Thigh, shin or foot, of either side.
fn is_leg(part: BodyPart) -> bool {
    use BodyPart::*;
    matches!(as_left(part), LeftThigh | LeftShin | LeftFoot)
}

/// The left one of a limb part (a central part as it is).
fn as_left(part: BodyPart) -> BodyPart {
    if part.is_right() {
        part.mirrored()
    } else {
        part
    }
}

/// The words [`parse_parts`] accepts, comma-separated (for help texts and errors).
pub fn part_words() -> String {
    let mut words: Vec<&str> = GROUPS.iter().map(|(w, _)| *w).collect();
    words.extend(BodyPart::ALL.iter().map(|p| p.slug()));
    words.join(", ")
}

/// Parses a comma-separated list of part slugs and groups (`all`/`body`, `arms`, `legs`,
/// `left-arm`, `right-arm`, `left-leg`, `right-leg`, `hands`, `feet`, `trunk`, and every
/// [`BodyPart::slug`], among them `head` and `torso`). Case-insensitive; `_` may stand for `-`.
/// Repeats are dropped; the order is that of first mention.
///
/// # Errors
/// [`MotionError::UnknownPartName`] for an empty list or an unknown word, listing the valid
/// words.
pub fn parse_parts(spec: &str) -> Result<Vec<BodyPart>, MotionError> {
    let mut out: Vec<BodyPart> = Vec::new();
    let unknown = |word: &str| MotionError::UnknownPartName {
        word: word.to_string(),
        spec: spec.to_string(),
        valid: part_words(),
    };
    for raw in spec.split(',') {
        let word = raw.trim().to_ascii_lowercase().replace(['_', ' '], "-");
        let parts: Vec<BodyPart> = if let Some(p) = BodyPart::from_slug(&word) {
            vec![p]
        } else if let Some((_, holds)) = GROUPS.iter().find(|(w, _)| *w == word) {
            BodyPart::ALL.into_iter().filter(|&p| holds(p)).collect()
        } else {
            return Err(unknown(raw.trim()));
        };
        for p in parts {
            if !out.contains(&p) {
                out.push(p);
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every group holds the parts people expect, in body order.
    #[test]
    fn groups_hold_their_parts() {
        let slugs = |spec: &str| {
            let parts = parse_parts(spec).unwrap();
            parts.iter().map(|p| p.slug()).collect::<Vec<_>>().join(",")
        };
        let arms = "left-upper-arm,left-forearm,left-hand,right-upper-arm,right-forearm,right-hand";
        assert_eq!(slugs("arms"), arms);
        assert_eq!(
            slugs("legs"),
            arms.replace("upper-arm", "thigh")
                .replace("forearm", "shin")
                .replace("hand", "foot")
        );
        assert_eq!(slugs("right-leg"), "right-thigh,right-shin,right-foot");
        assert_eq!(slugs("left-arm"), "left-upper-arm,left-forearm,left-hand");
        assert_eq!(slugs("trunk"), "neck,torso,pelvis");
        assert_eq!(
            slugs("hands,feet"),
            "left-hand,right-hand,left-foot,right-foot"
        );
        assert_eq!(parse_parts("body").unwrap(), BodyPart::ALL.to_vec());
    }

    #[test]
    fn parses_part_lists() {
        assert_eq!(parse_parts("all").unwrap(), BodyPart::ALL.to_vec());
        assert_eq!(
            parse_parts("left-arm, head").unwrap(),
            vec![
                BodyPart::LeftUpperArm,
                BodyPart::LeftForearm,
                BodyPart::LeftHand,
                BodyPart::Head
            ]
        );
        assert_eq!(
            parse_parts("Left_Forearm,arms").unwrap()[..2],
            [BodyPart::LeftForearm, BodyPart::LeftUpperArm]
        );
        assert_eq!(
            parse_parts("feet").unwrap(),
            vec![BodyPart::LeftFoot, BodyPart::RightFoot]
        );
        assert_eq!(parse_parts("torso").unwrap(), vec![BodyPart::Torso]);
        let e = parse_parts("arms,elbow").unwrap_err().to_string();
        assert!(
            e.contains("'elbow'") && e.contains("left-forearm") && e.contains("legs"),
            "{e}"
        );
        assert!(parse_parts("").is_err());
        assert!(parse_parts("arms,").is_err());
    }
}
