//! The coupled system wired onto the units: every value the loop moves is a slot (unit, index in
//! that unit's reads), precomputed once from the [`Elements`] so the step loop only copies.

use crate::coupling::{DelayKind, Elements};
use crate::delay;
use crate::model_description::Type;
use crate::slave::Vars;

/// Where an input's value comes from.
#[derive(Clone, Copy, Debug)]
pub(super) enum Src {
    /// gain · (a unit's read k) + offset.
    Output {
        unit: usize,
        k: usize,
        gain: f64,
        offset: f64,
    },
    /// gain · (delay buffer d's value) + offset.
    Delay { d: usize, gain: f64, offset: f64 },
}

/// A read slot: (unit, index in its reads).
pub(super) type Slot = (usize, usize);

pub(super) struct DelayLink {
    pub(super) y: Slot,
    pub(super) dy: Option<Slot>,
    /// Angle and its rate (angle kind).
    pub(super) angle: Option<(Slot, Option<Slot>)>,
    pub(super) kind: delay::Kind,
}

pub(super) struct ConstraintLink {
    pub(super) terms: Vec<(f64, Slot, Option<Slot>)>,
    pub(super) constant: f64,
    pub(super) multipliers: Vec<(f64, usize, u32)>,
    pub(super) tolerance: f64,
}

/// Everything the loop needs about the coupling, precomputed once.
pub struct Wiring {
    /// Per unit: the variables read after each step.
    pub(super) reads: Vec<Vars>,
    /// Per unit: its driven inputs and where each comes from.
    pub(super) inputs: Vec<Vars>,
    pub(super) sources: Vec<Vec<Src>>,
    pub(super) recorded: Vec<Slot>,
    /// Connected source outputs: the iterative coupling's convergence test.
    pub(super) coupled: Vec<Slot>,
    pub(super) delays: Vec<DelayLink>,
    pub(super) constraints: Vec<ConstraintLink>,
    /// Units receiving a constraint multiplier: stepped together by the constraint solver.
    pub(super) group: Vec<usize>,
    pub(super) order: Vec<usize>,
    /// Per unit: whether a delay drives one of its inputs.
    pub(super) delayed_inputs: Vec<bool>,
    /// Per unit and input: the source is stepped before the unit in the Gauss–Seidel order
    /// (it holds its t_{k+1} value when the input is set).
    pub(super) stepped_before: Vec<Vec<bool>>,
    /// Per unit: String inputs and their sources (source unit, its reference, the input's
    /// reference), copied as they are whenever the unit's inputs are set.
    pub(super) texts_in: Vec<Vec<(usize, u32, u32)>>,
    /// Recorded String columns: (column, unit, reference); their numeric slot is unused.
    pub(super) text_columns: Vec<(usize, usize, u32)>,
}

impl Wiring {
    pub fn new(n: usize, e: &Elements) -> Self {
        let mut reads: Vec<Vars> = vec![Vars::new(); n];
        let mut typed_slot = |unit: usize, ty: Type, vr: u32| -> Slot {
            (unit, reads[unit].position_or_push(ty, vr))
        };
        let mut inputs = vec![Vars::new(); n];
        let mut sources = vec![Vec::new(); n];
        let mut coupled = Vec::new();
        let mut texts_in = vec![Vec::new(); n];
        for c in e.connections {
            if c.types.1 == Type::String {
                texts_in[c.to.0].push((c.from.0, c.from.1, c.to.1));
                continue;
            }
            let (unit, k) = typed_slot(c.from.0, c.types.0, c.from.1);
            coupled.push((unit, k));
            inputs[c.to.0].push(c.types.1, c.to.1);
            sources[c.to.0].push(Src::Output {
                unit,
                k,
                gain: c.gain,
                offset: c.offset,
            });
        }
        let mut slot = |unit: usize, vr: u32| typed_slot(unit, Type::Real, vr);
        let mut delays = Vec::new();
        for (d, x) in e.delays.iter().enumerate() {
            assert!(
                x.params.is_empty(),
                "{}: parameter fields must be evaluated first (Delay::evaluated)",
                x.label
            );
            let y = slot(x.from.0, x.from.1);
            let dy = x.from_rate.map(|vr| slot(x.from.0, vr));
            let (kind, angle) = match &x.kind {
                DelayKind::Time(tau) => (delay::Kind::Fixed { tau: *tau }, None),
                DelayKind::Angle {
                    var,
                    rate,
                    delta,
                    reach,
                    rule,
                } => {
                    let a = slot(var.0, var.1);
                    let da = rate.map(|vr| slot(var.0, vr));
                    (
                        delay::Kind::Angle {
                            delta: *delta,
                            reach: *reach,
                            rule: *rule,
                        },
                        Some((a, da)),
                    )
                }
            };
            delays.push(DelayLink { y, dy, angle, kind });
            inputs[x.to.0].push(Type::Real, x.to.1);
            sources[x.to.0].push(Src::Delay {
                d,
                gain: x.gain,
                offset: x.offset,
            });
        }
        let mut delayed_inputs = vec![false; n];
        for x in e.delays {
            delayed_inputs[x.to.0] = true;
        }
        let mut group = Vec::new();
        let mut constraints = Vec::new();
        for c in e.constraints {
            assert!(
                c.factors.iter().all(Vec::is_empty) && c.constant_terms.is_empty(),
                "{}: parameter factors must be evaluated first (Constraint::evaluated)",
                c.label
            );
            let terms = c
                .terms
                .iter()
                .map(|&(coef, u, vr, rate)| (coef, slot(u, vr), rate.map(|r| slot(u, r))))
                .collect();
            group.extend(c.multipliers.iter().map(|m| m.1));
            constraints.push(ConstraintLink {
                terms,
                constant: c.constant,
                multipliers: c.multipliers.clone(),
                tolerance: c.tolerance,
            });
        }
        // Units whose outputs the constraints read are stepped with the group, too.
        for c in &constraints {
            group.extend(c.terms.iter().map(|t| t.1 .0));
        }
        group.sort_unstable();
        group.dedup();
        let mut text_columns = Vec::new();
        let recorded = e
            .recorded
            .iter()
            .enumerate()
            .map(|(col, r)| {
                if r.ty == Type::String {
                    text_columns.push((col, r.instance, r.vr));
                    (r.instance, usize::MAX)
                } else {
                    typed_slot(r.instance, r.ty, r.vr)
                }
            })
            .collect();
        coupled.sort_unstable();
        coupled.dedup();
        // Gauss–Seidel position of each unit: the constraint group steps where its first
        // member stands.
        let mut pos = vec![usize::MAX; n];
        let first_grouped = e.order.iter().position(|u| group.binary_search(u).is_ok());
        for (k, &u) in e.order.iter().enumerate() {
            pos[u] = if group.binary_search(&u).is_ok() {
                first_grouped.unwrap_or(k)
            } else {
                k
            };
        }
        let stepped_before = (0..n)
            .map(|i| {
                sources[i]
                    .iter()
                    .map(|src| matches!(*src, Src::Output { unit, .. } if pos[unit] < pos[i]))
                    .collect()
            })
            .collect();
        Wiring {
            reads,
            inputs,
            sources,
            recorded,
            coupled,
            delays,
            constraints,
            group,
            order: e.order.to_vec(),
            delayed_inputs,
            stepped_before,
            texts_in,
            text_columns,
        }
    }
}
