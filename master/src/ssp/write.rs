//! Writing a scenario as an SSP 1.0 package: `SystemStructure.ssd`, the FMUs in `resources/`,
//! one `resources/<instance>.ssv` per instance with start values, and the master-only settings
//! (step, algorithm, delays, constraints, output) as the `com.drillcosim.scenario` annotation.

use super::xml::{self, escape, escape_text, SSC, SSD, SSV};
use super::{ANNOTATION_KEYS, ANNOTATION_NS, ANNOTATION_TYPE};
use crate::model_description::{ScalarVariable, Type};
use crate::scenario::Plan;
use std::io::Write;
use std::path::{Path, PathBuf};

fn num(x: f64) -> String {
    ryu::Buffer::new().format(x).to_string()
}

fn type_name(t: Type) -> &'static str {
    match t {
        Type::Real => "Real",
        Type::Integer => "Integer",
        Type::Boolean => "Boolean",
        Type::String => "String",
        Type::Enumeration => "Enumeration",
    }
}

/// The variable of instance `i` with value reference `vr` and type `ty`, preferring the
/// given causality (aliases share a value reference).
fn var<'a>(plan: &'a Plan, i: usize, vr: u32, ty: Type, causality: &str) -> &'a ScalarVariable {
    let vars = &plan.instances[i].fmu.md().model_variables.variables;
    let mut matching = vars
        .iter()
        .filter(|v| v.value_reference == vr && v.ty() == ty);
    let first = matching.clone().next();
    matching
        .find(|v| v.causality == causality)
        .or(first)
        .expect("a resolved plan refers to variables of its FMUs")
}

/// The master-only part of the scenario file: what the SSD cannot say.
fn annotation(raw: &toml::Table) -> toml::Table {
    let mut out = toml::Table::new();
    for key in ANNOTATION_KEYS {
        let Some(v) = raw.get(*key) else { continue };
        let mut v = v.clone();
        if let toml::Value::Table(t) = &mut v {
            match *key {
                "simulation" => {
                    t.remove("start");
                    t.remove("stop");
                }
                "output" => {
                    t.remove("file");
                }
                _ => {}
            }
            if t.is_empty() {
                continue;
            }
        }
        out.insert(key.to_string(), v);
    }
    out
}

/// Unit definitions of an FMU's modelDescription.xml: name → `<ssc:BaseUnit .../>` attributes.
fn unit_definitions(root: &Path) -> Result<Vec<(String, String)>, String> {
    let file = root.join("modelDescription.xml");
    let text = std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
    let md = xml::parse(&text, &file.display().to_string())?;
    let mut out = Vec::new();
    for defs in md.children.iter().filter(|c| c.local == "UnitDefinitions") {
        for u in defs.children.iter().filter(|c| c.local == "Unit") {
            let Some(name) = u.attr("name") else { continue };
            let mut attrs = String::new();
            if let Some(b) = u.children.iter().find(|c| c.local == "BaseUnit") {
                for key in [
                    "kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset",
                ] {
                    if let Some(v) = b.attr(key) {
                        attrs.push_str(&format!(" {key}=\"{}\"", escape(v)));
                    }
                }
            }
            out.push((name.to_string(), attrs));
        }
    }
    Ok(out)
}

/// The FMI 3.0 structural parameters the scenario gives an instance: (name, value).
fn sizes_of(inst: &crate::scenario::Instance) -> Vec<(String, u64)> {
    inst.fmu
        .md()
        .structural
        .iter()
        .filter(|p| p.given)
        .map(|p| (p.name.clone(), p.value))
        .collect()
}

/// Whether the instance has start values for a parameter set.
fn has_parameters(inst: &crate::scenario::Instance) -> bool {
    !inst.starts.is_empty() || !inst.text_starts.is_empty() || !sizes_of(inst).is_empty()
}

fn ssv(
    name: &str,
    sizes: &[(String, u64)],
    starts: &[(ScalarVariable, f64)],
    texts: &[(ScalarVariable, String)],
) -> String {
    let mut s = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssv:ParameterSet xmlns:ssv=\"{SSV}\" version=\"1.0\" name=\"{}\">\n  <ssv:Parameters>\n",
        escape(name)
    );
    // Structural parameters (FMI 3.0 UInt64) first, as ssv:Integer: they size the arrays the
    // other parameters may name.
    for (p, x) in sizes {
        s.push_str(&format!(
            "    <ssv:Parameter name=\"{}\"><ssv:Integer value=\"{x}\"/></ssv:Parameter>\n",
            escape(p)
        ));
    }
    for (v, x) in starts {
        let body = match v.ty() {
            Type::Real if v.unit().is_empty() => format!("<ssv:Real value=\"{}\"/>", num(*x)),
            Type::Real => format!(
                "<ssv:Real value=\"{}\" unit=\"{}\"/>",
                num(*x),
                escape(v.unit())
            ),
            Type::Integer | Type::Enumeration => {
                format!("<ssv:Integer value=\"{}\"/>", *x as i64)
            }
            Type::Boolean => format!("<ssv:Boolean value=\"{}\"/>", *x != 0.0),
            Type::String => unreachable!("scenario start values are numbers"),
        };
        s.push_str(&format!(
            "    <ssv:Parameter name=\"{}\">{body}</ssv:Parameter>\n",
            escape(&v.name)
        ));
    }
    for (v, text) in texts {
        s.push_str(&format!(
            "    <ssv:Parameter name=\"{}\"><ssv:String value=\"{}\"/></ssv:Parameter>\n",
            escape(&v.name),
            escape(text)
        ));
    }
    s.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
    s
}

