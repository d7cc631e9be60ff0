//! `surfdem formula <name> [--param value ...]`: a law of the catalogue
//! (`theory::catalogue`) with its parameters read from the command line.

use super::CliError;
use crate::theory::catalogue::{self, Arg, Formula, LawError};
use serde_json::Value;
use std::collections::BTreeMap;

#[derive(clap::Args)]
pub struct Args {
    /// Name of the law (see `--list`).
    name: Option<String>,
    /// List every law with its parameters and exit.
    #[arg(long)]
    list: bool,
    /// Parameters as `--name value` pairs (e.g. `--alpha-deg 10`).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    params: Vec<String>,
}

impl From<LawError> for CliError {
    fn from(e: LawError) -> Self {
        CliError(e.0)
    }
}

/// The formula's parameters as a clap command: clap reads `--name value` and
/// `--name=value`; the catalogue checks the ranges and choices, with its messages.
fn command(f: &Formula) -> clap::Command {
    let args = f.params.iter().map(|p| {
        clap::Arg::new(p.name)
            .long(p.name)
            .num_args(1)
            .allow_negative_numbers(true)
            .help(p.help)
    });
    clap::Command::new(f.name)
        .no_binary_name(true)
        .disable_help_flag(true)
        .args(args)
}

/// The parameters typed on the command line (`--theta 0.5`), by name, as text.
pub fn given(f: &Formula, raw: &[String]) -> Result<BTreeMap<String, Arg>, CliError> {
    let matches = command(f).try_get_matches_from(raw).map_err(|e| {
        use clap::error::{ContextKind, ContextValue, ErrorKind};
        let context = |kind| match e.get(kind) {
            Some(ContextValue::String(s)) => s.clone(),
            _ => String::new(),
        };
        CliError(match e.kind() {
            ErrorKind::UnknownArgument => {
                let arg = context(ContextKind::InvalidArg);
                if !arg.starts_with("--") {
                    format!("expected a parameter like --name, found `{arg}`")
                } else {
                    let known: Vec<&str> = f.params.iter().map(|p| p.name).collect();
                    format!(
                        "formula `{}` has no parameter {arg}; its parameters are: {}",
                        f.name,
                        known.join(", ")
                    )
                }
            }
            ErrorKind::InvalidValue => {
                let arg = context(ContextKind::InvalidArg);
                let flag = arg.split_whitespace().next().unwrap_or(&arg).to_string();
                format!("{flag} needs a value")
            }
            // e.g. a parameter given twice: clap's first line, without its usage lines.
            _ => {
                let text = e.to_string();
                let first = text.lines().next().unwrap_or_default();
                first.trim_start_matches("error: ").to_string()
            }
        })
    })?;
    Ok(f.params
        .iter()
        .filter_map(|p| {
            let v = matches.get_one::<String>(p.name)?;
            Some((p.name.to_string(), Arg::Text(v.clone())))
        })
        .collect())
}

pub fn run(args: &Args) -> Result<Value, CliError> {
    if args.list {
        let all = catalogue::registry();
        return Ok(Value::Array(all.iter().map(Formula::describe).collect()));
    }
    let Some(name) = &args.name else {
        let names: Vec<&str> = catalogue::registry().iter().map(|f| f.name).collect();
        return Err(CliError(format!(
            "name a formula: one of {}",
            names.join(", ")
        )));
    };
    let f = catalogue::find(name)?;
    let values = f.values(&given(&f, &args.params)?)?;
    let mut out = f.evaluate(&values)?;
    if let Value::Object(map) = &mut out {
        map.insert("formula".into(), Value::String(name.clone()));
        map.insert("source".into(), Value::String(f.source.into()));
    }
    Ok(out)
}
