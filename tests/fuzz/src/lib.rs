//! drillcosim's own fuzzing, on stable Rust: each target feeds mutants of a seed corpus (the
//! shipped scenarios, modelDescriptions, FMUs, their binaries and serialized FMU states) to one
//! of the input paths a user or importer can reach, and must return — an `Ok` or a clear `Err`
//! — never panic, crash or hang. proptest generates the mutations, shrinks a failure to a
//! minimal edit list and records it in `proptest-regressions/` so it is replayed forever after.
//!
//! `cargo test --release -p drillcosim_fuzz` runs a short round of every target (CI);
//! `scripts/fuzz.sh [cases]` a long one (the README says how long).

use proptest::prelude::*;
use std::path::{Path, PathBuf};

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// One edit of a seed; positions are taken modulo the current length.
#[derive(Clone, Debug)]
pub enum Edit {
    FlipBit(usize, u8),
    SetByte(usize, u8),
    /// Inserts bytes (a slice of interesting values: separators, quotes, digits, NUL, 0xff).
    Insert(usize, Vec<u8>),
    Delete(usize, usize),
    /// Copies a chunk of the seed over another place (keeps tokens the grammar knows).
    Duplicate(usize, usize, usize),
    Truncate(usize),
}

const INTERESTING: &[u8] = b"\0\xff\x7f=[]{}\"'.,-+eE0123456789\n#<>/&;:inanf ";

fn edit() -> impl Strategy<Value = Edit> {
    let byte = prop_oneof![any::<u8>(), proptest::sample::select(INTERESTING)];
    prop_oneof![
        4 => (any::<usize>(), 0u8..8).prop_map(|(p, b)| Edit::FlipBit(p, b)),
        3 => (any::<usize>(), byte.clone()).prop_map(|(p, b)| Edit::SetByte(p, b)),
        3 => (any::<usize>(), proptest::collection::vec(byte, 1..8)).prop_map(|(p, v)| Edit::Insert(p, v)),
        2 => (any::<usize>(), 1usize..64).prop_map(|(p, n)| Edit::Delete(p, n)),
        2 => (any::<usize>(), any::<usize>(), 1usize..64).prop_map(|(a, b, n)| Edit::Duplicate(a, b, n)),
        1 => any::<usize>().prop_map(Edit::Truncate),
    ]
}

/// A seed from `corpus` with up to `max_edits` edits applied.
pub fn mutant(corpus: Vec<Vec<u8>>, max_edits: usize) -> impl Strategy<Value = Vec<u8>> {
    assert!(!corpus.is_empty(), "empty seed corpus");
    (
        proptest::sample::select(corpus),
        proptest::collection::vec(edit(), 0..=max_edits),
    )
        .prop_map(|(seed, edits)| apply(seed, &edits))
}

pub fn apply(mut b: Vec<u8>, edits: &[Edit]) -> Vec<u8> {
    for e in edits {
        let n = b.len();
        match e {
            Edit::FlipBit(p, bit) if n > 0 => b[p % n] ^= 1 << bit,
            Edit::SetByte(p, x) if n > 0 => b[p % n] = *x,
            Edit::Insert(p, v) => {
                let at = if n == 0 { 0 } else { p % (n + 1) };
                b.splice(at..at, v.iter().copied());
            }
            Edit::Delete(p, k) if n > 0 => {
                let at = p % n;
                b.drain(at..(at + k).min(n));
            }
            Edit::Duplicate(from, to, k) if n > 0 => {
                let (f, t) = (from % n, to % n);
                let chunk: Vec<u8> = b[f..(f + k).min(n)].to_vec();
                let end = (t + chunk.len()).min(n);
                b[t..end].copy_from_slice(&chunk[..end - t]);
            }
            Edit::Truncate(p) if n > 0 => b.truncate(p % n),
            _ => {}
        }
    }
    b
}

