//! The variable table: one list of scalar variables per FMU configuration, which drives get/set by
//! value reference *and* generates `<ModelVariables>`/`<ModelStructure>`, so the two cannot
//! disagree.
//!
//! A model declares its variables in [`crate::fmi2::Model::build`] through a [`VariableBuilder`]
//! and keeps the typed handles it gets back ([`Var`] for a scalar, [`VarVec`] for a vector or
//! matrix). Handles index a flat value store [`Values`] with one `Vec` per FMI type. Value
//! references are unique over all types and equal the declaration order (0, 1, 2, ...), so the
//! `index` of a variable in `<ModelStructure>` is always `vr + 1`.
//!
//! ```ignore
//! let q = vars.real_vec("arm1.q", 7).input().unit("rad").start(0.0).description("measured joint angle").add()?;
//! let ts = vars.real("Ts").parameter().unit("s").start(1e-3).min(1e-6).description("control period").add()?;
//! // in do_step:
//! self.q.copy_from_slice(values.slice(q));
//! let period = values.get(ts);
//! ```

use std::fmt;
use std::marker::PhantomData;

use super::units;

/// The four FMI 2.0 base types.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    /// The XML element name.
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

/// FMI 2.0 causality (`independent` is not supported: the layer exposes no time variable).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

impl Causality {
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI 2.0 `initial`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Initial {
    pub fn name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// Is (causality, variability, initial) one of the combinations FMI 2.0 allows? `initial = None`
/// means the attribute is absent (only inputs).
#[allow(clippy::match_like_matches_macro)] // a table reads better as a match
pub fn legal_combination(c: Causality, v: Variability, i: Option<Initial>) -> bool {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    match (c, v, i) {
        (C::Parameter, V::Fixed | V::Tunable, Some(I::Exact)) => true,
        (C::CalculatedParameter, V::Fixed | V::Tunable, Some(I::Calculated | I::Approx)) => true,
        (C::Input, V::Discrete | V::Continuous, None) => true,
        (C::Output | C::Local, V::Constant, Some(I::Exact)) => true,
        (C::Output | C::Local, V::Discrete | V::Continuous, Some(_)) => true,
        (C::Local, V::Fixed | V::Tunable, Some(I::Calculated | I::Approx)) => true,
        _ => false,
    }
}

/// The `initial` a variable gets when the model does not choose one (FMI 2.0 defaults).
fn default_initial(c: Causality, v: Variability) -> Option<Initial> {
    match (c, v) {
        (Causality::Input, _) => None,
        (Causality::Parameter, _) | (_, Variability::Constant) => Some(Initial::Exact),
        _ => Some(Initial::Calculated),
    }
}

/// Does the variable carry a start value in the description? (FMI 2.0: required for inputs and
/// for initial = exact/approx, forbidden for initial = calculated.)
pub fn needs_start(c: Causality, i: Option<Initial>) -> bool {
    c == Causality::Input || matches!(i, Some(Initial::Exact | Initial::Approx))
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for f64 {}
    impl Sealed for i32 {}
    impl Sealed for bool {}
    impl Sealed for String {}
}

/// A Rust type that stores one FMI base type: `f64` (Real), `i32` (Integer), `bool` (Boolean),
/// `String` (String).
pub trait Scalar: sealed::Sealed + Clone + PartialEq + fmt::Debug + 'static {
    const TYPE: VarType;
    fn store(values: &Values) -> &Vec<Self>;
    fn store_mut(values: &mut Values) -> &mut Vec<Self>;
    fn zero() -> Self;
    /// The value as an `f64` for bound checks (None for strings).
    fn as_f64(&self) -> Option<f64>;
    /// The value as a typed start value.
    fn to_start(&self) -> Start;
}

impl Scalar for f64 {
    const TYPE: VarType = VarType::Real;
    fn to_start(&self) -> Start {
        Start::Real(*self)
    }
    fn store(v: &Values) -> &Vec<f64> {
        &v.real
    }
    fn store_mut(v: &mut Values) -> &mut Vec<f64> {
        &mut v.real
    }
    fn zero() -> f64 {
        0.0
    }
    fn as_f64(&self) -> Option<f64> {
        Some(*self)
    }
}

impl Scalar for i32 {
    const TYPE: VarType = VarType::Integer;
    fn to_start(&self) -> Start {
        Start::Integer(*self)
    }
    fn store(v: &Values) -> &Vec<i32> {
        &v.integer
    }
    fn store_mut(v: &mut Values) -> &mut Vec<i32> {
        &mut v.integer
    }
    fn zero() -> i32 {
        0
    }
    fn as_f64(&self) -> Option<f64> {
        Some(*self as f64)
    }
}

impl Scalar for bool {
    const TYPE: VarType = VarType::Boolean;
    fn to_start(&self) -> Start {
        Start::Boolean(*self)
    }
    fn store(v: &Values) -> &Vec<bool> {
        &v.boolean
    }
    fn store_mut(v: &mut Values) -> &mut Vec<bool> {
        &mut v.boolean
    }
    fn zero() -> bool {
        false
    }
    fn as_f64(&self) -> Option<f64> {
        None
    }
}

impl Scalar for String {
    const TYPE: VarType = VarType::String;
    fn to_start(&self) -> Start {
        Start::String(self.clone())
    }
    fn store(v: &Values) -> &Vec<String> {
        &v.string
    }
    fn store_mut(v: &mut Values) -> &mut Vec<String> {
        &mut v.string
    }
    fn zero() -> String {
        String::new()
    }
    fn as_f64(&self) -> Option<f64> {
        None
    }
}

/// The value store of one instance: one flat vector per FMI type, indexed by the handles.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Values {
    pub real: Vec<f64>,
    pub integer: Vec<i32>,
    pub boolean: Vec<bool>,
    pub string: Vec<String>,
}

