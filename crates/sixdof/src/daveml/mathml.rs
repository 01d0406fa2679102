//! MathML-2 content markup, as DAVE-ML's `calculation` elements use it, read into the
//! function graph's [`Expr`]: `apply` of the operators below, `cn` numbers, `ci`
//! variable references (by `varID`), `piecewise` with `piece`s and an `otherwise`, the
//! constants `pi`, `exponentiale`, `true` and `false`, and DAVE-ML's `atan2` csymbol.
//!
//! Operators: plus, minus (one argument: negation), times, divide, power, abs, sqrt,
//! root (square root; another `degree` as the power `1/degree`), exp, ln, log (base 10,
//! or a `logbase`), floor, ceiling, min, max (any number of arguments), sin, cos, tan,
//! arcsin, arccos, arctan, lt, leq, gt, geq, eq, neq, and, or, not.

use roxmltree::Node;

use super::{DaveError, Reader};
use crate::graph::{Binary, Expr, Unary};

/// The expression of a `math` element, its `ci`s named by `varID`.
pub fn math(reader: &Reader, node: Node) -> Result<Expr, DaveError> {
    let mut children = elements(node);
    let (Some(only), None) = (children.next(), children.next()) else {
        return Err(reader.error(node, "a math element holds exactly one expression"));
    };
    expr(reader, only)
}

