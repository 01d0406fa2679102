//! Gridded tables of any number of dimensions: values on the grid of a breakpoint set
//! per dimension, interpolated linearly in each dimension (multilinear inside a cell),
//! with an extrapolation rule per dimension and side.
//!
//! A table is evaluated at any [`Scalar`], so dual numbers pass through and carry the
//! exact derivative of the interpolant. The interpolant is continuous but its slope
//! jumps at a breakpoint, where the derivative is **one-sided**: the cell is chosen from
//! the value part of the argument, and a point exactly on an interior breakpoint belongs
//! to the cell on its right (higher breakpoints), the last breakpoint to the cell on its
//! left. So a dual number at an interior breakpoint gets the right-hand derivative, at
//! either end breakpoint the derivative of the cell inside the table, whatever the
//! extrapolation rule. At every grid point the table returns the stored value exactly.
//!
//! Breakpoint sets have identity: tables that share one ([`Breakpoints`] is shared by
//! cloning) recognise an argument [`Located`] on it without searching again, so a model
//! with many tables on the same alpha breakpoints places alpha once per evaluation.
//! [`BreakpointPool`] makes equal breakpoint sets one while a model is built.

use std::collections::HashMap;
use std::marker::PhantomData;
use std::sync::Arc;

use crate::scalar::Scalar;

/// What a table does with an argument outside its breakpoints, per dimension (the
/// DAVE-ML `extrapolate` attribute).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Extrapolation {
    /// Neither side: the argument is clamped to the end breakpoints (zero slope outside).
    Neither,
    /// Linear extrapolation of the first cell below the first breakpoint; clamped above.
    Min,
    /// Linear extrapolation of the last cell above the last breakpoint; clamped below.
    Max,
    /// Linear extrapolation of the end cells on both sides.
    #[default]
    Both,
}

impl Extrapolation {
    fn below(self) -> bool {
        matches!(self, Extrapolation::Min | Extrapolation::Both)
    }

    fn above(self) -> bool {
        matches!(self, Extrapolation::Max | Extrapolation::Both)
    }
}

/// Why a table or its breakpoints were refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GridError {
    /// Breakpoints that cannot be interpolated between.
    #[error("{axis} breakpoints: {message}")]
    Breakpoints {
        /// The breakpoint set's name.
        axis: String,
        /// What is wrong.
        message: String,
    },
    /// A table without dimensions.
    #[error("table {table}: a table needs at least one dimension")]
    NoDimension {
        /// The table's name.
        table: String,
    },
    /// As many values as grid points are needed.
    #[error("table {table}: {values} values for {points} grid points")]
    Shape {
        /// The table's name.
        table: String,
        /// Number of grid points (product of the breakpoint counts).
        points: usize,
        /// Number of values.
        values: usize,
    },
    /// A value that is not a finite number.
    #[error("table {table}: value {index} is {value}, not a finite number")]
    Value {
        /// The table's name.
        table: String,
        /// Index among the values, from 0.
        index: usize,
        /// The value.
        value: f64,
    },
}

/// A named, strictly increasing set of at least two breakpoints. Clones share the set,
/// and a set is recognised by identity (see the module docs).
#[derive(Debug, Clone)]
pub struct Breakpoints(Arc<BreakpointsData>);

#[derive(Debug, PartialEq)]
struct BreakpointsData {
    name: String,
    values: Vec<f64>,
}

impl PartialEq for Breakpoints {
    fn eq(&self, other: &Self) -> bool {
        self.0 == other.0
    }
}

impl Breakpoints {
    /// A breakpoint set, checked: at least two, finite, strictly increasing.
    pub fn new(name: &str, values: Vec<f64>) -> Result<Self, GridError> {
        let error = |message: String| GridError::Breakpoints {
            axis: name.to_string(),
            message,
        };
        if values.len() < 2 {
            return Err(error(format!(
                "a table needs at least two, got {}",
                values.len()
            )));
        }
        if let Some(x) = values.iter().find(|x| !x.is_finite()) {
            return Err(error(format!("{x} is not a finite number")));
        }
        if let Some(pair) = values.windows(2).find(|p| p[1] <= p[0]) {
            return Err(error(format!(
                "must increase strictly, but {} is followed by {}",
                pair[0], pair[1]
            )));
        }
        Ok(Self(Arc::new(BreakpointsData {
            name: name.to_string(),
            values,
        })))
    }

