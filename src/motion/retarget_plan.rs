//! Which source bone drives which target joint ([`Plan`]), built once from the two rest poses.
//!
//! - **Parts.** For every part found in both skeletons as a chain (start above end), the
//!   target's chain joints follow the source's. Chains of the same joint count are matched
//!   joint by joint (each bone follows its counterpart, a bone of no length turns as its
//!   source joint; then the whole chain is swung so the part's start-to-end direction is the
//!   source's exactly); chains of different counts
//!   (extra spine joints, split or twist bones on the chain) move as one rigid bone whose
//!   start-to-end direction follows the source part's: the rotation is spread evenly, every
//!   extra joint carrying the part's rotation with no bend of its own.
//! - **Pelvis.** The joint where the two legs fork (the hips, or the pelvis under a floor
//!   root) turns as the source's fork does, after the rest alignment of the hip lines; a
//!   target root that nothing else drives (a floor root) turns as the source's root.
//! - **Links.** A clavicle or hip joint between the body and a limb's root follows the
//!   source's link to that limb root (the clavicle, or the spine joint the arm hangs from).
//! - Every other target joint keeps its rest orientation relative to its parent.
//!
//! A bone's rest alignment is the rotation between its two rest frames: its direction, and
//! the body's forward axis (for the feet, the body's left; for the pelvis, up) made
//! perpendicular to it. An A-pose and a T-pose differ by a turn about the forward axis, which
//! moves both rest frames alike, so they give the same result.

use nalgebra::{Matrix3, Vector3};

use super::retarget_geometry::frame;
use super::retarget_rig::RigView;
use super::BodyPart;

/// How a part of the target was matched to the source's, or why it was not.
#[derive(Clone, Debug, PartialEq)]
pub struct PartMatch {
    /// The part.
    pub part: BodyPart,
    /// The source's and the target's joint names along the part (start to end), and whether
    /// they were matched joint by joint; or why the part was not matched.
    pub matched: Result<MatchedChains, String>,
}

/// The joints of one matched part in the two skeletons.
#[derive(Clone, Debug, PartialEq)]
pub struct MatchedChains {
    /// Source joint names from the part's start to its end.
    pub source: Vec<String>,
    /// Target joint names from the part's start to its end.
    pub target: Vec<String>,
    /// Whether the chains have the same joint count and were matched bone by bone (else the
    /// target's chain moves as one bone).
    pub joint_by_joint: bool,
}

/// A source bone that drives target joints.
#[derive(Clone, Debug)]
pub(super) struct Segment {
    /// Source joints at the bone's start and end.
    pub src: (usize, usize),
    /// The source joint whose rotation carries the bone's twist.
    pub twist: usize,
    /// The reference axis at the source's rest (world).
    pub src_ref: Vector3<f64>,
    /// The transposed rest frame of the target bone.
    pub target_rest_t: Matrix3<f64>,
    /// Source rest frame times the transposed target rest frame: the rest alignment.
    pub align: Matrix3<f64>,
}

/// What sets a target joint's world rotation.
#[derive(Clone, Debug)]
pub(super) enum Driver {
    /// Its rest orientation relative to its parent.
    Rest,
    /// The segment with this index in [`Plan::segments`].
    Segment(usize),
    /// The world rotation of a source joint, times a rest alignment.
    Aligned {
        /// The source joint.
        source: usize,
        /// The rest alignment.
        align: Matrix3<f64>,
    },
}

/// A joint-by-joint chain whose whole direction is set exactly after its bones are.
#[derive(Clone, Debug)]
pub(super) struct ChainFix {
    /// Target chain joints, start to end (the end included).
    pub joints: Vec<usize>,
    /// Source joints at the part's start and end.
    pub src: (usize, usize),
}

/// The drivers of every target joint.
#[derive(Clone, Debug)]
pub(super) struct Plan {
    /// One driver per target joint.
    pub drivers: Vec<Driver>,
    /// The segments the drivers refer to.
    pub segments: Vec<Segment>,
    /// Chains whose direction is fixed after their joints are set, parents first.
    pub fixes: Vec<ChainFix>,
    /// Every part but the pelvis, in [`BodyPart::ALL`] order, and how it was matched.
    pub parts: Vec<PartMatch>,
    /// (target joint, source joint) at the ends of the matched parts, each target joint once.
    pub mapped: Vec<(usize, usize)>,
}

/// The limb roots whose parent joint may be a link (clavicle, hip joint).
const LIMBS: [BodyPart; 4] = [
    BodyPart::LeftUpperArm,
    BodyPart::RightUpperArm,
    BodyPart::LeftThigh,
    BodyPart::RightThigh,
];

/// The body axis that fixes a bone's twist at rest (rules in the module docs).
#[derive(Clone, Copy)]
enum RefAxis {
    Forward,
    Left,
}

impl RefAxis {
    fn of(self, rig: &RigView) -> Vector3<f64> {
        match self {
            RefAxis::Forward => rig.forward,
            RefAxis::Left => rig.left,
        }
    }
}

impl Plan {
    /// Matches the target's joints to the source's (rules in the module docs).
    pub fn new(src: &RigView, tgt: &RigView) -> Plan {
        let mut plan = Plan {
            drivers: vec![Driver::Rest; tgt.skeleton.joints.len()],
            segments: Vec::new(),
            fixes: Vec::new(),
            parts: Vec::new(),
            mapped: Vec::new(),
        };
        // the pelvis is no chain (its ends are the two hips): it is driven below
        for part in BodyPart::ALL.into_iter().filter(|&p| p != BodyPart::Pelvis) {
            let matched = plan.part(src, tgt, part);
            plan.parts.push(PartMatch { part, matched });
        }
        plan.pelvis(src, tgt);
        for limb in LIMBS {
            plan.link(src, tgt, limb);
        }
        plan
    }

