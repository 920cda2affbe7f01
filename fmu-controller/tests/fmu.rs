//! The FMU through the FMI layer (`Local`: the C entry points' code path).

use fmi_export::local::Local;
use fmi_export::params::declarations_of;
use fmi_export::Status;
use fmu_controller::path::Lemniscate;
use fmu_controller::{InputVars, KiteController};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn controller() -> Local<KiteController> {
    Local::new("ctrl", Some(&root().join("data/kite")))
}

const OUTPUTS: [&str; 4] = [
    "ctrl.aileron",
    "ctrl.elevator",
    "ctrl.rudder",
    "ctrl.winch_speed",
];

fn commands(c: &mut Local<KiteController>) -> [f64; 4] {
    OUTPUTS.map(|n| c.get_real(n).unwrap())
}

/// A kite on the default path at `s`, flying along it at 8 m/s in a
/// 1.43 m/s flow, its lift outward, wings level in the tangent plane.
fn set_on_path(c: &mut Local<KiteController>, s: f64) {
    let shape = Lemniscate {
        a: 0.8,
        b: 1.6,
        mean_elevation: 0.3,
        mean_azimuth: 0.0,
    };
    let x = shape.point(s, 125.0);
    let t = shape.tangent(s, 125.0).normalize();
    let v = 8.0 * t;
    // Body axes: x aft = -t, z up = outward, y = z x x; z-y-x Euler angles
    // of R = [x y z].
    let z = x.normalize();
    let xa = -t;
    let y = z.cross(&xa);
    let (pitch, roll, yaw) = ((-xa.z).asin(), y.z.atan2(z.z), xa.y.atan2(xa.x));
    let vals = [
        ("kite.x", x.x),
        ("kite.y", x.y),
        ("kite.z", x.z),
        ("kite.vx", v.x),
        ("kite.vy", v.y),
        ("kite.vz", v.z),
        ("kite.roll", roll),
        ("kite.pitch", pitch),
        ("kite.yaw", yaw),
        ("kite.flow_u", 1.43),
        ("tether.length", 125.0),
    ];
    for (n, val) in vals {
        c.set_real(n, val).unwrap();
    }
}

#[test]
fn committed_model_description_matches() {
    fmi_export::check_committed_model_description::<KiteController>(&root()).unwrap();
}

#[test]
fn plays_the_controller_role_of_the_contract() {
    let mut d = fmi_export::Declarations::new();
    let _ = <KiteController as fmi_export::Model>::new(&mut d);
    let problems = kite_interface::Role::Controller.check_declarations(&d);
    assert!(problems.is_empty(), "{problems:?}");
}

#[test]
fn defaults_initialise_to_finite_commands() {
    let mut c = controller();
    c.init(0.0).unwrap();
    assert!(commands(&mut c).iter().all(|x| x.is_finite()));
    // Start values: kite at rest at the figure-8's centre, no flow: no
    // authority, neutral surfaces.
    assert!(!c.get_boolean("alloc.solved").unwrap());
    assert_eq!(c.get_real("ctrl.aileron").unwrap(), 0.0);
}

#[test]
fn flying_on_the_path_gives_commands_without_delay_and_reads_are_repeatable() {
    let mut c = controller();
    c.init(0.0).unwrap();
    set_on_path(&mut c, 0.1);
    let first = commands(&mut c);
    assert_eq!(
        first,
        commands(&mut c),
        "reading twice must not advance the controller"
    );
    assert!(c.get_boolean("alloc.solved").unwrap());
    assert!((c.get_real("path.s").unwrap() - 0.1).abs() < 1e-4);
    assert!(c.get_real("path.angle_error").unwrap() < 1e-5);
    // s = 0.1 is reel-out: positive winch speed, reel-out elevator 0.
    assert_eq!(c.get_integer("spool.mode").unwrap(), 1);
    assert_eq!(first[1], 0.0);
    assert!(first[3] > 0.0);
    // Move to the reel-in window: the commands follow at once.
    c.step(0.0, 0.01).unwrap();
    set_on_path(&mut c, 0.25);
    assert_eq!(c.get_integer("spool.mode").unwrap(), -1);
    assert!((c.get_real("ctrl.elevator").unwrap() - 23f64.to_radians()).abs() < 1e-12);
    assert!(c.get_real("ctrl.winch_speed").unwrap() < 0.0);
}

#[test]
fn fmu_state_round_trip_continues_identically() {
    let mut c = controller();
    c.init(0.0).unwrap();
    set_on_path(&mut c, 0.1);
    c.step(0.0, 0.01).unwrap();
    let saved = c.serialize_state().unwrap();
    let run = |c: &mut Local<KiteController>| {
        for k in 1..50 {
            set_on_path(c, 0.1 + 0.0002 * k as f64);
            c.step(0.01 * k as f64, 0.01).unwrap();
        }
        commands(c)
    };
    let a = run(&mut c);
    c.restore_state(&saved).unwrap();
    assert_eq!(run(&mut c), a);
}

