//! Reading a [`Goal`] from its JSON shape, `{ "type": "Translation", "value": [x, y, z] }`, with
//! errors that point into it. serde's derived reader for an internally tagged enum buffers the
//! whole object before it knows the type, so a wrong number deep inside was reported at the goal
//! ("goals.reach: invalid type…") and an unknown field was dropped without a word. Here the type is
//! read first and the rest of the same object goes straight into that type's fields: the field path
//! reaches the culprit (`goals.reach.value[1]`), and a field the type does not have is an error.
//! An object whose "type" comes later (every caller writes it first) is read from a buffer: the
//! message then names the field, not its index.

use serde::de::value::MapAccessDeserializer;
use serde::de::{DeserializeOwned, Error, MapAccess, Visitor};
use serde::{Deserialize, Deserializer};

use crate::goals::{Goal, GoalType};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Value<T> {
    value: T,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct EllipseFields {
    translation: [f64; 3],
    rotation: [f64; 4],
    size: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RotationRangeFields {
    rotation: [f64; 4],
    delta: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ScalarRangeFields {
    value: f64,
    delta: f64,
}

/// The fields of a goal of type `t`, read by `read` (from the rest of the object or a buffer).
fn fields<E>(t: GoalType, read: impl Reader<E>) -> Result<Goal, E> {
    Ok(match t {
        GoalType::Translation => Goal::Translation { value: read.read::<Value<[f64; 3]>>()?.value },
        GoalType::Rotation => Goal::Rotation { value: read.read::<Value<[f64; 4]>>()?.value },
        GoalType::Scalar => Goal::Scalar { value: read.read::<Value<f64>>()?.value },
        GoalType::Size => Goal::Size { value: read.read::<Value<[f64; 3]>>()?.value },
        GoalType::Ellipse => {
            let f: EllipseFields = read.read()?;
            Goal::Ellipse { translation: f.translation, rotation: f.rotation, size: f.size }
        }
        GoalType::RotationRange => {
            let f: RotationRangeFields = read.read()?;
            Goal::RotationRange { rotation: f.rotation, delta: f.delta }
        }
        GoalType::ScalarRange => {
            let f: ScalarRangeFields = read.read()?;
            Goal::ScalarRange { value: f.value, delta: f.delta }
        }
    })
}

/// One way to read a goal's fields once its type is known.
trait Reader<E> {
    fn read<T: DeserializeOwned>(self) -> Result<T, E>;
}

/// The rest of the object being read, entry by entry (keeps the field path).
struct Rest<A>(A);

impl<'de, A: MapAccess<'de>> Reader<A::Error> for Rest<A> {
    fn read<T: DeserializeOwned>(self) -> Result<T, A::Error> {
        T::deserialize(MapAccessDeserializer::new(self.0))
    }
}

/// The fields read before the type, as JSON values.
struct Buffered(serde_json::Map<String, serde_json::Value>);

impl<E: Error> Reader<E> for Buffered {
    fn read<T: DeserializeOwned>(self) -> Result<T, E> {
        T::deserialize(serde_json::Value::Object(self.0)).map_err(E::custom)
    }
}

struct GoalVisitor;

impl<'de> Visitor<'de> for GoalVisitor {
    type Value = Goal;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a goal: an object with a \"type\" (Translation, Rotation, Scalar, Size, Ellipse, RotationRange or ScalarRange) and its fields")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Goal, A::Error> {
        let mut before = serde_json::Map::new();
        while let Some(key) = map.next_key::<String>()? {
            if key == "type" {
                let t: GoalType = map.next_value()?;
                if before.is_empty() {
                    return fields(t, Rest(map));
                }
                while let Some((k, v)) = map.next_entry::<String, serde_json::Value>()? {
                    before.insert(k, v);
                }
                return fields(t, Buffered(before));
            }
            let v: serde_json::Value = map.next_value()?;
            before.insert(key, v);
        }
        Err(A::Error::missing_field("type"))
    }
}

impl<'de> Deserialize<'de> for Goal {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Goal, D::Error> {
        d.deserialize_map(GoalVisitor)
    }
}
