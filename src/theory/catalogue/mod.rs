//! The catalogue of closed-form laws: each law declares its parameters (name, unit,
//! default, allowed range), so that `surfdem formula --list` documents them, every
//! out-of-range value is refused with a message naming the parameter and its range, and a
//! plot's reference curve evaluates a law at a number without writing it as text
//! ([`Arg::Number`]). Outputs are JSON objects whose keys carry their units.

mod bed;
mod waves;

use serde_json::Value;
use std::collections::BTreeMap;

/// A law's refusal, one line naming the parameter (as `--name`) and what is allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct LawError(pub String);

/// What values a parameter accepts.
pub enum Kind {
    /// A real number in `[min, max]` (bounds inclusive; use ±INFINITY for none).
    Number { min: f64, max: f64 },
    /// One of a fixed set of words.
    Choice(&'static [&'static str]),
}

pub struct Param {
    pub name: &'static str,
    pub unit: &'static str,
    pub kind: Kind,
    /// Default as it would be typed on the command line; `None` means required.
    pub default: Option<&'static str>,
    pub help: &'static str,
}

pub struct Formula {
    pub name: &'static str,
    /// Equation number in the seed or literature reference.
    pub source: &'static str,
    pub summary: &'static str,
    pub params: Vec<Param>,
    eval: fn(&Values) -> Result<Value, LawError>,
}

/// A numeric parameter with inclusive bounds [min, max].
fn number(
    name: &'static str,
    unit: &'static str,
    min: f64,
    max: f64,
    default: Option<&'static str>,
    help: &'static str,
) -> Param {
    Param {
        name,
        unit,
        kind: Kind::Number { min, max },
        default,
        help,
    }
}

/// A parameter's value as given: typed text (the command line, or a default), or a number.
#[derive(Debug, Clone, PartialEq)]
pub enum Arg {
    Text(String),
    Number(f64),
}

/// Parameter values after range checking.
pub struct Values {
    numbers: BTreeMap<&'static str, f64>,
    words: BTreeMap<&'static str, String>,
}

impl Values {
    /// A numeric parameter (declared, so always present after checking).
    fn num(&self, name: &str) -> f64 {
        self.numbers[name]
    }
    /// A choice parameter.
    fn word(&self, name: &str) -> &str {
        &self.words[name]
    }
}

/// An out-of-range error for a constraint that depends on several parameters.
fn out_of_range(param: &str, value: impl std::fmt::Display, allowed: &str) -> LawError {
    LawError(
        crate::validate::OutOfRange::new(format!("--{param}"), value, allowed.to_string())
            .to_string(),
    )
}

/// Every law, waves first.
pub fn registry() -> Vec<Formula> {
    let mut all = waves::formulas();
    all.extend(bed::formulas());
    all
}

/// The law called `name`; an unknown name lists the known ones.
pub fn find(name: &str) -> Result<Formula, LawError> {
    let all = registry();
    let names: Vec<&str> = all.iter().map(|f| f.name).collect();
    let message = format!(
        "unknown formula `{name}`: choose one of {}",
        names.join(", ")
    );
    all.into_iter()
        .find(|f| f.name == name)
        .ok_or(LawError(message))
}

impl Formula {
    /// The parameters `given` (by name; every name must be declared) with the defaults
    /// for the rest, each checked against its range or choices.
    pub fn values(&self, given: &BTreeMap<String, Arg>) -> Result<Values, LawError> {
        let mut values = Values {
            numbers: BTreeMap::new(),
            words: BTreeMap::new(),
        };
        for p in &self.params {
            let arg = match (given.get(p.name), p.default) {
                (Some(a), _) => a.clone(),
                (None, Some(d)) => Arg::Text(d.to_string()),
                (None, None) => {
                    return Err(LawError(format!(
                        "formula `{}` needs --{}",
                        self.name, p.name
                    )))
                }
            };
            match (&p.kind, arg) {
                (Kind::Number { min, max }, arg) => {
                    let x = match arg {
                        Arg::Number(x) => x,
                        Arg::Text(text) => text.parse().map_err(|_| {
                            LawError(format!("--{} expects a number, found `{text}`", p.name))
                        })?,
                    };
                    if !(x >= *min && x <= *max) {
                        return Err(out_of_range(
                            p.name,
                            x,
                            &format!("[{min}, {max}] {}", p.unit),
                        ));
                    }
                    values.numbers.insert(p.name, x);
                }
                (Kind::Choice(words), arg) => {
                    let text = match arg {
                        Arg::Text(t) => t,
                        Arg::Number(x) => format!("{x}"),
                    };
                    if !words.contains(&text.as_str()) {
                        return Err(LawError(format!(
                            "--{} = `{text}` is not allowed: choose one of {}",
                            p.name,
                            words.join(", ")
                        )));
                    }
                    values.words.insert(p.name, text);
                }
            }
        }
        Ok(values)
    }

    /// The law at `values`: a JSON object of named outputs.
    pub fn evaluate(&self, values: &Values) -> Result<Value, LawError> {
        (self.eval)(values)
    }

    /// The law and its parameters as `--list` prints them.
    pub fn describe(&self) -> Value {
        let params: Vec<Value> = self
            .params
            .iter()
            .map(|p| {
                let allowed = match &p.kind {
                    Kind::Number { min, max } => format!("[{min}, {max}]"),
                    Kind::Choice(words) => words.join(" | "),
                };
                serde_json::json!({"name": p.name, "unit": p.unit, "allowed": allowed,
                                   "default": p.default, "help": p.help})
            })
            .collect();
        serde_json::json!({"name": self.name, "source": self.source, "summary": self.summary, "params": params})
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn given(pairs: &[(&str, Arg)]) -> BTreeMap<String, Arg> {
        pairs
            .iter()
            .map(|(k, v)| (k.to_string(), v.clone()))
            .collect()
    }

    #[test]
    fn a_number_and_its_text_give_the_same_output() {
        let f = find("ribberink").unwrap();
        let text = f
            .values(&given(&[("theta", Arg::Text("0.7".into()))]))
            .unwrap();
        let number = f.values(&given(&[("theta", Arg::Number(0.7))])).unwrap();
        assert_eq!(f.evaluate(&text).unwrap(), f.evaluate(&number).unwrap());
        // Φ = 11 (θ − 0.05)^1.65 at θ = 0.7 by hand: 11 × 0.65^1.65.
        let phi = f.evaluate(&number).unwrap()["phi"].as_f64().unwrap();
        assert!((phi - 11.0 * 0.65f64.powf(1.65)).abs() < 1e-12, "{phi}");
    }

    #[test]
    fn refusals_name_the_parameter_and_its_range() {
        let f = find("ribberink").unwrap();
        let e = f
            .values(&given(&[("theta", Arg::Number(1e4))]))
            .err()
            .unwrap();
        assert!(e.0.contains("--theta") && e.0.contains("10000"), "{e}");
        let e = f.values(&given(&[])).err().unwrap();
        assert_eq!(e.0, "formula `ribberink` needs --theta");
        let e = find("ribberinc").err().unwrap();
        assert!(
            e.0.starts_with("unknown formula `ribberinc`: choose one of"),
            "{e}"
        );
    }
}
