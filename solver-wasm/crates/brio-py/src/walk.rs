//! Reading Python input into plain Rust data: the Python twin of the wasm facade's `toJson` walk.
//!
//! A value is walked once into JSON text, then read by `brio_bindings::from_json` into brio-core's
//! serde types, exactly as the JS input is: so the same dict is accepted or refused the same way,
//! with the same field paths and words (`solve input: goals.reach.value[1] is NaN, not a finite
//! number`). Plain data is dicts (any mapping with string keys), lists and tuples, numbers (NaN and
//! ±inf refused), strings, booleans and None; numpy arrays and scalars (`tolist()`) and brio's
//! typed classes (`to_dict()`) are read as the plain data they stand for. Cycles, nesting deeper
//! than `MAX_DEPTH` and text longer than `MAX_CHARS` are refused as typed errors, and an exception
//! raised by a `to_dict()` or a mapping becomes `invalidInput` naming where, so that nothing of the
//! caller's runs while the solver is in use and a call either converts fully or changes nothing.

use std::fmt::Write as _;

use brio_bindings::{key_path, BindingError, MAX_CHARS, MAX_DEPTH};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyMapping, PyString, PyTuple};

/// The JSON text being written and what the walk needs to refuse bad input.
pub(crate) struct Walk<'a> {
    what: &'a str,
    out: String,
    /// Addresses of the containers being walked (for cycles).
    ancestors: Vec<usize>,
}

/// An integral float is written as an integer, as JavaScript prints it (`7`, not `7.0`), so that
/// `seed=7.0` is read as JS reads `seed: 7`; only up to 2^53, where every integer is exact.
const EXACT_INTEGERS: f64 = 9_007_199_254_740_992.0;

impl<'a> Walk<'a> {
    /// A walk of the input `what` ("solver config", "solve input") into a JSON object.
    pub fn object(what: &'a str) -> Walk<'a> {
        Walk { what, out: String::from("{"), ancestors: Vec::new() }
    }

    /// The JSON text of a whole value (a JS-shaped config dict).
    pub fn whole(what: &'a str, value: &Bound<'_, PyAny>) -> Result<String, BindingError> {
        let mut walk = Walk { what, out: String::new(), ancestors: Vec::new() };
        walk.value(value, "", 0)?;
        Ok(walk.out)
    }

    /// Adds member `key` (a JS field name: `initialJoints`) with the value `value`.
    pub fn field(&mut self, key: &str, value: &Bound<'_, PyAny>) -> Result<(), BindingError> {
        self.member(key);
        self.value(value, key, 1)
    }

    /// Adds member `key` with a float (no walk needed).
    pub fn number_field(&mut self, key: &str, value: f64) -> Result<(), BindingError> {
        self.member(key);
        self.number(value, key)
    }

    fn member(&mut self, key: &str) {
        if self.out.len() > 1 {
            self.out.push(',');
        }
        self.string(key);
        self.out.push(':');
    }

    /// The JSON text of the object.
    pub fn finish(mut self) -> String {
        self.out.push('}');
        self.out
    }

    fn fail(&self, kind: &'static str, path: &str, message: &str) -> BindingError {
        let at = if path.is_empty() { "the value" } else { path };
        BindingError::new(kind, &format!("{}: {at} {message}", self.what))
    }

    fn string(&mut self, s: &str) {
        // Writing into a String cannot fail.
        let _ = serde_json::to_writer(StringWriter(&mut self.out), s);
    }

    fn number(&mut self, v: f64, path: &str) -> Result<(), BindingError> {
        if !v.is_finite() {
            let shown = if v.is_nan() {
                "NaN"
            } else if v > 0.0 {
                "Infinity"
            } else {
                "-Infinity"
            };
            return Err(self.fail("invalidNumber", path, &format!("is {shown}, not a finite number")));
        }
        if v == 0.0 && v.is_sign_negative() {
            self.out.push_str("-0.0");
        } else if v.fract() == 0.0 && v.abs() <= EXACT_INTEGERS {
            let _ = write!(self.out, "{}", v as i64);
        } else {
            let _ = serde_json::to_writer(StringWriter(&mut self.out), &v);
        }
        Ok(())
    }

    fn check_size(&self, path: &str) -> Result<(), BindingError> {
        if self.out.len() > MAX_CHARS {
            return Err(self.fail("tooLarge", path, &format!("makes the input longer than {MAX_CHARS} characters")));
        }
        Ok(())
    }

    fn value(&mut self, v: &Bound<'_, PyAny>, path: &str, depth: usize) -> Result<(), BindingError> {
        if v.is_none() {
            self.out.push_str("null");
            return Ok(());
        }
        if let Ok(b) = v.cast::<PyBool>() {
            self.out.push_str(if b.is_true() { "true" } else { "false" });
            return Ok(());
        }
        if let Ok(f) = v.cast::<PyFloat>() {
            return self.number(f.value(), path);
        }
        if let Ok(i) = v.cast::<PyInt>() {
            return self.integer(i, path);
        }
        if let Ok(s) = v.cast::<PyString>() {
            let text = s.to_str().map_err(|e| self.fail("invalidInput", path, &format!("is not valid text: {e}")))?;
            self.string(text);
            return self.check_size(path);
        }
        if depth >= MAX_DEPTH {
            return Err(self.fail("tooLarge", path, &format!("is nested more than {MAX_DEPTH} levels deep")));
        }
        let address = v.as_ptr() as usize;
        if self.ancestors.contains(&address) {
            return Err(self.fail("invalidInput", path, "contains itself (a cycle)"));
        }
        self.ancestors.push(address);
        let walked = self.container(v, path, depth);
        self.ancestors.pop();
        walked
    }

    fn integer(&mut self, i: &Bound<'_, PyInt>, path: &str) -> Result<(), BindingError> {
        if let Ok(n) = i.extract::<i64>() {
            let _ = write!(self.out, "{n}");
            return Ok(());
        }
        if let Ok(n) = i.extract::<u64>() {
            let _ = write!(self.out, "{n}");
            return Ok(());
        }
        match i.extract::<f64>() {
            Ok(f) => self.number(f, path),
            Err(_) => Err(self.fail("invalidNumber", path, "is an integer too large for a number")),
        }
    }

    fn container(&mut self, v: &Bound<'_, PyAny>, path: &str, depth: usize) -> Result<(), BindingError> {
        if let Ok(d) = v.cast::<PyDict>() {
            return self.mapping(d.iter().map(Ok), path, depth);
        }
        if let Ok(list) = v.cast::<PyList>() {
            return self.sequence(list.iter(), path, depth);
        }
        if let Ok(tuple) = v.cast::<PyTuple>() {
            return self.sequence(tuple.iter(), path, depth);
        }
        let py = v.py();
        // brio's typed classes, then numpy arrays and scalars: read as the plain data they stand for.
        for method in [intern!(py, "to_dict"), intern!(py, "tolist")] {
            if v.hasattr(method).unwrap_or(false) {
                let plain = v.call_method0(method).map_err(|e| self.could_not_read(path, &e))?;
                return self.value(&plain, path, depth + 1);
            }
        }
        if let Ok(m) = v.cast::<PyMapping>() {
            let items = m.items().map_err(|e| self.could_not_read(path, &e))?;
            return self.mapping(items.iter().map(|item| item.extract::<(Bound<'_, PyAny>, Bound<'_, PyAny>)>()), path, depth);
        }
        let type_name = v.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "object".into());
        Err(self.fail("invalidInput", path, &format!("is a {type_name}; only plain data (dicts, lists, numbers, strings, booleans) is accepted")))
    }

