//! The viewer's interaction state machine: controller input per frame in, model transform
//! and what is shown out. Pure: no OpenXR here, so every gesture is unit-tested.
//!
//! Coordinates: stage space converted to the library's convention (metres, +Z up; the user
//! starts looking along +Y), see [`crate::convert`].
//!
//! Gestures:
//! - grab (squeeze, or select on the simple controller) with one hand: the sculpture follows
//!   the hand rigidly, `M = H * H0⁻¹ * M0`;
//! - grab with both hands: scale by the change of the distance between the hands and turn
//!   about the vertical by the change of their heading, about the midpoint between them;
//! - thumbstick right / left (either hand): next / previous key timing, cycling through
//!   "all keys";
//! - toggle button (A on the right hand): show or hide the selected part group;
//! - next-group button (B on the right hand): select the next part group;
//! - switch-set button (X on the left hand): reference set, compared set, both overlaid;
//! - panel button (Y on the left hand): show or hide the panel.

use nalgebra::{Isometry3, Point3, Similarity3, Translation3, UnitQuaternion, Vector2, Vector3};

use crate::scene::{ComparisonSet, ScenePart, ViewerScene};
use mosculp::mesh::Aabb;

/// Thumbstick deflection that steps a key timing (the stick must come back below
/// [`STICK_RELEASE`] before the next step).
pub const STICK_STEP: f64 = 0.7;
/// Deflection below which the thumbstick counts as centred again.
pub const STICK_RELEASE: f64 = 0.3;
/// Smallest and largest overall scale two hands can give (relative to life size).
pub const SCALE_RANGE: (f64, f64) = (0.01, 20.0);

/// How big the sculpture first appears.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ScaleMode {
    /// On a virtual table in front of the user.
    Tabletop {
        /// Largest side of the scaled sculpture, metres. Default 0.5.
        size_m: f64,
        /// Table height above the stage floor, metres. Default 0.8.
        height_m: f64,
        /// Distance in front of the stage origin, metres. Default 0.6.
        distance_m: f64,
    },
    /// Life size, standing on the floor.
    LifeSize {
        /// Distance in front of the stage origin, metres. Default 1.5.
        distance_m: f64,
    },
}

impl ScaleMode {
    /// Tabletop with the defaults.
    pub const TABLETOP: ScaleMode = ScaleMode::Tabletop {
        size_m: 0.5,
        height_m: 0.8,
        distance_m: 0.6,
    };
    /// Life size with the defaults.
    pub const LIFE_SIZE: ScaleMode = ScaleMode::LifeSize { distance_m: 1.5 };

    /// The model transform that places a scene with these bounds (metres): its footprint
    /// centre at the base on the table (or floor), in front of the user.
    pub fn place(&self, bounds: &Aabb) -> Similarity3<f64> {
        // `x / 2.0` and `x * 0.5` round alike: the centre is the footprint's centre exactly.
        let centre = bounds.center();
        let anchor = Vector3::new(centre.x, centre.y, bounds.min.z);
        let (scale, target) = match *self {
            ScaleMode::Tabletop {
                size_m,
                height_m,
                distance_m,
            } => {
                let extent = bounds.size().max().max(1e-9);
                (size_m / extent, Vector3::new(0.0, distance_m, height_m))
            }
            ScaleMode::LifeSize { distance_m } => (1.0, Vector3::new(0.0, distance_m, 0.0)),
        };
        Similarity3::from_parts(
            Translation3::from(target - anchor * scale),
            UnitQuaternion::identity(),
            scale,
        )
    }
}

/// One hand's input for a frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HandInput {
    /// Grip pose in stage space (Z-up), when tracked.
    pub pose: Option<Isometry3<f64>>,
    /// Grab held.
    pub grab: bool,
    /// Thumbstick, x right and y up, each in `[-1, 1]`.
    pub thumbstick: Vector2<f64>,
}

/// All input for a frame; buttons are their current state (the viewer finds the presses).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameInput {
    /// Left hand (0) and right hand (1).
    pub hands: [HandInput; 2],
    /// Show or hide the selected group.
    pub toggle_group: bool,
    /// Select the next group.
    pub next_group: bool,
    /// Switch between the sets of a comparison.
    pub switch_set: bool,
    /// Show or hide the panel.
    pub toggle_panel: bool,
}

/// Which sets of a comparison are shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ComparisonView {
    /// Both sets, overlaid (the default).
    Overlay,
    /// The reference set only.
    Reference,
    /// The compared set only.
    Compared,
}

