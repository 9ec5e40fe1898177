//! Reading JS input into plain Rust data, safely.
//!
//! A JS value is walked once, on the JS side, by `toJson` below, under a `catch` import: getters
//! and Proxy traps that throw, cycles, nesting deeper than `MAX_DEPTH`, BigInts, functions and
//! non-finite numbers all come back as a typed, located error instead of a JS exception unwinding
//! through wasm (which would leave the solver borrowed and the module's stack pointer lost). The
//! JSON text it produces is then parsed by serde_json (exact floats, bounded recursion, strict
//! array lengths) with the field path of any mismatch (`objectives[3].goal.value`). No JS code of
//! the caller runs after this point, so a call either converts fully or changes nothing.

use serde::de::DeserializeOwned;
use wasm_bindgen::prelude::*;

use crate::js_error;

/// Nesting depth of any input (a solver config needs 6).
const MAX_DEPTH: u32 = 32;
/// Characters of the JSON text of one input: the URDF limit plus room for everything else.
const MAX_CHARS: usize = brio_core::limits::MAX_URDF_BYTES + (4 << 20);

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

/// serde_json's message without its " at line 1 column 345" (the text is ours, not the caller's).
fn without_position(message: &str) -> &str {
    message.rfind(" at line ").map_or(message, |at| &message[..at])
}

/// Reads `value` (`what` names it in errors: "solver config", "solve input") as a `T`.
pub(crate) fn read<T: DeserializeOwned>(what: &str, value: &JsValue) -> Result<T, JsValue> {
    let json = to_json(value, what, MAX_DEPTH, MAX_CHARS as f64)?;
    let mut de = serde_json::Deserializer::from_str(&json);
    serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let message = e.inner().to_string();
        let at = if path == "." || path.is_empty() { String::new() } else { format!(" {path}") };
        let message = without_position(&message);
        // serde_json's words for an array longer than its fixed length.
        let message = if message == "trailing characters" { "has more elements than it takes" } else { message };
        js_error("invalidInput", &format!("{what}{at}: {message}"))
    })
}
