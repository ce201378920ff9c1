//! What the packager checks in each binary before it ships it: the functions it exports (the
//! ELF `.dynsym` of the Linux shared library, the PE export table of the Windows DLL) must cover
//! every function the FMI standard requires for the interfaces the modelDescription declares,
//! and the Windows DLL may import only DLLs that Windows itself ships (no MinGW runtime DLL, such
//! as libgcc_s_seh-1.dll or libwinpthread-1.dll, that a user's machine would not have).
//!
//! Parsed here from the bytes, after the System V gABI (ELF header, section header, symbol
//! table) and Microsoft's PE/COFF specification (optional header data directories, the export
//! directory table, the import and delay-import directory tables), so the check needs no tool.

/// The FMI 2.0 functions every FMU exports (FMI 2.0.4, section 2.1: fmi2Functions.h).
pub const FMI2_COMMON: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
];

/// FMI 2.0 Model Exchange (section 3.2).
pub const FMI2_MODEL_EXCHANGE: &[&str] = &[
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// FMI 2.0 Co-Simulation (section 4.2).
pub const FMI2_CO_SIMULATION: &[&str] = &[
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The FMI 3.0 functions of every interface type (FMI 3.0, fmi3Functions.h: the common
/// functions, getters and setters of every type, variable dependencies, FMU state,
/// derivatives, Configuration Mode, clocks and discrete states).
pub const FMI3_COMMON: &[&str] = &[
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
];

/// FMI 3.0 Model Exchange.
pub const FMI3_MODEL_EXCHANGE: &[&str] = &[
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
];

/// FMI 3.0 Co-Simulation.
pub const FMI3_CO_SIMULATION: &[&str] = &[
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
];

/// FMI 3.0 Scheduled Execution.
pub const FMI3_SCHEDULED_EXECUTION: &[&str] = &["fmi3ActivateModelPartition"];

/// The functions a binary must export for this modelDescription: the common ones of its FMI
/// version and those of each interface type it declares.
pub fn required_functions(xml: &str) -> Result<Vec<&'static str>, String> {
    let declares = |element: &str| {
        xml.contains(&format!("<{element} ")) || xml.contains(&format!("<{element}>"))
    };
    let mut out = Vec::new();
    if xml.contains("fmiVersion=\"2.0\"") {
        out.extend_from_slice(FMI2_COMMON);
        if declares("ModelExchange") {
            out.extend_from_slice(FMI2_MODEL_EXCHANGE);
        }
        if declares("CoSimulation") {
            out.extend_from_slice(FMI2_CO_SIMULATION);
        }
    } else if xml.contains("fmiVersion=\"3.0\"") {
        out.extend_from_slice(FMI3_COMMON);
        if declares("ModelExchange") {
            out.extend_from_slice(FMI3_MODEL_EXCHANGE);
        }
        if declares("CoSimulation") {
            out.extend_from_slice(FMI3_CO_SIMULATION);
        }
        if declares("ScheduledExecution") {
            out.extend_from_slice(FMI3_SCHEDULED_EXECUTION);
        }
    } else {
        return Err("the modelDescription has no fmiVersion 2.0 or 3.0".into());
    }
    if out.len() == FMI2_COMMON.len() || out.len() == FMI3_COMMON.len() {
        return Err("the modelDescription declares no interface type (ModelExchange, CoSimulation, ScheduledExecution)".into());
    }
    Ok(out)
}

/// The DLLs a Windows 10 (or later) installation ships in System32, and so the only ones an
/// FMU's DLL may import. `api-ms-win-*` names are API-set contracts the Windows loader resolves
/// itself (our DLLs import api-ms-win-core-synch-l1-2-0.dll for WaitOnAddress).
pub const WINDOWS_SYSTEM_DLLS: &[&str] = &[
    "kernel32.dll",
    "kernelbase.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "ucrtbase.dll",
    "advapi32.dll",
    "bcrypt.dll",
    "bcryptprimitives.dll",
    "userenv.dll",
    "ws2_32.dll",
    "user32.dll",
    "dbghelp.dll",
    "shell32.dll",
    "ole32.dll",
    "oleaut32.dll",
    "secur32.dll",
    "crypt32.dll",
];

fn is_windows_system_dll(name: &str) -> bool {
    let lower = name.to_ascii_lowercase();
    WINDOWS_SYSTEM_DLLS.contains(&lower.as_str())
        || (lower.starts_with("api-ms-win-") && lower.ends_with(".dll"))
}

/// A binary's format, by its magic number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Elf,
    Pe,
}

pub fn format_of(bytes: &[u8]) -> Result<Format, String> {
    if bytes.starts_with(b"\x7fELF") {
        Ok(Format::Elf)
    } else if bytes.starts_with(b"MZ") {
        Ok(Format::Pe)
    } else {
        Err("neither an ELF shared library nor a PE DLL (bad magic number)".into())
    }
}

/// `Ok` if the binary (ELF or PE, by its magic number) exports every function in `required`
/// and, for a DLL, imports only Windows system DLLs; otherwise what is wrong, naming the missing
/// functions and the foreign DLLs.
pub fn check(bytes: &[u8], required: &[&str]) -> Result<(), String> {
    let (exports, imports) = match format_of(bytes)? {
        Format::Elf => (elf_exports(bytes)?, Vec::new()),
        Format::Pe => (pe_exports(bytes)?, pe_imports(bytes)?),
    };
    let missing: Vec<&str> = required
        .iter()
        .copied()
        .filter(|f| !exports.iter().any(|e| e == f))
        .collect();
    let foreign: Vec<&str> = imports
        .iter()
        .map(String::as_str)
        .filter(|d| !is_windows_system_dll(d))
        .collect();
    let mut problems = Vec::new();
    if !missing.is_empty() {
        problems.push(format!(
            "exports are incomplete: {} of {} required functions missing: {}",
            missing.len(),
            required.len(),
            missing.join(", ")
        ));
    }
    if !foreign.is_empty() {
        problems.push(format!(
            "imports DLLs that Windows does not ship: {} (link the MinGW runtime statically)",
            foreign.join(", ")
        ));
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems.join("; "))
    }
}

