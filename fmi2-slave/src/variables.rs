//! Descriptions of an FMU's variables. Each FMU's table of [`VariableInfo`] is generated
//! from its `modelDescription.xml` by `codegen::variables` (feature `codegen`) in its build
//! script. String variables are not supported: codegen refuses a model that declares one.

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer`.
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// An enumeration, accessed as `fmi2Integer`.
    Enumeration,
}

impl Kind {
    /// Whether the variable is accessed with `fmi2GetInteger`/`fmi2SetInteger`.
    pub fn is_integer(self) -> bool {
        matches!(self, Kind::Integer | Kind::Enumeration)
    }

    /// The type's name in modelDescription.xml, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::Enumeration => "Enumeration",
        }
    }
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before initialisation (or while stepping, if tunable).
    Parameter,
    /// Computed from parameters during initialisation.
    CalculatedParameter,
    /// Set by the master at every communication point.
    Input,
    /// Computed by the FMU.
    Output,
    /// Internal.
    Local,
    /// Time.
    Independent,
}

impl Causality {
    /// The causality's name in modelDescription.xml, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// May be changed between steps.
    Tunable,
    /// Changes at sample instants.
    Discrete,
    /// Changes continuously.
    Continuous,
}

/// One row of the variable table; `V` is the FMU's generated variable enum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VariableInfo<V: 'static> {
    /// The variable's name in modelDescription.xml.
    pub name: &'static str,
    /// Its value reference.
    pub value_reference: u32,
    /// Which variable it is.
    pub variable: V,
    /// Its base type.
    pub kind: Kind,
    /// Its causality.
    pub causality: Causality,
    /// Its variability.
    pub variability: Variability,
}

/// A variable's value, typed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// `fmi2Real`.
    Real(f64),
    /// `fmi2Integer` or enumeration.
    Integer(i32),
    /// `fmi2Boolean`.
    Boolean(bool),
}
