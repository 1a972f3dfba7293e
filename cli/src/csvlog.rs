//! Reading an identification log: a CSV file with a header row and the columns `time`, `u`
//! and `y` (matched case-insensitively, in any order, other columns ignored).
//!
//! Rules, each with its own error message naming the line:
//!
//! - the delimiter is the first of `,`, `;` or a tab found in the header row;
//! - blank lines and lines starting with `#` are skipped;
//! - the first other line is the header and must name `time`, `u` and `y` (surrounding
//!   quotes and spaces are ignored); a header that is all numbers is refused;
//! - every data row has as many fields as the header, and its `time`, `u`, `y` cells are
//!   finite numbers;
//! - time increases by a constant step: every step may differ from the median step by at
//!   most `tolerance` (relative; 1e-6 by default), since an ARX model assumes a uniform
//!   sample period.

use crate::error::{Error, Result};

/// Relative tolerance on the sampling step used unless the user gives another.
pub const DEFAULT_TIME_TOLERANCE: f64 = 1e-6;

/// A parsed log: equally sampled input and output with the line each sample came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Log {
    /// Sample times, s.
    pub time: Vec<f64>,
    /// Input (valve command).
    pub u: Vec<f64>,
    /// Output (position), mm.
    pub y: Vec<f64>,
    /// The 1-based line number of each sample in the file.
    pub lines: Vec<usize>,
    /// The sample period, s: the mean step, rounded to 12 significant digits.
    pub sample_period: f64,
}

impl Log {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// True when the log has no samples.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }
}

/// Splits a row into trimmed, unquoted fields.
fn fields(line: &str, delimiter: char) -> Vec<&str> {
    line.split(delimiter)
        .map(|f| {
            let f = f.trim();
            f.strip_prefix('"')
                .and_then(|f| f.strip_suffix('"'))
                .unwrap_or(f)
                .trim()
        })
        .collect()
}

/// Parses the text of a log file; `name` is the file name used in messages.
pub fn parse_log(text: &str, name: &str, tolerance: f64) -> Result<Log> {
    let mut rows = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')))
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));

    let Some((header_line, header)) = rows.next() else {
        return Err(Error::input(format!(
            "{name}: the file is empty: expected a header row naming the columns time, u, y"
        )));
    };
    let delimiter = [',', ';', '\t']
        .into_iter()
        .find(|&d| header.contains(d))
        .unwrap_or(',');
    let names: Vec<String> = fields(header, delimiter)
        .iter()
        .map(|f| f.to_lowercase())
        .collect();
    if names.iter().all(|n| n.parse::<f64>().is_ok()) {
        return Err(Error::input(format!(
            "{name}, line {header_line}: expected a header row naming the columns time, u, y, \
             found numbers: {header}"
        )));
    }
    let column = |wanted: &str| -> Result<usize> {
        let mut found = names.iter().enumerate().filter(|(_, n)| *n == wanted);
        match (found.next(), found.next()) {
            (Some((i, _)), None) => Ok(i),
            (Some(_), Some(_)) => Err(Error::input(format!(
                "{name}, line {header_line}: column \"{wanted}\" appears more than once in the header"
            ))),
            (None, _) => Err(Error::input(format!(
                "{name}, line {header_line}: missing column \"{wanted}\": the header has {} \
                 (required: time, u, y, in any order and case)",
                names
                    .iter()
                    .map(|n| format!("\"{n}\""))
                    .collect::<Vec<_>>()
                    .join(", ")
            ))),
        }
    };
    let (it, iu, iy) = (column("time")?, column("u")?, column("y")?);

    let mut log = Log {
        time: Vec::new(),
        u: Vec::new(),
        y: Vec::new(),
        lines: Vec::new(),
        sample_period: 0.0,
    };
    for (line, text) in rows {
        let cells = fields(text, delimiter);
        if cells.len() != names.len() {
            return Err(Error::input(format!(
                "{name}, line {line}: expected {} fields as in the header, found {}",
                names.len(),
                cells.len()
            )));
        }
        let number = |index: usize, column: &str| -> Result<f64> {
            let cell = cells[index];
            match cell.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(_) => Err(Error::input(format!(
                    "{name}, line {line}: column \"{column}\" is not a finite number: \"{cell}\""
                ))),
                Err(_) => Err(Error::input(format!(
                    "{name}, line {line}: column \"{column}\" is not a number: \"{cell}\""
                ))),
            }
        };
        log.time.push(number(it, "time")?);
        log.u.push(number(iu, "u")?);
        log.y.push(number(iy, "y")?);
        log.lines.push(line);
    }
    check_sampling(&mut log, name, tolerance)?;
    Ok(log)
}

/// Checks that time increases by a constant step and sets the sample period.
fn check_sampling(log: &mut Log, name: &str, tolerance: f64) -> Result<()> {
    let n = log.len();
    if n < 2 {
        return Err(Error::input(format!(
            "{name}: {n} data row(s): at least 2 are needed to know the sample period"
        )));
    }
    for k in 1..n {
        if log.time[k] <= log.time[k - 1] {
            return Err(Error::input(format!(
                "{name}, line {}: time {} is not after the previous sample's {} (line {}): \
                 time must increase",
                log.lines[k],
                log.time[k],
                log.time[k - 1],
                log.lines[k - 1]
            )));
        }
    }
    let mut steps: Vec<f64> = log.time.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    let median = steps[steps.len() / 2];
    for k in 1..n {
        let step = log.time[k] - log.time[k - 1];
        if (step - median).abs() > tolerance * median {
            return Err(Error::input(format!(
                "{name}, line {}: uneven sampling: the time step from line {} is {step} s, \
                 the log's step is {median} s (allowed relative difference {tolerance:e}); \
                 resample the log to a constant period",
                log.lines[k],
                log.lines[k - 1],
            )));
        }
    }
    let mean = (log.time[n - 1] - log.time[0]) / (n - 1) as f64;
    log.sample_period = format!("{mean:.11e}").parse().unwrap_or(mean);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_found_in_any_order_and_case() {
        let log = parse_log("Y; Time ;U\n1;0;5\n2;0.01;6\n", "x", 1e-6).unwrap();
        assert_eq!(log.y, [1.0, 2.0]);
        assert_eq!(log.u, [5.0, 6.0]);
        assert_eq!(log.sample_period, 0.01);
        assert_eq!(log.lines, [2, 3]);
    }

    #[test]
    fn sample_period_is_rounded_from_float_noise() {
        let text: String = std::iter::once("time,u,y\n".to_string())
            .chain((0..1000).map(|k| format!("{},0,0\n", k as f64 * 0.01)))
            .collect();
        assert_eq!(parse_log(&text, "x", 1e-6).unwrap().sample_period, 0.01);
    }
}
