//! BVH writer. Numbers are written in Rust's shortest round-trip form, so reading the output
//! gives back bit-identical offsets, channel values and frame time (and hence identical joint
//! positions). Joints are written depth-first; if the skeleton's joint order is not already
//! depth-first, the frame values are permuted to match.
//!
//! BVH has no unit or up-axis field, so those are re-detected on reading (they come out the
//! same for a file that was read with detection). End sites are written as `End Site` and
//! their names are not kept.

use std::io::{self, BufWriter, Write};
use std::path::Path;

use super::{Motion, MotionError};

fn invalid(message: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, message)
}

/// Writes a motion as BVH text.
///
/// # Errors
/// Errors of `w`; an [`io::ErrorKind::InvalidInput`] error when the motion cannot be written
/// as BVH (not exactly one root, an end site with children or channels, a frame row of the
/// wrong length, a value that is not finite).
pub fn write_bvh(motion: &Motion, w: &mut impl Write) -> io::Result<()> {
    let joints = &motion.skeleton().joints;
    let n = joints.len();
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut roots = Vec::new();
    for (j, joint) in joints.iter().enumerate() {
        match joint.parent {
            Some(p) if p < j => children[p].push(j),
            Some(p) => {
                return Err(invalid(format!(
                    "joint '{}' has parent index {p}, not before it",
                    joint.name
                )))
            }
            None => roots.push(j),
        }
    }
    if roots.len() != 1 {
        return Err(invalid(format!(
            "a BVH file needs exactly one root joint, the skeleton has {}",
            roots.len()
        )));
    }
    // channel start of each joint in the in-memory rows
    let mut first_channel = Vec::with_capacity(n);
    let mut count = 0;
    for joint in joints {
        first_channel.push(count);
        count += joint.channels.len();
    }

    let mut order = Vec::with_capacity(n);
    writeln!(w, "HIERARCHY")?;
    // iterative depth-first walk: (joint, whether its block is being closed)
    let mut stack = vec![(roots[0], false)];
    while let Some((j, closing)) = stack.pop() {
        let joint = &joints[j];
        let depth = depth_of(motion, j);
        let indent = "\t".repeat(depth);
        if closing {
            writeln!(w, "{indent}}}")?;
            continue;
        }
        if joint.is_end_site {
            if !children[j].is_empty() || !joint.channels.is_empty() {
                return Err(invalid(format!(
                    "end site '{}' has children or channels",
                    joint.name
                )));
            }
            writeln!(w, "{indent}End Site")?;
        } else if joint.parent.is_none() {
            writeln!(w, "ROOT {}", joint.name)?;
        } else {
            writeln!(w, "{indent}JOINT {}", joint.name)?;
        }
        writeln!(w, "{indent}{{")?;
        let o = joint.offset;
        if !(o.x.is_finite() && o.y.is_finite() && o.z.is_finite()) {
            return Err(invalid(format!(
                "joint '{}' has a non-finite offset",
                joint.name
            )));
        }
        writeln!(w, "{indent}\tOFFSET {} {} {}", o.x, o.y, o.z)?;
        if !joint.is_end_site {
            write!(w, "{indent}\tCHANNELS {}", joint.channels.len())?;
            for ch in &joint.channels {
                write!(w, " {}", ch.bvh_name())?;
            }
            writeln!(w)?;
        }
        order.push(j);
        stack.push((j, true));
        for &c in children[j].iter().rev() {
            stack.push((c, false));
        }
    }
    writeln!(w, "MOTION")?;
    writeln!(w, "Frames: {}", motion.frames().len())?;
    writeln!(w, "Frame Time: {}", motion.frame_time())?;
    let mut line = String::new();
    for row in motion.frames() {
        line.clear();
        for &j in &order {
            let start = first_channel[j];
            for v in &row[start..start + joints[j].channels.len()] {
                if !line.is_empty() {
                    line.push(' ');
                }
                use std::fmt::Write as _;
                // writing into a String cannot fail
                let _ = write!(line, "{v}");
            }
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    Ok(())
}

fn depth_of(motion: &Motion, mut j: usize) -> usize {
    let mut d = 0;
    while let Some(p) = motion.skeleton().joints[j].parent {
        d += 1;
        j = p;
    }
    d
}

/// Writes a motion to a BVH file atomically: into a temporary file in the same folder, which
/// then replaces `path`.
///
/// # Errors
/// [`MotionError::Io`] naming `path` when the folder is not writable, the motion cannot be
/// written as BVH (see [`write_bvh`]) or the rename fails.
pub fn write_bvh_file(motion: &Motion, path: &Path) -> Result<(), MotionError> {
    let io_err = |source: io::Error| MotionError::Io {
        path: path.to_path_buf(),
        source,
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let tmp = tempfile::NamedTempFile::new_in(dir).map_err(io_err)?;
    {
        let mut w = BufWriter::new(tmp.as_file());
        write_bvh(motion, &mut w).map_err(io_err)?;
        w.flush().map_err(io_err)?;
    }
    tmp.as_file().sync_all().map_err(io_err)?;
    tmp.persist(path).map_err(|e| io_err(e.error))?;
    Ok(())
}
