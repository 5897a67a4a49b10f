//! Action sets, actions, suggested bindings, attaching, the current interaction profile and
//! syncing.

use std::ffi::c_char;

use openxr_sys as sys;
use sys::Handle;

use crate::ffi::{cstr, entry_points, fill};
use crate::state::{with_rt, ActionSt, Event};

entry_points! {
    fn create_action_set(_instance: sys::Instance, info: *const sys::ActionSetCreateInfo,
        out: *mut sys::ActionSet) {
        let name = cstr((*info).action_set_name.as_ptr());
        with_rt(|rt| {
            let h = rt.handle();
            rt.action_sets.insert(h, name);
            *out = sys::ActionSet::from_raw(h);
            sys::Result::SUCCESS
        })
    }

    fn destroy_action_set(set: sys::ActionSet) {
        with_rt(|rt| {
            let h = set.into_raw();
            rt.action_sets.remove(&h);
            rt.actions.retain(|_, a| a.set != h);
            sys::Result::SUCCESS
        })
    }

    fn create_action(set: sys::ActionSet, info: *const sys::ActionCreateInfo,
        out: *mut sys::Action) {
        let info = &*info;
        let subactions = (0..info.count_subaction_paths as usize)
            .map(|i| (*info.subaction_paths.add(i)).into_raw())
            .collect();
        with_rt(|rt| {
            let h = rt.handle();
            rt.actions.insert(
                h,
                ActionSt {
                    set: set.into_raw(),
                    ty: info.action_type,
                    subactions,
                },
            );
            *out = sys::Action::from_raw(h);
            sys::Result::SUCCESS
        })
    }

    fn destroy_action(action: sys::Action) {
        with_rt(|rt| {
            rt.actions.remove(&action.into_raw());
            sys::Result::SUCCESS
        })
    }

    fn suggest_bindings(_instance: sys::Instance,
        info: *const sys::InteractionProfileSuggestedBinding) {
        let info = &*info;
        with_rt(|rt| {
            if rt.sessions.values().any(|s| !s.attached.is_empty()) {
                return sys::Result::ERROR_ACTIONSETS_ALREADY_ATTACHED;
            }
            let Some(profile) = rt
                .path_str(info.interaction_profile.into_raw())
                .map(str::to_owned)
            else {
                return sys::Result::ERROR_PATH_INVALID;
            };
            let mut list = Vec::new();
            for i in 0..info.count_suggested_bindings as usize {
                let b = *info.suggested_bindings.add(i);
                let Some(p) = rt.path_str(b.binding.into_raw()) else {
                    return sys::Result::ERROR_PATH_INVALID;
                };
                list.push((b.action.into_raw(), p.to_owned()));
            }
            rt.bindings.insert(profile, list);
            sys::Result::SUCCESS
        })
    }

    fn attach_action_sets(session: sys::Session, info: *const sys::SessionActionSetsAttachInfo) {
        let info = &*info;
        let sets: Vec<u64> = (0..info.count_action_sets as usize)
            .map(|i| (*info.action_sets.add(i)).into_raw())
            .collect();
        with_rt(|rt| {
            let has_profile = rt.bindings.contains_key(&rt.script.profile);
            let Some(s) = rt.sessions.get_mut(&session.into_raw()) else {
                return sys::Result::ERROR_HANDLE_INVALID;
            };
            if !s.attached.is_empty() {
                return sys::Result::ERROR_ACTIONSETS_ALREADY_ATTACHED;
            }
            s.attached = sets;
            if has_profile {
                rt.events
                    .push_back(Event::ProfileChanged(session.into_raw()));
            }
            sys::Result::SUCCESS
        })
    }

    fn current_profile(session: sys::Session, _user: sys::Path,
        out: *mut sys::InteractionProfileState) {
        with_rt(|rt| {
            let attached = rt
                .sessions
                .get(&session.into_raw())
                .is_some_and(|s| !s.attached.is_empty());
            if !attached {
                return sys::Result::ERROR_ACTIONSET_NOT_ATTACHED;
            }
            let profile = rt.script.profile.clone();
            let p = if rt.bindings.contains_key(&profile) {
                rt.path(&profile)
            } else {
                0
            };
            (*out).interaction_profile = sys::Path::from_raw(p);
            sys::Result::SUCCESS
        })
    }

    fn sync_actions(session: sys::Session, _info: *const sys::ActionsSyncInfo) {
        with_rt(|rt| {
            let focused = rt.state(session.into_raw()) == sys::SessionState::FOCUSED;
            let script = rt.script.clone();
            let Some(s) = rt.sessions.get_mut(&session.into_raw()) else {
                return sys::Result::ERROR_HANDLE_INVALID;
            };
            if s.attached.is_empty() {
                return sys::Result::ERROR_ACTIONSET_NOT_ATTACHED;
            }
            s.previous = std::mem::take(&mut s.synced);
            s.focused_sync = focused;
            if !focused {
                return sys::Result::SESSION_NOT_FOCUSED;
            }
            s.synced = script.at(s.frames_waited.saturating_sub(1));
            sys::Result::SUCCESS
        })
    }

    fn bound_sources(_session: sys::Session, info: *const sys::BoundSourcesForActionEnumerateInfo,
        cap: u32, count: *mut u32, out: *mut sys::Path) {
        let paths: Vec<sys::Path> = with_rt(|rt| {
            let bound = rt.bound((*info).action.into_raw(), 0);
            bound
                .iter()
                .map(|b| sys::Path::from_raw(rt.path(b)))
                .collect()
        });
        fill(cap, count, out, &paths)
    }

    fn localized_name(_session: sys::Session, info: *const sys::InputSourceLocalizedNameGetInfo,
        cap: u32, count: *mut u32, buffer: *mut c_char) {
        let Some(s) = with_rt(|rt| {
            rt.path_str((*info).source_path.into_raw())
                .map(str::to_owned)
        }) else {
            return sys::Result::ERROR_PATH_INVALID;
        };
        let mut bytes: Vec<c_char> = s.bytes().map(|b| b as c_char).collect();
        bytes.push(0);
        fill(cap, count, buffer, &bytes)
    }
}
