//! Little-endian byte helpers for FMU state serialisation (models use them for their own state).

use crate::ModelError;

#[inline]
pub fn put_u8(out: &mut Vec<u8>, x: u8) {
    out.push(x);
}

#[inline]
pub fn put_u32(out: &mut Vec<u8>, x: u32) {
    out.extend_from_slice(&x.to_le_bytes());
}

#[inline]
pub fn put_u64(out: &mut Vec<u8>, x: u64) {
    out.extend_from_slice(&x.to_le_bytes());
}

/// Bit-exact (the IEEE bits are stored).
#[inline]
pub fn put_f64(out: &mut Vec<u8>, x: f64) {
    out.extend_from_slice(&x.to_bits().to_le_bytes());
}

#[inline]
pub fn put_f64s(out: &mut Vec<u8>, xs: &[f64]) {
    put_u64(out, xs.len() as u64);
    put_f64_slice(out, xs);
}

/// The values of `xs` one after the other, without a length (the reader knows it).
#[inline]
pub fn put_f64_slice(out: &mut Vec<u8>, xs: &[f64]) {
    let start = out.len();
    out.resize(start + 8 * xs.len(), 0);
    for (c, x) in out[start..].chunks_exact_mut(8).zip(xs) {
        c.copy_from_slice(&x.to_bits().to_le_bytes());
    }
}

/// Length-prefixed bytes.
#[inline]
pub fn put_bytes(out: &mut Vec<u8>, b: &[u8]) {
    put_u64(out, b.len() as u64);
    out.extend_from_slice(b);
}

#[inline]
pub fn put_str(out: &mut Vec<u8>, s: &str) {
    put_bytes(out, s.as_bytes());
}

/// Reads what the `put_*` functions wrote; every read is bounds-checked (corrupt data is an error).
/// A clone reads on from the same place (to check what follows before using it).
#[derive(Clone)]
pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    #[inline]
    pub fn new(buf: &'a [u8]) -> Self {
        Reader { buf, pos: 0 }
    }

    #[inline]
    pub fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }

    #[inline]
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], ModelError> {
        if n > self.remaining() {
            return Err(self.truncated(n));
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    #[cold]
    fn truncated(&self, n: usize) -> ModelError {
        ModelError::error(format!(
            "serialized FMU state truncated: need {n} bytes at offset {}, {} left",
            self.pos,
            self.remaining()
        ))
    }

    /// Fill `out` with values written by [`put_f64_slice`] (one bounds check for all).
    #[inline]
    pub fn f64_into(&mut self, out: &mut [f64]) -> Result<(), ModelError> {
        let b = self.take(8 * out.len())?;
        for (x, c) in out.iter_mut().zip(b.chunks_exact(8)) {
            *x = f64::from_bits(u64::from_le_bytes(c.try_into().unwrap_or([0; 8])));
        }
        Ok(())
    }

    #[inline]
    pub fn u8(&mut self) -> Result<u8, ModelError> {
        Ok(self.take(1)?[0])
    }

    #[inline]
    pub fn u32(&mut self) -> Result<u32, ModelError> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }

    #[inline]
    pub fn u64(&mut self) -> Result<u64, ModelError> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }

    #[inline]
    pub fn f64(&mut self) -> Result<f64, ModelError> {
        Ok(f64::from_bits(self.u64()?))
    }

    #[inline]
    pub fn f64s(&mut self) -> Result<Vec<f64>, ModelError> {
        let n = self.u64()? as usize;
        if n.saturating_mul(8) > self.remaining() {
            return Err(ModelError::error(
                "serialized FMU state: corrupt array length",
            ));
        }
        (0..n).map(|_| self.f64()).collect()
    }

    #[inline]
    pub fn bytes(&mut self) -> Result<&'a [u8], ModelError> {
        let n = self.u64()?;
        if n > self.remaining() as u64 {
            return Err(ModelError::error("serialized FMU state: corrupt length"));
        }
        self.take(n as usize)
    }

    #[inline]
    pub fn string(&mut self) -> Result<String, ModelError> {
        let b = self.bytes()?;
        String::from_utf8(b.to_vec())
            .map_err(|_| ModelError::error("serialized FMU state: string is not UTF-8"))
    }

    /// Error unless everything was read.
    #[inline]
    pub fn finish(&self) -> Result<(), ModelError> {
        if self.remaining() == 0 {
            Ok(())
        } else {
            Err(ModelError::error(format!(
                "serialized FMU state: {} trailing bytes",
                self.remaining()
            )))
        }
    }
}