fn files(dir: &Path, ext: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    v.retain(|p| p.extension().is_some_and(|e| e == ext));
    v.sort();
    v
}

pub fn dist() -> PathBuf {
    let d = root().join("dist/fmi2");
    assert!(
        d.is_dir(),
        "{} missing: run scripts/build_fmus.sh",
        d.display()
    );
    d
}

/// The shipped scenarios, their FMU paths made absolute (so a mutant loads from anywhere).
pub fn scenario_corpus() -> Vec<Vec<u8>> {
    let dist = dist().canonicalize().unwrap();
    files(&root().join("scenarios"), "toml")
        .iter()
        .map(|p| {
            std::fs::read_to_string(p)
                .unwrap()
                .replace("\"../dist/fmi2/", &format!("\"{}/", dist.display()))
                .into_bytes()
        })
        .collect()
}

pub fn model_description_corpus() -> Vec<Vec<u8>> {
    let mut v: Vec<PathBuf> = files(&root().join("modelDescriptions"), "xml");
    v.extend(files(&root().join("modelDescriptions/fmi3"), "xml"));
    v.push(root().join("master/tests/third_party/modelDescription.xml"));
    v.push(root().join("master/tests/fmi3_arrays/modelDescription.xml"));
    v.iter().map(|p| std::fs::read(p).unwrap()).collect()
}

pub fn fmu_corpus() -> Vec<Vec<u8>> {
    let mut v = files(&dist(), "fmu");
    v.extend(files(&dist().with_file_name("fmi3"), "fmu"));
    v.iter().map(|p| std::fs::read(p).unwrap()).collect()
}

/// The linux64 binaries inside the shipped FMI 2.0 FMUs (the FMI 3.0 ones carry the same).
pub fn shared_library_corpus() -> Vec<Vec<u8>> {
    fmu_corpus()
        .into_iter()
        .filter_map(|bytes| {
            let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
            let name = (0..z.len())
                .map(|i| z.by_index(i).unwrap().name().unwrap().to_string())
                .find(|n| n.starts_with("binaries/linux64/"))?;
            let mut so = Vec::new();
            std::io::Read::read_to_end(&mut z.by_name(&name).unwrap(), &mut so).unwrap();
            Some(so)
        })
        .collect()
}

/// Target: a scenario file. Written to a temporary file and loaded (parsed, resolved, FMUs
/// opened); `Ok` or an error naming the file.
pub fn scenario(text: &[u8], dir: &Path) -> Result<(), String> {
    let p = dir.join("fuzz.toml");
    std::fs::write(&p, text).unwrap();
    match drillcosim::scenario::load(&p) {
        Ok(_) => Ok(()),
        Err(e) if e.contains("fuzz.toml") => Err(e),
        Err(e) => panic!("an error that does not name the scenario: {e}"),
    }
}

/// Target: modelDescription.xml text.
pub fn model_description(xml: &[u8]) -> Result<(), String> {
    let text = String::from_utf8_lossy(xml);
    drillcosim::model_description::ModelDescription::parse(&text, "fuzz.xml").map(|_| ())
}

/// Target: a .fmu archive, unpacked and checked up to (not including) loading its binary.
pub fn fmu_archive(bytes: &[u8], dir: &Path) -> Result<(), String> {
    let p = dir.join("fuzz.fmu");
    std::fs::write(&p, bytes).unwrap();
    let f = drillcosim::fmu_file::FmuFile::open(&p)?;
    if let Some(cs) = &f.description.co_simulation {
        let bin = f.binary(&cs.model_identifier)?;
        drillcosim::binary_check::check_shared_library(&bin)?;
    }
    Ok(())
}

/// Target: a shared library as the loader defence sees it.
pub fn shared_library(bytes: &[u8], dir: &Path) -> Result<(), String> {
    let p = dir.join("fuzz.so");
    std::fs::write(&p, bytes).unwrap();
    drillcosim::binary_check::check_shared_library(&p)
}
