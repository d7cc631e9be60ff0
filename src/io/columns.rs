//! CSV columns read back by header name (flux.csv, profiles.csv, a formula's curve), for
//! the figures and for a campaign's per-period statistics. Every failure names the file.

use std::path::Path;

fn at(path: &Path, e: impl std::fmt::Display) -> String {
    format!("{}: {e}", path.display())
}

/// Columns of a CSV file, by header name; an empty cell is NaN (callers filter it).
pub fn read(path: &Path, names: &[&str]) -> Result<Vec<Vec<f64>>, String> {
    let mut reader = csv::Reader::from_path(path).map_err(|e| at(path, e))?;
    let header = reader.headers().map_err(|e| at(path, e))?.clone();
    let index: Vec<usize> = names
        .iter()
        .map(|n| {
            header.iter().position(|h| h == *n).ok_or_else(|| {
                let have: Vec<&str> = header.iter().collect();
                at(path, format!("no column {n}: it has {}", have.join(", ")))
            })
        })
        .collect::<Result<_, _>>()?;
    let mut cols = vec![Vec::new(); names.len()];
    for (row, record) in reader.records().enumerate() {
        let record = record.map_err(|e| at(path, e))?;
        for (c, &i) in index.iter().enumerate() {
            let cell = &record[i];
            let value = if cell.is_empty() {
                f64::NAN
            } else {
                cell.parse::<f64>().map_err(|_| {
                    at(
                        path,
                        format!("row {}: {} = {cell:?} is not a number", row + 2, names[c]),
                    )
                })?
            };
            cols[c].push(value);
        }
    }
    if cols[0].is_empty() {
        return Err(at(path, "no data rows"));
    }
    Ok(cols)
}
