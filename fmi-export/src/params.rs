//! Variable structs: each variable written once, as a field of a plain
//! struct with `#[derive(Variables)]` (see `fmi_export_derive`), and the
//! declaration, the start value, the typed read and write and the checks
//! all come from that field.
//!
//! A model declares a struct in [`crate::Model::new`] as parameters
//! ([`Block::declare`]), inputs ([`Block::inputs`]) or outputs
//! ([`Block::outputs`]), reads it back, checked, with [`Block::read`] and
//! writes outputs with [`Block::write`]. The block is two counters: a
//! struct's variables are declared in one go, so its values sit in
//! consecutive slots of each base type (and take consecutive value
//! references), and a read or write walks the fields in the order the
//! declaration did. A block costs nothing to keep, holds no handle per
//! variable, and is the same for every instance of a model.

use crate::vars::{Causality, Declarations, Kind, Values};
use std::marker::PhantomData;
use std::ops::Range;

pub use fmi_export_derive::Variables;

/// Where a struct's variables sit: the prefix of their names, the text of
/// `{label}` (and the index `{i}`) in their descriptions, their causality
/// and which base type is being declared. A chain of borrowed parts, so
/// that reading a block allocates nothing (the full name is built only for
/// a declaration or a message).
#[derive(Clone, Copy, Debug)]
pub struct Scope<'a> {
    parent: Option<&'a Scope<'a>>,
    prefix: &'a str,
    element: &'a str,
    /// Element `i` of an indexed array: named `prefix[i]`.
    index: Option<usize>,
    label: &'a str,
    causality: Causality,
    only: Option<Kind>,
}

impl Default for Scope<'_> {
    fn default() -> Self {
        Scope::of(Causality::Parameter, None)
    }
}

impl<'a> Scope<'a> {
    fn of(causality: Causality, only: Option<Kind>) -> Self {
        Scope {
            parent: None,
            prefix: "",
            element: "",
            index: None,
            label: "",
            causality,
            only,
        }
    }
    /// The full name of `name` under this scope's prefix.
    pub fn name(&self, name: &str) -> String {
        let mut parts = vec![name.to_string()];
        let mut s = Some(self);
        while let Some(x) = s {
            match x.index {
                Some(i) => parts.push(format!("{}[{i}]", x.prefix)),
                None => parts.extend([x.element.to_string(), x.prefix.to_string()]),
            }
            s = x.parent;
        }
        let parts: Vec<String> = parts.into_iter().rev().filter(|p| !p.is_empty()).collect();
        parts.join(".")
    }
    /// `text` with `{label}` and `{i}` (the nearest array index) replaced.
    pub fn describe(&self, text: &str) -> String {
        let text = text.replace("{label}", self.label);
        match self.nearest_index() {
            Some(i) => text.replace("{i}", &i.to_string()),
            None => text,
        }
    }
    fn nearest_index(&self) -> Option<usize> {
        let mut s = Some(self);
        while let Some(x) = s {
            if x.index.is_some() {
                return x.index;
            }
            s = x.parent;
        }
        None
    }
    pub fn label(&self) -> &'a str {
        self.label
    }
    /// The causality of the variables declared in this scope.
    pub fn causality(&self) -> Causality {
        self.causality
    }
    /// A nested struct's scope: under `prefix.element`, with `label`.
    pub fn nested<'b>(&'b self, prefix: &'b str, element: &'b str, label: &'b str) -> Scope<'b> {
        Scope {
            parent: Some(self),
            prefix,
            element,
            index: None,
            label,
            ..*self
        }
    }
    /// Element `index` of an indexed array of structs: under
    /// `prefix[index]`, with `label` (whose `{i}` reads `index`).
    pub fn indexed<'b>(&'b self, prefix: &'b str, index: usize, label: &'b str) -> Scope<'b> {
        Scope {
            index: Some(index),
            ..self.nested(prefix, "", label)
        }
    }
    /// Does this pass declare variables of base type `kind`?
    pub fn declares(&self, kind: Kind) -> bool {
        match self.only {
            Some(k) => k == kind,
            None => true,
        }
    }
}

/// What the field's attributes say about one scalar variable.
pub struct Spec<'a> {
    pub name: &'a str,
    pub description: &'a str,
    /// Empty: no unit.
    pub unit: &'a str,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub tunable: bool,
    /// Parameter, input (`self` is the start) or output (no start).
    pub causality: Causality,
}

