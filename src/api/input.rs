//! Reading the caller's inputs into the API's structs, with errors in the page's words.
//!
//! The JS boundary (`src/wasm.rs`) never lets serde or js-sys touch a caller's object: it takes
//! a *snapshot* first (one JS function, every read inside try/catch, depth and size capped) and
//! hands over inert plain data as text. This module decodes that text into [`Plain`] and reads
//! a [`Plain`] into any `Deserialize` struct with its own serde `Deserializer`, so that every
//! error names the field by its path (`params.damping.thetaB[1]`, `options.mode`) and states
//! the rule in plain words (`must be a whole number >= 0 (got 1.5)`, `must be one of "up",
//! "down", "both" (got "Up")`, `unknown field (expected one of: …)`), never in serde's
//! (`invalid type: floating point`, `expected usize`). Every unknown key is rejected, whatever
//! its name (`constructor`, `__proto__`), and all unknown keys of an object are named.
//!
//! No crate reads a value tree into serde structs with messages of one's own: serde's own
//! `de::value` deserializers and serde-wasm-bindgen word their errors in Rust terms, and
//! `serde_path_to_error` only adds the path to them. Hence the ~300 lines below.
//!
//! Snapshot text format (JSON, produced by `rb_snapshot` in `src/wasm.rs`): finite numbers,
//! strings, booleans and null as themselves; an array as `{"a":[…]}`; an object as
//! `{"o":[key, value, key, value, …]}` (keys in the caller's order); anything else as
//! `{"x":"NaN" | "Infinity" | "-Infinity" | "undefined" | "a function" | …}`.

use crate::text::{num, quoted, truncate};
use serde::de::{self, DeserializeOwned, DeserializeSeed, EnumAccess, MapAccess, SeqAccess, VariantAccess, Visitor};
use serde::Deserialize;
use std::fmt;

/// Inert plain data: what a caller's input is read as.
#[derive(Clone, Debug, PartialEq)]
pub enum Plain {
    /// `null` (and `undefined` inside arrays).
    Null,
    /// A boolean.
    Bool(bool),
    /// A number (NaN and ±Infinity included: the rules of each field reject them).
    Num(f64),
    /// A string.
    Str(String),
    /// An Array or typed array.
    Arr(Vec<Plain>),
    /// A plain object, keys in order (keys whose value is `undefined` are left out, as absent).
    Obj(Vec<(String, Plain)>),
    /// Anything else, described in words: "undefined", "a function", "a BigInt", "a symbol",
    /// "a Map", "an object of a class".
    Other(String),
}

/// An input rejected by a reading rule: the field (`params.mP[3]`, `options.mode`) and the rule.
#[derive(Clone, Debug, PartialEq)]
pub struct InputError {
    /// Path of the offending field.
    pub path: String,
    /// The rule, in plain words.
    pub rule: String,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.path, self.rule)
    }
}

impl std::error::Error for InputError {}

impl Plain {
    /// Decode snapshot text (format in the module documentation).
    pub fn from_snapshot(text: &str) -> Result<Plain, String> {
        serde_json::from_str(text).map_err(|e| format!("internal: unreadable input snapshot ({e})"))
    }

    /// Plain JSON (objects, arrays, …; keys sorted) as [`Plain`]: for tests and native callers.
    pub fn from_json(v: &serde_json::Value) -> Plain {
        use serde_json::Value as V;
        match v {
            V::Null => Plain::Null,
            V::Bool(b) => Plain::Bool(*b),
            V::Number(n) => Plain::Num(n.as_f64().unwrap_or(f64::NAN)),
            V::String(s) => Plain::Str(s.clone()),
            V::Array(a) => Plain::Arr(a.iter().map(Plain::from_json).collect()),
            V::Object(o) => Plain::Obj(o.iter().map(|(k, v)| (k.clone(), Plain::from_json(v))).collect()),
        }
    }

