//! The byte format of a serialized FMU state (fmi2SerializeFMUstate): a fixed header that
//! makes a foreign, truncated, extended or corrupted buffer a clear refusal before any field is
//! decoded, then the postcard-encoded snapshot.
//!
//! ```text
//! offset  size  field
//!      0     4  magic "DCFS"
//!      4     4  format version (u32, little endian)
//!      8     8  payload length in bytes (u64, little endian)
//!     16     4  CRC-32 (IEEE) of the payload (u32, little endian)
//!     20     4  CRC-32 of this binary's GUID: a state from another build of the model is refused
//!     24     …  payload: postcard(Snapshot)
//! ```
//!
//! The checksum catches corruption, not malice: every decoded field is validated afterwards
//! (`Instance::validate_snapshot`), so a crafted buffer with a correct checksum still cannot put
//! an instance into a state the FMU could not have reached itself.

const MAGIC: &[u8; 4] = b"DCFS";
/// Bump when the snapshot's layout changes; older states are then refused with a message.
pub const VERSION: u32 = 1;
const HEADER: usize = 24;

fn crc(bytes: &[u8]) -> u32 {
    let mut h = crc32fast::Hasher::new();
    h.update(bytes);
    h.finalize()
}

/// Frames `payload` for the binary with GUID `guid`.
pub fn frame(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(HEADER + payload.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&crc(payload).to_le_bytes());
    out.extend_from_slice(&crc(guid.as_bytes()).to_le_bytes());
    out.extend_from_slice(payload);
    out
}

/// The payload of a framed state, or why the buffer is not one of this binary's states.
pub fn unframe<'a>(guid: &str, bytes: &'a [u8]) -> Result<&'a [u8], String> {
    if bytes.len() < HEADER {
        return Err(format!(
            "{} bytes is shorter than the {HEADER}-byte state header",
            bytes.len()
        ));
    }
    let u32_at = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().unwrap_or([0; 4]));
    if &bytes[..4] != MAGIC {
        return Err("not a drillcosim FMU state (bad magic number)".into());
    }
    let version = u32_at(4);
    if version != VERSION {
        return Err(format!(
            "state format version {version}, this binary reads version {VERSION}"
        ));
    }
    let len = u64::from_le_bytes(bytes[8..16].try_into().unwrap_or([0; 8]));
    let actual = (bytes.len() - HEADER) as u64;
    if len != actual {
        return Err(format!(
            "the header announces {len} payload bytes, the buffer holds {actual}"
        ));
    }
    let payload = &bytes[HEADER..];
    if u32_at(16) != crc(payload) {
        return Err("checksum mismatch (the state is corrupted)".into());
    }
    if u32_at(20) != crc(guid.as_bytes()) {
        return Err("the state was written by another build of this model (GUID differs)".into());
    }
    Ok(payload)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_every_single_byte_flip_is_refused() {
        let payload: Vec<u8> = (0..200u32).map(|i| (i * 37 % 251) as u8).collect();
        let framed = frame("{guid}", &payload);
        assert_eq!(unframe("{guid}", &framed).unwrap(), &payload[..]);
        for i in 0..framed.len() {
            for bit in [0x01u8, 0x80] {
                let mut bad = framed.clone();
                bad[i] ^= bit;
                assert!(
                    unframe("{guid}", &bad).is_err(),
                    "flip of bit {bit:#x} at {i}"
                );
            }
        }
    }

    #[test]
    fn truncated_extended_and_foreign_states_are_refused() {
        let framed = frame("{a}", b"payload");
        let mut longer = framed.clone();
        longer.push(0);
        assert!(unframe("{a}", &longer).unwrap_err().contains("announces"));
        assert!(unframe("{a}", &framed[..framed.len() - 1]).is_err());
        assert!(unframe("{a}", &framed[..10])
            .unwrap_err()
            .contains("header"));
        assert!(unframe("{b}", &framed).unwrap_err().contains("GUID"));
        let mut v2 = framed.clone();
        v2[4] = 2;
        assert!(unframe("{a}", &v2).unwrap_err().contains("version 2"));
    }
}