    /// The set's name (the argument it is for, `alpha_deg`).
    pub fn name(&self) -> &str {
        &self.0.name
    }

    /// The breakpoints, increasing.
    #[inline]
    pub fn values(&self) -> &[f64] {
        &self.0.values
    }

    /// Whether `other` is this very set (not merely equal to it).
    #[inline]
    pub fn is(&self, other: &Breakpoints) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }

    /// The cell `[b_i, b_i+1]` of `x` (chosen from its value part; module docs) and the
    /// fraction `t = (x - b_i) / (b_i+1 - b_i)`: outside `0..=1` when extrapolating, the
    /// constant 0 or 1 where `extrapolation` clamps.
    pub fn locate<T: Scalar>(&self, extrapolation: Extrapolation, x: T) -> (usize, T) {
        let b = self.values();
        let last_cell = b.len() - 2;
        let xv = x.value();
        let i = cell_index(&b[1..=last_cell], xv);
        if xv < b[0] && !extrapolation.below() {
            (0, T::zero())
        } else if xv > b[last_cell + 1] && !extrapolation.above() {
            (last_cell, T::one())
        } else {
            let (lo, hi) = (b[i], b[i + 1]);
            (i, (x - lo) / (hi - lo))
        }
    }
}

/// How many of the `interior` breakpoints (increasing) are at or below `x`: the index
/// of the cell of `x`. Counted for the short sets of aerodynamic tables (independent
/// comparisons, no chain of dependent loads), searched by bisection for long ones; a NaN
/// `x` counts none, so it falls in the first cell either way.
#[inline]
fn cell_index(interior: &[f64], x: f64) -> usize {
    if interior.len() <= 16 {
        interior.iter().map(|&p| usize::from(p <= x)).sum()
    } else {
        interior.partition_point(|&p| p <= x)
    }
}

/// Makes equal breakpoint sets (same name, same numbers bit for bit) one shared set
/// while a model is built, so its tables recognise each other's [`Located`] arguments.
/// Owned by whoever builds the model and dropped with it: nothing global grows.
#[derive(Debug, Default)]
pub struct BreakpointPool(HashMap<(String, Vec<u64>), Breakpoints>);

impl BreakpointPool {
    /// The pool's set equal to `b`, `b` itself if it is the first such.
    pub fn share(&mut self, b: &Breakpoints) -> Breakpoints {
        let key = (
            b.name().to_string(),
            b.values().iter().map(|x| x.to_bits()).collect(),
        );
        self.0.entry(key).or_insert_with(|| b.clone()).clone()
    }
}

/// One dimension of a table: its breakpoints and its extrapolation rule.
#[derive(Debug, Clone, PartialEq)]
pub struct Dimension {
    /// The breakpoints.
    pub breakpoints: Breakpoints,
    /// What happens outside them.
    pub extrapolation: Extrapolation,
}

impl Dimension {
    /// `x` placed in this dimension.
    #[inline]
    pub fn locate<T: Scalar>(&self, x: T) -> Located<'_, T> {
        let (cell, fraction) = self.breakpoints.locate(self.extrapolation, x);
        Located {
            placement: self.placement(),
            dimension: PhantomData,
            x,
            cell,
            fraction,
        }
    }

    #[inline]
    fn placement(&self) -> Placement {
        Placement {
            set: Arc::as_ptr(&self.breakpoints.0) as usize,
            extrapolation: self.extrapolation,
        }
    }
}

/// A breakpoint set by identity (its address, alive as long as a table or a [`Located`]
/// borrows it) and an extrapolation rule: an argument placed with one placement serves
/// every dimension that has the same.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Placement {
    set: usize,
    extrapolation: Extrapolation,
}