/// A field type that is one FMI variable.
pub trait Scalar: Sized {
    const KIND: Kind;
    /// Declare the variable, `self` holding its start value.
    fn declare(&self, d: &mut Declarations, spec: &Spec);
    /// The next value of this base type; `scope` and `name` for the
    /// message when the value does not fit the type.
    fn read(c: &mut Cursor, scope: &Scope, name: &str) -> Result<Self, String>;
    /// Write `self` as the next value of this base type.
    fn write(&self, w: &mut Writer);
}

/// A struct of variables (implemented by `#[derive(Variables)]`).
pub trait Variables: Sized {
    /// Declare every variable in field order, `self` holding the starts.
    fn declare_in(&self, d: &mut Declarations, scope: &Scope);
    /// Read the values back in the same order.
    fn read_in(c: &mut Cursor, scope: &Scope) -> Result<Self, String>;
    /// Write the values in the same order.
    fn write_in(&self, w: &mut Writer);
    /// The field checks and the struct's `validate`, nested ones included.
    fn check_in(&self, scope: &Scope) -> Result<(), String>;
}

/// An enum carried by an Integer variable.
pub trait IntEnum: Sized + Copy {
    fn code(self) -> i32;
    fn from_code(code: i32) -> Option<Self>;
    /// The codes for the message of a bad value, e.g. `0 (ROS2), 1 (RK4)`.
    fn codes() -> &'static str;
}

/// The next slot of each base type, in declaration order.
#[derive(Clone, Copy)]
struct Slots([u32; 4]);

impl Slots {
    fn take(&mut self, kind: Kind) -> u32 {
        let s = self.0[kind as usize];
        self.0[kind as usize] += 1;
        s
    }
}

/// Reads a block's values in declaration order.
pub struct Cursor<'a> {
    v: &'a Values,
    next: Slots,
}

impl Cursor<'_> {
    fn take(&mut self, kind: Kind) -> u32 {
        self.next.take(kind)
    }
    pub fn real(&mut self) -> f64 {
        let s = self.take(Kind::Real);
        self.v.real_slot(s)
    }
    pub fn integer(&mut self) -> i32 {
        let s = self.take(Kind::Integer);
        self.v.int_slot(s)
    }
    pub fn boolean(&mut self) -> bool {
        let s = self.take(Kind::Boolean);
        self.v.bool_slot(s)
    }
    pub fn string(&mut self) -> &str {
        let s = self.take(Kind::String);
        self.v.string_slot(s)
    }
}

/// Writes a block's values in declaration order.
pub struct Writer<'a> {
    v: &'a mut Values,
    next: Slots,
}

impl Writer<'_> {
    fn take(&mut self, kind: Kind) -> u32 {
        self.next.take(kind)
    }
    pub fn real(&mut self, x: f64) {
        let s = self.take(Kind::Real);
        self.v.set_real_slot(s, x)
    }
    pub fn integer(&mut self, x: i32) {
        let s = self.take(Kind::Integer);
        self.v.set_int_slot(s, x)
    }
    pub fn boolean(&mut self, x: bool) {
        let s = self.take(Kind::Boolean);
        self.v.set_bool_slot(s, x)
    }
    pub fn string(&mut self, x: &str) {
        let s = self.take(Kind::String);
        self.v.set_string_slot(s, x.to_string())
    }
}

/// Where the variables of one `T` were declared.
pub struct Block<T> {
    start: [u32; 4],
    /// Their value references (declared in one go: consecutive).
    vrs: Range<u32>,
    /// The prefix of their names.
    prefix: &'static str,
    _t: PhantomData<fn() -> T>,
}

impl<T> Clone for Block<T> {
    fn clone(&self) -> Self {
        Block {
            start: self.start,
            vrs: self.vrs.clone(),
            prefix: self.prefix,
            _t: PhantomData,
        }
    }
}
impl<T> std::fmt::Debug for Block<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Block {:?} {:?}", self.start, self.vrs)
    }
}

