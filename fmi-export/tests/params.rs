//! `#[derive(Variables)]`: declaration order, names, starts, units,
//! ranges, descriptions, the read and the checks.

use fmi_export::params::{declarations_of, IntEnum, Scope};
use fmi_export::vars::{Start, Variability};
use fmi_export::{Block, Declarations, Kind, Variables};

#[derive(Clone, Copy, Debug, PartialEq)]
enum Mode {
    Slow = 0,
    Fast = 1,
}

impl IntEnum for Mode {
    fn code(self) -> i32 {
        self as i32
    }
    fn from_code(code: i32) -> Option<Self> {
        [Mode::Slow, Mode::Fast]
            .into_iter()
            .find(|m| m.code() == code)
    }
    fn codes() -> &'static str {
        "0 (slow) or 1 (fast)"
    }
}

fn positive(v: f64) -> Result<(), String> {
    match v > 0.0 {
        true => Ok(()),
        false => Err("must be > 0".into()),
    }
}

#[derive(Clone, Debug, PartialEq, Variables)]
#[vars(validate = Gains::ordered)]
struct Gains {
    /// gain on {label}
    #[var(name = "kp", unit = "N.m", default = 1.0, tunable, check = positive)]
    kp: f64,
    /// upper clip
    #[var(name = "top", default = 2.0)]
    top: f64,
}

impl Gains {
    fn ordered(&self, scope: &Scope) -> Result<(), String> {
        match self.kp <= self.top {
            true => Ok(()),
            false => Err(format!(
                "{} must be <= {}",
                scope.name(Self::KP),
                scope.name(Self::TOP)
            )),
        }
    }
}

#[derive(Clone, Debug, PartialEq, Variables)]
struct Top {
    /// a length
    #[var(name = "a.length", unit = "m", default = 3.5, min = 0.0, max = 10.0)]
    length: f64,
    /// how many
    #[var(name = "a.count", default = 4usize, min = 1, max = 9)]
    count: usize,
    #[var(nested, prefix = "pid.roll", label = "roll", default = Gains { kp: 5.0, top: 6.0 })]
    roll: Gains,
    #[var(nested, prefix = "pid", names = ["x", "y"])]
    axes: [Gains; 2],
    /// mode
    #[var(name = "a.mode", default = Mode::Fast)]
    mode: Mode,
    /// on?
    #[var(name = "a.on", default = true)]
    on: bool,
    /// file
    #[var(name = "a.file", default = "f.csv")]
    file: String,
}

#[test]
fn declares_in_field_order_with_names_starts_and_attributes() {
    let d = declarations_of::<Top>();
    let names: Vec<_> = d.variables().iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "a.length",
            "a.count",
            "pid.roll.kp",
            "pid.roll.top",
            "pid.x.kp",
            "pid.x.top",
            "pid.y.kp",
            "pid.y.top",
            "a.mode",
            "a.on",
            "a.file"
        ]
    );
    let v = |n: &str| d.by_name(n).unwrap();
    assert_eq!(v("a.length").start, Some(Start::Real(3.5)));
    assert_eq!(v("a.length").unit.as_deref(), Some("m"));
    assert_eq!(
        (v("a.length").min, v("a.length").max),
        (Some(0.0), Some(10.0))
    );
    assert_eq!(v("a.count").kind, Kind::Integer);
    assert_eq!(v("a.count").max, Some(9.0));
    assert_eq!(v("pid.roll.kp").start, Some(Start::Real(5.0)));
    assert_eq!(v("pid.roll.kp").description, "gain on roll");
    assert_eq!(v("pid.y.kp").description, "gain on y");
    assert_eq!(v("pid.roll.kp").variability, Variability::Tunable);
    assert_eq!(v("pid.roll.top").variability, Variability::Fixed);
    assert_eq!(v("pid.roll.top").unit, None);
    assert_eq!(v("a.mode").start, Some(Start::Integer(1)));
    assert_eq!(v("a.file").start, Some(Start::String("f.csv".into())));
}

#[test]
fn by_kind_puts_every_real_first() {
    let mut d = Declarations::new();
    Block::<Top>::declare_by_kind(&mut d);
    let kinds: Vec<_> = d.variables().iter().map(|v| v.kind).collect();
    let mut sorted = kinds.clone();
    sorted.sort_by_key(|k| *k as u8);
    assert_eq!(kinds, sorted);
    assert_eq!(d.variables()[7].name, "a.count");
}

#[test]
fn reads_back_what_was_declared_after_other_variables() {
    let mut d = Declarations::new();
    d.real("before").input(0.0).build();
    d.integer("before.n").input(0).build();
    let want = Top {
        length: 1.25,
        count: 7,
        axes: [Gains { kp: 0.5, top: 1.0 }, Gains { kp: 2.0, top: 3.0 }],
        mode: Mode::Slow,
        on: false,
        file: "g.csv".into(),
        ..Top::default()
    };
    let b = Block::declare_with(&mut d, &want);
    assert_eq!(b.read(&d.start_values()).unwrap(), want);
    let mut d = Declarations::new();
    let b = Block::<Top>::declare_by_kind(&mut d);
    assert_eq!(b.read(&d.start_values()).unwrap(), Top::default());
}

#[test]
fn checks_name_the_variable() {
    let bad = |t: Top| {
        let mut d = Declarations::new();
        Block::declare_with(&mut d, &t)
            .read(&d.start_values())
            .unwrap_err()
    };
    let mut t = Top::default();
    t.axes[1].kp = -1.0;
    assert_eq!(bad(t), "pid.y.kp = -1: must be > 0");
    let mut t = Top::default();
    t.roll.top = 1.0;
    assert_eq!(bad(t), "pid.roll.kp must be <= pid.roll.top");
}
