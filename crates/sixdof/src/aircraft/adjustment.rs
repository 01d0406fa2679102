//! Changes a study makes to an aircraft's loads: the CG displaced from where the data put
//! it, and factors on the aerodynamic coefficients. A Monte Carlo run disperses them; the
//! identity (the default) leaves the model as it is.

use crate::frames::{cross, Vec3};
use crate::scalar::Scalar;

use super::Loads;

/// The body-axis aerodynamic coefficients the factors of [`LoadAdjustment`] apply to, in
/// their order.
pub const COEFFICIENTS: [&str; 6] = ["CX", "CY", "CZ", "Cl", "Cm", "Cn"];

/// A displaced CG and factors on the aerodynamic coefficients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadAdjustment {
    /// The CG's displacement `d` from the CG of the data, body axes (x forward, z down),
    /// m. The forces stay; their moments move to the new CG: `M' = M - d x F` (Etkin &
    /// Reid, section 4.2). The mass and inertias are the aircraft's own.
    pub cg_offset: Vec3<f64>,
    /// Factors on the body-axis aerodynamic coefficients `CX CY CZ Cl Cm Cn`
    /// ([`COEFFICIENTS`]): `X' = k_CX X` and so on, the `alpha'` parts with them. For a
    /// model whose engine is a part of its aerodynamic graph (a DAVE-ML vehicle) they
    /// apply to the thrust too.
    pub coefficient_factors: [f64; 6],
}

impl Default for LoadAdjustment {
    /// The identity: the data's CG, the model's coefficients.
    fn default() -> Self {
        Self {
            cg_offset: [0.0; 3],
            coefficient_factors: [1.0; 6],
        }
    }
}

impl LoadAdjustment {
    /// Whether it changes nothing.
    pub fn is_identity(&self) -> bool {
        *self == Self::default()
    }

    /// Aerodynamic loads with the coefficient factors applied.
    pub(super) fn aerodynamic<T: Scalar>(&self, loads: Loads<T>) -> Loads<T> {
        let k = &self.coefficient_factors;
        let force = |f: Vec3<T>| std::array::from_fn(|i| f[i] * k[i]);
        let moment = |m: Vec3<T>| std::array::from_fn(|i| m[i] * k[3 + i]);
        Loads {
            force: force(loads.force),
            moment: moment(loads.moment),
            force_per_alpha_dot: force(loads.force_per_alpha_dot),
            moment_per_alpha_dot: moment(loads.moment_per_alpha_dot),
        }
    }

    /// Loads about the displaced CG: `M' = M - d x F`, for the `alpha'` parts as well.
    pub(super) fn about_cg<T: Scalar>(&self, loads: Loads<T>) -> Loads<T> {
        let d: Vec3<T> = std::array::from_fn(|i| T::cst(self.cg_offset[i]));
        let moved = |m: Vec3<T>, f: &Vec3<T>| {
            let dxf = cross(&d, f);
            std::array::from_fn(|i| m[i] - dxf[i])
        };
        Loads {
            moment: moved(loads.moment, &loads.force),
            moment_per_alpha_dot: moved(loads.moment_per_alpha_dot, &loads.force_per_alpha_dot),
            ..loads
        }
    }
}
