//! The contact list: candidate pairs with per-pair history and per-contact results.
//!
//! Pairs are element indices (i < j) sorted by (i, j). On a rebuild the new sorted pair
//! list is merged with the old one, so the history (a_max of eq 3.8 and the tangential
//! displacement of eq 3.10) survives without hashing.

use nalgebra::Vector3;

/// Candidate pairs (from the neighbour search) and their contact state.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct ContactList {
    pub i: Vec<u32>,
    pub j: Vec<u32>,
    /// Largest overlap reached in the current contact (m); 0 when apart.
    pub a_max: Vec<f64>,
    /// Accumulated tangential displacement (m); zero when apart.
    pub xi: Vec<Vector3<f64>>,
    /// Force on element i (N); element j receives −force. This and the two torques are
    /// the per-pair results of the reference engine's pair stage and of the fast engine
    /// on several threads (for touching pairs only); the fast engine on one thread adds
    /// each pair's result to the bodies directly (spec/fast-path.md).
    pub force: Vec<Vector3<f64>>,
    /// Torque on the body of i (N m), about its CM.
    pub torque_i: Vec<Vector3<f64>>,
    /// Torque on the body of j (N m), about its CM.
    pub torque_j: Vec<Vector3<f64>>,
    old_i: Vec<u32>,
    old_j: Vec<u32>,
    old_a_max: Vec<f64>,
    old_xi: Vec<Vector3<f64>>,
}

// The current and the previous (merge buffer) pair arrays.
crate::memory::heap_bytes_of_fields!(ContactList: i, j, a_max, xi, force, torque_i, torque_j,
    old_i, old_j, old_a_max, old_xi);

impl ContactList {
    /// Number of candidate pairs.
    pub fn len(&self) -> usize {
        self.i.len()
    }

    pub fn is_empty(&self) -> bool {
        self.i.is_empty()
    }

    /// Replaces the pairs by `pairs` (sorted, unique), carrying over the history of pairs
    /// present in both lists; new pairs start with no history.
    pub fn replace_pairs(&mut self, pairs: &[(u32, u32)]) {
        std::mem::swap(&mut self.i, &mut self.old_i);
        std::mem::swap(&mut self.j, &mut self.old_j);
        std::mem::swap(&mut self.a_max, &mut self.old_a_max);
        std::mem::swap(&mut self.xi, &mut self.old_xi);
        self.i.clear();
        self.j.clear();
        self.a_max.clear();
        self.xi.clear();
        let mut k = 0;
        let n_old = self.old_i.len();
        for &(i, j) in pairs {
            while k < n_old && (self.old_i[k], self.old_j[k]) < (i, j) {
                k += 1;
            }
            let (a, x) = if k < n_old && (self.old_i[k], self.old_j[k]) == (i, j) {
                (self.old_a_max[k], self.old_xi[k])
            } else {
                (0.0, Vector3::zeros())
            };
            self.i.push(i);
            self.j.push(j);
            self.a_max.push(a);
            self.xi.push(x);
        }
        let n = pairs.len();
        self.force.resize(n, Vector3::zeros());
        self.torque_i.resize(n, Vector3::zeros());
        self.torque_j.resize(n, Vector3::zeros());
    }

    /// Number of pairs currently overlapping (a_max > 0 means the contact is live).
    pub fn active(&self) -> usize {
        self.a_max.iter().filter(|&&a| a > 0.0).count()
    }
}
