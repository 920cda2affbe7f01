//! Variable declarations: the one source of truth for an FMU's interface.
//!
//! A model declares its variables once, in [`crate::Model::new`], through a
//! [`Declarations`] builder. From that list the layer derives the value
//! references, the start values, the `modelDescription.xml`, the generated
//! documentation and every check on `fmi2Set*`/`fmi2Get*`. Parameters are
//! best declared as fields of a struct with `#[derive(Variables)]`
//! ([`crate::params`]): one place per parameter for all of that.
//!
//! Value references are global (unique across all base types) and equal the
//! 0-based declaration order, so `ScalarVariable` number `vr + 1` in the XML
//! is the variable with reference `vr`.

use serde::{Deserialize, Serialize};
use std::ops::{Index, IndexMut};

pub use fmi2_types::{Causality, Initial, Variability};

/// The four FMI 2.0 base types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
}

impl Kind {
    pub fn xml_name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
}

/// Start value of a variable.
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// Handle of a Real variable: its value reference and its slot in [`Values`].
/// Handles do not serialize: an FMU state that carried them would let
/// changed bytes index anywhere; a model declares again to get them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Real {
    pub vr: u32,
    slot: u32,
}
/// Handle of an Integer variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Int {
    pub vr: u32,
    slot: u32,
}
/// Handle of a Boolean variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Bool {
    pub vr: u32,
    slot: u32,
}
/// Handle of a String variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Str {
    pub vr: u32,
    slot: u32,
}

/// Anything that names a variable (used for output dependencies).
pub trait VarRef {
    fn vr(&self) -> u32;
}
macro_rules! impl_varref {
    ($($t:ty),*) => {$(impl VarRef for $t { fn vr(&self) -> u32 { self.vr } })*};
}
impl_varref!(Real, Int, Bool, Str);

/// One declared scalar variable.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub kind: Kind,
    /// Index into the per-kind value array.
    pub slot: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Option<Start>,
    pub unit: Option<String>,
    pub description: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For outputs: the inputs they depend on directly within a communication
    /// point (`None` = not declared: depends on all inputs).
    pub dependencies: Option<Vec<u32>>,
}

impl Variable {
    /// May the master set this variable in `phase`? (FMI 2.0.4, 4.2.4, the
    /// footnotes of the `fmi2SetXXX` row.)
    pub fn settable_in(&self, phase: SetPhase) -> bool {
        if self.variability == Variability::Constant {
            return false;
        }
        // Inputs carry no `initial` attribute but must have a start value, so
        // like `exact` variables they may be set before initialization.
        let has_start = matches!(self.initial, Some(Initial::Exact) | Some(Initial::Approx))
            || self.causality == Causality::Input;
        match phase {
            SetPhase::Instantiated => has_start,
            SetPhase::Initialization => {
                self.initial == Some(Initial::Exact) || self.causality == Causality::Input
            }
            SetPhase::Stepping => {
                self.causality == Causality::Input
                    || (self.causality == Causality::Parameter
                        && self.variability == Variability::Tunable)
            }
        }
    }
}

/// The phases with different rules for `fmi2SetXXX`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetPhase {
    Instantiated,
    Initialization,
    Stepping,
}

impl SetPhase {
    #[inline]
    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// What the `fmi2Get*`/`fmi2Set*` hot path needs of one variable, packed
/// into 24 bytes and indexed by value reference, so that checking a value
/// reference is one bounds check and one load (the full [`Variable`], with
/// its name for the messages, is only read when a check fails).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Access {
    pub(crate) kind: Kind,
    /// Bit `SetPhase as u8` set: [`Variable::settable_in`] that phase.
    settable: u8,
    pub(crate) slot: u32,
    /// [`Variable::min`] / [`Variable::max`], -inf / inf when absent.
    min: f64,
    max: f64,
}

impl Access {
    fn of(v: &Variable) -> Self {
        let phases = [
            SetPhase::Instantiated,
            SetPhase::Initialization,
            SetPhase::Stepping,
        ];
        Access {
            kind: v.kind,
            settable: phases
                .iter()
                .filter(|p| v.settable_in(**p))
                .fold(0, |acc, p| acc | p.bit()),
            slot: v.slot,
            min: v.min.unwrap_or(f64::NEG_INFINITY),
            max: v.max.unwrap_or(f64::INFINITY),
        }
    }