/// Every Real output, then the Integer and Boolean ones (as f64).
fn all_outputs(c: &mut Local<KiteController>) -> Vec<f64> {
    let reals = [
        "path.s",
        "path.angle_error",
        "path.gamma",
        "path.gamma_des",
        "roll.xi",
        "roll.xi_des",
        "moment.roll_des",
        "moment.yaw_des",
        "spool.width",
        "spool.speed",
        "spool.length_setpoint",
    ];
    let mut v: Vec<f64> = commands(c).to_vec();
    v.extend(reals.map(|n| c.get_real(n).unwrap()));
    for n in ["path.lap", "spool.mode", "alloc.saturated"] {
        v.push(c.get_integer(n).unwrap() as f64);
    }
    for n in ["alloc.solved", "status.safe_mode"] {
        v.push(c.get_boolean(n).unwrap() as u8 as f64);
    }
    v
}

fn assert_safe_command(c: &mut Local<KiteController>) {
    assert!(c.get_boolean("status.safe_mode").unwrap());
    // Neutral surfaces, the reel-out elevator (0 by default), winch held.
    assert_eq!(commands(c), [0.0, 0.0, 0.0, 0.0]);
    assert_eq!(c.get_integer("spool.mode").unwrap(), 0);
}

/// The kite on the path, `k` samples of 10 ms into a pass along it (1.2
/// laps in 600 samples: laps are counted and the spooling statistics fill).
fn fly(c: &mut Local<KiteController>, t0: f64, samples: usize) -> Vec<Vec<f64>> {
    (0..samples)
        .map(|k| {
            set_on_path(c, (0.1 + 0.002 * k as f64).fract());
            c.step(t0 + 0.01 * k as f64, 0.01).unwrap();
            all_outputs(c)
        })
        .collect()
}

#[test]
fn zero_inputs_get_the_safe_command_and_leave_no_trace() {
    let mut normal = controller();
    normal.init(0.0).unwrap();
    let reference = fly(&mut normal, 0.0, 600);
    assert!(
        reference.last().unwrap()[OUTPUTS.len() + 11] >= 1.0,
        "no lap completed"
    );

    // fmpy's simulate_ssp: every connection 0.0 in the first step.
    let mut c = controller();
    c.init(0.0).unwrap();
    for v in declarations_of::<InputVars>().variables() {
        c.set_real(&v.name, 0.0).unwrap();
    }
    c.step(0.0, 0.01).unwrap();
    assert_safe_command(&mut c);
    assert!(
        c.messages()
            .iter()
            .any(|m| m.contains("tether.length = 0 m")),
        "{:?}",
        c.messages()
    );
    // The ignored sample left nothing behind: the same run, one step later,
    // bit for bit (every output, laps and spooling statistics included).
    assert_eq!(fly(&mut c, 0.01, 600), reference);
}

#[test]
fn zero_tether_length_gets_the_safe_command_naming_it() {
    let mut c = controller();
    c.init(0.0).unwrap();
    set_on_path(&mut c, 0.1);
    c.step(0.0, 0.01).unwrap();
    assert!(!c.get_boolean("status.safe_mode").unwrap());
    for (k, l) in [(1, 0.0), (2, -3.0)] {
        c.set_real("tether.length", l).unwrap();
        c.step(0.01 * k as f64, 0.01).unwrap();
        assert_safe_command(&mut c);
    }
    // Announced once on entry, naming the input.
    let warned = |c: &Local<KiteController>| {
        c.messages()
            .iter()
            .filter(|m| m.contains("tether.length"))
            .count()
    };
    assert_eq!(warned(&c), 1, "{:?}", c.messages());
    // Real input again: the path is still tracked from s* = 0.1.
    set_on_path(&mut c, 0.1002);
    c.step(0.03, 0.01).unwrap();
    assert!(!c.get_boolean("status.safe_mode").unwrap());
    assert!((c.get_real("path.s").unwrap() - 0.1002).abs() < 1e-4);
    assert!(commands(&mut c).iter().all(|x| x.is_finite()));
}

#[test]
fn nan_state_is_rejected_by_the_layer() {
    let mut c = controller();
    c.init(0.0).unwrap();
    let e = c.set_real("kite.vx", f64::NAN).unwrap_err();
    assert_eq!(e.status, Status::Error);
    assert!(commands(&mut c).iter().all(|x| x.is_finite()));
}

#[test]
fn kite_at_the_winch_gets_the_safe_command_naming_it() {
    let mut c = controller();
    c.init(0.0).unwrap();
    for n in ["kite.x", "kite.y", "kite.z"] {
        c.set_real(n, 0.0).unwrap();
    }
    c.step(0.0, 0.01).unwrap();
    assert_safe_command(&mut c);
    assert!(
        c.messages().iter().any(|m| m.contains("kite.x/y/z")),
        "{:?}",
        c.messages()
    );
}

