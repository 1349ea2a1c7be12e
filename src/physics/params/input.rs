//! Parameters as people write them: `--set name=value` and a JSON file `{"name": value, ...}`.
//! One parser serves both ([`Params::assign`]), so that a value one accepts the other accepts:
//! a Boolean takes true, false, 1 or 0; an integer any integral number in any notation (20,
//! 20.0, 2e1), and 20.5 is refused with the parameter's name and range.

use super::{PARAMS, ParamError, ParamFileError, ParamInfo, Params};
use crate::physics::signals::Kind;
use std::fmt;

/// A value as written, before it is checked against its parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Written<'a> {
    /// `true` or `false`.
    Bool(bool),
    /// A number in any notation.
    Number(f64),
    /// Anything else, described for the message (`'abc'`, `a string`, `null`).
    Other(&'a str),
}

impl fmt::Display for Written<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Written::Bool(b) => write!(f, "{b}"),
            Written::Number(x) => write!(f, "{x}"),
            Written::Other(s) => f.write_str(s),
        }
    }
}

/// Why an assignment was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum AssignError {
    /// An empty or unknown name, or a value of the wrong kind.
    Syntax(String),
    /// A value out of its parameter's range.
    Invalid(ParamError),
}

impl fmt::Display for AssignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AssignError::Syntax(e) => f.write_str(e),
            AssignError::Invalid(e) => write!(f, "{e}"),
        }
    }
}

/// Edit distance (insertions, deletions, substitutions) between `a` and `b`, ignoring case.
fn distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (
        a.to_lowercase().chars().collect(),
        b.to_lowercase().chars().collect(),
    );
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let next = (diagonal + usize::from(ca != cb))
                .min(row[j] + 1)
                .min(row[j + 1] + 1);
            diagonal = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
}

