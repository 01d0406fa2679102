//! Function graphs: quantities (aerodynamic coefficients, forces) computed from named
//! inputs through named variables, each defined by an [`Expr`] over inputs, other
//! variables, constants, operations and gridded tables ([`table`]).
//!
//! A [`GraphBuilder`] collects input names and variable definitions, in any order;
//! [`GraphBuilder::compile`] checks them (an unknown name is refused naming it and the
//! variable that uses it, a cycle naming its variables), orders the variables so that
//! each comes after what it uses, and gives a [`Graph`]: a flat list of operations,
//! evaluated at any [`Scalar`] into a caller-owned [`Workspace`] without allocating.
//! Inputs and variables are looked up by name once ([`Graph::input`], [`Graph::index`])
//! and then read by index.
//!
//! Derivatives: everything is evaluated in the generic scalar, so dual numbers carry
//! exact derivatives. Where a function's slope jumps, the side is fixed: `abs` takes
//! the right-hand derivative at 0, `min` and `max` the first argument's on a tie, a
//! piecewise choice or comparison decides on value parts and carries only the chosen
//! piece's derivative, and a table takes the right-hand derivative at an interior
//! breakpoint and the inside cell's at an end breakpoint ([`table`]). `docs/function-graphs.md`
//! describes the node set for users.
//!
//! Tables whose dimensions share a breakpoint set and rule, and are given the same
//! argument, share one search per evaluation: compile places each such argument once.

mod expr;
pub mod table;

/// The user guide's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../../../docs/function-graphs.md")]
struct FunctionGraphsGuide;

use std::collections::HashMap;
use std::ops::Range;

pub use expr::{Binary, Expr, Unary};

use crate::scalar::Scalar;
use table::{BreakpointPool, Dimension, Table};

/// Why a graph was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GraphError {
    /// A name declared twice (as inputs, variables, or one of each).
    #[error("'{name}' is declared twice")]
    Duplicate {
        /// The name.
        name: String,
    },
    /// A reference to a name that is neither an input nor a variable.
    #[error("variable '{referenced_by}' uses '{name}', which is neither an input nor a variable")]
    Unknown {
        /// The unknown name.
        name: String,
        /// The variable whose definition uses it.
        referenced_by: String,
    },
    /// Variables defined in terms of each other.
    #[error("the variables form a cycle: {}", cycle.join(" -> "))]
    Cycle {
        /// The variables around the cycle, the first repeated at the end.
        cycle: Vec<String>,
    },
    /// A table given the wrong number of arguments.
    #[error(
        "variable '{variable}': table '{table}' has {expected} dimensions, given {found} arguments"
    )]
    TableArguments {
        /// The variable whose definition uses the table.
        variable: String,
        /// The table's name.
        table: String,
        /// Its number of dimensions.
        expected: usize,
        /// The number of arguments given.
        found: usize,
    },
    /// A name asked of a graph that has no such input or variable.
    #[error("the graph has no {what} '{name}'")]
    Missing {
        /// What was asked for (`input`, `variable`, `output`).
        what: &'static str,
        /// The name.
        name: String,
    },
}

/// Inputs and variable definitions, to be checked and ordered by [`GraphBuilder::compile`].
#[derive(Debug, Clone, Default)]
pub struct GraphBuilder {
    inputs: Vec<String>,
    variables: Vec<(String, Expr)>,
}

impl GraphBuilder {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// Declares an input (its slot in [`Graph::eval`]'s inputs is its declaration order).
    pub fn input(&mut self, name: &str) -> &mut Self {
        self.inputs.push(name.to_string());
        self
    }

    /// Defines a variable; definitions may refer to variables defined later.
    pub fn define(&mut self, name: &str, expr: Expr) -> &mut Self {
        self.variables.push((name.to_string(), expr));
        self
    }

    /// The variables defined so far, `(name, expression)`, in definition order.
    pub fn definitions(&self) -> &[(String, Expr)] {
        &self.variables
    }

    /// The checked, ordered graph.
    pub fn compile(&self) -> Result<Graph, GraphError> {
        Compiler::new(self)?.compile()
    }
}

/// An operation writing one value slot; arguments are slots.
#[derive(Debug, Clone, PartialEq)]
enum Op {
    Const(f64),
    Unary(Unary, usize),
    Binary(Binary, usize, usize),
    /// `a^c` for a constant exponent `c`.
    PowConst(usize, f64),
    /// `a^b` for an exponent `b` that is piecewise constant (a choice among constants):
    /// `a^b` at the value of `b`, whose derivative is zero.
    PowStep(usize, usize),
    /// `a c` for a constant `c` (a unit conversion, a gain).
    Scale(usize, f64),
    /// Terms in `operands`.
    Sum(Range<usize>),
    /// Factors in `operands`.
    Product(Range<usize>),
    Choose {
        condition: usize,
        then: usize,
        otherwise: usize,
    },
    /// Places the argument in `dimensions[dimension]`: the fraction in its slot, the
    /// cell in `cells[cell]`.
    Locate {
        dimension: usize,
        argument: usize,
        cell: usize,
    },
    /// `tables[table]` at the located arguments `located[range]`.
    Table {
        table: usize,
        located: Range<usize>,
    },
}

/// A compiled function graph (module docs). Immutable; evaluate it with
/// [`Graph::eval`].
#[derive(Debug, Clone, PartialEq)]
pub struct Graph {
    inputs: Vec<String>,
    /// Slot of every input and variable by name.
    names: HashMap<String, usize>,
    /// The operation writing slot `inputs.len() + i`.
    ops: Vec<Op>,
    operands: Vec<usize>,
    tables: Vec<Table>,
    dimensions: Vec<Dimension>,
    /// `(cell, fraction slot)` of each located table argument.
    located: Vec<(usize, usize)>,
    cells: usize,
    /// The values of the constant operations that lead `ops` (a pruned graph places its
    /// constants first): written in one pass, without dispatching on each.
    constants: Vec<f64>,
}

/// Values and table cells of one evaluation, owned by the caller and reused.
#[derive(Debug, Clone)]
pub struct Workspace<T> {
    values: Vec<T>,
    cells: Vec<usize>,
}

impl<T: Scalar> Workspace<T> {
    /// The value in slot `index` ([`Graph::index`]) after [`Graph::eval`].
    pub fn value(&self, index: usize) -> T {
        self.values[index]
    }
}

/// How many operations of each kind one evaluation of a graph performs
/// ([`Graph::census`]): what its cost is made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Census {
    /// Constants (written once per evaluation, no arithmetic).
    pub constants: usize,
    /// Additions, subtractions, multiplications (a sum or product of `n` terms counts
    /// `n - 1`), divisions, negations, absolute values and squares.
    pub arithmetic: usize,
    /// Comparisons, logic, minima and maxima, floors and ceilings, and choices.
    pub comparisons: usize,
    /// Square roots.
    pub square_roots: usize,
    /// Powers other than the square (a call to `pow`).
    pub powers: usize,
    /// Exponentials, logarithms, trigonometric and inverse trigonometric functions.
    pub transcendental: usize,
    /// Arguments placed in a table dimension (a breakpoint search and a division).
    pub placements: usize,
    /// Table interpolations by number of dimensions: `tables[d - 1]` of `d` dimensions
    /// (the last entry counts three and more).
    pub tables: [usize; 3],
}

/// The operations of a graph that depend on one input ([`Graph::cone`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Cone(Vec<usize>);

impl Cone {
    /// Number of operations in it.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// Whether it holds no operation (the input reaches no value).
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

impl Graph {
    /// The input names, in slot order.
    pub fn inputs(&self) -> &[String] {
        &self.inputs
    }

