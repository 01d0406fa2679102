//! Lookup tables for table-driven aerodynamics and engines (the F-16 class of models):
//! 1-D and 2-D tables of `f64` breakpoints and values, interpolated linearly inside a
//! cell and extrapolated linearly from the end cells (no clamping: the F-16 data of
//! Stevens & Lewis are used past their last breakpoints, and the book extrapolates).
//!
//! The tables are views of the gridded tables of [`crate::graph::table`], which hold the
//! interpolation. They are evaluated at any [`Scalar`], so dual numbers pass through and
//! carry the exact derivative of the interpolant. The interpolant is continuous but its slope
//! jumps at a breakpoint, where the derivative is **one-sided**: the cell is chosen from
//! the value part of the argument, and a point exactly on an interior breakpoint belongs
//! to the cell on its right (higher breakpoints), the last breakpoint to the cell on its
//! left. So a dual number at an interior breakpoint gets the right-hand derivative, at
//! the last breakpoint the left-hand one. At every breakpoint (and every grid point of a
//! 2-D table) the lookup returns the stored value exactly.
//!
//! The text format is CSV, one header row, numbers in every other row:
//!
//! ```text
//! elevator_deg\alpha_deg,-10.0,-5.0,0.0      2-D: the first header cell names the
//! -24,-0.099,-0.081,-0.081                    row axis and the column axis,
//! 0,-0.022,-0.020,-0.021                      `rows\columns`; the rest of the header
//! 24,-0.083,-0.073,-0.076                     row is the column breakpoints
//!
//! alpha_deg,CXq,CYr                           1-D: the first column is the breakpoints,
//! -10.0,-0.267,0.882                          each other column one table, named in
//! -5.0,-0.110,0.852                           the header
//! ```
//!
//! The layout is read from the header, never from the file's name: [`Table2::oriented`]
//! transposes a table whose file has its axes the other way round.

use crate::graph::table::{
    BreakpointPool, Breakpoints, Dimension, Extrapolation, GridError, Located, Table,
};
use crate::scalar::Scalar;

/// Why a table was refused; each variant names the table (its file) and, where it
/// applies, the line and column.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TableError {
    /// No header row.
    #[error("{table}: the table is empty (no header row)")]
    Empty {
        /// The table's name (its file).
        table: String,
    },
    /// The header row is not the expected layout.
    #[error("{table}:{line}: header: {message}")]
    Header {
        /// The table's name (its file).
        table: String,
        /// Line number, from 1.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// An entry that is not a finite number.
    #[error("{table}:{line}: column {column}: '{text}' is not a finite number")]
    Number {
        /// The table's name (its file).
        table: String,
        /// Line number, from 1.
        line: usize,
        /// Column number, from 1.
        column: usize,
        /// The entry as written.
        text: String,
    },
    /// A row with a different number of entries than the header.
    #[error("{table}:{line}: {found} entries, the header has {expected}")]
    RowLength {
        /// The table's name (its file).
        table: String,
        /// Line number, from 1.
        line: usize,
        /// Entries in the header.
        expected: usize,
        /// Entries in this row.
        found: usize,
    },
    /// Breakpoints that cannot be interpolated between.
    #[error("{table}: {axis} breakpoints: {message}")]
    Breakpoints {
        /// The table's name (its file).
        table: String,
        /// The axis' name.
        axis: String,
        /// What is wrong.
        message: String,
    },
    /// As many values as breakpoints are needed.
    #[error("{table}: {values} values for {breakpoints} breakpoints")]
    Shape {
        /// The table's name.
        table: String,
        /// Number of breakpoints (rows times columns for a 2-D table).
        breakpoints: usize,
        /// Number of values.
        values: usize,
    },
    /// Values the grid refuses.
    #[error("{table}: {source}")]
    Grid {
        /// The table's name (its file).
        table: String,
        /// What the grid refused.
        source: GridError,
    },
    /// A 2-D table whose axes are not the ones asked for, in either order.
    #[error("{table}: the axes are {found}, expected {expected} (in either order)")]
    Axes {
        /// The table's name (its file).
        table: String,
        /// The axes asked for, `rows\columns`.
        expected: String,
        /// The axes of the file, `rows\columns`.
        found: String,
    },
    /// A 1-D file without the column asked for.
    #[error("{table}: no column named '{name}' (the columns are {available})")]
    MissingColumn {
        /// The table's name (its file).
        table: String,
        /// The column asked for.
        name: String,
        /// The columns there are.
        available: String,
    },
}

