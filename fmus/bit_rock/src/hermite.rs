//! One history segment as a cubic in the normalised time s ∈ [0, 1]: the cubic Hermite
//! interpolant of two samples with their time derivatives, and the search for the parameters
//! s where it takes a given value.

/// `c[0] + c[1]·s + c[2]·s² + c[3]·s³`, s ∈ [0, 1].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Cubic {
    c: [f64; 4],
}

/// At most three roots of a cubic in [0, 1] (plus one shared knot), ascending.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Roots {
    s: [f64; 4],
    n: usize,
}

impl Roots {
    fn push(&mut self, s: f64) {
        if self.n < self.s.len() && (self.n == 0 || s > self.s[self.n - 1]) {
            self.s[self.n] = s;
            self.n += 1;
        }
    }
    pub(crate) fn as_slice(&self) -> &[f64] {
        &self.s[..self.n]
    }
}

impl Cubic {
    /// Hermite interpolant of values `p0`, `p1` with slopes `m0`, `m1` (per unit time) over a
    /// segment of duration `dt`.
    pub(crate) fn hermite(p0: f64, m0: f64, p1: f64, m1: f64, dt: f64) -> Self {
        let (d0, d1) = (dt * m0, dt * m1);
        Self {
            c: [
                p0,
                d0,
                -3.0 * p0 - 2.0 * d0 + 3.0 * p1 - d1,
                2.0 * p0 + d0 - 2.0 * p1 + d1,
            ],
        }
    }

    pub(crate) fn eval(&self, s: f64) -> f64 {
        let c = &self.c;
        c[0] + s * (c[1] + s * (c[2] + s * c[3]))
    }

    /// Bounds of the cubic over [0, 1] from its Bézier control points (convex-hull property):
    /// a cheap test that a value cannot be taken on this segment.
    pub(crate) fn hull(&self) -> (f64, f64) {
        let c = &self.c;
        let b = [
            c[0],
            c[0] + c[1] / 3.0,
            c[0] + 2.0 * c[1] / 3.0 + c[2] / 3.0,
            c[0] + c[1] + c[2] + c[3],
        ];
        let lo = b.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = b.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    }

    /// Interior stationary points in (0, 1), ascending.
    fn stationary_points(&self) -> ([f64; 2], usize) {
        let (a, b, c) = (3.0 * self.c[3], 2.0 * self.c[2], self.c[1]);
        let mut out = [0.0; 2];
        let mut n = 0;
        let mut keep = |s: f64| {
            if s > 0.0 && s < 1.0 {
                out[n] = s;
                n += 1;
            }
        };
        let scale = a.abs().max(b.abs()).max(c.abs());
        if scale == 0.0 {
            return (out, 0);
        }
        if a.abs() <= 1e-14 * scale {
            if b != 0.0 {
                keep(-c / b);
            }
        } else {
            let disc = b * b - 4.0 * a * c;
            if disc >= 0.0 {
                // Numerically stable pair of roots.
                let q = -0.5 * (b + b.signum() * disc.sqrt());
                let (r1, r2) = if q != 0.0 { (q / a, c / q) } else { (0.0, 0.0) };
                let (r1, r2) = if r1 <= r2 { (r1, r2) } else { (r2, r1) };
                keep(r1);
                if r2 != r1 {
                    keep(r2);
                }
            }
        }
        (out, n)
    }

    /// All s ∈ [0, 1] with `eval(s) = value`, ascending. The cubic is split at its stationary
    /// points into monotone pieces; each piece holding a sign change is bisected to 1e-14.
    pub(crate) fn solve(&self, value: f64) -> Roots {
        let mut roots = Roots::default();
        let (lo, hi) = self.hull();
        if value < lo || value > hi {
            return roots;
        }
        let (st, n) = self.stationary_points();
        let mut knots = [0.0; 4];
        knots[1..=n].copy_from_slice(&st[..n]);
        knots[n + 1] = 1.0;
        for w in knots[..n + 2].windows(2) {
            let (mut a, mut b) = (w[0], w[1]);
            let (fa, fb) = (self.eval(a) - value, self.eval(b) - value);
            if fa == 0.0 {
                roots.push(a);
            }
            if fa * fb < 0.0 {
                let rising = fb > 0.0;
                while b - a > 1e-14 {
                    let m = 0.5 * (a + b);
                    let fm = self.eval(m) - value;
                    if (fm > 0.0) == rising {
                        b = m;
                    } else {
                        a = m;
                    }
                }
                roots.push(0.5 * (a + b));
            }
        }
        if self.eval(1.0) - value == 0.0 {
            roots.push(1.0);
        }
        roots
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_reproduces_a_cubic_exactly() {
        // f(t) = 1 + 2t − t² + 0.5t³ on t ∈ [0.3, 0.8]: Hermite of a cubic is the cubic itself.
        let f = |t: f64| 1.0 + 2.0 * t - t * t + 0.5 * t * t * t;
        let df = |t: f64| 2.0 - 2.0 * t + 1.5 * t * t;
        let (t0, t1) = (0.3, 0.8);
        let c = Cubic::hermite(f(t0), df(t0), f(t1), df(t1), t1 - t0);
        for k in 0..=10 {
            let s = k as f64 / 10.0;
            // Rounding of a handful of O(1) terms: 1e-14.
            assert!((c.eval(s) - f(t0 + s * (t1 - t0))).abs() < 1e-14);
        }
    }

    #[test]
    fn solve_finds_all_three_roots() {
        // (s − 0.2)(s − 0.5)(s − 0.9) = s³ − 1.6s² + 0.73s − 0.09; shift by value 0.3.
        let c = Cubic {
            c: [0.3 - 0.09, 0.73, -1.6, 1.0],
        };
        let r = c.solve(0.3);
        assert_eq!(r.as_slice().len(), 3);
        // Bisection stops at a 1e-14 bracket.
        for (got, want) in r.as_slice().iter().zip([0.2, 0.5, 0.9]) {
            assert!((got - want).abs() < 1e-13, "{got} vs {want}");
        }
        assert!(c.solve(5.0).as_slice().is_empty());
        // A constant segment equal to the value: both ends reported, no NaN.
        let flat = Cubic::hermite(2.0, 0.0, 2.0, 0.0, 1.0);
        assert_eq!(flat.solve(2.0).as_slice(), &[0.0, 1.0]);
    }
}