impl Values {
    /// Value of a scalar variable.
    #[inline]
    pub fn get<T: Scalar + Copy>(&self, v: Var<T>) -> T {
        T::store(self)[v.index as usize]
    }

    /// Reference to the value of a scalar variable (for strings).
    #[inline]
    pub fn get_ref<T: Scalar>(&self, v: Var<T>) -> &T {
        &T::store(self)[v.index as usize]
    }

    /// Writes a scalar variable (outputs and locals; inputs and parameters are written by the
    /// importer).
    #[inline]
    pub fn set<T: Scalar>(&mut self, v: Var<T>, x: T) {
        T::store_mut(self)[v.index as usize] = x;
    }

    /// The elements of a vector variable, in declaration order (row-major for matrices).
    #[inline]
    pub fn slice<T: Scalar>(&self, v: VarVec<T>) -> &[T] {
        &T::store(self)[v.index as usize..(v.index + v.len) as usize]
    }

    /// The elements of a vector variable, writable.
    #[inline]
    pub fn slice_mut<T: Scalar>(&mut self, v: VarVec<T>) -> &mut [T] {
        &mut T::store_mut(self)[v.index as usize..(v.index + v.len) as usize]
    }
}

/// Handle of a scalar variable: its value reference and its index in the store of type `T`.
pub struct Var<T> {
    vr: u32,
    index: u32,
    _t: PhantomData<fn() -> T>,
}

impl<T> Clone for Var<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Var<T> {}
impl<T> PartialEq for Var<T> {
    fn eq(&self, o: &Self) -> bool {
        self.vr == o.vr
    }
}
impl<T> fmt::Debug for Var<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Var(vr {})", self.vr)
    }
}

impl<T> Var<T> {
    /// Value reference.
    pub fn vr(self) -> u32 {
        self.vr
    }
    /// Index in the store of its type.
    pub fn index(self) -> usize {
        self.index as usize
    }
    /// Was this variable among the ones just changed?
    pub fn changed_in(self, changes: &Changes) -> bool {
        changes.vrs.contains(&self.vr)
    }
}

/// Handle of a vector (or row-major matrix) variable: `len` consecutive value references and
/// store slots.
pub struct VarVec<T> {
    vr: u32,
    index: u32,
    len: u32,
    _t: PhantomData<fn() -> T>,
}

impl<T> Clone for VarVec<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for VarVec<T> {}
impl<T> PartialEq for VarVec<T> {
    fn eq(&self, o: &Self) -> bool {
        self.vr == o.vr && self.len == o.len
    }
}
impl<T> fmt::Debug for VarVec<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "VarVec(vr {}..{})", self.vr, self.vr + self.len)
    }
}

