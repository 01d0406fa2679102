//! `<function>` elements compiled into expressions of the function graph
//! ([`crate::graph`]), with JSBSim's `FGFunction` and `FGTable` semantics.
//!
//! Operations: `product`, `sum`, `difference` (the first minus the others),
//! `quotient`, `pow`, `sqrt`, `exp`, `ln`, `log2`, `log10`, `abs`, `sign` (-1 below
//! zero, else 1), `sin`, `cos`, `tan`, `asin`, `acos`, `atan`, `atan2`, `min`, `max`
//! (on a tie the first), `avg`, `toradians`, `todegrees`, `pi`, `integer` (truncated
//! toward zero), `fraction` (`x - integer(x)`), `mod` (`fmod`: the remainder with the
//! dividend's sign), the comparisons `lt le gt ge eq ne` (1 or 0), `and`, `or`, `not`
//! and `ifthen` (a condition holds when `|x| >= 1e-9`, as `FGFunction` decides), and
//! the data `property` / `p` (a leading `-` negates), `value` / `v` and `table` / `t`.
//! `random`, `urandom` (not deterministic), `switch`, `interpolate1d` and the
//! `rotation_*` operations are refused by name; so is a wrong number of arguments.
//!
//! Tables: 1 to 3 `independentVar`s with `lookup="row"` (the default), `"column"` and
//! `"table"`; 1-D data as `key value` lines, 2-D as a line of column breakpoints and
//! then one line per row (`row-key values...`), 3-D as one 2-D `tableData` per
//! `breakPoint`. Interpolation is linear in each dimension and the arguments are
//! clamped to the end breakpoints (JSBSim does not extrapolate): the graph's table with
//! [`Extrapolation::Neither`] in every dimension.

use roxmltree::Node;

use super::xml::{elements, is_documentation, text, JsbsimError, Source};
use crate::graph::table::{Breakpoints, Dimension, Extrapolation, Table};
use crate::graph::{Binary, Expr, Unary};

/// Below this magnitude `FGFunction` takes a condition as false.
const FALSE_BELOW: f64 = 1e-9;

/// The range of breakpoints a table gives over a property: `(property, lo, hi)`.
pub(crate) type Span = (String, f64, f64);

/// A 2-D table's data: column breakpoints, row breakpoints, values row by row.
type Grid = (Vec<f64>, Vec<f64>, Vec<f64>);

/// What a property read is: its expression, or why it cannot be read (the compiler
/// names the file, line and element). One resolver serves every file of an aircraft.
pub(crate) type Resolver<'r> = dyn FnMut(&str) -> Result<Expr, String> + 'r;

/// Compiles functions; `property` gives the expression of a property read.
pub(crate) struct Compiler<'s, 'a, 'i> {
    pub src: &'s Source<'a, 'i>,
    pub property: &'s mut Resolver<'s>,
    /// The breakpoint ranges of every table compiled, by independent variable.
    pub spans: Vec<Span>,
    tables: usize,
}

fn truth(x: Expr) -> Expr {
    x.abs().ge(Expr::Const(FALSE_BELOW))
}

fn trunc(x: Expr) -> Expr {
    Expr::piecewise(
        vec![(
            x.clone().ge(Expr::Const(0.0)),
            x.clone().unary(Unary::Floor),
        )],
        x.unary(Unary::Ceil),
    )
}

impl<'s, 'a, 'i> Compiler<'s, 'a, 'i> {
    pub fn new(src: &'s Source<'a, 'i>, property: &'s mut Resolver<'s>) -> Self {
        Self {
            src,
            property,
            spans: Vec::new(),
            tables: 0,
        }
    }

    /// A top-level `<function>`: its one operand (descriptions aside).
    pub fn function(&mut self, node: Node) -> Result<Expr, JsbsimError> {
        let args: Vec<Node> = elements(node).filter(|c| !is_documentation(*c)).collect();
        match args.as_slice() {
            [one] => self.operand(*one),
            _ => Err(self.src.error(
                node,
                &format!(
                    "a function holds one operation, property, value or table, got {}",
                    args.len()
                ),
            )),
        }
    }

    /// The property `name` read at `node` (a leading `-` negates it).
    pub fn read(&mut self, name: &str, node: Node) -> Result<Expr, JsbsimError> {
        let (sign, name) = match name.strip_prefix('-') {
            Some(n) => (-1.0, n.trim()),
            None => (1.0, name),
        };
        let e = (self.property)(name).map_err(|m| self.src.error(node, &m))?;
        Ok(if sign < 0.0 { -e } else { e })
    }