    /// The slot of input `name` among [`Graph::eval`]'s inputs.
    pub fn input(&self, name: &str) -> Result<usize, GraphError> {
        self.inputs
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| GraphError::Missing {
                what: "input",
                name: name.to_string(),
            })
    }

    /// The value slot of an input or variable, to read from a [`Workspace`].
    pub fn index(&self, name: &str) -> Result<usize, GraphError> {
        self.names
            .get(name)
            .copied()
            .ok_or_else(|| GraphError::Missing {
                what: "variable",
                name: name.to_string(),
            })
    }

    /// Number of value slots (inputs and operations).
    pub fn value_count(&self) -> usize {
        self.inputs.len() + self.ops.len()
    }

    /// Number of table cells an evaluation places.
    pub fn cell_count(&self) -> usize {
        self.cells
    }

    /// The graph reduced to what the value slots `keep` need: every input stays (at its
    /// slot), operations nothing kept depends on go, and the names of the values that
    /// remain are kept. Gives the graph and the new slots of `keep`.
    pub fn pruned(&self, keep: &[usize]) -> (Graph, Vec<usize>) {
        let first = self.inputs.len();
        let mut needed = vec![false; self.value_count()];
        for &k in keep {
            needed[k] = true;
        }
        for (i, op) in self.ops.iter().enumerate().rev() {
            if !needed[first + i] {
                continue;
            }
            let mut mark = |a: usize| needed[a] = true;
            match op {
                Op::Const(_) => {}
                &Op::Unary(_, a) | &Op::PowConst(a, _) | &Op::Scale(a, _) => mark(a),
                &Op::Binary(_, a, b) | &Op::PowStep(a, b) => {
                    mark(a);
                    mark(b);
                }
                Op::Sum(r) | Op::Product(r) => {
                    self.operands[r.clone()].iter().for_each(|&a| mark(a))
                }
                &Op::Choose {
                    condition,
                    then,
                    otherwise,
                } => {
                    mark(condition);
                    mark(then);
                    mark(otherwise);
                }
                &Op::Locate { argument, .. } => mark(argument),
                Op::Table { located, .. } => self.located[located.clone()]
                    .iter()
                    .for_each(|&(_, f)| mark(f)),
            }
        }
        let mut slot: Vec<Option<usize>> = (0..first)
            .map(Some)
            .chain((first..self.value_count()).map(|_| None))
            .collect();
        let mut cell: HashMap<usize, usize> = HashMap::new();
        let mut out = Graph {
            inputs: self.inputs.clone(),
            names: HashMap::new(),
            ops: Vec::new(),
            operands: Vec::new(),
            tables: Vec::new(),
            dimensions: self.dimensions.clone(),
            located: Vec::new(),
            cells: 0,
            constants: Vec::new(),
        };
        // The constants first (they use nothing), then the rest in their order.
        let is_constant = |i: &usize| matches!(self.ops[*i], Op::Const(_));
        let kept: Vec<usize> = (0..self.ops.len()).filter(|&i| needed[first + i]).collect();
        let order = kept
            .iter()
            .copied()
            .filter(is_constant)
            .chain(kept.iter().copied().filter(|i| !is_constant(i)));
        for i in order {
            let op = &self.ops[i];
            let s = |a: usize| slot[a].expect("an argument comes before its use");
            let op = match op {
                Op::Const(c) => Op::Const(*c),
                &Op::Unary(u, a) => Op::Unary(u, s(a)),
                &Op::Binary(b, x, y) => Op::Binary(b, s(x), s(y)),
                &Op::PowConst(a, c) => Op::PowConst(s(a), c),
                &Op::PowStep(a, b) => Op::PowStep(s(a), s(b)),
                &Op::Scale(a, c) => Op::Scale(s(a), c),
                Op::Sum(r) | Op::Product(r) => {
                    let start = out.operands.len();
                    out.operands
                        .extend(self.operands[r.clone()].iter().map(|&a| s(a)));
                    let range = start..out.operands.len();
                    if matches!(op, Op::Sum(_)) {
                        Op::Sum(range)
                    } else {
                        Op::Product(range)
                    }
                }
                &Op::Choose {
                    condition,
                    then,
                    otherwise,
                } => Op::Choose {
                    condition: s(condition),
                    then: s(then),
                    otherwise: s(otherwise),
                },
                &Op::Locate {
                    dimension,
                    argument,
                    cell: c,
                } => {
                    let next = out.cells;
                    out.cells += 1;
                    cell.insert(c, next);
                    Op::Locate {
                        dimension,
                        argument: s(argument),
                        cell: next,
                    }
                }
                Op::Table { table, located } => {
                    let start = out.located.len();
                    out.located.extend(
                        self.located[located.clone()]
                            .iter()
                            .map(|&(c, f)| (cell[&c], s(f))),
                    );
                    out.tables.push(self.tables[*table].clone());
                    Op::Table {
                        table: out.tables.len() - 1,
                        located: start..out.located.len(),
                    }
                }
            };
            out.ops.push(op);
            slot[first + i] = Some(first + out.ops.len() - 1);
        }
        out.names = self
            .names
            .iter()
            .filter_map(|(n, &v)| slot[v].map(|v| (n.clone(), v)))
            .collect();
        out.constants = out
            .ops
            .iter()
            .map_while(|op| match op {
                Op::Const(c) => Some(*c),
                _ => None,
            })
            .collect();
        let kept = keep.iter().map(|&k| slot[k].expect("kept")).collect();
        (out, kept)
    }

    /// A workspace for this graph.
    pub fn workspace<T: Scalar>(&self) -> Workspace<T> {
        Workspace {
            values: vec![T::zero(); self.value_count()],
            cells: vec![0; self.cells],
        }
    }

    /// Evaluates the graph at `inputs` (one per input, in slot order) into `work`.
    ///
    /// # Panics
    /// If `inputs` or `work` are not this graph's sizes.
    pub fn eval<T: Scalar>(&self, inputs: &[T], work: &mut Workspace<T>) {
        assert_eq!(inputs.len(), self.inputs.len(), "graph inputs");
        work.values[..inputs.len()].copy_from_slice(inputs);
        self.eval_in(&mut work.values, &mut work.cells);
    }

    /// Evaluates the graph in caller-owned slices: `values` ([`Graph::value_count`]
    /// long) holds the inputs in its first slots and receives every variable, `cells`
    /// ([`Graph::cell_count`] long) the table cells.
    ///
    /// # Panics
    /// If the slices are not this graph's sizes.
    pub fn eval_in<T: Scalar>(&self, values: &mut [T], cells: &mut [usize]) {
        assert_eq!(values.len(), self.value_count(), "graph values");
        assert_eq!(cells.len(), self.cells, "graph cells");
        let first = self.inputs.len();
        let leading = self.constants.len();
        for (v, &c) in values[first..first + leading]
            .iter_mut()
            .zip(&self.constants)
        {
            *v = T::cst(c);
        }
        for (i, op) in self.ops.iter().enumerate().skip(leading) {
            values[first + i] = self.op(op, values, cells);
        }
    }

