//! The FMU's parameters, each declared once: its field here is its name,
//! default, unit, range and description (the doc comment), and the source
//! of its modelDescription entry and of its typed read.

use crate::{grid, spectrum, turbulence, Params, DEFAULT_N_FREQUENCIES, DEFAULT_ORIGIN_DEPTH};
use fmi_export::Variables;

/// Every parameter of OceanFlow, in declaration order.
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct FlowParams {
    /// low-frequency profile: `cnaps` (real CNAPS hindcast off Cape Hatteras,
    /// 2014), `adcp` (SYNTHETIC ADCP-like seabed record, see documentation),
    /// `constant`, or the path of a profile file (CSV
    /// time_s,depth_m,u_mps,v_mps; see documentation)
    #[var(name = "profile", default = "constant")]
    pub profile: String,
    /// record time of simulation time 0 (seconds since the start of the
    /// profile data)
    #[var(name = "profile.time_offset", unit = "s", default = 0.0)]
    pub time_offset: f64,
    /// speed of the `constant` profile, along +x
    #[var(
        name = "profile.constant_speed",
        unit = "m/s",
        default = 1.43,
        min = 0.0
    )]
    pub constant_speed: f64,
    /// false: the whole horizontal speed of the profile data points along +x
    /// (the paper's authors' choice); true: the file's u_mps/v_mps become
    /// ground x/y
    #[var(name = "profile.keep_direction", default = false)]
    pub keep_direction: bool,
    /// depth of the ground-frame origin (winch) below the surface; the depth
    /// of a point is origin_depth - z (0 = surface platform; default: seabed
    /// in 200 m of water; with the constant profile it only locates the
    /// surface)
    #[var(name = "origin_depth", unit = "m", default = DEFAULT_ORIGIN_DEPTH, min = 0.0)]
    pub origin_depth: f64,
    #[var(nested, prefix = "turbulence")]
    pub turbulence: TurbulenceParams,
}

/// The turbulence of eq. 3-13 and its inlet-plane grid.
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct TurbulenceParams {
    /// high-frequency turbulence (eq. 3-13) on or off
    #[var(name = "enabled", default = false)]
    pub enabled: bool,
    /// T of eq. 7-8: sqrt(sigma_u^2 + sigma_v^2 + sigma_w^2) / U
    #[var(name = "intensity", unit = "1", default = 0.1, min = 0.0)]
    pub intensity: f64,
    /// lowest frequency of the turbulence band
    #[var(name = "f_min", unit = "Hz", default = 0.1, min = 0.0)]
    pub f_min: f64,
    /// highest frequency of the turbulence band
    #[var(name = "f_max", unit = "Hz", default = 1.0, min = 0.0)]
    pub f_max: f64,
    /// number of equal frequency bins (one spectral line at each midpoint;
    /// 4 = the authors' setting)
    #[var(name = "n_frequencies", default = DEFAULT_N_FREQUENCIES, min = 1, max = 1_000_000)]
    pub n_frequencies: usize,
    /// sigma_v / sigma_u (eq. 8)
    #[var(name = "P", unit = "1", default = 0.1, min = 0.0)]
    pub p: f64,
    /// sigma_w / sigma_u (eq. 8)
    #[var(name = "Q", unit = "1", default = 0.1, min = 0.0)]
    pub q: f64,
    /// coherence decay constant R_c of eq. 9
    #[var(name = "coherence_decay", unit = "1", default = 5.0, min = 0.0)]
    pub decay: f64,
    /// inlet-plane grid: lowest ground y
    #[var(name = "y_min", unit = "m", default = -150.0)]
    pub y_min: f64,
    /// inlet-plane grid: highest ground y
    #[var(name = "y_max", unit = "m", default = 150.0)]
    pub y_max: f64,
    /// inlet-plane grid: lowest ground z
    #[var(name = "z_min", unit = "m", default = 0.0)]
    pub z_min: f64,
    /// inlet-plane grid: highest ground z
    #[var(name = "z_max", unit = "m", default = 100.0)]
    pub z_max: f64,
    /// grid nodes along y
    #[var(name = "ny", default = 31usize, min = 1, max = turbulence::MAX_AXIS_NODES)]
    pub ny: usize,
    /// grid nodes along z
    #[var(name = "nz", default = 11usize, min = 1, max = turbulence::MAX_AXIS_NODES)]
    pub nz: usize,
    /// seed of the random phases (ChaCha20)
    #[var(name = "seed", default = 1)]
    pub seed: i32,
}

impl TurbulenceParams {
    /// The generator's settings (whether or not `enabled`).
    pub fn settings(&self) -> Result<turbulence::Settings, String> {
        Ok(turbulence::Settings {
            intensity: self.intensity,
            band: spectrum::Band::new(self.f_min, self.f_max, self.n_frequencies)?,
            p: self.p,
            q: self.q,
            decay: self.decay,
            grid: grid::Grid {
                y: grid::Axis::new("y", self.y_min, self.y_max, self.ny)?,
                z: grid::Axis::new("z", self.z_min, self.z_max, self.nz)?,
            },
            seed: self.seed,
        })
    }
}

impl FlowParams {
    /// What the field is built from.
    pub fn params(&self) -> Result<Params, String> {
        Ok(Params {
            profile: self.profile.clone(),
            time_offset: self.time_offset,
            constant_speed: self.constant_speed,
            keep_direction: self.keep_direction,
            origin_depth: self.origin_depth,
            turbulence: match self.turbulence.enabled {
                true => Some(self.turbulence.settings()?),
                false => None,
            },
        })
    }
}