/// Something the user did, for the run report and the panel.
#[derive(Clone, Debug, PartialEq)]
pub enum ViewerEvent {
    /// One hand took hold (0 left, 1 right).
    GrabStarted(usize),
    /// Both hands took hold.
    TwoHandStarted,
    /// No hand holds any more.
    Released,
    /// A group was shown (`true`) or hidden.
    GroupToggled(usize, bool),
    /// A group was selected.
    GroupSelected(usize),
    /// A key timing (or all, `None`) was selected.
    KeySelected(Option<usize>),
    /// The comparison view changed.
    SetShown(ComparisonView),
    /// The panel was shown or hidden.
    PanelShown(bool),
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Grab {
    None,
    One {
        hand: usize,
        /// `H0⁻¹ * M0`.
        offset: Similarity3<f64>,
    },
    Two {
        model: Similarity3<f64>,
        mid: Point3<f64>,
        distance: f64,
        heading: f64,
    },
}

/// The viewer's state.
#[derive(Clone, Debug)]
pub struct Viewer {
    /// Stage-from-model transform (metres, Z-up).
    pub model: Similarity3<f64>,
    /// Per part group, shown or not.
    pub group_visible: Vec<bool>,
    /// The group the toggle button acts on.
    pub selected_group: usize,
    /// The key timing shown (position in the scene's key list), or all.
    pub key: Option<usize>,
    /// Comparison sets shown.
    pub comparison: ComparisonView,
    /// Whether the panel is shown.
    pub panel_visible: bool,
    /// What happened so far, in order, with the frame number.
    pub events: Vec<(u64, ViewerEvent)>,
    key_count: usize,
    has_comparison: bool,
    grab: Grab,
    previous: FrameInput,
    stick_armed: [bool; 2],
    frame: u64,
}

impl Viewer {
    /// A viewer for `scene`, placed by `mode`; everything shown, all keys, overlay.
    pub fn new(scene: &ViewerScene, mode: ScaleMode) -> Viewer {
        Viewer {
            model: mode.place(&scene.bounds),
            group_visible: vec![true; scene.groups.len()],
            selected_group: 0,
            key: None,
            comparison: ComparisonView::Overlay,
            panel_visible: true,
            events: Vec::new(),
            key_count: scene.keys.len(),
            has_comparison: scene.has_comparison,
            grab: Grab::None,
            previous: FrameInput::default(),
            stick_armed: [true; 2],
            frame: 0,
        }
    }

    /// Frames seen so far.
    pub fn frame(&self) -> u64 {
        self.frame
    }

    /// Whether any hand holds the sculpture.
    pub fn grabbing(&self) -> bool {
        self.grab != Grab::None
    }

    /// Advances one frame.
    pub fn update(&mut self, input: &FrameInput) {
        self.update_grab(input);
        let prev = self.previous;
        let pressed = |now: bool, before: bool| now && !before;
        let n = self.group_visible.len();
        if pressed(input.next_group, prev.next_group) && n > 0 {
            self.selected_group = (self.selected_group + 1) % n;
            self.log(ViewerEvent::GroupSelected(self.selected_group));
        }
        if pressed(input.toggle_group, prev.toggle_group) && n > 0 {
            let g = self.selected_group;
            self.group_visible[g] = !self.group_visible[g];
            self.log(ViewerEvent::GroupToggled(g, self.group_visible[g]));
        }
        if pressed(input.switch_set, prev.switch_set) && self.has_comparison {
            self.comparison = match self.comparison {
                ComparisonView::Overlay => ComparisonView::Reference,
                ComparisonView::Reference => ComparisonView::Compared,
                ComparisonView::Compared => ComparisonView::Overlay,
            };
            self.log(ViewerEvent::SetShown(self.comparison));
        }
        if pressed(input.toggle_panel, prev.toggle_panel) {
            self.panel_visible = !self.panel_visible;
            self.log(ViewerEvent::PanelShown(self.panel_visible));
        }
        for h in 0..2 {
            let x = input.hands[h].thumbstick.x;
            if x.abs() < STICK_RELEASE {
                self.stick_armed[h] = true;
            } else if self.stick_armed[h] && x.abs() >= STICK_STEP && self.key_count > 0 {
                self.stick_armed[h] = false;
                self.step_key(x > 0.0);
            }
        }
        self.previous = *input;
        self.frame += 1;
    }

    fn log(&mut self, e: ViewerEvent) {
        self.events.push((self.frame, e));
    }