    /// The value in words, for "(got …)".
    pub fn describe(&self) -> String {
        match self {
            Plain::Null => "null".into(),
            Plain::Bool(b) => b.to_string(),
            Plain::Num(v) => num(*v),
            Plain::Str(s) => format!("the string {}", quoted(s)),
            Plain::Arr(a) => format!("an array of length {}", a.len()),
            Plain::Obj(_) => "an object".into(),
            Plain::Other(s) => s.clone(),
        }
    }

    /// The value as a number, if it is one.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Plain::Num(v) => Some(*v),
            _ => None,
        }
    }

    /// The value under `key` of an object.
    pub fn get(&self, key: &str) -> Option<&Plain> {
        match self {
            Plain::Obj(kv) => kv.iter().find(|(k, _)| k == key).map(|(_, v)| v),
            _ => None,
        }
    }
}

/// Read `v` (the caller's `root`, e.g. "params" or "options") into `T`. `undefined` or `null`
/// options read as `{}` when `empty_as_object` (all defaults).
pub fn read<T: DeserializeOwned>(v: &Plain, root: &str, empty_as_object: bool) -> Result<T, InputError> {
    let empty = Plain::Obj(Vec::new());
    let v = match v {
        Plain::Null | Plain::Other(_) if empty_as_object && is_absent(v) => &empty,
        _ => v,
    };
    let path = Path::Root(root);
    T::deserialize(De { v, path: &path }).map_err(|e| {
        let e = e.at(&path);
        InputError { path: e.path.unwrap_or_else(|| root.to_string()), rule: truncate(&e.rule, 300) }
    })
}

fn is_absent(v: &Plain) -> bool {
    matches!(v, Plain::Null) || matches!(v, Plain::Other(s) if s == "undefined")
}

// ---------------------------------------------------------------------------------------------
// Snapshot decoding

struct PlainVisitor;

