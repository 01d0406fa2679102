//! Linear time-invariant models: the state-space model [`LinearModel`] `x' = A x + B u`
//! and the eigen-decomposition of its state matrix ([`mod@eigen`]).
//!
//! The analyses that make linear models and those that use them all stand on this
//! module, and it on none of them (it uses only nalgebra, faer and num-complex). The
//! module dependencies run one way, with no cycle:
//!
//! ```text
//! linearize ──────────► lti
//! modes ──────────────► lti, linearize
//! response ───────────► lti, linearize
//! simulate::stiffness ► lti
//! ```

pub mod eigen;

use nalgebra::DMatrix;

pub use eigen::{
    eigen, eigenvalues, Complex, EigenError, EigenPair, DEFECTIVE_ANGLE, NEAR_DEFECTIVE_ANGLE,
};

/// A linear state-space model `x' = A x + B u` in perturbations from a trim point.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct LinearModel {
    /// The model's name, as the JSON output names it: `longitudinal`, `full`, ...
    pub name: String,
    /// State names, in order.
    pub states: Vec<String>,
    /// SI unit of each state.
    pub state_units: Vec<String>,
    /// Input names, in order.
    pub inputs: Vec<String>,
    /// SI unit of each input.
    pub input_units: Vec<String>,
    /// The state matrix.
    #[cfg_attr(feature = "serde", serde(serialize_with = "serialize_rows"))]
    pub a: DMatrix<f64>,
    /// The input matrix.
    #[cfg_attr(feature = "serde", serde(serialize_with = "serialize_rows"))]
    pub b: DMatrix<f64>,
}

/// A matrix as its rows, `[[a11, a12, ...], ...]` (with the `serde` feature).
#[cfg(feature = "serde")]
pub fn serialize_rows<S: serde::Serializer>(m: &DMatrix<f64>, s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeSeq;
    let mut rows = s.serialize_seq(Some(m.nrows()))?;
    for r in 0..m.nrows() {
        let row: Vec<f64> = m.row(r).iter().copied().collect();
        rows.serialize_element(&row)?;
    }
    rows.end()
}

/// Complex numbers as `[[re, im], ...]` (with the `serde` feature).
#[cfg(feature = "serde")]
pub fn serialize_complex_list<S: serde::Serializer>(
    zs: &[Complex],
    s: S,
) -> Result<S::Ok, S::Error> {
    s.collect_seq(zs.iter().map(|z| [z.re, z.im]))
}

/// A complex number as `[re, im]` (with the `serde` feature).
#[cfg(feature = "serde")]
pub fn serialize_complex<S: serde::Serializer>(z: &Complex, s: S) -> Result<S::Ok, S::Error> {
    serde::Serialize::serialize(&[z.re, z.im], s)
}

impl LinearModel {
    /// Index of a state by name.
    pub fn state_index(&self, name: &str) -> Option<usize> {
        self.states.iter().position(|s| s == name)
    }

    /// The model on a subset of its states and inputs (rows and columns picked by name).
    /// `None` if a name is not one of the model's.
    pub fn select(&self, name: &str, states: &[&str], inputs: &[&str]) -> Option<LinearModel> {
        let si: Vec<usize> = states
            .iter()
            .map(|s| self.state_index(s))
            .collect::<Option<_>>()?;
        let ui: Vec<usize> = inputs
            .iter()
            .map(|u| self.inputs.iter().position(|x| x == u))
            .collect::<Option<_>>()?;
        Some(LinearModel {
            name: name.to_string(),
            states: states.iter().map(|s| s.to_string()).collect(),
            state_units: si.iter().map(|&i| self.state_units[i].clone()).collect(),
            inputs: inputs.iter().map(|s| s.to_string()).collect(),
            input_units: ui.iter().map(|&i| self.input_units[i].clone()).collect(),
            a: DMatrix::from_fn(si.len(), si.len(), |r, c| self.a[(si[r], si[c])]),
            b: DMatrix::from_fn(si.len(), ui.len(), |r, c| self.b[(si[r], ui[c])]),
        })
    }

    /// [`LinearModel::select`] with inputs `(name, unit)`, a zero column of `B` for an
    /// input the model lacks (a control the aircraft does not have moves nothing); `None`
    /// where a state is missing.
    pub fn select_padded(
        &self,
        name: &str,
        states: &[&str],
        inputs: &[(&str, &str)],
    ) -> Option<LinearModel> {
        let mut model = self.select(name, states, &[])?;
        let rows: Vec<usize> = states
            .iter()
            .map(|s| self.state_index(s))
            .collect::<Option<_>>()?;
        model.b = DMatrix::from_fn(rows.len(), inputs.len(), |r, c| {
            self.inputs
                .iter()
                .position(|x| x == inputs[c].0)
                .map_or(0.0, |j| self.b[(rows[r], j)])
        });
        model.inputs = inputs.iter().map(|(n, _)| n.to_string()).collect();
        model.input_units = inputs
            .iter()
            .map(|(n, unit)| {
                self.inputs
                    .iter()
                    .position(|x| x == n)
                    .map_or(unit.to_string(), |j| self.input_units[j].clone())
            })
            .collect();
        Some(model)
    }

    /// The same model in scaled states `x' = T x` with `T = diag(scale)`:
    /// `A' = T A T^-1`, `B' = T B` (for `alpha = w / u0`, `beta = v / u0`).
    pub fn scaled(
        &self,
        name: &str,
        scale: &[f64],
        states: &[&str],
        units: &[&str],
    ) -> LinearModel {
        let n = self.states.len();
        LinearModel {
            name: name.to_string(),
            states: states.iter().map(|s| s.to_string()).collect(),
            state_units: units.iter().map(|s| s.to_string()).collect(),
            inputs: self.inputs.clone(),
            input_units: self.input_units.clone(),
            a: DMatrix::from_fn(n, n, |r, c| scale[r] * self.a[(r, c)] / scale[c]),
            b: DMatrix::from_fn(n, self.inputs.len(), |r, c| scale[r] * self.b[(r, c)]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> LinearModel {
        LinearModel {
            name: "m".into(),
            states: vec!["w".into(), "q".into()],
            state_units: vec!["m/s".into(), "rad/s".into()],
            inputs: vec!["elevator".into(), "throttle".into()],
            input_units: vec!["rad".into(), "1".into()],
            a: DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 3.0, 4.0]),
            b: DMatrix::from_row_slice(2, 2, &[5.0, 6.0, 7.0, 8.0]),
        }
    }

    #[test]
    fn scaling_a_state_is_a_similarity_transform() {
        // alpha = w / 2: T = diag(1/2, 1), A' = T A T^-1 = [[1, 1], [6, 4]] by hand,
        // B' = T B = [[2.5, 3], [7, 8]].
        let s = model().scaled("m_alpha", &[0.5, 1.0], &["alpha", "q"], &["rad", "rad/s"]);
        assert_eq!(s.a, DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 6.0, 4.0]));
        assert_eq!(s.b, DMatrix::from_row_slice(2, 2, &[2.5, 3.0, 7.0, 8.0]));
        assert_eq!(s.states, ["alpha", "q"]);
        assert_eq!(s.inputs, ["elevator", "throttle"]);
    }

    #[test]
    fn selecting_picks_rows_and_columns_by_name() {
        let m = model().select("q_only", &["q"], &["throttle"]).unwrap();
        assert_eq!(m.a, DMatrix::from_element(1, 1, 4.0));
        assert_eq!(m.b, DMatrix::from_element(1, 1, 8.0));
        assert_eq!(m.state_units, ["rad/s"]);
        assert!(model().select("x", &["theta"], &[]).is_none());
    }
}