    #[inline]
    pub(crate) fn settable_in(&self, phase: SetPhase) -> bool {
        self.settable & phase.bit() != 0
    }

    /// `x` is finite and inside [min, max] (the range check of a set).
    #[inline]
    pub(crate) fn accepts(&self, x: f64) -> bool {
        x.is_finite() && x >= self.min && x <= self.max
    }
}

/// The builder a model declares its variables with.
#[derive(Clone, Debug, Default)]
pub struct Declarations {
    vars: Vec<Variable>,
    counts: [u32; 4],
    /// [`Access`] of every variable, by value reference.
    access: Vec<Access>,
    /// Slots of the Real outputs, in value-reference order (the values
    /// checked for NaN/inf after every step).
    real_outputs: Vec<u32>,
}

impl Declarations {
    pub fn new() -> Self {
        Self::default()
    }

    /// All variables in value-reference order.
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// The variable with value reference `vr`, if any.
    pub fn get(&self, vr: u32) -> Option<&Variable> {
        self.vars.get(vr as usize)
    }

    /// The hot-path view of the variable with value reference `vr`, if any.
    #[inline]
    pub(crate) fn access(&self, vr: u32) -> Option<&Access> {
        self.access.get(vr as usize)
    }

    /// Slots of the Real outputs, in value-reference order.
    #[inline]
    pub(crate) fn real_output_slots(&self) -> &[u32] {
        &self.real_outputs
    }

    /// Look a variable up by name (linear; for tools and tests, not hot paths).
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// Start a Real variable.
    pub fn real(&mut self, name: &str) -> RealBuilder<'_> {
        RealBuilder {
            b: self.begin(name, Kind::Real),
        }
    }
    /// Start an Integer variable.
    pub fn integer(&mut self, name: &str) -> IntBuilder<'_> {
        IntBuilder {
            b: self.begin(name, Kind::Integer),
        }
    }
    /// Start a Boolean variable.
    pub fn boolean(&mut self, name: &str) -> BoolBuilder<'_> {
        BoolBuilder {
            b: self.begin(name, Kind::Boolean),
        }
    }
    /// Start a String variable.
    pub fn string(&mut self, name: &str) -> StrBuilder<'_> {
        StrBuilder {
            b: self.begin(name, Kind::String),
        }
    }

    fn begin(&mut self, name: &str, kind: Kind) -> Builder<'_> {
        assert!(
            self.vars.iter().all(|v| v.name != name),
            "variable `{name}` declared twice"
        );
        let vr = self.vars.len() as u32;
        let slot = self.counts[kind as usize];
        Builder {
            decl: self,
            var: Variable {
                name: name.to_string(),
                vr,
                kind,
                slot,
                causality: Causality::Local,
                variability: if kind == Kind::Real {
                    Variability::Continuous
                } else {
                    Variability::Discrete
                },
                initial: Some(Initial::Calculated),
                start: None,
                unit: None,
                description: String::new(),
                min: None,
                max: None,
                dependencies: None,
            },
        }
    }

    /// Fresh value storage holding every start value (zero/empty where none).
    pub fn start_values(&self) -> Values {
        let mut v = Values {
            reals: vec![0.0; self.counts[0] as usize],
            ints: vec![0; self.counts[1] as usize],
            bools: vec![false; self.counts[2] as usize],
            strings: vec![String::new(); self.counts[3] as usize],
        };
        for var in &self.vars {
            let s = var.slot as usize;
            match &var.start {
                Some(Start::Real(x)) => v.reals[s] = *x,
                Some(Start::Integer(x)) => v.ints[s] = *x,
                Some(Start::Boolean(x)) => v.bools[s] = *x,
                Some(Start::String(x)) => v.strings[s] = x.clone(),
                None => {}
            }
        }
        v
    }

    /// The value reference of variable `name`, for declaring dependencies
    /// (panics when there is none: a model's declarations are fixed, so its
    /// first test finds the mistake).
    pub fn vr_of(&self, name: &str) -> u32 {
        match self.by_name(name) {
            Some(v) => v.vr,
            None => panic!("no variable `{name}` declared"),
        }
    }

    /// Output `vr` depends directly on the inputs `inputs` only (value
    /// references; empty: on none), FMI 2.0 section 2.2.8.
    pub fn set_dependencies(&mut self, vr: u32, inputs: &[u32]) {
        let not_input = inputs
            .iter()
            .find(|&&i| self.get(i).is_none_or(|v| v.causality != Causality::Input));
        let v = &mut self.vars[vr as usize];
        assert!(
            v.causality == Causality::Output,
            "variable `{}`: only outputs declare dependencies",
            v.name
        );
        assert!(
            not_input.is_none(),
            "variable `{}`: depends on {not_input:?}, which is not an input",
            v.name
        );
        v.dependencies = Some(inputs.to_vec());
    }

    /// Number of variables of each kind (Real, Integer, Boolean, String).
    pub fn counts(&self) -> [u32; 4] {
        self.counts
    }
}

