//! The controller role's variables as ready-made `#[derive(Variables)]`
//! structs: a controller built on `fmi-export` declares the contract with
//!
//! ```ignore
//! let inputs = Block::<controller::Inputs>::inputs(d);
//! let deps: Vec<u32> = inputs.vrs().collect();
//! let commands = Block::<controller::Commands>::outputs(d, &deps);
//! let contract = Block::<controller::ContractParams>::declare(d);
//! ```
//!
//! and writes only its own tuning and its control law. The names, units
//! and causalities are those of [`Role::Controller`](crate::Role)'s spec
//! (checked by the tests below); the descriptions give the frames and signs.

use fmi_export::checks::positive;
use fmi_export::Variables;

/// Initial guess of the kite's position before the first input: the
/// plant's default start (125 m of tether at 0.3 rad elevation, downstream).
fn start_position() -> [f64; 3] {
    let r0 = 125.0f64;
    [r0 * 0.3f64.cos(), 0.0, r0 * 0.3f64.sin()]
}

/// The plant outputs a controller reads by default (the contract's
/// controller inputs; a controller may declare more plant outputs as
/// inputs of its own, by the same names).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct Inputs {
    /// kite centre of mass, ground frame (origin at the winch, x downstream, z up)
    #[var(names = ["kite.x", "kite.y", "kite.z"], unit = "m", default = start_position())]
    pub position: [f64; 3],
    /// velocity of the centre of mass, ground frame
    #[var(names = ["kite.vx", "kite.vy", "kite.vz"], unit = "m/s")]
    pub velocity: [f64; 3],
    /// {label} angle, z-y-x Euler sequence (body to ground R = Rz(yaw) Ry(pitch) Rx(roll)), body x aft, y starboard, z up
    #[var(names = ["kite.roll", "kite.pitch", "kite.yaw"], labels = ["roll", "pitch", "yaw"], unit = "rad")]
    pub euler: [f64; 3],
    /// body angular rate about body x (aft), y (starboard), z (up)
    #[var(names = ["kite.p", "kite.q", "kite.r"], unit = "rad/s")]
    pub rates: [f64; 3],
    /// side-slip at the centre of mass, asin(v_app,y / |v_app|), positive for flow from port
    #[var(name = "kite.beta", unit = "rad")]
    pub beta: f64,
    /// unspooled tether length
    #[var(name = "tether.length", unit = "m", default = 125.0)]
    pub tether_length: f64,
}

/// The commands: outputs of the controller, inputs of the plant. Declare
/// them with `Block::outputs(d, &deps)`, `deps` the inputs they are
/// computed from at the same instant (no dependency means one
/// communication step of delay in a master that honours it).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct Commands {
    /// aileron deflection; > 0: starboard half-wing +delta, port -delta (rolls the starboard wing up)
    #[var(name = "ctrl.aileron", unit = "rad")]
    pub aileron: f64,
    /// elevator deflection; > 0: more tail lift, nose down
    #[var(name = "ctrl.elevator", unit = "rad")]
    pub elevator: f64,
    /// rudder deflection; > 0: fin lift to starboard, nose to port
    #[var(name = "ctrl.rudder", unit = "rad")]
    pub rudder: f64,
    /// commanded winch speed, positive = spool out
    #[var(name = "ctrl.winch_speed", unit = "m/s")]
    pub winch_speed: f64,
}

/// The target figure-8: the contract's [`crate::path::Lemniscate`] (its curve, `s*`
/// and laps are in [`crate::path`]).
pub use crate::path::Lemniscate as PathShape;

/// The parameters every standard scenario sets on the controller
/// (`[parameters.controller]` holds only these).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct ContractParams {
    #[var(nested, prefix = "path")]
    pub path: PathShape,
    /// l_T,0: mean tether length set-point
    #[var(name = "spool.mean_length", unit = "m", default = 125.0, check = positive)]
    pub mean_length: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contract::{causality_name, type_name, Role};
    use fmi_export::{Block, Declarations};

    fn declared() -> Declarations {
        let mut d = Declarations::new();
        let inputs = Block::<Inputs>::inputs(&mut d);
        let deps: Vec<u32> = inputs.vrs().collect();
        Block::<Commands>::outputs(&mut d, &deps);
        Block::<ContractParams>::declare(&mut d);
        d
    }

    #[test]
    fn the_structs_are_the_contract() {
        let d = declared();
        assert_eq!(
            Role::Controller.check_declarations(&d),
            Vec::<String>::new()
        );
        // Every variable of the role, the optional inputs too, and nothing
        // else, with its causality, type and unit.
        let mut ours: Vec<_> = d
            .variables()
            .iter()
            .map(|v| {
                (
                    v.name.clone(),
                    v.causality.xml_name(),
                    v.kind.xml_name(),
                    v.unit.clone(),
                )
            })
            .collect();
        let mut spec: Vec<_> = Role::Controller
            .spec()
            .variables
            .iter()
            .map(|v| {
                (
                    v.name.clone(),
                    causality_name(v.causality),
                    type_name(v.ty),
                    v.unit.map(str::to_string),
                )
            })
            .collect();
        ours.sort();
        spec.sort();
        assert_eq!(ours, spec);
    }

    #[test]
    fn a_contract_parameter_out_of_range_is_refused_by_name() {
        let mut d = Declarations::new();
        let b = Block::<ContractParams>::declare(&mut d);
        let mut v = d.start_values();
        assert_eq!(b.read(&v).unwrap(), ContractParams::default());
        b.write(
            &mut v,
            &ContractParams {
                path: PathShape {
                    b: 0.0,
                    ..PathShape::default()
                },
                ..ContractParams::default()
            },
        );
        let e = b.read(&v).unwrap_err();
        assert!(e.contains("path.b = 0: must be > 0"), "{e}");
    }
}
