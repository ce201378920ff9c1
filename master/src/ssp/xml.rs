//! A small element tree over quick-xml's namespace-aware reader, for the SSP files: every
//! element keeps its namespace, its local name, its attributes, its text and the line it starts
//! on, so messages can name `file:line` and the element at fault.

use quick_xml::events::Event;
use quick_xml::name::ResolveResult;
use quick_xml::NsReader;

pub const SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub const SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub const SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
pub const SSM: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterMapping";
pub const SSB: &str = "http://ssp-standard.org/SSP1/SystemStructureSignalDictionary";

#[derive(Clone, Debug, Default)]
pub struct Element {
    /// Namespace URI ("" when unbound).
    pub ns: String,
    pub local: String,
    /// Attributes without a namespace prefix: (name, value), in document order.
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Element>,
    /// Character data directly inside the element (text and CDATA, entities resolved).
    pub text: String,
    /// 1-based line of the start tag.
    pub line: usize,
}

impl Element {
    /// `ssd:Component` style name for messages (the conventional prefix of its namespace).
    pub fn qname(&self) -> String {
        let prefix = match self.ns.as_str() {
            SSD => "ssd:",
            SSC => "ssc:",
            SSV => "ssv:",
            SSM => "ssm:",
            SSB => "ssb:",
            "" => "",
            _ => return format!("{{{}}}{}", self.ns, self.local),
        };
        format!("{prefix}{}", self.local)
    }

    pub fn is(&self, ns: &str, local: &str) -> bool {
        self.ns == ns && self.local == local
    }

    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    /// The first child `ns:local`.
    pub fn child(&self, ns: &str, local: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.is(ns, local))
    }
}

/// Parses `text` (the contents of `file`, named in messages) into its root element.
pub fn parse(text: &str, file: &str) -> Result<Element, String> {
    let line_of = |offset: u64| -> usize {
        let end = (offset as usize).min(text.len());
        1 + text.as_bytes()[..end]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
    };
    let mut reader = NsReader::from_str(text);
    reader.config_mut().check_end_names = true;
    let mut stack: Vec<Element> = Vec::new();
    let mut root: Option<Element> = None;
    loop {
        let before = reader.buffer_position();
        let (ns, event) = match reader.read_resolved_event() {
            Ok((ns, event)) => {
                let ns = match ns {
                    ResolveResult::Bound(n) => Ok(n.as_ref().to_string()),
                    ResolveResult::Unbound => Ok(String::new()),
                    ResolveResult::Unknown(p) => Err(p),
                };
                (ns, event)
            }
            Err(e) => {
                return Err(format!(
                    "{file}:{}: not well-formed XML: {e}",
                    line_of(reader.error_position())
                ))
            }
        };
        let ns = ns.map_err(|p| {
            format!(
                "{file}:{}: namespace prefix {p:?} is not declared",
                line_of(before)
            )
        })?;
        match event {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let mut el = Element {
                    ns,
                    local: e.local_name().as_ref().to_string(),
                    line: line_of(before),
                    ..Default::default()
                };
                for a in e.attributes() {
                    let a = a.map_err(|err| {
                        format!("{file}:{}: bad attribute: {err}", line_of(before))
                    })?;
                    let key = a.key;
                    if key.prefix().is_some() {
                        continue; // xmlns:* declarations and namespaced attributes
                    }
                    let name = key.as_ref().to_string();
                    if name == "xmlns" {
                        continue;
                    }
                    let value = a
                        .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                        .map_err(|err| {
                            format!(
                                "{file}:{}: attribute {name} of <{}>: {err}",
                                line_of(before),
                                el.local
                            )
                        })?
                        .into_owned();
                    el.attrs.push((name, value));
                }
                if matches!(event, Event::Empty(_)) {
                    attach(&mut stack, &mut root, el);
                } else {
                    stack.push(el);
                }
            }
            Event::End(_) => {
                let el = stack
                    .pop()
                    .ok_or_else(|| format!("{file}:{}: unexpected end tag", line_of(before)))?;
                attach(&mut stack, &mut root, el);
            }
            Event::Text(t) => {
                if let Some(top) = stack.last_mut() {
                    top.text.push_str(&t.xml10_content());
                }
            }
            Event::CData(t) => {
                if let Some(top) = stack.last_mut() {
                    top.text.push_str(&t.into_inner());
                }
            }
            Event::GeneralRef(r) => {
                let ch = match r.resolve_char_ref() {
                    Ok(Some(c)) => c.to_string(),
                    _ => match &*r {
                        "amp" => "&".into(),
                        "lt" => "<".into(),
                        "gt" => ">".into(),
                        "quot" => "\"".into(),
                        "apos" => "'".into(),
                        other => {
                            return Err(format!(
                                "{file}:{}: unknown entity &{other};",
                                line_of(before)
                            ))
                        }
                    },
                };
                if let Some(top) = stack.last_mut() {
                    top.text.push_str(&ch);
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if let Some(open) = stack.last() {
        return Err(format!(
            "{file}:{}: <{}> is never closed",
            open.line,
            open.qname()
        ));
    }
    root.ok_or_else(|| format!("{file}: no root element"))
}

fn attach(stack: &mut [Element], root: &mut Option<Element>, el: Element) {
    match stack.last_mut() {
        Some(parent) => parent.children.push(el),
        None => {
            if root.is_none() {
                *root = Some(el)
            }
        }
    }
}

/// `&`, `<`, `>` escaped for character data.
pub fn escape_text(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// `&`, `<`, `>`, `"` escaped for attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn namespaces_lines_text_and_entities() {
        let text = "<?xml version=\"1.0\"?>\n<a:Root xmlns:a=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" x=\"1 &amp; 2\">\n  <b xmlns=\"urn:x\">t &lt; u<![CDATA[ & v]]></b>\n  <a:Empty/>\n</a:Root>\n";
        let r = parse(text, "f.ssd").unwrap();
        assert!(r.is(SSD, "Root"));
        assert_eq!(r.qname(), "ssd:Root");
        assert_eq!(r.attr("x"), Some("1 & 2"));
        assert_eq!(r.line, 2);
        assert_eq!(r.children[0].ns, "urn:x");
        assert_eq!(r.children[0].text, "t < u & v");
        assert_eq!(r.children[0].line, 3);
        assert!(r.children[1].is(SSD, "Empty"));
        assert_eq!(r.children[1].line, 4);
    }

    #[test]
    fn broken_xml_names_file_and_line() {
        let e = parse("<a>\n<b>\n</a>\n", "x.ssd").unwrap_err();
        assert!(e.starts_with("x.ssd:3:"), "{e}");
        let e = parse("<a>\n<b x=1/>\n</a>", "x.ssd").unwrap_err();
        assert!(e.starts_with("x.ssd:2:"), "{e}");
        let e = parse("<p:a>\n</p:a>", "x.ssd").unwrap_err();
        assert!(e.contains("prefix"), "{e}");
        let e = parse("<a>\n<b>", "x.ssd").unwrap_err();
        assert!(e.contains("x.ssd:"), "{e}");
    }
}