/// Common part of the typed builders.
pub struct Builder<'a> {
    decl: &'a mut Declarations,
    var: Variable,
}

impl Builder<'_> {
    fn finish(self) -> (u32, u32) {
        let Builder { decl, var } = self;
        check_consistency(&var);
        let out = (var.vr, var.slot);
        decl.counts[var.kind as usize] += 1;
        decl.access.push(Access::of(&var));
        if var.kind == Kind::Real && var.causality == Causality::Output {
            decl.real_outputs.push(var.slot);
        }
        decl.vars.push(var);
        out
    }
}

/// Reject declarations that FMI 2.0 forbids (a programming error of the model,
/// found by its first test, hence a panic).
fn check_consistency(v: &Variable) {
    let bad = |why: &str| panic!("variable `{}`: {why}", v.name);
    match v.causality {
        Causality::Parameter | Causality::Input if v.start.is_none() => bad("needs a start value"),
        Causality::Output | Causality::CalculatedParameter
            if v.start.is_some() && v.initial == Some(Initial::Calculated) =>
        {
            bad("a calculated variable has no start value")
        }
        _ => {}
    }
    if v.kind != Kind::Real && v.variability == Variability::Continuous {
        bad("only Real variables can be continuous");
    }
    if v.dependencies.is_some() && v.causality != Causality::Output {
        bad("only outputs declare dependencies");
    }
    if let (Some(Start::Real(x)), lo, hi) = (&v.start, v.min, v.max) {
        if lo.is_some_and(|lo| *x < lo) || hi.is_some_and(|hi| *x > hi) {
            bad("start value outside [min, max]");
        }
    }
}

macro_rules! typed_builder {
    ($builder:ident, $handle:ident, $start:ident, $ty:ty) => {
        /// Builder of one variable; finish with `.build()`.
        pub struct $builder<'a> {
            b: Builder<'a>,
        }
        impl<'a> $builder<'a> {
            /// A parameter (fixed unless [`Self::tunable`]) with its default.
            pub fn parameter(mut self, start: $ty) -> Self {
                self.b.var.causality = Causality::Parameter;
                self.b.var.variability = Variability::Fixed;
                self.b.var.initial = Some(Initial::Exact);
                self.b.var.start = Some(Start::$start(start.into()));
                self
            }
            /// An input with its start value.
            pub fn input(mut self, start: $ty) -> Self {
                self.b.var.causality = Causality::Input;
                self.b.var.initial = None;
                self.b.var.start = Some(Start::$start(start.into()));
                self
            }
            /// An output, computed by the model (initial = calculated).
            pub fn output(mut self) -> Self {
                self.b.var.causality = Causality::Output;
                self.b.var.initial = Some(Initial::Calculated);
                self
            }
            /// A parameter the model computes from other parameters.
            pub fn calculated_parameter(mut self) -> Self {
                self.b.var.causality = Causality::CalculatedParameter;
                self.b.var.variability = Variability::Fixed;
                self.b.var.initial = Some(Initial::Calculated);
                self
            }
            /// A parameter the master may change between steps.
            pub fn tunable(mut self) -> Self {
                self.b.var.variability = Variability::Tunable;
                self
            }
            /// A variable that changes only at communication points.
            pub fn discrete(mut self) -> Self {
                self.b.var.variability = Variability::Discrete;
                self
            }
            pub fn description(mut self, text: &str) -> Self {
                self.b.var.description = text.to_string();
                self
            }
            /// The outputs's direct dependencies on inputs (empty = none).
            pub fn depends_on(mut self, inputs: &[&dyn VarRef]) -> Self {
                self.b.var.dependencies = Some(inputs.iter().map(|v| v.vr()).collect());
                self
            }
            pub fn build(self) -> $handle {
                let (vr, slot) = self.b.finish();
                $handle { vr, slot }
            }
        }
    };
}
typed_builder!(RealBuilder, Real, Real, f64);
typed_builder!(IntBuilder, Int, Integer, i32);
typed_builder!(BoolBuilder, Bool, Boolean, bool);
typed_builder!(StrBuilder, Str, String, &str);

