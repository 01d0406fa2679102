//! The seed's decoupled small-disturbance models (theory.md, "Longitudinal" and
//! "Lateral-directional"), assembled from the derivative ledger, and their comparison
//! with the matching block of the full model's Jacobian.

use nalgebra::DMatrix;

use super::ledger::DimensionalDerivatives;
use crate::lti::LinearModel;
use crate::trim::{Condition, TrimPoint};

/// The four models of theory.md.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct SmallDisturbanceModels {
    /// `[u, w, q, theta]`, inputs `[elevator, throttle]`.
    pub longitudinal: LinearModel,
    /// `[u, alpha, q, theta]`, inputs `[elevator, throttle]`.
    pub longitudinal_alpha: LinearModel,
    /// `[v, p, r, phi]`, inputs `[aileron, rudder]`.
    pub lateral: LinearModel,
    /// `[beta, p, r, phi]`, inputs `[aileron, rudder]`.
    pub lateral_beta: LinearModel,
}

fn model(
    name: &str,
    states: [&str; 4],
    units: [&str; 4],
    inputs: [&str; 2],
    input_units: [&str; 2],
    a: [[f64; 4]; 4],
    b: [[f64; 2]; 4],
) -> LinearModel {
    LinearModel {
        name: name.into(),
        states: states.iter().map(|s| s.to_string()).collect(),
        state_units: units.iter().map(|s| s.to_string()).collect(),
        inputs: inputs.iter().map(|s| s.to_string()).collect(),
        input_units: input_units.iter().map(|s| s.to_string()).collect(),
        a: DMatrix::from_fn(4, 4, |r, c| a[r][c]),
        b: DMatrix::from_fn(4, 2, |r, c| b[r][c]),
    }
}

const LONGITUDINAL_INPUTS: [&str; 2] = ["elevator", "throttle"];
const LONGITUDINAL_INPUT_UNITS: [&str; 2] = ["rad", "1"];
const LATERAL_INPUTS: [&str; 2] = ["aileron", "rudder"];
const LATERAL_INPUT_UNITS: [&str; 2] = ["rad", "rad"];

