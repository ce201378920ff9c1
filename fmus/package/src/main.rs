//! Packages every FMU: `dist/fmi2/<Model>.fmu` with modelDescription.xml,
//! binaries/linux64/<Model>.so and documentation/index.html. Run through
//! `scripts/build_fmus.sh`, which builds the shared libraries first.
//!
//! The modelDescription.xml is generated from the model's variable table and must equal the
//! committed `modelDescriptions/<Model>.xml`: `--write-descriptions` regenerates those files,
//! any other run fails on a difference, so the two can never drift apart.

use fmu_runtime::description::model_description;
use fmu_runtime::ModelInfo;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// One FMU to package: the model, its cdylib crate's library name and its documentation page.
struct Fmu {
    info: ModelInfo,
    lib: &'static str,
    doc: &'static str,
}

fn fmus() -> Vec<Fmu> {
    vec![Fmu {
        info: <two_mass_tool::TwoMassTool as fmu_runtime::Model>::INFO,
        lib: "two_mass_tool_fmu",
        doc: "fmus/two_mass_tool/README.md",
    }]
}

fn root() -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    p.canonicalize().unwrap_or(p)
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

fn package(fmu: &Fmu, lib_dir: &Path, out_dir: &Path, xml: &str) -> Result<PathBuf, String> {
    let name = fmu.info.name;
    let so = lib_dir.join(format!("lib{}.so", fmu.lib));
    let binary = std::fs::read(&so).map_err(|e| {
        format!(
            "{}: {e} (build the FMU libraries first: scripts/build_fmus.sh)",
            so.display()
        )
    })?;
    let doc_path = root().join(fmu.doc);
    let doc =
        std::fs::read_to_string(&doc_path).map_err(|e| format!("{}: {e}", doc_path.display()))?;
    let out = out_dir.join(format!("{name}.fmu"));
    let file = std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let html = html_page(name, &doc);
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/linux64/{name}.so"), &binary),
        ("documentation/index.html".into(), html.as_bytes()),
    ];
    for (path, data) in entries.iter() {
        zip.start_file(path.as_str(), opts)
            .map_err(|e| e.to_string())?;
        zip.write_all(data).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(out)
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let write = args.iter().any(|a| a == "--write-descriptions");
    let profile = if args.iter().any(|a| a == "--debug") {
        "debug"
    } else {
        "release"
    };
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"));
    let lib_dir = target.join(profile);
    let out_dir = root().join("dist/fmi2");
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let mut stale = Vec::new();
    for fmu in fmus() {
        let xml = model_description(&fmu.info);
        let committed = root().join(format!("modelDescriptions/{}.xml", fmu.info.name));
        if write {
            std::fs::write(&committed, &xml)
                .map_err(|e| format!("{}: {e}", committed.display()))?;
            println!("wrote {}", committed.display());
            continue;
        }
        if std::fs::read_to_string(&committed).ok().as_deref() != Some(xml.as_str()) {
            stale.push(committed.display().to_string());
            continue;
        }
        let out = package(&fmu, &lib_dir, &out_dir, &xml)?;
        println!("packaged {}", out.display());
    }
    if !stale.is_empty() {
        return Err(format!(
            "the variable tables changed but these committed descriptions did not: {}\n\
             regenerate them with: cargo run --release -p fmu_package -- --write-descriptions",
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
