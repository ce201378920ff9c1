//! Opening a `.fmu` safely: unzip into a private temporary directory, refusing entries that
//! would escape it (`../`, absolute paths, symlinks) and archives that inflate beyond a limit.

use crate::model_description::ModelDescription;
use std::io::Read;
use std::path::{Path, PathBuf};

/// Inflated size limit for one FMU (binaries, resources, documentation).
pub const MAX_UNPACKED_BYTES: u64 = 2 << 30;

/// An unpacked FMU; the directory is deleted when this is dropped.
pub struct FmuFile {
    pub path: PathBuf,
    pub description: ModelDescription,
    dir: tempfile::TempDir,
}

/// Refuses anything but a regular file (after symlinks): reading a FIFO or a device would
/// block or never end, a directory is a mistake.
pub fn check_regular_file(path: &Path) -> Result<(), String> {
    let meta = std::fs::metadata(path).map_err(|e| format!("{}: {e}", path.display()))?;
    if meta.is_file() {
        Ok(())
    } else if meta.is_dir() {
        Err(format!("{}: is a directory, not a file", path.display()))
    } else {
        Err(format!(
            "{}: not a regular file (a FIFO, socket or device)",
            path.display()
        ))
    }
}

impl FmuFile {
    pub fn open(path: &Path) -> Result<Self, String> {
        let origin = path.display().to_string();
        check_regular_file(path)?;
        let file = std::fs::File::open(path).map_err(|e| format!("{origin}: {e}"))?;
        let mut zip = zip::ZipArchive::new(file)
            .map_err(|e| format!("{origin}: not a valid FMU (zip archive): {e}"))?;
        let dir = tempfile::Builder::new()
            .prefix("drillcosim-fmu-")
            .tempdir()
            .map_err(|e| format!("{origin}: cannot create a temporary directory: {e}"))?;
        let mut total = 0u64;
        for i in 0..zip.len() {
            let mut entry = zip
                .by_index(i)
                .map_err(|e| format!("{origin}: corrupt entry {i}: {e}"))?;
            let name = entry
                .name()
                .map(|n| n.to_string())
                .unwrap_or_else(|_| format!("#{i}"));
            let Some(rel) = entry.enclosed_name() else {
                return Err(format!(
                    "{origin}: entry {name:?} would escape the FMU directory"
                ));
            };
            if entry.is_symlink() {
                return Err(format!("{origin}: entry {name:?} is a symbolic link"));
            }
            total = total.saturating_add(entry.size());
            if total > MAX_UNPACKED_BYTES {
                return Err(format!(
                    "{origin}: unpacks to more than {} bytes",
                    MAX_UNPACKED_BYTES
                ));
            }
            let out = dir.path().join(rel);
            if entry.is_dir() {
                std::fs::create_dir_all(&out).map_err(|e| format!("{origin}: {e}"))?;
                continue;
            }
            if let Some(parent) = out.parent() {
                std::fs::create_dir_all(parent).map_err(|e| format!("{origin}: {e}"))?;
            }
            let mut f = std::fs::File::create(&out).map_err(|e| format!("{origin}: {e}"))?;
            // Copy at most the declared size + 1: a lying header cannot inflate past the limit.
            let limit = entry.size() + 1;
            let copied = std::io::copy(&mut Read::take(&mut entry, limit), &mut f)
                .map_err(|e| format!("{origin}: entry {name:?}: {e}"))?;
            if copied >= limit {
                return Err(format!(
                    "{origin}: entry {name:?} is larger than its header says"
                ));
            }
        }
        let md_path = dir.path().join("modelDescription.xml");
        if !md_path.is_file() {
            return Err(format!("{origin}: no modelDescription.xml in the archive"));
        }
        let xml = std::fs::read_to_string(&md_path)
            .map_err(|e| format!("{origin}: modelDescription.xml: {e}"))?;
        let description =
            ModelDescription::parse(&xml, &format!("{origin}!/modelDescription.xml"))?;
        Ok(FmuFile {
            path: path.to_path_buf(),
            description,
            dir,
        })
    }

    pub fn root(&self) -> &Path {
        self.dir.path()
    }

    /// The shared library for this platform of the given interface's modelIdentifier.
    /// The folder is FMI 2.0's (`linux64`) or FMI 3.0's platform tuple (`x86_64-linux`).
    pub fn binary(&self, model_identifier: &str) -> Result<PathBuf, String> {
        let fmi3 = self.description.fmi_version.starts_with('3');
        let os = std::env::consts::OS;
        let platform = match (fmi3, os) {
            (false, "linux") => "linux64".to_string(),
            (false, "macos") => "darwin64".to_string(),
            (false, _) => "win64".to_string(),
            (true, "macos") => format!("{}-darwin", std::env::consts::ARCH),
            (true, os) => format!("{}-{os}", std::env::consts::ARCH),
        };
        let ext = if cfg!(target_os = "linux") {
            "so"
        } else if cfg!(target_os = "macos") {
            "dylib"
        } else {
            "dll"
        };
        let p = self
            .root()
            .join(format!("binaries/{platform}/{model_identifier}.{ext}"));
        if p.is_file() {
            Ok(p)
        } else {
            Err(format!(
                "{}: no binary for this platform (binaries/{platform}/{model_identifier}.{ext})",
                self.path.display()
            ))
        }
    }

    /// `file://` URI of the resources folder, as fmi2Instantiate expects (FMI 2.0 §2.1.5).
    pub fn resource_uri(&self) -> String {
        format!("file://{}/resources", self.root().display())
    }

    /// Absolute path of the resources folder with a trailing separator, as
    /// fmi3Instantiate… expects (FMI 3.0 §2.3.1: `resourcePath`, not a URI).
    pub fn resource_path(&self) -> String {
        format!("{}/resources/", self.root().display())
    }
}
