//! Variable declarations: the single source of truth for value references, the
//! modelDescription.xml and the get/set checks. A model declares its variables once with
//! [`variables!`](crate::variables); the value reference of a variable is its position.

use std::ops::{Index, IndexMut};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

/// One model variable. Values of every type are held as `f64` (exact for the integers and
/// booleans used here), indexed by value reference.
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    /// Rust identifier; also the FMI name unless this is a derivative (`der(<state>)`).
    pub ident: &'static str,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: f64,
    pub min: f64,
    pub max: f64,
    pub unit: &'static str,
    pub description: &'static str,
    /// For a state derivative: the value reference of its state.
    pub derivative_of: Option<usize>,
    /// The FMI 3.0 array this variable is an element of (FMI 2.0 keeps every variable a
    /// scalar): the variables of one array, in table order, are its elements.
    pub array: Option<Array>,
}

/// An FMI 3.0 array variable that table variables belong to ([`Variable::element_of`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Array {
    /// The array's FMI 3.0 name; for an array of state derivatives only a key (its FMI 3.0
    /// name is `der(<state array>)`).
    pub name: &'static str,
    pub description: &'static str,
}

const BLANK: Variable = Variable {
    ident: "",
    ty: VarType::Real,
    causality: Causality::Local,
    variability: Variability::Continuous,
    initial: None,
    start: 0.0,
    min: f64::NEG_INFINITY,
    max: f64::INFINITY,
    unit: "",
    description: "",
    derivative_of: None,
    array: None,
};

impl Variable {
    /// The independent variable `time`; the [`variables!`](crate::variables) macro puts it at
    /// value reference 0.
    pub const TIME: Variable = Variable {
        ident: "time",
        causality: Causality::Independent,
        unit: "s",
        description: "Simulation time",
        ..BLANK
    };

    /// A fixed real parameter (structural or physical constant of the run).
    pub const fn parameter(start: f64, unit: &'static str, description: &'static str) -> Self {
        Variable {
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            start,
            unit,
            description,
            ..BLANK
        }
    }

    /// A fixed integer parameter, e.g. a mode switch `[min, max]`.
    pub const fn integer(start: i32, min: i32, max: i32, description: &'static str) -> Self {
        Variable {
            ty: VarType::Integer,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            start: start as f64,
            min: min as f64,
            max: max as f64,
            description,
            ..BLANK
        }
    }

    /// A continuous real input.
    pub const fn input(start: f64, unit: &'static str, description: &'static str) -> Self {
        Variable {
            causality: Causality::Input,
            variability: Variability::Continuous,
            start,
            unit,
            description,
            ..BLANK
        }
    }

    /// A continuous state with its initial value (settable before initialisation).
    pub const fn state(start: f64, unit: &'static str, description: &'static str) -> Self {
        Variable {
            causality: Causality::Output,
            initial: Some(Initial::Exact),
            start,
            unit,
            description,
            ..BLANK
        }
    }

    /// The derivative of the state with value reference `state`.
    pub const fn derivative(state: usize, unit: &'static str, description: &'static str) -> Self {
        Variable {
            causality: Causality::Local,
            initial: Some(Initial::Calculated),
            unit,
            description,
            derivative_of: Some(state),
            ..BLANK
        }
    }

    /// A continuous output computed from states and inputs.
    pub const fn output(unit: &'static str, description: &'static str) -> Self {
        Variable {
            causality: Causality::Output,
            initial: Some(Initial::Calculated),
            unit,
            description,
            ..BLANK
        }
    }

    /// A continuous local (not an output) computed from states and inputs.
    pub const fn local(unit: &'static str, description: &'static str) -> Self {
        Variable {
            causality: Causality::Local,
            initial: Some(Initial::Calculated),
            unit,
            description,
            ..BLANK
        }
    }

    /// Bounds `[min, max]`, checked for parameters when initialisation ends.
    pub const fn range(self, min: f64, max: f64) -> Self {
        Variable { min, max, ..self }
    }

    /// Make a parameter tunable (settable between communication steps).
    pub const fn tunable(self) -> Self {
        Variable {
            variability: Variability::Tunable,
            ..self
        }
    }

    /// Make a continuous state a plain local (not exposed as an output).
    pub const fn hidden(self) -> Self {
        Variable {
            causality: Causality::Local,
            ..self
        }
    }

    /// Make this variable an element of the FMI 3.0 array `name` (the elements of one array
    /// must agree in type, causality, variability, initial, unit and bounds).
    pub const fn element_of(self, name: &'static str, description: &'static str) -> Self {
        Variable {
            array: Some(Array { name, description }),
            ..self
        }
    }

    /// Whether a start value belongs in the modelDescription.
    pub fn has_start(&self) -> bool {
        !matches!(self.causality, Causality::Independent)
            && !matches!(self.initial, Some(Initial::Calculated))
    }
}

/// The FMI name of variable `vr` in `table`: its identifier, or `der(<state>)`.
pub fn fmi_name(table: &[Variable], vr: usize) -> String {
    match table[vr].derivative_of {
        Some(s) => format!("der({})", table[s].ident),
        None => table[vr].ident.to_string(),
    }
}

/// Implemented by the variable enums that [`variables!`](crate::variables) generates.
pub trait VarId: Copy {
    fn vr(self) -> usize;
}

/// The values of all variables of one instance, indexed by value reference.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Values(pub Vec<f64>);

impl Values {
    pub fn from_start(table: &[Variable]) -> Self {
        Values(table.iter().map(|v| v.start).collect())
    }
    pub fn int(&self, id: impl VarId) -> i64 {
        self.0[id.vr()] as i64
    }
}

impl<I: VarId> Index<I> for Values {
    type Output = f64;
    fn index(&self, id: I) -> &f64 {
        &self.0[id.vr()]
    }
}

impl<I: VarId> IndexMut<I> for Values {
    fn index_mut(&mut self, id: I) -> &mut f64 {
        &mut self.0[id.vr()]
    }
}

/// Declares a model's variables once: generates `enum $name` (value reference = discriminant,
/// `time` first) and `$name::TABLE`, the table the FMI layer and the modelDescription use.
///
/// ```
/// use fmu_runtime::{variables, Variable};
/// variables! {
///     pub enum V {
///         k => Variable::parameter(1.0, "N/m", "Spring stiffness").range(0.0, 1e9),
///         x => Variable::state(0.1, "m", "Position"),
///         der_x => Variable::derivative(V::x as usize, "m/s", "Velocity"),
///     }
/// }
/// assert_eq!(V::x as usize, 2);
/// assert_eq!(V::TABLE[2].ident, "x");
/// ```
#[macro_export]
macro_rules! variables {
    ($vis:vis enum $name:ident { $($id:ident => $spec:expr),* $(,)? }) => {
        #[allow(non_camel_case_types)]
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        #[repr(usize)]
        $vis enum $name { time, $($id),* }

        impl $name {
            pub const TABLE: &'static [$crate::Variable] = &[
                $crate::Variable::TIME,
                $($crate::Variable { ident: stringify!($id), ..$spec }),*
            ];
        }

        impl $crate::VarId for $name {
            fn vr(self) -> usize {
                self as usize
            }
        }
    };
}
