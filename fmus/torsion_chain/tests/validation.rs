//! Parameter validation and the default experiment's initial state.

use torsion_chain::{
    angle_index, initial_state, n_states, outputs, speed_index, Inputs, Params, MAX_ELEMENTS,
};

#[test]
fn defaults_and_field_scale_are_valid() {
    Params::default().validate().unwrap();
    Params::field_scale().validate().unwrap();
    Params::field_scale_lumped(200).validate().unwrap();
}

#[test]
fn rejects_bad_element_counts_and_inertias() {
    let bad = [
        (
            Params {
                n_elements: 0,
                ..Params::default()
            },
            "n_elements",
        ),
        (
            Params {
                n_elements: MAX_ELEMENTS + 1,
                ..Params::default()
            },
            "n_elements",
        ),
        (
            Params {
                j_s: 0.0,
                ..Params::default()
            },
            "J_s",
        ),
        (
            Params {
                j: -1.0,
                ..Params::default()
            },
            "J = -1",
        ),
        (
            Params {
                j_b: f64::NAN,
                ..Params::default()
            },
            "J_b",
        ),
        (
            Params {
                k_t: 0.0,
                ..Params::default()
            },
            "K_t",
        ),
        (
            Params {
                c_b: -0.1,
                ..Params::default()
            },
            "C_b",
        ),
        (
            Params {
                c_bha: f64::INFINITY,
                ..Params::default()
            },
            "c_bha",
        ),
    ];
    for (p, name) in bad {
        let err = p.validate().expect_err(name);
        assert!(err.contains(name), "error '{err}' should name {name}");
    }
}

#[test]
fn default_initial_state_has_the_requested_twist_and_equal_link_torques() {
    for n_elements in [1, 4, 7] {
        let p = Params {
            n_elements,
            initial_twist: 0.8,
            initial_speed: 0.3,
            ..Params::default()
        };
        let x = initial_state(&p);
        assert_eq!(x.len(), n_states(&p));
        let y = outputs(&p, 0.0, &x, &Inputs::default());
        assert!((y.twist - 0.8).abs() < 1e-15);
        assert_eq!(y.phi_b, 0.0);
        let torque: Vec<f64> = (0..=n_elements)
            .map(|l| p.link(l).0 * (x[angle_index(l)] - x[angle_index(l + 1)]))
            .collect();
        // All links carry 0.8/(p/K_t + 1/K_b); rounding only.
        let expected = 0.8 / (n_elements as f64 / p.k_t + 1.0 / p.k_b);
        for t in torque {
            assert!((t - expected).abs() < 1e-14, "{t} vs {expected}");
        }
        for b in 0..n_elements + 2 {
            assert_eq!(x[speed_index(b)], 0.3);
        }
    }
}