    /// The operations of one evaluation by kind ([`Census`]).
    pub fn census(&self) -> Census {
        let mut n = Census::default();
        for op in &self.ops {
            match op {
                Op::Const(_) => n.constants += 1,
                Op::Unary(Unary::Neg | Unary::Abs, _) => n.arithmetic += 1,
                Op::Unary(Unary::Sqrt, _) => n.square_roots += 1,
                Op::Unary(Unary::Floor | Unary::Ceil | Unary::Not, _) => n.comparisons += 1,
                Op::Unary(..) => n.transcendental += 1,
                Op::Binary(Binary::Sub | Binary::Div, ..) | Op::Scale(..) => n.arithmetic += 1,
                Op::Binary(Binary::Pow, ..) => n.powers += 1,
                Op::Binary(Binary::Atan2, ..) => n.transcendental += 1,
                Op::Binary(..) | Op::Choose { .. } => n.comparisons += 1,
                Op::PowConst(_, 2.0) => n.arithmetic += 1,
                Op::PowConst(..) | Op::PowStep(..) => n.powers += 1,
                Op::Sum(r) | Op::Product(r) => n.arithmetic += r.len().saturating_sub(1),
                Op::Locate { .. } => n.placements += 1,
                Op::Table { located, .. } => n.tables[located.len().clamp(1, 3) - 1] += 1,
            }
        }
        n
    }

    /// The operations that depend on input slot `input` ([`Graph::depends_on`]), in
    /// evaluation order: what [`Graph::reeval_in`] must recompute after that input
    /// changes.
    pub fn cone(&self, input: usize) -> Cone {
        let first = self.inputs.len();
        let depends = self.dependence(input);
        Cone(
            (0..self.ops.len())
                .filter(|&i| depends[first + i])
                .collect(),
        )
    }

    /// Re-evaluates, in `values` and `cells` of a graph already evaluated
    /// ([`Graph::eval_in`]), only the operations of `cone` (of the one input changed
    /// since): every other value stays as it is, which is what a full evaluation gives,
    /// since none of them depends on that input.
    ///
    /// # Panics
    /// If the slices are not this graph's sizes, or `cone` is not this graph's.
    pub fn reeval_in<T: Scalar>(&self, cone: &Cone, values: &mut [T], cells: &mut [usize]) {
        assert_eq!(values.len(), self.value_count(), "graph values");
        assert_eq!(cells.len(), self.cells, "graph cells");
        let first = self.inputs.len();
        for &i in &cone.0 {
            values[first + i] = self.op(&self.ops[i], values, cells);
        }
    }

    /// The value of one operation, its arguments in `values` (a table placement also
    /// writes its cell).
    #[inline(always)]
    fn op<T: Scalar>(&self, op: &Op, values: &[T], cells: &mut [usize]) -> T {
        match op {
            Op::Const(c) => T::cst(*c),
            &Op::Unary(op, a) => unary(op, values[a]),
            &Op::Binary(op, a, b) => binary(op, values[a], values[b]),
            // The common square exactly and without a call to pow.
            &Op::PowConst(a, 2.0) => values[a] * values[a],
            &Op::PowConst(a, c) => values[a].powf(c),
            &Op::PowStep(a, b) => values[a].powf(values[b].value()),
            &Op::Scale(a, c) => values[a] * c,
            Op::Sum(r) => match self.operands[r.clone()].split_first() {
                Some((&a, rest)) => rest.iter().fold(values[a], |s, &b| s + values[b]),
                None => T::zero(),
            },
            Op::Product(r) => match self.operands[r.clone()].split_first() {
                Some((&a, rest)) => rest.iter().fold(values[a], |s, &b| s * values[b]),
                None => T::one(),
            },
            &Op::Choose {
                condition,
                then,
                otherwise,
            } => {
                if values[condition].value() != 0.0 {
                    values[then]
                } else {
                    values[otherwise]
                }
            }
            &Op::Locate {
                dimension,
                argument,
                cell,
            } => {
                let d = &self.dimensions[dimension];
                let (c, t) = d.breakpoints.locate(d.extrapolation, values[argument]);
                cells[cell] = c;
                t
            }
            Op::Table { table, located } => {
                let at = &self.located[located.clone()];
                self.tables[*table].interpolate(|k| {
                    let (cell, fraction) = at[k];
                    (cells[cell], values[fraction])
                })
            }
        }
    }

    /// Whether each value slot depends on input slot `input` (symbolically: through any
    /// operation, a comparison or a choice's condition included).
    fn dependence(&self, input: usize) -> Vec<bool> {
        let first = self.inputs.len();
        let mut depends = vec![false; self.value_count()];
        depends[input] = true;
        for (i, op) in self.ops.iter().enumerate() {
            depends[first + i] = match op {
                Op::Const(_) => false,
                &Op::Unary(_, a) | &Op::PowConst(a, _) | &Op::Scale(a, _) => depends[a],
                &Op::Binary(_, a, b) | &Op::PowStep(a, b) => depends[a] || depends[b],
                Op::Sum(r) | Op::Product(r) => self.operands[r.clone()].iter().any(|&a| depends[a]),
                &Op::Choose {
                    condition,
                    then,
                    otherwise,
                } => depends[condition] || depends[then] || depends[otherwise],
                &Op::Locate { argument, .. } => depends[argument],
                Op::Table { located, .. } => self.located[located.clone()]
                    .iter()
                    .any(|&(_, f)| depends[f]),
            };
        }
        depends
    }

    /// Whether value slot `output` depends on input slot `input` at all (symbolically:
    /// through any operation, a comparison or a choice's condition included).
    pub fn depends_on(&self, input: usize, output: usize) -> bool {
        self.dependence(input)[output]
    }

    /// Whether variable slot `output` is affine in input slot `input` (symbolically:
    /// the input enters only through sums, differences, negation, products with one
    /// factor depending on it, quotients by terms free of it, and choices whose
    /// conditions are free of it).
    pub fn is_affine_in(&self, input: usize, output: usize) -> bool {
        // Degree in the input: 0 free of it, 1 affine, 2 anything else.
        let first = self.inputs.len();
        let mut degree = vec![0u8; self.value_count()];
        degree[input] = 1;
        let free = |d: u8| if d == 0 { 0 } else { 2 };
        for (i, op) in self.ops.iter().enumerate() {
            let d = match op {
                Op::Const(_) => 0,
                &Op::Unary(Unary::Neg, a) => degree[a],
                &Op::Unary(_, a) => free(degree[a]),
                &Op::Binary(Binary::Sub, a, b) => degree[a].max(degree[b]),
                &Op::Binary(Binary::Div, a, b) => {
                    if degree[b] == 0 {
                        degree[a]
                    } else {
                        2
                    }
                }
                &Op::Binary(_, a, b) | &Op::PowStep(a, b) => free(degree[a].max(degree[b])),
                &Op::Scale(a, _) => degree[a],
                &Op::PowConst(a, c) => {
                    if c == 1.0 {
                        degree[a]
                    } else {
                        free(degree[a])
                    }
                }
                Op::Sum(r) => self.operands[r.clone()]
                    .iter()
                    .map(|&a| degree[a])
                    .max()
                    .unwrap_or(0),
                Op::Product(r) => self.operands[r.clone()]
                    .iter()
                    .map(|&a| degree[a])
                    .fold(0, |s, d| (s + d).min(2)),
                &Op::Choose {
                    condition,
                    then,
                    otherwise,
                } => {
                    if degree[condition] == 0 {
                        degree[then].max(degree[otherwise])
                    } else {
                        2
                    }
                }
                &Op::Locate { argument, .. } => free(degree[argument]),
                Op::Table { located, .. } => self.located[located.clone()]
                    .iter()
                    .map(|&(_, f)| free(degree[f]))
                    .max()
                    .unwrap_or(0),
            };
            degree[first + i] = d;
        }
        degree[output] <= 1
    }
}

fn truth<T: Scalar>(b: bool) -> T {
    if b {
        T::one()
    } else {
        T::zero()
    }
}