impl<T> VarVec<T> {
    pub fn len(self) -> usize {
        self.len as usize
    }
    pub fn is_empty(self) -> bool {
        self.len == 0
    }
    /// Value reference of element `i` (0-based).
    pub fn vr(self, i: usize) -> u32 {
        assert!(
            i < self.len as usize,
            "element {i} of a vector of {}",
            self.len
        );
        self.vr + i as u32
    }
    /// Element `i` (0-based) as a scalar handle.
    pub fn element(self, i: usize) -> Var<T> {
        assert!(
            i < self.len as usize,
            "element {i} of a vector of {}",
            self.len
        );
        Var {
            vr: self.vr + i as u32,
            index: self.index + i as u32,
            _t: PhantomData,
        }
    }
    /// Was any element among the ones just changed?
    pub fn changed_in(self, changes: &Changes) -> bool {
        changes
            .vrs
            .iter()
            .any(|&vr| vr >= self.vr && vr < self.vr + self.len)
    }
}

/// The value references set in one call, handed to [`crate::fmi2::Model::tunables_changed`].
#[derive(Clone, Debug, Default)]
pub struct Changes {
    pub vrs: Vec<u32>,
}

/// Which variables an initial unknown depends on (`dependencies` in `<InitialUnknowns>`).
#[derive(Clone, Debug, PartialEq)]
pub enum Dependencies {
    /// attribute absent: depends on all knowns
    All,
    /// listed value references (empty: depends on none)
    On(Vec<u32>),
}

/// A default value's XML text and typed value.
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// One scalar variable of the table.
#[derive(Clone, Debug)]
pub struct Variable {
    /// structured name, e.g. `arm1.q[3]`
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    /// index in the store of its type
    pub index: u32,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` = attribute absent (inputs)
    pub initial: Option<Initial>,
    /// whether `initial` was chosen explicitly (written to XML) or is the FMI default (omitted)
    pub initial_explicit: bool,
    pub description: String,
    pub unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// start value, present exactly where FMI 2.0 requires one
    pub start: Option<Start>,
    /// dependencies in `<InitialUnknowns>` (used when the variable is an initial unknown)
    pub initial_dependencies: Dependencies,
    /// index of the group (scalar, vector or matrix declaration) it belongs to
    pub group: u32,
}

impl Variable {
    /// Can the importer set this variable in the given phase? (FMI 2.0 CS state table notes.)
    pub fn settable_in(&self, phase: SetPhase) -> bool {
        match phase {
            // Inputs are accepted before initialization too (importers set their start values there).
            SetPhase::Instantiated => {
                self.variability != Variability::Constant
                    && (self.causality == Causality::Input
                        || matches!(self.initial, Some(Initial::Exact | Initial::Approx)))
            }
            SetPhase::Initialization => {
                self.variability != Variability::Constant
                    && (self.causality == Causality::Input || self.initial == Some(Initial::Exact))
            }
            SetPhase::Stepping => {
                self.causality == Causality::Input
                    || (self.causality == Causality::Parameter
                        && self.variability == Variability::Tunable)
            }
        }
    }

    /// Is this variable an unknown of the initialization (listed in `<InitialUnknowns>`)?
    pub fn is_initial_unknown(&self) -> bool {
        (self.causality == Causality::Output
            && matches!(self.initial, Some(Initial::Approx | Initial::Calculated)))
            || self.causality == Causality::CalculatedParameter
    }
}

/// The phases with different set rules.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetPhase {
    Instantiated,
    Initialization,
    Stepping,
}

/// Shape of a declaration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    Scalar,
    Vector(usize),
    Matrix(usize, usize),
}

/// One declaration (scalar, vector or matrix) as the model wrote it; used by the documentation.
#[derive(Clone, Debug)]
pub struct Group {
    /// base name, e.g. `arm1.q`
    pub name: String,
    pub shape: Shape,
    /// index of its first scalar in [`VariableTable::variables`]
    pub first: u32,
    pub len: u32,
}

/// The finished table: the variables in value-reference order and the start values.
#[derive(Clone, Debug)]
pub struct VariableTable {
    pub variables: Vec<Variable>,
    pub groups: Vec<Group>,
    /// the store as it is right after instantiation (start values; zero where calculated)
    pub start_values: Values,
}

impl VariableTable {
    /// The variable with value reference `vr`.
    pub fn by_vr(&self, vr: u32) -> Option<&Variable> {
        self.variables.get(vr as usize)
    }

    /// The variable called `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Units used by at least one variable, in the order of [`units::UNITS`].
    pub fn used_units(&self) -> Vec<&'static units::UnitDef> {
        units::UNITS
            .iter()
            .filter(|u| self.variables.iter().any(|v| v.unit == Some(u.name)))
            .collect()
    }
}

