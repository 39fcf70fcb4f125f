//! PEER strong-motion records (.AT2 acceleration in g, .DT2 displacement in cm) as tower
//! displacement histories: read, converted to SI and, for accelerations, integrated twice.
//!
//! Both header layouts of line 4 are read: the old `NPTS= n, DT= dt SEC` and NGA-West2's
//! `n dt NPTS, DT`. Accelerations are integrated with the trapezoidal rule from rest and no
//! further baseline correction: the PEER-processed records shipped with the project are
//! already band-pass filtered and baseline corrected (data/PROVENANCE.md). This is the same
//! rule as `python/maglev_tools/records.py` with `baseline="none"`.

use crate::parameters::GRAVITY;
use std::fmt;

/// A uniformly sampled displacement history from t = 0 (m).
#[derive(Clone, Debug, PartialEq)]
pub struct DisplacementRecord {
    /// First header line after the database banner: event, station, component.
    pub title: String,
    /// Sampling interval (s).
    pub dt: f64,
    /// Displacements (m).
    pub values: Vec<f64>,
}

/// A record file that could not be read.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordError {
    /// 1-based line number, or 0 for the file as a whole.
    pub line: usize,
    /// What was expected.
    pub message: String,
}

impl fmt::Display for RecordError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}: {}", self.line, self.message)
    }
}

impl std::error::Error for RecordError {}

/// What a PEER file holds, from its line 3.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Quantity {
    AccelerationG,
    DisplacementCm,
}

/// Reads a PEER .AT2 or .DT2 text as a displacement history.
pub fn read_peer(text: &str) -> Result<DisplacementRecord, RecordError> {
    let lines: Vec<&str> = text.lines().collect();
    if lines.len() < 5 {
        return Err(RecordError { line: lines.len(), message: "expected 4 header lines and data".into() });
    }
    let kind = lines[2].to_ascii_uppercase();
    let quantity = if kind.contains("ACCELERATION") && kind.contains("UNITS OF G") {
        Quantity::AccelerationG
    } else if kind.contains("DISPLACEMENT") && kind.contains("CM") {
        Quantity::DisplacementCm
    } else {
        return Err(RecordError {
            line: 3,
            message: format!(
                "expected 'ACCELERATION ... UNITS OF G' or 'DISPLACEMENT ... CM', found {:?}",
                lines[2]
            ),
        });
    };
    let (count, dt) = header(lines[3])?;
    let mut values = Vec::with_capacity(count);
    for (i, line) in lines.iter().enumerate().skip(4) {
        for word in line.split_whitespace() {
            let v: f64 = word.parse().map_err(|_| RecordError {
                line: i + 1,
                message: format!("expected a number, found {word:?}"),
            })?;
            if values.len() < count {
                values.push(v);
            }
        }
    }
    if values.len() < count {
        return Err(RecordError {
            line: lines.len(),
            message: format!("header promises {count} values, the file has {}", values.len()),
        });
    }
    let values = match quantity {
        Quantity::DisplacementCm => values.iter().map(|d| d * 0.01).collect(),
        Quantity::AccelerationG => {
            integrate_twice(&values.iter().map(|a| a * GRAVITY).collect::<Vec<_>>(), dt)
        }
    };
    Ok(DisplacementRecord { title: lines[1].trim().to_string(), dt, values })
}

/// (number of points, interval) from either header layout of line 4.
fn header(line: &str) -> Result<(usize, f64), RecordError> {
    let bad = || RecordError {
        line: 4,
        message: format!("expected 'NPTS= n, DT= dt SEC' or 'n dt NPTS, DT', found {line:?}"),
    };
    let upper = line.to_ascii_uppercase();
    let (count, dt) = if let (Some(n), Some(d)) = (upper.find("NPTS="), upper.find("DT=")) {
        let number = |s: &str| {
            s.trim_start().split(|c: char| c == ',' || c.is_whitespace()).next().unwrap_or("").to_string()
        };
        (number(&upper[n + 5..]), number(&upper[d + 3..]))
    } else {
        let mut words = upper.split_whitespace();
        (words.next().unwrap_or("").to_string(), words.next().unwrap_or("").to_string())
    };
    let count: usize = count.parse().map_err(|_| bad())?;
    let dt: f64 = dt.parse().map_err(|_| bad())?;
    if count == 0 || !(dt.is_finite() && dt > 0.0) {
        return Err(bad());
    }
    Ok((count, dt))
}

/// Trapezoidal double integration from rest.
fn integrate_twice(acceleration: &[f64], dt: f64) -> Vec<f64> {
    let (mut v, mut d) = (0.0, 0.0);
    let mut out = Vec::with_capacity(acceleration.len());
    out.push(0.0);
    for w in acceleration.windows(2) {
        let v_next = v + 0.5 * (w[0] + w[1]) * dt;
        d += 0.5 * (v + v_next) * dt;
        v = v_next;
        out.push(d);
    }
    out
}

impl DisplacementRecord {
    /// Displacement at time t by linear interpolation; the first value before the record and
    /// the last after it (the ground at rest).
    pub fn at(&self, t: f64) -> f64 {
        let s = t / self.dt;
        if s.is_nan() || s <= 0.0 {
            return self.values[0];
        }
        let i = s.floor() as usize;
        if i + 1 >= self.values.len() {
            return *self.values.last().unwrap();
        }
        let f = s - i as f64;
        self.values[i] + f * (self.values[i + 1] - self.values[i])
    }

    /// Time derivative of `at` (m/s): the slope of the segment containing t.
    pub fn rate(&self, t: f64) -> f64 {
        let s = t / self.dt;
        if s.is_nan() || s < 0.0 {
            return 0.0;
        }
        let i = s.floor() as usize;
        if i + 1 >= self.values.len() {
            return 0.0;
        }
        (self.values[i + 1] - self.values[i]) / self.dt
    }
}
