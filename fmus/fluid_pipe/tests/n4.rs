//! The FluidPipe_N4 binary: the same model with four Galerkin modes (8 states), through the
//! FMU's own co-simulation step.

use fluid_pipe::{FluidPipeN4, Id, Modal, Modes, Params, N4, V};
use fmu_runtime::instance::Instance;
use fmu_runtime::testing::cosim;
use fmu_runtime::{fmi_name, Model};
use std::f64::consts::PI;

const N: usize = N4::N;

fn q(r: usize) -> Id {
    Id(Modal::Q(r).vr_in(N))
}

#[test]
fn table_has_four_modes() {
    let t = FluidPipeN4::INFO.vars();
    assert_eq!(FluidPipeN4::INFO.name, "FluidPipe_N4");
    assert_eq!(t.len(), V::P_diss as usize + 1 + 4 * N);
    assert_eq!(t[V::n_modes as usize].start, 4.0);
    assert_eq!(fmi_name(t, Modal::Q(4).vr_in(N)), "q[4]");
    assert_eq!(fmi_name(t, Modal::DerQDot(4).vr_in(N)), "der(q_dot[4])");
    assert_eq!(
        t[Modal::DerQ(3).vr_in(N)].derivative_of,
        Some(Modal::Q(3).vr_in(N))
    );
    let states = (0..t.len())
        .filter(|&i| t.iter().any(|v| v.derivative_of == Some(i)))
        .count();
    assert_eq!(states, 2 * N);
    // Structural: N = 2 is refused by this binary.
    let err = cosim::<FluidPipeN4, V>(1e-8, &[(V::n_modes, 2.0)]).map(|_| ());
    assert!(err.is_err());
}

/// The derivatives the FMU reports equal the physics crate's right-hand side with n_modes = 4
/// at a state with all four modes and the flow and both supports active.
#[test]
fn derivatives_equal_the_four_mode_right_hand_side() {
    let x = [0.011, -0.004, 0.002, -0.0007, 0.05, 0.03, -0.02, 0.01];
    let named = [
        (V::u0, 4.0),
        (V::mu, 0.4),
        (V::omega, 21.0),
        (V::beta, 0.35),
        (V::k_a, 2e5),
        (V::k_b, 3e3),
    ];
    let mut set: Vec<(Id, f64)> = named.iter().map(|&(v, x)| (v.into(), x)).collect();
    for r in 1..=N {
        set.push((q(r), x[r - 1]));
        set.push((Id(Modal::QDot(r).vr_in(N)), x[N + r - 1]));
    }
    let mut f: Instance<FluidPipeN4> = cosim::<FluidPipeN4, Id>(1e-10, &set).unwrap();
    let p = Params {
        n_modes: 4,
        beta: 0.35,
        k_a: 2e5,
        k_b: 3e3,
        ..Params::default()
    };
    let inp = fluid_pipe::Inputs {
        u0: 4.0,
        mu: 0.4,
        omega: 21.0,
        u: 0.0,
        u_dot: 0.0,
    };
    let mut dx = [0.0; 2 * N];
    fluid_pipe::derivatives(&p, 0.0, &x, &inp, &mut dx);
    for r in 1..=N {
        let got = f.value(Id(Modal::DerQDot(r).vr_in(N)));
        assert!(
            (got - dx[N + r - 1]).abs() <= 1e-12 * dx[N + r - 1].abs(),
            "mode {r}: {got} vs {}",
            dx[N + r - 1]
        );
        assert_eq!(f.value(Id(Modal::DerQ(r).vr_in(N))), x[N + r - 1]);
    }
}

/// Modes 3 and 4 (absent from the N = 2 binary) vibrate freely at (rπ)² without flow (α = 0,
/// amplitude 1e-6 so the stretching's backbone shift (3/8)κA² = 1.9e-9 is negligible).
#[test]
fn modes_three_and_four_vibrate_at_r_pi_squared() {
    for r in [3, 4] {
        let set = vec![
            (Id::from(V::u0), 0.0),
            (Id::from(V::alpha), 0.0),
            (q(1), 0.0),
            (q(r), 1e-6),
        ];
        let mut f: Instance<FluidPipeN4> = cosim::<FluidPipeN4, Id>(1e-10, &set).unwrap();
        let w = (r as f64 * PI).powi(2);
        let h = 2.0 * PI / w / 200.0;
        let (mut t, mut prev) = (0.0, f.value(q(r)));
        let mut z = Vec::new();
        for _ in 0..200 * 12 {
            f.step(h).unwrap();
            let now = f.value(q(r));
            if prev < 0.0 && now >= 0.0 {
                z.push(t + h * prev / (prev - now));
            }
            t += h;
            prev = now;
        }
        assert!(z.len() >= 10, "mode {r}: {} crossings", z.len());
        let measured = 2.0 * PI * (z.len() - 1) as f64 / (z[z.len() - 1] - z[0]);
        let rel = (measured / w - 1.0).abs();
        eprintln!("mode {r}: omega {measured:.9} vs (r pi)^2 = {w:.9}, rel. error {rel:e}");
        // Linear interpolation of crossings at period/200 and RK tolerance 1e-10: ~1e-9 (the
        // N = 2 modes measure to 1e-9 after the backbone shift, tests/physics.rs).
        assert!(rel < 1e-7, "mode {r}: {measured} vs {w}");
        for other in (1..=N).filter(|&o| o != r) {
            assert_eq!(f.value(q(other)), 0.0, "mode {r} excites mode {other}");
        }
    }
}
