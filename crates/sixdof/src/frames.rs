//! Rotations between the frames of theory.md: NED (inertial), body, stability and wind
//! axes; Euler angles 3-2-1 and the unit quaternion.
//!
//! A direction cosine matrix `C_bn` takes NED components to body components:
//! `v_body = C_bn v_ned`. Vectors are `[T; 3]`; matrices are row-major `[[T; 3]; 3]`.

use crate::scalar::Scalar;

/// A 3-vector of components in one frame.
pub type Vec3<T> = [T; 3];
/// A 3x3 matrix, row-major.
pub type Mat3<T> = [[T; 3]; 3];

/// `C_bn` from the Euler angles 3-2-1 (yaw psi, then pitch theta, then roll phi), rad.
///
/// Stevens & Lewis (2003), eq. 1.3-20.
pub fn euler_to_dcm<T: Scalar>(phi: T, theta: T, psi: T) -> Mat3<T> {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    [
        [ct * cp, ct * sp, -st],
        [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct],
        [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct],
    ]
}

/// Euler angles `(phi, theta, psi)` of a `C_bn`, rad; theta in [-pi/2, pi/2],
/// phi and psi in (-pi, pi].
pub fn dcm_to_euler<T: Scalar>(c: &Mat3<T>) -> (T, T, T) {
    let sin_theta = -c[0][2];
    // Keep asin inside its domain when rounding pushes |C13| past 1 (vertical flight).
    let sin_theta = if sin_theta > T::one() {
        T::one()
    } else if sin_theta < -T::one() {
        -T::one()
    } else {
        sin_theta
    };
    (
        c[1][2].atan2(c[2][2]),
        sin_theta.asin(),
        c[0][1].atan2(c[0][0]),
    )
}

/// `m v`.
pub fn mul<T: Scalar>(m: &Mat3<T>, v: &Vec3<T>) -> Vec3<T> {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}

/// `m^T v` (for a rotation, the inverse rotation).
pub fn mul_transpose<T: Scalar>(m: &Mat3<T>, v: &Vec3<T>) -> Vec3<T> {
    [
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    ]
}

/// The matrix product `a b`.
pub fn matmul<T: Scalar>(a: &Mat3<T>, b: &Mat3<T>) -> Mat3<T> {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j])
    })
}

/// The transpose of `m` (for a rotation, its inverse).
pub fn transpose<T: Scalar>(m: &Mat3<T>) -> Mat3<T> {
    std::array::from_fn(|i| std::array::from_fn(|j| m[j][i]))
}

/// The cross product `a x b`.
pub fn cross<T: Scalar>(a: &Vec3<T>, b: &Vec3<T>) -> Vec3<T> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// A unit quaternion `[q0, q1, q2, q3]` (scalar first) for the rotation from NED to
/// body axes. Singularity-free, so simulation propagates it through vertical flight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quaternion<T> {
    /// Components, scalar first.
    pub q: [T; 4],
}

impl<T: Scalar> Quaternion<T> {
    /// From Euler angles 3-2-1, rad (Stevens & Lewis, eq. 1.8-8).
    pub fn from_euler(phi: T, theta: T, psi: T) -> Self {
        let (sf, cf) = (phi * 0.5).sin_cos();
        let (st, ct) = (theta * 0.5).sin_cos();
        let (sp, cp) = (psi * 0.5).sin_cos();
        Self {
            q: [
                cf * ct * cp + sf * st * sp,
                sf * ct * cp - cf * st * sp,
                cf * st * cp + sf * ct * sp,
                cf * ct * sp - sf * st * cp,
            ],
        }
    }