    fn step_key(&mut self, forward: bool) {
        let n = self.key_count;
        self.key = match (self.key, forward) {
            (None, true) => Some(0),
            (None, false) => Some(n - 1),
            (Some(k), true) if k + 1 < n => Some(k + 1),
            (Some(k), false) if k > 0 => Some(k - 1),
            _ => None,
        };
        self.log(ViewerEvent::KeySelected(self.key));
    }

    fn update_grab(&mut self, input: &FrameInput) {
        let holding: Vec<usize> = (0..2)
            .filter(|&h| input.hands[h].grab && input.hands[h].pose.is_some())
            .collect();
        let pose = |h: usize| input.hands[h].pose.unwrap_or_else(Isometry3::identity);
        match (holding.as_slice(), self.grab) {
            ([], Grab::None) => {}
            ([], _) => {
                self.grab = Grab::None;
                self.log(ViewerEvent::Released);
            }
            (&[h], Grab::One { hand, offset }) if hand == h => {
                self.model = pose(h) * offset;
            }
            (&[h], _) => {
                self.grab = Grab::One {
                    hand: h,
                    offset: pose(h).inverse() * self.model,
                };
                self.log(ViewerEvent::GrabStarted(h));
            }
            (
                _,
                Grab::Two {
                    model,
                    mid,
                    distance,
                    heading,
                },
            ) => {
                let (m, d, a) = two_hand_frame(&pose(0), &pose(1));
                let total = model.scaling() * d / distance;
                let s = total.clamp(SCALE_RANGE.0, SCALE_RANGE.1) / model.scaling();
                let turn = Similarity3::from_parts(
                    Translation3::from(m.coords),
                    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), a - heading),
                    s,
                );
                let back = Similarity3::from_parts(
                    Translation3::from(-mid.coords),
                    UnitQuaternion::identity(),
                    1.0,
                );
                self.model = turn * back * model;
            }
            (_, _) => {
                let (mid, distance, heading) = two_hand_frame(&pose(0), &pose(1));
                self.grab = Grab::Two {
                    model: self.model,
                    mid,
                    distance,
                    heading,
                };
                self.log(ViewerEvent::TwoHandStarted);
            }
        }
    }

    /// Whether `part` is shown now.
    pub fn part_visible(&self, scene: &ViewerScene, part: &ScenePart) -> bool {
        let group = self.group_visible.get(part.group).copied().unwrap_or(true);
        let key = match (self.key, part.key) {
            (Some(k), Some(pk)) => scene.keys.get(k).is_some_and(|t| t.index == pk),
            _ => true,
        };
        let set = match self.comparison {
            ComparisonView::Overlay => true,
            ComparisonView::Reference => part.set == ComparisonSet::Reference,
            ComparisonView::Compared => part.set == ComparisonSet::Compared,
        };
        group && key && set
    }

    /// Indices of the parts shown now.
    pub fn visible_parts(&self, scene: &ViewerScene) -> Vec<usize> {
        (0..scene.parts.len())
            .filter(|&i| self.part_visible(scene, &scene.parts[i]))
            .collect()
    }
}