impl<'de> Visitor<'de> for PlainVisitor {
    type Value = Plain;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a snapshot value")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Plain, E> {
        Ok(Plain::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Plain, E> {
        Ok(Plain::Num(v as f64))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Plain, E> {
        Ok(Plain::Num(v as f64))
    }
    fn visit_f64<E>(self, v: f64) -> Result<Plain, E> {
        Ok(Plain::Num(v))
    }
    fn visit_str<E>(self, v: &str) -> Result<Plain, E> {
        Ok(Plain::Str(v.to_string()))
    }
    fn visit_string<E>(self, v: String) -> Result<Plain, E> {
        Ok(Plain::Str(v))
    }
    fn visit_unit<E>(self) -> Result<Plain, E> {
        Ok(Plain::Null)
    }
    fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Plain, A::Error> {
        let tag: String = m.next_key()?.ok_or_else(|| de::Error::custom("empty tag"))?;
        let v = match tag.as_str() {
            "a" => Plain::Arr(m.next_value::<Vec<Plain>>()?),
            "o" => {
                let flat: Vec<Plain> = m.next_value()?;
                if flat.len() % 2 != 0 {
                    return Err(de::Error::custom("odd object list"));
                }
                let mut kv = Vec::with_capacity(flat.len() / 2);
                let mut it = flat.into_iter();
                while let (Some(k), Some(v)) = (it.next(), it.next()) {
                    match k {
                        Plain::Str(k) => kv.push((k, v)),
                        _ => return Err(de::Error::custom("object key is not a string")),
                    }
                }
                Plain::Obj(kv)
            }
            "x" => {
                let s: String = m.next_value()?;
                match s.as_str() {
                    "NaN" => Plain::Num(f64::NAN),
                    "Infinity" => Plain::Num(f64::INFINITY),
                    "-Infinity" => Plain::Num(f64::NEG_INFINITY),
                    _ => Plain::Other(s),
                }
            }
            _ => return Err(de::Error::custom("unknown tag")),
        };
        if m.next_key::<String>()?.is_some() {
            return Err(de::Error::custom("more than one tag"));
        }
        Ok(v)
    }
}

impl<'de> Deserialize<'de> for Plain {
    fn deserialize<D: de::Deserializer<'de>>(d: D) -> Result<Plain, D::Error> {
        d.deserialize_any(PlainVisitor)
    }
}

// ---------------------------------------------------------------------------------------------
// Paths and errors

#[derive(Clone, Copy)]
enum Path<'a> {
    Root(&'a str),
    Key(&'a Path<'a>, &'a str),
    Index(&'a Path<'a>, usize),
}

impl Path<'_> {
    fn render(&self) -> String {
        match self {
            Path::Root(r) => r.to_string(),
            Path::Key(p, k) => format!("{}{}", p.render(), key_segment(k)),
            Path::Index(p, i) => format!("{}[{i}]", p.render()),
        }
    }
    fn is_options(&self) -> bool {
        matches!(self, Path::Root(r) if *r == "options")
    }
}

/// One step of a path given from outside (the JS snapshot's failure path).
#[derive(Clone, Debug, PartialEq)]
pub enum Segment {
    /// An object key.
    Key(String),
    /// An array index.
    Index(usize),
}

/// `root` and `segments` as a message path: `params.damping.thetaA[2]`, `options["a b"]`.
pub fn path_string(root: &str, segments: &[Segment]) -> String {
    let mut s = root.to_string();
    for seg in segments {
        match seg {
            Segment::Key(k) => s.push_str(&key_segment(k)),
            Segment::Index(i) => s.push_str(&format!("[{i}]")),
        }
    }
    s
}

/// `.name` for identifier-like keys, `["odd key"]` (cut to 40 characters) otherwise.
fn key_segment(k: &str) -> String {
    let ident = !k.is_empty() && !k.starts_with(|c: char| c.is_ascii_digit()) && k.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '$');
    if ident && k.len() <= 40 {
        format!(".{k}")
    } else {
        let cut = truncate(k, 40);
        format!("[{}]", serde_json::to_string(&cut).unwrap_or_else(|_| "\"?\"".into()))
    }
}

#[derive(Debug)]
struct DeError {
    /// Set by the deserializer of the node the error belongs to.
    path: Option<String>,
    /// A key below that node (missing field).
    key: Option<String>,
    rule: String,
}

impl DeError {
    fn rule(rule: impl Into<String>) -> Self {
        DeError { path: None, key: None, rule: rule.into() }
    }
    fn at(mut self, path: &Path) -> Self {
        if self.path.is_none() {
            let mut p = path.render();
            if let Some(k) = self.key.take() {
                p.push_str(&key_segment(&k));
            }
            self.path = Some(p);
        }
        self
    }
}

impl fmt::Display for DeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.rule)
    }
}

impl std::error::Error for DeError {}

/// Serde's expectation words ("f64", "usize", "struct Params") in the page's words.
fn expected_words(exp: &dyn de::Expected) -> String {
    let e = exp.to_string();
    match e.as_str() {
        "f64" | "f32" => "a number".into(),
        "usize" | "u64" | "u32" | "u16" | "u8" => "a whole number >= 0".into(),
        "isize" | "i64" | "i32" | "i16" | "i8" => "a whole number".into(),
        "a boolean" | "a string" => e,
        "a sequence" => "an array".into(),
        _ if e.starts_with("struct ") || e.starts_with("a map") => "a plain object".into(),
        _ if e.starts_with("enum ") => "one of the listed names".into(),
        _ if e.starts_with("an array of length ") || e.starts_with("a tuple of size ") => format!("an array of length {}", e.rsplit(' ').next().unwrap_or("?")),
        _ => "a value of another kind".into(),
    }
}

