//! The FMI 3.0 modelDescription.xml, generated from the same variable table as the FMI 2.0 one
//! (`description`): the same variables with the same value references, names, units, starts and
//! bounds, in FMI 3.0's schema (typed variable elements, `derivative` and the model structure
//! by value reference, `instantiationToken`).
//!
//! Arrays: table variables marked [`Variable::element_of`] the same array (TorsionChain's
//! element states, FluidPipe's modal coordinates) form one FMI 3.0 array variable ([`Layout`]):
//! its value reference is its first element's, its elements follow in table order (the FMI 2.0
//! scalars `phi_1`, `q[1]`, … are its elements 1, 2, …), and the value references of the other
//! elements are no FMI 3.0 variables. An array of derivatives is `der(<state array>)` with
//! `derivative` = the state array. A model with a structural parameter ([`crate::Structural`]:
//! TorsionChain's p, FluidPipe's N) declares it a UInt64 `structuralParameter` and every array
//! `<Dimension valueReference="…"/>` of it; the importer may resize in Configuration Mode, and
//! the value references stay those of the binary's own table ([`Layout::resized`]). Arrays of a
//! model without one have fixed sizes, `<Dimension start="…"/>`.
//!
//! FMI 3.0 sets input derivatives as variables: every Real input `u` gets a Float64 input
//! `der(u)` (value references after the table, in input order) that the core uses for its linear
//! input interpolation, as fmi2SetRealInputDerivatives does in FMI 2.0.

use crate::description::{base_unit, causality, escape, guid_of, initial, num, variability};
use crate::variables::{fmi_name, Array, Causality, Initial, VarType, Variable};
use crate::ModelInfo;
use std::fmt::Write;

/// Why the arrays have fixed sizes, in the description of a model with arrays and no
/// structural parameter.
const ARRAYS: &str =
    "the arrays have fixed sizes (no structural parameter), so configuration mode is refused.";

const BASE: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// SI exponents and factor of a unit, from the table shared with FMI 2.0.
fn exponents(unit: &str) -> Option<([i32; 8], f64)> {
    let (attrs, factor) = base_unit(unit)?;
    let mut e = [0; 8];
    for a in attrs.split_whitespace() {
        let (k, v) = a.split_once('=')?;
        let i = BASE.iter().position(|b| *b == k)?;
        e[i] = v.trim_matches('"').parse().ok()?;
    }
    Some((e, factor))
}

/// The unit of the time derivative of a quantity in `unit`.
fn per_second(unit: &str) -> String {
    format!("{unit}/s")
}

fn unit_element(name: &str, e: [i32; 8], factor: f64) -> String {
    let mut attrs = String::new();
    for (b, x) in BASE.iter().zip(e) {
        if x != 0 {
            let _ = write!(attrs, r#" {b}="{x}""#);
        }
    }
    if factor != 1.0 {
        let _ = write!(attrs, r#" factor="{}""#, num(factor));
    }
    format!(
        r#"    <Unit name="{}"><BaseUnit{attrs}/></Unit>"#,
        escape(name)
    )
}

/// One FMI 3.0 variable: a scalar of the table, or an array of table variables.
#[derive(Clone, Debug, PartialEq)]
pub struct Var3 {
    /// Its FMI 3.0 value reference: the table index of its (first) element in the binary's
    /// own table (the same for every size of the structural parameter).
    pub vr: usize,
    /// Table indices of its elements in order (one for a scalar).
    pub elements: Vec<usize>,
    pub array: Option<Array>,
    /// Its (first element's) identifier in the table: what a resized table matches it by.
    pub ident: &'static str,
}

/// What an FMI 3.0 value reference below [`Layout::der_base`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ref3 {
    /// Variable `k` of [`Layout::vars`].
    Var(usize),
    /// No FMI 3.0 variable: in the binary's own table, element `index` (0-based) of the array
    /// `Var(k)`'s.
    Element { var: usize, index: usize },
}

/// One value an FMI 3.0 value reference stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// A table variable (by table index).
    Var(u32),
    /// The derivative `der(u)` of the Real input with this table index.
    Der(usize),
}

