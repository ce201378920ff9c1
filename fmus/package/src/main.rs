//! Packages every FMU twice from one shared library per platform: `dist/fmi2/<Model>.fmu`
//! (FMI 2.0, `binaries/linux64/<Model>.so` and `binaries/win64/<Model>.dll`) and
//! `dist/fmi3/<Model>.fmu` (FMI 3.0, `binaries/x86_64-linux/<Model>.so` and
//! `binaries/x86_64-windows/<Model>.dll`), each with its modelDescription.xml and
//! documentation/index.html. Run through `scripts/build_fmus.sh`, which builds the Linux shared
//! libraries and cross-compiles the Windows DLLs (x86_64-pc-windows-gnu, MinGW-w64) first.
//!
//! Before it ships a binary the packager checks it ([`binary`]): both must export every FMI
//! function of the interfaces the modelDescription declares, and the DLL may import only DLLs
//! that Windows ships; a binary that fails is not packaged and the run fails, naming what is
//! missing. `fmu_package --check BINARY MODELDESCRIPTION.xml` runs the same check on one file.
//!
//! The FMUs are the crates `fmus/<model>/fmu/`. Each shared library reports the
//! modelDescription.xml of each version generated from its own variable table
//! (`drillcosim_model_description`, `drillcosim_model_description_fmi3`), which must equal the
//! committed `modelDescriptions/<Model>.xml` and `modelDescriptions/fmi3/<Model>.xml`:
//! `--write-descriptions` regenerates those files, any other run fails on a difference. So the
//! XML shipped, the XML committed and the binary can never disagree.

mod binary;

use std::ffi::{c_char, CStr};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// One FMU crate: its shared library and its documentation folder (README.md, and the
/// default experiment's plot `default_experiment.png` once `scripts/document_fmus.sh` made it).
struct Fmu {
    library: PathBuf,
    /// The same crate cross-compiled for x86_64-pc-windows-gnu.
    windows: PathBuf,
    doc: PathBuf,
    /// The model's main binary (`fmu/`), whose default experiment the plot shows; false for a
    /// variant (`fmu_<variant>/`).
    main: bool,
}

const PLOT: &str = "default_experiment.png";

fn root() -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    p.canonicalize().unwrap_or(p)
}

/// The `name = "..."` of a Cargo.toml's [package].
fn package_name(manifest: &Path) -> Result<String, String> {
    let text =
        std::fs::read_to_string(manifest).map_err(|e| format!("{}: {e}", manifest.display()))?;
    text.lines()
        .find_map(|l| {
            l.trim()
                .strip_prefix("name = \"")?
                .strip_suffix('"')
                .map(str::to_owned)
        })
        .ok_or_else(|| format!("{}: no package name", manifest.display()))
}

/// The target triple of the Windows DLLs (`cargo build --target`, its folder under target/).
const WINDOWS_TARGET: &str = "x86_64-pc-windows-gnu";

fn discover(lib_dir: &Path, windows_dir: &Path) -> Result<Vec<Fmu>, String> {
    let mut out = Vec::new();
    let fmus = root().join("fmus");
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(&fmus)
        .map_err(|e| format!("{}: {e}", fmus.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("fmu/Cargo.toml").is_file())
        .collect();
    dirs.sort();
    for dir in dirs {
        // `fmu/` is the model's main binary; `fmu_<variant>/` (e.g. fmu_n4, fmu_p50) are
        // binaries of the same model with another structural size, sharing its documentation.
        let mut crates: Vec<PathBuf> = std::fs::read_dir(&dir)
            .map_err(|e| format!("{}: {e}", dir.display()))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                let name = p.file_name().map(|n| n.to_string_lossy().into_owned());
                name.is_some_and(|n| n == "fmu" || n.starts_with("fmu_"))
                    && p.join("Cargo.toml").is_file()
            })
            .collect();
        crates.sort();
        for c in crates {
            let lib = package_name(&c.join("Cargo.toml"))?;
            out.push(Fmu {
                library: lib_dir.join(format!("lib{lib}.so")),
                windows: windows_dir.join(format!("{lib}.dll")),
                doc: dir.clone(),
                main: c.ends_with("fmu"),
            });
        }
    }
    Ok(out)
}

/// One FMI version's packaging: the library's description symbol, where the committed
/// descriptions live, the output folder and the binaries folder inside the archive.
struct Version {
    symbol: &'static [u8],
    committed: &'static str,
    dist: &'static str,
    platform: &'static str,
    windows_platform: &'static str,
}

const VERSIONS: [Version; 2] = [
    Version {
        symbol: b"drillcosim_model_description",
        committed: "modelDescriptions",
        dist: "dist/fmi2",
        platform: "linux64",
        windows_platform: "win64",
    },
    Version {
        symbol: b"drillcosim_model_description_fmi3",
        committed: "modelDescriptions/fmi3",
        dist: "dist/fmi3",
        platform: "x86_64-linux",
        windows_platform: "x86_64-windows",
    },
];

/// The modelDescription the library generates from its variable table.
fn description_of(library: &Path, symbol: &[u8]) -> Result<String, String> {
    // SAFETY: our own FMU library; loading runs no initialisers beyond Rust's std.
    unsafe {
        let lib = libloading::Library::new(library).map_err(|e| {
            format!(
                "{}: {e} (build the FMU libraries first: scripts/build_fmus.sh)",
                library.display()
            )
        })?;
        let f: libloading::Symbol<unsafe extern "C" fn() -> *const c_char> = lib
            .get(symbol)
            .map_err(|e| format!("{}: {e}", library.display()))?;
        Ok(CStr::from_ptr(f()).to_string_lossy().into_owned())
    }
}

