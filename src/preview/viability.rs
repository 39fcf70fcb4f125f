//! Viability kernel of a mass's vertical motion inside a moving gap band: the accelerations a
//! mass may take now so that some motion with a bounded peak acceleration keeps its gap in the
//! band over a preview horizon (issue 13, the predictive constraint layer).
//!
//! The mass is a double integrator, y'' = a, with a held constant over knots of length dt and
//! |a| <= A. The band is a tube lo_j <= y(t + j dt) <= hi_j at the knots j = 1..K, and at the
//! last knot the rate must also lie in [r_lo, r_hi] (stoppable beyond the horizon). The
//! kernel V_j, the states (y, v) at knot j from which the tube can be followed to its end, is
//! a convex polygon, computed backwards from V_K = {tube_K x rates}:
//!
//!   V_(j-1) = Phi^-1 (V_j (+) S) intersected with {lo_(j-1) <= y <= hi_(j-1)},
//!
//! where Phi(y, v) = (y + v dt, v) is the free flight over a knot and S the segment of the
//! control's reach {(a dt^2 / 2, a dt) : |a| <= A} (a Minkowski sum; S is symmetric). Each knot
//! adds at most two vertices, so one kernel costs O(K^2) and the admissible first moves, the a
//! that take the present state into V_1, are one interval found by clipping a line against
//! V_1. This is exact for the discretised problem: the interval is empty exactly when the
//! linear program "|a_j| <= A, tube at the knots" has no solution (tested against brute
//! force), and the smallest A with a non-empty interval is that program's optimum.

/// The least peak is found to this relative resolution (about 0.2 %).
const PEAK_RESOLUTION: f64 = 1.0 / 512.0;
/// The grid index of twice the floor, 512 ln 2: where a search without a hint starts.
const DOUBLED_FLOOR: u32 = 355;

/// The accelerations a mass can reach over a plan: starting from `now`, changing by at most
/// `jerk` per second, the first move taken `first` seconds from now. It bounds the moves of
/// each knot to now +- jerk (first + j dt), a relaxation of the jerk bound (the acceleration
/// may still jump between knots within it) that keeps a plan from counting on a braking it
/// cannot reach in time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reach {
    /// The acceleration now (m/s^2).
    pub now: f64,
    /// The largest rate of change of the acceleration (m/s^3).
    pub jerk: f64,
    /// When the first move is taken (s).
    pub first: f64,
}

/// Every move: no jerk bound.
pub const ANY_MOVE: Reach = Reach { now: 0.0, jerk: f64::INFINITY, first: 0.0 };

impl Reach {
    /// The moves of knot j (0 the first) within |a| <= peak: an empty interval when low > high.
    fn window(&self, j: usize, knot: f64, peak: f64) -> (f64, f64) {
        let change = self.jerk * (self.first + j as f64 * knot);
        if change.is_infinite() {
            return (-peak, peak);
        }
        ((self.now - change).max(-peak), (self.now + change).min(peak))
    }
}

/// A point (y, v) of the phase plane: height (m) and rate (m/s).
type Point = [f64; 2];

/// The band at one knot: lowest and highest admissible height of the mass (m).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Corridor {
    /// lo_j (m).
    pub lower: f64,
    /// hi_j (m).
    pub upper: f64,
}

/// The kernel's polygons, preallocated for a number of knots (no allocation per plan).
#[derive(Clone, Debug)]
pub struct ViabilityKernel {
    /// Knot length dt (s).
    knot: f64,
    polygon: Vec<Point>,
    scratch: Vec<Point>,
}

impl ViabilityKernel {
    /// Buffers for plans of up to `knots` knots of `knot` seconds.
    pub fn new(knot: f64, knots: usize) -> Self {
        let capacity = 8 + 4 * knots;
        ViabilityKernel { knot, polygon: Vec::with_capacity(capacity), scratch: Vec::with_capacity(capacity) }
    }

    /// Knot length dt (s).
    pub fn knot(&self) -> f64 {
        self.knot
    }

