//! The expressions a graph's variables are defined by.

use std::ops::{Add, Div, Mul, Neg, Sub};

use super::table::Table;

/// An operation of one argument.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Unary {
    /// `-x`.
    Neg,
    /// `|x|`; at `x = 0` the derivative is `+1` (the right-hand one).
    Abs,
    /// `sqrt(x)`.
    Sqrt,
    /// `e^x`.
    Exp,
    /// Natural logarithm.
    Ln,
    /// Base-10 logarithm.
    Log10,
    /// Largest integer not above `x`; derivative zero.
    Floor,
    /// Smallest integer not below `x`; derivative zero.
    Ceil,
    /// `sin(x)`, x in rad.
    Sin,
    /// `cos(x)`, x in rad.
    Cos,
    /// `tan(x)`, x in rad.
    Tan,
    /// `arcsin(x)`, rad.
    Asin,
    /// `arccos(x)`, rad.
    Acos,
    /// `arctan(x)`, rad.
    Atan,
    /// Logical not: 1 if `x` is 0, else 0.
    Not,
}

/// An operation of two arguments `(a, b)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Binary {
    /// `a - b`.
    Sub,
    /// `a / b`.
    Div,
    /// `a^b`. With a constant exponent `a.powf(b)`, any sign of `a`; otherwise
    /// `exp(b ln a)` for `a > 0`, and for `a <= 0` the exponent is taken as a constant
    /// (`ln a` has no real value there).
    Pow,
    /// The smaller; on a tie `a` (and its derivative).
    Min,
    /// The larger; on a tie `a` (and its derivative).
    Max,
    /// `atan2(a, b)`, rad: the angle of the point `(b, a)`.
    Atan2,
    /// 1 if `a < b`, else 0.
    Lt,
    /// 1 if `a <= b`, else 0.
    Le,
    /// 1 if `a > b`, else 0.
    Gt,
    /// 1 if `a >= b`, else 0.
    Ge,
    /// 1 if `a == b`, else 0.
    Eq,
    /// 1 if `a != b`, else 0.
    Ne,
    /// 1 if both are non-zero, else 0.
    And,
    /// 1 if either is non-zero, else 0.
    Or,
}

/// An expression over constants, named variables (inputs or other variables of the
/// graph), operations and tables. Comparisons and logic give 0 or 1 (zero derivative)
/// and decide on the value parts of their arguments.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    /// A constant.
    Const(f64),
    /// An input or a variable of the graph, by name.
    Var(String),
    /// An operation of one argument.
    Unary(Unary, Box<Expr>),
    /// An operation of two arguments.
    Binary(Binary, Box<Expr>, Box<Expr>),
    /// The sum of the terms, added left to right (0 if none).
    Sum(Vec<Expr>),
    /// The product of the factors, multiplied left to right (1 if none).
    Product(Vec<Expr>),
    /// The value of the first piece whose condition is non-zero, else `otherwise`.
    /// Only the chosen piece's derivative is carried.
    Piecewise {
        /// `(condition, value)` pairs, tried in order.
        pieces: Vec<(Expr, Expr)>,
        /// The value when no condition holds.
        otherwise: Box<Expr>,
    },
    /// A gridded table at its arguments, one per dimension.
    Table(Table, Vec<Expr>),
}

impl Expr {
    /// A reference to an input or a variable.
    pub fn var(name: &str) -> Self {
        Expr::Var(name.to_string())
    }

    /// A constant.
    pub fn cst(value: f64) -> Self {
        Expr::Const(value)
    }

    /// `table(args...)`.
    pub fn table(table: &Table, args: Vec<Expr>) -> Self {
        Expr::Table(table.clone(), args)
    }

    /// The first piece whose condition holds, else `otherwise`.
    pub fn piecewise(pieces: Vec<(Expr, Expr)>, otherwise: Expr) -> Self {
        Expr::Piecewise {
            pieces,
            otherwise: Box::new(otherwise),
        }
    }

    /// `op(self)`.
    pub fn unary(self, op: Unary) -> Self {
        Expr::Unary(op, Box::new(self))
    }

    /// `op(self, other)`.
    pub fn binary(self, op: Binary, other: Expr) -> Self {
        Expr::Binary(op, Box::new(self), Box::new(other))
    }

    /// `|self|`.
    pub fn abs(self) -> Self {
        self.unary(Unary::Abs)
    }

    /// `self^exponent`.
    pub fn pow(self, exponent: Expr) -> Self {
        self.binary(Binary::Pow, exponent)
    }

    /// The smaller of the two.
    pub fn min(self, other: Expr) -> Self {
        self.binary(Binary::Min, other)
    }

    /// The larger of the two.
    pub fn max(self, other: Expr) -> Self {
        self.binary(Binary::Max, other)
    }

    /// 1 if `self < other`, else 0.
    pub fn lt(self, other: Expr) -> Self {
        self.binary(Binary::Lt, other)
    }

    /// 1 if `self >= other`, else 0.
    pub fn ge(self, other: Expr) -> Self {
        self.binary(Binary::Ge, other)
    }
}

impl From<f64> for Expr {
    fn from(value: f64) -> Self {
        Expr::Const(value)
    }
}

impl Add for Expr {
    type Output = Expr;
    /// A sum; `(a + b) + c` is one sum of three terms, added left to right.
    fn add(self, other: Expr) -> Expr {
        match self {
            Expr::Sum(mut terms) => {
                terms.push(other);
                Expr::Sum(terms)
            }
            a => Expr::Sum(vec![a, other]),
        }
    }
}

impl Mul for Expr {
    type Output = Expr;
    /// A product; `(a b) c` is one product of three factors, multiplied left to right.
    fn mul(self, other: Expr) -> Expr {
        match self {
            Expr::Product(mut factors) => {
                factors.push(other);
                Expr::Product(factors)
            }
            a => Expr::Product(vec![a, other]),
        }
    }
}

impl Sub for Expr {
    type Output = Expr;
    fn sub(self, other: Expr) -> Expr {
        self.binary(Binary::Sub, other)
    }
}

impl Div for Expr {
    type Output = Expr;
    fn div(self, other: Expr) -> Expr {
        self.binary(Binary::Div, other)
    }
}

impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        self.unary(Unary::Neg)
    }
}
