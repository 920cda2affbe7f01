//! Geometry on the sphere of radius |x| around the winch (paper Fig. 1):
//! the contract's, [`kite_interface::sphere`], which every controller and
//! kitesim share.

pub use kite_interface::sphere::*;