#[test]
fn kite_behind_the_winch_gets_the_safe_command_then_recovers() {
    let mut c = controller();
    c.init(0.0).unwrap();
    set_on_path(&mut c, 0.1);
    c.step(0.0, 0.01).unwrap();
    // Upstream of the winch: more than 90 deg from the figure-8's centre.
    c.set_real("kite.x", -50.0).unwrap();
    c.set_real("kite.z", 10.0).unwrap();
    c.step(0.01, 0.01).unwrap();
    assert!(c.get_boolean("status.safe_mode").unwrap());
    assert_eq!(commands(&mut c), [0.0, 0.0, 0.0, 0.0]);
    assert_eq!(c.get_integer("spool.mode").unwrap(), 0);
    assert!(c.messages().iter().any(|m| m.contains("behind the winch")));
    // Back on the path elsewhere: found by the global search.
    set_on_path(&mut c, 0.6);
    c.step(0.02, 0.01).unwrap();
    assert!(!c.get_boolean("status.safe_mode").unwrap());
    assert!((c.get_real("path.s").unwrap() - 0.6).abs() < 1e-4);
}

#[test]
fn bad_parameters_are_errors_naming_them() {
    let mut c = controller();
    c.set_real("spool.centre", 0.6).unwrap();
    let e = c.init(0.0).unwrap_err();
    assert!(e.message.contains("spool.centre"), "{}", e.message);
    let mut c = controller();
    c.set_string("vehicle.surface_file", "/nonexistent/table.csv")
        .unwrap();
    let e = c.init(0.0).unwrap_err();
    assert!(
        e.message.contains("vehicle.surface_file") && e.message.contains("nonexistent"),
        "{}",
        e.message
    );
}

/// How a master drives one communication point (the sample computed for
/// the feed-through outputs is reused by the step only if nothing changed).
#[derive(Clone, Copy, Debug)]
enum Pattern {
    /// Save and restore the FMU state (which drops any sample kept for
    /// reuse), set the inputs, step: every sample computed afresh.
    Fresh,
    /// Set the inputs, step, read.
    StepOnly,
    /// Set, read the commands (twice), step: the step reuses the sample.
    GetThenStep,
    /// Set other inputs, read, set the real ones, read, step.
    SetTwice,
    /// Set, read, then change a tunable parameter before the step.
    TuneAfterGet,
    /// Change the parameter first, then set, read, step.
    TuneBeforeGet,
}

/// 600 samples along the path through `pattern`; the outputs after every
/// step. From sample 300 on, the roll channel's derivative filter
/// `moment.roll.tau` is 0.1 s (default 0.05) in the Tune* patterns (a parameter that
/// enters the memory, the filter state, at the very sample).
fn drive(pattern: Pattern) -> Vec<Vec<f64>> {
    let mut c = controller();
    c.init(0.0).unwrap();
    (0..600)
        .map(|k| {
            let s = (0.1 + 0.002 * k as f64).fract();
            let tune = k == 300;
            match pattern {
                Pattern::Fresh => {
                    let state = c.serialize_state().unwrap();
                    c.restore_state(&state).unwrap();
                    set_on_path(&mut c, s);
                }
                Pattern::StepOnly => set_on_path(&mut c, s),
                Pattern::GetThenStep => {
                    set_on_path(&mut c, s);
                    commands(&mut c);
                    commands(&mut c);
                }
                Pattern::SetTwice => {
                    set_on_path(&mut c, (s + 0.01).fract());
                    commands(&mut c);
                    set_on_path(&mut c, s);
                    commands(&mut c);
                }
                Pattern::TuneAfterGet => {
                    set_on_path(&mut c, s);
                    commands(&mut c);
                    if tune {
                        c.set_real("moment.roll.tau", 0.1).unwrap();
                    }
                }
                Pattern::TuneBeforeGet => {
                    if tune {
                        c.set_real("moment.roll.tau", 0.1).unwrap();
                    }
                    set_on_path(&mut c, s);
                    commands(&mut c);
                }
            }
            c.step(0.01 * k as f64, 0.01).unwrap();
            all_outputs(&mut c)
        })
        .collect()
}

#[test]
fn the_masters_call_pattern_does_not_change_the_results() {
    let reference = drive(Pattern::Fresh);
    assert!(
        reference.last().unwrap()[OUTPUTS.len() + 11] >= 1.0,
        "no lap"
    );
    for p in [Pattern::StepOnly, Pattern::GetThenStep, Pattern::SetTwice] {
        // Bit for bit: the step commits the very sample of these inputs.
        assert!(drive(p) == reference, "{p:?}");
    }
    let tuned = drive(Pattern::TuneBeforeGet);
    assert!(drive(Pattern::TuneAfterGet) == tuned);
    // The parameter took effect at sample 300, not before.
    assert!(tuned[..300] == reference[..300] && tuned[301] != reference[301]);
}