    /// The interval of accelerations a, |a| <= `peak`, within `reach`, that held over the first
    /// knot from `start` = (y, v) reach a state from which the `tube` (knots 1..K) can be
    /// followed with |a| <= `peak` within `reach` and the rate at the last knot ends in
    /// `terminal_rates`; None if there is none.
    pub fn first_moves(
        &mut self,
        start: Point,
        tube: &[Corridor],
        terminal_rates: (f64, f64),
        peak: f64,
        reach: Reach,
    ) -> Option<(f64, f64)> {
        let range = reach.window(0, self.knot, peak);
        if range.0 > range.1 {
            return None;
        }
        let last = tube.last()?;
        let dt = self.knot;
        self.polygon.clear();
        let (r_lo, r_hi) = terminal_rates;
        if last.lower > last.upper || r_lo > r_hi {
            return None;
        }
        self.polygon.extend_from_slice(&[
            [last.lower, r_lo],
            [last.upper, r_lo],
            [last.upper, r_hi],
            [last.lower, r_hi],
        ]);
        let direction = [0.5 * dt * dt, dt];
        for (j, corridor) in tube[..tube.len() - 1].iter().enumerate().rev() {
            // The move over the knot after knot j + 1 (move j + 1): a in [low, high], a segment
            // centred on c of half-width w; V - a d = (V - c d) (+) [-w d, w d].
            let (low, high) = reach.window(j + 1, dt, peak);
            if low > high {
                return None;
            }
            let (centre, half) = (0.5 * (low + high), 0.5 * (high - low));
            for p in self.polygon.iter_mut() {
                p[0] -= centre * direction[0];
                p[1] -= centre * direction[1];
            }
            minkowski_with_segment(
                &self.polygon,
                [half * direction[0], half * direction[1]],
                &mut self.scratch,
            );
            for p in self.scratch.iter_mut() {
                p[0] -= p[1] * dt;
            }
            clip(&self.scratch, |p| p[0] - corridor.lower, &mut self.polygon);
            clip(&self.polygon, |p| corridor.upper - p[0], &mut self.scratch);
            simplify(&self.scratch, &mut self.polygon);
            if self.polygon.is_empty() {
                return None;
            }
        }
        // The state at knot 1 under a: (y + v dt + a dt^2 / 2, v + a dt) = base + a direction.
        let base = [start[0] + start[1] * dt, start[1]];
        line_in_polygon(&self.polygon, base, direction, range)
    }

    /// Whether both extreme first moves within `reach` and +-`peak` are admissible, shown
    /// cheaply: each followed by a tracking of the tube's centre, saturated to the reach, that
    /// stays in the tube and ends within the rates. A sufficient condition only (false says
    /// nothing); when it holds, `first_moves` would return exactly those extremes, since the
    /// admissible moves form an interval.
    pub fn every_move_admissible(
        &self,
        start: Point,
        tube: &[Corridor],
        terminal_rates: (f64, f64),
        peak: f64,
        reach: Reach,
    ) -> bool {
        let dt = self.knot;
        // Tracking at a quarter of the knots' Nyquist rate, critically damped.
        let omega = 0.25 * std::f64::consts::PI / dt;
        let follows = |first: f64| {
            let (mut y, mut v) = (start[0], start[1]);
            let mut a = first;
            for (j, corridor) in tube.iter().enumerate() {
                (y, v) = (y + v * dt + 0.5 * a * dt * dt, v + a * dt);
                if y < corridor.lower || y > corridor.upper {
                    return false;
                }
                let centre = 0.5 * (corridor.lower + corridor.upper);
                let centre_rate = match tube.get(j + 1) {
                    Some(next) => (0.5 * (next.lower + next.upper) - centre) / dt,
                    None => 0.5 * (terminal_rates.0 + terminal_rates.1),
                };
                let (low, high) = reach.window(j + 1, dt, peak);
                a = (-omega * omega * (y - centre) - 2.0 * omega * (v - centre_rate)).max(low).min(high);
            }
            v >= terminal_rates.0 && v <= terminal_rates.1
        };
        let (low, high) = reach.window(0, dt, peak);
        low <= high && follows(low) && follows(high)
    }