impl SmallDisturbanceModels {
    /// The four models from the ledger, by the formulas of theory.md.
    pub fn assemble(d: &DimensionalDerivatives) -> Self {
        let r = &d.reference;
        let (u0, g) = (r.u0, r.g);
        let (st, ct) = r.theta0.sin_cos();

        // Longitudinal, x = [u, w, q, theta], k = 1 / (1 - Z_w').
        let k = 1.0 / (1.0 - d.z_wdot);
        let mw_dot = d.m_wdot;
        let longitudinal = model(
            "longitudinal",
            ["u", "w", "q", "theta"],
            ["m/s", "m/s", "rad/s", "rad"],
            LONGITUDINAL_INPUTS,
            LONGITUDINAL_INPUT_UNITS,
            [
                [d.x_u, d.x_w, 0.0, -g * ct],
                [k * d.z_u, k * d.z_w, k * (d.z_q + u0), -k * g * st],
                [
                    d.m_u + mw_dot * k * d.z_u,
                    d.m_w + mw_dot * k * d.z_w,
                    d.m_q + mw_dot * k * (d.z_q + u0),
                    -mw_dot * k * g * st,
                ],
                [0.0, 0.0, 1.0, 0.0],
            ],
            [
                [d.x_de, d.x_dt],
                [k * d.z_de, k * d.z_dt],
                [d.m_de + mw_dot * k * d.z_de, d.m_dt + mw_dot * k * d.z_dt],
                [0.0, 0.0],
            ],
        );

        // Longitudinal with alpha: ()_alpha = u0 ()_w, c = 1 / (u0 - Z_alpha').
        let (x_a, z_a, z_ad, m_a, m_ad) = (
            u0 * d.x_w,
            u0 * d.z_w,
            u0 * d.z_wdot,
            u0 * d.m_w,
            u0 * d.m_wdot,
        );
        let c = 1.0 / (u0 - z_ad);
        let longitudinal_alpha = model(
            "longitudinal_alpha",
            ["u", "alpha", "q", "theta"],
            ["m/s", "rad", "rad/s", "rad"],
            LONGITUDINAL_INPUTS,
            LONGITUDINAL_INPUT_UNITS,
            [
                [d.x_u, x_a, 0.0, -g * ct],
                [c * d.z_u, c * z_a, c * (d.z_q + u0), -c * g * st],
                [
                    d.m_u + m_ad * c * d.z_u,
                    m_a + m_ad * c * z_a,
                    d.m_q + m_ad * c * (d.z_q + u0),
                    -m_ad * c * g * st,
                ],
                [0.0, 0.0, 1.0, 0.0],
            ],
            [
                [d.x_de, d.x_dt],
                [c * d.z_de, c * d.z_dt],
                [d.m_de + m_ad * c * d.z_de, d.m_dt + m_ad * c * d.z_dt],
                [0.0, 0.0],
            ],
        );

        // Lateral-directional with primed derivatives, x = [v, p, r, phi].
        let lp = |l, n| d.primed_l(l, n);
        let np = |l, n| d.primed_n(l, n);
        let tan_theta = st / ct;
        let lateral = model(
            "lateral",
            ["v", "p", "r", "phi"],
            ["m/s", "rad/s", "rad/s", "rad"],
            LATERAL_INPUTS,
            LATERAL_INPUT_UNITS,
            [
                [d.y_v, d.y_p, d.y_r - u0, g * ct],
                [lp(d.l_v, d.n_v), lp(d.l_p, d.n_p), lp(d.l_r, d.n_r), 0.0],
                [np(d.l_v, d.n_v), np(d.l_p, d.n_p), np(d.l_r, d.n_r), 0.0],
                [0.0, 1.0, tan_theta, 0.0],
            ],
            [
                [d.y_da, d.y_dr],
                [lp(d.l_da, d.n_da), lp(d.l_dr, d.n_dr)],
                [np(d.l_da, d.n_da), np(d.l_dr, d.n_dr)],
                [0.0, 0.0],
            ],
        );

        // With sideslip, ()_beta = u0 ()_v.
        let lateral_beta = model(
            "lateral_beta",
            ["beta", "p", "r", "phi"],
            ["rad", "rad/s", "rad/s", "rad"],
            LATERAL_INPUTS,
            LATERAL_INPUT_UNITS,
            [
                [d.y_v, d.y_p / u0, -(1.0 - d.y_r / u0), g * ct / u0],
                [
                    u0 * lp(d.l_v, d.n_v),
                    lp(d.l_p, d.n_p),
                    lp(d.l_r, d.n_r),
                    0.0,
                ],
                [
                    u0 * np(d.l_v, d.n_v),
                    np(d.l_p, d.n_p),
                    np(d.l_r, d.n_r),
                    0.0,
                ],
                [0.0, 1.0, tan_theta, 0.0],
            ],
            [
                [d.y_da / u0, d.y_dr / u0],
                [lp(d.l_da, d.n_da), lp(d.l_dr, d.n_dr)],
                [np(d.l_da, d.n_da), np(d.l_dr, d.n_dr)],
                [0.0, 0.0],
            ],
        );
        Self {
            longitudinal,
            longitudinal_alpha,
            lateral,
            lateral_beta,
        }
    }

    /// The four models, in the order the output lists them.
    pub fn all(&self) -> [&LinearModel; 4] {
        [
            &self.longitudinal,
            &self.longitudinal_alpha,
            &self.lateral,
            &self.lateral_beta,
        ]
    }
}

/// One entry where the seed's model and the full model differ.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct Difference {
    /// `A` or `B`.
    pub matrix: &'static str,
    /// Row (state) name.
    pub row: String,
    /// Column (state or input) name.
    pub column: String,
    /// The seed's value.
    pub seed: f64,
    /// The full model's value.
    pub full: f64,
    /// Why they differ.
    pub reason: String,
}

/// A small-disturbance model against the full model's matching block.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Comparison {
    /// The model's name.
    pub model: String,
    /// The full model's block in the same states (transformed where needed).
    pub full_block: LinearModel,
    /// Largest `|seed - full|` over A and B.
    pub largest_difference: f64,
    /// Largest difference relative to the largest entry of that row.
    pub largest_relative_difference: f64,
    /// Entries that differ by more than `1e-9` relative to their row.
    pub differences: Vec<Difference>,
}

/// Entries agree when they differ by less than this, relative to their row's scale.
const AGREEMENT: f64 = 1e-9;

