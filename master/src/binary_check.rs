//! Checks an FMU's shared library before it is handed to the dynamic loader: `dlopen` of a
//! truncated or foreign file can kill the whole process (SIGBUS when a mapped segment lies past
//! the end of the file), so everything the loader will map must be inside the file and built
//! for this machine. Only the ELF facts the loader relies on are checked (System V gABI, "ELF
//! Header" and "Program Header"); on other platforms the loader's own checks apply.

use std::io::Read;
use std::path::Path;

/// Program headers beyond this many are not a real shared library (and not worth reading).
const MAX_PROGRAM_HEADERS: usize = 4096;
const PT_LOAD: u32 = 1;
const PT_DYNAMIC: u32 = 2;

/// The `e_machine` of the running build, or `None` where we do not check.
fn host_machine() -> Option<(u16, &'static str)> {
    if cfg!(target_arch = "x86_64") {
        Some((62, "x86-64"))
    } else if cfg!(target_arch = "aarch64") {
        Some((183, "AArch64"))
    } else {
        None
    }
}

fn machine_name(m: u16) -> String {
    match m {
        3 => "x86 (32-bit)".into(),
        40 => "ARM (32-bit)".into(),
        62 => "x86-64".into(),
        183 => "AArch64".into(),
        243 => "RISC-V".into(),
        other => format!("machine {other}"),
    }
}

/// `Ok` if `path` is a 64-bit little-endian ELF shared object for this machine whose program
/// headers and segments all lie inside the file; otherwise why not.
pub fn check_shared_library(path: &Path) -> Result<(), String> {
    if !cfg!(target_os = "linux") {
        return Ok(());
    }
    let meta = std::fs::metadata(path).map_err(|e| e.to_string())?;
    if !meta.is_file() {
        return Err("not a regular file".into());
    }
    let size = meta.len();
    let mut head = [0u8; 64];
    let mut f = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let n = read_up_to(&mut f, &mut head)?;
    if n < 4 || &head[..4] != b"\x7fELF" {
        return Err("not an ELF shared library (bad magic number)".into());
    }
    if n < 64 {
        return Err(format!(
            "truncated: {size} bytes, shorter than an ELF header"
        ));
    }
    if head[4] != 2 || head[5] != 1 {
        return Err(format!(
            "built for a {}-bit {}-endian machine; this master is 64-bit little-endian",
            if head[4] == 1 { 32 } else { 64 },
            if head[5] == 2 { "big" } else { "little" }
        ));
    }
    let u16_at = |b: &[u8], i: usize| u16::from_le_bytes([b[i], b[i + 1]]);
    let u32_at = |b: &[u8], i: usize| u32::from_le_bytes(b[i..i + 4].try_into().unwrap_or([0; 4]));
    let u64_at = |b: &[u8], i: usize| u64::from_le_bytes(b[i..i + 8].try_into().unwrap_or([0; 8]));
    let e_type = u16_at(&head, 16);
    if e_type != 3 {
        return Err(format!(
            "ELF type {e_type} is not a shared object (ET_DYN = 3)"
        ));
    }
    let machine = u16_at(&head, 18);
    if let Some((host, host_name)) = host_machine() {
        if machine != host {
            return Err(format!(
                "built for {}, this machine is {host_name}",
                machine_name(machine)
            ));
        }
    }
    let phoff = u64_at(&head, 32);
    let phentsize = u16_at(&head, 54) as u64;
    let phnum = u16_at(&head, 56) as usize;
    if phnum == 0 || phnum > MAX_PROGRAM_HEADERS || phentsize < 56 {
        return Err(format!(
            "implausible program header table ({phnum} entries of {phentsize} bytes)"
        ));
    }
    let table_end = phoff
        .checked_add(phentsize * phnum as u64)
        .filter(|&e| e <= size)
        .ok_or_else(|| {
            format!("truncated: the program headers end past the file's {size} bytes")
        })?;
    // The loader does not read the section headers, but a file cut short loses them first:
    // a table past the end means the file is not what its linker wrote.
    let (shoff, shentsize, shnum) = (
        u64_at(&head, 40),
        u16_at(&head, 58) as u64,
        u16_at(&head, 60) as u64,
    );
    if shnum > 0
        && shoff
            .checked_add(shentsize * shnum)
            .is_none_or(|e| e > size)
    {
        return Err(format!(
            "truncated: the section headers end past the file's {size} bytes"
        ));
    }
    let mut table = vec![0u8; (table_end - phoff) as usize];
    use std::io::{Seek, SeekFrom};
    f.seek(SeekFrom::Start(phoff)).map_err(|e| e.to_string())?;
    f.read_exact(&mut table).map_err(|e| e.to_string())?;
    let mut loads = 0;
    for k in 0..phnum {
        let e = &table[k * phentsize as usize..];
        let p_type = u32_at(e, 0);
        if p_type != PT_LOAD && p_type != PT_DYNAMIC {
            continue;
        }
        loads += usize::from(p_type == PT_LOAD);
        let (offset, filesz) = (u64_at(e, 8), u64_at(e, 32));
        let end = offset.saturating_add(filesz);
        if end > size {
            return Err(format!(
                "truncated: segment {k} ends at byte {end}, the file has {size} bytes"
            ));
        }
    }
    if loads == 0 {
        return Err("no loadable segment".into());
    }
    Ok(())
}

