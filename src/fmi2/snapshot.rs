//! Byte format of saved FMU states, shared by `fmi2GetFMUstate` (kept in memory) and
//! `fmi2SerializeFMUstate` (handed to the importer): one code path for both.
//!
//! ```text
//! magic "TNDMFMU2" | u32 format version | [u8; 32] identity (SHA-256 of the GUID) | u64 payload length
//! payload (layer fields, value store, model bytes) | [u8; 32] SHA-256 of everything before
//! ```
//! All integers little-endian. A buffer is accepted only if its length, magic, version,
//! identity and checksum all match, and every read is bounds-checked, so a truncated, corrupted
//! or foreign buffer gives an error and is never read out of bounds.

use sha2::{Digest, Sha256};

pub const MAGIC: &[u8; 8] = b"TNDMFMU2";
pub const FORMAT_VERSION: u32 = 1;
const HEADER: usize = 8 + 4 + 32 + 8;
const TRAILER: usize = 32;
/// Largest payload accepted when deserializing (bounds memory for hostile buffers).
pub const MAX_PAYLOAD: u64 = 1 << 30;

/// SHA-256 of `bytes`.
pub fn sha256(bytes: &[u8]) -> [u8; 32] {
    let d = Sha256::digest(bytes);
    let mut out = [0u8; 32];
    out.copy_from_slice(&d);
    out
}

/// Appends little-endian fields to a byte buffer.
#[derive(Default)]
pub struct StateWriter {
    buf: Vec<u8>,
}

impl StateWriter {
    pub fn new() -> Self {
        Self::default()
    }
    pub fn into_bytes(self) -> Vec<u8> {
        self.buf
    }
    pub fn len(&self) -> usize {
        self.buf.len()
    }
    pub fn is_empty(&self) -> bool {
        self.buf.is_empty()
    }
    pub fn u8(&mut self, x: u8) {
        self.buf.push(x);
    }
    pub fn bool(&mut self, x: bool) {
        self.buf.push(x as u8);
    }
    pub fn u32(&mut self, x: u32) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn i32(&mut self, x: i32) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn u64(&mut self, x: u64) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    /// An f64, bit-exact (NaN payloads included).
    pub fn f64(&mut self, x: f64) {
        self.buf.extend_from_slice(&x.to_bits().to_le_bytes());
    }
    /// A length-prefixed slice of f64.
    pub fn f64s(&mut self, xs: &[f64]) {
        self.u64(xs.len() as u64);
        for &x in xs {
            self.f64(x);
        }
    }
    /// Length-prefixed bytes.
    pub fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.buf.extend_from_slice(b);
    }
    /// A length-prefixed UTF-8 string.
    pub fn str(&mut self, s: &str) {
        self.bytes(s.as_bytes());
    }
}

/// Reads fields written by [`StateWriter`]; every read checks the remaining length.
pub struct StateReader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> StateReader<'a> {
    pub fn new(buf: &'a [u8]) -> Self {
        StateReader { buf, pos: 0 }
    }
    /// Bytes not read yet.
    pub fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if n > self.remaining() {
            return Err(format!(
                "FMU state truncated: {n} bytes needed at offset {}, {} left",
                self.pos,
                self.remaining()
            ));
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!(
                "FMU state corrupted: boolean byte {b} at offset {}",
                self.pos - 1
            )),
        }
    }
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    pub fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    /// A length prefix that must not exceed what is left when each element takes `elem` bytes.
    pub fn len_prefix(&mut self, elem: usize) -> Result<usize, String> {
        let n = self.u64()?;
        if n > (self.remaining() / elem.max(1)) as u64 {
            return Err(format!(
                "FMU state corrupted: length {n} at offset {} exceeds the buffer",
                self.pos - 8
            ));
        }
        Ok(n as usize)
    }
    /// Reads a slice of f64 into `out`, whose length must match the stored one.
    pub fn f64s_into(&mut self, out: &mut [f64]) -> Result<(), String> {
        let n = self.len_prefix(8)?;
        if n != out.len() {
            return Err(format!(
                "FMU state does not fit: {n} values stored, {} expected",
                out.len()
            ));
        }
        for x in out.iter_mut() {
            *x = self.f64()?;
        }
        Ok(())
    }
    /// As [`Self::f64s_into`], refusing a NaN or infinite value (`what` names the field).
    pub fn finite_f64s_into(&mut self, out: &mut [f64], what: &str) -> Result<(), String> {
        self.f64s_into(out)?;
        match out.iter().position(|x| !x.is_finite()) {
            Some(i) => Err(format!(
                "the saved {what}[{}] = {} is not finite",
                i + 1,
                out[i]
            )),
            None => Ok(()),
        }
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.len_prefix(1)?;
        self.take(n)
    }
    pub fn string(&mut self) -> Result<String, String> {
        let b = self.bytes()?;
        String::from_utf8(b.to_vec())
            .map_err(|_| "FMU state corrupted: a string is not UTF-8".to_string())
    }
    /// Fails unless every byte was read.
    pub fn finish(&self) -> Result<(), String> {
        if self.remaining() != 0 {
            return Err(format!(
                "FMU state corrupted: {} unread bytes at the end",
                self.remaining()
            ));
        }
        Ok(())
    }
}