/// An argument placed in a table dimension: its cell and fraction, kept so that every
/// table on the same breakpoint set with the same rule uses them without searching and
/// dividing again. A table on other breakpoints places the argument itself, so a result
/// never depends on which table's dimension the argument was placed in.
#[derive(Debug, Clone, Copy)]
pub struct Located<'a, T> {
    placement: Placement,
    /// The dimension placed in is borrowed, so its breakpoint set outlives the placement.
    dimension: PhantomData<&'a Dimension>,
    x: T,
    cell: usize,
    fraction: T,
}

impl<T: Scalar> Located<'_, T> {
    /// The cell and fraction in `dimension`.
    #[inline]
    pub fn on(&self, dimension: &Dimension) -> (usize, T) {
        self.at(dimension.placement(), || dimension)
    }

    /// The cell and fraction in the dimension of `placement`, which `dimension` gives
    /// should the argument have to be placed again.
    #[inline]
    fn at<'d>(
        &self,
        placement: Placement,
        dimension: impl FnOnce() -> &'d Dimension,
    ) -> (usize, T) {
        if placement == self.placement {
            (self.cell, self.fraction)
        } else {
            let dimension = dimension();
            dimension
                .breakpoints
                .locate(dimension.extrapolation, self.x)
        }
    }
}

/// A gridded table `y(x_1, ..., x_n)`, `n >= 1`. Immutable; clones share the data.
#[derive(Debug, Clone, PartialEq)]
pub struct Table(Arc<TableData>);

#[derive(Debug)]
struct TableData {
    name: String,
    dimensions: Vec<Dimension>,
    /// Values with the last dimension varying fastest.
    values: Vec<f64>,
    /// `strides[k]`: distance in `values` between neighbours along dimension `k`.
    strides: Vec<usize>,
    /// The placements of the first two dimensions (the first twice in a one-dimensional
    /// table) and `strides[0]`, held here for [`Table::eval_1d`] and [`Table::eval_2d`],
    /// which then read nothing but this and the values.
    head: [Placement; 2],
    row_stride: usize,
}

impl PartialEq for TableData {
    /// Equal names, breakpoints (by value), rules and values.
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
            && self.dimensions == other.dimensions
            && self.values == other.values
    }
}

impl TableData {
    /// The table's data, its strides and placements computed.
    fn new(name: String, dimensions: Vec<Dimension>, values: Vec<f64>) -> Self {
        let mut strides = vec![1; dimensions.len()];
        for k in (0..dimensions.len() - 1).rev() {
            strides[k] = strides[k + 1] * dimensions[k + 1].breakpoints.values().len();
        }
        let head = [0, 1].map(|k| dimensions[k.min(dimensions.len() - 1)].placement());
        Self {
            name,
            row_stride: strides[0],
            dimensions,
            values,
            strides,
            head,
        }
    }
}

/// `(1 - t) a + t b`: exactly `a` at `t = 0` and exactly `b` at `t = 1`.
#[inline]
fn lerp<T: Scalar>(a: T, b: T, t: T) -> T {
    (T::one() - t) * a + t * b
}