fn slice(bytes: &[u8], at: u64, len: u64) -> Result<&[u8], String> {
    let end = at.checked_add(len).filter(|&e| e <= bytes.len() as u64);
    match end {
        Some(e) => Ok(&bytes[at as usize..e as usize]),
        None => Err(format!(
            "truncated: {len} bytes at offset {at} lie past the file's {} bytes",
            bytes.len()
        )),
    }
}

fn u16_at(bytes: &[u8], at: u64) -> Result<u16, String> {
    Ok(u16::from_le_bytes(
        slice(bytes, at, 2)?.try_into().unwrap_or([0; 2]),
    ))
}

fn u32_at(bytes: &[u8], at: u64) -> Result<u32, String> {
    Ok(u32::from_le_bytes(
        slice(bytes, at, 4)?.try_into().unwrap_or([0; 4]),
    ))
}

fn u64_at(bytes: &[u8], at: u64) -> Result<u64, String> {
    Ok(u64::from_le_bytes(
        slice(bytes, at, 8)?.try_into().unwrap_or([0; 8]),
    ))
}

/// The NUL-terminated string at `at` (at most 4096 bytes: longer is not a symbol name).
fn c_string(bytes: &[u8], at: u64) -> Result<String, String> {
    let start = at as usize;
    if start >= bytes.len() {
        return Err(format!(
            "a name at offset {at} lies past the end of the file"
        ));
    }
    let tail = &bytes[start..bytes.len().min(start + 4096)];
    let n = tail
        .iter()
        .position(|&b| b == 0)
        .ok_or_else(|| format!("unterminated name at offset {at}"))?;
    Ok(String::from_utf8_lossy(&tail[..n]).into_owned())
}