/// `scenario.toml` → `out` (an .ssp).
pub fn export(scenario: &Path, out: &Path) -> Result<(), String> {
    let plan = crate::scenario::load(scenario)?;
    let text =
        std::fs::read_to_string(scenario).map_err(|e| format!("{}: {e}", scenario.display()))?;
    let raw: toml::Table =
        toml::from_str(&text).map_err(|e| format!("{}: {e}", scenario.display()))?;
    let name = scenario
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "system".into());

    // Resource names of the FMUs: their file names, made unique.
    let mut sources: Vec<(PathBuf, String)> = Vec::new();
    let mut resource = Vec::new();
    for inst in &plan.instances {
        let path = &inst.fmu.file.path;
        let canon = std::fs::canonicalize(path).unwrap_or_else(|_| path.clone());
        let file = path
            .file_name()
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_else(|| format!("{}.fmu", inst.name));
        let r = match sources.iter().find(|(p, _)| *p == canon) {
            Some((_, r)) => r.clone(),
            None => {
                let mut r = format!("resources/{file}");
                if sources.iter().any(|(_, o)| *o == r) {
                    r = format!("resources/{}_{file}", inst.name);
                }
                sources.push((canon, r.clone()));
                r
            }
        };
        resource.push(r);
    }

    // Connectors: connected outputs and inputs, recorded outputs (what another tool records).
    let n = plan.instances.len();
    let mut connectors: Vec<Vec<(&ScalarVariable, &str)>> = vec![Vec::new(); n];
    for c in &plan.connections {
        let from = var(&plan, c.from.0, c.from.1, c.types.0, "output");
        let to = var(&plan, c.to.0, c.to.1, c.types.1, "input");
        for (i, v, kind) in [(c.from.0, from, "output"), (c.to.0, to, "input")] {
            if !connectors[i].iter().any(|(w, _)| w.name == v.name) {
                connectors[i].push((v, kind));
            }
        }
    }
    for r in &plan.recorded {
        let v = var(&plan, r.instance, r.vr, r.ty, "output");
        if v.causality == "output" && !connectors[r.instance].iter().any(|(w, _)| w.name == v.name)
        {
            connectors[r.instance].push((v, "output"));
        }
    }

    // Units used by connectors and parameters, defined as the FMUs define them.
    let mut used: Vec<String> = Vec::new();
    for (i, inst) in plan.instances.iter().enumerate() {
        let vars = connectors[i]
            .iter()
            .map(|(v, _)| *v)
            .chain(inst.starts.iter().map(|(v, _)| v));
        for v in vars {
            if v.ty() == Type::Real && !v.unit().is_empty() && !used.iter().any(|u| u == v.unit()) {
                used.push(v.unit().to_string());
            }
        }
    }
    let mut defs: Vec<(String, String)> = Vec::new();
    for inst in &plan.instances {
        for (u, attrs) in unit_definitions(inst.fmu.file.root())? {
            if used.contains(&u) && !defs.iter().any(|(d, _)| *d == u) {
                defs.push((u, attrs));
            }
        }
    }
    defs.sort();

    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<ssd:SystemStructureDescription xmlns:ssc=\"{SSC}\" xmlns:ssd=\"{SSD}\" xmlns:ssv=\"{SSV}\" version=\"1.0\" name=\"{}\" generationTool=\"drillcosim {}\">\n",
        escape(&name),
        env!("CARGO_PKG_VERSION")
    ));
    s.push_str(&format!("  <ssd:System name=\"{}\"", escape(&name)));
    if !plan.description.is_empty() {
        s.push_str(&format!(" description=\"{}\"", escape(&plan.description)));
    }
    s.push_str(">\n    <ssd:Elements>\n");
    for (i, inst) in plan.instances.iter().enumerate() {
        s.push_str(&format!(
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\" implementation=\"CoSimulation\">\n",
            escape(&inst.name),
            escape(&resource[i])
        ));
        if !connectors[i].is_empty() {
            s.push_str("        <ssd:Connectors>\n");
            for (v, kind) in &connectors[i] {
                let ty = match v.ty() {
                    Type::Real if !v.unit().is_empty() => {
                        format!("<ssc:Real unit=\"{}\"/>", escape(v.unit()))
                    }
                    // An ssc:Enumeration needs an ssd:Enumerations entry: no type element.
                    Type::Enumeration => String::new(),
                    t => format!("<ssc:{}/>", type_name(t)),
                };
                s.push_str(&format!(
                    "          <ssd:Connector name=\"{}\" kind=\"{kind}\">{ty}</ssd:Connector>\n",
                    escape(&v.name)
                ));
            }
            s.push_str("        </ssd:Connectors>\n");
        }
        if has_parameters(inst) {
            s.push_str(&format!(
                "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding type=\"application/x-ssp-parameter-set\" source=\"resources/{}.ssv\"/>\n        </ssd:ParameterBindings>\n",
                escape(&inst.name)
            ));
        }
        s.push_str("      </ssd:Component>\n");
    }
    s.push_str("    </ssd:Elements>\n");
    if !plan.connections.is_empty() {
        s.push_str("    <ssd:Connections>\n");
        for c in &plan.connections {
            let from = var(&plan, c.from.0, c.from.1, c.types.0, "output");
            let to = var(&plan, c.to.0, c.to.1, c.types.1, "input");
            let mut attrs = format!(
                "startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"",
                escape(&plan.instances[c.from.0].name),
                escape(&from.name),
                escape(&plan.instances[c.to.0].name),
                escape(&to.name)
            );
            let units_differ = from.unit() != to.unit();
            if units_differ {
                // The scenario's explicit gain is the whole conversion.
                attrs.push_str(" suppressUnitConversion=\"true\"");
            }
            if c.gain == 1.0 && c.offset == 0.0 && !units_differ {
                s.push_str(&format!("      <ssd:Connection {attrs}/>\n"));
            } else {
                s.push_str(&format!(
                    "      <ssd:Connection {attrs}><ssc:LinearTransformation factor=\"{}\" offset=\"{}\"/></ssd:Connection>\n",
                    num(c.gain),
                    num(c.offset)
                ));
            }
        }
        s.push_str("    </ssd:Connections>\n");
    }
    s.push_str("  </ssd:System>\n");
    if !defs.is_empty() {
        s.push_str("  <ssd:Units>\n");
        for (u, attrs) in &defs {
            s.push_str(&format!(
                "    <ssc:Unit name=\"{}\"><ssc:BaseUnit{attrs}/></ssc:Unit>\n",
                escape(u)
            ));
        }
        s.push_str("  </ssd:Units>\n");
    }
    s.push_str(&format!(
        "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\"/>\n",
        num(plan.sim.start),
        num(plan.sim.stop)
    ));
    let extra = annotation(&raw);
    if !extra.is_empty() {
        let body = toml::to_string(&extra)
            .map_err(|e| format!("{}: cannot write the annotation: {e}", scenario.display()))?;
        s.push_str(&format!(
            "  <ssd:Annotations>\n    <ssc:Annotation type=\"{ANNOTATION_TYPE}\">\n      <dc:Scenario xmlns:dc=\"{ANNOTATION_NS}\">\n{}</dc:Scenario>\n    </ssc:Annotation>\n  </ssd:Annotations>\n",
            escape_text(&body)
        ));
    }
    s.push_str("</ssd:SystemStructureDescription>\n");

    write_zip(out, &s, &plan, &resource)
}