    /// The smallest peak A in [`floor`, `ceiling`] on the grid A_i = floor e^(i / 512) (within
    /// a relative 2^-9 of the optimum) whose first moves within `reach` are not empty, with those
    /// moves; None if even `ceiling` has none. `hint` is where the search starts (the index
    /// found last time, for a plan like the last one) and gets the index found: the result does
    /// not depend on it, as feasibility grows with the peak and the grid is fixed.
    pub fn least_peak(
        &mut self,
        start: Point,
        tube: &[Corridor],
        terminal_rates: impl Fn(f64) -> (f64, f64),
        (floor, ceiling): (f64, f64),
        reach: Reach,
        hint: &mut Option<u32>,
    ) -> Option<(f64, (f64, f64))> {
        if self.every_move_admissible(start, tube, terminal_rates(floor), floor, reach) {
            *hint = Some(0);
            return Some((floor, reach.window(0, self.knot, floor)));
        }
        let last = libm::ceil(libm::log(ceiling / floor) / PEAK_RESOLUTION).max(0.0) as u32;
        let peak = |i: u32| if i >= last { ceiling } else { floor * libm::exp(i as f64 * PEAK_RESOLUTION) };
        let moves_at = |kernel: &mut Self, i: u32| {
            let a = peak(i);
            kernel.first_moves(start, tube, terminal_rates(a), a, reach)
        };
        if let Some(moves) = moves_at(self, 0) {
            *hint = Some(0);
            return Some((floor, moves));
        }
        // Index 0 fails. Gallop from the hint (without one, from a doubling of the floor: peaks
        // of a few times a_max are the usual case) to an index that fails and one that does not,
        // then bisect between them.
        let first = hint.unwrap_or(DOUBLED_FLOOR).clamp(1, last.max(1));
        let (mut low, mut high, mut best);
        match moves_at(self, first) {
            Some(moves) => {
                (low, high, best) = (0, first, moves);
                let mut stride = 1;
                while high - low > 1 {
                    let probe = high.saturating_sub(stride).max(low + 1);
                    match moves_at(self, probe) {
                        Some(moves) => (high, best) = (probe, moves),
                        None => {
                            low = probe;
                            break;
                        }
                    }
                    stride *= 2;
                }
            }
            None => {
                low = first;
                let mut stride = 1;
                loop {
                    if low >= last {
                        *hint = Some(last);
                        return None;
                    }
                    let probe = (low + stride).min(last);
                    if let Some(moves) = moves_at(self, probe) {
                        (high, best) = (probe, moves);
                        break;
                    }
                    low = probe;
                    stride *= 2;
                }
            }
        }
        while high - low > 1 {
            let middle = low + (high - low) / 2;
            match moves_at(self, middle) {
                Some(moves) => (high, best) = (middle, moves),
                None => low = middle,
            }
        }
        *hint = Some(high);
        Some((peak(high), best))
    }
}

/// cross(a, b) = a.y b.v - a.v b.y.
#[inline]
fn cross(a: Point, b: Point) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// The convex polygon `polygon` (counter-clockwise) plus the segment [-d, d], into `out`.
///
/// Walking the polygon, each vertex moves by +d where its edges face d and by -d where they
/// face away; a vertex where the facing changes appears with both, which inserts the
/// segment's two edges.
fn minkowski_with_segment(polygon: &[Point], d: Point, out: &mut Vec<Point>) {
    out.clear();
    let n = polygon.len();
    // The outer normal of a counter-clockwise edge e is (e.v, -e.y): it faces d if
    // e.v d.y - e.y d.v >= 0, i.e. cross(e, d) <= 0.
    let faces = |i: usize| {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        cross([b[0] - a[0], b[1] - a[1]], d) <= 0.0
    };
    let shift = |p: Point, s: f64| [p[0] + s * d[0], p[1] + s * d[1]];
    if n == 1 {
        out.extend_from_slice(&[shift(polygon[0], -1.0), shift(polygon[0], 1.0)]);
        return;
    }
    let mut incoming = faces(n - 1);
    for (i, &p) in polygon.iter().enumerate() {
        let outgoing = faces(i);
        match (incoming, outgoing) {
            (true, true) => out.push(shift(p, 1.0)),
            (false, false) => out.push(shift(p, -1.0)),
            (false, true) => out.extend_from_slice(&[shift(p, -1.0), shift(p, 1.0)]),
            (true, false) => out.extend_from_slice(&[shift(p, 1.0), shift(p, -1.0)]),
        }
        incoming = outgoing;
    }
}

/// The part of the convex polygon where `inside(p) >= 0` (an affine function), into `out`
/// (Sutherland-Hodgman against one half-plane).
fn clip(polygon: &[Point], inside: impl Fn(Point) -> f64, out: &mut Vec<Point>) {
    out.clear();
    let n = polygon.len();
    if n == 1 {
        if inside(polygon[0]) >= 0.0 {
            out.push(polygon[0]);
        }
        return;
    }
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        let (fa, fb) = (inside(a), inside(b));
        if fa >= 0.0 {
            out.push(a);
        }
        if (fa >= 0.0) != (fb >= 0.0) {
            let s = fa / (fa - fb);
            out.push([a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])]);
        }
    }
}

