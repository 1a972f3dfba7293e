//! The error type of every subcommand and the exit status it maps to.

use std::fmt;

/// Why a subcommand failed.
///
/// [`Error::Input`] is anything the user can fix in what they gave the tool (a log file, a
/// parameter file, an option, a base FMU): the process exits with status 2, like a usage
/// error. [`Error::Failure`] is everything else (a file that cannot be written, a
/// computation that did not succeed): status 1.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Error {
    /// Bad input; the message names the file, the line where there is one, and the problem.
    Input(String),
    /// The tool could not do its work for another reason.
    Failure(String),
}

impl Error {
    /// An input error.
    pub fn input(message: impl Into<String>) -> Self {
        Error::Input(message.into())
    }

    /// A failure that is not the input's fault.
    pub fn failure(message: impl Into<String>) -> Self {
        Error::Failure(message.into())
    }

    /// The process exit status for this error: 2 for bad input, 1 otherwise.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Input(_) => 2,
            Error::Failure(_) => 1,
        }
    }

    /// The message without its kind.
    pub fn message(&self) -> &str {
        match self {
            Error::Input(m) | Error::Failure(m) => m,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message())
    }
}

impl std::error::Error for Error {}

/// Result of a subcommand.
pub type Result<T> = std::result::Result<T, Error>;

/// Reads a whole input file as UTF-8, naming it in the error.
pub fn read_input(path: &std::path::Path, what: &str) -> Result<String> {
    let bytes = std::fs::read(path)
        .map_err(|e| Error::input(format!("{what} {}: cannot be read: {e}", path.display())))?;
    String::from_utf8(bytes)
        .map_err(|e| Error::input(format!("{what} {}: is not UTF-8 text: {e}", path.display())))
}

/// Writes a whole output file, naming it in the error.
pub fn write_output(path: &std::path::Path, contents: &[u8]) -> Result<()> {
    std::fs::write(path, contents)
        .map_err(|e| Error::failure(format!("cannot write {}: {e}", path.display())))
}