/// Collects declarations; the layer hands one to [`crate::fmi2::Model::build`].
#[derive(Default)]
pub struct VariableBuilder {
    variables: Vec<Variable>,
    groups: Vec<Group>,
    values: Values,
    names: std::collections::HashSet<String>,
}

/// Largest number of scalar variables one FMU may declare (bounds memory for absurd configs).
pub const MAX_VARIABLES: usize = 1 << 20;

impl VariableBuilder {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn real(&mut self, name: &str) -> Decl<'_, f64, One> {
        Decl::new(self, name, Shape::Scalar)
    }
    pub fn integer(&mut self, name: &str) -> Decl<'_, i32, One> {
        Decl::new(self, name, Shape::Scalar)
    }
    pub fn boolean(&mut self, name: &str) -> Decl<'_, bool, One> {
        Decl::new(self, name, Shape::Scalar)
    }
    pub fn string(&mut self, name: &str) -> Decl<'_, String, One> {
        Decl::new(self, name, Shape::Scalar)
    }
    /// A vector `name[1]..name[len]`.
    pub fn real_vec(&mut self, name: &str, len: usize) -> Decl<'_, f64, Many> {
        Decl::new(self, name, Shape::Vector(len))
    }
    pub fn integer_vec(&mut self, name: &str, len: usize) -> Decl<'_, i32, Many> {
        Decl::new(self, name, Shape::Vector(len))
    }
    pub fn boolean_vec(&mut self, name: &str, len: usize) -> Decl<'_, bool, Many> {
        Decl::new(self, name, Shape::Vector(len))
    }
    /// A matrix `name[1,1]..name[rows,cols]`, stored row-major.
    pub fn real_mat(&mut self, name: &str, rows: usize, cols: usize) -> Decl<'_, f64, Many> {
        Decl::new(self, name, Shape::Matrix(rows, cols))
    }

    /// Number of scalar variables declared so far.
    pub fn len(&self) -> usize {
        self.variables.len()
    }
    pub fn is_empty(&self) -> bool {
        self.variables.is_empty()
    }

    /// The finished table.
    pub fn finish(self) -> Result<VariableTable, String> {
        for v in &self.variables {
            if let Dependencies::On(deps) = &v.initial_dependencies {
                for &d in deps {
                    let Some(k) = self.variables.get(d as usize) else {
                        return Err(format!(
                            "variable '{}' depends on unknown value reference {d}",
                            v.name
                        ));
                    };
                    let known = k.causality == Causality::Input
                        || (k.causality != Causality::CalculatedParameter
                            && k.initial == Some(Initial::Exact));
                    if !known {
                        return Err(format!(
                            "variable '{}' depends on '{}', which is not a known of the initialization (an input or a variable with initial=\"exact\")",
                            v.name, k.name
                        ));
                    }
                }
            }
        }
        Ok(VariableTable {
            variables: self.variables,
            groups: self.groups,
            start_values: self.values,
        })
    }
}

/// Marker: the declaration is a scalar ([`Var`]).
pub struct One;
/// Marker: the declaration is a vector or matrix ([`VarVec`]).
pub struct Many;

/// A declaration under construction; finish it with `add()`.
pub struct Decl<'a, T: Scalar, S> {
    builder: &'a mut VariableBuilder,
    name: String,
    shape: Shape,
    causality: Option<Causality>,
    variability: Option<Variability>,
    initial: Option<Initial>,
    start: Vec<T>,
    unit: Option<String>,
    min: Vec<f64>,
    max: Vec<f64>,
    description: String,
    element_descriptions: Option<Vec<String>>,
    dependencies: Dependencies,
    _s: PhantomData<S>,
}