fn unexpected_words(u: de::Unexpected) -> String {
    use de::Unexpected as U;
    match u {
        U::Bool(b) => b.to_string(),
        U::Unsigned(v) => num(v as f64),
        U::Signed(v) => num(v as f64),
        U::Float(v) => num(v),
        U::Char(c) => format!("the string {}", quoted(&c.to_string())),
        U::Str(s) => format!("the string {}", quoted(s)),
        U::Unit | U::Option => "null".into(),
        U::Seq => "an array".into(),
        U::Map | U::Enum | U::StructVariant => "an object".into(),
        _ => "a value of another kind".into(),
    }
}

fn one_of(names: &[&str]) -> String {
    names.iter().map(|n| format!("\"{n}\"")).collect::<Vec<_>>().join(", ")
}

impl de::Error for DeError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        DeError::rule(msg.to_string())
    }
    fn invalid_type(unexp: de::Unexpected, exp: &dyn de::Expected) -> Self {
        DeError::rule(format!("must be {} (got {})", expected_words(exp), unexpected_words(unexp)))
    }
    fn invalid_value(unexp: de::Unexpected, exp: &dyn de::Expected) -> Self {
        // serde's usize visitor on a 32-bit target: a whole number too large for it
        if let (de::Unexpected::Unsigned(v), "usize") = (unexp, exp.to_string().as_str()) {
            return DeError::rule(format!("must be a whole number of at most {} (got {})", num(usize::MAX as f64), num(v as f64)));
        }
        DeError::rule(format!("must be {} (got {})", expected_words(exp), unexpected_words(unexp)))
    }
    fn invalid_length(len: usize, exp: &dyn de::Expected) -> Self {
        DeError::rule(format!("must be {} (got length {len})", expected_words(exp)))
    }
    fn unknown_variant(variant: &str, expected: &'static [&'static str]) -> Self {
        DeError::rule(format!("must be one of {} (got {})", one_of(expected), quoted(variant)))
    }
    fn unknown_field(field: &str, expected: &'static [&'static str]) -> Self {
        DeError { path: None, key: Some(field.to_string()), rule: format!("unknown field (expected one of: {})", expected.join(", ")) }
    }
    fn missing_field(field: &'static str) -> Self {
        DeError { path: None, key: Some(field.to_string()), rule: "is required".into() }
    }
    fn duplicate_field(field: &'static str) -> Self {
        DeError { path: None, key: Some(field.to_string()), rule: "is given twice".into() }
    }
}

// ---------------------------------------------------------------------------------------------
// The deserializer

struct De<'de, 'p> {
    v: &'de Plain,
    path: &'p Path<'p>,
}

impl<'de, 'p> De<'de, 'p> {
    fn fail<T>(&self, rule: String) -> Result<T, DeError> {
        Err(DeError::rule(rule).at(self.path))
    }
    fn integer(&self, signed: bool) -> Result<f64, DeError> {
        const MAX: f64 = 9007199254740991.0; // 2^53 − 1: every whole number up to it is exact
        match self.v {
            Plain::Num(v) if v.is_finite() && v.fract() == 0.0 && v.abs() <= MAX && (signed || *v >= 0.0) => Ok(*v),
            Plain::Num(v) if v.is_finite() && v.fract() == 0.0 && !signed && *v < 0.0 => self.fail(format!("must be a whole number >= 0 (got {})", num(*v))),
            Plain::Num(v) if v.is_finite() && v.fract() == 0.0 => self.fail(format!("must be a whole number of at most 9.0072e15 in size (got {})", num(*v))),
            other => self.fail(format!("must be a whole number{} (got {})", if signed { "" } else { " >= 0" }, other.describe())),
        }
    }
}