impl<T: Variables + Default> Block<T> {
    /// Declare `T`'s fields, in field order, with `T::default()` as starts.
    pub fn declare(d: &mut Declarations) -> Self {
        Self::declare_with(d, &T::default())
    }
    /// Declare `T`'s fields with the starts `defaults`.
    pub fn declare_with(d: &mut Declarations, defaults: &T) -> Self {
        Self::declare_as(d, defaults, Causality::Parameter, "")
    }
    /// Declare `T`'s fields as parameters named `prefix.<name>`.
    pub fn declare_under(d: &mut Declarations, prefix: &'static str) -> Self {
        Self::declare_as(d, &T::default(), Causality::Parameter, prefix)
    }
    /// Declare `T`'s fields as inputs, `T::default()` their starts.
    pub fn inputs(d: &mut Declarations) -> Self {
        Self::declare_as(d, &T::default(), Causality::Input, "")
    }
    /// Declare `T`'s fields as outputs that depend directly on the inputs
    /// `depends_on` (value references; see
    /// [`Declarations::set_dependencies`] for one output's own).
    pub fn outputs(d: &mut Declarations, depends_on: &[u32]) -> Self {
        let b = Self::declare_as(d, &T::default(), Causality::Output, "");
        for vr in b.vrs() {
            d.set_dependencies(vr, depends_on);
        }
        b
    }
    /// Declare all Reals first, then Integers, Booleans and Strings (each
    /// in field order), for interfaces ordered that way.
    pub fn declare_by_kind(d: &mut Declarations) -> Self {
        let defaults = T::default();
        let (start, vr0) = (d.counts(), d.variables().len() as u32);
        for k in [Kind::Real, Kind::Integer, Kind::Boolean, Kind::String] {
            defaults.declare_in(d, &Scope::of(Causality::Parameter, Some(k)));
        }
        Self::at(start, vr0, d, "")
    }
    fn declare_as(
        d: &mut Declarations,
        defaults: &T,
        causality: Causality,
        prefix: &'static str,
    ) -> Self {
        let (start, vr0) = (d.counts(), d.variables().len() as u32);
        let scope = Scope {
            prefix,
            ..Scope::of(causality, None)
        };
        defaults.declare_in(d, &scope);
        Self::at(start, vr0, d, prefix)
    }
    fn at(start: [u32; 4], vr0: u32, d: &Declarations, prefix: &'static str) -> Self {
        Block {
            start,
            vrs: vr0..d.variables().len() as u32,
            prefix,
            _t: PhantomData,
        }
    }
    /// The value references of the block's variables.
    pub fn vrs(&self) -> Range<u32> {
        self.vrs.clone()
    }
    /// Write `t` as the block's values (outputs).
    pub fn write(&self, v: &mut Values, t: &T) {
        t.write_in(&mut Writer {
            v,
            next: Slots(self.start),
        });
    }
    /// The values of the block, checked.
    pub fn read(&self, v: &Values) -> Result<T, String> {
        let mut c = Cursor {
            v,
            next: Slots(self.start),
        };
        let scope = Scope {
            prefix: self.prefix,
            ..Scope::default()
        };
        let t = T::read_in(&mut c, &scope)?;
        t.check_in(&scope)?;
        Ok(t)
    }
}

/// `T`'s variables as a throw-away declaration list (for tests and tools).
pub fn declarations_of<T: Variables + Default>() -> Declarations {
    let mut d = Declarations::new();
    Block::<T>::declare(&mut d);
    d
}

/// The builder `b` made a parameter (tunable if asked), an input (both
/// with the start `start`) or an output, as the scope says.
macro_rules! with_causality {
    ($b:expr, $s:expr, $start:expr) => {
        match $s.causality {
            Causality::Input => $b.input($start),
            Causality::Output => $b.output(),
            _ => {
                let b = $b.parameter($start);
                if $s.tunable {
                    b.tunable()
                } else {
                    b
                }
            }
        }
    };
}

impl Scalar for f64 {
    const KIND: Kind = Kind::Real;
    fn declare(&self, d: &mut Declarations, s: &Spec) {
        let mut b = with_causality!(d.real(s.name), s, *self).description(s.description);
        if !s.unit.is_empty() {
            b = b.unit(s.unit);
        }
        if let Some(m) = s.min {
            b = b.min(m);
        }
        if let Some(m) = s.max {
            b = b.max(m);
        }
        b.build();
    }
    fn read(c: &mut Cursor, _: &Scope, _: &str) -> Result<Self, String> {
        Ok(c.real())
    }
    fn write(&self, w: &mut Writer) {
        w.real(*self)
    }
}

fn declare_int(v: i32, d: &mut Declarations, s: &Spec) {
    let mut b = with_causality!(d.integer(s.name), s, v).description(s.description);
    if let Some(m) = s.min {
        b = b.min(m as i32);
    }
    if let Some(m) = s.max {
        b = b.max(m as i32);
    }
    b.build();
}

impl Scalar for i32 {
    const KIND: Kind = Kind::Integer;
    fn declare(&self, d: &mut Declarations, s: &Spec) {
        declare_int(*self, d, s)
    }
    fn read(c: &mut Cursor, _: &Scope, _: &str) -> Result<Self, String> {
        Ok(c.integer())
    }
    fn write(&self, w: &mut Writer) {
        w.integer(*self)
    }
}

