//! The spatial coherence of eq. 9.
//!
//! Between two inlet-plane nodes i and j a distance `dr` apart,
//!
//! `C_ij(f) = exp(-R_c dr f / U)`,
//!
//! with `R_c` the coherence decay constant (`turbulence.coherence_decay`) and
//! U the mean speed. The paper leaves open which U a pair of nodes at
//! different depths uses; here it is the mean of the two nodes' mean speeds,
//! `U_ij = (U_i + U_j) / 2`, which is symmetric in i and j and reduces to the
//! node's own speed on the diagonal (`C_ii = 1`). (The authors' code used
//! one node's own speed, which makes the matrix asymmetric.) Where
//! `U_ij = 0` there is no frozen flow to carry eddies from node to node and
//! distinct nodes are uncorrelated (C = 0).

/// `C_ij(f)` for nodes `dr` apart with pair mean speed `u_ij`.
pub fn coherence(decay: f64, dr: f64, f: f64, u_ij: f64) -> f64 {
    if dr == 0.0 {
        return 1.0;
    }
    if u_ij <= 0.0 {
        return 0.0;
    }
    libm::exp(-decay * dr * f / u_ij)
}

/// The exponent rate `R_c dr / U_ij` so that `C_ij(f) = exp(-rate f)`;
/// infinite for uncorrelated pairs.
pub fn decay_rate(decay: f64, dr: f64, u_ij: f64) -> f64 {
    if dr == 0.0 {
        0.0
    } else if u_ij <= 0.0 {
        f64::INFINITY
    } else {
        decay * dr / u_ij
    }
}
