//! Where each key and value of a TOML file is, from the parser's own spans: error messages
//! name the line of the offending key or value exactly — never a comment or the first textual
//! match elsewhere in the file.
//!
//! Paths are the dotted key paths of the document, with array items by index:
//! `simulation.step`, `fmus.bit.start.law`, `connections.3`, `delay.0.to`.

use std::collections::HashMap;
use toml::de::{DeTable, DeValue};

#[derive(Default)]
pub struct TomlLines {
    /// Path → (line of its key, line of its value); 1-based. Array items have no key: both
    /// are the item's line.
    at: HashMap<String, (usize, usize)>,
}

impl TomlLines {
    /// Spans of `text`; a text that does not parse gives an empty map (the deserializer then
    /// reports the syntax error with its own position).
    pub fn new(text: &str) -> Self {
        let mut me = TomlLines::default();
        if let Ok(doc) = DeTable::parse(text) {
            let starts: Vec<usize> = std::iter::once(0)
                .chain(text.match_indices('\n').map(|(i, _)| i + 1))
                .collect();
            let line = |offset: usize| starts.partition_point(|&s| s <= offset);
            me.walk_table(doc.get_ref(), "", &line);
        }
        me
    }

    fn walk_table(&mut self, t: &DeTable, prefix: &str, line: &dyn Fn(usize) -> usize) {
        for (k, v) in t {
            let path = join(prefix, k.get_ref());
            let lines = (line(k.span().start), line(v.span().start));
            self.at.entry(path.clone()).or_insert(lines);
            self.walk_value(v.get_ref(), &path, line);
        }
    }

    fn walk_value(&mut self, v: &DeValue, path: &str, line: &dyn Fn(usize) -> usize) {
        match v {
            DeValue::Table(t) => self.walk_table(t, path, line),
            DeValue::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    let p = join(path, &i.to_string());
                    let l = line(item.span().start);
                    self.at.entry(p.clone()).or_insert((l, l));
                    self.walk_value(item.get_ref(), &p, line);
                }
            }
            _ => {}
        }
    }

    /// Line of the key at `path` (for a table: its header), if the file has it.
    pub fn key(&self, path: &str) -> Option<usize> {
        self.at.get(path).map(|&(k, _)| k)
    }

    /// Line of the value at `path`, if the file has it.
    pub fn value(&self, path: &str) -> Option<usize> {
        self.at.get(path).map(|&(_, v)| v)
    }
}

fn join(prefix: &str, k: &str) -> String {
    if prefix.is_empty() {
        k.to_string()
    } else {
        format!("{prefix}.{k}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_values_headers_and_array_items_have_their_own_lines() {
        let text = "# step = 1 in a comment\n\
                    connections = [\n  \"a.y -> b.u\",  # step\n  \"b.y -> a.u\",\n]\n\
                    \n[simulation]\n# stop is below\nstop = 5.0\nstep = 1e-3\n\
                    [[delay]]\nfrom = \"a.y\"\n[[delay]]\nfrom = \"b.y\"\nto = \"a.u\"\n\
                    [fmus.bit]\npath = \"x.fmu\"\n[fmus.bit.start]\nlaw = 0\n";
        let l = TomlLines::new(text);
        assert_eq!(l.key("simulation.stop"), Some(9));
        assert_eq!(l.key("simulation.step"), Some(10));
        assert_eq!(l.key("simulation"), Some(7));
        assert_eq!(l.value("connections.0"), Some(3));
        assert_eq!(l.value("connections.1"), Some(4));
        assert_eq!(l.key("connections"), Some(2));
        assert_eq!(l.key("delay.1.to"), Some(15));
        assert_eq!(l.key("delay.0.from"), Some(12));
        assert_eq!(l.key("fmus.bit.start.law"), Some(19));
        assert_eq!(l.key("fmus.bit.path"), Some(17));
        assert_eq!(l.key("simulation.every"), None);
    }

    #[test]
    fn broken_text_gives_no_lines_and_no_panic() {
        let l = TomlLines::new("[simulation\nstop = ");
        assert_eq!(l.key("simulation"), None);
    }
}
