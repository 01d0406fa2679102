//! The scalar type the physics is written in.
//!
//! Every function on the right-hand side `x' = f(x, u)` is generic over [`Scalar`]:
//! simulation runs it with `f64`, trim and linearization with the dual numbers of
//! `num_dual` (`DualSVec64<N>`), which carry exact first derivatives through the same
//! code. `Copy` is required on top of `DualNum` so the equations read as they do on
//! paper; the statically sized dual numbers are `Copy`.

use num_dual::DualNum;

/// A real number, or a dual number over `f64` that carries derivatives along.
pub trait Scalar: DualNum<Primitive = f64> + Copy + 'static {
    /// The value without its derivative part.
    fn value(&self) -> f64 {
        self.re()
    }
    /// A constant (zero derivative part).
    fn cst(x: f64) -> Self {
        Self::from(x)
    }
}

impl<T: DualNum<Primitive = f64> + Copy + 'static> Scalar for T {}