impl<'a, T: Scalar, S> Decl<'a, T, S> {
    fn new(builder: &'a mut VariableBuilder, name: &str, shape: Shape) -> Self {
        Decl {
            builder,
            name: name.to_string(),
            shape,
            causality: None,
            variability: None,
            initial: None,
            start: Vec::new(),
            unit: None,
            min: Vec::new(),
            max: Vec::new(),
            description: String::new(),
            element_descriptions: None,
            dependencies: Dependencies::All,
            _s: PhantomData,
        }
    }

    /// causality = input (start required: give one with `start`).
    pub fn input(mut self) -> Self {
        self.causality = Some(Causality::Input);
        self
    }
    /// causality = output.
    pub fn output(mut self) -> Self {
        self.causality = Some(Causality::Output);
        self
    }
    /// causality = parameter, variability = fixed unless `tunable()` follows.
    pub fn parameter(mut self) -> Self {
        self.causality = Some(Causality::Parameter);
        self
    }
    /// causality = calculatedParameter (computed by the model in `calculate_initial_values`).
    pub fn calculated_parameter(mut self) -> Self {
        self.causality = Some(Causality::CalculatedParameter);
        self
    }
    /// causality = local (exposed for plotting, not connectable).
    pub fn local(mut self) -> Self {
        self.causality = Some(Causality::Local);
        self
    }
    pub fn variability(mut self, v: Variability) -> Self {
        self.variability = Some(v);
        self
    }
    /// variability = tunable (the importer may change it between steps).
    pub fn tunable(self) -> Self {
        self.variability(Variability::Tunable)
    }
    /// variability = fixed.
    pub fn fixed(self) -> Self {
        self.variability(Variability::Fixed)
    }
    /// variability = discrete (changes only at communication points or internal sample ticks).
    pub fn discrete(self) -> Self {
        self.variability(Variability::Discrete)
    }
    /// variability = continuous (Real only).
    pub fn continuous(self) -> Self {
        self.variability(Variability::Continuous)
    }
    pub fn initial(mut self, i: Initial) -> Self {
        self.initial = Some(i);
        self
    }
    /// Start value of every element.
    pub fn start(mut self, x: T) -> Self {
        self.start = vec![x];
        self
    }
    /// Start value per element.
    pub fn starts(mut self, xs: &[T]) -> Self {
        self.start = xs.to_vec();
        self
    }
    /// Unit (must be listed in [`units::UNITS`]).
    pub fn unit(mut self, u: &str) -> Self {
        self.unit = Some(u.to_string());
        self
    }
    /// Lower bound of every element (Real and Integer).
    pub fn min(mut self, x: f64) -> Self {
        self.min = vec![x];
        self
    }
    /// Upper bound of every element (Real and Integer).
    pub fn max(mut self, x: f64) -> Self {
        self.max = vec![x];
        self
    }
    /// Lower bound per element.
    pub fn mins(mut self, xs: &[f64]) -> Self {
        self.min = xs.to_vec();
        self
    }
    /// Upper bound per element.
    pub fn maxs(mut self, xs: &[f64]) -> Self {
        self.max = xs.to_vec();
        self
    }
    /// Description (required); for vectors the element index is appended unless per-element
    /// descriptions are given.
    pub fn description(mut self, d: &str) -> Self {
        self.description = d.to_string();
        self
    }
    /// One description per element.
    pub fn element_descriptions(mut self, d: Vec<String>) -> Self {
        self.element_descriptions = Some(d);
        self
    }
    /// For an initial unknown (calculated output or calculated parameter): the knowns it depends
    /// on at initialization. Without this call it depends on all knowns.
    pub fn initial_depends_on(mut self, vrs: Vec<u32>) -> Self {
        self.dependencies = Dependencies::On(vrs);
        self
    }

    fn len(&self) -> usize {
        match self.shape {
            Shape::Scalar => 1,
            Shape::Vector(n) => n,
            Shape::Matrix(r, c) => r * c,
        }
    }

    fn element_name(&self, i: usize) -> String {
        match self.shape {
            Shape::Scalar => self.name.clone(),
            Shape::Vector(_) => format!("{}[{}]", self.name, i + 1),
            Shape::Matrix(_, c) => format!("{}[{},{}]", self.name, i / c + 1, i % c + 1),
        }
    }