/// The FMI 3.0 variables over a variable table: the arrays grouped, the value references of
/// the FMI 3.0 description mapped to table indices. A resized table (structural parameter set
/// in Configuration Mode) keeps the value references of the binary's own table
/// ([`Layout::resized`]).
#[derive(Clone, Debug)]
pub struct Layout {
    pub vars: Vec<Var3>,
    /// Per FMI 3.0 value reference below `der_base`.
    refs: Vec<Ref3>,
    /// Per table index: the index in `vars` of the variable it belongs to.
    owner: Vec<usize>,
    /// Value reference of the first `der(u)` input (the binary's table length).
    pub der_base: usize,
    /// Table indices of the Real inputs, in order: `der(u)` of the j-th has `der_base + j`.
    pub der_inputs: Vec<usize>,
    /// Whether any variable is an array.
    pub has_arrays: bool,
    /// The FMI 3.0 continuous-state order (the ContinuousStateDerivative list, arrays expanded)
    /// as positions in the core's (table) order; `None` when they agree.
    pub state_order: Option<Vec<usize>>,
}

impl Layout {
    /// Groups the table's arrays; the value references are this table's indices. An `Err`
    /// names an inconsistency (elements that differ in an attribute, a derivative array that
    /// does not match its state array).
    pub fn new(table: &[Variable]) -> Result<Layout, String> {
        let (vars, owner) = group(table)?;
        let mut refs: Vec<Ref3> = owner.iter().map(|&k| Ref3::Var(k)).collect();
        for (k, w) in vars.iter().enumerate() {
            for (index, &e) in w.elements.iter().enumerate().skip(1) {
                refs[e] = Ref3::Element { var: k, index };
            }
        }
        Ok(Self::finish(table, vars, refs, owner, table.len()))
    }

    /// The layout of `table`, a table of another size of the same model, with the value
    /// references of `base` (the binary's own table's layout): the same variables in the same
    /// order, only the arrays' lengths differ.
    pub fn resized(table: &[Variable], base: &Layout) -> Result<Layout, String> {
        let (mut vars, owner) = group(table)?;
        let same = vars.len() == base.vars.len()
            && vars
                .iter()
                .zip(&base.vars)
                .all(|(a, b)| a.array == b.array && a.ident == b.ident);
        if !same {
            return Err(
                "the resized variable table does not have the variables of the binary's own".into(),
            );
        }
        for (w, b) in vars.iter_mut().zip(&base.vars) {
            w.vr = b.vr;
        }
        let l = Self::finish(table, vars, base.refs.clone(), owner, base.der_base);
        if l.der_inputs.len() != base.der_inputs.len() {
            return Err("the resized variable table has other inputs".into());
        }
        Ok(l)
    }

    fn finish(
        table: &[Variable],
        vars: Vec<Var3>,
        refs: Vec<Ref3>,
        owner: Vec<usize>,
        der_base: usize,
    ) -> Layout {
        let has_arrays = vars.iter().any(|w| w.array.is_some());
        // The core's states follow the table's derivatives; FMI 3.0's follow the
        // ContinuousStateDerivative list, one entry per (array) variable.
        let core: Vec<usize> = (0..table.len())
            .filter(|&i| table[i].derivative_of.is_some())
            .collect();
        let fmi3: Vec<usize> = vars
            .iter()
            .filter(|w| table[w.elements[0]].derivative_of.is_some())
            .flat_map(|w| w.elements.iter().copied())
            .collect();
        let state_order = (core != fmi3).then(|| {
            fmi3.iter()
                .map(|d| core.iter().position(|c| c == d).unwrap_or(0))
                .collect()
        });
        let der_inputs = (0..table.len())
            .filter(|&i| table[i].causality == Causality::Input && table[i].ty == VarType::Real)
            .collect();
        Layout {
            vars,
            refs,
            owner,
            der_base,
            der_inputs,
            has_arrays,
            state_order,
        }
    }

    /// The FMI 3.0 variable with value reference `vr`, if any.
    pub fn var(&self, vr: usize) -> Option<&Var3> {
        match self.refs.get(vr) {
            Some(Ref3::Var(k)) => Some(&self.vars[*k]),
            _ => None,
        }
    }

    /// The FMI 3.0 variable table index `i` belongs to.
    pub fn owner(&self, i: usize) -> &Var3 {
        &self.vars[self.owner[i]]
    }