    /// `C_bn` of this rotation (Stevens & Lewis, eq. 1.8-9); exact for a unit quaternion.
    pub fn dcm(&self) -> Mat3<T> {
        let [q0, q1, q2, q3] = self.q;
        let two = T::cst(2.0);
        [
            [
                q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3,
                two * (q1 * q2 + q0 * q3),
                two * (q1 * q3 - q0 * q2),
            ],
            [
                two * (q1 * q2 - q0 * q3),
                q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3,
                two * (q2 * q3 + q0 * q1),
            ],
            [
                two * (q1 * q3 + q0 * q2),
                two * (q2 * q3 - q0 * q1),
                q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3,
            ],
        ]
    }

    /// Euler angles `(phi, theta, psi)`, rad.
    pub fn to_euler(&self) -> (T, T, T) {
        dcm_to_euler(&self.dcm())
    }

    /// `q' = (1/2) Omega(p, q, r) q` for body rates in rad/s (Stevens & Lewis, eq. 1.8-15).
    pub fn derivative(&self, omega: &Vec3<T>) -> [T; 4] {
        let [q0, q1, q2, q3] = self.q;
        let [p, q, r] = *omega;
        [
            (-p * q1 - q * q2 - r * q3) * 0.5,
            (p * q0 + r * q2 - q * q3) * 0.5,
            (q * q0 - r * q1 + p * q3) * 0.5,
            (r * q0 + q * q1 - p * q2) * 0.5,
        ]
    }

    /// The same rotation scaled back to unit length.
    pub fn normalized(&self) -> Self {
        let n = self.q.iter().fold(T::zero(), |s, &c| s + c * c).sqrt();
        Self {
            q: self.q.map(|c| c / n),
        }
    }
}

/// Airspeed V (m/s), angle of attack alpha = atan2(w, u) and sideslip beta = asin(v / V)
/// (rad) from the body-axis velocity (theory.md, "Frames and variables"; no wind).
///
/// Where the angles have no direction to measure they are defined: at rest
/// (`u = v = w = 0`) `V = alpha = beta = 0`; with no velocity in the plane of symmetry
/// (`u = w = 0`, `v != 0`) `alpha = 0` and `beta = +-pi/2`. There the angles are
/// constants, their derivative parts zero (neither has a derivative at those points), so
/// no dual number carries a NaN. Tiny and huge velocities are scaled by a power of two
/// before they are squared, so `V = 1e-300` m/s gives its angles, not `0/0`; in between
/// the result is the plain formula's, bit for bit.
pub fn air_angles<T: Scalar>(u: T, v: T, w: T) -> (T, T, T) {
    let largest = |xs: &[T]| xs.iter().fold(0.0f64, |m, x| m.max(x.re().abs()));
    let all = largest(&[u, v, w]);
    if all == 0.0 {
        return (T::zero(), T::zero(), T::zero());
    }
    let (up, back) = exact_rescale(all);
    let (us, vs, ws) = (u * up, v * up, w * up);
    let norm = (us * us + vs * vs + ws * ws).sqrt();
    let airspeed = norm * back;
    let in_plane = largest(&[u, w]);
    if in_plane == 0.0 {
        let side = T::cst(std::f64::consts::FRAC_PI_2.copysign(v.re()));
        return (airspeed, T::zero(), side);
    }
    let (up_xz, _) = exact_rescale(in_plane);
    let alpha = (w * up_xz).atan2(u * up_xz);
    (airspeed, alpha, (vs / norm).asin())
}

/// `(2^k, 2^-k)`, exact factors that bring a magnitude `m > 0` into `[2^-500, 2^500]`
/// (`(1, 1)` where it is there already), so that squares of the scaled components
/// neither underflow to zero nor overflow.
fn exact_rescale(m: f64) -> (f64, f64) {
    let big = 2f64.powi(600);
    let small = 2f64.powi(-600);
    if m < 2f64.powi(-500) {
        (big, small)
    } else if m > 2f64.powi(500) {
        (small, big)
    } else {
        (1.0, 1.0)
    }
}