/// The modelIdentifier attribute of the description.
fn model_identifier(xml: &str) -> Result<String, String> {
    let key = "modelIdentifier=\"";
    let start = xml
        .find(key)
        .ok_or("modelDescription has no modelIdentifier")?
        + key.len();
    let end = xml[start..]
        .find('"')
        .ok_or("unterminated modelIdentifier")?;
    Ok(xml[start..start + end].to_string())
}

fn html_page(title: &str, markdown: &str) -> String {
    let parser = pulldown_cmark::Parser::new_ext(markdown, pulldown_cmark::Options::ENABLE_TABLES);
    let mut body = String::new();
    pulldown_cmark::html::push_html(&mut body, parser);
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{title}</title>\
<style>body{{font-family:sans-serif;max-width:60em;margin:auto}}table{{border-collapse:collapse}}\
td,th{{border:1px solid #999;padding:2px 6px}}</style></head><body>\n{body}</body></html>\n"
    )
}

fn package(
    name: &str,
    fmu: &Fmu,
    xml: &str,
    version: &Version,
    out_dir: &Path,
) -> Result<PathBuf, String> {
    let binary =
        std::fs::read(&fmu.library).map_err(|e| format!("{}: {e}", fmu.library.display()))?;
    let dll = std::fs::read(&fmu.windows).map_err(|e| {
        format!(
            "{}: {e} (scripts/build_fmus.sh cross-compiles the Windows DLLs)",
            fmu.windows.display()
        )
    })?;
    let required = binary::required_functions(xml)?;
    for (path, bytes) in [(&fmu.library, &binary), (&fmu.windows, &dll)] {
        binary::check(bytes, &required).map_err(|e| {
            format!(
                "{name} ({}): refusing to package {}: {e}",
                version.dist,
                path.display()
            )
        })?;
    }
    let readme = fmu.doc.join("README.md");
    let doc = std::fs::read_to_string(&readme).map_err(|e| format!("{}: {e}", readme.display()))?;
    let html = html_page(name, &doc);
    let plot = std::fs::read(fmu.doc.join(PLOT)).unwrap_or_default();
    let out = out_dir.join(format!("{name}.fmu"));
    let file = std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut entries: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/{}/{name}.so", version.platform), &binary),
        (
            format!("binaries/{}/{name}.dll", version.windows_platform),
            &dll,
        ),
        ("documentation/index.html".into(), html.as_bytes()),
    ];
    if !plot.is_empty() {
        entries.push((format!("documentation/{PLOT}"), &plot));
    }
    for (path, data) in entries.iter() {
        zip.start_file(path.as_str(), opts)
            .map_err(|e| e.to_string())?;
        zip.write_all(data).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(out)
}

/// `--check BINARY MODELDESCRIPTION`: the packager's check of one binary.
fn check_one(binary_path: &str, description: &str) -> Result<(), String> {
    let xml = std::fs::read_to_string(description).map_err(|e| format!("{description}: {e}"))?;
    let bytes = std::fs::read(binary_path).map_err(|e| format!("{binary_path}: {e}"))?;
    let required = binary::required_functions(&xml).map_err(|e| format!("{description}: {e}"))?;
    binary::check(&bytes, &required).map_err(|e| format!("{binary_path}: {e}"))?;
    println!(
        "{binary_path}: exports all {} required functions",
        required.len()
    );
    Ok(())
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("--check") {
        return match &args[1..] {
            [binary_path, description] => check_one(binary_path, description),
            _ => Err("usage: fmu_package --check BINARY MODELDESCRIPTION.xml".into()),
        };
    }
    let write = args.iter().any(|a| a == "--write-descriptions");
    let profile = if args.iter().any(|a| a == "--debug") {
        "debug"
    } else {
        "release"
    };
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"));
    let out_dir = root().join(VERSIONS[0].dist);
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let mut stale = Vec::new();
    let mut index = String::new();
    let windows_dir = target.join(WINDOWS_TARGET).join(profile);
    for fmu in discover(&target.join(profile), &windows_dir)? {
        for (k, version) in VERSIONS.iter().enumerate() {
            let xml = description_of(&fmu.library, version.symbol)?;
            let name = model_identifier(&xml)?;
            let dir = root().join(version.committed);
            let committed = dir.join(format!("{name}.xml"));
            if fmu.main && k == 0 {
                index.push_str(&format!("{name}\t{}\n", fmu.doc.display()));
            }
            if write {
                std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
                std::fs::write(&committed, &xml)
                    .map_err(|e| format!("{}: {e}", committed.display()))?;
                println!("wrote {}", committed.display());
            } else if std::fs::read_to_string(&committed).ok().as_deref() != Some(xml.as_str()) {
                stale.push(committed.display().to_string());
            } else {
                let out = root().join(version.dist);
                std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
                let fmu_path = package(&name, &fmu, &xml, version, &out)?;
                println!("packaged {}", fmu_path.display());
            }
        }
    }
    // Model name → crate folder of the main binaries, for scripts (e.g. document_fmus.sh,
    // which writes each folder's plot from its main binary).
    let index_path = out_dir.join("index.tsv");
    std::fs::write(&index_path, index).map_err(|e| format!("{}: {e}", index_path.display()))?;
    if !stale.is_empty() {
        return Err(format!(
            "the variable tables changed but these committed descriptions did not: {}\n\
             regenerate them with: scripts/build_fmus.sh --write-descriptions",
            stale.join(", ")
        ));
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu_package: {e}");
            ExitCode::FAILURE
        }
    }
}