impl Table {
    /// A table from its dimensions and values, the last dimension varying fastest
    /// (row by row for two dimensions).
    pub fn new(
        name: &str,
        dimensions: Vec<Dimension>,
        values: Vec<f64>,
    ) -> Result<Self, GridError> {
        if dimensions.is_empty() {
            return Err(GridError::NoDimension {
                table: name.to_string(),
            });
        }
        let points: usize = dimensions
            .iter()
            .map(|d| d.breakpoints.values().len())
            .product();
        if values.len() != points {
            return Err(GridError::Shape {
                table: name.to_string(),
                points,
                values: values.len(),
            });
        }
        if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(GridError::Value {
                table: name.to_string(),
                index,
                value,
            });
        }
        Ok(Self(Arc::new(TableData::new(
            name.to_string(),
            dimensions,
            values,
        ))))
    }

    /// The same table on the pool's breakpoint sets (see [`BreakpointPool`]).
    pub fn shared(&self, pool: &mut BreakpointPool) -> Self {
        let dimensions = self
            .0
            .dimensions
            .iter()
            .map(|d| Dimension {
                breakpoints: pool.share(&d.breakpoints),
                extrapolation: d.extrapolation,
            })
            .collect();
        Self(Arc::new(TableData::new(
            self.0.name.clone(),
            dimensions,
            self.0.values.clone(),
        )))
    }

    /// A 2-D table with its two dimensions exchanged.
    pub(crate) fn transposed_2d(&self) -> Self {
        let [rows, columns] = [0, 1].map(|k| self.0.dimensions[k].breakpoints.values().len());
        let values = (0..columns)
            .flat_map(|j| (0..rows).map(move |i| self.0.values[i * columns + j]))
            .collect();
        Self(Arc::new(TableData::new(
            self.0.name.clone(),
            vec![self.0.dimensions[1].clone(), self.0.dimensions[0].clone()],
            values,
        )))
    }

    /// The table's name.
    pub fn name(&self) -> &str {
        &self.0.name
    }

    /// The dimensions, in argument order.
    #[inline]
    pub fn dimensions(&self) -> &[Dimension] {
        &self.0.dimensions
    }

    /// The values, the last dimension varying fastest.
    #[inline]
    pub fn values(&self) -> &[f64] {
        &self.0.values
    }

    /// The stored value at grid indices `index` (one per dimension).
    pub fn value(&self, index: &[usize]) -> f64 {
        let offset: usize = index.iter().zip(&self.0.strides).map(|(i, s)| i * s).sum();
        self.0.values[offset]
    }

    /// The value at `x` (one argument per dimension): multilinear inside a cell, each
    /// dimension's rule outside. Derivatives are one-sided at breakpoints (module docs).
    ///
    /// # Panics
    /// If `x` does not have one argument per dimension.
    pub fn eval<T: Scalar>(&self, x: &[T]) -> T {
        assert_eq!(
            x.len(),
            self.0.dimensions.len(),
            "{}: arguments",
            self.0.name
        );
        self.interpolate(|k| {
            self.0.dimensions[k]
                .breakpoints
                .locate(self.0.dimensions[k].extrapolation, x[k])
        })
    }

    /// The value from each dimension's cell and fraction, `cell(k)` for dimension `k`:
    /// the nested linear interpolation, first dimension outermost.
    pub fn interpolate<T: Scalar>(&self, cell: impl Fn(usize) -> (usize, T)) -> T {
        let v = |offset: usize| T::cst(self.0.values[offset]);
        // One and two dimensions written out (the same operations as the recursion),
        // for the speed of the many small tables of aerodynamic models.
        match self.0.dimensions.len() {
            1 => {
                let (i, t) = cell(0);
                lerp(v(i), v(i + 1), t)
            }
            2 => {
                let ((i, tr), (j, tc)) = (cell(0), cell(1));
                let row = self.0.strides[0];
                let low = lerp(v(i * row + j), v(i * row + j + 1), tc);
                let high = lerp(v((i + 1) * row + j), v((i + 1) * row + j + 1), tc);
                lerp(low, high, tr)
            }
            _ => self.corner(&cell, 0, 0),
        }
    }

    /// A one-dimensional table's value at an argument placed in any dimension: the
    /// interpolation of [`Table::interpolate`], placing `x` again only if it was placed
    /// on another breakpoint set or rule. For the tables of aerodynamic models, whose
    /// look-ups are many and small.
    ///
    /// # Panics
    /// In debug builds, if the table has more than one dimension.
    pub fn eval_1d<T: Scalar>(&self, x: &Located<'_, T>) -> T {
        let d = &*self.0;
        debug_assert_eq!(d.dimensions.len(), 1, "{}: dimensions", d.name);
        let (i, t) = x.at(d.head[0], || &d.dimensions[0]);
        lerp(T::cst(d.values[i]), T::cst(d.values[i + 1]), t)
    }

    /// [`Table::eval_1d`] for a two-dimensional table: the row argument, then the column.
    ///
    /// # Panics
    /// In debug builds, if the table does not have two dimensions.
    pub fn eval_2d<T: Scalar>(&self, row: &Located<'_, T>, column: &Located<'_, T>) -> T {
        let d = &*self.0;
        debug_assert_eq!(d.dimensions.len(), 2, "{}: dimensions", d.name);
        let (i, tr) = row.at(d.head[0], || &d.dimensions[0]);
        let (j, tc) = column.at(d.head[1], || &d.dimensions[1]);
        let v = |offset: usize| T::cst(d.values[offset]);
        let n = d.row_stride;
        let low = lerp(v(i * n + j), v(i * n + j + 1), tc);
        let high = lerp(v((i + 1) * n + j), v((i + 1) * n + j + 1), tc);
        lerp(low, high, tr)
    }

    fn corner<T: Scalar>(&self, cell: &impl Fn(usize) -> (usize, T), k: usize, offset: usize) -> T {
        if k == self.0.dimensions.len() {
            return T::cst(self.0.values[offset]);
        }
        let (i, t) = cell(k);
        let stride = self.0.strides[k];
        let low = self.corner(cell, k + 1, offset + i * stride);
        let high = self.corner(cell, k + 1, offset + (i + 1) * stride);
        lerp(low, high, t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::Dual64;

    fn axis(name: &str, b: &[f64]) -> Breakpoints {
        Breakpoints::new(name, b.to_vec()).unwrap()
    }

    fn dim(b: &Breakpoints, extrapolation: Extrapolation) -> Dimension {
        Dimension {
            breakpoints: b.clone(),
            extrapolation,
        }
    }

    /// y = 0, 2, 3 at x = 0, 1, 3: slopes 2 and 0.5.
    fn table1(e: Extrapolation) -> Table {
        Table::new(
            "t1",
            vec![dim(&axis("x", &[0.0, 1.0, 3.0]), e)],
            vec![0.0, 2.0, 3.0],
        )
        .unwrap()
    }

    #[test]
    fn one_dimension_by_hand() {
        let t = table1(Extrapolation::Both);
        assert_eq!(t.eval(&[0.5]), 1.0);
        assert_eq!(t.eval(&[2.0]), 2.5);
        for (x, y) in [(0.0, 0.0), (1.0, 2.0), (3.0, 3.0)] {
            assert_eq!(t.eval(&[x]), y);
        }
    }

    #[test]
    fn each_extrapolation_rule_on_each_side() {
        // Below 0 the first cell's slope is 2, above 3 the last cell's is 0.5.
        let cases = [
            (Extrapolation::Neither, 0.0, 3.0),
            (Extrapolation::Min, -2.0, 3.0),
            (Extrapolation::Max, 0.0, 4.0),
            (Extrapolation::Both, -2.0, 4.0),
        ];
        for (e, below, above) in cases {
            let t = table1(e);
            assert_eq!(t.eval(&[-1.0]), below, "{e:?} below");
            assert_eq!(t.eval(&[5.0]), above, "{e:?} above");
            // Derivatives outside: the end cell's slope, or zero where clamped.
            let d = |x: f64| t.eval(&[Dual64::new(x, 1.0)]).eps;
            assert_eq!(d(-1.0), if e.below() { 2.0 } else { 0.0 }, "{e:?}");
            assert_eq!(d(5.0), if e.above() { 0.5 } else { 0.0 }, "{e:?}");
            // At the end breakpoints, the slope of the cell inside, whatever the rule.
            assert_eq!((d(0.0), d(3.0)), (2.0, 0.5), "{e:?}");
        }
    }

    #[test]
    fn the_cell_is_the_count_of_breakpoints_at_or_below_for_short_and_long_sets() {
        // Short sets are counted, long ones bisected: both must give the definition, on,
        // just below, between and beyond the breakpoints, and a NaN in the first cell.
        for n in [1, 2, 5, 16, 17, 40] {
            let interior: Vec<f64> = (0..n).map(|k| 0.5 * (k * k) as f64 - 3.0).collect();
            let mut xs: Vec<f64> = interior
                .iter()
                .flat_map(|&p| [p, p - 1e-9, p + 0.25])
                .collect();
            xs.extend([-1e9, 1e9, f64::NAN]);
            for x in xs {
                let at_or_below = interior.iter().filter(|&&p| p <= x).count();
                assert_eq!(
                    cell_index(&interior, x),
                    at_or_below,
                    "{n} breakpoints, {x}"
                );
            }
        }
    }

    #[test]
    fn derivative_inside_a_cell_and_at_a_breakpoint() {
        let t = table1(Extrapolation::Both);
        let y = t.eval(&[Dual64::new(0.25, 1.0)]);
        assert_eq!((y.re, y.eps), (0.5, 2.0));
        // The interior breakpoint belongs to the cell on its right.
        assert_eq!(t.eval(&[Dual64::new(1.0, 1.0)]).eps, 0.5);
    }

    /// z = 1 + 2 r + 3 c + r c + 5 s + r c s on r in {0, 1, 2}, c in {0, 2}, s in {-1, 1}:
    /// linear in each variable, so reproduced exactly inside the grid.
    fn f3(r: f64, c: f64, s: f64) -> f64 {
        1.0 + 2.0 * r + 3.0 * c + r * c + 5.0 * s + r * c * s
    }

    fn table3() -> Table {
        let (r, c, s) = ([0.0, 1.0, 2.0], [0.0, 2.0], [-1.0, 1.0]);
        let mut values = Vec::new();
        for &ri in &r {
            for &ci in &c {
                for &si in &s {
                    values.push(f3(ri, ci, si));
                }
            }
        }
        let e = Extrapolation::Both;
        Table::new(
            "t3",
            vec![
                dim(&axis("r", &r), e),
                dim(&axis("c", &c), e),
                dim(&axis("s", &s), e),
            ],
            values,
        )
        .unwrap()
    }

    #[test]
    fn two_dimensions_by_hand() {
        // z = 10 r + c + r c on r in {0, 1, 2}, c in {0, 2}.
        let e = Extrapolation::Both;
        let t = Table::new(
            "t2",
            vec![
                dim(&axis("r", &[0.0, 1.0, 2.0]), e),
                dim(&axis("c", &[0.0, 2.0]), e),
            ],
            vec![0.0, 2.0, 10.0, 14.0, 20.0, 26.0],
        )
        .unwrap();
        // (0.5, 1): rows 0 and 1 at c = 1 give 1 and 12; halfway 6.5.
        assert_eq!(t.eval(&[0.5, 1.0]), 6.5);
        assert_eq!(t.eval(&[1.5, 0.5]), 16.25);
        assert_eq!(t.value(&[2, 1]), 26.0);
        // dz/dr = 10 + c, dz/dc = 1 + r inside a cell.
        let dr = t.eval(&[Dual64::new(1.25, 1.0), Dual64::from(0.5)]).eps;
        let dc = t.eval(&[Dual64::from(1.25), Dual64::new(0.5, 1.0)]).eps;
        assert!((dr - 10.5).abs() < 1e-12 && (dc - 2.25).abs() < 1e-12);
    }

    #[test]
    fn the_written_out_cases_are_the_recursion() {
        let t = table3();
        let two = Table::new("t2", t.dimensions()[..2].to_vec(), t.values()[..6].to_vec());
        let (one, two) = (table1(Extrapolation::Both), two.unwrap());
        for x in [-0.5, 0.3, 1.0, 2.2, 4.0] {
            let at = |k: usize| one.dimensions()[k].locate(x).on(&one.dimensions()[k]);
            assert_eq!(one.interpolate(at), one.corner(&at, 0, 0));
            let at = |k: usize| {
                let y = [x, 0.7 * x][k];
                two.dimensions()[k].locate(y).on(&two.dimensions()[k])
            };
            assert_eq!(two.interpolate(at), two.corner(&at, 0, 0));
        }
    }

    #[test]
    fn the_one_and_two_dimensional_look_ups_are_eval_wherever_the_argument_was_placed() {
        let one = table1(Extrapolation::Min);
        let e = Extrapolation::Both;
        let two = Table::new(
            "t2",
            vec![
                dim(&axis("r", &[0.0, 1.0, 2.0]), e),
                dim(&axis("c", &[0.0, 2.0]), e),
            ],
            vec![0.0, 2.0, 10.0, 14.0, 20.0, 26.0],
        )
        .unwrap();
        // Equal breakpoints in another set, or the same set with another rule: placed again.
        let elsewhere = dim(&axis("x", &[0.0, 1.0, 3.0]), Extrapolation::Min);
        let other_rule = dim(&one.dimensions()[0].breakpoints, Extrapolation::Both);
        for x in [-0.5, 0.3, 1.0, 2.2, 4.0] {
            let here = one.dimensions()[0].locate(x);
            for at in [here, elsewhere.locate(x), other_rule.locate(x)] {
                assert_eq!(one.eval_1d(&at), one.eval(&[x]), "at {x}");
            }
            let (r, c) = (x, 0.7 * x);
            let d = two.dimensions();
            assert_eq!(
                two.eval_2d(&d[0].locate(r), &d[1].locate(c)),
                two.eval(&[r, c])
            );
            // Each argument placed in the other's dimension.
            assert_eq!(
                two.eval_2d(&d[1].locate(r), &d[0].locate(c)),
                two.eval(&[r, c])
            );
        }
        // The derivative is the same one as well.
        let d = two.dimensions();
        let (r, c) = (Dual64::new(1.25, 1.0), Dual64::from(0.5));
        let fast = two.eval_2d(&d[0].locate(r), &d[1].locate(c));
        assert_eq!((fast.re, fast.eps), {
            let y = two.eval(&[r, c]);
            (y.re, y.eps)
        });
    }

    #[test]
    fn three_dimensions_by_hand() {
        let t = table3();
        for (r, c, s) in [
            (0.5, 1.0, 0.0),
            (1.25, 0.5, -0.5),
            (2.0, 2.0, 1.0),
            (0.0, 0.0, -1.0),
        ] {
            assert!(
                (t.eval(&[r, c, s]) - f3(r, c, s)).abs() < 1e-12,
                "({r}, {c}, {s})"
            );
        }
        // (0.5, 1, 0) by hand: f = 1 + 1 + 3 + 0.5 + 0 + 0 = 5.5.
        assert_eq!(t.eval(&[0.5, 1.0, 0.0]), 5.5);
        // dz/ds = 5 + r c = 5.625 at (1.25, 0.5, -0.5).
        let ds = t
            .eval(&[
                Dual64::from(1.25),
                Dual64::from(0.5),
                Dual64::new(-0.5, 1.0),
            ])
            .eps;
        assert!((ds - 5.625).abs() < 1e-12);
    }

    #[test]
    fn a_shared_breakpoint_set_is_located_once_and_gives_the_same_values() {
        let mut pool = BreakpointPool::default();
        let a = table1(Extrapolation::Both).shared(&mut pool);
        let b = table1(Extrapolation::Both).shared(&mut pool);
        let other = table1(Extrapolation::Both);
        let (da, db) = (&a.dimensions()[0], &b.dimensions()[0]);
        assert!(da.breakpoints.is(&db.breakpoints));
        assert!(!da.breakpoints.is(&other.dimensions()[0].breakpoints));
        let x = da.locate(2.5);
        assert_eq!(x.on(db), (1, 0.75));
        // A dimension with another rule places the argument itself.
        let clamped = dim(&da.breakpoints, Extrapolation::Neither);
        assert_eq!(da.locate(7.0).on(&clamped), (1, 1.0));
        assert_eq!(b.interpolate(|k| x.on(&b.dimensions()[k])), 2.75);
    }

    #[test]
    fn bad_tables_are_refused_with_their_names() {
        let e = |r: Result<Breakpoints, GridError>| r.unwrap_err().to_string();
        assert_eq!(
            e(Breakpoints::new("x", vec![0.0, 0.0])),
            "x breakpoints: must increase strictly, but 0 is followed by 0"
        );
        assert_eq!(
            e(Breakpoints::new("x", vec![1.0])),
            "x breakpoints: a table needs at least two, got 1"
        );
        let d = dim(&axis("x", &[0.0, 1.0]), Extrapolation::Both);
        let t = |v: Vec<f64>| Table::new("t", vec![d.clone()], v).unwrap_err().to_string();
        assert_eq!(t(vec![1.0]), "table t: 1 values for 2 grid points");
        assert_eq!(
            t(vec![1.0, f64::NAN]),
            "table t: value 1 is NaN, not a finite number"
        );
        assert_eq!(
            Table::new("t", vec![], vec![]).unwrap_err().to_string(),
            "table t: a table needs at least one dimension"
        );
    }
}
