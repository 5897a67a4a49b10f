//! Lists of body parts as people write them (`--parts left-arm,head`): the part slugs and
//! the groups (`arms`, `legs`, `trunk`, ...).

use super::{BodyPart, MotionError};

/// Groups accepted by [`parse_parts`] besides the part slugs.
const GROUPS: [(&str, &[BodyPart]); 11] = {
    use BodyPart::*;
    [
        ("all", &BodyPart::ALL),
        ("body", &BodyPart::ALL),
        (
            "arms",
            &[
                LeftUpperArm,
                LeftForearm,
                LeftHand,
                RightUpperArm,
                RightForearm,
                RightHand,
            ],
        ),
        (
            "legs",
            &[
                LeftThigh, LeftShin, LeftFoot, RightThigh, RightShin, RightFoot,
            ],
        ),
        ("left-arm", &[LeftUpperArm, LeftForearm, LeftHand]),
        ("right-arm", &[RightUpperArm, RightForearm, RightHand]),
        ("left-leg", &[LeftThigh, LeftShin, LeftFoot]),
        ("right-leg", &[RightThigh, RightShin, RightFoot]),
        ("hands", &[LeftHand, RightHand]),
        ("feet", &[LeftFoot, RightFoot]),
        ("trunk", &[Neck, Torso, Pelvis]),
    ]
};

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
        } else if let Some((_, group)) = GROUPS.iter().find(|(w, _)| *w == word) {
            group.to_vec()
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