/// The polygon without repeated and collinear vertices (which the sum and clipping make), into
/// `out`: the vertex count stays O(K).
fn simplify(polygon: &[Point], out: &mut Vec<Point>) {
    out.clear();
    let scale = polygon.iter().fold([0.0f64; 2], |s, p| [s[0].max(p[0].abs()), s[1].max(p[1].abs())]);
    let tolerance = [1e-13 * scale[0].max(1e-300), 1e-13 * scale[1].max(1e-300)];
    let same =
        |a: Point, b: Point| (a[0] - b[0]).abs() <= tolerance[0] && (a[1] - b[1]).abs() <= tolerance[1];
    for &p in polygon {
        if out.last().is_some_and(|&q| same(p, q)) {
            continue;
        }
        out.push(p);
    }
    while out.len() > 1 && same(out[0], out[out.len() - 1]) {
        out.pop();
    }
    if out.len() < 3 {
        return;
    }
    // Drop vertices on the line of their neighbours (in units of the polygon's extent).
    let mut i = 0;
    while out.len() > 3 && i < out.len() {
        let m = out.len();
        let (a, p, b) = (out[(i + m - 1) % m], out[i], out[(i + 1) % m]);
        let u = [(p[0] - a[0]) / scale[0].max(1e-300), (p[1] - a[1]) / scale[1].max(1e-300)];
        let w = [(b[0] - p[0]) / scale[0].max(1e-300), (b[1] - p[1]) / scale[1].max(1e-300)];
        // |u x w| <= eps |u| |w|, with the 1-norms (within a factor 2 of the lengths).
        if cross(u, w).abs() <= 1e-12 * ((u[0].abs() + u[1].abs()) * (w[0].abs() + w[1].abs())) {
            out.remove(i);
        } else {
            i += 1;
        }
    }
}

/// The parameters s in `range` for which base + s direction lies in the convex polygon.
fn line_in_polygon(
    polygon: &[Point],
    base: Point,
    direction: Point,
    range: (f64, f64),
) -> Option<(f64, f64)> {
    let (mut low, mut high) = range;
    let n = polygon.len();
    if n < 3 {
        // A segment or a point: the line meets it where it crosses it; solve on the segment.
        let (a, b) = (polygon[0], polygon[n - 1]);
        return segment_hit(a, b, base, direction, range);
    }
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        let edge = [b[0] - a[0], b[1] - a[1]];
        // Inside a counter-clockwise edge: cross(edge, p - a) >= 0, affine in s.
        let offset = cross(edge, [base[0] - a[0], base[1] - a[1]]);
        let slope = cross(edge, direction);
        if slope > 0.0 {
            low = low.max(-offset / slope);
        } else if slope < 0.0 {
            high = high.min(-offset / slope);
        } else if offset < 0.0 {
            return None;
        }
        if low > high {
            return None;
        }
    }
    Some((low, high))
}