    /// Drives the chain of `part` (rules in the module docs).
    fn part(
        &mut self,
        src: &RigView,
        tgt: &RigView,
        part: BodyPart,
    ) -> Result<MatchedChains, String> {
        let axis = if matches!(part, BodyPart::LeftFoot | BodyPart::RightFoot) {
            RefAxis::Left
        } else {
            RefAxis::Forward
        };
        let (sb, tb) = match (src.bone(part), tgt.bone(part)) {
            (Some(s), Some(t)) => (s, t),
            (None, _) => return Err(format!("not found in {}", src.name)),
            (_, None) => return Err(format!("not found in {}", tgt.name)),
        };
        let point = |rig: &RigView| format!("a single point in {}", rig.name);
        let sc = src.chain(&sb).ok_or_else(|| point(src))?;
        let tc = tgt.chain(&tb).ok_or_else(|| point(tgt))?;
        let (m_s, m_t) = (sc.len() - 1, tc.len() - 1);
        let whole = segment(src, tgt, (sc[0], sc[m_s]), (tc[0], tc[m_t]), axis);
        let joint_by_joint = m_s == m_t;
        let free = tc[..m_t]
            .iter()
            .all(|&j| matches!(self.drivers[j], Driver::Rest));
        if joint_by_joint {
            // a bone of no length (or along the axis) turns as its source joint, aligned
            // like the whole part
            let align = whole.as_ref().map_or(Matrix3::identity(), |s| s.align);
            for i in 0..m_t {
                let driver = match segment(src, tgt, (sc[i], sc[i + 1]), (tc[i], tc[i + 1]), axis) {
                    Some(s) => {
                        self.segments.push(s);
                        Driver::Segment(self.segments.len() - 1)
                    }
                    None => Driver::Aligned {
                        source: sc[i],
                        align,
                    },
                };
                self.drive(tc[i], driver);
            }
            if m_t > 1 && free {
                self.fixes.push(ChainFix {
                    joints: tc.clone(),
                    src: (sc[0], sc[m_s]),
                });
            }
        } else {
            let why = || "its start and end meet or line up with the body's axis".to_string();
            self.segments.push(whole.ok_or_else(why)?);
            let index = self.segments.len() - 1;
            for &j in &tc[..m_t] {
                self.drive(j, Driver::Segment(index));
            }
        }
        for pair in [(tb.start, sb.start), (tb.end, sb.end)] {
            if !self.mapped.iter().any(|&(t, _)| t == pair.0) {
                self.mapped.push(pair);
            }
        }
        let names = |rig: &RigView, chain: &[usize]| {
            let joints = &rig.skeleton.joints;
            chain.iter().map(|&j| joints[j].name.clone()).collect()
        };
        Ok(MatchedChains {
            source: names(src, &sc),
            target: names(tgt, &tc),
            joint_by_joint,
        })
    }

    /// Drives target joint `j` by `driver` unless something drives it already.
    fn drive(&mut self, j: usize, driver: Driver) {
        if matches!(self.drivers[j], Driver::Rest) {
            self.drivers[j] = driver;
        }
    }

    /// Drives the target's legs fork by the source's, aligned by the hip lines.
    fn pelvis(&mut self, src: &RigView, tgt: &RigView) {
        let hip_line = |rig: &RigView| rig.rest[rig.hips[1]] - rig.rest[rig.hips[0]];
        let up = Vector3::z();
        if let (Some(fs), Some(ft)) = (frame(&hip_line(src), &up), frame(&hip_line(tgt), &up)) {
            let align = fs * ft.transpose();
            for (t, s) in [(tgt.hips_fork(), src.hips_fork()), (0, 0)] {
                if matches!(self.drivers[t], Driver::Rest) {
                    self.drivers[t] = Driver::Aligned { source: s, align };
                }
            }
        }
        for k in 0..2 {
            if !self.mapped.iter().any(|&(t, _)| t == tgt.hips[k]) {
                self.mapped.push((tgt.hips[k], src.hips[k]));
            }
        }
    }

    /// Drives the parent of a limb's root in the target, when nothing else does, by the
    /// source's bone from the parent of its limb root to the root.
    fn link(&mut self, src: &RigView, tgt: &RigView, limb: BodyPart) {
        let (Some(sb), Some(tb)) = (src.bone(limb), tgt.bone(limb)) else {
            return;
        };
        let parent = |rig: &RigView, j: usize| rig.skeleton.joints[j].parent;
        let (Some(cs), Some(ct)) = (parent(src, sb.start), parent(tgt, tb.start)) else {
            return;
        };
        if ct == 0 || !matches!(self.drivers[ct], Driver::Rest) {
            return;
        }
        if let Some(s) = segment(src, tgt, (cs, sb.start), (ct, tb.start), RefAxis::Forward) {
            self.segments.push(s);
            self.drive(ct, Driver::Segment(self.segments.len() - 1));
        }
    }
}

/// The segment of source bone `s` driving target bone `t`; `None` when either has no length
/// or lies along the reference axis at rest.
fn segment(
    src: &RigView,
    tgt: &RigView,
    s: (usize, usize),
    t: (usize, usize),
    axis: RefAxis,
) -> Option<Segment> {
    let src_ref = axis.of(src);
    let fs = frame(&(src.rest[s.1] - src.rest[s.0]), &src_ref)?;
    let ft = frame(&(tgt.rest[t.1] - tgt.rest[t.0]), &axis.of(tgt))?;
    Some(Segment {
        src: s,
        twist: s.0,
        src_ref,
        target_rest_t: ft.transpose(),
        align: fs * ft.transpose(),
    })
}