macro_rules! unsigned {
    ($($f:ident => $visit:ident: $t:ty),*) => {$(
        fn $f<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
            let v = self.integer(false)?;
            if v > <$t>::MAX as f64 {
                return self.fail(format!("must be a whole number in [0, {}] (got {})", <$t>::MAX, num(v)));
            }
            visitor.$visit::<DeError>(v as $t).map_err(|e| e.at(self.path))
        }
    )*};
}
macro_rules! signed {
    ($($f:ident => $visit:ident: $t:ty),*) => {$(
        fn $f<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
            let v = self.integer(true)?;
            if v > <$t>::MAX as f64 || v < <$t>::MIN as f64 {
                return self.fail(format!("must be a whole number in [{}, {}] (got {})", <$t>::MIN, <$t>::MAX, num(v)));
            }
            visitor.$visit::<DeError>(v as $t).map_err(|e| e.at(self.path))
        }
    )*};
}

impl<'de, 'p> de::Deserializer<'de> for De<'de, 'p> {
    type Error = DeError;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let path = self.path;
        match self.v {
            Plain::Null => visitor.visit_unit::<DeError>(),
            Plain::Bool(b) => visitor.visit_bool::<DeError>(*b),
            Plain::Num(v) => visitor.visit_f64::<DeError>(*v),
            Plain::Str(s) => visitor.visit_str::<DeError>(s),
            Plain::Arr(a) => visitor.visit_seq(Seq { items: a, i: 0, parent: path }),
            Plain::Obj(kv) => visitor.visit_map(Map { kv, i: 0, parent: path }),
            Plain::Other(s) => return self.fail(format!("must be data: a number, string, boolean, array or plain object (got {s})")),
        }
        .map_err(|e| e.at(path))
    }

    fn deserialize_bool<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match self.v {
            Plain::Bool(b) => visitor.visit_bool::<DeError>(*b).map_err(|e| e.at(self.path)),
            other => self.fail(format!("must be true or false (got {})", other.describe())),
        }
    }

    fn deserialize_f64<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match self.v {
            Plain::Num(v) => visitor.visit_f64::<DeError>(*v).map_err(|e| e.at(self.path)),
            other => self.fail(format!("must be a number (got {})", other.describe())),
        }
    }
    fn deserialize_f32<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_f64(visitor)
    }

    unsigned!(deserialize_u8 => visit_u8: u8, deserialize_u16 => visit_u16: u16, deserialize_u32 => visit_u32: u32, deserialize_u64 => visit_u64: u64);
    signed!(deserialize_i8 => visit_i8: i8, deserialize_i16 => visit_i16: i16, deserialize_i32 => visit_i32: i32, deserialize_i64 => visit_i64: i64);

    fn deserialize_char<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }
    fn deserialize_str<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match self.v {
            Plain::Str(s) => visitor.visit_str::<DeError>(s).map_err(|e| e.at(self.path)),
            other => self.fail(format!("must be a string (got {})", other.describe())),
        }
    }
    fn deserialize_string<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }
    fn deserialize_bytes<V: Visitor<'de>>(self, _visitor: V) -> Result<V::Value, DeError> {
        self.fail("cannot be read as bytes".into())
    }
    fn deserialize_byte_buf<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_bytes(visitor)
    }
    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        if is_absent(self.v) {
            visitor.visit_none::<DeError>().map_err(|e| e.at(self.path))
        } else {
            let path = self.path;
            visitor.visit_some(self).map_err(|e| e.at(path))
        }
    }
    fn deserialize_unit<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match self.v {
            Plain::Null => visitor.visit_unit::<DeError>().map_err(|e| e.at(self.path)),
            other => self.fail(format!("must be null (got {})", other.describe())),
        }
    }
    fn deserialize_unit_struct<V: Visitor<'de>>(self, _name: &'static str, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_unit(visitor)
    }
    fn deserialize_newtype_struct<V: Visitor<'de>>(self, _name: &'static str, visitor: V) -> Result<V::Value, DeError> {
        let path = self.path;
        visitor.visit_newtype_struct(self).map_err(|e| e.at(path))
    }
    fn deserialize_seq<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match self.v {
            Plain::Arr(a) => visitor.visit_seq(Seq { items: a, i: 0, parent: self.path }).map_err(|e| e.at(self.path)),
            other => self.fail(format!("must be an array (got {})", other.describe())),
        }
    }
    fn deserialize_tuple<V: Visitor<'de>>(self, len: usize, visitor: V) -> Result<V::Value, DeError> {
        match self.v {
            Plain::Arr(a) if a.len() == len => visitor.visit_seq(Seq { items: a, i: 0, parent: self.path }).map_err(|e| e.at(self.path)),
            Plain::Arr(a) => self.fail(format!("must be an array of length {len} (got length {})", a.len())),
            other => self.fail(format!("must be an array of length {len} (got {})", other.describe())),
        }
    }
    fn deserialize_tuple_struct<V: Visitor<'de>>(self, _name: &'static str, len: usize, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_tuple(len, visitor)
    }
    fn deserialize_map<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match self.v {
            Plain::Obj(kv) => visitor.visit_map(Map { kv, i: 0, parent: self.path }).map_err(|e| e.at(self.path)),
            other => self.fail(format!("must be a plain object (got {})", other.describe())),
        }
    }
    fn deserialize_struct<V: Visitor<'de>>(self, _name: &'static str, fields: &'static [&'static str], visitor: V) -> Result<V::Value, DeError> {
        let kv = match self.v {
            Plain::Obj(kv) => kv,
            other => return self.fail(format!("must be a plain object (got {})", other.describe())),
        };
        // every unknown key, whatever its name (constructor, toString, __proto__, …)
        let unknown: Vec<&str> = kv.iter().map(|(k, _)| k.as_str()).filter(|k| !fields.contains(k)).collect();
        if let Some(first) = unknown.first() {
            let what = if self.path.is_options() { "unknown option" } else { "unknown field" };
            let also = if unknown.len() > 1 {
                let rest: Vec<String> = unknown[1..].iter().take(5).map(|k| truncate(k, 40)).collect();
                format!("; also unknown: {}{}", rest.join(", "), if unknown.len() > 6 { format!(" and {} more", unknown.len() - 6) } else { String::new() })
            } else {
                String::new()
            };
            let p = Path::Key(self.path, first);
            return Err(DeError::rule(format!("{what} (expected one of: {}){also}", fields.join(", "))).at(&p));
        }
        visitor.visit_map(Map { kv, i: 0, parent: self.path }).map_err(|e| e.at(self.path))
    }
    fn deserialize_enum<V: Visitor<'de>>(self, _name: &'static str, variants: &'static [&'static str], visitor: V) -> Result<V::Value, DeError> {
        match self.v {
            Plain::Str(s) if variants.contains(&s.as_str()) => visitor.visit_enum(UnitEnum(s)).map_err(|e| e.at(self.path)),
            other => self.fail(format!("must be one of {} (got {})", one_of(variants), other.describe())),
        }
    }
    fn deserialize_identifier<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }
    fn deserialize_ignored_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        visitor.visit_unit::<DeError>()
    }
}