fn unary<T: Scalar>(op: Unary, x: T) -> T {
    match op {
        Unary::Neg => -x,
        Unary::Abs => {
            if x.value() >= 0.0 {
                x
            } else {
                -x
            }
        }
        Unary::Sqrt => x.sqrt(),
        Unary::Exp => x.exp(),
        Unary::Ln => x.ln(),
        Unary::Log10 => x.log10(),
        Unary::Floor => T::cst(x.value().floor()),
        Unary::Ceil => T::cst(x.value().ceil()),
        Unary::Sin => x.sin(),
        Unary::Cos => x.cos(),
        Unary::Tan => x.tan(),
        Unary::Asin => x.asin(),
        Unary::Acos => x.acos(),
        Unary::Atan => x.atan(),
        Unary::Not => truth(x.value() == 0.0),
    }
}

fn binary<T: Scalar>(op: Binary, a: T, b: T) -> T {
    let (av, bv) = (a.value(), b.value());
    match op {
        Binary::Sub => a - b,
        Binary::Div => a / b,
        Binary::Pow => {
            if av > 0.0 {
                a.powd(b)
            } else {
                a.powf(bv)
            }
        }
        Binary::Min => {
            if av <= bv {
                a
            } else {
                b
            }
        }
        Binary::Max => {
            if av >= bv {
                a
            } else {
                b
            }
        }
        Binary::Atan2 => a.atan2(b),
        Binary::Lt => truth(av < bv),
        Binary::Le => truth(av <= bv),
        Binary::Gt => truth(av > bv),
        Binary::Ge => truth(av >= bv),
        Binary::Eq => truth(av == bv),
        Binary::Ne => truth(av != bv),
        Binary::And => truth(av != 0.0 && bv != 0.0),
        Binary::Or => truth(av != 0.0 || bv != 0.0),
    }
}

/// What an operation comes to at compile time.
enum Folded {
    /// A constant.
    Constant(f64),
    /// The value of another slot (a choice whose condition is constant).
    Slot(usize),
    /// Nothing: it is computed at run time.
    No,
}

/// A name's meaning while compiling.
#[derive(Debug, Clone, Copy)]
enum Name {
    Input(usize),
    Variable(usize),
}

struct Compiler<'a> {
    builder: &'a GraphBuilder,
    names: HashMap<&'a str, Name>,
    graph: Graph,
    /// Slot of each variable once compiled.
    slots: Vec<Option<usize>>,
    pool: BreakpointPool,
    /// `(dimension, argument slot)` to the located entry's `(cell, fraction slot)`.
    placed: HashMap<(usize, usize), (usize, usize)>,
    /// The slot of each operation already compiled, so that one computed twice (the
    /// same limit on alpha before each of twenty tables) is computed once.
    interned: HashMap<OpKey, usize>,
}

/// An operation as a hashable key (constants by their bits).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
enum OpKey {
    Const(u64),
    Unary(Unary, usize),
    Binary(Binary, usize, usize),
    PowConst(usize, u64),
    PowStep(usize, usize),
    Scale(usize, u64),
    Sum(Vec<usize>),
    Product(Vec<usize>),
    Choose(usize, usize, usize),
}

impl<'a> Compiler<'a> {
    fn new(builder: &'a GraphBuilder) -> Result<Self, GraphError> {
        let mut names = HashMap::new();
        let declared = builder
            .inputs
            .iter()
            .enumerate()
            .map(|(i, n)| (n, Name::Input(i)))
            .chain(
                builder
                    .variables
                    .iter()
                    .enumerate()
                    .map(|(j, (n, _))| (n, Name::Variable(j))),
            );
        for (name, meaning) in declared {
            if names.insert(name.as_str(), meaning).is_some() {
                return Err(GraphError::Duplicate { name: name.clone() });
            }
        }
        let graph = Graph {
            inputs: builder.inputs.clone(),
            names: HashMap::new(),
            ops: Vec::new(),
            operands: Vec::new(),
            tables: Vec::new(),
            dimensions: Vec::new(),
            located: Vec::new(),
            cells: 0,
            constants: Vec::new(),
        };
        Ok(Self {
            builder,
            names,
            graph,
            slots: vec![None; builder.variables.len()],
            pool: BreakpointPool::default(),
            placed: HashMap::new(),
            interned: HashMap::new(),
        })
    }

    /// The variables each variable uses, checking every name.
    fn dependencies(&self) -> Result<Vec<Vec<usize>>, GraphError> {
        self.builder
            .variables
            .iter()
            .map(|(variable, expr)| {
                let mut used = Vec::new();
                let mut result = Ok(());
                visit_names(expr, &mut |name| {
                    match self.names.get(name) {
                        Some(Name::Variable(j)) => used.push(*j),
                        Some(Name::Input(_)) => {}
                        None if result.is_ok() => {
                            result = Err(GraphError::Unknown {
                                name: name.to_string(),
                                referenced_by: variable.clone(),
                            })
                        }
                        None => {}
                    };
                });
                result.map(|()| used)
            })
            .collect()
    }

    /// The variables ordered so that each follows those it uses (depth first, with an
    /// explicit stack so that long chains cannot overflow the call stack).
    fn order(&self) -> Result<Vec<usize>, GraphError> {
        let uses = self.dependencies()?;
        #[derive(Clone, Copy, PartialEq)]
        enum Mark {
            New,
            Open,
            Done,
        }
        let mut mark = vec![Mark::New; uses.len()];
        let mut order = Vec::with_capacity(uses.len());
        for root in 0..uses.len() {
            if mark[root] != Mark::New {
                continue;
            }
            mark[root] = Mark::Open;
            let mut stack = vec![(root, 0)];
            while let Some(top) = stack.last_mut() {
                let v = top.0;
                if let Some(&w) = uses[v].get(top.1) {
                    top.1 += 1;
                    match mark[w] {
                        Mark::New => {
                            mark[w] = Mark::Open;
                            stack.push((w, 0));
                        }
                        Mark::Open => {
                            let start = stack.iter().position(|&(u, _)| u == w).unwrap_or(0);
                            let name = |j: usize| self.builder.variables[j].0.clone();
                            let mut cycle: Vec<String> =
                                stack[start..].iter().map(|&(u, _)| name(u)).collect();
                            cycle.push(name(w));
                            return Err(GraphError::Cycle { cycle });
                        }
                        Mark::Done => {}
                    }
                } else {
                    mark[v] = Mark::Done;
                    order.push(v);
                    stack.pop();
                }
            }
        }
        Ok(order)
    }

    fn compile(mut self) -> Result<Graph, GraphError> {
        for j in self.order()? {
            let (name, expr) = &self.builder.variables[j];
            let slot = self.expr(name, expr)?;
            self.slots[j] = Some(slot);
        }
        let mut names: HashMap<String, usize> = self
            .builder
            .inputs
            .iter()
            .enumerate()
            .map(|(i, n)| (n.clone(), i))
            .collect();
        for ((name, _), slot) in self.builder.variables.iter().zip(&self.slots) {
            if let Some(slot) = slot {
                names.insert(name.clone(), *slot);
            }
        }
        self.graph.names = names;
        Ok(self.graph)
    }