const SHT_DYNSYM: u32 = 11;
const STT_FUNC: u8 = 2;
const STB_GLOBAL: u8 = 1;
const STB_WEAK: u8 = 2;
const STV_HIDDEN: u8 = 2;
const STV_INTERNAL: u8 = 1;

/// The functions a 64-bit little-endian ELF shared library exports: the defined, global or
/// weak, visible FUNC symbols of its dynamic symbol table (what `dlsym` finds).
pub fn elf_exports(bytes: &[u8]) -> Result<Vec<String>, String> {
    if !bytes.starts_with(b"\x7fELF") {
        return Err("not an ELF file (bad magic number)".into());
    }
    if slice(bytes, 4, 2)? != [2, 1] {
        return Err("not a 64-bit little-endian ELF file".into());
    }
    let shoff = u64_at(bytes, 40)?;
    let shentsize = u16_at(bytes, 58)? as u64;
    let shnum = u16_at(bytes, 60)? as u64;
    if shentsize < 64 {
        return Err(format!("implausible section header size {shentsize}"));
    }
    let mut out = Vec::new();
    let mut found = false;
    for k in 0..shnum {
        let sh = shoff + k * shentsize;
        if u32_at(bytes, sh + 4)? != SHT_DYNSYM {
            continue;
        }
        found = true;
        let (offset, size, link, entsize) = (
            u64_at(bytes, sh + 24)?,
            u64_at(bytes, sh + 32)?,
            u32_at(bytes, sh + 40)? as u64,
            u64_at(bytes, sh + 56)?,
        );
        if entsize < 24 || link >= shnum {
            return Err("implausible dynamic symbol table".into());
        }
        let strtab = shoff + link * shentsize;
        let (str_off, str_size) = (u64_at(bytes, strtab + 24)?, u64_at(bytes, strtab + 32)?);
        slice(bytes, str_off, str_size)?;
        slice(bytes, offset, size)?;
        for s in 0..size / entsize {
            let sym = offset + s * entsize;
            let name = u32_at(bytes, sym)? as u64;
            let info = slice(bytes, sym + 4, 1)?[0];
            let other = slice(bytes, sym + 5, 1)?[0];
            let shndx = u16_at(bytes, sym + 6)?;
            let (bind, kind, vis) = (info >> 4, info & 0xf, other & 3);
            if shndx == 0
                || kind != STT_FUNC
                || !(bind == STB_GLOBAL || bind == STB_WEAK)
                || vis == STV_HIDDEN
                || vis == STV_INTERNAL
                || name >= str_size
            {
                continue;
            }
            out.push(c_string(bytes, str_off + name)?);
        }
    }
    if !found {
        return Err("no dynamic symbol table (.dynsym): not a shared library".into());
    }
    Ok(out)
}

/// A PE32+ image's section table, to turn relative virtual addresses into file offsets.
struct Pe<'a> {
    bytes: &'a [u8],
    /// (virtual address, virtual size, file offset, size in the file)
    sections: Vec<(u32, u32, u32, u32)>,
    /// The optional header's data directories: (RVA, size).
    directories: Vec<(u32, u32)>,
}

const IMAGE_FILE_MACHINE_AMD64: u16 = 0x8664;
const IMAGE_FILE_DLL: u16 = 0x2000;
const PE32_PLUS: u16 = 0x20b;
const DIRECTORY_EXPORT: usize = 0;
const DIRECTORY_IMPORT: usize = 1;
const DIRECTORY_DELAY_IMPORT: usize = 13;