/// Where base + s direction meets the segment [a, b] (a degenerate kernel), within `range`.
fn segment_hit(a: Point, b: Point, base: Point, direction: Point, range: (f64, f64)) -> Option<(f64, f64)> {
    let edge = [b[0] - a[0], b[1] - a[1]];
    let denominator = cross(direction, edge);
    let relative = [a[0] - base[0], a[1] - base[1]];
    if denominator == 0.0 {
        return None;
    }
    let s = cross(relative, edge) / denominator;
    let along = cross(relative, direction) / denominator;
    ((0.0..=1.0).contains(&along) && s >= range.0 && s <= range.1).then_some((s, s))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Whether the tube can be followed with accelerations from a grid of `levels` values in
    /// [-peak, peak] per knot, starting with the first move a0 (brute force over all paths).
    fn brute_force(start: Point, a0: f64, tube: &[Corridor], rates: (f64, f64), peak: f64, dt: f64) -> bool {
        fn go(y: f64, v: f64, j: usize, tube: &[Corridor], rates: (f64, f64), peak: f64, dt: f64) -> bool {
            if j == tube.len() {
                return v >= rates.0 - 1e-12 && v <= rates.1 + 1e-12;
            }
            (0..=8).any(|i| {
                let a = -peak + 2.0 * peak * i as f64 / 8.0;
                let (y1, v1) = (y + v * dt + 0.5 * a * dt * dt, v + a * dt);
                y1 >= tube[j].lower - 1e-12
                    && y1 <= tube[j].upper + 1e-12
                    && go(y1, v1, j + 1, tube, rates, peak, dt)
            })
        }
        let (y1, v1) = (start[0] + start[1] * dt + 0.5 * a0 * dt * dt, start[1] + a0 * dt);
        y1 >= tube[0].lower - 1e-12 && y1 <= tube[0].upper + 1e-12 && go(y1, v1, 1, tube, rates, peak, dt)
    }

    fn band(centres: &[f64], half: f64) -> Vec<Corridor> {
        centres.iter().map(|&c| Corridor { lower: c - half, upper: c + half }).collect()
    }

    #[test]
    fn a_still_band_admits_every_gentle_move() {
        let mut kernel = ViabilityKernel::new(0.05, 8);
        let tube = band(&[0.0; 8], 0.02);
        let (low, high) = kernel.first_moves([0.0, 0.0], &tube, (-1.0, 1.0), 0.5, ANY_MOVE).unwrap();
        assert_eq!((low, high), (-0.5, 0.5));
    }

    #[test]
    fn a_step_of_the_band_needs_the_least_peak_a_double_integrator_needs() {
        // The band jumps by 0.04 m at knot 10: from rest, reaching y >= 0.02 at t = 10 dt with
        // |a| <= A needs A (10 dt)^2 / 2 >= 0.02 (full throttle); staying in the band before
        // and after needs more, but not four times as much.
        let dt = 0.05;
        let mut centres = vec![0.0; 9];
        centres.extend([0.04; 4]);
        let tube = band(&centres, 0.02);
        let mut kernel = ViabilityKernel::new(dt, tube.len());
        let (peak, (low, high)) = kernel
            .least_peak([0.0, 0.0], &tube, |a| (-a * 0.2, a * 0.2), (0.01, 100.0), ANY_MOVE, &mut None)
            .unwrap();
        let full_throttle = 0.02 / (0.5 * (10.0 * dt) * (10.0 * dt));
        assert!(peak >= full_throttle * 0.999 && peak < 4.0 * full_throttle, "{peak} vs {full_throttle}");
        assert!(low <= high && high <= peak * (1.0 + 1e-9));
        assert!(kernel
            .first_moves([0.0, 0.0], &tube, (-peak * 0.2, peak * 0.2), peak * 0.99, ANY_MOVE)
            .is_none());
    }

    #[test]
    fn the_interval_agrees_with_brute_force_on_random_tubes() {
        // A pseudo-random walk of the band's centre; the kernel's interval must contain every
        // first move brute force finds feasible and exclude those it finds infeasible, except
        // near the interval's edges, which the grid of brute force resolves only coarsely.
        let dt = 0.05;
        let mut seed = 12345u64;
        let mut random = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut kernel = ViabilityKernel::new(dt, 6);
        let (mut agreed, mut feasible_cases) = (0, 0);
        for _ in 0..40 {
            let mut c = 0.0;
            let centres: Vec<f64> = (0..6)
                .map(|_| {
                    c += 0.01 * random();
                    c
                })
                .collect();
            let tube = band(&centres, 0.004);
            let start = [0.002 * random(), 0.05 * random()];
            let peak = 1.0;
            let moves = kernel.first_moves(start, &tube, (-0.05, 0.05), peak, ANY_MOVE);
            for i in 0..=16 {
                let a0 = -peak + 2.0 * peak * i as f64 / 16.0;
                let brute = brute_force(start, a0, &tube, (-0.05, 0.05), peak, dt);
                match moves {
                    Some((low, high)) => {
                        if brute {
                            assert!(
                                a0 >= low - 1e-9 && a0 <= high + 1e-9,
                                "brute force found {a0} outside [{low}, {high}]"
                            );
                        }
                        let margin = 0.15 * peak;
                        if a0 > low + margin && a0 < high - margin {
                            // Deep inside, brute force's coarse grid should find a path too.
                            agreed += brute as usize;
                            feasible_cases += 1;
                        }
                    }
                    None => assert!(!brute, "brute force found {a0} feasible where the kernel found none"),
                }
            }
        }
        assert!(feasible_cases > 50, "{feasible_cases}");
        assert!(agreed as f64 >= 0.9 * feasible_cases as f64, "{agreed} of {feasible_cases}");
    }

    #[test]
    fn the_cheap_certificate_never_admits_what_the_kernel_refuses() {
        let dt = 0.025;
        let mut kernel = ViabilityKernel::new(dt, 16);
        let (mut certified, mut seed) = (0, 99u64);
        let mut random = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for case in 0..400 {
            let amplitude = 0.002 + 0.03 * (case % 10) as f64 / 10.0;
            let (f, phase) = (1.0 + 3.0 * (random() + 0.5), 6.0 * random());
            let centres: Vec<f64> = (1..=16)
                .map(|j| amplitude * (2.0 * std::f64::consts::PI * f * j as f64 * dt + phase).sin())
                .collect();
            let tube = band(&centres, 0.015);
            let start = [0.005 * random(), 0.1 * random()];
            let rates = (-0.2, 0.2);
            if kernel.every_move_admissible(start, &tube, rates, 0.5, ANY_MOVE) {
                certified += 1;
                assert_eq!(
                    kernel.first_moves(start, &tube, rates, 0.5, ANY_MOVE),
                    Some((-0.5, 0.5)),
                    "case {case}"
                );
            }
        }
        assert!(certified > 40, "{certified}");
    }

    #[test]
    fn a_jerk_bound_keeps_the_moves_in_reach_and_costs_peak_when_braking_is_urgent() {
        // The band steps up by 0.03 m: from rest with a = -0.5 m/s^2 now, a plan whose
        // acceleration moves at 40 m/s^3 reaches y = -0.5 t^2 / 2 + 40 t^3 / 6 at best, 4.2 mm
        // at 0.1 s and 16.9 mm at 0.15 s, against the 10 mm the band needs; a plan that may jump
        // needs only A (0.1 s)^2 / 2 >= 10 mm and a stop.
        let dt = 0.025;
        let rates = |a: f64| (-a * 0.2, a * 0.2);
        let reach = Reach { now: -0.5, jerk: 40.0, first: 0.0025 };
        let step_at = |knot: usize| {
            let mut centres = vec![0.0; knot - 1];
            centres.extend(vec![0.03; 17 - knot]);
            band(&centres, 0.02)
        };
        let mut kernel = ViabilityKernel::new(dt, 16);
        let soon = step_at(4);
        assert!(kernel.least_peak([0.0, 0.0], &soon, rates, (0.5, 100.0), ANY_MOVE, &mut None).is_some());
        assert!(kernel.least_peak([0.0, 0.0], &soon, rates, (0.5, 100.0), reach, &mut None).is_none());
        let later = step_at(6);
        let free = kernel.least_peak([0.0, 0.0], &later, rates, (0.5, 100.0), ANY_MOVE, &mut None).unwrap();
        let (peak, (low, high)) =
            kernel.least_peak([0.0, 0.0], &later, rates, (0.5, 100.0), reach, &mut None).unwrap();
        assert!(low >= -0.5 - 0.1 - 1e-12 && high <= -0.5 + 0.1 + 1e-12, "{low} {high}");
        assert!(peak > free.0, "{peak} against {}", free.0);
    }

    #[test]
    fn the_least_peak_is_the_first_feasible_grid_peak_wherever_the_search_starts() {
        // A band that steps up by 0.03 m at knot 6, from rest: a least peak well above the
        // floor. Every hint (none, at the floor, near the answer, beyond the ceiling) gives the
        // same index, the first grid peak whose first moves are not empty.
        let dt = 0.025;
        let mut centres = vec![0.0; 5];
        centres.extend(vec![0.03; 11]);
        let tube = band(&centres, 0.02);
        let rates = |a: f64| (-a * 0.2, a * 0.2);
        let mut kernel = ViabilityKernel::new(dt, 16);
        let mut found = Vec::new();
        for start in [None, Some(0), Some(1), Some(300), Some(400), Some(10_000)] {
            let mut hint = start;
            let (peak, moves) =
                kernel.least_peak([0.0, 0.0], &tube, rates, (0.5, 100.0), ANY_MOVE, &mut hint).unwrap();
            found.push((peak, moves, hint));
        }
        assert!(found.windows(2).all(|w| w[0] == w[1]), "{found:?}");
        let (peak, _, index) = found[0];
        let index = index.unwrap();
        assert!(index > 0 && peak == 0.5 * libm::exp(index as f64 / 512.0));
        let below = 0.5 * libm::exp((index - 1) as f64 / 512.0);
        assert!(kernel.first_moves([0.0, 0.0], &tube, rates(below), below, ANY_MOVE).is_none());
    }

    #[test]
    fn the_minkowski_sum_of_a_square_and_a_segment_is_a_rectangle() {
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let mut sum = Vec::new();
        minkowski_with_segment(&square, [1.0, 0.0], &mut sum);
        let mut clean = Vec::new();
        simplify(&sum, &mut clean);
        assert_eq!(clean, vec![[-1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [-1.0, 1.0]]);
    }
}