    /// Appends an operation and gives its slot, folding it where its arguments are
    /// constants (the result is the same in every scalar: constants carry no derivative)
    /// and reusing the slot of an identical operation compiled before.
    fn push(&mut self, op: Op) -> usize {
        let op = match self.folded(&op) {
            Folded::Constant(c) => Op::Const(c),
            Folded::Slot(slot) => return slot,
            Folded::No => op,
        };
        let key = match &op {
            Op::Const(c) => Some(OpKey::Const(c.to_bits())),
            &Op::Unary(u, a) => Some(OpKey::Unary(u, a)),
            &Op::Binary(b, x, y) => Some(OpKey::Binary(b, x, y)),
            &Op::PowConst(a, c) => Some(OpKey::PowConst(a, c.to_bits())),
            &Op::PowStep(a, b) => Some(OpKey::PowStep(a, b)),
            &Op::Scale(a, c) => Some(OpKey::Scale(a, c.to_bits())),
            Op::Sum(r) => Some(OpKey::Sum(self.graph.operands[r.clone()].to_vec())),
            Op::Product(r) => Some(OpKey::Product(self.graph.operands[r.clone()].to_vec())),
            &Op::Choose {
                condition,
                then,
                otherwise,
            } => Some(OpKey::Choose(condition, then, otherwise)),
            Op::Locate { .. } | Op::Table { .. } => None,
        };
        if let Some(&slot) = key.as_ref().and_then(|k| self.interned.get(k)) {
            return slot;
        }
        self.graph.ops.push(op);
        let slot = self.graph.inputs.len() + self.graph.ops.len() - 1;
        if let Some(k) = key {
            self.interned.insert(k, slot);
        }
        slot
    }

    /// Whether a slot is piecewise constant: a constant, a comparison or logic, or a
    /// choice among such (its derivative is zero wherever it has one).
    fn stepwise(&self, slot: usize) -> bool {
        let first = self.graph.inputs.len();
        let mut todo = vec![slot];
        let mut seen = std::collections::HashSet::new();
        while let Some(slot) = todo.pop() {
            if !seen.insert(slot) {
                continue;
            }
            let Some(op) = slot.checked_sub(first).map(|i| &self.graph.ops[i]) else {
                return false;
            };
            match op {
                Op::Const(_) | Op::Unary(Unary::Not | Unary::Floor | Unary::Ceil, _) => {}
                Op::Binary(
                    Binary::Lt
                    | Binary::Le
                    | Binary::Gt
                    | Binary::Ge
                    | Binary::Eq
                    | Binary::Ne
                    | Binary::And
                    | Binary::Or,
                    ..,
                ) => {}
                &Op::Choose {
                    then, otherwise, ..
                } => todo.extend([then, otherwise]),
                _ => return false,
            }
        }
        true
    }

    /// The value of a slot that holds a constant.
    fn constant(&self, slot: usize) -> Option<f64> {
        match self
            .graph
            .ops
            .get(slot.checked_sub(self.graph.inputs.len())?)
        {
            Some(Op::Const(c)) => Some(*c),
            _ => None,
        }
    }

    /// What an operation of constant arguments comes to.
    fn folded(&self, op: &Op) -> Folded {
        let c = |slot: usize| self.constant(slot);
        let all = |r: &Range<usize>| -> Option<Vec<f64>> {
            self.graph.operands[r.clone()]
                .iter()
                .map(|&a| c(a))
                .collect()
        };
        let value = match op {
            &Op::Unary(u, a) => c(a).map(|x| unary(u, x)),
            // x - 0 and x / 1 are x.
            &Op::Binary(Binary::Sub, x, y) if c(x).is_none() && c(y) == Some(0.0) => {
                return Folded::Slot(x)
            }
            &Op::Binary(Binary::Div, x, y) if c(x).is_none() && c(y) == Some(1.0) => {
                return Folded::Slot(x)
            }
            &Op::Binary(b, x, y) => c(x).zip(c(y)).map(|(x, y)| binary(b, x, y)),
            &Op::PowConst(a, e) => c(a).map(|x| x.powf(e)),
            &Op::PowStep(a, b) => c(a).zip(c(b)).map(|(x, e)| x.powf(e)),
            &Op::Scale(a, k) => c(a).map(|x| x * k),
            Op::Sum(r) => all(r).map(|v| {
                v.iter()
                    .skip(1)
                    .fold(v.first().copied().unwrap_or(0.0), |s, x| s + x)
            }),
            Op::Product(r) => all(r).map(|v| {
                v.iter()
                    .skip(1)
                    .fold(v.first().copied().unwrap_or(1.0), |s, x| s * x)
            }),
            &Op::Choose {
                condition,
                then,
                otherwise,
            } => {
                return match c(condition) {
                    Some(x) if x != 0.0 => Folded::Slot(then),
                    Some(_) => Folded::Slot(otherwise),
                    None => Folded::No,
                }
            }
            Op::Const(_) | Op::Locate { .. } | Op::Table { .. } => None,
        };
        value.map_or(Folded::No, Folded::Constant)
    }

    fn operands(&mut self, slots: Vec<usize>) -> Range<usize> {
        let start = self.graph.operands.len();
        self.graph.operands.extend(slots);
        start..self.graph.operands.len()
    }

    /// Compiles `expr` (part of `variable`'s definition) and gives its slot.
    fn expr(&mut self, variable: &str, expr: &Expr) -> Result<usize, GraphError> {
        Ok(match expr {
            Expr::Const(c) => self.push(Op::Const(*c)),
            Expr::Var(name) => match self.names.get(name.as_str()) {
                Some(&Name::Input(i)) => i,
                Some(&Name::Variable(j)) => self.slots[j].ok_or_else(|| GraphError::Cycle {
                    cycle: vec![variable.to_string(), name.clone()],
                })?,
                None => {
                    return Err(GraphError::Unknown {
                        name: name.clone(),
                        referenced_by: variable.to_string(),
                    })
                }
            },
            Expr::Unary(op, a) => {
                let a = self.expr(variable, a)?;
                self.push(Op::Unary(*op, a))
            }
            Expr::Binary(op, a, b) => {
                let a = self.expr(variable, a)?;
                match (op, &**b) {
                    (Binary::Pow, &Expr::Const(c)) => self.push(Op::PowConst(a, c)),
                    _ => {
                        let b = self.expr(variable, b)?;
                        if *op == Binary::Pow && self.stepwise(b) {
                            self.push(Op::PowStep(a, b))
                        } else {
                            self.push(Op::Binary(*op, a, b))
                        }
                    }
                }
            }
            Expr::Sum(terms) | Expr::Product(terms) => {
                let sum = matches!(expr, Expr::Sum(_));
                let identity = if sum { 0.0 } else { 1.0 };
                let mut slots = terms
                    .iter()
                    .map(|t| self.expr(variable, t))
                    .collect::<Result<Vec<_>, _>>()?;
                // Adding 0 or multiplying by 1 changes nothing in any scalar: drop them,
                // and a single term is itself.
                let all_constant = slots.iter().all(|&a| self.constant(a).is_some());
                if !all_constant {
                    slots.retain(|&a| self.constant(a) != Some(identity));
                }
                // A product with a constant zero factor is zero (its other factors are
                // the model's finite values).
                if !sum && slots.iter().any(|&a| self.constant(a) == Some(0.0)) {
                    return Ok(self.push(Op::Const(0.0)));
                }
                let constant_of = |a: usize| self.constant(a);
                match slots[..] {
                    [only] if !all_constant => only,
                    [a, b]
                        if !sum
                            && !all_constant
                            && (constant_of(a).is_some() || constant_of(b).is_some()) =>
                    {
                        let (x, k) = match constant_of(b) {
                            Some(k) => (a, k),
                            None => (b, constant_of(a).unwrap_or(1.0)),
                        };
                        self.push(Op::Scale(x, k))
                    }
                    _ => {
                        let range = self.operands(slots);
                        self.push(if sum {
                            Op::Sum(range)
                        } else {
                            Op::Product(range)
                        })
                    }
                }
            }
            Expr::Piecewise { pieces, otherwise } => {
                let mut slot = self.expr(variable, otherwise)?;
                for (condition, value) in pieces.iter().rev() {
                    let condition = self.expr(variable, condition)?;
                    let then = self.expr(variable, value)?;
                    slot = self.push(Op::Choose {
                        condition,
                        then,
                        otherwise: slot,
                    });
                }
                slot
            }
            Expr::Table(table, args) => {
                let expected = table.dimensions().len();
                if args.len() != expected {
                    return Err(GraphError::TableArguments {
                        variable: variable.to_string(),
                        table: table.name().to_string(),
                        expected,
                        found: args.len(),
                    });
                }
                let table = table.shared(&mut self.pool);
                let arguments = args
                    .iter()
                    .map(|a| self.expr(variable, a))
                    .collect::<Result<Vec<_>, _>>()?;
                let constants: Option<Vec<f64>> =
                    arguments.iter().map(|&a| self.constant(a)).collect();
                if let Some(x) = constants {
                    return Ok(self.push(Op::Const(table.eval(&x))));
                }
                let mut located = Vec::with_capacity(expected);
                for (&argument, dimension) in arguments.iter().zip(table.dimensions()) {
                    located.push(self.locate(dimension, argument));
                }
                let range = self.graph.located.len()..self.graph.located.len() + expected;
                self.graph.located.extend(located);
                self.graph.tables.push(table);
                self.push(Op::Table {
                    table: self.graph.tables.len() - 1,
                    located: range,
                })
            }
        })
    }

