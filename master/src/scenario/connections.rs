//! `connections = [...]` and `[[connection]]`: output → input, with gain and offset for unit
//! conversions; types and units checked.

use super::{resolve, Ctx, Instance};
use crate::coupling::Connection;
use crate::model_description::Type;
use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ConnectionTable {
    from: String,
    to: String,
    gain: Option<f64>,
    #[serde(default)]
    offset: f64,
}

pub(super) fn resolve_all(
    ctx: &Ctx,
    instances: &[Instance],
    lines: &[String],
    tables: &[ConnectionTable],
) -> Result<Vec<Connection>, String> {
    let mut connections = Vec::new();
    // (from, to, gain, offset, where from is written, where to is written)
    let mut specs = Vec::new();
    for (k, c) in lines.iter().enumerate() {
        let at = format!("connections.{k}");
        let (f, t) = parse_arrow(c).map_err(|e| ctx.err(&at, e))?;
        specs.push((f, t, None, 0.0, at.clone(), at));
    }
    for (k, c) in tables.iter().enumerate() {
        let (f, t) = (c.from.clone(), c.to.clone());
        specs.push((
            f,
            t,
            c.gain,
            c.offset,
            format!("connection.{k}.from"),
            format!("connection.{k}.to"),
        ));
    }
    for (from, to, gain, offset, from_at, to_at) in specs {
        let label = format!("{from} -> {to}");
        let (fi, fv) = resolve(ctx, instances, &from, &from_at)?;
        let (ti, tv) = resolve(ctx, instances, &to, &to_at)?;
        let fvar = &instances[fi].fmu.md().model_variables.variables[fv];
        let tvar = &instances[ti].fmu.md().model_variables.variables[tv];
        if !matches!(fvar.causality.as_str(), "output") {
            return Err(ctx.err(
                &from_at,
                format!("{label}: {from} is a {}, not an output", fvar.causality),
            ));
        }
        if tvar.causality != "input" {
            return Err(ctx.err(
                &to_at,
                format!("{label}: {to} is a {}, not an input", tvar.causality),
            ));
        }
        let types = (fvar.ty(), tvar.ty());
        let discrete = |t: Type| matches!(t, Type::Integer | Type::Boolean | Type::Enumeration);
        if types.0 != types.1 && !(discrete(types.0) && types.1 == Type::Real) {
            return Err(ctx.err(
                &to_at,
                format!(
                    "{label}: type mismatch ({:?} -> {:?}); connect equal types (String to String \
                     included), or an Integer, Boolean or Enumeration output to a Real input",
                    types.0, types.1
                ),
            ));
        }
        if types.1 != Type::Real && (gain.is_some_and(|g| g != 1.0) || offset != 0.0) {
            return Err(ctx.err(
                &to_at,
                format!(
                    "{label}: a {:?} input takes its source's value as it is (no gain or offset)",
                    types.1
                ),
            ));
        }
        if gain.is_none() && fvar.unit() != tvar.unit() {
            return Err(ctx.err(
                &to_at,
                format!("{label}: unit mismatch ({:?} -> {:?}); give an explicit conversion with a [[connection]] gain", fvar.unit(), tvar.unit()),
            ));
        }
        let (gain, offset) = (gain.unwrap_or(1.0), offset);
        if !gain.is_finite() || !offset.is_finite() {
            return Err(ctx.err(&to_at, format!("{label}: gain and offset must be finite")));
        }
        let to_key = (ti, tvar.value_reference);
        if let Some(other) = connections
            .iter()
            .find(|c: &&Connection| c.to == to_key && c.types.1 == types.1)
        {
            return Err(ctx.err(
                &to_at,
                format!("{to} is driven twice: by {} and by {from}", other.label),
            ));
        }
        connections.push(Connection {
            from: (fi, fvar.value_reference),
            to: to_key,
            types,
            gain,
            offset,
            label,
        });
    }
    Ok(connections)
}

/// `"a.x -> b.u"` → ("a.x", "b.u").
pub(super) fn parse_arrow(s: &str) -> Result<(String, String), String> {
    let (a, b) = s.split_once("->").ok_or_else(|| {
        format!("connection {s:?} is not of the form \"instance.output -> instance.input\"")
    })?;
    Ok((a.trim().to_string(), b.trim().to_string()))
}
