//! `surfdem campaign --queue LIST`: several campaigns run from one pool of `jobs` cores, in
//! the order of the list (spec/campaign.md, "Queues").
//!
//! ```text
//! # comments from '#' to the end of the line; blank lines are skipped
//! fig-3.8/campaign.toml   fig-3.8/out        # CAMPAIGN.toml OUT, relative to LIST
//! fig-2.3/kappa-1.toml    fig-2.3/out-kappa-1
//! ```

use super::expand::CampaignError;
use super::{open_all, run_all, Deadline};
use std::path::{Path, PathBuf};

/// The (campaign file, out folder) pairs of `list`, relative paths taken from its folder.
pub fn read_list(list: &Path) -> Result<Vec<(PathBuf, PathBuf)>, CampaignError> {
    let error = |line: Option<usize>, message: String| CampaignError {
        file: match line {
            Some(n) => format!("{}:{n}", list.display()),
            None => list.display().to_string(),
        },
        message,
    };
    let text = std::fs::read_to_string(list).map_err(|e| error(None, e.to_string()))?;
    let dir = list.parent().unwrap_or(Path::new(""));
    let mut entries: Vec<(PathBuf, PathBuf)> = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let words: Vec<&str> = line
            .split('#')
            .next()
            .unwrap_or("")
            .split_whitespace()
            .collect();
        match words[..] {
            [] => continue,
            [file, out] => {
                let (file, out) = (dir.join(file), dir.join(out));
                let absolute =
                    |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
                if let Some((first, _)) =
                    entries.iter().find(|(_, o)| absolute(o) == absolute(&out))
                {
                    return Err(error(
                        Some(n + 1),
                        format!(
                            "the out folder {} is already that of {}: each campaign needs its own",
                            out.display(),
                            first.display()
                        ),
                    ));
                }
                entries.push((file, out));
            }
            _ => {
                return Err(error(
                    Some(n + 1),
                    format!(
                        "give CAMPAIGN.toml OUT_DIR (two paths), found {:?}",
                        line.trim()
                    ),
                ))
            }
        }
    }
    if entries.is_empty() {
        return Err(error(
            None,
            "names no campaign: give lines CAMPAIGN.toml OUT_DIR".into(),
        ));
    }
    Ok(entries)
}

/// Runs the campaigns of `list`, `jobs` runs at a time over all of them: a campaign's
/// runs start as cores come free after the runs of the campaigns before it have started
/// (or been deferred). Replies with each campaign's reply, in list order.
pub fn run_queue(
    list: &Path,
    jobs: usize,
    quiet: bool,
    deadline: Option<Deadline>,
) -> Result<serde_json::Value, CampaignError> {
    let campaigns = open_all(&read_list(list)?, deadline)?;
    run_all(&campaigns, jobs, quiet)?;
    let replies = campaigns
        .into_iter()
        .map(|c| c.reply())
        .collect::<Result<Vec<_>, _>>()?;
    Ok(serde_json::json!({
        "queue": list.display().to_string(),
        "campaigns": replies,
    }))
}