    /// The `(cell, fraction slot)` of `argument` placed in `dimension`, placing it if no
    /// table has yet.
    fn locate(&mut self, dimension: &Dimension, argument: usize) -> (usize, usize) {
        let d = match self.graph.dimensions.iter().position(|d| {
            d.breakpoints.is(&dimension.breakpoints) && d.extrapolation == dimension.extrapolation
        }) {
            Some(d) => d,
            None => {
                self.graph.dimensions.push(dimension.clone());
                self.graph.dimensions.len() - 1
            }
        };
        if let Some(&placed) = self.placed.get(&(d, argument)) {
            return placed;
        }
        let cell = self.graph.cells;
        self.graph.cells += 1;
        let fraction = self.push(Op::Locate {
            dimension: d,
            argument,
            cell,
        });
        self.placed.insert((d, argument), (cell, fraction));
        (cell, fraction)
    }
}

/// Calls `f` with every variable name `expr` refers to.
fn visit_names<'e>(expr: &'e Expr, f: &mut impl FnMut(&'e str)) {
    match expr {
        Expr::Const(_) => {}
        Expr::Var(name) => f(name),
        Expr::Unary(_, a) => visit_names(a, f),
        Expr::Binary(_, a, b) => {
            visit_names(a, f);
            visit_names(b, f);
        }
        Expr::Sum(terms) | Expr::Product(terms) => terms.iter().for_each(|t| visit_names(t, f)),
        Expr::Piecewise { pieces, otherwise } => {
            for (c, v) in pieces {
                visit_names(c, f);
                visit_names(v, f);
            }
            visit_names(otherwise, f);
        }
        Expr::Table(_, args) => args.iter().for_each(|a| visit_names(a, f)),
    }
}

#[cfg(test)]
mod tests {
    use super::table::{Breakpoints, Dimension, Extrapolation};
    use super::*;
    use num_dual::Dual64;

    /// The value of `expr` over the inputs `x`, `y` at `(x, y)`.
    fn at<T: Scalar>(expr: Expr, x: T, y: T) -> T {
        let mut g = GraphBuilder::new();
        g.input("x").input("y").define("f", expr);
        let graph = g.compile().unwrap();
        let mut work = graph.workspace();
        graph.eval(&[x, y], &mut work);
        work.value(graph.index("f").unwrap())
    }

    fn x() -> Expr {
        Expr::var("x")
    }

    fn y() -> Expr {
        Expr::var("y")
    }

    #[test]
    fn each_operation_against_a_hand_value() {
        let f = |e: Expr, a: f64, b: f64| at(e, a, b);
        assert_eq!(f(x() + y() + 1.5.into(), 2.0, 3.0), 6.5);
        assert_eq!(f(x() - y(), 2.0, 3.0), -1.0);
        assert_eq!(f(x() * y() * Expr::cst(2.0), 2.0, 3.0), 12.0);
        assert_eq!(f(x() / y(), 3.0, 4.0), 0.75);
        assert_eq!(f(-x(), 3.0, 0.0), -3.0);
        assert_eq!(f(x().pow(y()), 2.0, 3.0), 8.0);
        assert_eq!(f(x().pow(3.0.into()), -2.0, 0.0), -8.0);
        assert_eq!(f(x().pow(y()), -2.0, 2.0), 4.0);
        assert_eq!(f(x().abs(), -2.5, 0.0), 2.5);
        assert_eq!(f(x().min(y()), 1.0, -1.0), -1.0);
        assert_eq!(f(x().max(y()), 1.0, -1.0), 1.0);
        assert_eq!(f(x().unary(Unary::Sqrt), 6.25, 0.0), 2.5);
        assert_eq!(f(x().unary(Unary::Exp), 0.0, 0.0), 1.0);
        assert_eq!(f(x().unary(Unary::Ln), 1.0, 0.0), 0.0);
        assert_eq!(f(x().unary(Unary::Log10), 1000.0, 0.0), 3.0);
        assert_eq!(f(x().unary(Unary::Floor), -1.5, 0.0), -2.0);
        assert_eq!(f(x().unary(Unary::Ceil), -1.5, 0.0), -1.0);
        let pi = std::f64::consts::PI;
        assert!((f(x().unary(Unary::Sin), pi / 6.0, 0.0) - 0.5).abs() < 1e-15);
        assert!((f(x().unary(Unary::Cos), pi / 3.0, 0.0) - 0.5).abs() < 1e-15);
        assert!((f(x().unary(Unary::Tan), pi / 4.0, 0.0) - 1.0).abs() < 1e-15);
        assert!((f(x().unary(Unary::Asin), 0.5, 0.0) - pi / 6.0).abs() < 1e-15);
        assert!((f(x().unary(Unary::Acos), 0.5, 0.0) - pi / 3.0).abs() < 1e-15);
        assert!((f(x().unary(Unary::Atan), 1.0, 0.0) - pi / 4.0).abs() < 1e-15);
        // atan2(a, b) is the angle of (b, a): (-1, 0) lies at +pi from (0, 1)... (b = -1).
        assert_eq!(f(x().binary(Binary::Atan2, y()), 0.0, -1.0), pi);
        assert_eq!(f(x().binary(Binary::Atan2, y()), -1.0, 0.0), -pi / 2.0);
        for (op, expected) in [
            (Binary::Lt, [1.0, 0.0, 0.0]),
            (Binary::Le, [1.0, 1.0, 0.0]),
            (Binary::Gt, [0.0, 0.0, 1.0]),
            (Binary::Ge, [0.0, 1.0, 1.0]),
            (Binary::Eq, [0.0, 1.0, 0.0]),
            (Binary::Ne, [1.0, 0.0, 1.0]),
        ] {
            let got =
                [(1.0, 2.0), (2.0, 2.0), (3.0, 2.0)].map(|(a, b)| f(x().binary(op, y()), a, b));
            assert_eq!(got, expected, "{op:?}");
        }
        for (op, expected) in [
            (Binary::And, [0.0, 0.0, 1.0]),
            (Binary::Or, [0.0, 1.0, 1.0]),
        ] {
            let got =
                [(0.0, 0.0), (0.0, 2.0), (3.0, -1.0)].map(|(a, b)| f(x().binary(op, y()), a, b));
            assert_eq!(got, expected, "{op:?}");
        }
        assert_eq!(f(x().unary(Unary::Not), 0.0, 0.0), 1.0);
        assert_eq!(f(x().unary(Unary::Not), 0.5, 0.0), 0.0);
        // The first piece that holds; otherwise the last value.
        let p = || {
            Expr::piecewise(
                vec![
                    (x().lt(0.0.into()), y() * (-1.0).into()),
                    (x().lt(1.0.into()), y()),
                ],
                Expr::cst(10.0),
            )
        };
        assert_eq!([-1.0, 0.5, 2.0].map(|a| f(p(), a, 3.0)), [-3.0, 3.0, 10.0]);
        assert_eq!(f(Expr::Sum(vec![]), 1.0, 1.0), 0.0);
        assert_eq!(f(Expr::Product(vec![]), 1.0, 1.0), 1.0);
    }

