//! The lines of an OpenFAST input file (BeamDyn's primary and blade files, docs/beam-file.md
//! "Importing a BeamDyn blade"): `VALUE  KEY  - description` lines, rows of numbers as
//! Fortran's list-directed input reads them (white space or commas, a `D` exponent), and
//! errors that name the file and the line.

use nalgebra::Matrix6;
use std::fmt;

/// Why an input file was refused: the file, the line (1-based) and what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct InputError {
    /// The file at fault, as given.
    pub file: String,
    /// Its line, 1-based, when one line is at fault.
    pub line: Option<usize>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "{}:{l}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for InputError {}

impl From<InputError> for String {
    fn from(e: InputError) -> Self {
        e.to_string()
    }
}

/// The lines of one file and the errors that name them.
pub struct Text<'a> {
    file: &'a str,
    /// The lines, without their ends.
    pub lines: Vec<&'a str>,
}

/// A number as Fortran reads it (also a `D` exponent).
pub fn number(token: &str) -> Option<f64> {
    token
        .parse()
        .ok()
        .or_else(|| token.replace(['d', 'D'], "e").parse().ok())
}

/// The tokens of a line, split at white space and commas (Fortran's list-directed input).
fn tokens(line: &str) -> impl Iterator<Item = &str> {
    line.split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
}

/// The numbers a line starts with.
pub fn leading_numbers(line: &str) -> Vec<f64> {
    tokens(line).map_while(number).collect()
}

/// The key and the value of an OpenFAST input line `VALUE  KEY  - description`, the key the
/// word before the first lone `-`.
fn key_line(line: &str) -> Option<(&str, String)> {
    let words: Vec<&str> = line.split_whitespace().collect();
    let dash = words.iter().position(|w| *w == "-")?;
    let key = *words.get(dash.checked_sub(1)?)?;
    if !key.starts_with(|c: char| c.is_ascii_alphabetic()) {
        return None;
    }
    Some((key, words[..dash - 1].join(" ")))
}

impl<'a> Text<'a> {
    pub fn new(text: &'a str, file: &'a str) -> Self {
        Self {
            file,
            lines: text.lines().collect(),
        }
    }

    /// An error at line index `i` (0-based), or of the whole file for `None`.
    pub fn error(&self, i: Option<usize>, message: impl Into<String>) -> InputError {
        InputError {
            file: self.file.to_string(),
            line: i.map(|i| i + 1),
            message: message.into(),
        }
    }

    /// The index and the value of the line that sets `key` (case-insensitive): `VALUE KEY -
    /// ...`, or `VALUE KEY` alone.
    pub fn find(&self, key: &str) -> Option<(usize, String)> {
        self.lines.iter().enumerate().find_map(|(i, l)| {
            if let Some((k, v)) = key_line(l) {
                return k.eq_ignore_ascii_case(key).then_some((i, v));
            }
            let w: Vec<&str> = l.split_whitespace().collect();
            (w.len() == 2 && w[1].eq_ignore_ascii_case(key)).then(|| (i, w[0].to_string()))
        })
    }

    /// The count that `key` sets, at least `min`.
    pub fn count(&self, key: &str, min: usize, table: &str) -> Result<(usize, usize), InputError> {
        let (i, v) = self
            .find(key)
            .ok_or_else(|| self.error(None, format!("no line sets {key} ({table})")))?;
        match v.parse::<usize>() {
            Ok(n) if n >= min => Ok((i, n)),
            _ => Err(self.error(
                Some(i),
                format!("{key} = {v}: expected a whole number >= {min}"),
            )),
        }
    }

    /// Every key line but those of `used`, as `name = value`.
    pub fn ignored(&self, used: &[&str]) -> Vec<String> {
        self.lines
            .iter()
            .filter_map(|l| key_line(l))
            .filter(|(k, _)| !used.iter().any(|u| u.eq_ignore_ascii_case(k)))
            .map(|(k, v)| {
                if v.is_empty() {
                    k.to_string()
                } else {
                    format!("{k} = {v}")
                }
            })
            .fold(Vec::new(), |mut out, x| {
                if !out.contains(&x) {
                    out.push(x);
                }
                out
            })
    }

    /// The next line at or after `*i` that is not blank, its `n` numbers (all finite), and
    /// `*i` moved past it; `what` names it in the errors.
    pub fn row(
        &self,
        i: &mut usize,
        n: usize,
        what: &str,
    ) -> Result<(usize, Vec<f64>), InputError> {
        while self.lines.get(*i).is_some_and(|l| l.trim().is_empty()) {
            *i += 1;
        }
        let at = *i;
        let line = self
            .lines
            .get(at)
            .ok_or_else(|| self.error(None, format!("the file ends before {what}")))?;
        let numbers = leading_numbers(line);
        if numbers.len() != n {
            return Err(self.error(
                Some(at),
                format!(
                    "{what}: {} numbers, expected {n} (the line is `{}`)",
                    numbers.len(),
                    line.trim()
                ),
            ));
        }
        if let Some(k) = numbers.iter().position(|x| !x.is_finite()) {
            return Err(self.error(Some(at), format!("{what}: number {} is not finite", k + 1)));
        }
        *i += 1;
        Ok((at, numbers))
    }

    /// A 6x6 matrix of six rows, its first row's index.
    pub fn matrix(&self, i: &mut usize, what: &str) -> Result<(usize, Matrix6<f64>), InputError> {
        let mut m = Matrix6::zeros();
        let mut first = 0;
        for r in 0..6 {
            let (at, row) = self.row(i, 6, &format!("row {} of {what}", r + 1))?;
            if r == 0 {
                first = at;
            }
            for (c, x) in row.iter().enumerate() {
                m[(r, c)] = *x;
            }
        }
        Ok((first, m))
    }
}