    /// The FMI 3.0 name of `w`: the table's for a scalar, the array's or `der(<state array>)`.
    pub fn name(&self, table: &[Variable], w: &Var3) -> String {
        let first = w.elements[0];
        match (w.array, table[first].derivative_of) {
            (None, _) => fmi_name(table, first),
            (Some(_), Some(s)) => format!("der({})", self.name(table, self.owner(s))),
            (Some(a), None) => a.name.to_string(),
        }
    }

    /// Whether every reference is a scalar whose table index is its value reference (the
    /// common case: nothing to translate).
    pub fn is_identity(&self, vrs: &[u32]) -> bool {
        vrs.iter().all(|&v| match self.refs.get(v as usize) {
            Some(Ref3::Var(k)) => {
                let w = &self.vars[*k];
                w.array.is_none() && w.elements[0] == v as usize
            }
            _ => false,
        })
    }

    /// The values FMI 3.0 value references stand for, in order: an array's elements, a
    /// scalar, a `der(u)`. An `Err` names a reference that is no FMI 3.0 variable.
    pub fn resolve(&self, table: &[Variable], vrs: &[u32]) -> Result<Vec<Slot>, String> {
        let mut out = Vec::with_capacity(vrs.len());
        for &v in vrs {
            let u = v as usize;
            match self.refs.get(u) {
                Some(Ref3::Var(k)) => {
                    out.extend(self.vars[*k].elements.iter().map(|&e| Slot::Var(e as u32)))
                }
                Some(Ref3::Element { var, index }) => {
                    let w = &self.vars[*var];
                    return Err(format!(
                        "value reference {v} is no FMI 3.0 variable: it is element {} of the array {} (value reference {})",
                        index + 1,
                        self.name(table, w),
                        w.vr
                    ));
                }
                None => match u
                    .checked_sub(self.der_base)
                    .and_then(|j| self.der_inputs.get(j))
                {
                    Some(&input) => out.push(Slot::Der(input)),
                    None => return Err(format!("unknown value reference {v}")),
                },
            }
        }
        Ok(out)
    }

    /// The `der(u)` inputs as (value reference, input's table index): after the binary's table,
    /// in input order, the rule [`Layout::resolve`] reads them by.
    pub fn input_derivatives(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.der_inputs
            .iter()
            .enumerate()
            .map(|(k, &i)| (self.der_base + k, i))
    }
}

/// The table's variables grouped into FMI 3.0 variables, and per table index its variable.
fn group(table: &[Variable]) -> Result<(Vec<Var3>, Vec<usize>), String> {
    let mut vars: Vec<Var3> = Vec::new();
    let mut owner = vec![0; table.len()];
    for (i, v) in table.iter().enumerate() {
        let found = v.array.and_then(|a| {
            vars.iter()
                .position(|w| w.array.is_some_and(|b| b.name == a.name))
        });
        match found {
            Some(k) => {
                let first = &table[vars[k].elements[0]];
                let same = first.ty == v.ty
                    && first.causality == v.causality
                    && first.variability == v.variability
                    && first.initial == v.initial
                    && first.unit == v.unit
                    && first.min.to_bits() == v.min.to_bits()
                    && first.max.to_bits() == v.max.to_bits()
                    && first.derivative_of.is_some() == v.derivative_of.is_some();
                if !same {
                    return Err(format!(
                        "{}: element {} differs from {} in type, causality, variability, initial, unit, bounds or derivative",
                        v.array.map_or("", |a| a.name),
                        fmi_name(table, i),
                        fmi_name(table, vars[k].elements[0])
                    ));
                }
                if v.causality == Causality::Input {
                    return Err(format!(
                        "{}: input arrays are not supported",
                        fmi_name(table, i)
                    ));
                }
                vars[k].elements.push(i);
                owner[i] = k;
            }
            None => {
                owner[i] = vars.len();
                vars.push(Var3 {
                    vr: i,
                    elements: vec![i],
                    array: v.array,
                    ident: v.ident,
                });
            }
        }
    }
    // A derivative variable's elements are the derivatives of its state variable's, in order.
    for w in &vars {
        let states: Vec<usize> = w
            .elements
            .iter()
            .filter_map(|&e| table[e].derivative_of)
            .collect();
        if states.is_empty() {
            continue;
        }
        let s = &vars[owner[states[0]]];
        if s.elements != states || s.array.is_some() != w.array.is_some() {
            return Err(format!(
                "{}: its elements are not the derivatives of one state variable's elements in order",
                fmi_name(table, w.vr)
            ));
        }
    }
    Ok((vars, owner))
}

