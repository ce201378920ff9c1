//! Linear stability of steady cutting of the seed-000 tool + bit: the characteristic roots of
//! the system linearised about steady drilling, with the regenerative, state-dependent delay.
//!
//! **Steady state.** The spindle feeds at v3 and turns at ω3; in steady cutting the bit follows,
//! ẋ1 = v3, φ̇1 = ω3, the delay is τ = 2π/(z ω3) and the depth of cut h̄ = v3 τ.
//!
//! **Linearisation** (perturbations δ of q = [x1, x2, φ1, φ2]). The state-dependent delay
//! φ1(t) − φ1(t − τ(t)) = 2π/z gives, to first order, τ = τ̄ − (δφ1(t) − δφ1(t − τ̄))/ω3, so
//!
//!   δh = δx1(t) − δx1(t − τ̄) − (v3/ω3)·(δφ1(t) − δφ1(t − τ̄))
//!
//! (the deepest and the latest rule agree for small perturbations of forward cutting). The bit
//! loads P(h, ẋ1, φ̇1), M(h, ẋ1, φ̇1) are BitRock's own law (`bit_rock::cutting_friction_loads`),
//! differentiated numerically at the steady state, so the smooth signs and the contact ramp
//! enter as they are. With the Morse cone, q = N y on the null space of G = [1, −1, −d, d]
//! (y = [x2, φ2, φ1 − φ2], [`Linear::new`]), the tool's equations (eq 13, with the
//! structural damping c_d) become
//!
//!   M_r ÿ + C_r ẏ + K_r y + H (y(t) − y(t − τ̄)) = 0,
//!
//! a linear DDE with one constant delay; its characteristic equation is
//! det(s² M_r + s C_r + K_r + H (1 − e^{−sτ̄})) = 0.
//!
//! **Roots.** The rightmost roots are the eigenvalues of a Chebyshev pseudospectral
//! discretisation of the DDE's infinitesimal generator (Breda, Maset and Vermiglio 2005): the
//! state on [−τ̄, 0] at N + 1 Chebyshev points, the derivative by the Chebyshev differentiation
//! matrix, the DDE itself as the row at θ = 0. The rightmost eigenvalues converge spectrally in
//! N (x' = −x(t − 1) against Lambert W: 1.8e-9 at N = 8, 8e-15 at N = 16).
//!
//! **Verdict.** Stable cutting if every root has Re s < 0; otherwise the rightmost root's mode
//! shape (the null vector of the characteristic matrix) says which motion grows: torsional
//! (most of the mode's strain energy in c1, the pipe twisting on its spindle: torsional
//! vibration that grows into stick-slip) or axial (most in k1 and k2: the bit bouncing on the
//! thread and the feed spring, regenerative axial chatter).

use nalgebra::{Complex, DMatrix, DVector};
use two_mass_tool::physics;

/// The regime a root set says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Regime {
    Stable,
    Torsional,
    Axial,
}

impl Regime {
    pub fn name(self) -> &'static str {
        match self {
            Regime::Stable => "stable cutting",
            Regime::Torsional => "torsional (stick-slip)",
            Regime::Axial => "axial chatter",
        }
    }
}

/// The linearised tool + bit at one operating point.
#[derive(Clone, Debug)]
pub struct Linear {
    /// q = N y.
    pub n: DMatrix<f64>,
    pub m: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub k: DMatrix<f64>,
    /// Regenerative term H (y − y(t − τ)).
    pub h: DMatrix<f64>,
    pub tau: f64,
    /// Steady depth of cut, m.
    pub h_bar: f64,
    /// k1, k2, c1.
    springs: [f64; 3],
}

