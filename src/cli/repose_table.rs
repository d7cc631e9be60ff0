//! `surfdem repose-table [--rules|--cost|--stops] [--root DIR] NAME[+NAME...] ...` and
//! `surfdem repose-table --agreement [--root DIR] [NAME ...]`: the angle-of-repose tables of
//! VALIDATION.md as Markdown on stdout (spec/repose.md, "Tables"; `repose::table`).

use super::CliError;
use crate::repose::table::{self, Table};
use std::path::PathBuf;

#[derive(clap::Args)]
#[command(group(clap::ArgGroup::new("table").args(["rules", "cost", "stops", "agreement"])))]
pub struct Args {
    /// The angle under each failure rule (v*, T*, D*), per variant and shape (the default).
    #[arg(long)]
    pub rules: bool,
    /// Protocol, reported angle, bed height, largest overlap, wall and simulated time.
    #[arg(long)]
    pub cost: bool,
    /// Critical and stop angles on the way back.
    #[arg(long)]
    pub stops: bool,
    /// How often each other rule gives the reported angle, over every run of the NAMEs
    /// (none: every v2-* folder under --root).
    #[arg(long)]
    pub agreement: bool,
    /// The folder holding the variant folders.
    #[arg(long, default_value = "campaign/out")]
    pub root: PathBuf,
    /// Variant folders under --root (`a+b` pools two); one without repose.csv is skipped.
    pub names: Vec<String>,
}

pub fn run(args: &Args) -> Result<String, CliError> {
    let text = if args.agreement {
        table::agreement(&args.root, &args.names)
    } else {
        let kind = if args.cost {
            Table::Cost
        } else if args.stops {
            Table::Stops
        } else {
            Table::Rules
        };
        table::table(&args.root, kind, &args.names)
    };
    text.map_err(|e| CliError(e.to_string()))
}