    fn arguments(&mut self, node: Node) -> Result<Vec<Expr>, JsbsimError> {
        elements(node)
            .filter(|c| !is_documentation(*c))
            .map(|c| self.operand(c))
            .collect()
    }

    /// An operation, property, value or table.
    pub fn operand(&mut self, node: Node) -> Result<Expr, JsbsimError> {
        let op = node.tag_name().name();
        match op {
            "property" | "p" => {
                let name = text(node);
                self.read(&name, node)
            }
            "value" | "v" => self.src.number(node).map(Expr::Const),
            "table" | "t" => self.table(node),
            "pi" => {
                self.arity(node, 0, Some(0))?;
                Ok(Expr::Const(std::f64::consts::PI))
            }
            "random" | "urandom" => Err(self.src.error(
                node,
                "random numbers are not read: the model would not be deterministic",
            )),
            "switch" | "interpolate1d" => Err(self.src.error(node, &format!("'{op}' is not read"))),
            _ if op.starts_with("rotation_") => {
                Err(self.src.error(node, &format!("'{op}' is not read")))
            }
            _ => self.operation(node, op),
        }
    }

    fn arity(&self, node: Node, lo: usize, hi: Option<usize>) -> Result<(), JsbsimError> {
        let n = elements(node).filter(|c| !is_documentation(*c)).count();
        let ok = n >= lo && hi.is_none_or(|h| n <= h);
        if ok {
            return Ok(());
        }
        let wanted = match hi {
            Some(h) if h == lo => format!("{lo}"),
            Some(h) => format!("{lo} to {h}"),
            None => format!("at least {lo}"),
        };
        Err(self.src.error(
            node,
            &format!(
                "'{}' takes {wanted} arguments, got {n}",
                node.tag_name().name()
            ),
        ))
    }

    fn operation(&mut self, node: Node, op: &str) -> Result<Expr, JsbsimError> {
        let unary = |u: Unary| move |x: Expr| x.unary(u);
        let one: Option<Box<dyn Fn(Expr) -> Expr>> = match op {
            "abs" => Some(Box::new(unary(Unary::Abs))),
            "sqrt" => Some(Box::new(unary(Unary::Sqrt))),
            "exp" => Some(Box::new(unary(Unary::Exp))),
            "ln" => Some(Box::new(unary(Unary::Ln))),
            "log10" => Some(Box::new(unary(Unary::Log10))),
            "log2" => Some(Box::new(|x: Expr| {
                x.unary(Unary::Ln) * Expr::Const(1.0 / std::f64::consts::LN_2)
            })),
            "sin" => Some(Box::new(unary(Unary::Sin))),
            "cos" => Some(Box::new(unary(Unary::Cos))),
            "tan" => Some(Box::new(unary(Unary::Tan))),
            "asin" => Some(Box::new(unary(Unary::Asin))),
            "acos" => Some(Box::new(unary(Unary::Acos))),
            "atan" => Some(Box::new(unary(Unary::Atan))),
            "not" => Some(Box::new(|x: Expr| truth(x).unary(Unary::Not))),
            "sign" => Some(Box::new(|x: Expr| {
                Expr::piecewise(
                    vec![(x.lt(Expr::Const(0.0)), Expr::Const(-1.0))],
                    Expr::Const(1.0),
                )
            })),
            "toradians" => Some(Box::new(|x: Expr| {
                x * Expr::Const(std::f64::consts::PI / 180.0)
            })),
            "todegrees" => Some(Box::new(|x: Expr| {
                x * Expr::Const(180.0 / std::f64::consts::PI)
            })),
            "integer" => Some(Box::new(trunc)),
            "fraction" => Some(Box::new(|x: Expr| x.clone() - trunc(x))),
            _ => None,
        };
        if let Some(f) = one {
            self.arity(node, 1, Some(1))?;
            let [x]: [Expr; 1] = self.arguments(node)?.try_into().expect("one argument");
            return Ok(f(x));
        }
        let two: Option<fn(Expr, Expr) -> Expr> = match op {
            "quotient" => Some(|a, b| a / b),
            "pow" => Some(|a, b| a.pow(b)),
            "atan2" => Some(|a, b| a.binary(Binary::Atan2, b)),
            "lt" => Some(|a, b| a.binary(Binary::Lt, b)),
            "le" => Some(|a, b| a.binary(Binary::Le, b)),
            "gt" => Some(|a, b| a.binary(Binary::Gt, b)),
            "ge" => Some(|a, b| a.binary(Binary::Ge, b)),
            "eq" => Some(|a, b| a.binary(Binary::Eq, b)),
            "ne" => Some(|a, b| a.binary(Binary::Ne, b)),
            // fmod(a, b) = a - b trunc(a / b).
            "mod" => Some(|a, b| a.clone() - b.clone() * trunc(a / b)),
            _ => None,
        };
        if let Some(f) = two {
            self.arity(node, 2, Some(2))?;
            let [a, b]: [Expr; 2] = self.arguments(node)?.try_into().expect("two arguments");
            return Ok(f(a, b));
        }
        if op == "ifthen" {
            self.arity(node, 3, Some(3))?;
            let [c, a, b]: [Expr; 3] = self.arguments(node)?.try_into().expect("three");
            return Ok(Expr::piecewise(vec![(truth(c), a)], b));
        }
        let many = [
            "product",
            "sum",
            "difference",
            "min",
            "max",
            "avg",
            "and",
            "or",
        ];
        if !many.contains(&op) {
            return Err(self.src.error(
                node,
                &format!("'{op}' is not an operation of a JSBSim function"),
            ));
        }
        self.arity(node, 1, None)?;
        let args = self.arguments(node)?;
        let n = args.len();
        let fold = |args: Vec<Expr>, f: fn(Expr, Expr) -> Expr| {
            let mut it = args.into_iter();
            let first = it.next().expect("at least one argument");
            it.fold(first, f)
        };
        Ok(match op {
            "product" => Expr::Product(args),
            "sum" => Expr::Sum(args),
            "difference" => fold(args, |a, b| a - b),
            "min" => fold(args, Expr::min),
            "max" => fold(args, Expr::max),
            "avg" => Expr::Sum(args) * Expr::Const(1.0 / n as f64),
            "and" => fold(args.into_iter().map(truth).collect(), |a, b| {
                a.binary(Binary::And, b)
            }),
            _ => fold(args.into_iter().map(truth).collect(), |a, b| {
                a.binary(Binary::Or, b)
            }),
        })
    }

