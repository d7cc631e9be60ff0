//! A CSV file a figure reads (a manifest, a flux.csv, a seed CSV), opened with its
//! header, its columns found by name, every error naming the file.

use super::FigureError;
use std::path::Path;

pub struct CsvFile {
    file: String,
    pub reader: csv::Reader<std::fs::File>,
    pub header: csv::StringRecord,
}

impl CsvFile {
    pub fn open(path: &Path) -> Result<CsvFile, FigureError> {
        let file = path.display().to_string();
        let fail = |e: csv::Error| FigureError::Runs {
            file: file.clone(),
            message: e.to_string(),
        };
        let mut reader = csv::Reader::from_path(path).map_err(fail)?;
        let header = reader.headers().map_err(fail)?.clone();
        Ok(CsvFile {
            file,
            reader,
            header,
        })
    }

    /// An error about this file.
    pub fn error(&self, message: String) -> FigureError {
        FigureError::Runs {
            file: self.file.clone(),
            message,
        }
    }

    /// The index of column `name`.
    pub fn column(&self, name: &str) -> Result<usize, FigureError> {
        self.header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| self.error(format!("no column {name:?}")))
    }
}