/// A count: an Integer that must not be negative.
impl Scalar for usize {
    const KIND: Kind = Kind::Integer;
    fn declare(&self, d: &mut Declarations, s: &Spec) {
        declare_int(i32::try_from(*self).unwrap_or(i32::MAX), d, s)
    }
    fn read(c: &mut Cursor, scope: &Scope, name: &str) -> Result<Self, String> {
        let v = c.integer();
        usize::try_from(v).map_err(|_| format!("{} = {v} must be positive", scope.name(name)))
    }
    fn write(&self, w: &mut Writer) {
        w.integer(i32::try_from(*self).unwrap_or(i32::MAX))
    }
}

impl<E: IntEnum> Scalar for E {
    const KIND: Kind = Kind::Integer;
    fn declare(&self, d: &mut Declarations, s: &Spec) {
        declare_int(self.code(), d, s)
    }
    fn read(c: &mut Cursor, scope: &Scope, name: &str) -> Result<Self, String> {
        let v = c.integer();
        E::from_code(v).ok_or_else(|| format!("{} = {v}: must be {}", scope.name(name), E::codes()))
    }
    fn write(&self, w: &mut Writer) {
        w.integer(self.code())
    }
}

impl Scalar for bool {
    const KIND: Kind = Kind::Boolean;
    fn declare(&self, d: &mut Declarations, s: &Spec) {
        with_causality!(d.boolean(s.name), s, *self)
            .description(s.description)
            .build();
    }
    fn read(c: &mut Cursor, _: &Scope, _: &str) -> Result<Self, String> {
        Ok(c.boolean())
    }
    fn write(&self, w: &mut Writer) {
        w.boolean(*self)
    }
}

impl Scalar for String {
    const KIND: Kind = Kind::String;
    fn declare(&self, d: &mut Declarations, s: &Spec) {
        with_causality!(d.string(s.name), s, self)
            .description(s.description)
            .build();
    }
    fn read(c: &mut Cursor, _: &Scope, _: &str) -> Result<Self, String> {
        Ok(c.string().to_string())
    }
    fn write(&self, w: &mut Writer) {
        w.string(self)
    }
}

/// The base type of a scalar field (for the generated declarations).
pub fn kind_of<T: Scalar>(_: &T) -> Kind {
    T::KIND
}

/// One scalar field's declaration, for a field of another struct that
/// declares the same variable (`#[var(like = Struct.field)]`).
pub struct VarInfo {
    pub name: &'static str,
    pub description: &'static str,
    pub unit: &'static str,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub tunable: bool,
}

/// An enum carried by a String variable: `name` is the variable's text of
/// each value. `string_enum!(pub enum Model { A = "a", B = "b" })` gives
/// the enum (with the caller's attributes), `ALL`, `name`, `from_name` and
/// its [`Scalar`] impl: declared as a String, read once into the enum (a
/// text that names no value is an error naming the variable), so that a
/// model compares values, never strings.
#[macro_export]
macro_rules! string_enum {
    ($(#[$m:meta])* $vis:vis enum $name:ident { $($(#[$vm:meta])* $variant:ident = $text:literal),+ $(,)? }) => {
        $(#[$m])*
        $vis enum $name { $($(#[$vm])* $variant),+ }

        impl $name {
            pub const ALL: &'static [$name] = &[$($name::$variant),+];

            /// The text of the value in the String variable.
            pub fn name(self) -> &'static str {
                match self { $($name::$variant => $text),+ }
            }

            pub fn from_name(text: &str) -> ::core::option::Option<Self> {
                Self::ALL.iter().copied().find(|v| v.name() == text)
            }
        }

        impl $crate::params::Scalar for $name {
            const KIND: $crate::Kind = $crate::Kind::String;
            fn declare(&self, d: &mut $crate::Declarations, s: &$crate::params::Spec) {
                $crate::params::Scalar::declare(&self.name().to_string(), d, s)
            }
            fn read(
                c: &mut $crate::params::Cursor,
                scope: &$crate::params::Scope,
                name: &str,
            ) -> ::core::result::Result<Self, ::std::string::String> {
                let text = c.string();
                Self::from_name(text).ok_or_else(|| {
                    let all: ::std::vec::Vec<_> = Self::ALL.iter().map(|v| ::std::format!("`{}`", v.name())).collect();
                    ::std::format!("{} = {text}: must be {}", scope.name(name), all.join(" or "))
                })
            }
            fn write(&self, w: &mut $crate::params::Writer) {
                w.string(self.name())
            }
        }
    };
}