fn read_up_to(f: &mut std::fs::File, buf: &mut [u8]) -> Result<usize, String> {
    let mut n = 0;
    while n < buf.len() {
        match f.read(&mut buf[n..]) {
            Ok(0) => break,
            Ok(k) => n += k,
            Err(e) => return Err(e.to_string()),
        }
    }
    Ok(n)
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    /// This test binary's own libc is a real shared library of this machine.
    fn a_real_library() -> std::path::PathBuf {
        let maps = std::fs::read_to_string("/proc/self/maps").unwrap();
        maps.lines()
            .filter_map(|l| l.split_whitespace().nth(5))
            .find(|p| p.contains("libc.so") || p.contains("libc-"))
            .map(std::path::PathBuf::from)
            .expect("libc in /proc/self/maps")
    }

    #[test]
    fn a_real_library_passes_and_truncations_do_not() {
        let lib = a_real_library();
        check_shared_library(&lib).unwrap();
        let bytes = std::fs::read(&lib).unwrap();
        let dir = tempfile::tempdir().unwrap();
        for cut in [0, 3, 40, 64, 600, 65536, bytes.len() / 2, bytes.len() - 1] {
            let p = dir.path().join(format!("cut{cut}.so"));
            std::fs::write(&p, &bytes[..cut]).unwrap();
            let e = check_shared_library(&p).expect_err(&format!("cut at {cut}"));
            assert!(
                e.contains("truncated") || e.contains("magic") || e.contains("ELF header"),
                "{cut}: {e}"
            );
        }
    }

    #[test]
    fn foreign_machines_and_non_libraries_are_named() {
        let bytes = std::fs::read(a_real_library()).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("arm.so");
        let mut arm = bytes.clone();
        arm[18..20].copy_from_slice(
            &(if cfg!(target_arch = "x86_64") {
                183u16
            } else {
                62
            })
            .to_le_bytes(),
        );
        std::fs::write(&p, &arm).unwrap();
        assert!(check_shared_library(&p).unwrap_err().contains("built for"));
        let mut exe = bytes;
        exe[16..18].copy_from_slice(&2u16.to_le_bytes());
        std::fs::write(&p, &exe).unwrap();
        assert!(check_shared_library(&p)
            .unwrap_err()
            .contains("not a shared object"));
        std::fs::write(&p, b"MZ\x90\x00 a Windows DLL").unwrap();
        assert!(check_shared_library(&p).unwrap_err().contains("magic"));
    }
}
