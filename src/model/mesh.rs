//! Cable finite-element mesh (paper §2.1): `ne` linear elements between the two fixed supports,
//! every contact point P_i a node.
//!
//! The cable is split into 9 spans: L1 (support → P1), the 7 gaps P_i → P_{i+1}, and L2
//! (P8 → support). Each span gets one element, and the remaining `ne − 9` elements go one at a
//! time to the span whose elements are currently the longest (ties to the leftmost span), which
//! makes the element lengths as uniform as the node constraint allows. Nodes are numbered
//! 1..ne+1 as in the paper; p1 = p_{ne+1} = 0 are the supports.

/// Mesh of the cable along e1.
#[derive(Clone, Debug)]
pub struct CableMesh {
    /// Elements per span (9 spans: L1, 7 gaps, L2).
    pub per_span: [usize; 9],
    /// Node abscissae along e1 relative to C [same unit as the input], nodes 1..ne+1.
    pub node_x: Vec<f64>,
    /// Node number (0-based, 0 = left support) of each contact point P1..P8.
    pub contact_node: [usize; 8],
}

impl CableMesh {
    /// Build the mesh for contact abscissae `xp` and side spans `l1`, `l2`.
    /// Requires `ne ≥ 9` and strictly increasing `xp` (checked by `Params::validate`).
    pub fn new(xp: &[f64; 8], l1: f64, l2: f64, ne: usize) -> CableMesh {
        let mut len = [0.0; 9];
        len[0] = l1;
        for i in 0..7 {
            len[i + 1] = xp[i + 1] - xp[i];
        }
        len[8] = l2;
        let mut per = [1usize; 9];
        for _ in 9..ne {
            let mut best = 0;
            for s in 1..9 {
                if len[s] / per[s] as f64 > len[best] / per[best] as f64 * (1.0 + 1e-12) {
                    best = s;
                }
            }
            per[best] += 1;
        }
        let mut node_x = Vec::with_capacity(ne + 1);
        let mut contact_node = [0usize; 8];
        let mut x = xp[0] - l1;
        node_x.push(x);
        for s in 0..9 {
            let h = len[s] / per[s] as f64;
            for e in 0..per[s] {
                x = if e + 1 == per[s] {
                    // land exactly on the span end
                    if s < 8 {
                        xp[s]
                    } else {
                        xp[7] + l2
                    }
                } else {
                    x + h
                };
                node_x.push(x);
            }
            if s < 8 {
                contact_node[s] = node_x.len() - 1;
            }
        }
        CableMesh { per_span: per, node_x, contact_node }
    }

    /// Number of elements.
    pub fn ne(&self) -> usize {
        self.node_x.len() - 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn contacts_on_nodes() {
        let xp = [-1.6, -1.2, -0.8, -0.4, 0.4, 0.8, 1.2, 1.6];
        for ne in [9, 20, 40, 77] {
            let m = CableMesh::new(&xp, 3.0, 4.0, ne);
            assert_eq!(m.ne(), ne);
            for i in 0..8 {
                assert!((m.node_x[m.contact_node[i]] - xp[i]).abs() < 1e-14);
            }
            assert!((m.node_x[0] - (-4.6)).abs() < 1e-14);
            assert!((m.node_x[ne] - 5.6).abs() < 1e-14);
            for w in m.node_x.windows(2) {
                assert!(w[1] > w[0]);
            }
        }
    }
}
