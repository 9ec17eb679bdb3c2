//! Named parameters as callers give them, what the catalogue says about each generator and
//! parameter, and the typed reader every builder uses (it refuses unknown keys).

use crate::error::{Error, Result};
use std::collections::BTreeMap;

/// A parameter value as given by a caller.
#[derive(Debug, Clone, PartialEq)]
///
/// # Example
/// ```
/// use ldsample::{Generator, Params, Value};
/// let mut p = Params::new();
/// p.insert("bits".into(), Value::Int(64));
/// let g = Generator::new("sobol", 2, "none", None, None, &p).unwrap();
/// assert_eq!(g.capacity(), 1u128 << 64);
/// ```
pub enum Value {
    /// An integer.
    Int(i64),
    /// A number.
    Float(f64),
    /// A string (numbers and lists given as strings are parsed).
    Str(String),
    /// A flag.
    Bool(bool),
    /// A list of integers (a generating vector).
    IntList(Vec<i64>),
}

/// Named parameters; every key must be known to the generator.
pub type Params = BTreeMap<String, Value>;

/// What the catalogue says about a parameter.
#[derive(Debug, Clone)]
pub struct ParamInfo {
    /// The keyword.
    pub name: &'static str,
    /// Its default, in words.
    pub default: &'static str,
    /// What it does.
    pub doc: &'static str,
}

/// What the catalogue says about a generator.
#[derive(Debug, Clone)]
pub struct GeneratorInfo {
    /// The name the registry knows it by.
    pub name: &'static str,
    /// The construction family: digital, radical, lattice, pseudo-random, stratified or blue-noise.
    pub family: &'static str,
    /// "sequence" (extensible, any n) or "point set" (N fixed in advance).
    pub kind: &'static str,
    /// One line on the construction.
    pub doc: &'static str,
    /// The `scramble=` names it accepts, `none` first.
    pub randomizations: &'static [&'static str],
    /// Its named parameters.
    pub params: Vec<ParamInfo>,
    /// The integer output type, if the construction is integer.
    pub integer: Option<&'static str>,
    /// The most dimensions it supports.
    pub max_dim: usize,
}


/// Shorthand for a catalogue parameter.
pub(crate) fn param(name: &'static str, default: &'static str, doc: &'static str) -> ParamInfo {
    ParamInfo { name, default, doc }
}

/// Reads typed parameters and refuses unknown keys.
pub(crate) struct ParamReader<'a> {
    who: &'a str,
    pub(crate) params: &'a Params,
    allowed: Vec<&'static str>,
}

impl<'a> ParamReader<'a> {
    pub(crate) fn new(info: &GeneratorInfo, params: &'a Params) -> Result<Self> {
        let allowed: Vec<&'static str> = info.params.iter().map(|p| p.name).collect();
        for key in params.keys() {
            if !allowed.contains(&key.as_str()) {
                let list = if allowed.is_empty() { "none".to_string() } else { allowed.join(", ") };
                return Err(Error::unknown(format!("{}: unknown parameter '{key}'; allowed: {list}", info.name)));
            }
        }
        Ok(ParamReader { who: info.name, params, allowed })
    }

    pub(crate) fn int(&self, key: &str) -> Result<Option<i64>> {
        debug_assert!(self.allowed.contains(&key));
        match self.params.get(key) {
            None => Ok(None),
            Some(Value::Int(v)) => Ok(Some(*v)),
            Some(Value::Str(s)) => s.trim().parse().map(Some).map_err(|_| Error::invalid(format!("{}: parameter {key} must be an integer; got '{s}'", self.who))),
            Some(v) => Err(Error::invalid(format!("{}: parameter {key} must be an integer; got {v:?}", self.who))),
        }
    }

    pub(crate) fn float(&self, key: &str) -> Result<Option<f64>> {
        match self.params.get(key) {
            None => Ok(None),
            Some(Value::Float(v)) => Ok(Some(*v)),
            Some(Value::Int(v)) => Ok(Some(*v as f64)),
            Some(Value::Str(s)) => s.trim().parse().map(Some).map_err(|_| Error::invalid(format!("{}: parameter {key} must be a number; got '{s}'", self.who))),
            Some(v) => Err(Error::invalid(format!("{}: parameter {key} must be a number; got {v:?}", self.who))),
        }
    }

    pub(crate) fn boolean(&self, key: &str) -> Result<Option<bool>> {
        match self.params.get(key) {
            None => Ok(None),
            Some(Value::Bool(b)) => Ok(Some(*b)),
            Some(Value::Str(s)) => match s.trim().to_ascii_lowercase().as_str() {
                "true" | "1" | "yes" => Ok(Some(true)),
                "false" | "0" | "no" => Ok(Some(false)),
                _ => Err(Error::invalid(format!("{}: parameter {key} must be true or false; got '{s}'", self.who))),
            },
            Some(v) => Err(Error::invalid(format!("{}: parameter {key} must be true or false; got {v:?}", self.who))),
        }
    }

    pub(crate) fn string(&self, key: &str) -> Result<Option<String>> {
        match self.params.get(key) {
            None => Ok(None),
            Some(Value::Str(s)) => Ok(Some(s.clone())),
            Some(v) => Err(Error::invalid(format!("{}: parameter {key} must be a string; got {v:?}", self.who))),
        }
    }

    pub(crate) fn int_list(&self, key: &str) -> Result<Option<Vec<i64>>> {
        match self.params.get(key) {
            None => Ok(None),
            Some(Value::IntList(v)) => Ok(Some(v.clone())),
            Some(Value::Int(v)) => Ok(Some(vec![*v])),
            Some(Value::Str(s)) => s
                .split(|c: char| c == ',' || c.is_whitespace())
                .filter(|t| !t.is_empty())
                .map(|t| t.parse::<i64>())
                .collect::<std::result::Result<Vec<_>, _>>()
                .map(Some)
                .map_err(|_| Error::invalid(format!("{}: parameter {key} must be a list of integers such as '1,5,25'; got '{s}'", self.who))),
            Some(v) => Err(Error::invalid(format!("{}: parameter {key} must be a list of integers; got {v:?}", self.who))),
        }
    }

    /// A non-negative integer parameter.
    pub(crate) fn uint(&self, key: &str) -> Result<Option<u64>> {
        match self.int(key)? {
            None => Ok(None),
            Some(v) if v >= 0 => Ok(Some(v as u64)),
            Some(v) => Err(Error::invalid(format!("{}: parameter {key} must be >= 0; got {v}", self.who))),
        }
    }

    pub(crate) fn size(&self, default: u64) -> Result<u64> {
        match self.int("size")? {
            None => Ok(default),
            Some(v) if v >= 1 => Ok(v as u64),
            Some(v) => Err(Error::invalid(format!("{}: size must be >= 1; got {v}", self.who))),
        }
    }

    /// Whether the caller gave `key`.
    pub(crate) fn has(&self, key: &str) -> bool {
        self.params.contains_key(key)
    }
}