/// Frames `payload` with header and checksum.
pub fn seal(identity: &[u8; 32], payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(HEADER + payload.len() + TRAILER);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(identity);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    let sum = sha256(&out);
    out.extend_from_slice(&sum);
    out
}

/// Checks a framed buffer and returns its payload.
pub fn open<'a>(identity: &[u8; 32], bytes: &'a [u8]) -> Result<&'a [u8], String> {
    if bytes.len() < HEADER + TRAILER {
        return Err(format!(
            "FMU state of {} bytes is too short (at least {} expected)",
            bytes.len(),
            HEADER + TRAILER
        ));
    }
    if &bytes[..8] != MAGIC {
        return Err("not an FMU state of this library (wrong magic number)".into());
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().unwrap());
    if version != FORMAT_VERSION {
        return Err(format!(
            "FMU state format version {version} is not supported (this FMU writes {FORMAT_VERSION})"
        ));
    }
    if bytes[12..44] != identity[..] {
        return Err("FMU state belongs to another FMU or configuration (identity mismatch)".into());
    }
    let len = u64::from_le_bytes(bytes[44..52].try_into().unwrap());
    if len > MAX_PAYLOAD || len != (bytes.len() - HEADER - TRAILER) as u64 {
        return Err(format!(
            "FMU state length mismatch: header says {len} payload bytes, buffer has {}",
            bytes.len() - HEADER - TRAILER
        ));
    }
    let body = bytes.len() - TRAILER;
    if sha256(&bytes[..body]) != bytes[body..] {
        return Err("FMU state corrupted (checksum mismatch)".into());
    }
    Ok(&bytes[HEADER..body])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_rejections() {
        let id = sha256(b"guid");
        let mut w = StateWriter::new();
        w.f64(f64::from_bits(0x7ff8_0000_0000_1234));
        w.f64s(&[1.0, -2.0]);
        w.str("héllo");
        let sealed = seal(&id, &w.into_bytes());
        let payload = open(&id, &sealed).unwrap();
        let mut r = StateReader::new(payload);
        assert_eq!(r.f64().unwrap().to_bits(), 0x7ff8_0000_0000_1234);
        let mut v = [0.0; 2];
        r.f64s_into(&mut v).unwrap();
        assert_eq!(v, [1.0, -2.0]);
        assert_eq!(r.string().unwrap(), "héllo");
        r.finish().unwrap();
        // every truncation and every single-bit flip is rejected
        for n in 0..sealed.len() {
            assert!(open(&id, &sealed[..n]).is_err());
        }
        for i in 0..sealed.len() {
            let mut bad = sealed.clone();
            bad[i] ^= 0x10;
            assert!(open(&id, &bad).is_err(), "flip at {i} accepted");
        }
        assert!(
            open(&sha256(b"other"), &sealed)
                .unwrap_err()
                .contains("identity")
        );
    }

    #[test]
    fn reader_never_reads_past_the_end() {
        let mut r = StateReader::new(&[1, 0, 0, 0, 0, 0, 0, 0xff]);
        assert!(r.len_prefix(8).is_err());
        let mut r = StateReader::new(&[2]);
        assert!(r.bool().is_err());
        let mut r = StateReader::new(&[]);
        assert!(r.f64().is_err());
    }
}
