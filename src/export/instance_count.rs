//! How far instancing expands a file: 3MF build items and components, glTF nodes, each may
//! place one mesh many times, so a file of a few kilobytes (each object instancing the one
//! before twice, forty deep) can name more triangles than any machine holds. The readers
//! count what the instances expand to before expanding them, and refuse a file whose count
//! passes [`MAX_INSTANCED_ELEMENTS`] (unless the file itself stores that many: a file
//! without instancing is never refused).

use std::collections::{HashMap, HashSet};
use std::hash::Hash;

/// The most vertices and triangles together that instancing may expand a file to, when the
/// file stores fewer: 2^23 (about 8.4 million; some 500 MB of mesh at most).
pub(crate) const MAX_INSTANCED_ELEMENTS: u64 = 1 << 23;

/// Counts, without expanding them, the elements (vertices plus triangles) that instances
/// expand to. One counter serves a whole file: each node's count is kept, so shared
/// sub-graphs are counted once, in time linear in the nodes and their instance lists.
pub(crate) struct InstanceCounter<K> {
    done: HashMap<K, u64>,
}

impl<K: Copy + Eq + Hash> InstanceCounter<K> {
    /// A counter with nothing counted yet.
    pub(crate) fn new() -> Self {
        Self {
            done: HashMap::new(),
        }
    }

    /// The elements `root` expands to: `own(node)` for each node's own mesh, plus what each
    /// node in `children(node)` (repeats count) expands to, saturating at `u64::MAX`. A node
    /// met again while it is being counted (a cycle, which the readers' own walks report)
    /// adds nothing. Iterative: a chain of any length is no risk to the stack.
    pub(crate) fn count(
        &mut self,
        root: K,
        own: &impl Fn(K) -> u64,
        children: &impl Fn(K) -> Vec<K>,
    ) -> u64 {
        let mut open: HashSet<K> = HashSet::new();
        // Nodes being counted, with their instance lists and how many of those are seen.
        let mut stack: Vec<(K, Vec<K>, usize)> = Vec::new();
        if !self.done.contains_key(&root) {
            open.insert(root);
            stack.push((root, children(root), 0));
        }
        while let Some(top) = stack.last_mut() {
            if let Some(&child) = top.1.get(top.2) {
                top.2 += 1;
                if !self.done.contains_key(&child) && open.insert(child) {
                    stack.push((child, children(child), 0));
                }
                continue;
            }
            let Some((node, kids, _)) = stack.pop() else {
                break;
            };
            let sum = kids.iter().fold(own(node), |s, k| {
                s.saturating_add(self.done.get(k).copied().unwrap_or(0))
            });
            open.remove(&node);
            self.done.insert(node, sum);
        }
        self.done.get(&root).copied().unwrap_or(0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doubling_chain_counts_without_expanding() {
        // Node 0 is a mesh of 8 elements; node i instances node i-1 twice.
        let own = |n: u32| if n == 0 { 8 } else { 0 };
        let children = |n: u32| if n == 0 { vec![] } else { vec![n - 1, n - 1] };
        let mut c = InstanceCounter::new();
        assert_eq!(c.count(10, &own, &children), 8 << 10);
        assert_eq!(c.count(100, &own, &children), u64::MAX);
    }

    #[test]
    fn cycles_add_nothing_and_chains_do_not_recurse() {
        let own = |_: u32| 1;
        let cycle = |n: u32| vec![(n + 1) % 3];
        assert_eq!(InstanceCounter::new().count(0, &own, &cycle), 3);
        let chain = |n: u32| if n < 1_000_000 { vec![n + 1] } else { vec![] };
        assert_eq!(InstanceCounter::new().count(0, &own, &chain), 1_000_001);
    }
}
