//! A small CSV reader for the reference tables under `tests/data`: `#` comment lines and blank
//! lines skipped, one header line, then rows of plain comma-separated cells (no quoting), read by
//! column name. Every error names the file and the line.

use std::fmt;

/// A CSV table: its header and its data rows, with the line number of each row.
#[derive(Clone, Debug)]
pub struct Csv {
    source: String,
    header: Vec<String>,
    rows: Vec<(usize, Vec<String>)>,
}

/// Why a table or a cell could not be read: where (file and 1-based line) and what.
#[derive(Clone, Debug, PartialEq)]
pub struct CsvError {
    /// The file (or other source) the text came from.
    pub source: String,
    /// 1-based line of the problem; `None` for the table as a whole.
    pub line: Option<usize>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for CsvError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{line}: {}", self.source, self.message),
            None => write!(f, "{}: {}", self.source, self.message),
        }
    }
}

impl std::error::Error for CsvError {}

fn cells(line: &str) -> Vec<String> {
    line.split(',').map(|c| c.trim().to_owned()).collect()
}

impl Csv {
    /// Parses `text`; `source` names it in errors (the file's path). Cells are trimmed; a row
    /// must have as many cells as the header, and no cell may be quoted.
    pub fn parse(source: &str, text: &str) -> Result<Self, CsvError> {
        let error = |line: Option<usize>, message: String| CsvError {
            source: source.to_owned(),
            line,
            message,
        };
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l))
            .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'));
        let (header_line, header) = lines
            .next()
            .ok_or_else(|| error(None, "no header line".into()))?;
        if header.contains('"') {
            return Err(error(
                Some(header_line),
                "quoted cells are not supported".into(),
            ));
        }
        let header = cells(header);
        if let Some((i, name)) = header
            .iter()
            .enumerate()
            .find(|(i, h)| header[..*i].contains(h))
        {
            return Err(error(
                Some(header_line),
                format!("column {} repeats the name `{name}`", i + 1),
            ));
        }
        let mut rows = Vec::new();
        for (n, line) in lines {
            if line.contains('"') {
                return Err(error(Some(n), "quoted cells are not supported".into()));
            }
            let row = cells(line);
            if row.len() != header.len() {
                return Err(error(
                    Some(n),
                    format!(
                        "{} cells, the header (line {header_line}) has {}",
                        row.len(),
                        header.len()
                    ),
                ));
            }
            rows.push((n, row));
        }
        Ok(Csv {
            source: source.to_owned(),
            header,
            rows,
        })
    }

    /// The column names, in order.
    pub fn header(&self) -> &[String] {
        &self.header
    }

    /// Number of data rows.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// Whether the table has no data rows.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The data rows, in file order.
    pub fn rows(&self) -> impl Iterator<Item = Row<'_>> {
        self.rows.iter().map(move |(line, cells)| Row {
            csv: self,
            line: *line,
            cells,
        })
    }

    /// Every cell of column `name` as a number (panics naming the file and line of a bad cell).
    #[track_caller]
    pub fn f64_column(&self, name: &str) -> Vec<f64> {
        let mut column = Vec::with_capacity(self.len());
        for row in self.rows() {
            column.push(row.f64(name));
        }
        column
    }

    #[track_caller]
    fn index(&self, name: &str) -> usize {
        match self.header.iter().position(|h| h == name) {
            Some(i) => i,
            None => panic!(
                "{}",
                CsvError {
                    source: self.source.clone(),
                    line: None,
                    message: format!("no column `{name}` (columns: {:?})", self.header),
                }
            ),
        }
    }
}

/// One data row of a [`Csv`], read by column name.
#[derive(Clone, Copy, Debug)]
pub struct Row<'a> {
    csv: &'a Csv,
    line: usize,
    cells: &'a [String],
}

impl<'a> Row<'a> {
    /// 1-based line of this row in its file.
    pub fn line(&self) -> usize {
        self.line
    }

    /// The cell of column `name`, trimmed (panics if there is no such column).
    #[track_caller]
    pub fn str(&self, name: &str) -> &'a str {
        &self.cells[self.csv.index(name)]
    }

    /// The cell of column `name` as a number; panics naming the file, line, column and cell
    /// when it is not one.
    #[track_caller]
    pub fn f64(&self, name: &str) -> f64 {
        let cell = self.str(name);
        match cell.parse() {
            Ok(v) => v,
            Err(_) => panic!(
                "{}",
                CsvError {
                    source: self.csv.source.clone(),
                    line: Some(self.line),
                    message: format!("column `{name}`: {cell:?} is not a number"),
                }
            ),
        }
    }
}
