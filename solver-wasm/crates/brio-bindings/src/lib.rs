//! What every language binding of `brio-core` shares (the wasm facade `brio-wasm` and the Python
//! extension `brio-py`), so that both read the same input the same way and fail with the same words.
//!
//! A binding walks its host language's value (a JS object, a Python dict) once into JSON text,
//! refusing what is not plain data with a located [`BindingError`] (the walk itself is per host,
//! but keys are written into paths by [`key_path`] and limited by [`MAX_DEPTH`] and
//! [`MAX_CHARS`] in both), then [`from_json`] reads that text into brio-core's serde types with the
//! field path of any mismatch (`solver config objectives[3].goal.value: …`). Solver errors become
//! a [`BindingError`] with [`SolverError::kind`] as kind and its message, clipped to
//! [`MAX_MESSAGE_CHARS`] so a caller's long text is never echoed whole.

use brio_core::SolverError;
use serde::de::DeserializeOwned;

/// Nesting depth of any input (a solver config needs 6).
pub const MAX_DEPTH: usize = 32;
/// Characters of the JSON text of one input: the URDF limit plus room for everything else.
pub const MAX_CHARS: usize = brio_core::limits::MAX_URDF_BYTES + (4 << 20);
/// Longest message raised (characters).
pub const MAX_MESSAGE_CHARS: usize = 800;

/// An error as a binding raises it: a kind (`invalidUrdf`, `invalidInput`, `tooLarge`, …: the
/// [`SolverError::kind`] names) and the message, already clipped.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BindingError {
    pub kind: &'static str,
    pub message: String,
}

impl BindingError {
    pub fn new(kind: &'static str, message: &str) -> BindingError {
        BindingError { kind, message: clip(message) }
    }
}

impl From<SolverError> for BindingError {
    fn from(e: SolverError) -> BindingError {
        BindingError::new(e.kind(), &e.to_string())
    }
}

/// `message` cut to [`MAX_MESSAGE_CHARS`] characters, an ellipsis marking the cut.
pub fn clip(message: &str) -> String {
    match message.char_indices().nth(MAX_MESSAGE_CHARS) {
        Some((at, _)) => format!("{}…", &message[..at]),
        None => message.to_string(),
    }
}

fn is_identifier(key: &str) -> bool {
    let mut chars = key.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_' || c == '$') && chars.all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '$')
}

/// The path of member `key` of the value at `path`, as error messages print it: `goals.reach`,
/// or `goals["two words"]` for a key that is not an identifier (cut after 40 characters).
pub fn key_path(path: &str, key: &str) -> String {
    if is_identifier(key) {
        return if path.is_empty() { key.to_string() } else { format!("{path}.{key}") };
    }
    let shown: String = match key.char_indices().nth(40) {
        Some((at, _)) => format!("{}…", &key[..at]),
        None => key.to_string(),
    };
    format!("{path}[{}]", serde_json::Value::String(shown))
}

/// serde_json's message without its " at line 1 column 345" (the text is ours, not the caller's).
fn without_position(message: &str) -> &str {
    message.rfind(" at line ").map_or(message, |at| &message[..at])
}

/// Reads the JSON text of a walked input (`what` names it in errors: "solver config", "solve
/// input") as a `T`, or an `invalidInput` error naming the field path of the mismatch.
pub fn from_json<T: DeserializeOwned>(what: &str, json: &str) -> Result<T, BindingError> {
    let mut de = serde_json::Deserializer::from_str(json);
    serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let message = e.inner().to_string();
        let at = if path == "." || path.is_empty() { String::new() } else { format!(" {path}") };
        let message = without_position(&message);
        // serde_json's words for an array longer than its fixed length.
        let message = if message == "trailing characters" { "has more elements than it takes" } else { message };
        BindingError::new("invalidInput", &format!("{what}{at}: {message}"))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use brio_core::{SolveInput, SolverConfig};

    #[test]
    fn paths_name_identifiers_plainly_and_quote_the_rest() {
        assert_eq!(key_path("", "goals"), "goals");
        assert_eq!(key_path("goals", "reach"), "goals.reach");
        assert_eq!(key_path("goals", "two words"), "goals[\"two words\"]");
        assert_eq!(key_path("goals", "1st"), "goals[\"1st\"]");
        assert_eq!(key_path("x", &format!("{} ", "a".repeat(60))), format!("x[\"{}…\"]", "a".repeat(40)));
    }

    #[test]
    fn a_mismatch_names_its_field_path() {
        let e = from_json::<SolveInput>("solve input", r#"{"time":0,"goals":{"reach":{"type":"Translation","value":[1,2]}}}"#).unwrap_err();
        assert_eq!(e.kind, "invalidInput");
        assert!(e.message.starts_with("solve input goals.reach"), "{}", e.message);
        assert!(!e.message.contains("line 1"), "{}", e.message);
        let bound = r#"{"value":0,"delta":0}"#;
        let seven = format!(r#"{{"urdf":"","rootBounds":[{}]}}"#, [bound; 7].join(","));
        let e = from_json::<SolverConfig>("solver config", &seven).unwrap_err();
        assert_eq!(e.message, "solver config rootBounds: has more elements than it takes");
    }

    #[test]
    fn long_messages_are_clipped() {
        let e = BindingError::from(SolverError::InvalidInput { reason: "x".repeat(5000) });
        assert_eq!(e.kind, "invalidInput");
        assert_eq!(e.message.chars().count(), MAX_MESSAGE_CHARS + 1);
        assert!(e.message.ends_with('…'));
    }
}
