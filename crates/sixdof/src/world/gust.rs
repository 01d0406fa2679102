//! Discrete gusts: the 1-cosine shape of MIL-F-8785C (3.7.4, "Discrete gust model").
//!
//! The standard writes the gust against the distance `x` flown into it, building up over
//! the gust length `d_m` to the magnitude `V_m`: `v = (V_m / 2)(1 - cos(pi x / d_m))`,
//! and the full bump returns to zero at `x = 2 d_m`. Here the bump is given in time: it
//! starts at `start` (s), lasts `duration = 2 d_m / V` (s) and peaks at its middle,
//!
//! ```text
//! v(t) = (A / 2) (1 - cos(2 pi (t - start) / duration))   start <= t <= start + duration
//! v(t) = 0                                                otherwise
//! ```
//!
//! A gust is a velocity of the air, like the wind: a component points where the air
//! goes, along one body axis (`u v w`, the standard's axes) or one north-east-down axis.
//! A gust of positive `w` is air moving towards the aircraft's belly from above, lowering
//! its angle of attack; an up-gust has a negative `w`.

use std::fmt;

/// The axis a gust's air moves along.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GustAxis {
    /// Body `x` (forward), the `u` gust.
    BodyX,
    /// Body `y` (right wing), the `v` gust.
    BodyY,
    /// Body `z` (down through the belly), the `w` gust.
    BodyZ,
    /// True north.
    North,
    /// East.
    East,
    /// Down.
    Down,
}

impl GustAxis {
    /// Whether the axis is fixed to the aircraft.
    pub fn is_body(self) -> bool {
        matches!(self, GustAxis::BodyX | GustAxis::BodyY | GustAxis::BodyZ)
    }

    /// The component along its frame's axes: 0, 1 or 2.
    pub fn index(self) -> usize {
        match self {
            GustAxis::BodyX | GustAxis::North => 0,
            GustAxis::BodyY | GustAxis::East => 1,
            GustAxis::BodyZ | GustAxis::Down => 2,
        }
    }

    /// The name the command line and the output use: `u v w` or `north east down`.
    pub fn name(self) -> &'static str {
        match self {
            GustAxis::BodyX => "u",
            GustAxis::BodyY => "v",
            GustAxis::BodyZ => "w",
            GustAxis::North => "north",
            GustAxis::East => "east",
            GustAxis::Down => "down",
        }
    }
}

/// One 1-cosine gust (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gust {
    axis: GustAxis,
    start: f64,
    duration: f64,
    amplitude: f64,
}

/// Why a gust cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GustError {
    /// The start time is not a finite number.
    #[error("the start time must be a finite number of seconds, got {0} s")]
    Start(f64),
    /// The duration is not positive and finite.
    #[error("the duration must be positive, got {0} s")]
    Duration(f64),
    /// The amplitude is not a finite number.
    #[error("the amplitude must be a finite speed, got {0} m/s")]
    Amplitude(f64),
}

impl Gust {
    /// A gust along `axis` starting at `start` (s), lasting `duration` (s, `2 d_m / V`),
    /// peaking at `amplitude` (m/s, `V_m`).
    pub fn new(
        axis: GustAxis,
        start: f64,
        duration: f64,
        amplitude: f64,
    ) -> Result<Self, GustError> {
        if !start.is_finite() {
            return Err(GustError::Start(start));
        }
        if !(duration > 0.0 && duration.is_finite()) {
            return Err(GustError::Duration(duration));
        }
        if !amplitude.is_finite() {
            return Err(GustError::Amplitude(amplitude));
        }
        Ok(Self {
            axis,
            start,
            duration,
            amplitude,
        })
    }

    /// The axis its air moves along.
    pub fn axis(&self) -> GustAxis {
        self.axis
    }

    /// Start time, s.
    pub fn start(&self) -> f64 {
        self.start
    }

    /// Duration, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Peak speed, m/s.
    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }

    /// The gust speed at time `t` (s), m/s, along its axis.
    pub fn speed(&self, t: f64) -> f64 {
        match self.phase(t) {
            Some(phase) => 0.5 * self.amplitude * (1.0 - phase.cos()),
            None => 0.0,
        }
    }

    /// `d speed / dt` at time `t` (s), m/s^2: `(pi A / duration) sin(phase)`.
    pub fn rate(&self, t: f64) -> f64 {
        match self.phase(t) {
            Some(phase) => std::f64::consts::PI * self.amplitude / self.duration * phase.sin(),
            None => 0.0,
        }
    }

    /// `2 pi (t - start) / duration` inside the gust.
    fn phase(&self, t: f64) -> Option<f64> {
        let elapsed = t - self.start;
        (0.0..=self.duration)
            .contains(&elapsed)
            .then(|| 2.0 * std::f64::consts::PI * elapsed / self.duration)
    }

    /// The gust's velocity and its rate along its frame's axes at time `t` (s), in the
    /// frame `body` asks for (m/s, m/s^2): zero for a gust of the other frame.
    pub(crate) fn components(&self, t: f64, body: bool) -> ([f64; 3], [f64; 3]) {
        let (mut v, mut rate) = ([0.0; 3], [0.0; 3]);
        if self.axis.is_body() == body {
            v[self.axis.index()] = self.speed(t);
            rate[self.axis.index()] = self.rate(t);
        }
        (v, rate)
    }
}

impl fmt::Display for Gust {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let frame = if self.axis.is_body() {
            "body"
        } else {
            "north-east-down"
        };
        write!(
            f,
            "a 1-cosine gust of {:.2} m/s along {} ({} axes) from t = {:.3} s for {:.3} s",
            self.amplitude,
            self.axis.name(),
            frame,
            self.start,
            self.duration
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bump_rises_to_its_amplitude_at_its_middle_and_is_zero_outside() {
        let gust = Gust::new(GustAxis::BodyZ, 1.0, 2.0, 5.0).unwrap();
        assert_eq!(gust.speed(0.999), 0.0);
        assert_eq!(gust.speed(3.001), 0.0);
        assert!((gust.speed(2.0) - 5.0).abs() < 1e-15);
        // A quarter of the way: (5/2)(1 - cos(pi/2)) = 2.5.
        assert!((gust.speed(1.5) - 2.5).abs() < 1e-12);
        // MIL-F-8785C's form with d_m = duration / 2 = 1 s: (V_m/2)(1 - cos(pi t'/d_m)).
        let t = 1.3;
        let standard = 2.5 * (1.0 - (std::f64::consts::PI * t / 1.0).cos());
        assert!((gust.speed(1.0 + t) - standard).abs() < 1e-12);
    }

    #[test]
    fn the_rate_is_the_derivative_of_the_speed() {
        let gust = Gust::new(GustAxis::North, 0.5, 1.5, -3.0).unwrap();
        let h = 1e-6;
        for t in [0.6, 0.9, 1.25, 1.7, 1.99] {
            let numeric = (gust.speed(t + h) - gust.speed(t - h)) / (2.0 * h);
            assert!((numeric - gust.rate(t)).abs() < 1e-6, "{t}");
        }
    }

    #[test]
    fn bad_gusts_are_refused() {
        assert_eq!(
            Gust::new(GustAxis::BodyX, 0.0, 0.0, 1.0),
            Err(GustError::Duration(0.0))
        );
        assert!(Gust::new(GustAxis::BodyX, f64::NAN, 1.0, 1.0).is_err());
        assert!(Gust::new(GustAxis::BodyX, 0.0, 1.0, f64::INFINITY).is_err());
    }
}
