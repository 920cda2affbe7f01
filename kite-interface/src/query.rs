//! The query points: where the plant asks the flow for its velocity
//! (inputs `query[i].x/y/z` of the flow, outputs of the plant; the flow's
//! answer `flow[i].u/v/w` comes back in the same order).

use fmi_export::Variables;
use kite_vehicle::SurfaceId;

/// Number of query points `query[1..=N_QUERY]` (INTERFACE.md: K >= 16).
pub const N_QUERY: usize = 32;
/// Points after the CM and the four surfaces serve the tether links.
pub const MAX_LINKS: usize = N_QUERY - 1 - SurfaceId::ALL.len();

/// The variables `query[i].x/y/z` of one query point (an element of an
/// indexed array: `#[var(nested, prefix = "query", indexed)]`).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct QueryCoordinates {
    /// query point {i}, ground-frame x (origin at the winch, x downstream, z up)
    #[var(name = "x", unit = "m")]
    pub x: f64,
    /// query point {i}, ground-frame y (origin at the winch, x downstream, z up)
    #[var(name = "y", unit = "m")]
    pub y: f64,
    /// query point {i}, ground-frame z (origin at the winch, x downstream, z up)
    #[var(name = "z", unit = "m")]
    pub z: f64,
}

/// The variables `flow[i].u/v/w`: the flow velocity at query point `i`
/// (`#[var(nested, prefix = "flow", indexed)]`).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct QueryFlow {
    /// flow velocity at query point {i}, ground-frame x component
    #[var(name = "u", unit = "m/s")]
    pub u: f64,
    /// flow velocity at query point {i}, ground-frame y component
    #[var(name = "v", unit = "m/s")]
    pub v: f64,
    /// flow velocity at query point {i}, ground-frame z component
    #[var(name = "w", unit = "m/s")]
    pub w: f64,
}

/// One query point, by what it samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QueryPoint {
    /// Point 1: the centre of mass (also every unused point).
    Cm,
    /// Points 2..5: the aerodynamic centres, in [`SurfaceId`] order.
    Surface(SurfaceId),
    /// Points 6..5+N: the midpoint of tether link `j` (1 = at the winch).
    Link(usize),
}

impl QueryPoint {
    /// 0-based index into an array of [`N_QUERY`] points (the variable
    /// `query[index + 1]`).
    pub const fn index(self) -> usize {
        match self {
            QueryPoint::Cm => 0,
            QueryPoint::Surface(s) => 1 + s as usize,
            QueryPoint::Link(j) => SurfaceId::ALL.len() + j,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_matches_interface_md() {
        assert_eq!(QueryPoint::Cm.index(), 0);
        assert_eq!(QueryPoint::Surface(SurfaceId::PortWing).index(), 1);
        assert_eq!(
            QueryPoint::Surface(SurfaceId::VerticalStabilizer).index(),
            4
        );
        assert_eq!(QueryPoint::Link(1).index(), 5);
        assert_eq!(QueryPoint::Link(MAX_LINKS).index(), N_QUERY - 1);
        assert_eq!(MAX_LINKS, 27);
    }
}