    fn per_element<X: Clone>(
        &self,
        xs: &[X],
        what: &str,
        n: usize,
    ) -> Result<Vec<Option<X>>, String> {
        match xs.len() {
            0 => Ok(vec![None; n]),
            1 => Ok(vec![Some(xs[0].clone()); n]),
            k if k == n => Ok(xs.iter().cloned().map(Some).collect()),
            k => Err(format!(
                "variable '{}': {k} {what} values given for {n} elements",
                self.name
            )),
        }
    }

    /// Validates the declaration and appends its scalars; returns (first vr, first store index).
    fn push(self) -> Result<(u32, u32, u32), String> {
        let name = self.name.clone();
        let n = self.len();
        let err = |m: String| Err(format!("variable '{name}': {m}"));
        if n == 0 {
            return err("has zero elements".into());
        }
        if self.builder.variables.len() + n > MAX_VARIABLES {
            return err(format!("more than {MAX_VARIABLES} scalar variables"));
        }
        check_name(&self.name).map_err(|m| format!("variable '{name}': {m}"))?;
        let Some(causality) = self.causality else {
            return err("no causality given (input, output, parameter, ...)".into());
        };
        let ty = T::TYPE;
        let variability = self.variability.unwrap_or(match causality {
            Causality::Parameter | Causality::CalculatedParameter => Variability::Fixed,
            _ if ty == VarType::Real => Variability::Continuous,
            _ => Variability::Discrete,
        });
        if ty != VarType::Real && variability == Variability::Continuous {
            return err(format!("a {} variable cannot be continuous", ty.name()));
        }
        let initial_explicit = self.initial.is_some();
        let initial = if causality == Causality::Input {
            if self.initial.is_some() {
                return err("an input has no 'initial' attribute".into());
            }
            None
        } else {
            self.initial.or(default_initial(causality, variability))
        };
        if !legal_combination(causality, variability, initial) {
            return err(format!(
                "causality={} variability={} initial={} is not a legal FMI 2.0 combination",
                causality.name(),
                variability.name(),
                initial.map_or("(none)", |i| i.name())
            ));
        }
        if self.description.trim().is_empty() && self.element_descriptions.is_none() {
            return err("has no description".into());
        }
        let unit = match &self.unit {
            None => None,
            Some(u) => {
                if ty == VarType::Boolean || ty == VarType::String {
                    return err(format!("a {} variable has no unit", ty.name()));
                }
                Some(
                    units::find(u)
                        .map(|d| d.name)
                        .ok_or_else(|| format!("variable '{name}': unknown unit '{u}'"))?,
                )
            }
        };
        if (ty == VarType::Boolean || ty == VarType::String)
            && (!self.min.is_empty() || !self.max.is_empty())
        {
            return err(format!("a {} variable has no min/max", ty.name()));
        }
        let with_start = needs_start(causality, initial);
        if with_start && self.start.is_empty() {
            return err(format!(
                "causality={} initial={} requires a start value",
                causality.name(),
                initial.map_or("(none)", |i| i.name())
            ));
        }
        if !with_start && !self.start.is_empty() {
            return err("initial=calculated: a start value is not allowed".into());
        }
        let starts = self.per_element(&self.start, "start", n)?;
        let mut mins = self.per_element(&self.min, "min", n)?;
        let mut maxs = self.per_element(&self.max, "max", n)?;
        // every settable Real/Integer parameter gets a range: what it does not declare, its unit does
        if causality == Causality::Parameter && matches!(ty, VarType::Real | VarType::Integer) {
            let b = if ty == VarType::Integer {
                1e6
            } else {
                units::parameter_bound(unit)
            };
            mins.iter_mut().for_each(|m| _ = m.get_or_insert(-b));
            maxs.iter_mut().for_each(|m| _ = m.get_or_insert(b));
        }
        if let Some(d) = &self.element_descriptions {
            if d.len() != n {
                return err(format!("{} element descriptions for {n} elements", d.len()));
            }
        }
        for i in 0..n {
            let el = self.element_name(i);
            if self.builder.names.contains(&el) {
                return Err(format!("variable name '{el}' is declared twice"));
            }
            let (lo, hi) = (mins[i], maxs[i]);
            if lo.is_some_and(f64::is_nan) || hi.is_some_and(f64::is_nan) {
                return Err(format!("variable '{el}': min/max is NaN"));
            }
            if let (Some(lo), Some(hi)) = (lo, hi) {
                if lo > hi {
                    return Err(format!("variable '{el}': min {lo} > max {hi}"));
                }
            }
            if let Some(x) = starts[i].as_ref().and_then(|s| s.as_f64()) {
                if x.is_nan() {
                    return Err(format!("variable '{el}': start value is NaN"));
                }
                if lo.is_some_and(|lo| x < lo) || hi.is_some_and(|hi| x > hi) {
                    return Err(format!(
                        "variable '{el}': start {x} outside [{}, {}]",
                        lo.unwrap_or(f64::NEG_INFINITY),
                        hi.unwrap_or(f64::INFINITY)
                    ));
                }
            }
            if ty == VarType::Integer {
                for b in [lo, hi].into_iter().flatten() {
                    if b.fract() != 0.0 || b < i32::MIN as f64 || b > i32::MAX as f64 {
                        return Err(format!("variable '{el}': integer bound {b} is not an i32"));
                    }
                }
            }
        }
        let vr0 = self.builder.variables.len() as u32;
        let index0 = T::store(&self.builder.values).len() as u32;
        let group = self.builder.groups.len() as u32;
        for i in 0..n {
            let el = self.element_name(i);
            let description = match &self.element_descriptions {
                Some(d) => d[i].clone(),
                None if n == 1 => self.description.clone(),
                None => format!(
                    "{} [{}]",
                    self.description,
                    &el[self.name.len() + 1..el.len() - 1]
                ),
            };
            let value = starts[i].clone().unwrap_or_else(T::zero);
            let start = starts[i].as_ref().map(|s| s.to_start());
            self.builder.names.insert(el.clone());
            self.builder.variables.push(Variable {
                name: el,
                vr: vr0 + i as u32,
                ty,
                index: index0 + i as u32,
                causality,
                variability,
                initial,
                initial_explicit: initial_explicit && causality != Causality::Input,
                description,
                unit,
                min: mins[i],
                max: maxs[i],
                start,
                initial_dependencies: self.dependencies.clone(),
                group,
            });
            T::store_mut(&mut self.builder.values).push(value);
        }
        self.builder.groups.push(Group {
            name: self.name.clone(),
            shape: self.shape,
            first: vr0,
            len: n as u32,
        });
        Ok((vr0, index0, n as u32))
    }
}