impl Params {
    /// The table row of parameter `name`, or an error that suggests the closest names (equal
    /// but for case, or else within two edits and fewer edits than half the name's letters)
    /// or, if none is close, lists them all.
    pub fn lookup(name: &str) -> Result<&'static ParamInfo, String> {
        if name.is_empty() {
            return Err("empty parameter name".into());
        }
        if let Some(info) = Self::info(name) {
            return Ok(info);
        }
        let ranked = |d: &dyn Fn(&str) -> Option<usize>| -> Vec<&str> {
            let mut close: Vec<(usize, &str)> = PARAMS
                .iter()
                .filter_map(|p| d(p.name).map(|k| (k, p.name)))
                .collect();
            close.sort_by_key(|c| c.0);
            close.into_iter().take(3).map(|c| c.1).collect()
        };
        let mut close = ranked(&|p| p.eq_ignore_ascii_case(name).then_some(0));
        if close.is_empty() {
            close = ranked(&|p| Some(distance(p, name)).filter(|&d| d <= 2 && 2 * d < name.len()));
        }
        if close.is_empty() {
            let all: Vec<&str> = PARAMS.iter().map(|p| p.name).collect();
            return Err(format!(
                "unknown parameter '{name}': the parameters are {} (docs/variables.md)",
                all.join(", ")
            ));
        }
        Err(format!(
            "unknown parameter '{name}': did you mean {}?",
            close.join(" or ")
        ))
    }

    /// Sets parameter `name` to a value as written, the one parser of `--set` and parameter
    /// files: a Boolean parameter takes `true`, `false` or a number (0 or 1 by its range), any
    /// other parameter a number, which [`Params::set`] checks against its range (an integer
    /// parameter's range holds only integral numbers). On error `self` is unchanged.
    pub fn assign(&mut self, name: &str, value: Written) -> Result<(), AssignError> {
        let info = Self::lookup(name).map_err(AssignError::Syntax)?;
        let x = match (info.kind, value) {
            (_, Written::Number(x)) => x,
            (Kind::Boolean, Written::Bool(b)) => f64::from(u8::from(b)),
            (Kind::Boolean, v) => {
                return Err(AssignError::Syntax(format!(
                    "{name} must be true, false, 1 or 0, got {v}"
                )));
            }
            (_, v) => {
                return Err(AssignError::Syntax(format!(
                    "{name} must be a number, got {v}"
                )));
            }
        };
        self.set(name, x).map_err(AssignError::Invalid)
    }

    /// Applies `name=value`, as given to `--set`: `true`, `false` or a number (see
    /// [`Params::assign`]). Returns the parameter's name.
    pub fn set_from_str<'a>(&mut self, assignment: &'a str) -> Result<&'a str, String> {
        let (name, value) = assignment
            .split_once('=')
            .ok_or_else(|| format!("--set expects name=value, got '{assignment}'"))?;
        let (name, value) = (name.trim(), value.trim());
        let quoted = format!("'{value}'");
        let written = match value {
            "true" => Written::Bool(true),
            "false" => Written::Bool(false),
            _ => value
                .parse()
                .map_or(Written::Other(&quoted), Written::Number),
        };
        self.assign(name, written).map_err(|e| match e {
            AssignError::Syntax(e) => format!("--set {assignment}: {e}"),
            AssignError::Invalid(e) => e.to_string(),
        })?;
        Ok(name)
    }

    /// Loads parameters from a JSON object `{"name": value, ...}` onto the defaults and
    /// validates them; see [`Params::apply_json`].
    pub fn from_json(text: &str) -> Result<Self, ParamFileError> {
        let mut p = Self::default();
        p.apply_json(text)?;
        p.validate().map_err(ParamFileError::Invalid)?;
        Ok(p)
    }

    /// Applies a JSON object `{"name": value, ...}` in file order, each value as
    /// [`Params::assign`] takes it (`true`, `false` or a number); keys not in the file keep
    /// their values. Anything else (an array, a nested object, a number written as a string,
    /// a key given twice) is an error. The combined conditions are left to
    /// [`Params::validate`]. Returns the names set.
    pub fn apply_json(&mut self, text: &str) -> Result<Vec<String>, ParamFileError> {
        use serde_json::Value;
        let syntax = |e: String| ParamFileError::Syntax(e);
        let kind = |v: &Value| match v {
            Value::Null => "null",
            Value::Bool(_) => "a boolean",
            Value::Number(_) => "a number",
            Value::String(_) => "a string",
            Value::Array(_) => "an array",
            Value::Object(_) => "an object",
        };
        let value: Value = serde_json::from_str(text).map_err(|e| syntax(e.to_string()))?;
        if !value.is_object() {
            return Err(syntax(format!(
                "expected a JSON object {{\"name\": number, ...}}, got {}",
                kind(&value)
            )));
        }
        // the entries again, in order and with duplicates (a map keeps only the last)
        let Entries(entries) = serde_json::from_str(text).map_err(|e| syntax(e.to_string()))?;
        let mut p = self.clone();
        let mut names: Vec<String> = Vec::with_capacity(entries.len());
        for (name, v) in &entries {
            if names.contains(name) {
                return Err(syntax(format!("{name} is given twice")));
            }
            let written = match v {
                Value::Bool(b) => Written::Bool(*b),
                Value::Number(n) => n
                    .as_f64()
                    .map_or(Written::Other("a number"), Written::Number),
                other => Written::Other(kind(other)),
            };
            p.assign(name, written).map_err(|e| match e {
                AssignError::Syntax(e) => ParamFileError::Syntax(e),
                AssignError::Invalid(e) => ParamFileError::Invalid(e),
            })?;
            names.push(name.clone());
        }
        *self = p;
        Ok(names)
    }
}

/// The entries of a JSON object in file order, a repeated key kept.
struct Entries(Vec<(String, serde_json::Value)>);