impl Linear {
    /// Tool `tool`, bit `bit` (seed-000 law), spindle feed `v3` (m/s) and speed `w3` (rad/s).
    pub fn new(tool: &physics::Params, bit: &bit_rock::Params, v3: f64, w3: f64) -> Self {
        let z = bit.z as f64;
        let tau = std::f64::consts::TAU / (z * w3);
        let h_bar = v3 * tau;
        let d = tool.d;
        // Null space of G: x1 = y0 + d y2, x2 = y0, φ1 = y1 + y2, φ2 = y1.
        #[rustfmt::skip]
        let n = DMatrix::from_row_slice(4, 3, &[
            1.0, 0.0, d,
            1.0, 0.0, 0.0,
            0.0, 1.0, 1.0,
            0.0, 1.0, 0.0,
        ]);
        let masses = [tool.m1, tool.m2, tool.j1, tool.j2];
        let mq = DMatrix::from_diagonal(&DVector::from_row_slice(&masses));
        #[rustfmt::skip]
        let kq = DMatrix::from_row_slice(4, 4, &[
            tool.k1, -tool.k1, 0.0, 0.0,
            -tool.k1, tool.k1 + tool.k2, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, tool.c1,
        ]);
        #[rustfmt::skip]
        let mut cq = DMatrix::from_row_slice(4, 4, &[
            tool.alpha1, -tool.alpha1, 0.0, 0.0,
            -tool.alpha1, tool.alpha1 + tool.alpha2, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, tool.c_d,
        ]);
        // Bit loads: central differences of BitRock's law at the steady state. Steps: 1e-6 of
        // h̄, of the feed, of the speed (the law is smooth there: C¹ signs away from their
        // knots, linear in h).
        let loads = |h: f64, v: f64, w: f64| {
            let u = bit_rock::Inputs {
                v1: v,
                omega: w,
                ..bit_rock::Inputs::default()
            };
            let o = bit_rock::cutting_friction_loads(bit, &u, h);
            (o.wob, o.m_reactive)
        };
        let diff = |f: &dyn Fn(f64) -> (f64, f64), x: f64| {
            let e = 1e-6 * x.abs().max(1e-9);
            let (a, b) = (f(x + e), f(x - e));
            ((a.0 - b.0) / (2.0 * e), (a.1 - b.1) / (2.0 * e))
        };
        let (p_h, m_h) = diff(&|h| loads(h, v3, w3), h_bar);
        let (p_v, m_v) = diff(&|v| loads(h_bar, v, w3), v3);
        let (p_w, m_w) = diff(&|w| loads(h_bar, v3, w), w3);
        // Generalised force on q: (−δP, 0, −δM, 0); δP = P_h δh + P_v δẋ1 + P_ω δφ̇1.
        let mut b = DMatrix::zeros(4, 1);
        b[(0, 0)] = p_h;
        b[(2, 0)] = m_h;
        let mut w = DMatrix::zeros(1, 4);
        w[(0, 0)] = 1.0;
        w[(0, 2)] = -v3 / w3;
        cq[(0, 0)] += p_v;
        cq[(0, 2)] += p_w;
        cq[(2, 0)] += m_v;
        cq[(2, 2)] += m_w;
        let nt = n.transpose();
        Linear {
            m: &nt * &mq * &n,
            c: &nt * &cq * &n,
            k: &nt * &kq * &n,
            h: &nt * (&b * &w) * &n,
            n,
            tau,
            h_bar,
            springs: [tool.k1, tool.k2, tool.c1],
        }
    }

    /// First-order form X' = A0 X + A1 X(t − τ), X = [y, ẏ].
    pub fn first_order(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let r = self.m.nrows();
        let mi = self
            .m
            .clone()
            .try_inverse()
            .expect("M_r is positive definite");
        let mut a0 = DMatrix::zeros(2 * r, 2 * r);
        let mut a1 = DMatrix::zeros(2 * r, 2 * r);
        a0.view_mut((0, r), (r, r))
            .copy_from(&DMatrix::identity(r, r));
        a0.view_mut((r, 0), (r, r))
            .copy_from(&(-&mi * (&self.k + &self.h)));
        a0.view_mut((r, r), (r, r)).copy_from(&(-&mi * &self.c));
        a1.view_mut((r, 0), (r, r)).copy_from(&(&mi * &self.h));
        (a0, a1)
    }