impl<T: Scalar> Decl<'_, T, One> {
    /// Adds the scalar variable.
    pub fn add(self) -> Result<Var<T>, String> {
        let (vr, index, _) = self.push()?;
        Ok(Var {
            vr,
            index,
            _t: PhantomData,
        })
    }
}

impl<T: Scalar> Decl<'_, T, Many> {
    /// Adds the vector or matrix variable.
    pub fn add(self) -> Result<VarVec<T>, String> {
        let (vr, index, len) = self.push()?;
        Ok(VarVec {
            vr,
            index,
            len,
            _t: PhantomData,
        })
    }
}

/// A base name in the structured convention: identifiers `[A-Za-z_][A-Za-z0-9_]*` joined by '.',
/// each optionally followed by `[i]` or `[i,j]` with 1-based indices.
fn check_name(name: &str) -> Result<(), String> {
    if name.is_empty() || name.len() > 200 {
        return Err("a name must have 1 to 200 characters".into());
    }
    for part in name.split('.') {
        let (ident, index) = match part.find('[') {
            Some(i) => (&part[..i], Some(&part[i..])),
            None => (part, None),
        };
        let mut chars = ident.chars();
        let ok_first = chars
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
        if !ok_first || !chars.all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(format!(
                "'{part}' is not an identifier of the structured naming convention"
            ));
        }
        if let Some(idx) = index {
            let inner = idx.strip_prefix('[').and_then(|s| s.strip_suffix(']'));
            let ok = inner.is_some_and(|s| {
                s.split(',').all(|k| {
                    !k.is_empty() && k.bytes().all(|b| b.is_ascii_digit()) && !k.starts_with('0')
                })
            });
            if !ok {
                return Err(format!("'{part}' has a malformed array index"));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declares_vectors_and_scalars() {
        let mut b = VariableBuilder::new();
        let q = b
            .real_vec("arm1.q", 3)
            .input()
            .unit("rad")
            .start(0.5)
            .description("angle")
            .add()
            .unwrap();
        let k = b
            .real_mat("K", 2, 2)
            .parameter()
            .tunable()
            .starts(&[1.0, 0.0, 0.0, 2.0])
            .description("gain")
            .add()
            .unwrap();
        let m = b
            .integer("mode")
            .parameter()
            .start(2)
            .min(0.0)
            .max(3.0)
            .description("mode")
            .add()
            .unwrap();
        let t = b.table_done();
        assert_eq!(q.vr(0), 0);
        assert_eq!(k.vr(3), 6);
        assert_eq!(m.vr(), 7);
        assert_eq!(t.variables[2].name, "arm1.q[3]");
        assert_eq!(t.variables[5].name, "K[2,1]");
        assert_eq!(t.variables[2].description, "angle [3]");
        assert_eq!(t.start_values.slice(k), &[1.0, 0.0, 0.0, 2.0]);
        assert_eq!(t.start_values.get(m), 2);
        assert_eq!(t.variables[0].initial, None);
        assert_eq!(t.variables[3].initial, Some(Initial::Exact));
    }

    impl VariableBuilder {
        fn table_done(self) -> VariableTable {
            self.finish().unwrap()
        }
    }

    #[test]
    fn rejects_bad_declarations() {
        let mut b = VariableBuilder::new();
        assert!(
            b.real("x")
                .input()
                .description("d")
                .add()
                .unwrap_err()
                .contains("requires a start")
        );
        assert!(
            b.real("x")
                .output()
                .start(1.0)
                .description("d")
                .add()
                .unwrap_err()
                .contains("not allowed")
        );
        assert!(
            b.real("x")
                .input()
                .start(0.0)
                .add()
                .unwrap_err()
                .contains("no description")
        );
        assert!(
            b.real("x")
                .input()
                .start(0.0)
                .unit("furlong")
                .description("d")
                .add()
                .unwrap_err()
                .contains("unknown unit")
        );
        assert!(
            b.integer("x")
                .input()
                .continuous()
                .start(0)
                .description("d")
                .add()
                .unwrap_err()
                .contains("continuous")
        );
        assert!(
            b.real("x")
                .parameter()
                .discrete()
                .start(0.0)
                .description("d")
                .add()
                .unwrap_err()
                .contains("legal")
        );
        assert!(
            b.real("1x")
                .local()
                .description("d")
                .add()
                .unwrap_err()
                .contains("identifier")
        );
        assert!(
            b.real("x")
                .parameter()
                .start(5.0)
                .max(1.0)
                .description("d")
                .add()
                .unwrap_err()
                .contains("outside")
        );
        b.real("x")
            .parameter()
            .start(0.0)
            .description("d")
            .add()
            .unwrap();
        assert!(
            b.real("x")
                .parameter()
                .start(0.0)
                .description("d")
                .add()
                .unwrap_err()
                .contains("twice")
        );
        assert!(
            b.real_vec("v", 3)
                .parameter()
                .starts(&[1.0, 2.0])
                .description("d")
                .add()
                .unwrap_err()
                .contains("2 start")
        );
    }

    #[test]
    fn legal_combinations_match_fmi2() {
        use Causality::*;
        use Variability::*;
        assert!(legal_combination(Parameter, Tunable, Some(Initial::Exact)));
        assert!(!legal_combination(
            Parameter,
            Tunable,
            Some(Initial::Approx)
        ));
        assert!(legal_combination(Input, Continuous, None));
        assert!(!legal_combination(Input, Fixed, None));
        assert!(legal_combination(Output, Discrete, Some(Initial::Exact)));
        assert!(!legal_combination(Output, Fixed, Some(Initial::Calculated)));
        assert!(legal_combination(Local, Fixed, Some(Initial::Calculated)));
        assert!(!legal_combination(Local, Fixed, Some(Initial::Exact)));
    }
}