/// The instantiationToken an instance expects at fmi3Instantiate*.
pub fn token(info: &ModelInfo) -> String {
    guid_of(&body(info))
}

/// The complete FMI 3.0 modelDescription.xml.
pub fn model_description(info: &ModelInfo) -> String {
    let body = body(info);
    let token = guid_of(&body);
    body.replacen("{TOKEN}", &token, 1)
}

fn body(info: &ModelInfo) -> String {
    let vars = info.vars();
    let layout = Layout::new(vars).unwrap_or_else(|e| panic!("{}: {e}", info.name));
    let ders: Vec<(usize, usize)> = layout.input_derivatives().collect();
    let mut x = String::new();
    let e = info.experiment;
    let structural = info.structural;
    if let Some(st) = structural {
        for w in layout.vars.iter().filter(|w| w.array.is_some()) {
            assert_eq!(
                w.elements.len() as f64,
                vars[st.vr].start,
                "{}: array {} must have as many elements as the structural parameter says",
                info.name,
                layout.name(vars, w)
            );
        }
    }
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="3.0" modelName="{n}" instantiationToken="{{TOKEN}}" description="{d}" generationTool="drillcosim fmu_runtime {ver}" variableNamingConvention="structured">"#,
        n = info.name,
        d = escape(&match (layout.has_arrays, structural) {
            (true, None) => format!("{}. FMI 3.0: {ARRAYS}", info.description),
            (_, Some(st)) => format!(
                "{}. FMI 3.0: the arrays have {} elements, a structural parameter set in Configuration Mode ({}..={})",
                info.description,
                vars[st.vr].ident,
                st.min,
                st.max
            ),
            (false, None) => info.description.to_string(),
        }),
        ver = env!("CARGO_PKG_VERSION"),
    );
    let caps = r#"canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true""#;
    let _ = writeln!(
        x,
        r#"  <ModelExchange modelIdentifier="{}" needsCompletedIntegratorStep="true" {caps}/>"#,
        info.name
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" hasEventMode="false" providesIntermediateUpdate="false" recommendedIntermediateInputSmoothness="1" {caps}/>"#,
        info.name
    );
    let mut units: Vec<String> = vars
        .iter()
        .map(|v| v.unit.to_string())
        .filter(|u| !u.is_empty())
        .collect();
    units.extend(
        ders.iter()
            .filter(|d| !vars[d.1].unit.is_empty())
            .map(|d| per_second(vars[d.1].unit)),
    );
    units.sort_unstable();
    units.dedup();
    if !units.is_empty() {
        let _ = writeln!(x, "  <UnitDefinitions>");
        for u in &units {
            let (ex, factor) = match u.strip_suffix("/s").and_then(|b| {
                // A derivative's unit: one more 1/s than its quantity's (unless the table itself
                // has the unit, e.g. "m/s").
                base_unit(u).is_none().then(|| exponents(b)).flatten()
            }) {
                Some((mut ex, f)) => {
                    ex[2] -= 1;
                    (ex, f)
                }
                None => exponents(u).unwrap_or_else(|| panic!("unit {u:?} has no SI definition")),
            };
            let _ = writeln!(x, "{}", unit_element(u, ex, factor));
        }
        let _ = writeln!(x, "  </UnitDefinitions>");
        // One Float64 type per unit, which the variables declare: the unit reaches every
        // importer, also those whose schema reads units only from type definitions (fmi-rs).
        let _ = writeln!(x, "  <TypeDefinitions>");
        for u in &units {
            let _ = writeln!(
                x,
                r#"    <Float64Type name="{u}" unit="{u}"/>"#,
                u = escape(u)
            );
        }
        let _ = writeln!(x, "  </TypeDefinitions>");
    }
    let _ = writeln!(
        x,
        r#"  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, solver failures"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialisation and mode changes"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>"#
    );
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" tolerance="{}" stepSize="{}"/>"#,
        num(e.start),
        num(e.stop),
        num(e.tolerance),
        num(e.step)
    );
    let _ = writeln!(x, "  <ModelVariables>");
    for w in &layout.vars {
        let (vr, v) = (w.vr, &vars[w.vr]);
        if let Some(st) = structural.filter(|st| st.vr == vr) {
            // FMI 3.0 §2.4.7.3: the size of an array is a UInt64 structural parameter.
            let _ = writeln!(
                x,
                r#"    <UInt64 name="{}" valueReference="{vr}" description="{}" causality="structuralParameter" variability="fixed" start="{}" min="{}" max="{}"/>"#,
                escape(v.ident),
                escape(st.description),
                v.start as u64,
                st.min,
                st.max
            );
            continue;
        }
        let element = match v.ty {
            VarType::Real => "Float64",
            VarType::Integer => "Int32",
            VarType::Boolean => "Boolean",
        };
        let _ = write!(
            x,
            r#"    <{element} name="{}" valueReference="{vr}" description="{}" causality="{}""#,
            escape(&layout.name(vars, w)),
            escape(w.array.map_or(v.description, |a| a.description)),
            causality(v.causality)
        );
        let _ = write!(x, r#" variability="{}""#, variability(v.variability));
        if let Some(i) = v.initial {
            if !matches!(v.causality, Causality::Input | Causality::Parameter) {
                let _ = write!(x, r#" initial="{}""#, initial(i));
            }
        }
        if v.has_start() {
            // An array's start: its elements' values, separated by spaces.
            let s: Vec<String> = w
                .elements
                .iter()
                .map(|&e| {
                    let e = &vars[e];
                    match e.ty {
                        VarType::Real => num(e.start),
                        VarType::Integer => format!("{}", e.start as i64),
                        VarType::Boolean => (e.start != 0.0).to_string(),
                    }
                })
                .collect();
            let _ = write!(x, r#" start="{}""#, s.join(" "));
        }
        if v.ty != VarType::Boolean {
            if let Some(d) = v.derivative_of {
                let _ = write!(x, r#" derivative="{d}""#);
            }
            if !v.unit.is_empty() && v.ty == VarType::Real {
                let _ = write!(x, r#" declaredType="{}""#, escape(v.unit));
            }
            let bound = |b: f64| match v.ty {
                VarType::Real => num(b),
                _ => format!("{}", b as i64),
            };
            if v.min.is_finite() {
                let _ = write!(x, r#" min="{}""#, bound(v.min));
            }
            if v.max.is_finite() {
                let _ = write!(x, r#" max="{}""#, bound(v.max));
            }
        }
        if w.array.is_some() {
            let _ = writeln!(x, ">");
            match structural {
                Some(st) => {
                    let _ = writeln!(x, r#"      <Dimension valueReference="{}"/>"#, st.vr);
                }
                None => {
                    let _ = writeln!(x, r#"      <Dimension start="{}"/>"#, w.elements.len());
                }
            }
            let _ = writeln!(x, "    </{element}>");
        } else {
            let _ = writeln!(x, "/>");
        }
    }
    for &(vr, input) in &ders {
        let u = &vars[input];
        let unit = if u.unit.is_empty() {
            String::new()
        } else {
            format!(r#" declaredType="{}""#, escape(&per_second(u.unit)))
        };
        let _ = writeln!(
            x,
            r#"    <Float64 name="der({})" valueReference="{vr}" description="Time derivative of {} over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="{input}"{unit}/>"#,
            escape(u.ident),
            escape(u.ident),
        );
    }
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    // One entry per FMI 3.0 variable: an array's value reference stands for all its elements.
    for w in &layout.vars {
        if vars[w.vr].causality == Causality::Output {
            let _ = writeln!(x, r#"    <Output valueReference="{}"/>"#, w.vr);
        }
    }
    for w in &layout.vars {
        if vars[w.vr].derivative_of.is_some() {
            let _ = writeln!(
                x,
                r#"    <ContinuousStateDerivative valueReference="{}"/>"#,
                w.vr
            );
        }
    }
    // Initial unknowns, as in FMI 2.0: outputs, states and derivatives computed at
    // initialisation, and calculated parameters.
    for w in &layout.vars {
        let (i, v) = (w.vr, &vars[w.vr]);
        let computed = matches!(v.initial, Some(Initial::Approx | Initial::Calculated));
        let is_deriv = v.derivative_of.is_some();
        let is_state = vars.iter().any(|u| u.derivative_of == Some(i));
        if (v.causality == Causality::Output && computed)
            || v.causality == Causality::CalculatedParameter
            || ((is_deriv || is_state) && computed)
        {
            let _ = writeln!(x, r#"    <InitialUnknown valueReference="{i}"/>"#);
        }
    }
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    /// time, a scalar state s, an interleaved pair of n-element arrays (x, v) and their
    /// derivatives in the same interleaved order, as TorsionChain's table has them; then a Real
    /// input u.
    fn table_of(n: usize) -> Vec<Variable> {
        let leak = |s: String| -> &'static str { Box::leak(s.into_boxed_str()) };
        let mut t = vec![
            Variable::TIME,
            Variable {
                ident: "s",
                ..Variable::state(1.0, "m", "")
            },
        ];
        for k in 1..=n {
            t.push(Variable {
                ident: leak(format!("x_{k}")),
                ..Variable::state(0.5, "m", "").hidden().element_of("x", "xs")
            });
            t.push(Variable {
                ident: leak(format!("v_{k}")),
                ..Variable::state(0.0, "m/s", "")
                    .hidden()
                    .element_of("v", "vs")
            });
        }
        t.push(Variable {
            ident: "der_s",
            ..Variable::derivative(1, "m/s", "")
        });
        for k in 0..n {
            for (of, u, a) in [(2 + 2 * k, "m/s", "der_x"), (3 + 2 * k, "m/s2", "der_v")] {
                t.push(Variable {
                    ident: leak(format!("{a}_{}", k + 1)),
                    ..Variable::derivative(of, u, "").element_of(a, "ds")
                });
            }
        }
        t.push(Variable {
            ident: "u",
            ..Variable::input(0.0, "N", "")
        });
        t
    }

    fn table() -> Vec<Variable> {
        table_of(2)
    }

    #[test]
    fn arrays_group_their_elements_and_order_the_states() {
        let t = table();
        let l = Layout::new(&t).unwrap();
        let names: Vec<String> = l.vars.iter().map(|w| l.name(&t, w)).collect();
        assert_eq!(
            names,
            ["time", "s", "x", "v", "der(s)", "der(x)", "der(v)", "u"]
        );
        let x = l.var(2).unwrap();
        assert_eq!(x.elements, [2, 4]);
        assert!(l.var(4).is_none(), "x_2 is no FMI 3.0 variable");
        assert_eq!(l.owner(4).vr, 2);
        // Core order: s, x_1, v_1, x_2, v_2; FMI 3.0: s, x_1, x_2, v_1, v_2.
        assert_eq!(l.state_order.as_deref(), Some(&[0, 1, 3, 2, 4][..]));
    }

    #[test]
    fn inconsistent_arrays_are_rejected() {
        let mut t = table();
        t[4].unit = "mm";
        assert!(Layout::new(&t).unwrap_err().contains("differs"));
        let mut t = table();
        // der_x's elements in the wrong order: not the derivatives of x's elements in order.
        t[7].derivative_of = Some(4);
        t[9].derivative_of = Some(2);
        assert!(Layout::new(&t).unwrap_err().contains("in order"));
    }

    #[test]
    fn a_resized_table_keeps_the_value_references_of_the_binary() {
        let (t2, t3) = (table(), table_of(3));
        let base = Layout::new(&t2).unwrap();
        let l = Layout::resized(&t3, &base).unwrap();
        // FMI 3.0 value references stay those of the 2-element table: x = 2, v = 3,
        // der(x) = 7, der(v) = 8, der(u) = 12 (after the 12-variable table); the elements and u are
        // the 3-element table's indices.
        let slots = l.resolve(&t3, &[3, 7, 12]).unwrap();
        let var = |i: u32| Slot::Var(i);
        assert_eq!(
            slots,
            [
                var(3),
                var(5),
                var(7),
                var(9),
                var(11),
                var(13),
                Slot::Der(15)
            ]
        );
        assert_eq!(l.resolve(&t3, &[1]).unwrap(), [var(1)]);
        assert!(l.is_identity(&[0, 1]) && !l.is_identity(&[2]));
        let e = l.resolve(&t3, &[4]).unwrap_err();
        assert!(e.contains("element 2 of the array x"), "{e}");
        assert!(l.resolve(&t3, &[13]).unwrap_err().contains("unknown"));
        // FMI 3.0 state order over the 3-element table: s, x_1..x_3, v_1..v_3.
        assert_eq!(l.state_order.as_deref(), Some(&[0, 1, 3, 5, 2, 4, 6][..]));
        // A table with other variables is refused.
        let mut other = table_of(3);
        other.pop();
        assert!(Layout::resized(&other, &base).is_err());
    }
}