    /// A `<table>` (module docs).
    fn table(&mut self, node: Node) -> Result<Expr, JsbsimError> {
        let src = self.src;
        let mut vars: [Option<(Expr, String)>; 3] = [None, None, None];
        let mut data = Vec::new();
        for c in elements(node) {
            match c.tag_name().name() {
                "independentVar" => {
                    let k = match c.attribute("lookup").unwrap_or("row") {
                        "row" => 0,
                        "column" => 1,
                        "table" => 2,
                        other => {
                            return Err(src.error(
                                c,
                                &format!(
                                    "lookup is \"row\", \"column\" or \"table\", got \"{other}\""
                                ),
                            ))
                        }
                    };
                    if vars[k].is_some() {
                        return Err(
                            src.error(c, "a second independent variable for the same lookup")
                        );
                    }
                    let name = text(c);
                    let expr = self.read(&name, c)?;
                    vars[k] = Some((expr, name));
                }
                "tableData" => data.push(c),
                _ if is_documentation(c) => {}
                other => {
                    return Err(src.error(c, &format!("'{other}' is not an element of <table>")))
                }
            }
        }
        let dims = match vars {
            [Some(_), None, None] => 1,
            [Some(_), Some(_), None] => 2,
            [Some(_), Some(_), Some(_)] => 3,
            _ => {
                return Err(src.error(
                    node,
                    "a table has a row variable, a row and a column variable, or all three of row, column and table",
                ))
            }
        };
        self.tables += 1;
        let name = node
            .attribute("name")
            .map_or_else(|| format!("table {}", self.tables), str::to_string);
        let none = Extrapolation::Neither;
        let (dimensions, values) = match (dims, data.as_slice()) {
            (1, [d]) => {
                let rows = self.rows(*d)?;
                let mut keys = Vec::new();
                let mut values = Vec::new();
                for (line, row) in rows {
                    if row.len() != 2 {
                        return Err(src.error_at(
                            *d,
                            line,
                            &format!(
                                "a row of a 1-D table is a breakpoint and a value, got {} numbers",
                                row.len()
                            ),
                        ));
                    }
                    keys.push(row[0]);
                    values.push(row[1]);
                }
                (vec![self.dimension(*d, "row", keys)?], values)
            }
            (2, [d]) => {
                let (columns, rows, values) = self.grid(*d)?;
                (
                    vec![
                        self.dimension(*d, "row", rows)?,
                        self.dimension(*d, "column", columns)?,
                    ],
                    values,
                )
            }
            (3, tables) if !tables.is_empty() => {
                let mut keys = Vec::new();
                let mut values = Vec::new();
                let mut shape: Option<(Vec<f64>, Vec<f64>)> = None;
                for d in tables {
                    let key = d.attribute("breakPoint").ok_or_else(|| {
                        src.error(*d, "each tableData of a 3-D table has a breakPoint")
                    })?;
                    let key: f64 = key
                        .trim()
                        .parse()
                        .ok()
                        .filter(|x: &f64| x.is_finite())
                        .ok_or_else(|| {
                            src.error(*d, &format!("breakPoint '{key}' is not a finite number"))
                        })?;
                    let (columns, rows, v) = self.grid(*d)?;
                    match &shape {
                        Some((c, r)) if *c != columns || *r != rows => {
                            return Err(src.error(
                                *d,
                                "the 2-D tables of a 3-D table have the same row and column breakpoints",
                            ))
                        }
                        _ => shape = Some((columns, rows)),
                    }
                    keys.push(key);
                    values.extend(v);
                }
                let (columns, rows) = shape.expect("at least one table");
                let first = tables[0];
                (
                    vec![
                        self.dimension(first, "table", keys)?,
                        self.dimension(first, "row", rows)?,
                        self.dimension(first, "column", columns)?,
                    ],
                    values,
                )
            }
            (_, []) => return Err(src.error(node, "<tableData> is missing")),
            (_, [_, second, ..]) => {
                return Err(src.error(*second, "only a 3-D table has several tableData"))
            }
            _ => unreachable!("dims is 1, 2 or 3"),
        };
        let table = Table::new(
            &name,
            dimensions
                .into_iter()
                .map(|b| Dimension {
                    breakpoints: b,
                    extrapolation: none,
                })
                .collect(),
            values,
        )
        .map_err(|e| src.error(node, &e.to_string()))?;
        let [row, column, page] = vars;
        let mut args = Vec::new();
        let order: Vec<(Expr, String)> = match dims {
            1 => vec![row.expect("row")],
            2 => vec![row.expect("row"), column.expect("column")],
            _ => vec![
                page.expect("table"),
                row.expect("row"),
                column.expect("column"),
            ],
        };
        for (k, (expr, var)) in order.into_iter().enumerate() {
            let b = table.dimensions()[k].breakpoints.values();
            self.spans.push((var, b[0], b[b.len() - 1]));
            args.push(expr);
        }
        Ok(Expr::Table(table, args))
    }