    #[test]
    fn variables_may_be_defined_in_any_order_and_inputs_are_read_by_name() {
        let mut g = GraphBuilder::new();
        g.define("b", Expr::var("a") * 2.0.into())
            .input("u")
            .define("a", Expr::var("u") + 1.0.into())
            .define("c", Expr::var("b") - Expr::var("a"));
        let graph = g.compile().unwrap();
        let mut work = graph.workspace();
        graph.eval(&[4.0], &mut work);
        let [a, b, c] = ["a", "b", "c"].map(|n| work.value(graph.index(n).unwrap()));
        assert_eq!((a, b, c), (5.0, 10.0, 5.0));
        assert_eq!(graph.input("u"), Ok(0));
        assert_eq!(
            graph.index("d").unwrap_err().to_string(),
            "the graph has no variable 'd'"
        );
    }

    #[test]
    fn an_unknown_name_and_a_cycle_are_refused_with_their_names() {
        let mut g = GraphBuilder::new();
        g.input("alpha")
            .define("CL", Expr::var("alpha") * Expr::var("CLa"));
        assert_eq!(
            g.compile().unwrap_err().to_string(),
            "variable 'CL' uses 'CLa', which is neither an input nor a variable"
        );
        let mut g = GraphBuilder::new();
        g.input("u")
            .define("a", Expr::var("u") + Expr::var("c"))
            .define("b", Expr::var("a") * 2.0.into())
            .define("c", Expr::var("b").abs())
            .define("d", Expr::var("u"));
        assert_eq!(
            g.compile().unwrap_err(),
            GraphError::Cycle {
                cycle: ["a", "c", "b", "a"].map(String::from).to_vec()
            }
        );
        let mut g = GraphBuilder::new();
        g.define("s", Expr::var("s") + 1.0.into());
        assert_eq!(
            g.compile().unwrap_err().to_string(),
            "the variables form a cycle: s -> s"
        );
        let mut g = GraphBuilder::new();
        g.input("u").define("u", 1.0.into());
        assert_eq!(
            g.compile().unwrap_err().to_string(),
            "'u' is declared twice"
        );
    }

    fn ramp() -> Table {
        // y = 0, 2, 3 at x = 0, 1, 3.
        let b = Breakpoints::new("x", vec![0.0, 1.0, 3.0]).unwrap();
        let d = Dimension {
            breakpoints: b,
            extrapolation: Extrapolation::Neither,
        };
        Table::new("ramp", vec![d], vec![0.0, 2.0, 3.0]).unwrap()
    }

    #[test]
    fn a_table_node_interpolates_and_its_arguments_are_checked() {
        let t = ramp();
        assert_eq!(at(Expr::table(&t, vec![x()]), 2.0, 0.0), 2.5);
        // Clamped outside: 3 above, slope zero.
        let d = at(
            Expr::table(&t, vec![x()]),
            Dual64::new(7.0, 1.0),
            Dual64::from(0.0),
        );
        assert_eq!((d.re, d.eps), (3.0, 0.0));
        let mut g = GraphBuilder::new();
        g.input("x").define("f", Expr::table(&t, vec![x(), x()]));
        assert_eq!(
            g.compile().unwrap_err().to_string(),
            "variable 'f': table 'ramp' has 1 dimensions, given 2 arguments"
        );
    }

    #[test]
    fn constants_are_folded_and_repeated_operations_computed_once() {
        let mut b = GraphBuilder::new();
        b.input("x")
            .define("k", Expr::cst(180.0) / Expr::cst(std::f64::consts::PI))
            .define("a", x().max(Expr::cst(-10.0)) * y())
            .define("y", Expr::var("k") * Expr::cst(2.0))
            .define("b", x().max(Expr::cst(-10.0)))
            .define(
                "c",
                Expr::piecewise(
                    vec![(Expr::cst(1.0).lt(Expr::cst(2.0)), x())],
                    Expr::var("k"),
                ),
            );
        let g = b.compile().unwrap();
        // k and y are constants; max(x, -10) is one slot for a and b; c is x itself.
        assert_eq!(g.index("b").unwrap(), g.index("a").unwrap() - 1);
        assert_eq!(g.index("c").unwrap(), g.input("x").unwrap());
        let mut w = g.workspace::<f64>();
        g.eval(&[-20.0], &mut w);
        let k = 180.0 / std::f64::consts::PI;
        assert_eq!(w.value(g.index("y").unwrap()), k * 2.0);
        assert_eq!(w.value(g.index("a").unwrap()), -10.0 * k * 2.0);
        // Computed at run time: the max and the product; the rest are constants.
        let computed = g
            .ops
            .iter()
            .filter(|op| !matches!(op, Op::Const(_)))
            .count();
        assert_eq!(computed, 2, "{:?}", g.ops);
    }

    #[test]
    fn the_census_counts_each_operation_of_an_evaluation_once() {
        // f = sin(x) + x^2 + x^3 + sqrt(y) + t(x) * u(x, y) + max(x, y), by hand: sums of
        // six terms (5 additions), one product, one square: 7 arithmetic; one sine, one
        // power, one square root, one maximum; x placed once for t and u (same
        // breakpoints), y once; a 1-D and a 2-D table.
        let t = ramp();
        let b = Breakpoints::new("x", vec![0.0, 1.0, 3.0]).unwrap();
        let dim = |b: &Breakpoints| Dimension {
            breakpoints: b.clone(),
            extrapolation: Extrapolation::Neither,
        };
        let u = Table::new("u", vec![dim(&b), dim(&b)], vec![0.0; 9]).unwrap();
        let mut g = GraphBuilder::new();
        g.input("x").input("y").define(
            "f",
            Expr::Sum(vec![
                x().unary(Unary::Sin),
                x().pow(Expr::cst(2.0)),
                x().pow(Expr::cst(3.0)),
                y().unary(Unary::Sqrt),
                Expr::table(&t, vec![x()]) * Expr::table(&u, vec![x(), y()]),
                x().binary(Binary::Max, y()),
            ]),
        );
        let census = g.compile().unwrap().census();
        assert_eq!(
            census,
            Census {
                constants: 0,
                arithmetic: 7,
                comparisons: 1,
                square_roots: 1,
                powers: 1,
                transcendental: 1,
                placements: 2,
                tables: [1, 1, 0],
            }
        );
    }

    #[test]
    fn a_power_of_a_piecewise_constant_exponent_carries_the_bases_derivative() {
        // x^e with e = 2.5 where y < 0, else 3: d/dx = e x^(e - 1), the exponent's
        // choice carrying none; against the hand values at x = 1.5.
        let e = Expr::piecewise(
            vec![(y().lt(Expr::cst(0.0)), Expr::cst(2.5))],
            Expr::cst(3.0),
        );
        let f = x().pow(e);
        let mut g = GraphBuilder::new();
        g.input("x").input("y").define("f", f.clone());
        assert_eq!(g.compile().unwrap().census().powers, 1);
        let x0 = Dual64::new(1.5, 1.0);
        for (y0, p) in [(-1.0, 2.5_f64), (1.0, 3.0)] {
            let v = at(f.clone(), x0, Dual64::from(y0));
            assert_eq!(v.re, 1.5_f64.powf(p));
            assert!((v.eps - p * 1.5_f64.powf(p - 1.0)).abs() < 1e-14);
        }
    }

