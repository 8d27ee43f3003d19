//! `--params FILE`: the parameters of an earlier `--json` document (its `params`) or of a
//! basin map's JSON (its first controller's), read strictly into [`Overrides`]: a key given
//! twice, a key no parameter has, a value of the wrong type and `null` outside `state` are
//! each one line naming the key. A pipe is read as a file is, but one with no writer is
//! refused at once instead of waiting for a writer that may never come.

use super::PARAMS_FLAGS;
use crate::engine::overrides::Overrides;
use serde::Deserialize;
use serde::de::{Deserializer, MapAccess, Visitor};
use serde_json::Value;
use std::fmt;
use std::io::Read;
use std::path::Path;

/// Why a `--params` file gives no parameters (the command line puts `--params FILE: `
/// before it).
#[derive(Debug, thiserror::Error)]
pub enum ParamsFileError {
    #[error("expected a JSON document: {0}")]
    NotJson(serde_json::Error),
    #[error("expected a --json document (or a --figure basin JSON) with its `params`")]
    NoParams,
    #[error("params.{key}: expected only {}", PARAMS_FLAGS.join(", "))]
    UnknownKey { key: String },
    #[error("params.{key} null: expected a value (null stands for \"none given\" in state only)")]
    Null { key: String },
    /// A value of the wrong type: as the file gives it, and what the key takes.
    #[error("params.{key} {shown}: expected {expected}")]
    WrongType {
        key: String,
        shown: String,
        expected: String,
    },
    #[error("cannot read it: {0}")]
    Unreadable(std::io::Error),
    #[error("a pipe with no writer, nothing to read: start its writer first, or give a file")]
    NoWriter,
    #[error("cannot read it: expected UTF-8 text")]
    NotUtf8,
}

/// The parameters the file gives.
pub fn read(path: &Path) -> Result<Overrides, ParamsFileError> {
    let text = read_text(path)?;
    let document: Document = serde_json::from_str(&text).map_err(ParamsFileError::NotJson)?;
    let entries = document
        .params
        .or_else(|| document.controllers.into_iter().flatten().next()?.params)
        .ok_or(ParamsFileError::NoParams)?;
    entries
        .0
        .into_iter()
        .try_fold(Overrides::default(), |so_far, (key, value)| {
            Ok(entry(&key, value)?.or(so_far))
        })
}

/// One key of `params`, as the one parameter it gives.
fn entry(key: &str, value: Value) -> Result<Overrides, ParamsFileError> {
    let key_string = || key.to_string();
    if !PARAMS_FLAGS.contains(&key) {
        return Err(ParamsFileError::UnknownKey { key: key_string() });
    }
    if value.is_null() && key != "state" {
        return Err(ParamsFileError::Null { key: key_string() });
    }
    let shown = value.to_string();
    let mut one = serde_json::Map::new();
    one.insert(key.to_string(), value);
    serde_json::from_value(Value::Object(one)).map_err(|e| ParamsFileError::WrongType {
        key: key_string(),
        shown,
        expected: expected(&e.to_string()),
    })
}

/// serde's "invalid type: string \"x\", expected f64" as what the key takes.
fn expected(error: &str) -> String {
    let wanted = error.rsplit("expected ").next().unwrap_or(error);
    match wanted {
        "f64" => "a number".into(),
        "u64" | "u32" | "usize" => "a non-negative integer".into(),
        "a sequence" => "a list of numbers".into(),
        other => other.to_string(),
    }
}

/// A document's keys that matter here; the rest (the curve, the maps) are skipped.
#[derive(Deserialize)]
struct Document {
    params: Option<Entries>,
    controllers: Option<Vec<Controller>>,
}

#[derive(Deserialize)]
struct Controller {
    params: Option<Entries>,
}

/// An object's entries in order, a key given twice refused (serde_json's map would keep
/// the last without a word).
struct Entries(Vec<(String, Value)>);

impl<'de> Deserialize<'de> for Entries {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Keys;
        impl<'de> Visitor<'de> for Keys {
            type Value = Entries;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an object of parameters")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Entries, A::Error> {
                let mut entries: Vec<(String, Value)> = Vec::new();
                while let Some(key) = map.next_key::<String>()? {
                    if entries.iter().any(|(k, _)| *k == key) {
                        return Err(serde::de::Error::custom(format!(
                            "params.{key}: given twice (expected each key once)"
                        )));
                    }
                    let value = map.next_value()?;
                    entries.push((key, value));
                }
                Ok(Entries(entries))
            }
        }
        d.deserialize_map(Keys)
    }
}

/// The file's text. A pipe is opened without waiting for a writer: with none, the read
/// finds nothing at once and that is the error; with one, the rest is read as usual.
fn read_text(path: &Path) -> Result<String, ParamsFileError> {
    use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
    use std::os::unix::io::AsRawFd;
    let cannot = ParamsFileError::Unreadable;
    let mut file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
        .map_err(cannot)?;
    let mut data = Vec::new();
    if file.metadata().map_err(cannot)?.file_type().is_fifo() {
        let mut first = [0u8; 4096];
        match file.read(&mut first) {
            Ok(0) => return Err(ParamsFileError::NoWriter),
            Ok(n) => data.extend_from_slice(&first[..n]),
            // a writer is there and has not written yet
            Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {}
            Err(e) => return Err(cannot(e)),
        }
    }
    // SAFETY: fcntl on the descriptor the file owns, clearing a status flag.
    unsafe {
        let fd = file.as_raw_fd();
        let flags = libc::fcntl(fd, libc::F_GETFL);
        if flags >= 0 {
            libc::fcntl(fd, libc::F_SETFL, flags & !libc::O_NONBLOCK);
        }
    }
    file.read_to_end(&mut data).map_err(cannot)?;
    String::from_utf8(data).map_err(|_| ParamsFileError::NotUtf8)
}