/// A 1-D lookup table `y(x)`, extrapolated linearly on both sides. Immutable; clones
/// share the data.
#[derive(Debug, Clone, PartialEq)]
pub struct Table1(Table);

/// A 2-D lookup table `z(row, column)`, values stored row by row, extrapolated linearly
/// along both axes. Immutable; clones share the data.
#[derive(Debug, Clone, PartialEq)]
pub struct Table2(Table);

/// The tables of a 1-D file: one breakpoint column and one or more value columns, all
/// on one shared breakpoint set.
#[derive(Debug, Clone, PartialEq)]
pub struct Columns {
    name: String,
    breakpoints: Breakpoints,
    columns: Vec<(String, Vec<f64>)>,
}

/// Linear extrapolation both sides: the F-16 data are used past their ends.
fn linear(breakpoints: Breakpoints) -> Dimension {
    Dimension {
        breakpoints,
        extrapolation: Extrapolation::Both,
    }
}

/// The file error of a grid error, naming the table.
fn file_error(table: &str, e: GridError) -> TableError {
    match e {
        GridError::Breakpoints { axis, message } => TableError::Breakpoints {
            table: table.to_string(),
            axis,
            message,
        },
        GridError::Shape { points, values, .. } => TableError::Shape {
            table: table.to_string(),
            breakpoints: points,
            values,
        },
        e @ (GridError::Value { .. } | GridError::NoDimension { .. }) => TableError::Grid {
            table: table.to_string(),
            source: e,
        },
    }
}

fn breakpoints(table: &str, axis: &str, values: Vec<f64>) -> Result<Breakpoints, TableError> {
    Breakpoints::new(axis, values).map_err(|e| file_error(table, e))
}

impl Table1 {
    /// A table from its breakpoints (strictly increasing, at least two) and values.
    pub fn new(
        name: &str,
        axis: &str,
        breakpoints: Vec<f64>,
        values: Vec<f64>,
    ) -> Result<Self, TableError> {
        let b = self::breakpoints(name, axis, breakpoints)?;
        Self::on(name, b, values)
    }

    fn on(name: &str, breakpoints: Breakpoints, values: Vec<f64>) -> Result<Self, TableError> {
        Table::new(name, vec![linear(breakpoints)], values)
            .map(Self)
            .map_err(|e| file_error(name, e))
    }

    /// The value at `x`: linear inside a cell, linear extrapolation from the end cells.
    /// The derivative carried by a dual `x` is one-sided at breakpoints
    /// ([`crate::graph::table`]).
    pub fn eval<T: Scalar>(&self, x: T) -> T {
        self.eval_located(&self.locate(x))
    }

    /// `x` placed among the breakpoints, for this and other tables on them.
    pub fn locate<T: Scalar>(&self, x: T) -> Located<'_, T> {
        self.0.dimensions()[0].locate(x)
    }

    /// [`Table1::eval`] at an argument already placed among breakpoints.
    pub fn eval_located<T: Scalar>(&self, x: &Located<'_, T>) -> T {
        self.0.eval_1d(x)
    }

    /// The same table on the pool's breakpoint sets.
    pub fn shared(&self, pool: &mut BreakpointPool) -> Self {
        Self(self.0.shared(pool))
    }

    /// The gridded table this is.
    pub fn table(&self) -> &Table {
        &self.0
    }

    /// The table's name (its file and column).
    pub fn name(&self) -> &str {
        self.0.name()
    }

    /// The name of the argument, as the file's header gives it (`alpha_deg`).
    pub fn axis(&self) -> &str {
        self.0.dimensions()[0].breakpoints.name()
    }

    /// The breakpoints, increasing.
    pub fn breakpoints(&self) -> &[f64] {
        self.0.dimensions()[0].breakpoints.values()
    }

    /// The values, one per breakpoint.
    pub fn values(&self) -> &[f64] {
        self.0.values()
    }
}