fn write_zip(out: &Path, ssd: &str, plan: &Plan, resource: &[String]) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", out.display());
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| err(&e))?;
    }
    let file = std::fs::File::create(out).map_err(|e| err(&e))?;
    let mut zip = zip::ZipWriter::new(file);
    let deflated = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let stored =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    zip.start_file(super::read::SSD_NAME, deflated)
        .map_err(|e| err(&e))?;
    zip.write_all(ssd.as_bytes()).map_err(|e| err(&e))?;
    let mut written: Vec<&str> = Vec::new();
    for (i, inst) in plan.instances.iter().enumerate() {
        if !written.contains(&resource[i].as_str()) {
            let bytes = std::fs::read(&inst.fmu.file.path)
                .map_err(|e| format!("{}: {e}", inst.fmu.file.path.display()))?;
            zip.start_file(resource[i].as_str(), stored)
                .map_err(|e| err(&e))?;
            zip.write_all(&bytes).map_err(|e| err(&e))?;
            written.push(&resource[i]);
        }
        if has_parameters(inst) {
            zip.start_file(format!("resources/{}.ssv", inst.name), deflated)
                .map_err(|e| err(&e))?;
            zip.write_all(
                ssv(&inst.name, &sizes_of(inst), &inst.starts, &inst.text_starts).as_bytes(),
            )
            .map_err(|e| err(&e))?;
        }
    }
    zip.finish().map_err(|e| err(&e))?;
    Ok(())
}
