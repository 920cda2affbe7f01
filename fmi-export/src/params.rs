//! Parameter structs: each parameter written once, as a field of a plain
//! struct with `#[derive(Variables)]` (see `fmi_export_derive`), and the
//! declaration, the start value, the typed read and the checks all come
//! from that field.
//!
//! A model declares a struct with [`Block::declare`] in [`crate::Model::new`]
//! and reads it back, checked, with [`Block::read`]. The block is two
//! counters: a struct's variables are declared in one go, so its values sit
//! in consecutive slots of each base type, and the read walks the fields in
//! the order the declaration did. A block costs nothing to keep, holds no
//! handle per variable, and is the same for every instance of a model.

use crate::vars::{Declarations, Kind, Values};
use std::marker::PhantomData;

pub use fmi_export_derive::Variables;

/// Where a struct's variables sit: the prefix of their names, the text of
/// `{label}` in their descriptions, and which base type is being declared.
/// A chain of borrowed parts, so that reading a block allocates nothing
/// (the full name is built only for a declaration or a message).
#[derive(Clone, Copy, Debug, Default)]
pub struct Scope<'a> {
    parent: Option<&'a Scope<'a>>,
    prefix: &'a str,
    element: &'a str,
    label: &'a str,
    only: Option<Kind>,
}

impl<'a> Scope<'a> {
    /// The full name of `name` under this scope's prefix.
    pub fn name(&self, name: &str) -> String {
        let mut parts = vec![name];
        let mut s = Some(self);
        while let Some(x) = s {
            parts.extend([x.element, x.prefix]);
            s = x.parent;
        }
        let parts: Vec<&str> = parts.into_iter().rev().filter(|p| !p.is_empty()).collect();
        parts.join(".")
    }
    /// `text` with `{label}` replaced.
    pub fn describe(&self, text: &str) -> String {
        text.replace("{label}", self.label)
    }
    pub fn label(&self) -> &'a str {
        self.label
    }
    /// A nested struct's scope: under `prefix.element`, with `label`.
    pub fn nested<'b>(&'b self, prefix: &'b str, element: &'b str, label: &'b str) -> Scope<'b> {
        Scope {
            parent: Some(self),
            prefix,
            element,
            label,
            only: self.only,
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
}

/// A field type that is one FMI variable.
pub trait Scalar: Sized {
    const KIND: Kind;
    /// Declare a parameter with `self` as its start value.
    fn declare(&self, d: &mut Declarations, spec: &Spec);
    /// The next value of this base type; `scope` and `name` for the
    /// message when the value does not fit the type.
    fn read(c: &mut Cursor, scope: &Scope, name: &str) -> Result<Self, String>;
}

/// A struct of parameters (implemented by `#[derive(Variables)]`).
pub trait Variables: Sized {
    /// Declare every variable in field order, `self` holding the starts.
    fn declare_in(&self, d: &mut Declarations, scope: &Scope);
    /// Read the values back in the same order.
    fn read_in(c: &mut Cursor, scope: &Scope) -> Result<Self, String>;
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

/// Reads a block's values in declaration order.
pub struct Cursor<'a> {
    v: &'a Values,
    next: [u32; 4],
}

impl Cursor<'_> {
    fn take(&mut self, kind: Kind) -> u32 {
        let s = self.next[kind as usize];
        self.next[kind as usize] += 1;
        s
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

/// Where the variables of one `T` were declared.
pub struct Block<T> {
    start: [u32; 4],
    _t: PhantomData<fn() -> T>,
}

impl<T> Clone for Block<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Block<T> {}
impl<T> std::fmt::Debug for Block<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Block {:?}", self.start)
    }
}

impl<T: Variables + Default> Block<T> {
    /// Declare `T`'s fields, in field order, with `T::default()` as starts.
    pub fn declare(d: &mut Declarations) -> Self {
        Self::declare_with(d, &T::default())
    }
    /// Declare `T`'s fields with the starts `defaults`.
    pub fn declare_with(d: &mut Declarations, defaults: &T) -> Self {
        Self::declare_only(d, defaults, None)
    }
    /// Declare all Reals first, then Integers, Booleans and Strings (each
    /// in field order), for interfaces ordered that way.
    pub fn declare_by_kind(d: &mut Declarations) -> Self {
        let defaults = T::default();
        let start = d.counts();
        for k in [Kind::Real, Kind::Integer, Kind::Boolean, Kind::String] {
            Self::declare_only(d, &defaults, Some(k));
        }
        Block {
            start,
            _t: PhantomData,
        }
    }
    fn declare_only(d: &mut Declarations, defaults: &T, only: Option<Kind>) -> Self {
        let start = d.counts();
        let scope = Scope {
            only,
            ..Scope::default()
        };
        defaults.declare_in(d, &scope);
        Block {
            start,
            _t: PhantomData,
        }
    }
    /// The values of the block, checked.
    pub fn read(&self, v: &Values) -> Result<T, String> {
        let mut c = Cursor {
            v,
            next: self.start,
        };
        let scope = Scope::default();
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

fn set_unit_range<'a>(b: crate::vars::RealBuilder<'a>, s: &Spec) -> crate::vars::RealBuilder<'a> {
    let mut b = b;
    if !s.unit.is_empty() {
        b = b.unit(s.unit);
    }
    if let Some(m) = s.min {
        b = b.min(m);
    }
    if let Some(m) = s.max {
        b = b.max(m);
    }
    b
}

impl Scalar for f64 {
    const KIND: Kind = Kind::Real;
    fn declare(&self, d: &mut Declarations, s: &Spec) {
        let b = d.real(s.name).parameter(*self).description(s.description);
        let b = set_unit_range(b, s);
        if s.tunable { b.tunable() } else { b }.build();
    }
    fn read(c: &mut Cursor, _: &Scope, _: &str) -> Result<Self, String> {
        Ok(c.real())
    }
}

fn declare_int(v: i32, d: &mut Declarations, s: &Spec) {
    let mut b = d.integer(s.name).parameter(v).description(s.description);
    if let Some(m) = s.min {
        b = b.min(m as i32);
    }
    if let Some(m) = s.max {
        b = b.max(m as i32);
    }
    if s.tunable { b.tunable() } else { b }.build();
}

impl Scalar for i32 {
    const KIND: Kind = Kind::Integer;
    fn declare(&self, d: &mut Declarations, s: &Spec) {
        declare_int(*self, d, s)
    }
    fn read(c: &mut Cursor, _: &Scope, _: &str) -> Result<Self, String> {
        Ok(c.integer())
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
}

impl Scalar for bool {
    const KIND: Kind = Kind::Boolean;
    fn declare(&self, d: &mut Declarations, s: &Spec) {
        let b = d
            .boolean(s.name)
            .parameter(*self)
            .description(s.description);
        if s.tunable { b.tunable() } else { b }.build();
    }
    fn read(c: &mut Cursor, _: &Scope, _: &str) -> Result<Self, String> {
        Ok(c.boolean())
    }
}

impl Scalar for String {
    const KIND: Kind = Kind::String;
    fn declare(&self, d: &mut Declarations, s: &Spec) {
        let b = d.string(s.name).parameter(self).description(s.description);
        if s.tunable { b.tunable() } else { b }.build();
    }
    fn read(c: &mut Cursor, _: &Scope, _: &str) -> Result<Self, String> {
        Ok(c.string().to_string())
    }
}