impl<'de> serde::Deserialize<'de> for Entries {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = Entries;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a JSON object")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut m: A,
            ) -> Result<Entries, A::Error> {
                let mut entries = Vec::new();
                while let Some(entry) = m.next_entry()? {
                    entries.push(entry);
                }
                Ok(Entries(entries))
            }
        }
        d.deserialize_map(Visitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_and_set() {
        let p = Params::from_json(r#"{"L": 0.5, "elements": 8}"#).unwrap();
        assert_eq!(p.L, 0.5);
        assert_eq!(p.elements, 8);
        assert!(Params::from_json(r#"{"Lx": 0.5}"#).is_err());
        assert!(Params::from_json(r#"{"L": -0.5}"#).is_err());
        for (text, says) in [
            ("[1, 2]", "expected a JSON object"),
            ("0.5", "expected a JSON object"),
            (
                r#"{"L": {"value": 0.5}}"#,
                "L must be a number, got an object",
            ),
            (r#"{"L": "0.5"}"#, "L must be a number, got a string"),
            (r#"{"L": null}"#, "L must be a number, got null"),
            (r#"{"L": true}"#, "L must be a number, got true"),
            (r#"{"elements": 2.5}"#, "elements = 2.5"),
            (r#"{"L": 0.5, "L": 0.6}"#, "L is given twice"),
            (
                r#"{"rotational_effects": "yes"}"#,
                "rotational_effects must be true, false, 1 or 0, got a string",
            ),
        ] {
            let e = Params::from_json(text).unwrap_err();
            assert!(e.to_string().contains(says), "{text}: {e}");
        }
        let mut q = Params::default();
        assert_eq!(
            q.set_from_str("viscous_friction=0.008"),
            Ok("viscous_friction")
        );
        assert_eq!(q.viscous_friction, 0.008);
        assert!(q.set_from_str("viscous_friction").is_err());
        q.set_from_str("rotational_effects=true").unwrap();
        assert!(q.rotational_effects);
        q.set_from_str("rotational_effects = false").unwrap();
        assert!(!q.rotational_effects);
        q.set_from_str("rotational_effects=1").unwrap();
        assert!(q.rotational_effects);
        let e = q.set_from_str("rotational_effects=yes").unwrap_err();
        assert!(e.contains("must be true, false, 1 or 0, got 'yes'"), "{e}");
        let e = q.set_from_str("viscous_friction=true").unwrap_err();
        assert!(
            e.contains("viscous_friction must be a number, got true"),
            "{e}"
        );
        q.rotational_effects = false;
        let back: Params = serde_json::from_str(&serde_json::to_string(&q).unwrap()).unwrap();
        assert_eq!(back, q);
    }

    /// The file and `--set` take the same values: a Boolean as true/false/1/0, an integer in
    /// any notation; a fraction for an integer is refused with the parameter's name.
    #[test]
    fn the_file_and_set_take_the_same_values() {
        for (name, written, json, want) in [
            ("rotational_effects", "1", "1", 1.0),
            ("rotational_effects", "0", "0", 0.0),
            ("rotational_effects", "true", "true", 1.0),
            ("elements", "20", "20", 20.0),
            ("elements", "20.0", "20.0", 20.0),
            ("elements", "2e1", "2e1", 20.0),
            ("L", "5e-1", "5e-1", 0.5),
        ] {
            let mut by_set = Params::default();
            by_set.set_from_str(&format!("{name}={written}")).unwrap();
            let by_file = Params::from_json(&format!("{{\"{name}\": {json}}}")).unwrap();
            assert_eq!(by_set, by_file, "{name}={written}");
            assert_eq!(by_set.get(name), Some(want), "{name}={written}");
        }
        for (name, value) in [("elements", "20.5"), ("rotational_effects", "0.5")] {
            let by_set = Params::default()
                .set_from_str(&format!("{name}={value}"))
                .unwrap_err();
            let by_file = Params::from_json(&format!("{{\"{name}\": {value}}}"))
                .unwrap_err()
                .to_string();
            let says = format!("parameter {name} = {value} is invalid");
            assert!(
                by_set.contains(&says) && by_file.contains(&says),
                "{by_set} / {by_file}"
            );
        }
    }

    /// An unknown name gets the closest names, or the list of all; an empty one says so.
    #[test]
    fn unknown_names_get_suggestions() {
        let mut p = Params::default();
        for (set, says) in [
            ("l=1", "unknown parameter 'l': did you mean L?"),
            ("ELEMENTS=4", "did you mean elements?"),
            ("viscous_fricton=1", "did you mean viscous_friction?"),
            ("zeta=0.1", "did you mean zeta1 or zeta2 or zeta3?"),
            (
                "foo=1",
                "unknown parameter 'foo': the parameters are L, E, I, A, beam_mass",
            ),
            ("=3", "--set =3: empty parameter name"),
        ] {
            let e = p.set_from_str(set).unwrap_err();
            assert!(e.contains(says), "{set}: {e}");
        }
        let all = Params::lookup("foo").unwrap_err();
        assert!(PARAMS.iter().all(|i| all.contains(i.name)), "{all}");
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(distance("L", "l"), 0);
        assert_eq!(p, Params::default());
    }
}