impl Table2 {
    /// A table from its row and column breakpoints (each strictly increasing, at least
    /// two) and its values row by row.
    pub fn new(
        name: &str,
        (row_axis, rows): (&str, Vec<f64>),
        (column_axis, columns): (&str, Vec<f64>),
        values: Vec<f64>,
    ) -> Result<Self, TableError> {
        let rows = breakpoints(name, row_axis, rows)?;
        let columns = breakpoints(name, column_axis, columns)?;
        Table::new(name, vec![linear(rows), linear(columns)], values)
            .map(Self)
            .map_err(|e| file_error(name, e))
    }

    /// Reads a 2-D table from the text of its CSV file (module docs); `name` names it in
    /// errors.
    pub fn parse(text: &str, name: &str) -> Result<Self, TableError> {
        let (header_line, header, body) = split(text, name)?;
        let (row_axis, column_axis) =
            header[0]
                .split_once('\\')
                .ok_or_else(|| TableError::Header {
                    table: name.to_string(),
                    line: header_line,
                    message: format!(
                        "the first entry must name the axes as rows\\columns, got '{}'",
                        header[0]
                    ),
                })?;
        let columns = header[1..]
            .iter()
            .enumerate()
            .map(|(j, text)| number(name, header_line, j + 2, text))
            .collect::<Result<Vec<_>, _>>()?;
        let mut rows = Vec::with_capacity(body.len());
        let mut values = Vec::with_capacity(body.len() * columns.len());
        for (line, entries) in &body {
            if entries.len() != header.len() {
                return Err(TableError::RowLength {
                    table: name.to_string(),
                    line: *line,
                    expected: header.len(),
                    found: entries.len(),
                });
            }
            for (j, text) in entries.iter().enumerate() {
                let x = number(name, *line, j + 1, text)?;
                if j == 0 {
                    rows.push(x);
                } else {
                    values.push(x);
                }
            }
        }
        Self::new(
            name,
            (row_axis.trim(), rows),
            (column_axis.trim(), columns),
            values,
        )
    }

    /// The same table with rows and columns exchanged.
    pub fn transposed(&self) -> Self {
        Self(self.0.transposed_2d())
    }

    /// The table with `row_axis` as its rows and `column_axis` as its columns,
    /// transposed if its file has them the other way round; an error if its axes are
    /// not these two.
    pub fn oriented(self, row_axis: &str, column_axis: &str) -> Result<Self, TableError> {
        if self.row_axis() == row_axis && self.column_axis() == column_axis {
            Ok(self)
        } else if self.row_axis() == column_axis && self.column_axis() == row_axis {
            Ok(self.transposed())
        } else {
            Err(TableError::Axes {
                table: self.name().to_string(),
                expected: format!("{row_axis}\\{column_axis}"),
                found: format!("{}\\{}", self.row_axis(), self.column_axis()),
            })
        }
    }

    /// The value at `(row, column)`: bilinear inside a cell, linear extrapolation from
    /// the end cells along each axis. Derivatives are one-sided at breakpoints
    /// ([`crate::graph::table`]).
    pub fn eval<T: Scalar>(&self, row: T, column: T) -> T {
        self.eval_located(&self.locate_row(row), &self.locate_column(column))
    }

