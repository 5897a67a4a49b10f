//! Action states from the script's values of the synced frame.

use std::collections::HashMap;

use openxr_sys as sys;
use sys::Handle;

use crate::state::{with_rt, Rt};

/// `(current values, previous values, active)` of an action's bound inputs.
pub(crate) type BoundValues = (Vec<Vec<f32>>, Vec<Vec<f32>>, bool);

/// The [`BoundValues`] of an action.
pub(crate) fn action_values(
    rt: &Rt,
    session: sys::Session,
    info: &sys::ActionStateGetInfo,
    ty: sys::ActionType,
) -> Result<BoundValues, sys::Result> {
    let s = rt
        .sessions
        .get(&session.into_raw())
        .ok_or(sys::Result::ERROR_HANDLE_INVALID)?;
    let a = rt
        .actions
        .get(&info.action.into_raw())
        .ok_or(sys::Result::ERROR_HANDLE_INVALID)?;
    if !s.attached.contains(&a.set) {
        return Err(sys::Result::ERROR_ACTIONSET_NOT_ATTACHED);
    }
    if a.ty != ty {
        return Err(sys::Result::ERROR_ACTION_TYPE_MISMATCH);
    }
    let sub = info.subaction_path.into_raw();
    if sub != 0 && !a.subactions.contains(&sub) {
        return Err(sys::Result::ERROR_PATH_UNSUPPORTED);
    }
    let bound = rt.bound(info.action.into_raw(), sub);
    let active = s.focused_sync && !bound.is_empty();
    let get = |snap: &HashMap<String, Vec<f32>>| -> Vec<Vec<f32>> {
        bound
            .iter()
            .filter_map(|b| Rt::lookup(snap, b).cloned())
            .collect()
    };
    Ok((get(&s.synced), get(&s.previous), active))
}

pub(crate) fn pressed(values: &[Vec<f32>]) -> bool {
    values.iter().any(|v| v.first().is_some_and(|&x| x > 0.5))
}

pub(crate) fn largest(values: &[Vec<f32>]) -> f32 {
    values
        .iter()
        .filter_map(|v| v.first().copied())
        .fold(0.0, f32::max)
}

pub(crate) fn stick(values: &[Vec<f32>]) -> [f32; 2] {
    values
        .iter()
        .find(|v| v.len() >= 2)
        .map_or([0.0; 2], |v| [v[0], v[1]])
}

/// An action state structure the application reads (`XrActionState*`), filled in from the
/// values bound to its action.
pub(crate) trait ActionState {
    /// The action type the structure is for.
    const TYPE: sys::ActionType;
    /// Fills the structure in from `values` at `now` (nanoseconds of the fake clock).
    fn fill(&mut self, values: BoundValues, now: i64);
}

/// [`ActionState`] for a structure with a current value: `$value` of the bound values
/// while active (else `$idle`), made an OpenXR value by `$to_sys`.
macro_rules! value_state {
    ($state:ty, $type:ident, $value:expr, $idle:expr, $to_sys:expr) => {
        impl ActionState for $state {
            const TYPE: sys::ActionType = sys::ActionType::$type;

            fn fill(&mut self, (cur, prev, active): BoundValues, now: i64) {
                let c = if active { $value(&cur) } else { $idle };
                self.current_state = $to_sys(c);
                self.changed_since_last_sync = (active && c != $value(&prev)).into();
                self.last_change_time = sys::Time::from_nanos(now);
                self.is_active = active.into();
            }
        }
    };
}

value_state!(
    sys::ActionStateBoolean,
    BOOLEAN_INPUT,
    pressed,
    false,
    sys::Bool32::from
);
value_state!(sys::ActionStateFloat, FLOAT_INPUT, largest, 0.0, |c: f32| c);
value_state!(
    sys::ActionStateVector2f,
    VECTOR2F_INPUT,
    stick,
    [0.0; 2],
    |c: [f32; 2]| sys::Vector2f { x: c[0], y: c[1] }
);

impl ActionState for sys::ActionStatePose {
    const TYPE: sys::ActionType = sys::ActionType::POSE_INPUT;

    fn fill(&mut self, (cur, _, active): BoundValues, _now: i64) {
        self.is_active = (active && cur.iter().any(|v| v.len() >= 7)).into();
    }
}

/// `xrGetActionStateBoolean`, `...Float`, `...Vector2f` and `...Pose`: the state of
/// `info`'s action in `session`, as of the last `xrSyncActions`.
pub(crate) unsafe extern "system" fn action_state<S: ActionState>(
    session: sys::Session,
    info: *const sys::ActionStateGetInfo,
    out: *mut S,
) -> sys::Result {
    with_rt(|rt| match action_values(rt, session, &*info, S::TYPE) {
        Ok(values) => {
            (*out).fill(values, rt.now(session.into_raw()));
            sys::Result::SUCCESS
        }
        Err(e) => e,
    })
}