    /// The characteristic matrix Δ(s) = s² M + s C + K + H (1 − e^{−sτ}).
    pub fn characteristic(&self, s: Complex<f64>) -> DMatrix<Complex<f64>> {
        let cx = |a: &DMatrix<f64>| a.map(|v| Complex::new(v, 0.0));
        let e = Complex::new(1.0, 0.0) - (-s * self.tau).exp();
        cx(&self.m) * (s * s) + cx(&self.c) * s + cx(&self.k) + cx(&self.h) * e
    }

    /// Share of the mode's strain energy (at root `s`) held by the torsional spring c1: the
    /// pipe twisting on its spindle (torsional vibration, stick-slip), against the axial
    /// springs k1 (the thread, which through the cone is also the bit turning relative to
    /// the pipe) and k2 (bit bounce, axial chatter). Kinetic energy would not separate them:
    /// through the cone every axial motion of the bit turns it, J1/d² = 5e4 kg.
    pub fn torsional_share(&self, s: Complex<f64>) -> f64 {
        let svd = self.characteristic(s).svd(false, true);
        let v_t = svd.v_t.expect("requested");
        // The right singular vector of the smallest singular value.
        let (j, _) =
            svd.singular_values
                .iter()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |(jb, b), (j, &x)| if x < b { (j, x) } else { (jb, b) },
                );
        let y: DVector<Complex<f64>> = v_t.row(j).transpose().map(|c| c.conj());
        let q = self.n.map(|v| Complex::new(v, 0.0)) * y;
        let [k1, k2, c1] = self.springs;
        let axial = k1 * (q[1] - q[0]).norm_sqr() + k2 * q[1].norm_sqr();
        let torsional = c1 * q[3].norm_sqr();
        torsional / (axial + torsional)
    }

    /// Rightmost characteristic roots (pseudospectral, `n_cheb` intervals), largest real part
    /// first, upper half-plane only (roots come in conjugate pairs).
    ///
    /// The pseudospectral discretisation resolves |Im s| < N/(2τ) only; at low spindle speed
    /// (τ up to 1.6 s) that leaves out the axial modes (100-150 rad/s). Those roots are found
    /// by Newton's method on det Δ(s) = 0 ([`Linear::newton`]) from starts along each mode of
    /// the delay-free system (with and without the regenerative stiffness, the two limits of
    /// 1 − e^{−sτ}), spaced a quarter of the delay's frequency 2π/τ apart over ± one 2π/τ:
    /// the regenerative roots of a mode form a chain spaced ~2π/τ in frequency around it,
    /// and the rightmost link lies within one spacing of the mode. Roots above the resolved
    /// limit come only from Newton, those below only from the pseudospectral method.
    pub fn roots(&self, n_cheb: usize) -> Vec<Complex<f64>> {
        let (a0, a1) = self.first_order();
        let mut roots = rightmost_roots(&a0, &a1, self.tau, n_cheb);
        let limit = 0.5 * n_cheb as f64 / self.tau;
        let spacing = std::f64::consts::TAU / self.tau;
        let mut anchors: Vec<Complex<f64>> = Vec::new();
        for a in [a0.clone(), &a0 + &a1] {
            anchors.extend(a.complex_eigenvalues().iter().filter(|s| s.im > 0.0));
        }
        for m in anchors {
            if m.im + spacing < 0.5 * limit {
                continue;
            }
            for j in -4..=4 {
                let start = Complex::new(m.re.max(-50.0), m.im + 0.25 * j as f64 * spacing);
                if let Some(r) = self.newton(start) {
                    let new = r.im >= limit
                        && roots
                            .iter()
                            .all(|q| (q - r).norm() > 1e-6 * r.norm().max(1.0));
                    if new {
                        roots.push(r);
                    }
                }
            }
        }
        roots.sort_by(|a, b| b.re.total_cmp(&a.re));
        roots
    }

    /// A root of det Δ(s) near `start` by Newton's method (derivative by a central difference:
    /// Δ is analytic), or None if it does not converge to |Δs| < 1e-10 |s| within 60 steps or
    /// leaves the upper half-plane.
    pub fn newton(&self, start: Complex<f64>) -> Option<Complex<f64>> {
        let det = |s: Complex<f64>| self.characteristic(s).determinant();
        let mut s = start;
        for _ in 0..60 {
            let e = 1e-6 * s.norm().max(1.0);
            let f = det(s);
            let df = (det(s + e) - det(s - e)) / (2.0 * e);
            if !df.norm().is_finite() || df.norm() == 0.0 {
                return None;
            }
            let step = f / df;
            s -= step;
            if !(s.re.is_finite() && s.im.is_finite()) || s.im <= 0.0 {
                return None;
            }
            if step.norm() < 1e-10 * s.norm().max(1.0) {
                return Some(s);
            }
        }
        None
    }

    /// The verdict: stable, or the kind of the rightmost root's mode.
    pub fn regime(&self, n_cheb: usize) -> (Regime, Complex<f64>) {
        let s = self.roots(n_cheb)[0];
        let regime = if s.re < 0.0 {
            Regime::Stable
        } else if self.torsional_share(s) > 0.5 {
            Regime::Torsional
        } else {
            Regime::Axial
        };
        (regime, s)
    }
}

