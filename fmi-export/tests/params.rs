//! `#[derive(Variables)]`: declaration order, names, starts, units,
//! ranges, descriptions, the read and the checks.

use fmi_export::checks::positive;
use fmi_export::params::{declarations_of, IntEnum, Scope};
use fmi_export::vars::{Causality, Start, Variability};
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

/// A point `p[i].*` of an indexed array; `{i}` in a description reads `i`.
#[derive(Clone, Debug, PartialEq, Variables)]
struct Point {
    /// point {i} ({label}), x
    #[var(name = "x", unit = "m")]
    x: f64,
    /// point {i} ({label}), y
    #[var(name = "y", unit = "m")]
    y: f64,
}

/// Inputs with a scalar array, an indexed array, and fields called like
/// the generated code's own locals.
#[derive(Clone, Debug, PartialEq, Variables)]
struct In {
    /// force along {label}
    #[var(names = ["f.x", "f.z"], labels = ["x", "z"], unit = "N", default = [1.0, 2.0])]
    force: [f64; 2],
    #[var(nested, prefix = "p", indexed, label = "query")]
    points: [Point; 3],
    /// a local's name
    #[var(name = "c", default = 4)]
    c: i32,
    /// another
    #[var(name = "scope", default = true)]
    scope: bool,
}

/// Outputs of every base type.
#[derive(Clone, Debug, PartialEq, Variables)]
struct Out {
    /// y
    #[var(name = "y", unit = "m")]
    y: f64,
    /// count
    #[var(name = "n")]
    n: i32,
    /// flag
    #[var(name = "ok")]
    ok: bool,
    /// text
    #[var(name = "tag")]
    tag: String,
}

/// Declares two of `Top`'s variables again, as `Top` does.
#[derive(Clone, Debug, PartialEq, Variables)]
struct Subset {
    #[var(like = Top.length)]
    length: f64,
    #[var(like = Top.file)]
    file: String,
}

#[test]
fn inputs_and_outputs_are_declared_read_and_written_in_field_order() {
    let mut d = Declarations::new();
    let inputs = Block::<In>::inputs(&mut d);
    let deps: Vec<u32> = inputs.vrs().collect();
    let outputs = Block::<Out>::outputs(&mut d, &deps[..1]);
    d.set_dependencies(d.vr_of("tag"), &[]);
    let names: Vec<_> = d.variables().iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "f.x", "f.z", "p[1].x", "p[1].y", "p[2].x", "p[2].y", "p[3].x", "p[3].y", "c", "scope",
            "y", "n", "ok", "tag"
        ]
    );
    assert_eq!((inputs.vrs(), outputs.vrs()), (0..10, 10..14));
    let v = |n: &str| d.by_name(n).unwrap();
    assert_eq!(v("f.z").description, "force along z");
    assert_eq!(v("f.z").start, Some(Start::Real(2.0)));
    assert_eq!(v("p[2].y").description, "point 2 (query), y");
    assert_eq!(v("c").causality, Causality::Input);
    assert_eq!(v("y").causality, Causality::Output);
    assert_eq!(
        (v("y").start.clone(), v("y").unit.as_deref()),
        (None, Some("m"))
    );
    assert_eq!(v("n").dependencies, Some(vec![0]));
    assert_eq!(v("tag").dependencies, Some(vec![]));

    let mut values = d.start_values();
    assert_eq!(inputs.read(&values).unwrap(), In::default());
    let out = Out {
        y: 2.5,
        n: -3,
        ok: true,
        tag: "t".into(),
    };
    outputs.write(&mut values, &out);
    assert_eq!(outputs.read(&values).unwrap(), out);
    assert_eq!(
        inputs.read(&values).unwrap(),
        In::default(),
        "inputs untouched"
    );
}

#[test]
fn a_like_field_is_the_other_structs_declaration() {
    let d = declarations_of::<Subset>();
    let top = declarations_of::<Top>();
    for name in ["a.length", "a.file"] {
        let (a, b) = (d.by_name(name).unwrap(), top.by_name(name).unwrap());
        assert_eq!(
            (&a.description, &a.unit, a.min, a.max, &a.start),
            (&b.description, &b.unit, b.min, b.max, &b.start)
        );
    }
}

#[test]
fn a_prefix_applies_to_declarations_and_messages() {
    let mut d = Declarations::new();
    let b = Block::<Gains>::declare_under(&mut d, "pid.pitch");
    assert_eq!(d.variables()[0].name, "pid.pitch.kp");
    let mut bad = d.start_values();
    Block::<Gains>::declare_under(&mut Declarations::new(), "pid.pitch")
        .write(&mut bad, &Gains { kp: -1.0, top: 2.0 });
    assert_eq!(b.read(&bad).unwrap_err(), "pid.pitch.kp = -1: must be > 0");
}

#[test]
#[should_panic(expected = "only outputs declare dependencies")]
fn dependencies_of_a_non_output_are_a_declaration_error() {
    let mut d = Declarations::new();
    Block::<In>::inputs(&mut d);
    d.set_dependencies(0, &[]);
}

fmi_export::string_enum! {
    /// A choice carried by a String variable.
    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Shape {
        Round = "round",
        Flat = "flat",
    }
}

#[derive(Clone, Debug, PartialEq, Variables)]
struct Choice {
    /// shape
    #[var(name = "shape", default = Shape::Flat)]
    shape: Shape,
}

#[test]
fn a_string_enum_is_a_string_variable_read_into_its_value() {
    let mut d = Declarations::new();
    let b = Block::<Choice>::declare(&mut d);
    let v = d.by_name("shape").unwrap();
    assert_eq!(
        (v.kind, v.start.clone()),
        (Kind::String, Some(Start::String("flat".into())))
    );
    let mut values = d.start_values();
    assert_eq!(b.read(&values).unwrap().shape, Shape::Flat);
    b.write(
        &mut values,
        &Choice {
            shape: Shape::Round,
        },
    );
    assert_eq!(b.read(&values).unwrap().shape, Shape::Round);
}