/// Each seed model against the full stability-axis model's block in the same states.
pub fn compare(
    models: &SmallDisturbanceModels,
    full: &LinearModel,
    d: &DimensionalDerivatives,
    point: &TrimPoint,
    engine_lag: bool,
) -> Vec<Comparison> {
    let u0 = d.reference.u0;
    // The full model has every rigid-body state; a control the aircraft lacks is a zero
    // column, as in the seed's models.
    let block = |name, states: &[&str], inputs: &[(&str, &str)]| {
        full.select_padded(name, states, inputs)
            .expect("the full model has the rigid-body states")
    };
    let longitudinal = block(
        "longitudinal",
        &["u", "w", "q", "theta"],
        &[("elevator", "rad"), ("throttle", "1")],
    );
    let lateral = block(
        "lateral",
        &["v", "p", "r", "phi"],
        &[("aileron", "rad"), ("rudder", "rad")],
    );
    let blocks = [
        longitudinal.clone(),
        longitudinal.scaled(
            "longitudinal_alpha",
            &[1.0, 1.0 / u0, 1.0, 1.0],
            &["u", "alpha", "q", "theta"],
            &["m/s", "rad", "rad/s", "rad"],
        ),
        lateral.clone(),
        lateral.scaled(
            "lateral_beta",
            &[1.0 / u0, 1.0, 1.0, 1.0],
            &["beta", "p", "r", "phi"],
            &["rad", "rad/s", "rad/s", "rad"],
        ),
    ];
    models
        .all()
        .into_iter()
        .zip(blocks)
        .map(|(seed, block)| compare_one(seed, block, d, point, engine_lag))
        .collect()
}

fn compare_one(
    seed: &LinearModel,
    full: LinearModel,
    d: &DimensionalDerivatives,
    point: &TrimPoint,
    engine_lag: bool,
) -> Comparison {
    let mut differences = Vec::new();
    let mut largest = 0.0f64;
    let mut largest_relative = 0.0f64;
    for (matrix, s, f, columns) in [
        ("A", &seed.a, &full.a, &seed.states),
        ("B", &seed.b, &full.b, &seed.inputs),
    ] {
        for r in 0..s.nrows() {
            // Scale of the row: its largest entry in either model, A and B together.
            let scale = (0..seed.a.ncols())
                .map(|c| seed.a[(r, c)].abs().max(full.a[(r, c)].abs()))
                .chain((0..seed.b.ncols()).map(|c| seed.b[(r, c)].abs().max(full.b[(r, c)].abs())))
                .fold(0.0f64, f64::max)
                .max(f64::MIN_POSITIVE);
            for c in 0..s.ncols() {
                let diff = (s[(r, c)] - f[(r, c)]).abs();
                largest = largest.max(diff);
                largest_relative = largest_relative.max(diff / scale);
                if diff > AGREEMENT * scale {
                    differences.push(Difference {
                        matrix,
                        row: seed.states[r].clone(),
                        column: columns[c].clone(),
                        seed: s[(r, c)],
                        full: f[(r, c)],
                        reason: reason(&seed.states[r], &columns[c], d, point, engine_lag),
                    });
                }
            }
        }
    }
    Comparison {
        model: seed.name.clone(),
        full_block: full,
        largest_difference: largest,
        largest_relative_difference: largest_relative,
        differences,
    }
}

/// Why an entry of the seed's model differs from the full model's.
fn reason(
    row: &str,
    column: &str,
    d: &DimensionalDerivatives,
    point: &TrimPoint,
    engine_lag: bool,
) -> String {
    if column == "throttle" && engine_lag {
        return "the full model's throttle acts through the engine's power state (a lag the seed \
                leaves out), so its direct effect is zero there; the seed's is the quasi-steady \
                thrust response"
            .into();
    }
    let condition = point.spec.condition;
    if !matches!(condition, Condition::WingsLevel { .. }) {
        return format!(
            "the trim is a steady {} with body rates p0 = {:.3e}, q0 = {:.3e}, r0 = {:.3e} rad/s \
             and phi0 = {:.3e} rad: the seed's reference is wings-level flight with none, so the \
             full model's entry carries the inertial and gravity coupling of the steady motion",
            condition.kind().replace('_', "-"),
            point.state.p,
            point.state.q,
            point.state.r,
            point.state.phi
        );
    }
    if point.outputs.beta.abs() > 1e-9 {
        return format!(
            "the trim has sideslip beta0 = {:.3e} rad, which the seed's reference does not",
            point.outputs.beta
        );
    }
    match (row, column) {
        ("u", "q") => format!("X_q = {:.4e} m/s/rad, which the seed neglects", d.x_q),
        ("u", _) if d.x_wdot != 0.0 => format!(
            "X_w' = {:.4e}, which the seed neglects, couples u' to w'",
            d.x_wdot
        ),
        _ => {
            "a derivative the seed does not keep (the full model differentiates every term)".into()
        }
    }
}