    fn could_not_read(&self, path: &str, e: &PyErr) -> BindingError {
        let message: String = e.to_string().chars().take(200).collect();
        self.fail("invalidInput", path, &format!("could not be read: {message}"))
    }

    fn sequence<'py>(&mut self, items: impl Iterator<Item = Bound<'py, PyAny>>, path: &str, depth: usize) -> Result<(), BindingError> {
        self.out.push('[');
        for (i, item) in items.enumerate() {
            if i > 0 {
                self.out.push(',');
            }
            self.value(&item, &format!("{path}[{i}]"), depth + 1)?;
            self.check_size(path)?;
        }
        self.out.push(']');
        Ok(())
    }

    fn mapping<'py>(
        &mut self,
        items: impl Iterator<Item = PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)>>,
        path: &str,
        depth: usize,
    ) -> Result<(), BindingError> {
        self.out.push('{');
        let mut first = true;
        for item in items {
            let (key, value) = item.map_err(|e| self.could_not_read(path, &e))?;
            let Ok(key) = key.cast::<PyString>() else {
                return Err(self.fail("invalidInput", path, "has a key that is not a string"));
            };
            let key = key.to_str().map_err(|e| self.fail("invalidInput", path, &format!("has a key that is not valid text: {e}")))?;
            if !first {
                self.out.push(',');
            }
            first = false;
            self.string(key);
            self.out.push(':');
            self.value(&value, &key_path(path, key), depth + 1)?;
            self.check_size(path)?;
        }
        self.out.push('}');
        Ok(())
    }
}

/// Lets `serde_json::to_writer` append to a String: it writes the JSON text of a `&str` in pieces
/// cut at ASCII escapes, and numbers in ASCII, so every piece is whole UTF-8.
struct StringWriter<'a>(&'a mut String);

impl std::io::Write for StringWriter<'_> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let text = std::str::from_utf8(buf).map_err(|e| std::io::Error::new(std::io::ErrorKind::InvalidData, e))?;
        self.0.push_str(text);
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}
