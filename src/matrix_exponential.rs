//! exp(M) of a small square matrix by scaling and squaring of its Taylor series: the exact step
//! of linear oscillators (the beam's modes over an internal step, the forecast's natural modes
//! over a knot).

/// How the scaling measures the matrix it brings below 1/4.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Norm {
    /// The largest |m_ij|.
    LargestEntry,
    /// The largest row sum of |m_ij| (the infinity norm).
    LargestRowSum,
}

/// exp(M) of an N x N matrix: M scaled by 2^-s until its `norm` is at most 1/4, the Taylor
/// series to `terms` terms (at 1/4, 16 terms are far below rounding), then s squarings.
pub(crate) fn exponential<const N: usize>(m: [[f64; N]; N], norm: Norm, terms: usize) -> [[f64; N]; N] {
    let size = match norm {
        Norm::LargestEntry => m.iter().flatten().fold(0.0f64, |s, x| s.max(x.abs())),
        Norm::LargestRowSum => {
            m.iter().map(|row| row.iter().map(|x| x.abs()).sum::<f64>()).fold(0.0, f64::max)
        }
    };
    let mut squarings = 0;
    let mut scale = 1.0;
    while size * scale > 0.25 {
        scale *= 0.5;
        squarings += 1;
    }
    let a = m.map(|row| row.map(|x| x * scale));
    let mut term = [[0.0; N]; N];
    for (i, row) in term.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    let mut sum = term;
    for k in 1..=terms {
        term = product(&term, &a).map(|row| row.map(|x| x / k as f64));
        for (sum_row, term_row) in sum.iter_mut().zip(&term) {
            for (s, t) in sum_row.iter_mut().zip(term_row) {
                *s += t;
            }
        }
    }
    for _ in 0..squarings {
        sum = product(&sum, &sum);
    }
    sum
}

/// The matrix product x y.
fn product<const N: usize>(x: &[[f64; N]; N], y: &[[f64; N]; N]) -> [[f64; N]; N] {
    let mut z = [[0.0; N]; N];
    for (i, row) in z.iter_mut().enumerate() {
        for (j, z_ij) in row.iter_mut().enumerate() {
            *z_ij = (0..N).map(|k| x[i][k] * y[k][j]).sum();
        }
    }
    z
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exponential_of_a_rotation_generator_is_the_rotation() {
        let angle = 2.5f64;
        for norm in [Norm::LargestEntry, Norm::LargestRowSum] {
            let e = exponential([[0.0, angle], [-angle, 0.0]], norm, 20);
            let (c, s) = (libm::cos(angle), libm::sin(angle));
            let expected = [[c, s], [-s, c]];
            for (row, want) in e.iter().zip(&expected) {
                for (x, y) in row.iter().zip(want) {
                    assert!((x - y).abs() < 1e-14, "{e:?}");
                }
            }
        }
    }

    #[test]
    fn the_exponential_of_a_nilpotent_matrix_ends_its_series() {
        // exp of a strictly upper triangular 3 x 3 matrix: I + A + A^2 / 2.
        let e = exponential([[0.0, 1.0, 2.0], [0.0, 0.0, 3.0], [0.0, 0.0, 0.0]], Norm::LargestRowSum, 20);
        let expected = [[1.0, 1.0, 3.5], [0.0, 1.0, 3.0], [0.0, 0.0, 1.0]];
        for (row, want) in e.iter().zip(&expected) {
            for (x, y) in row.iter().zip(want) {
                assert!((x - y).abs() < 1e-13, "{e:?}");
            }
        }
    }
}