/// The element children of a node.
fn elements<'a, 'i>(node: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> + Clone {
    node.children().filter(|n| n.is_element())
}

fn expr(reader: &Reader, node: Node) -> Result<Expr, DaveError> {
    match node.tag_name().name() {
        "cn" => number(reader, node).map(Expr::Const),
        "ci" => {
            let id = node.text().unwrap_or("").trim();
            if id.is_empty() {
                return Err(reader.error(node, "a ci names a variable, but this one is empty"));
            }
            Ok(Expr::var(id))
        }
        "pi" => Ok(Expr::Const(std::f64::consts::PI)),
        "exponentiale" => Ok(Expr::Const(std::f64::consts::E)),
        "true" => Ok(Expr::Const(1.0)),
        "false" => Ok(Expr::Const(0.0)),
        "piecewise" => piecewise(reader, node),
        "apply" => apply(reader, node),
        other => Err(reader.error(
            node,
            &format!("MathML element '{other}' is not one this reader evaluates"),
        )),
    }
}

/// A `cn`: a real or integer, or `e-notation` (`mantissa<sep/>exponent`).
fn number(reader: &Reader, node: Node) -> Result<f64, DaveError> {
    let texts: Vec<&str> = node
        .children()
        .filter(|n| n.is_text())
        .filter_map(|n| n.text())
        .map(str::trim)
        .filter(|t| !t.is_empty())
        .collect();
    let bad = || reader.error(node, &format!("'{}' is not a number", texts.join(" ")));
    let parse = |t: &str| t.parse::<f64>().ok().filter(|x| x.is_finite());
    match node.attribute("type").unwrap_or("real") {
        "real" | "integer" | "double" => match texts[..] {
            [t] => parse(t).ok_or_else(bad),
            _ => Err(bad()),
        },
        "e-notation" => match texts[..] {
            [m, e] => Ok(parse(m).ok_or_else(bad)? * 10f64.powf(parse(e).ok_or_else(bad)?)),
            _ => Err(bad()),
        },
        other => Err(reader.error(node, &format!("cn of type '{other}' is not read"))),
    }
}

fn piecewise(reader: &Reader, node: Node) -> Result<Expr, DaveError> {
    let mut pieces = Vec::new();
    let mut otherwise = None;
    for child in elements(node) {
        match child.tag_name().name() {
            "piece" => {
                let parts: Vec<Node> = elements(child).collect();
                let [value, condition] = parts[..] else {
                    return Err(reader.error(child, "a piece holds a value and a condition"));
                };
                pieces.push((expr(reader, condition)?, expr(reader, value)?));
            }
            "otherwise" if otherwise.is_none() => {
                let parts: Vec<Node> = elements(child).collect();
                let [value] = parts[..] else {
                    return Err(reader.error(child, "an otherwise holds one value"));
                };
                otherwise = Some(expr(reader, value)?);
            }
            other => {
                return Err(reader.error(child, &format!("'{other}' inside a piecewise")));
            }
        }
    }
    if pieces.is_empty() {
        return Err(reader.error(node, "a piecewise needs at least one piece"));
    }
    // Without an otherwise the value is undefined where no piece holds; DAVE-ML tools
    // take zero there, as here.
    Ok(Expr::piecewise(
        pieces,
        otherwise.unwrap_or(Expr::Const(0.0)),
    ))
}

fn apply(reader: &Reader, node: Node) -> Result<Expr, DaveError> {
    let mut children = elements(node);
    let Some(op) = children.next() else {
        return Err(reader.error(node, "an empty apply"));
    };
    let op_name = op.tag_name().name();
    // `<apply><piecewise>..</piecewise></apply>` as some files write it.
    if op_name == "piecewise" && children.clone().next().is_none() {
        return piecewise(reader, op);
    }
    // Qualifiers (`degree`, `logbase`) are elements too; split them off.
    let mut qualifier = None;
    let mut args = Vec::new();
    for child in children {
        match child.tag_name().name() {
            "degree" | "logbase" => {
                let parts: Vec<Node> = elements(child).collect();
                let [value] = parts[..] else {
                    return Err(reader.error(child, "a qualifier holds one value"));
                };
                qualifier = Some(expr(reader, value)?);
            }
            _ => args.push(expr(reader, child)?),
        }
    }
    let count = args.len();
    let arity = |wanted: &str| {
        reader.error(
            node,
            &format!("'{op_name}' takes {wanted} argument(s), given {count}"),
        )
    };
    let one = |args: Vec<Expr>| -> Result<Expr, DaveError> {
        let [a]: [Expr; 1] = args.try_into().map_err(|_| arity("one"))?;
        Ok(a)
    };
    let two = |args: Vec<Expr>| -> Result<(Expr, Expr), DaveError> {
        let [a, b]: [Expr; 2] = args.try_into().map_err(|_| arity("two"))?;
        Ok((a, b))
    };
    let many = |args: Vec<Expr>, op: Binary| -> Result<Expr, DaveError> {
        let mut args = args.into_iter();
        let first = args.next().ok_or_else(|| arity("at least one"))?;
        Ok(args.fold(first, |acc, a| acc.binary(op, a)))
    };
    let unary = |args: Vec<Expr>, op: Unary| one(args).map(|a| a.unary(op));
    let binary = |args: Vec<Expr>, op: Binary| two(args).map(|(a, b)| a.binary(op, b));
    match op_name {
        "plus" if count == 0 => Err(arity("at least one")),
        "plus" => Ok(Expr::Sum(args)),
        "times" if count == 0 => Err(arity("at least one")),
        "times" => Ok(Expr::Product(args)),
        "minus" if count == 1 => Ok(-one(args)?),
        "minus" => binary(args, Binary::Sub),
        "divide" => binary(args, Binary::Div),
        "power" => binary(args, Binary::Pow),
        "abs" => unary(args, Unary::Abs),
        "sqrt" => unary(args, Unary::Sqrt),
        "root" => match qualifier {
            None => unary(args, Unary::Sqrt),
            Some(degree) => Ok(one(args)?.pow(Expr::Const(1.0) / degree)),
        },
        "exp" => unary(args, Unary::Exp),
        "ln" => unary(args, Unary::Ln),
        "log" => match qualifier {
            None => unary(args, Unary::Log10),
            Some(base) => Ok(one(args)?.unary(Unary::Ln) / base.unary(Unary::Ln)),
        },
        "floor" => unary(args, Unary::Floor),
        "ceiling" => unary(args, Unary::Ceil),
        "sin" => unary(args, Unary::Sin),
        "cos" => unary(args, Unary::Cos),
        "tan" => unary(args, Unary::Tan),
        "arcsin" => unary(args, Unary::Asin),
        "arccos" => unary(args, Unary::Acos),
        "arctan" => unary(args, Unary::Atan),
        "not" => unary(args, Unary::Not),
        "min" => many(args, Binary::Min),
        "max" => many(args, Binary::Max),
        "and" => many(args, Binary::And),
        "or" => many(args, Binary::Or),
        "lt" => binary(args, Binary::Lt),
        "leq" => binary(args, Binary::Le),
        "gt" => binary(args, Binary::Gt),
        "geq" => binary(args, Binary::Ge),
        "eq" => binary(args, Binary::Eq),
        "neq" => binary(args, Binary::Ne),
        "csymbol" => {
            let symbol = op.text().unwrap_or("").trim();
            let url = op.attribute("definitionURL").unwrap_or("");
            if symbol == "atan2" || url.ends_with("#atan2") {
                binary(args, Binary::Atan2)
            } else {
                Err(reader.error(
                    op,
                    &format!("csymbol '{symbol}' is not one this reader knows (atan2 is)"),
                ))
            }
        }
        other => Err(reader.error(
            op,
            &format!("MathML operator '{other}' is not one this reader evaluates"),
        )),
    }
}