impl<'a> Pe<'a> {
    fn parse(bytes: &'a [u8]) -> Result<Pe<'a>, String> {
        if !bytes.starts_with(b"MZ") {
            return Err("not a PE file (bad magic number)".into());
        }
        let pe = u32_at(bytes, 0x3c)? as u64;
        if slice(bytes, pe, 4)? != b"PE\0\0" {
            return Err("not a PE file (no PE signature)".into());
        }
        let coff = pe + 4;
        let machine = u16_at(bytes, coff)?;
        if machine != IMAGE_FILE_MACHINE_AMD64 {
            return Err(format!(
                "built for machine 0x{machine:04x}, not x86-64 (0x8664)"
            ));
        }
        let nsections = u16_at(bytes, coff + 2)? as u64;
        let optional_size = u16_at(bytes, coff + 16)? as u64;
        if u16_at(bytes, coff + 18)? & IMAGE_FILE_DLL == 0 {
            return Err("a PE executable, not a DLL".into());
        }
        let opt = coff + 20;
        if u16_at(bytes, opt)? != PE32_PLUS {
            return Err("not a PE32+ (64-bit) image".into());
        }
        let ndirs = (u32_at(bytes, opt + 108)? as u64).min((optional_size.saturating_sub(112)) / 8);
        let mut directories = Vec::new();
        for d in 0..ndirs {
            directories.push((
                u32_at(bytes, opt + 112 + 8 * d)?,
                u32_at(bytes, opt + 116 + 8 * d)?,
            ));
        }
        let table = opt + optional_size;
        let mut sections = Vec::new();
        for s in 0..nsections {
            let h = table + 40 * s;
            sections.push((
                u32_at(bytes, h + 12)?,
                u32_at(bytes, h + 8)?,
                u32_at(bytes, h + 20)?,
                u32_at(bytes, h + 16)?,
            ));
        }
        Ok(Pe {
            bytes,
            sections,
            directories,
        })
    }

    /// The file offset of a relative virtual address, if a section holds it in the file.
    fn offset(&self, rva: u32) -> Result<u64, String> {
        for &(va, vsize, raw, raw_size) in &self.sections {
            let span = vsize.max(raw_size);
            if rva >= va && rva - va < span {
                let into = rva - va;
                if into >= raw_size {
                    break;
                }
                return Ok(raw as u64 + into as u64);
            }
        }
        Err(format!("address 0x{rva:x} lies in no section of the file"))
    }

    fn directory(&self, k: usize) -> Option<(u32, u32)> {
        self.directories
            .get(k)
            .copied()
            .filter(|&(rva, size)| rva != 0 && size != 0)
    }

    fn u32_rva(&self, rva: u32) -> Result<u32, String> {
        u32_at(self.bytes, self.offset(rva)?)
    }

    fn string_rva(&self, rva: u32) -> Result<String, String> {
        c_string(self.bytes, self.offset(rva)?)
    }
}

/// The names a PE32+ x86-64 DLL exports (its export directory's name table; each name must map
/// to an address).
pub fn pe_exports(bytes: &[u8]) -> Result<Vec<String>, String> {
    let pe = Pe::parse(bytes)?;
    let Some((dir, _)) = pe.directory(DIRECTORY_EXPORT) else {
        return Ok(Vec::new());
    };
    let nfunctions = pe.u32_rva(dir + 20)?;
    let nnames = pe.u32_rva(dir + 24)?;
    let (functions, names, ordinals) = (
        pe.u32_rva(dir + 28)?,
        pe.u32_rva(dir + 32)?,
        pe.u32_rva(dir + 36)?,
    );
    if nnames > 1 << 20 {
        return Err(format!("implausible export table ({nnames} names)"));
    }
    let mut out = Vec::new();
    for k in 0..nnames {
        let name = pe.string_rva(pe.u32_rva(names + 4 * k)?)?;
        let ordinal = u16_at(bytes, pe.offset(ordinals + 2 * k)?)? as u32;
        if ordinal >= nfunctions || pe.u32_rva(functions + 4 * ordinal)? == 0 {
            return Err(format!("export {name} has no address"));
        }
        out.push(name);
    }
    Ok(out)
}

/// The DLLs a PE32+ x86-64 DLL imports, from its import and delay-import directories.
pub fn pe_imports(bytes: &[u8]) -> Result<Vec<String>, String> {
    let pe = Pe::parse(bytes)?;
    let mut out = Vec::new();
    // (directory, descriptor size, offset of the name's RVA in a descriptor)
    for (k, size, name_at) in [(DIRECTORY_IMPORT, 20, 12), (DIRECTORY_DELAY_IMPORT, 32, 4)] {
        let Some((dir, _)) = pe.directory(k) else {
            continue;
        };
        for d in 0..65536u32 {
            let name = pe.u32_rva(dir + d * size + name_at)?;
            if name == 0 {
                break;
            }
            out.push(pe.string_rva(name)?);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO: &str = r#"<fmiModelDescription fmiVersion="2.0" modelName="M">
  <ModelExchange modelIdentifier="M"/>
  <CoSimulation modelIdentifier="M"/>"#;

    #[test]
    fn required_functions_follow_the_declared_interfaces() {
        assert_eq!(required_functions(TWO).unwrap().len(), 25 + 10 + 9);
        let cs = TWO.replace("<ModelExchange modelIdentifier=\"M\"/>", "");
        let cs = required_functions(&cs).unwrap();
        assert!(cs.contains(&"fmi2DoStep") && !cs.contains(&"fmi2GetDerivatives"));
        let three =
            "<fmiModelDescription fmiVersion=\"3.0\">\n<CoSimulation modelIdentifier=\"M\"/>";
        let three = required_functions(three).unwrap();
        assert!(three.contains(&"fmi3DoStep") && !three.contains(&"fmi3ActivateModelPartition"));
        assert_eq!(three.len(), FMI3_COMMON.len() + 3);
        assert!(
            required_functions("<fmiModelDescription fmiVersion=\"2.0\">")
                .unwrap_err()
                .contains("no interface type")
        );
        assert!(required_functions("<fmiModelDescription fmiVersion=\"1.0\">").is_err());
    }

    #[test]
    fn no_function_is_listed_twice() {
        let mut all: Vec<&str> = [
            FMI2_COMMON,
            FMI2_MODEL_EXCHANGE,
            FMI2_CO_SIMULATION,
            FMI3_COMMON,
            FMI3_MODEL_EXCHANGE,
            FMI3_CO_SIMULATION,
            FMI3_SCHEDULED_EXECUTION,
        ]
        .concat();
        let n = all.len();
        all.sort();
        all.dedup();
        assert_eq!(all.len(), n);
    }

    #[test]
    fn system_dlls_pass_and_the_mingw_runtime_does_not() {
        assert!(is_windows_system_dll("KERNEL32.dll"));
        assert!(is_windows_system_dll("api-ms-win-core-synch-l1-2-0.dll"));
        assert!(!is_windows_system_dll("libgcc_s_seh-1.dll"));
        assert!(!is_windows_system_dll("libwinpthread-1.dll"));
    }

    #[test]
    fn garbage_and_truncations_are_errors_not_panics() {
        assert!(format_of(b"#!/bin/sh").is_err());
        assert!(check(b"MZ", &["f"]).is_err());
        assert!(check(b"\x7fELF\x02\x01", &["f"]).is_err());
        let mut pe = vec![0u8; 512];
        pe[..2].copy_from_slice(b"MZ");
        pe[0x3c] = 0x40;
        pe[0x40..0x44].copy_from_slice(b"PE\0\0");
        pe[0x44..0x46].copy_from_slice(&0x14cu16.to_le_bytes());
        assert!(pe_exports(&pe).unwrap_err().contains("not x86-64"));
        pe[0x44..0x46].copy_from_slice(&IMAGE_FILE_MACHINE_AMD64.to_le_bytes());
        assert!(pe_exports(&pe).unwrap_err().contains("not a DLL"));
    }
}