    /// A row argument placed among the row breakpoints, for this and other tables on
    /// them.
    pub fn locate_row<T: Scalar>(&self, row: T) -> Located<'_, T> {
        self.0.dimensions()[0].locate(row)
    }

    /// A column argument placed among the column breakpoints, for this and other tables
    /// on them.
    pub fn locate_column<T: Scalar>(&self, column: T) -> Located<'_, T> {
        self.0.dimensions()[1].locate(column)
    }

    /// [`Table2::eval`] at arguments already placed among breakpoints.
    pub fn eval_located<T: Scalar>(&self, row: &Located<'_, T>, column: &Located<'_, T>) -> T {
        self.0.eval_2d(row, column)
    }

    /// The same table on the pool's breakpoint sets.
    pub fn shared(&self, pool: &mut BreakpointPool) -> Self {
        Self(self.0.shared(pool))
    }

    /// The gridded table this is.
    pub fn table(&self) -> &Table {
        &self.0
    }

    /// The stored value at row `i`, column `j`.
    pub fn value(&self, i: usize, j: usize) -> f64 {
        self.0.value(&[i, j])
    }

    /// The table's name (its file).
    pub fn name(&self) -> &str {
        self.0.name()
    }

    /// The name of the row argument (`alpha_deg`).
    pub fn row_axis(&self) -> &str {
        self.0.dimensions()[0].breakpoints.name()
    }

    /// The name of the column argument.
    pub fn column_axis(&self) -> &str {
        self.0.dimensions()[1].breakpoints.name()
    }

    /// Row breakpoints, increasing.
    pub fn rows(&self) -> &[f64] {
        self.0.dimensions()[0].breakpoints.values()
    }

    /// Column breakpoints, increasing.
    pub fn columns(&self) -> &[f64] {
        self.0.dimensions()[1].breakpoints.values()
    }
}

impl Columns {
    /// Reads a 1-D file (module docs): the breakpoints in the first column, one table per
    /// further column; `name` names it in errors.
    pub fn parse(text: &str, name: &str) -> Result<Self, TableError> {
        let (header_line, header, body) = split(text, name)?;
        if header.len() < 2 {
            return Err(TableError::Header {
                table: name.to_string(),
                line: header_line,
                message: "a 1-D table needs a breakpoint column and at least one value column"
                    .into(),
            });
        }
        if header[0].contains('\\') {
            return Err(TableError::Header {
                table: name.to_string(),
                line: header_line,
                message: format!(
                    "'{}' names rows\\columns: this is a 2-D table, not a 1-D one",
                    header[0]
                ),
            });
        }
        let mut breakpoints = Vec::with_capacity(body.len());
        let mut columns: Vec<(String, Vec<f64>)> = header[1..]
            .iter()
            .map(|h| (h.to_string(), Vec::with_capacity(body.len())))
            .collect();
        for (line, entries) in &body {
            if entries.len() != header.len() {
                return Err(TableError::RowLength {
                    table: name.to_string(),
                    line: *line,
                    expected: header.len(),
                    found: entries.len(),
                });
            }
            breakpoints.push(number(name, *line, 1, entries[0])?);
            for (j, (column, text)) in columns.iter_mut().zip(&entries[1..]).enumerate() {
                column.1.push(number(name, *line, j + 2, text)?);
            }
        }
        Ok(Self {
            name: name.to_string(),
            breakpoints: self::breakpoints(name, header[0], breakpoints)?,
            columns,
        })
    }

    /// The table of one value column, named as in the header.
    pub fn table(&self, column: &str) -> Result<Table1, TableError> {
        let (_, values) = self
            .columns
            .iter()
            .find(|(name, _)| name == column)
            .ok_or_else(|| TableError::MissingColumn {
                table: self.name.clone(),
                name: column.to_string(),
                available: self
                    .columns
                    .iter()
                    .map(|(n, _)| n.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            })?;
        Table1::on(
            &format!("{}:{column}", self.name),
            self.breakpoints.clone(),
            values.clone(),
        )
    }

    /// The name of the breakpoint column.
    pub fn axis(&self) -> &str {
        self.breakpoints.name()
    }
}

/// A line number and its trimmed entries.
type Row<'a> = (usize, Vec<&'a str>);

/// The header row and the other non-blank rows, split at commas, with line numbers.
fn split<'a>(text: &'a str, name: &str) -> Result<(usize, Vec<&'a str>, Vec<Row<'a>>), TableError> {
    let mut rows = text
        .lines()
        .enumerate()
        .filter(|(_, line)| !line.trim().is_empty())
        .map(|(i, line)| (i + 1, line.split(',').map(str::trim).collect::<Vec<_>>()));
    let (header_line, header) = rows.next().ok_or_else(|| TableError::Empty {
        table: name.to_string(),
    })?;
    Ok((header_line, header, rows.collect()))
}