/// Body components from stability-axis components: stability axes are body axes rotated
/// about y by alpha, so `x_b = cos(a) x_s - sin(a) z_s`, `z_b = sin(a) x_s + cos(a) z_s`.
pub fn stability_to_body<T: Scalar>(alpha: T, v: &Vec3<T>) -> Vec3<T> {
    stability_to_body_sin_cos(alpha.sin_cos(), v)
}

/// [`stability_to_body`] from `(sin(alpha), cos(alpha))`, for rotating several vectors
/// by one alpha.
pub fn stability_to_body_sin_cos<T: Scalar>((sa, ca): (T, T), v: &Vec3<T>) -> Vec3<T> {
    [ca * v[0] - sa * v[2], v[1], sa * v[0] + ca * v[2]]
}

/// `C_bs`, the matrix of [`stability_to_body`]: `v_b = C_bs v_s`.
pub fn stability_to_body_dcm<T: Scalar>(alpha: T) -> Mat3<T> {
    let (sa, ca) = alpha.sin_cos();
    let z = T::zero();
    [[ca, z, -sa], [z, T::one(), z], [sa, z, ca]]
}

/// Stability-axis components from body components (the inverse of [`stability_to_body`]).
pub fn body_to_stability<T: Scalar>(alpha: T, v: &Vec3<T>) -> Vec3<T> {
    let (sa, ca) = alpha.sin_cos();
    [ca * v[0] + sa * v[2], v[1], -sa * v[0] + ca * v[2]]
}

/// `C_wb`, body to wind axes: wind x along the velocity. `C_wb = R_z(beta) R_y(-alpha)`
/// in the sense of Stevens & Lewis eq. 2.3-2: `x_w = C_wb [u, v, w] / V = [1, 0, 0]`.
pub fn body_to_wind_dcm<T: Scalar>(alpha: T, beta: T) -> Mat3<T> {
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    [
        [ca * cb, sb, sa * cb],
        [-ca * sb, cb, -sa * sb],
        [-sa, T::zero(), ca],
    ]
}

/// Body components from wind-axis components.
pub fn wind_to_body<T: Scalar>(alpha: T, beta: T, v: &Vec3<T>) -> Vec3<T> {
    mul_transpose(&body_to_wind_dcm(alpha, beta), v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn euler_dcm_of_a_pure_yaw_points_north_axis_east() {
        // Yaw 90 deg: the body x axis points east, so the NED east unit vector is body x.
        let c = euler_to_dcm(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        let east_in_body = mul(&c, &[0.0, 1.0, 0.0]);
        assert_relative_eq!(east_in_body[0], 1.0, epsilon = 1e-15);
        assert_relative_eq!(east_in_body[1], 0.0, epsilon = 1e-15);
    }

    #[test]
    fn pitch_up_puts_gravity_on_negative_body_x() {
        // theta > 0 (nose up): gravity has component -g sin(theta) along body x.
        let c = euler_to_dcm(0.0, 0.3, 0.0);
        let g_body = mul(&c, &[0.0, 0.0, 9.8]);
        assert_relative_eq!(g_body[0], -9.8 * 0.3f64.sin(), epsilon = 1e-14);
        assert_relative_eq!(g_body[2], 9.8 * 0.3f64.cos(), epsilon = 1e-14);
    }

    #[test]
    fn wind_axes_x_is_along_the_velocity() {
        let (u, v, w) = (80.0, -7.0, 12.0);
        let (airspeed, alpha, beta) = air_angles(u, v, w);
        let xw = mul(&body_to_wind_dcm(alpha, beta), &[u, v, w]);
        assert_relative_eq!(xw[0], airspeed, epsilon = 1e-12);
        assert_relative_eq!(xw[1], 0.0, epsilon = 1e-12);
        assert_relative_eq!(xw[2], 0.0, epsilon = 1e-12);
        let xs = body_to_stability(alpha, &[u, v, w]);
        assert_relative_eq!(xs[2], 0.0, epsilon = 1e-12);
        assert_relative_eq!(xs[1], v, epsilon = 1e-12);
    }
}