impl RealBuilder<'_> {
    /// SI unit, one of [`crate::units::KNOWN`].
    pub fn unit(mut self, unit: &str) -> Self {
        assert!(
            crate::units::base_units(unit).is_some(),
            "variable `{}`: unit `{unit}` is not in fmi_export::units::KNOWN",
            self.b.var.name
        );
        self.b.var.unit = Some(unit.to_string());
        self
    }
    pub fn min(mut self, min: f64) -> Self {
        self.b.var.min = Some(min);
        self
    }
    pub fn max(mut self, max: f64) -> Self {
        self.b.var.max = Some(max);
        self
    }
}

impl IntBuilder<'_> {
    pub fn min(mut self, min: i32) -> Self {
        self.b.var.min = Some(min as f64);
        self
    }
    pub fn max(mut self, max: i32) -> Self {
        self.b.var.max = Some(max as f64);
        self
    }
}

/// The values of all variables of one instance, indexed by handle.
///
/// `values[handle]` reads or writes a Real, Integer or Boolean; strings are
/// read with [`Values::string`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Values {
    reals: Vec<f64>,
    ints: Vec<i32>,
    bools: Vec<bool>,
    strings: Vec<String>,
}

impl Values {
    pub fn string(&self, h: Str) -> &str {
        &self.strings[h.slot as usize]
    }
    pub fn set_string(&mut self, h: Str, value: &str) {
        self.strings[h.slot as usize] = value.to_string();
    }
    #[inline]
    pub(crate) fn real_slot(&self, slot: u32) -> f64 {
        self.reals[slot as usize]
    }
    #[inline]
    pub(crate) fn set_real_slot(&mut self, slot: u32, x: f64) {
        self.reals[slot as usize] = x;
    }
    #[inline]
    pub(crate) fn int_slot(&self, slot: u32) -> i32 {
        self.ints[slot as usize]
    }
    #[inline]
    pub(crate) fn set_int_slot(&mut self, slot: u32, x: i32) {
        self.ints[slot as usize] = x;
    }
    #[inline]
    pub(crate) fn bool_slot(&self, slot: u32) -> bool {
        self.bools[slot as usize]
    }
    #[inline]
    pub(crate) fn set_bool_slot(&mut self, slot: u32, x: bool) {
        self.bools[slot as usize] = x;
    }
    pub(crate) fn string_slot(&self, slot: u32) -> &str {
        &self.strings[slot as usize]
    }
    pub(crate) fn set_string_slot(&mut self, slot: u32, x: String) {
        self.strings[slot as usize] = x;
    }
    /// Same shape as the storage `decl` creates (used to reject foreign states).
    pub(crate) fn matches(&self, decl: &Declarations) -> bool {
        let c = decl.counts();
        self.reals.len() == c[0] as usize
            && self.ints.len() == c[1] as usize
            && self.bools.len() == c[2] as usize
            && self.strings.len() == c[3] as usize
    }
}

impl Index<Real> for Values {
    type Output = f64;
    #[inline]
    fn index(&self, h: Real) -> &f64 {
        &self.reals[h.slot as usize]
    }
}
impl IndexMut<Real> for Values {
    #[inline]
    fn index_mut(&mut self, h: Real) -> &mut f64 {
        &mut self.reals[h.slot as usize]
    }
}
impl Index<Int> for Values {
    type Output = i32;
    #[inline]
    fn index(&self, h: Int) -> &i32 {
        &self.ints[h.slot as usize]
    }
}
impl IndexMut<Int> for Values {
    #[inline]
    fn index_mut(&mut self, h: Int) -> &mut i32 {
        &mut self.ints[h.slot as usize]
    }
}
impl Index<Bool> for Values {
    type Output = bool;
    #[inline]
    fn index(&self, h: Bool) -> &bool {
        &self.bools[h.slot as usize]
    }
}
impl IndexMut<Bool> for Values {
    #[inline]
    fn index_mut(&mut self, h: Bool) -> &mut bool {
        &mut self.bools[h.slot as usize]
    }
}
