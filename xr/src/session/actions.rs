//! The viewer's actions (grab, hand pose, key stepping, group and set toggles, panel) and
//! their suggested bindings for the Khronos simple controller, Oculus Touch and Valve Index.

use openxr as xr;

use crate::error::{Call, XrError};

/// Interaction profiles with suggested bindings.
pub const PROFILES: [&str; 3] = [
    "/interaction_profiles/khr/simple_controller",
    "/interaction_profiles/oculus/touch_controller",
    "/interaction_profiles/valve/index_controller",
];

/// The viewer's actions.
pub(super) struct Actions {
    pub(super) set: xr::ActionSet,
    pub(super) hands: [xr::Path; 2],
    pub(super) grab: xr::Action<bool>,
    pub(super) pose: xr::Action<xr::Posef>,
    pub(super) stick: xr::Action<xr::Vector2f>,
    pub(super) toggle: xr::Action<bool>,
    pub(super) next_group: xr::Action<bool>,
    pub(super) switch_set: xr::Action<bool>,
    pub(super) panel: xr::Action<bool>,
}

/// An action of `set` for the `subactions` (hands; none: either).
fn action<T: xr::ActionTy>(
    set: &xr::ActionSet,
    name: &str,
    label: &str,
    subactions: &[xr::Path],
) -> Result<xr::Action<T>, XrError> {
    set.create_action(name, label, subactions)
        .call("xrCreateAction")
}

impl Actions {
    /// The viewer's action set and actions, with their bindings suggested.
    pub(super) fn new(instance: &xr::Instance) -> Result<Actions, XrError> {
        let set = instance
            .create_action_set("viewer", "Sculpture viewer", 0)
            .call("xrCreateActionSet")?;
        let hands = [
            instance
                .string_to_path("/user/hand/left")
                .call("xrStringToPath")?,
            instance
                .string_to_path("/user/hand/right")
                .call("xrStringToPath")?,
        ];
        let button = |name: &str, label: &str| action::<bool>(&set, name, label, &[]);
        let a = Actions {
            grab: action(&set, "grab", "Grab the sculpture", &hands)?,
            pose: action(&set, "hand_pose", "Hand pose", &hands)?,
            stick: action(&set, "step_keys", "Step through key timings", &hands)?,
            toggle: button("toggle_group", "Show or hide the part group")?,
            next_group: button("next_group", "Select the next part group")?,
            switch_set: button("switch_set", "Switch comparison sets")?,
            panel: button("toggle_panel", "Show or hide the panel")?,
            hands,
            set,
        };
        a.suggest(instance)?;
        Ok(a)
    }

    /// Suggests bindings for every one of [`PROFILES`].
    fn suggest(&self, instance: &xr::Instance) -> Result<(), XrError> {
        let p = |s: &str| instance.string_to_path(s).call("xrStringToPath");
        let both = |suffix: &str| -> Result<[xr::Path; 2], XrError> {
            Ok([
                p(&format!("/user/hand/left/input/{suffix}"))?,
                p(&format!("/user/hand/right/input/{suffix}"))?,
            ])
        };
        for profile in PROFILES {
            let mut b: Vec<xr::Binding> = Vec::new();
            let pose = both("grip/pose")?;
            let (grab, stick, buttons) = match profile {
                "/interaction_profiles/khr/simple_controller" => (
                    both("select/click")?,
                    None,
                    // toggle, next group, switch set, panel
                    [
                        None,
                        Some(p("/user/hand/right/input/menu/click")?),
                        Some(p("/user/hand/left/input/menu/click")?),
                        None,
                    ],
                ),
                _ => {
                    // Oculus Touch has X and Y on the left controller, Valve Index A and B.
                    let (first, second) = if profile == PROFILES[1] {
                        ("x", "y")
                    } else {
                        ("a", "b")
                    };
                    (
                        both("squeeze/value")?,
                        Some(both("thumbstick")?),
                        [
                            Some(p("/user/hand/right/input/a/click")?),
                            Some(p("/user/hand/right/input/b/click")?),
                            Some(p(&format!("/user/hand/left/input/{first}/click"))?),
                            Some(p(&format!("/user/hand/left/input/{second}/click"))?),
                        ],
                    )
                }
            };
            for h in 0..2 {
                b.push(xr::Binding::new(&self.pose, pose[h]));
                b.push(xr::Binding::new(&self.grab, grab[h]));
                if let Some(s) = stick {
                    b.push(xr::Binding::new(&self.stick, s[h]));
                }
            }
            let [toggle, next, switch, panel] = buttons;
            for (action, path) in [
                (&self.toggle, toggle),
                (&self.next_group, next),
                (&self.switch_set, switch),
                (&self.panel, panel),
            ] {
                if let Some(path) = path {
                    b.push(xr::Binding::new(action, path));
                }
            }
            instance
                .suggest_interaction_profile_bindings(p(profile)?, &b)
                .call("xrSuggestInteractionProfileBindings")?;
        }
        Ok(())
    }
}
