//! Reading JS input into plain Rust data, safely.
//!
//! A JS value is walked once, on the JS side, by `toJson` below, under a `catch` import: getters
//! and Proxy traps that throw, cycles, nesting deeper than `MAX_DEPTH`, BigInts, functions and
//! non-finite numbers all come back as a typed, located error instead of a JS exception unwinding
//! through wasm (which would leave the solver borrowed and the module's stack pointer lost). The
//! JSON text it produces is then parsed by serde_json (exact floats, bounded recursion, strict
//! array lengths) with the field path of any mismatch (`objectives[3].goal.value`), by
//! `brio_bindings::from_json`, as in the Python extension. No JS code of
//! the caller runs after this point, so a call either converts fully or changes nothing.

use brio_bindings::{MAX_CHARS, MAX_DEPTH};
use serde::de::DeserializeOwned;
use wasm_bindgen::prelude::*;

use crate::binding_error;

#[wasm_bindgen(inline_js = r#"
const IDENT = /^[A-Za-z_$][\w$]*$/;
export function toJson(value, what, maxDepth, maxChars) {
  let chars = 0;
  const ancestors = [];
  const fail = (kind, path, message) => {
    const e = new Error(`${what}: ${path === '' ? 'the value' : path} ${message}`);
    e.name = kind;
    e.brioInput = true;
    throw e;
  };
  const key = (path, k) => (IDENT.test(k) ? (path === '' ? k : `${path}.${k}`) : `${path}[${JSON.stringify(k.length > 40 ? k.slice(0, 40) + '…' : k)}]`);
  const count = (path, n) => {
    chars += n;
    if (chars > maxChars) fail('tooLarge', path, `makes the input longer than ${maxChars} characters`);
  };
  const walk = (v, path, depth) => {
    switch (typeof v) {
      case 'number':
        if (!Number.isFinite(v)) fail('invalidNumber', path, `is ${v}, not a finite number`);
        count(path, 24);
        return Object.is(v, -0) ? '-0.0' : String(v);
      case 'string':
        count(path, v.length + 2);
        return JSON.stringify(v);
      case 'boolean':
        count(path, 5);
        return v ? 'true' : 'false';
      case 'undefined':
        return undefined;
      case 'bigint':
        return fail('invalidInput', path, 'is a BigInt; use a number');
      case 'object':
        break;
      default:
        return fail('invalidInput', path, `is a ${typeof v}; only plain data (objects, arrays, numbers, strings, booleans) is accepted`);
    }
    if (v === null) return 'null';
    if (depth >= maxDepth) fail('tooLarge', path, `is nested more than ${maxDepth} levels deep`);
    if (ancestors.includes(v)) fail('invalidInput', path, 'contains itself (a cycle)');
    ancestors.push(v);
    let out;
    try {
      if (Array.isArray(v) || ArrayBuffer.isView(v)) {
        const n = v.length;
        count(path, n + 2);
        const items = new Array(n);
        for (let i = 0; i < n; i++) items[i] = walk(v[i], `${path}[${i}]`, depth + 1) ?? 'null';
        out = `[${items.join(',')}]`;
      } else {
        const keys = v instanceof Map ? [...v.keys()] : Object.keys(v);
        const parts = [];
        for (const k of keys) {
          if (typeof k !== 'string') fail('invalidInput', path, 'has a key that is not a string');
          const p = key(path, k);
          let child;
          try {
            child = v instanceof Map ? v.get(k) : v[k];
          } catch (e) {
            fail('invalidInput', p, `could not be read: ${String(e && e.message ? e.message : e).slice(0, 200)}`);
          }
          const item = walk(child, p, depth + 1);
          if (item !== undefined) {
            count(p, k.length + 3);
            parts.push(`${JSON.stringify(k)}:${item}`);
          }
        }
        out = `{${parts.join(',')}}`;
      }
    } catch (e) {
      if (e && e.brioInput) throw e;
      fail('invalidInput', path, `could not be read: ${e && e.message ? String(e.message).slice(0, 200) : String(e).slice(0, 200)}`);
    }
    ancestors.pop();
    return out;
  };
  return walk(value, '', 0) ?? 'null';
}
"#)]
extern "C" {
    #[wasm_bindgen(catch, js_name = toJson)]
    fn to_json(value: &JsValue, what: &str, max_depth: u32, max_chars: f64) -> Result<String, JsValue>;
}

/// Reads `value` (`what` names it in errors: "solver config", "solve input") as a `T`.
pub(crate) fn read<T: DeserializeOwned>(what: &str, value: &JsValue) -> Result<T, JsValue> {
    let json = to_json(value, what, MAX_DEPTH as u32, MAX_CHARS as f64)?;
    brio_bindings::from_json(what, &json).map_err(binding_error)
}