    fn dimension(
        &self,
        node: Node,
        what: &str,
        keys: Vec<f64>,
    ) -> Result<Breakpoints, JsbsimError> {
        Breakpoints::new(what, keys).map_err(|e| self.src.error(node, &e.to_string()))
    }

    /// The numbers of a `tableData`, line by line, with each line's number in the file.
    fn rows(&self, node: Node) -> Result<Vec<(u32, Vec<f64>)>, JsbsimError> {
        let mut rows = Vec::new();
        for t in node.children().filter(|n| n.is_text()) {
            let start = self.src.line(t);
            for (k, line) in t.text().unwrap_or("").lines().enumerate() {
                let at = start + k as u32;
                let numbers = line
                    .split_whitespace()
                    .map(|w| {
                        w.parse::<f64>()
                            .ok()
                            .filter(|x| x.is_finite())
                            .ok_or_else(|| {
                                self.src.error_at(
                                    node,
                                    at,
                                    &format!("'{w}' is not a finite number"),
                                )
                            })
                    })
                    .collect::<Result<Vec<f64>, _>>()?;
                if !numbers.is_empty() {
                    rows.push((at, numbers));
                }
            }
        }
        Ok(rows)
    }

    /// A 2-D `tableData`: column breakpoints, row breakpoints, values row by row.
    fn grid(&self, node: Node) -> Result<Grid, JsbsimError> {
        let rows = self.rows(node)?;
        let Some(((_, columns), rest)) = rows.split_first() else {
            return Err(self.src.error(node, "the table has no data"));
        };
        let mut keys = Vec::new();
        let mut values = Vec::new();
        for (line, row) in rest {
            if row.len() != columns.len() + 1 {
                return Err(self.src.error_at(
                    node,
                    *line,
                    &format!(
                        "the row has {} values for {} column breakpoints",
                        row.len().saturating_sub(1),
                        columns.len()
                    ),
                ));
            }
            keys.push(row[0]);
            values.extend_from_slice(&row[1..]);
        }
        Ok((columns.clone(), keys, values))
    }
}
