//! The one home of the FMI enumeration spellings (FMI 2.0.5 §2.2.7: `causality`,
//! `variability`, `initial`): the writer of modelDescription.xml, the reader, the master's
//! messages and the SSP connector kinds all go through [`FmiName`], so each spelling is
//! written exactly once, in the table of [`fmi_names!`], which derives both directions.

use curvebridge_cosim::{Causality, Initial, Variability};

/// An enumeration spelled in FMI/SSP XML attributes.
pub trait FmiName: Sized + Copy {
    /// The attribute value, e.g. `"calculatedParameter"`.
    fn fmi_name(self) -> &'static str;
    /// The variant of an attribute value, or `None` for an unknown spelling.
    fn from_fmi_name(s: &str) -> Option<Self>;
}

/// Implement [`FmiName`] from one table `Type { Variant => "spelling", ... }` (the match
/// in each direction is generated, so a missing variant is a compile error).
#[macro_export]
macro_rules! fmi_names {
    ($t:ty { $($variant:ident => $name:literal),+ $(,)? }) => {
        impl $crate::spelling::FmiName for $t {
            fn fmi_name(self) -> &'static str {
                match self {
                    $(<$t>::$variant => $name,)+
                }
            }
            fn from_fmi_name(s: &str) -> Option<Self> {
                match s {
                    $($name => Some(<$t>::$variant),)+
                    _ => None,
                }
            }
        }
    };
}

fmi_names!(Causality {
    Parameter => "parameter",
    CalculatedParameter => "calculatedParameter",
    Input => "input",
    Output => "output",
    Local => "local",
    Independent => "independent",
});

fmi_names!(Variability {
    Constant => "constant",
    Fixed => "fixed",
    Tunable => "tunable",
    Discrete => "discrete",
    Continuous => "continuous",
});

fmi_names!(Initial {
    Exact => "exact",
    Approx => "approx",
    Calculated => "calculated",
});

#[cfg(test)]
mod tests {
    use super::*;

    /// Every spelling of FMI 2.0.5 Table 2.2.7 reads back to the variant that wrote it.
    #[test]
    fn spellings_round_trip() {
        for c in [
            Causality::Parameter,
            Causality::CalculatedParameter,
            Causality::Input,
            Causality::Output,
            Causality::Local,
            Causality::Independent,
        ] {
            assert_eq!(Causality::from_fmi_name(c.fmi_name()), Some(c));
        }
        for v in [
            Variability::Constant,
            Variability::Fixed,
            Variability::Tunable,
            Variability::Discrete,
            Variability::Continuous,
        ] {
            assert_eq!(Variability::from_fmi_name(v.fmi_name()), Some(v));
        }
        for i in [Initial::Exact, Initial::Approx, Initial::Calculated] {
            assert_eq!(Initial::from_fmi_name(i.fmi_name()), Some(i));
        }
        assert_eq!(Causality::from_fmi_name("Input"), None);
    }
}