/// Chebyshev points x_j = cos(πj/N), j = 0..N, and the differentiation matrix (Trefethen,
/// *Spectral Methods in MATLAB*, cheb.m).
pub fn chebyshev(n: usize) -> (Vec<f64>, DMatrix<f64>) {
    let x: Vec<f64> = (0..=n)
        .map(|j| (std::f64::consts::PI * j as f64 / n as f64).cos())
        .collect();
    let c = |j: usize| {
        let e = if j == 0 || j == n { 2.0 } else { 1.0 };
        if j.is_multiple_of(2) {
            e
        } else {
            -e
        }
    };
    let mut d = DMatrix::zeros(n + 1, n + 1);
    for i in 0..=n {
        for j in 0..=n {
            if i != j {
                d[(i, j)] = c(i) / c(j) / (x[i] - x[j]);
            }
        }
    }
    for i in 0..=n {
        let s: f64 = (0..=n).filter(|&j| j != i).map(|j| d[(i, j)]).sum();
        d[(i, i)] = -s;
    }
    (x, d)
}

/// Rightmost roots of X' = A0 X(t) + A1 X(t − τ): eigenvalues of the pseudospectral
/// discretisation of the infinitesimal generator on N + 1 Chebyshev points of [−τ, 0], sorted by
/// decreasing real part, Im ≥ 0 only, the spurious ones (|s| beyond what N points resolve,
/// N/(2τ)·… ) dropped.
pub fn rightmost_roots(
    a0: &DMatrix<f64>,
    a1: &DMatrix<f64>,
    tau: f64,
    n: usize,
) -> Vec<Complex<f64>> {
    let m = a0.nrows();
    let (_, d) = chebyshev(n);
    let size = m * (n + 1);
    let mut a = DMatrix::zeros(size, size);
    // θ_j = τ (x_j − 1)/2: θ_0 = 0, θ_N = −τ; d/dθ = (2/τ) d/dx.
    a.view_mut((0, 0), (m, m)).copy_from(a0);
    let block = a.view((0, m * n), (m, m)) + a1;
    a.view_mut((0, m * n), (m, m)).copy_from(&block);
    for i in 1..=n {
        for j in 0..=n {
            let v = 2.0 / tau * d[(i, j)];
            if v != 0.0 {
                for k in 0..m {
                    a[(m * i + k, m * j + k)] = v;
                }
            }
        }
    }
    let mut ev: Vec<Complex<f64>> = a
        .complex_eigenvalues()
        .iter()
        .copied()
        .filter(|s| s.im >= -1e-9 * s.norm().max(1.0))
        .collect();
    // Resolved part of the spectrum: |Im s| τ below ~N/2 (a polynomial of degree N resolves
    // e^{sθ} on [−τ, 0] when |s| τ ≲ N/2); keeps the spurious large roots out of the answer.
    let limit = 0.5 * n as f64 / tau;
    ev.retain(|s| s.im.abs() < limit);
    ev.sort_by(|a, b| b.re.total_cmp(&a.re));
    ev
}