/// Midpoint, distance (at least 1 cm) and horizontal heading (radians) of two hands.
fn two_hand_frame(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (Point3<f64>, f64, f64) {
    let pa = Point3::from(a.translation.vector);
    let pb = Point3::from(b.translation.vector);
    let d = pb - pa;
    (
        nalgebra::center(&pa, &pb),
        d.norm().max(0.01),
        d.y.atan2(d.x),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::group_scene;
    use mosculp::mesh::{Mesh, Part, Scene};

    fn cube(name: &str, z: f64) -> Part {
        let p = |x: f64, y: f64, zz: f64| Point3::new(x, y, z + zz);
        Part::new(
            name,
            Mesh::new(
                vec![p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0), p(0.0, 1.0, 1.0)],
                vec![[0, 1, 2]],
            ),
            [1.0; 4],
        )
    }

    fn scene() -> ViewerScene {
        group_scene(
            Scene {
                parts: vec![
                    cube("volume right hand", 0.0),
                    cube("key 1 primary take 1", 0.0),
                    cube("key 2 primary take 1", 0.0),
                    cube("compared key 1 primary take 1", 0.0),
                ],
            },
            "test".into(),
        )
        .unwrap()
    }

    fn hand(x: f64, y: f64, z: f64, yaw: f64, grab: bool) -> HandInput {
        HandInput {
            pose: Some(Isometry3::from_parts(
                Translation3::new(x, y, z),
                UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
            )),
            grab,
            thumbstick: Vector2::zeros(),
        }
    }

    /// A tabletop viewer of [`scene`], its starting model transform and no input.
    fn tabletop() -> (Viewer, Similarity3<f64>, FrameInput) {
        let v = Viewer::new(&scene(), ScaleMode::TABLETOP);
        let m0 = v.model;
        (v, m0, FrameInput::default())
    }

    fn close(a: &Similarity3<f64>, b: &Similarity3<f64>) -> bool {
        (a.to_homogeneous() - b.to_homogeneous()).abs().max() < 1e-9
    }

    #[test]
    fn tabletop_places_the_base_on_the_table() {
        let m = ScaleMode::TABLETOP.place(&Aabb::new(
            Point3::new(-1.0, -1.0, 0.0),
            Point3::new(1.0, 1.0, 2.0),
        ));
        assert!((m.scaling() - 0.25).abs() < 1e-12);
        let base = m * Point3::new(0.0, 0.0, 0.0);
        assert!((base - Point3::new(0.0, 0.6, 0.8)).norm() < 1e-12);
        let life = ScaleMode::LIFE_SIZE.place(&Aabb::new(
            Point3::new(0.0, 0.0, 0.5),
            Point3::new(2.0, 2.0, 1.0),
        ));
        assert_eq!(life.scaling(), 1.0);
        assert!((life * Point3::new(1.0, 1.0, 0.5) - Point3::new(0.0, 1.5, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn one_hand_grab_moves_the_sculpture_with_the_hand() {
        let (mut v, m0, mut input) = tabletop();
        input.hands[1] = hand(0.2, 0.5, 1.0, 0.0, false);
        v.update(&input);
        assert!(close(&v.model, &m0), "no grab, no motion");
        input.hands[1].grab = true;
        v.update(&input);
        assert!(v.grabbing());
        // Move 10 cm right and turn 90 degrees about the vertical through the hand.
        input.hands[1] = hand(0.3, 0.5, 1.0, std::f64::consts::FRAC_PI_2, true);
        v.update(&input);
        let expected = Isometry3::from_parts(
            Translation3::new(0.3, 0.5, 1.0),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2),
        ) * Isometry3::translation(-0.2, -0.5, -1.0)
            * m0;
        assert!(close(&v.model, &expected));
        // Release, then move the hand: the sculpture stays.
        input.hands[1].grab = false;
        v.update(&input);
        input.hands[1] = hand(0.0, 0.0, 0.0, 0.0, false);
        v.update(&input);
        assert!(close(&v.model, &expected));
        assert_eq!(
            v.events.iter().map(|e| e.1.clone()).collect::<Vec<_>>(),
            [ViewerEvent::GrabStarted(1), ViewerEvent::Released]
        );
    }

    #[test]
    fn two_hands_scale_about_their_midpoint() {
        let (mut v, m0, mut input) = tabletop();
        input.hands[0] = hand(-0.1, 0.6, 1.0, 0.0, true);
        input.hands[1] = hand(0.1, 0.6, 1.0, 0.0, true);
        v.update(&input);
        assert!(close(&v.model, &m0));
        input.hands[0] = hand(-0.2, 0.6, 1.0, 0.0, true);
        input.hands[1] = hand(0.2, 0.6, 1.0, 0.0, true);
        v.update(&input);
        assert!((v.model.scaling() - 2.0 * m0.scaling()).abs() < 1e-12);
        // The midpoint is a fixed point.
        let mid = Point3::new(0.0, 0.6, 1.0);
        let local = m0.inverse() * mid;
        assert!((v.model * local - mid).norm() < 1e-12);
    }

    #[test]
    fn toggling_hides_a_group_and_keys_step() {
        let s = scene();
        let mut v = Viewer::new(&s, ScaleMode::TABLETOP);
        assert_eq!(v.visible_parts(&s), [0, 1, 2, 3]);
        let mut input = FrameInput {
            toggle_group: true,
            ..Default::default()
        };
        v.update(&input);
        v.update(&input); // held: one press only
        assert_eq!(v.visible_parts(&s), [1, 2, 3]);
        input.toggle_group = false;
        input.hands[1].thumbstick.x = 0.9;
        v.update(&input);
        v.update(&input); // held: one step only
        assert_eq!(v.key, Some(0));
        assert_eq!(v.visible_parts(&s), [1, 3]);
        input.hands[1].thumbstick.x = 0.0;
        v.update(&input);
        input.switch_set = true;
        v.update(&input);
        assert_eq!(v.comparison, ComparisonView::Reference);
        assert_eq!(v.visible_parts(&s), [1]);
        input.switch_set = false;
        input.next_group = true;
        v.update(&input);
        assert_eq!(v.selected_group, 1);
    }
}
