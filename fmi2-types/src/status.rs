//! `fmi2Status`, `fmi2StatusKind` and `fmi2Type`.
//!
//! At the C boundary each travels as a `c_int`: a master must not trust a
//! foreign binary to return a valid enumerator (turning an out-of-range
//! integer into a Rust enum is undefined behaviour), so the entry-point
//! signatures use `c_int` and [`Status::from_raw`] reads one.

use std::ffi::c_int;

/// `fmi2Status`, ordered by severity.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl Status {
    const ALL: [Status; 6] = [
        Status::Ok,
        Status::Warning,
        Status::Discard,
        Status::Error,
        Status::Fatal,
        Status::Pending,
    ];

    /// The integer the C API passes.
    pub const fn raw(self) -> c_int {
        self as c_int
    }

    /// The status an FMU returned, if it is one.
    pub fn from_raw(s: c_int) -> Option<Status> {
        Self::ALL.into_iter().find(|x| x.raw() == s)
    }

    /// The C name, e.g. `fmi2Discard`.
    pub const fn name(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }

    /// The C name of a raw status, or `unknown status`.
    pub fn name_of(s: c_int) -> &'static str {
        Self::from_raw(s).map_or("unknown status", Status::name)
    }
}

impl From<Status> for c_int {
    fn from(s: Status) -> c_int {
        s.raw()
    }
}

/// `fmi2StatusKind`: what `fmi2Get*Status` is asked about.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StatusKind {
    DoStepStatus = 0,
    PendingStatus = 1,
    LastSuccessfulTime = 2,
    Terminated = 3,
}

impl StatusKind {
    /// The kind a master asked about, if it is one.
    pub fn from_raw(k: c_int) -> Option<StatusKind> {
        [
            StatusKind::DoStepStatus,
            StatusKind::PendingStatus,
            StatusKind::LastSuccessfulTime,
            StatusKind::Terminated,
        ]
        .into_iter()
        .find(|x| *x as c_int == k)
    }
}

/// `fmi2Type`: the interface `fmi2Instantiate` is asked for.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Type {
    ModelExchange = 0,
    CoSimulation = 1,
}

impl Type {
    pub const fn raw(self) -> c_int {
        self as c_int
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn raw_values_are_those_of_the_header() {
        for (i, s) in Status::ALL.iter().enumerate() {
            assert_eq!(s.raw(), i as c_int);
            assert_eq!(Status::from_raw(i as c_int), Some(*s));
        }
        assert_eq!(Status::from_raw(6), None);
        assert_eq!(Status::name_of(2), "fmi2Discard");
        assert_eq!(Status::name_of(-1), "unknown status");
        assert_eq!(
            StatusKind::from_raw(2),
            Some(StatusKind::LastSuccessfulTime)
        );
        assert_eq!(StatusKind::from_raw(4), None);
        assert_eq!(Type::CoSimulation.raw(), 1);
    }
}