/// Principal branch W0 of the Lambert function by Newton from the asymptotic start (for the
/// tests: the roots of x' = −a x(t − 1) are W_k(−a)).
pub fn lambert_w0(z: Complex<f64>) -> Complex<f64> {
    // Start: log z − log log z is fine away from the branch point; z = −1 → 0.5 + 1.3i start.
    let mut w = if z.norm() > 3.0 {
        let l = z.ln();
        l - l.ln()
    } else {
        Complex::new(-0.3, 1.3) * z.norm().sqrt().max(1e-3)
    };
    for _ in 0..100 {
        let ew = w.exp();
        let f = w * ew - z;
        let step = f / (ew * (w + 1.0));
        w -= step;
        if step.norm() < 1e-15 * w.norm().max(1.0) {
            break;
        }
    }
    w
}

/// What a co-simulation at one operating point shows, over its last seconds.
#[derive(Clone, Copy, Debug)]
pub struct Measured {
    /// std(ω1)/ω3.
    pub w_osc: f64,
    /// std(ẋ1)/v3.
    pub v_osc: f64,
    /// min ω1, rad/s.
    pub w_min: f64,
    /// Frequency of the largest line of ω1's spectrum (mean removed), Hz.
    pub w_freq: f64,
    /// Share of the fluctuating strain energy (linear trends removed) held by c1, as
    /// [`Linear::torsional_share`] for a root's mode: ½c1 var(φ2 − φ3) against
    /// ½k1 var(x2 − x1) + ½k2 var(x2 − x3).
    pub torsional_share: f64,
}

/// Below this std(ω1)/ω3 over the measuring window the co-simulation counts as steady
/// cutting: the bit starts at rest under a turning spindle (an oscillation of size ~0.5 ω3),
/// which at a stable point decays as e^{Re s · t}: below 1e-3 after 20 s for Re s < −0.35/s;
/// a growing mode saturates in a limit cycle of order 0.1-1 (stick-slip), or grows past it.
pub const STEADY_W_OSC: f64 = 1e-3;
/// And below this std(ẋ1)/v3 (the axial chatter shows first in the feed).
pub const STEADY_V_OSC: f64 = 1e-2;
impl Measured {
    /// The regime the co-simulation shows.
    pub fn regime(&self) -> Regime {
        if self.w_osc < STEADY_W_OSC && self.v_osc < STEADY_V_OSC {
            Regime::Stable
        } else if self.torsional_share > 0.5 {
            Regime::Torsional
        } else {
            Regime::Axial
        }
    }
}

/// The frequency (Hz) of the largest line of `y` (uniform samples `dt` apart, mean removed,
/// Hann window), scanned from 0.1 Hz to 50 Hz in steps of a tenth of the resolution.
pub fn dominant_frequency(y: &[f64], dt: f64) -> f64 {
    let n = y.len();
    let mean = y.iter().sum::<f64>() / n as f64;
    let w: Vec<f64> = (0..n)
        .map(|i| {
            let hann = 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / (n - 1) as f64).cos();
            (y[i] - mean) * hann
        })
        .collect();
    let df = 0.1 / (n as f64 * dt);
    let (mut best, mut f_best) = (0.0, 0.0);
    let mut f = 0.1;
    while f <= 50.0 {
        let (mut re, mut im) = (0.0, 0.0);
        let arg = std::f64::consts::TAU * f * dt;
        for (i, x) in w.iter().enumerate() {
            let (s, c) = (arg * i as f64).sin_cos();
            re += x * c;
            im += x * s;
        }
        let p = re * re + im * im;
        if p > best {
            best = p;
            f_best = f;
        }
        f += df;
    }
    f_best
}

