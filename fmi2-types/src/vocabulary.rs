//! How a variable is declared in `modelDescription.xml` (FMI 2.0.4 section
//! 2.2.7): `causality`, `variability` and `initial`, with their XML names.
//! The exporter writes them with [`Causality::xml_name`] etc., the importer
//! reads them with `str::parse`.

use std::fmt;
use std::str::FromStr;

macro_rules! xml_enum {
    ($(#[$doc:meta])* $name:ident, $attr:literal,
     { $($variant:ident = $xml:literal,)* }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name {
            $($variant,)*
        }

        impl $name {
            /// Every value, in the order of the standard.
            pub const ALL: &'static [$name] = &[$($name::$variant,)*];

            /// The attribute value in `modelDescription.xml`.
            pub const fn xml_name(self) -> &'static str {
                match self {
                    $($name::$variant => $xml,)*
                }
            }
        }

        impl FromStr for $name {
            type Err = String;
            fn from_str(s: &str) -> Result<Self, String> {
                Self::ALL
                    .iter()
                    .copied()
                    .find(|v| v.xml_name() == s)
                    .ok_or_else(|| format!(concat!("unknown ", $attr, " {:?}"), s))
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.xml_name())
            }
        }
    };
}

xml_enum!(
    /// FMI 2.0 `causality`: what the variable is to the master.
    Causality, "causality", {
        Parameter = "parameter",
        CalculatedParameter = "calculatedParameter",
        Input = "input",
        Output = "output",
        Local = "local",
        Independent = "independent",
    }
);

xml_enum!(
    /// FMI 2.0 `variability`: when the value may change.
    Variability, "variability", {
        Constant = "constant",
        Fixed = "fixed",
        Tunable = "tunable",
        Discrete = "discrete",
        Continuous = "continuous",
    }
);

xml_enum!(
    /// FMI 2.0 `initial`: how the start value is meant (its default depends
    /// on causality and variability, table in section 2.2.7).
    Initial, "initial", {
        Exact = "exact",
        Approx = "approx",
        Calculated = "calculated",
    }
);

/// `local` when the attribute is absent.
impl Default for Causality {
    fn default() -> Self {
        Causality::Local
    }
}

/// `continuous` when the attribute is absent.
impl Default for Variability {
    fn default() -> Self {
        Variability::Continuous
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_are_errors() {
        for c in Causality::ALL {
            assert_eq!(c.xml_name().parse::<Causality>(), Ok(*c));
        }
        for v in Variability::ALL {
            assert_eq!(v.to_string().parse::<Variability>(), Ok(*v));
        }
        for i in Initial::ALL {
            assert_eq!(i.xml_name().parse::<Initial>(), Ok(*i));
        }
        assert_eq!(
            Causality::CalculatedParameter.xml_name(),
            "calculatedParameter"
        );
        assert_eq!(
            "Input".parse::<Causality>(),
            Err("unknown causality \"Input\"".to_string())
        );
        assert_eq!(Causality::default(), Causality::Local);
        assert_eq!(Variability::default(), Variability::Continuous);
    }
}