struct Seq<'de, 'p> {
    items: &'de [Plain],
    i: usize,
    parent: &'p Path<'p>,
}

impl<'de, 'p> SeqAccess<'de> for Seq<'de, 'p> {
    type Error = DeError;
    fn next_element_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> Result<Option<T::Value>, DeError> {
        let Some(v) = self.items.get(self.i) else { return Ok(None) };
        let path = Path::Index(self.parent, self.i);
        self.i += 1;
        seed.deserialize(De { v, path: &path }).map(Some).map_err(|e| e.at(&path))
    }
    fn size_hint(&self) -> Option<usize> {
        Some(self.items.len() - self.i)
    }
}

struct Map<'de, 'p> {
    kv: &'de [(String, Plain)],
    i: usize,
    parent: &'p Path<'p>,
}

impl<'de, 'p> MapAccess<'de> for Map<'de, 'p> {
    type Error = DeError;
    fn next_key_seed<K: DeserializeSeed<'de>>(&mut self, seed: K) -> Result<Option<K::Value>, DeError> {
        let Some((k, _)) = self.kv.get(self.i) else { return Ok(None) };
        let d: de::value::BorrowedStrDeserializer<'de, DeError> = de::value::BorrowedStrDeserializer::new(k);
        seed.deserialize(d).map(Some)
    }
    fn next_value_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> Result<T::Value, DeError> {
        let (k, v) = &self.kv[self.i];
        self.i += 1;
        let path = Path::Key(self.parent, k);
        seed.deserialize(De { v, path: &path }).map_err(|e| e.at(&path))
    }
    fn size_hint(&self) -> Option<usize> {
        Some(self.kv.len() - self.i)
    }
}