/// Co-simulates `scenario` (with `sets` start values) at spindle speed `w3` (rad/s) and feed
/// `v3` (m/s) to `stop` at the scenario's step, and measures the bit's oscillation over the
/// last `window` seconds (rows every 2 ms). The CSV goes to `dir`.
pub fn measure(
    scenario: &std::path::Path,
    sets: &[(String, f64)],
    (w3, v3): (f64, f64),
    (stop, window): (f64, f64),
    dir: &std::path::Path,
) -> Result<Measured, String> {
    let mut p = drillcosim::scenario::load(scenario)?;
    for (k, v) in sets {
        crate::set_start(&mut p, k, *v)?;
    }
    crate::set_start(&mut p, "tool.w3", w3)?;
    crate::set_start(&mut p, "tool.v3", v3)?;
    let step = p.sim.step;
    let csv = dir.join(format!("point_{w3:.4}_{:.4}.csv", v3 * 3600.0));
    let dt = 2e-3;
    let tb = crate::cosimulate(&mut p, step, stop, dt, &csv)?;
    let col = |name: &str| tb.column(name).ok_or(format!("no column {name}"));
    let (w1, v1) = (col("tool.w1 [rad/s]")?, col("tool.v1 [m/s]")?);
    let sel: Vec<usize> = (0..tb.times.len())
        .filter(|&i| tb.times[i] >= stop - window)
        .collect();
    let std = |y: &[f64]| {
        let m = sel.iter().map(|&i| y[i]).sum::<f64>() / sel.len() as f64;
        (sel.iter().map(|&i| (y[i] - m).powi(2)).sum::<f64>() / sel.len() as f64).sqrt()
    };
    let w_tail: Vec<f64> = sel.iter().map(|&i| w1[i]).collect();
    let setup = crate::Setup::from_plan(&p)?;
    let (x1, x2) = (col("tool.x1 [m]")?, col("tool.x2 [m]")?);
    let (phi2, f_top) = (col("tool.phi2 [rad]")?, col("tool.F_top [N]")?);
    let tail = |f: &dyn Fn(usize) -> f64| -> Vec<f64> { sel.iter().map(|&i| f(i)).collect() };
    let t0 = setup.start;
    let twist_top = tail(&|i| phi2[i] - (setup.phi3_0 + w3 * (tb.times[i] - t0)));
    let thread = tail(&|i| x2[i] - x1[i]);
    let feed_spring = tail(&|i| -f_top[i] / setup.tool.k2);
    let times = tail(&|i| tb.times[i]);
    let torsional = setup.tool.c1 * detrended_variance(&times, &twist_top);
    let axial = setup.tool.k1 * detrended_variance(&times, &thread)
        + setup.tool.k2 * detrended_variance(&times, &feed_spring);
    Ok(Measured {
        w_osc: std(&w1) / w3,
        v_osc: std(&v1) / v3,
        w_min: w_tail.iter().copied().fold(f64::INFINITY, f64::min),
        w_freq: dominant_frequency(&w_tail, dt),
        torsional_share: torsional / (torsional + axial),
    })
}

/// Variance of `y` about its least-squares line in `t`.
pub fn detrended_variance(t: &[f64], y: &[f64]) -> f64 {
    let n = t.len() as f64;
    let (mt, my) = (t.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let stt: f64 = t.iter().map(|a| (a - mt).powi(2)).sum();
    let sty: f64 = t.iter().zip(y).map(|(a, b)| (a - mt) * (b - my)).sum();
    let slope = sty / stt;
    t.iter()
        .zip(y)
        .map(|(a, b)| (b - my - slope * (a - mt)).powi(2))
        .sum::<f64>()
        / n
}