    #[test]
    fn a_pruned_graph_keeps_what_its_outputs_need() {
        let mut b = GraphBuilder::new();
        b.input("x")
            .input("y")
            .define("unused", x().unary(Unary::Sin) + y())
            .define("t", Expr::table(&ramp(), vec![x() * Expr::cst(2.0)]))
            .define(
                "out",
                Expr::var("t") * y() + x().unary(Unary::Exp) + Expr::cst(0.5).max(y()),
            );
        let g = b.compile().unwrap();
        let (p, kept) = g.pruned(&[g.index("out").unwrap()]);
        assert!(p.ops.len() < g.ops.len(), "{:?}", p.ops);
        // Its constant (the 0.5) leads, and is written without dispatch.
        assert!(!p.constants.is_empty());
        assert!(p.ops[p.constants.len()..]
            .iter()
            .all(|op| !matches!(op, Op::Const(_))));
        assert!(p.index("unused").is_err() && p.index("t").is_ok());
        assert_eq!(p.input("y").unwrap(), 1);
        for (x0, y0) in [(0.3, 2.0), (-1.0, 0.5), (7.0, -3.0)] {
            let (mut wg, mut wp) = (g.workspace::<f64>(), p.workspace::<f64>());
            g.eval(&[x0, y0], &mut wg);
            p.eval(&[x0, y0], &mut wp);
            assert_eq!(wp.value(kept[0]), wg.value(g.index("out").unwrap()));
        }
    }

    #[test]
    fn re_evaluating_the_cone_of_a_changed_input_equals_a_full_evaluation() {
        let mut b = GraphBuilder::new();
        b.input("x")
            .input("y")
            .define(
                "free",
                Expr::table(&ramp(), vec![x()]) * x().unary(Unary::Sin),
            )
            .define("t", Expr::table(&ramp(), vec![y() + x()]))
            .define(
                "out",
                Expr::var("free")
                    + Expr::var("t") * y()
                    + Expr::piecewise(vec![(y().lt(1.0.into()), x())], Expr::var("free")),
            );
        let g = b.compile().unwrap();
        let cone = g.cone(g.input("y").unwrap());
        // Neither the table of x nor its sine nor their product depends on y.
        let computed = g
            .ops
            .iter()
            .filter(|op| !matches!(op, Op::Const(_)))
            .count();
        assert!(!cone.is_empty() && cone.len() + 3 <= computed, "{cone:?}");
        assert!(g.cone(g.input("x").unwrap()).len() > cone.len());
        for (x0, y0, y1) in [(0.3, 2.0, 0.5), (-1.0, 0.5, 2.5), (2.5, -3.0, 1.0)] {
            let (mut full, mut part) = (g.workspace::<f64>(), g.workspace::<f64>());
            g.eval(&[x0, y1], &mut full);
            g.eval(&[x0, y0], &mut part);
            part.values[1] = y1;
            g.reeval_in(&cone, &mut part.values, &mut part.cells);
            assert_eq!(part.values, full.values, "x {x0}, y {y0} -> {y1}");
            assert_eq!(part.cells, full.cells);
        }
    }

    #[test]
    fn tables_on_one_breakpoint_set_and_argument_place_it_once() {
        let t = ramp();
        let mut g = GraphBuilder::new();
        g.input("x")
            .input("y")
            .define(
                "f",
                Expr::table(&t, vec![x()]) + Expr::table(&ramp(), vec![x()]),
            )
            .define("g", Expr::table(&t, vec![y()]));
        let graph = g.compile().unwrap();
        // x placed once for both tables (equal breakpoints are made one), y once.
        assert_eq!(graph.cell_count(), 2);
        let mut work = graph.workspace();
        graph.eval(&[0.5, 2.0], &mut work);
        assert_eq!(work.value(graph.index("f").unwrap()), 2.0);
        assert_eq!(work.value(graph.index("g").unwrap()), 2.5);
    }

    #[test]
    fn one_sided_derivatives_at_kinks_are_the_documented_ones() {
        let d = |e: Expr, a: f64, b: f64| at(e, Dual64::new(a, 1.0), Dual64::from(b)).eps;
        // abs at 0: +1.
        assert_eq!(d(x().abs(), 0.0, 0.0), 1.0);
        // min and max on a tie: the first argument's (x's, slope 1; y's slope is 0).
        assert_eq!(d(x().min(y()), 2.0, 2.0), 1.0);
        assert_eq!(d(y().max(x()), 2.0, 2.0), 0.0);
        // A comparison has no derivative; a choice carries the chosen piece's.
        assert_eq!(d(x().lt(y()), 1.0, 2.0), 0.0);
        let p = Expr::piecewise(vec![(x().ge(0.0.into()), x() * 3.0.into())], -x());
        assert_eq!(d(p.clone(), 0.0, 0.0), 3.0);
        assert_eq!(d(p, -1.0, 0.0), -1.0);
        // A table at an interior breakpoint: the right-hand cell's slope.
        assert_eq!(d(Expr::table(&ramp(), vec![x()]), 1.0, 0.0), 0.5);
    }

    #[test]
    fn dual_numbers_through_the_graph_equal_central_differences() {
        let t = ramp();
        let f = || {
            Expr::table(&t, vec![x() * y()]) * x().unary(Unary::Sin)
                + (x() / y()).pow(y())
                + x().unary(Unary::Exp).unary(Unary::Ln).unary(Unary::Sqrt)
                + x().binary(Binary::Atan2, y())
                + (x() - y()).abs().max(Expr::cst(0.1))
                + Expr::piecewise(vec![(x().lt(y()), x() * x())], y().unary(Unary::Cos))
        };
        for (a, b) in [(0.7, 1.3), (1.9, 0.6), (0.35, 2.2)] {
            let h = 1e-6;
            let fd_x = (at(f(), a + h, b) - at(f(), a - h, b)) / (2.0 * h);
            let fd_y = (at(f(), a, b + h) - at(f(), a, b - h)) / (2.0 * h);
            let dx = at(f(), Dual64::new(a, 1.0), Dual64::from(b)).eps;
            let dy = at(f(), Dual64::from(a), Dual64::new(b, 1.0)).eps;
            assert!(
                (dx - fd_x).abs() < 1e-7 * fd_x.abs().max(1.0),
                "d/dx at ({a}, {b}): {dx} vs {fd_x}"
            );
            assert!(
                (dy - fd_y).abs() < 1e-7 * fd_y.abs().max(1.0),
                "d/dy at ({a}, {b}): {dy} vs {fd_y}"
            );
        }
    }

    #[test]
    fn affinity_in_an_input_is_decided_from_the_operations() {
        let affine = |e: Expr| {
            let mut g = GraphBuilder::new();
            g.input("x").input("y").define("f", e);
            let graph = g.compile().unwrap();
            graph.is_affine_in(0, graph.index("f").unwrap())
        };
        assert!(affine(
            x() * y() * 2.0.into() + y().unary(Unary::Sin) - x() / y()
        ));
        assert!(affine(-Expr::piecewise(
            vec![(y().lt(0.0.into()), x())],
            y()
        )));
        assert!(affine(x().pow(1.0.into())));
        assert!(!affine(x() * x()));
        assert!(!affine(y() / x()));
        assert!(!affine(x().abs()));
        assert!(!affine(Expr::piecewise(
            vec![(x().lt(0.0.into()), y())],
            y()
        )));
        assert!(!affine(Expr::table(&ramp(), vec![x()])));
    }
}