fn number(table: &str, line: usize, column: usize, text: &str) -> Result<f64, TableError> {
    text.parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| TableError::Number {
            table: table.to_string(),
            line,
            column,
            text: text.to_string(),
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::Dual64;

    /// y = 0, 2, 3 at x = 0, 1, 3: slopes 2 and 0.5.
    fn table1() -> Table1 {
        Table1::new("t", "x", vec![0.0, 1.0, 3.0], vec![0.0, 2.0, 3.0]).unwrap()
    }

    /// z = 10 r + c + r c on rows r = 0, 1, 2 and columns c = 0, 2 (bilinear, so
    /// reproduced exactly inside and outside the grid).
    fn table2() -> Table2 {
        let rows = vec![0.0, 1.0, 2.0];
        let columns = vec![0.0, 2.0];
        let f = |r: f64, c: f64| 10.0 * r + c + r * c;
        let values = rows
            .iter()
            .flat_map(|&r| columns.iter().map(move |&c| f(r, c)))
            .collect();
        Table2::new("t", ("r", rows), ("c", columns), values).unwrap()
    }

    #[test]
    fn one_dimensional_interpolation_by_hand() {
        let t = table1();
        assert_eq!(t.eval(0.5), 1.0);
        assert_eq!(t.eval(2.0), 2.5);
        assert_eq!(t.eval(2.5), 2.75);
        for (x, y) in [(0.0, 0.0), (1.0, 2.0), (3.0, 3.0)] {
            assert_eq!(t.eval(x), y, "at the breakpoint {x}");
        }
    }

    #[test]
    fn extrapolation_continues_the_end_cells() {
        let t = table1();
        assert_eq!(t.eval(-1.0), -2.0);
        assert_eq!(t.eval(5.0), 4.0);
        let t = table2();
        for (r, c) in [(-1.0_f64, 1.0_f64), (3.0, 5.0), (0.5, -2.0), (2.5, 3.0)] {
            let exact = 10.0 * r + c + r * c;
            assert!((t.eval(r, c) - exact).abs() < 1e-12, "at ({r}, {c})");
        }
    }

    #[test]
    fn two_dimensional_interpolation_by_hand() {
        let t = table2();
        assert_eq!(t.eval(0.5, 1.0), 6.5);
        assert_eq!(t.eval(1.5, 0.5), 16.25);
        for (i, &r) in t.rows().iter().enumerate() {
            for (j, &c) in t.columns().iter().enumerate() {
                assert_eq!(t.eval(r, c), t.value(i, j));
            }
        }
    }

    #[test]
    fn a_dual_number_inside_a_cell_carries_the_exact_slope() {
        let t = table1();
        let y = t.eval(Dual64::new(0.25, 1.0));
        assert_eq!((y.re, y.eps), (0.5, 2.0));
        let y = t.eval(Dual64::new(1.7, 1.0));
        assert_eq!(y.eps, 0.5);
        // Outside the table, the end cell's slope.
        assert_eq!(t.eval(Dual64::new(-4.0, 1.0)).eps, 2.0);
        // dz/dr = 10 + c, dz/dc = 1 + r.
        let t = table2();
        let dr = t.eval(Dual64::new(1.25, 1.0), Dual64::from(0.5));
        let dc = t.eval(Dual64::from(1.25), Dual64::new(0.5, 1.0));
        assert!((dr.eps - 10.5).abs() < 1e-12 && (dc.eps - 2.25).abs() < 1e-12);
    }

    #[test]
    fn derivatives_at_breakpoints_are_one_sided() {
        let t = table1();
        // The interior breakpoint belongs to the cell on its right ...
        assert_eq!(t.eval(Dual64::new(1.0, 1.0)).eps, 0.5);
        // ... the first to its own cell, the last to the cell on its left.
        assert_eq!(t.eval(Dual64::new(0.0, 1.0)).eps, 2.0);
        assert_eq!(t.eval(Dual64::new(3.0, 1.0)).eps, 0.5);
    }

    const CSV2: &str = "b\\a,-10.0,0.0,10.0\n-1,1.0,2.0,3.0\n1,4.0,5.0,6.0\n";

    #[test]
    fn a_two_dimensional_file_is_read_from_its_header() {
        let t = Table2::parse(CSV2, "t.csv").unwrap();
        assert_eq!((t.row_axis(), t.column_axis()), ("b", "a"));
        assert_eq!(t.rows(), [-1.0, 1.0]);
        assert_eq!(t.columns(), [-10.0, 0.0, 10.0]);
        assert_eq!(t.eval(1.0, 0.0), 5.0);
        // Asked for the other way round, the table is transposed.
        let a_b = t.clone().oriented("a", "b").unwrap();
        assert_eq!(a_b.rows(), [-10.0, 0.0, 10.0]);
        for (r, c) in [(-0.3_f64, 4.0_f64), (0.9, -7.5), (2.0, 12.0)] {
            assert!((a_b.eval(c, r) - t.eval(r, c)).abs() < 1e-12);
        }
        assert_eq!(t.clone().oriented("b", "a").unwrap(), t);
    }

    #[test]
    fn a_one_dimensional_file_gives_one_table_per_column() {
        let text = "alpha_deg,CXq,CYr\r\n-10,1,2\r\n0,3,4\r\n\r\n10,5,6\r\n";
        let c = Columns::parse(text, "d.csv").unwrap();
        assert_eq!(c.axis(), "alpha_deg");
        let cyr = c.table("CYr").unwrap();
        assert_eq!(cyr.axis(), "alpha_deg");
        assert_eq!(cyr.name(), "d.csv:CYr");
        assert_eq!(cyr.breakpoints(), [-10.0, 0.0, 10.0]);
        assert_eq!(cyr.values(), [2.0, 4.0, 6.0]);
        assert_eq!(cyr.eval(5.0), 5.0);
    }

    fn message(e: TableError) -> String {
        e.to_string()
    }

    #[test]
    fn parse_errors_name_the_file_line_and_problem() {
        let cases: [(&str, Result<Table2, TableError>, &str); 7] = [
            (
                "",
                Table2::parse("", "e.csv"),
                "e.csv: the table is empty (no header row)",
            ),
            (
                "no axes",
                Table2::parse("x,1,2\n0,1,2\n1,3,4\n", "e.csv"),
                "e.csv:1: header: the first entry must name the axes as rows\\columns, got 'x'",
            ),
            (
                "a word",
                Table2::parse("r\\c,1,2\n0,1,2\n1,3,x4\n", "e.csv"),
                "e.csv:3: column 3: 'x4' is not a finite number",
            ),
            (
                "a bad column breakpoint",
                Table2::parse("r\\c,1,nan\n0,1,2\n", "e.csv"),
                "e.csv:1: column 3: 'nan' is not a finite number",
            ),
            (
                "a short row",
                Table2::parse("r\\c,1,2\n0,1,2\n\n1,3\n", "e.csv"),
                "e.csv:4: 2 entries, the header has 3",
            ),
            (
                "decreasing",
                Table2::parse("r\\c,1,2\n1,1,2\n0,3,4\n", "e.csv"),
                "e.csv: r breakpoints: must increase strictly, but 1 is followed by 0",
            ),
            (
                "one row",
                Table2::parse("r\\c,1,2\n0,1,2\n", "e.csv"),
                "e.csv: r breakpoints: a table needs at least two, got 1",
            ),
        ];
        for (what, result, expected) in cases {
            assert_eq!(message(result.unwrap_err()), expected, "{what}");
        }
        let axes = Table2::parse(CSV2, "t.csv")
            .unwrap()
            .oriented("alpha", "b")
            .unwrap_err();
        assert_eq!(
            message(axes),
            "t.csv: the axes are b\\a, expected alpha\\b (in either order)"
        );
        let columns = Columns::parse("a,x,y\n0,1,2\n1,3,4\n", "d.csv").unwrap();
        assert_eq!(
            message(columns.table("z").unwrap_err()),
            "d.csv: no column named 'z' (the columns are x, y)"
        );
        assert_eq!(
            message(Columns::parse(CSV2, "t.csv").unwrap_err()),
            "t.csv:1: header: 'b\\a' names rows\\columns: this is a 2-D table, not a 1-D one"
        );
        assert_eq!(
            message(Table1::new("t", "x", vec![0.0, 1.0], vec![1.0]).unwrap_err()),
            "t: 1 values for 2 breakpoints"
        );
    }
}