struct UnitEnum<'de>(&'de str);

impl<'de> EnumAccess<'de> for UnitEnum<'de> {
    type Error = DeError;
    type Variant = Self;
    fn variant_seed<V: DeserializeSeed<'de>>(self, seed: V) -> Result<(V::Value, Self), DeError> {
        let d: de::value::BorrowedStrDeserializer<'de, DeError> = de::value::BorrowedStrDeserializer::new(self.0);
        Ok((seed.deserialize(d)?, self))
    }
}

impl<'de> VariantAccess<'de> for UnitEnum<'de> {
    type Error = DeError;
    fn unit_variant(self) -> Result<(), DeError> {
        Ok(())
    }
    fn newtype_variant_seed<T: DeserializeSeed<'de>>(self, _seed: T) -> Result<T::Value, DeError> {
        Err(DeError::rule("must be a name, not a name with a value"))
    }
    fn tuple_variant<V: Visitor<'de>>(self, _len: usize, _visitor: V) -> Result<V::Value, DeError> {
        Err(DeError::rule("must be a name, not a name with values"))
    }
    fn struct_variant<V: Visitor<'de>>(self, _fields: &'static [&'static str], _visitor: V) -> Result<V::Value, DeError> {
        Err(DeError::rule("must be a name, not a name with fields"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::api::{BackboneOptions, ConfigurationOptions, TimeSweepOptions};
    use crate::model::Params;
    use serde_json::json;

    fn params_plain() -> Plain {
        Plain::from_json(&serde_json::to_value(Params::default()).unwrap())
    }
    fn set(p: &mut Plain, key: &str, v: Plain) {
        if let Plain::Obj(kv) = p {
            match kv.iter_mut().find(|(k, _)| k == key) {
                Some(e) => e.1 = v,
                None => kv.push((key.to_string(), v)),
            }
        }
    }
    fn err<T: DeserializeOwned + std::fmt::Debug>(v: &Plain, root: &str) -> String {
        read::<T>(v, root, root == "options").unwrap_err().to_string()
    }

    #[test]
    fn reads_the_defaults_exactly() {
        let p: Params = read(&params_plain(), "params", false).unwrap();
        assert_eq!(p, Params::default());
    }

    #[test]
    fn snapshot_text_decodes_tags() {
        let t = r#"{"o":["a",1.5,"b",{"a":[1,{"x":"NaN"},null]},"c",{"x":"a function"},"d","s","__proto__",true]}"#;
        let v = Plain::from_snapshot(t).unwrap();
        assert_eq!(v.get("a"), Some(&Plain::Num(1.5)));
        match v.get("b") {
            Some(Plain::Arr(a)) => {
                assert_eq!(a[0], Plain::Num(1.0));
                assert!(matches!(a[1], Plain::Num(x) if x.is_nan()));
                assert_eq!(a[2], Plain::Null);
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(v.get("c"), Some(&Plain::Other("a function".into())));
        assert_eq!(v.get("__proto__"), Some(&Plain::Bool(true)));
        assert!(Plain::from_snapshot(r#"{"q":1}"#).is_err());
    }

    #[test]
    fn wrong_types_name_the_field_in_plain_words() {
        let mut p = params_plain();
        set(&mut p, "mTb", Plain::Null);
        assert_eq!(err::<Params>(&p, "params"), "params.mTb: must be a number (got null)");
        let mut p = params_plain();
        set(&mut p, "ne", Plain::Num(1.5));
        assert_eq!(err::<Params>(&p, "params"), "params.ne: must be a whole number >= 0 (got 1.5)");
        let mut p = params_plain();
        set(&mut p, "ne", Plain::Num(-3.0));
        assert_eq!(err::<Params>(&p, "params"), "params.ne: must be a whole number >= 0 (got -3)");
        let mut p = params_plain();
        set(&mut p, "mP", Plain::Arr(vec![Plain::Num(1.0); 9]));
        assert_eq!(err::<Params>(&p, "params"), "params.mP: must be an array of length 8 (got length 9)");
        let mut p = params_plain();
        if let Some(Plain::Obj(d)) = match &mut p {
            Plain::Obj(kv) => kv.iter_mut().find(|(k, _)| k == "damping").map(|(_, v)| v),
            _ => None,
        } {
            d.iter_mut().find(|(k, _)| k == "thetaB").unwrap().1 = Plain::Arr(vec![Plain::Num(1.0), Plain::Str("x".into())]);
        }
        assert_eq!(err::<Params>(&p, "params"), "params.damping.thetaB[1]: must be a number (got the string \"x\")");
        let o = Plain::from_json(&json!({ "mode": 1.5, "n": 1.5 }));
        assert_eq!(err::<BackboneOptions>(&o, "options"), "options.mode: must be a whole number >= 0 (got 1.5)");
        let o = Plain::from_json(&json!({ "direction": "Up", "stepsPerPeriod": -1 }));
        assert_eq!(err::<TimeSweepOptions>(&o, "options"), "options.direction: must be one of \"up\", \"down\", \"both\" (got the string \"Up\")");
        let o = Plain::from_json(&json!({ "x": "x", "xs": null }));
        assert_eq!(err::<ConfigurationOptions>(&o, "options"), "options.x: must be an array (got the string \"x\")");
        let o = Plain::Str("fast".into());
        assert_eq!(err::<BackboneOptions>(&o, "options"), "options: must be a plain object (got the string \"fast\")");
        assert_eq!(err::<BackboneOptions>(&Plain::Other("undefined".into()), "options"), "options.mode: is required");
        assert_eq!(err::<Params>(&Plain::Other("undefined".into()), "params"), "params: must be a plain object (got undefined)");
    }

    #[test]
    fn every_unknown_key_is_rejected_whatever_its_name() {
        for key in ["constructor", "toString", "valueOf", "hasOwnProperty", "__proto__", "isPrototypeOf"] {
            let mut p = params_plain();
            set(&mut p, key, Plain::Num(1.0));
            let e = err::<Params>(&p, "params");
            assert!(e.starts_with(&format!("params.{key}: unknown field (expected one of: dB, ")), "{e}");
        }
        let mut p = params_plain();
        set(&mut p, "bogus", Plain::Num(1.0));
        set(&mut p, "other thing", Plain::Num(1.0));
        let e = err::<Params>(&p, "params");
        assert!(e.starts_with("params.bogus: unknown field") && e.ends_with("; also unknown: other thing"), "{e}");
        let o = Plain::from_json(&json!({ "mode": 1, "constructor": 1 }));
        assert!(err::<BackboneOptions>(&o, "options").starts_with("options.constructor: unknown option (expected one of: mode, basis, aMax, n, shapeSigma)"));
        let o = Plain::Obj(vec![("a b".into(), Plain::Num(1.0))]);
        assert!(err::<BackboneOptions>(&o, "options").starts_with("options[\"a b\"]: unknown option"));
    }
}
