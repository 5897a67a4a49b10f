//! `mosculp inspect`: how a motion's joints map to body parts and why, its units and up axis
//! as detected (or given) and why, and its frames, rate and duration; as text or `--json`.

use anyhow::Result;
use serde_json::{json, Value};

use super::args::InspectArgs;
use super::motion_input::{load_motion, read_map};
use super::output::outln;
use mosculp::motion::units::{implied_height, rest_extents};
use mosculp::motion::{MapMethod, MapOverrides, Motion, SideSource, SkeletonMap};

/// Runs `mosculp inspect`.
pub fn run(args: &InspectArgs) -> Result<()> {
    // load_motion applies the map file; it is read again here for the lines it names.
    let motion = load_motion(&args.input)?;
    let overrides = match &args.input.map {
        Some(path) => read_map(path, &motion)?,
        None => MapOverrides::default(),
    };
    let map = motion.skeleton().map();
    let mut report = report(&motion, &map, args);
    let file = args
        .input
        .map
        .as_ref()
        .map(|p| p.display().to_string())
        .unwrap_or_default();
    if let Some((_, line)) = overrides.unit {
        report["unit"]["why"] = json!(format!("given in {file}, line {line}"));
    }
    if let Some((_, line)) = overrides.up {
        report["up"]["why"] = json!(format!("given in {file}, line {line}"));
    }
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&report)?)?;
    } else {
        print_text(&report)?;
    }
    Ok(())
}

/// Why the unit and the up axis are what they are.
fn reasons(motion: &Motion, args: &InspectArgs) -> (String, String) {
    let e = rest_extents(motion.skeleton());
    let up = match &args.input.up {
        Some(word) => format!("given (--up {word})"),
        None => format!(
            "detected: the rest skeleton extends {:.1} along Y and {:.1} along Z \
             (Z is up only when it extends over 1.5 times as far along Z)",
            e.y, e.z
        ),
    };
    let unit = match &args.input.units {
        Some(word) => format!("given (--units {word})"),
        None => {
            let height = implied_height(motion.skeleton(), motion.up());
            format!(
                "detected: the rest skeleton is {height:.1} file units tall, {:.2} m in {} \
                 (the unit that makes it closest to 1.7 m)",
                height * motion.unit().metres(),
                motion.unit().symbol()
            )
        }
    };
    (unit, up)
}

fn side_word(source: SideSource) -> &'static str {
    match source {
        SideSource::Names => "names",
        SideSource::RestPose => "rest pose",
    }
}

/// The report as JSON (the text form is printed from it).
fn report(motion: &Motion, map: &SkeletonMap, args: &InspectArgs) -> Value {
    let names = motion.skeleton().joint_names();
    let (unit_why, up_why) = reasons(motion, args);
    let method = match &map.method {
        MapMethod::Structure {
            leg_sides,
            arm_sides,
        } => json!({
            "by": "structure",
            "human": true,
            "why": format!(
                "a human structure (two legs and a spine with two arms and the head); \
                 sides of the legs from the {}, of the arms from the {}",
                side_word(*leg_sides),
                side_word(*arm_sides)
            ),
        }),
        MapMethod::Names { not_human } => json!({
            "by": "names",
            "human": map.is_complete(),
            "why": format!("not a human structure: {not_human}; parts looked up by names alone"),
        }),
    };
    let parts: Vec<Value> = map
        .bones
        .iter()
        .map(|(part, bone)| match bone {
            Ok(b) => json!({"part": part.slug(), "start": names[b.start], "end": names[b.end]}),
            Err(e) => json!({"part": part.slug(), "error": e}),
        })
        .collect();
    let joints: Vec<Value> = names
        .iter()
        .zip(&map.joint_parts)
        .map(|(name, part)| json!({"joint": name, "part": part.map(|p| p.slug())}))
        .collect();
    json!({
        "source": motion.source(),
        "joints": motion.skeleton().joints.iter().filter(|j| !j.is_end_site).count(),
        "end_sites": motion.skeleton().joints.iter().filter(|j| j.is_end_site).count(),
        "frames": motion.frame_count(),
        "frame_rate": motion.frame_rate(),
        "duration_s": motion.duration(),
        "unit": {"unit": motion.unit().symbol(), "why": unit_why},
        "up": {"axis": motion.up().symbol(), "why": up_why},
        "mapping": method,
        "parts": parts,
        "overridden": map.overridden.iter().map(|p| p.slug()).collect::<Vec<_>>(),
        "joint_parts": joints,
    })
}

fn print_text(r: &Value) -> std::io::Result<()> {
    let s = |v: &Value| v.as_str().unwrap_or("").to_owned();
    outln!(
        "{}: {} joints and {} end sites, {} frames at {} fps ({:.3} s)",
        s(&r["source"]),
        r["joints"],
        r["end_sites"],
        r["frames"],
        r["frame_rate"].as_f64().unwrap_or(0.0),
        r["duration_s"].as_f64().unwrap_or(0.0)
    )?;
    outln!(
        "units: {} ({})",
        s(&r["unit"]["unit"]),
        s(&r["unit"]["why"])
    )?;
    outln!("up axis: {} ({})", s(&r["up"]["axis"]), s(&r["up"]["why"]))?;
    outln!(
        "mapping: by {} ({})",
        s(&r["mapping"]["by"]),
        s(&r["mapping"]["why"])
    )?;
    if r["mapping"]["human"] == false {
        outln!("note: not a human skeleton; the human body (sculpt, print, volumes) needs one")?;
    }
    outln!("parts:")?;
    for p in r["parts"].as_array().into_iter().flatten() {
        match p.get("error") {
            None => {
                let given = r["overridden"]
                    .as_array()
                    .is_some_and(|o| o.contains(&p["part"]));
                let mark = if given { " (map file)" } else { "" };
                outln!(
                    "  {:<16} {} -> {}{mark}",
                    s(&p["part"]),
                    s(&p["start"]),
                    s(&p["end"])
                )?
            }
            Some(_) => outln!("  {:<16} not found", s(&p["part"]))?,
        }
    }
    outln!("joints:")?;
    for j in r["joint_parts"].as_array().into_iter().flatten() {
        let part = j["part"].as_str().unwrap_or("-");
        outln!("  {:<28} {part}", s(&j["joint"]))?;
    }
    Ok(())
}
