//! The negative control of the acceptance test's "0 validation errors": a call the
//! specification forbids, made through the same loader, layer and runtime, is reported in
//! the layer's output file that the acceptance test reads.

mod common;

use openxr as xr;

#[test]
fn a_bad_call_is_reported_by_the_layer() {
    let Some(h) = common::harness() else { return };
    let dir = tempfile::tempdir().unwrap();
    // This test binary runs this one test only, so setting the environment for the loader
    // here touches no other test.
    for (k, v) in h.env(dir.path(), "frames 10\n") {
        std::env::set_var(k, v);
    }
    let entry = mosculp_xr::session::load_entry().unwrap();
    let mut ext = xr::ExtensionSet::default();
    ext.mnd_headless = true;
    let app = xr::ApplicationInfo {
        application_name: "validation control",
        ..Default::default()
    };
    let instance = entry.create_instance(&app, &ext, &[], &()).unwrap();
    let system = instance
        .system(xr::FormFactor::HEAD_MOUNTED_DISPLAY)
        .unwrap();
    let bad = xr::ViewConfigurationType::from_raw(999);
    let _ = instance.enumerate_environment_blend_modes(system, bad);
    drop(instance);
    let out = std::fs::read_to_string(dir.path().join("validation.txt")).unwrap_or_default();
    let errors: Vec<&str> = out.lines().filter(|l| l.contains("VALID_ERROR")).collect();
    assert_eq!(errors.len(), 1, "{out}");
    assert!(
        errors[0].contains("VUID-xrEnumerateEnvironmentBlendModes-viewConfigurationType-parameter")
    );
}
