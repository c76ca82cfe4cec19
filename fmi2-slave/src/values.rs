//! Current values of all variables, indexed by value reference.

use crate::variable::Start;
use crate::ModelInfo;

/// Values of every variable (one slot per vr in each typed array; only the slot of the variable's own
/// type is meaningful). Input derivatives (order 1) live next to the Real values.
#[derive(Debug, Default)]
pub struct Values {
    pub(crate) real: Vec<f64>,
    pub(crate) real_der: Vec<f64>,
    pub(crate) integer: Vec<i32>,
    pub(crate) boolean: Vec<bool>,
    pub(crate) string: Vec<String>,
    /// Identifies the contents of `string`: a new number from [`new_version`] whenever they are
    /// made or changed, copied with them. Equal numbers mean equal strings, so a rollback, which
    /// copies the table at every pass but almost never sees a string change, skips them.
    string_version: u64,
}

/// A number no table's strings have had before (0 is the empty table's).
fn new_version() -> u64 {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
    NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

impl PartialEq for Values {
    /// Equal values, whatever their strings' version numbers.
    fn eq(&self, other: &Self) -> bool {
        self.real == other.real
            && self.real_der == other.real_der
            && self.integer == other.integer
            && self.boolean == other.boolean
            && self.string == other.string
    }
}

impl Clone for Values {
    fn clone(&self) -> Self {
        Values {
            real: self.real.clone(),
            real_der: self.real_der.clone(),
            integer: self.integer.clone(),
            boolean: self.boolean.clone(),
            string: self.string.clone(),
            string_version: self.string_version,
        }
    }

    /// Field by field, reusing the allocations (a rollback copies the table at every pass).
    fn clone_from(&mut self, other: &Self) {
        self.real.clone_from(&other.real);
        self.real_der.clone_from(&other.real_der);
        self.integer.clone_from(&other.integer);
        self.boolean.clone_from(&other.boolean);
        if self.string_version != other.string_version {
            self.string.clone_from(&other.string);
            self.string_version = other.string_version;
        }
    }
}

impl Values {
    /// All start values of the table (variables without one start at 0 / false / "").
    pub fn from_info(info: &ModelInfo) -> Self {
        let n = info.variables.len();
        let mut v = Values {
            real: vec![0.0; n],
            real_der: vec![0.0; n],
            integer: vec![0; n],
            boolean: vec![false; n],
            string: vec![String::new(); n],
            string_version: new_version(),
        };
        for (i, var) in info.variables.iter().enumerate() {
            match &var.start {
                Some(Start::Real(x)) => v.real[i] = *x,
                Some(Start::Integer(x)) => v.integer[i] = *x,
                Some(Start::Boolean(x)) => v.boolean[i] = *x,
                Some(Start::String(x)) => v.string[i] = x.clone(),
                None => {}
            }
        }
        v
    }

    pub fn len(&self) -> usize {
        self.real.len()
    }

    pub fn is_empty(&self) -> bool {
        self.real.is_empty()
    }

    #[inline]
    pub fn real(&self, vr: u32) -> f64 {
        self.real[vr as usize]
    }

    #[inline]
    pub fn set_real(&mut self, vr: u32, value: f64) {
        self.real[vr as usize] = value;
    }

    /// Order-1 input derivative set by `fmi2SetRealInputDerivatives` for the coming step (else 0).
    #[inline]
    pub fn real_derivative(&self, vr: u32) -> f64 {
        self.real_der[vr as usize]
    }

    /// A Real input at `dt` after the start of the step: value + derivative · dt (linear
    /// interpolation over the step; held constant when no derivative was given).
    #[inline]
    pub fn real_input_at(&self, vr: u32, dt: f64) -> f64 {
        let i = vr as usize;
        self.real[i] + self.real_der[i] * dt
    }

    #[inline]
    pub fn integer(&self, vr: u32) -> i32 {
        self.integer[vr as usize]
    }

    #[inline]
    pub fn set_integer(&mut self, vr: u32, value: i32) {
        self.integer[vr as usize] = value;
    }

    #[inline]
    pub fn boolean(&self, vr: u32) -> bool {
        self.boolean[vr as usize]
    }

    #[inline]
    pub fn set_boolean(&mut self, vr: u32, value: bool) {
        self.boolean[vr as usize] = value;
    }

    #[inline]
    pub fn string(&self, vr: u32) -> &str {
        &self.string[vr as usize]
    }

    pub fn set_string(&mut self, vr: u32, value: &str) {
        value.clone_into(&mut self.string[vr as usize]);
        self.string_version = new_version();
    }

    /// The Real values of `vrs` into `value` and their input derivatives into `slope` (a block of
    /// inputs, one slot per value reference, in order).
    pub fn read_reals(&self, vrs: &[u32], value: &mut [f64], slope: &mut [f64]) {
        for ((&vr, v), s) in vrs.iter().zip(value).zip(slope) {
            *v = self.real(vr);
            *s = self.real_derivative(vr);
        }
    }

    /// `value` into the Real variables `vrs` (a block of outputs, in order).
    pub fn write_reals(&mut self, vrs: &[u32], value: &[f64]) {
        for (&vr, &x) in vrs.iter().zip(value) {
            self.set_real(vr, x);
        }
    }

    pub(crate) fn clear_derivatives(&mut self) {
        self.real_der.iter_mut().for_each(|d| *d = 0.0);
    }

    pub(crate) fn write(&self, out: &mut Vec<u8>) {
        use crate::bytes::*;
        put_u64(out, self.real.len() as u64);
        for x in &self.real {
            put_f64(out, *x);
        }
        for x in &self.real_der {
            put_f64(out, *x);
        }
        for x in &self.integer {
            put_u32(out, *x as u32);
        }
        for x in &self.boolean {
            out.push(*x as u8);
        }
        for x in &self.string {
            put_str(out, x);
        }
    }

    pub(crate) fn read(r: &mut crate::bytes::Reader) -> Result<Self, crate::ModelError> {
        let n = r.u64()? as usize;
        if n > r.remaining() {
            return Err(crate::ModelError::error(
                "serialized FMU state: corrupt value count",
            ));
        }
        let mut v = Values {
            real: Vec::with_capacity(n),
            real_der: Vec::with_capacity(n),
            integer: Vec::with_capacity(n),
            boolean: Vec::with_capacity(n),
            string: Vec::with_capacity(n),
            string_version: new_version(),
        };
        for _ in 0..n {
            v.real.push(r.f64()?);
        }
        for _ in 0..n {
            v.real_der.push(r.f64()?);
        }
        for _ in 0..n {
            v.integer.push(r.u32()? as i32);
        }
        for _ in 0..n {
            v.boolean.push(r.u8()? != 0);
        }
        for _ in 0..n {
            v.string.push(r.string()?);
        }
        Ok(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Variable;

    fn table() -> Values {
        let mut info = ModelInfo::new("t", "strings and reals");
        info.add(Variable::parameter_string("file", "a.json", ""));
        info.add(Variable::parameter_real("x", 1.0, "m", ""));
        Values::from_info(&info)
    }

    /// A rollback copies the table into a snapshot and back: the strings must follow every
    /// change, also when the copy skips them because they did not change.
    #[test]
    fn copies_carry_the_strings_they_were_taken_with() {
        let mut live = table();
        let mut snap = Values::default();
        snap.clone_from(&live);
        assert_eq!(snap, live);
        live.set_string(0, "b.json");
        live.set_real(1, 2.0);
        assert_eq!(snap.string(0), "a.json");
        live.clone_from(&snap);
        assert_eq!((live.string(0), live.real(1)), ("a.json", 1.0));
        live.set_string(0, "c.json");
        snap.clone_from(&live);
        assert_eq!(snap.string(0), "c.json");
        // Two tables built apart from the same start values compare equal and copy correctly.
        let mut other = table();
        other.clone_from(&live);
        assert_eq!(other.string(0), "c.json");
        assert_eq!(other, live);
    }
}
