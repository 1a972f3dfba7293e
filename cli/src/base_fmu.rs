//! Where `pfc fmu` finds the PneumaticPFC FMU it re-packages, so that an installed `pfc`
//! works from any directory.
//!
//! The places, in order (the first that is given decides; the rest are only tried when
//! nothing earlier was given):
//!
//! 1. `--base PATH` on the command line;
//! 2. the environment variable `PFC_BASE_FMU`;
//! 3. beside the executable: `<bin>/PneumaticPFC.fmu`, then `<bin>/../share/pneumatic-pfc/
//!    PneumaticPFC.fmu` (the layout `make install` writes);
//! 4. the workspace `pfc` was built in: `<workspace>/target/fmu/PneumaticPFC.fmu` (what
//!    `make fmu` writes; found when `pfc` runs from the checkout it was built from, e.g.
//!    after `cargo install --path cli`).
//!
//! When none holds a file, the error lists every place that was looked at. For an FMI 3.0
//! FMU (`pfc fmu --fmi-version 3`) the places 3 and 4 hold `fmi3/PneumaticPFC.fmu` instead
//! (`<bin>/fmi3/`, `<bin>/../share/pneumatic-pfc/fmi3/`, `<workspace>/target/fmu/fmi3/`).

use crate::error::{Error, Result};
use std::path::{Path, PathBuf};

/// File name of the base FMU.
pub const FILE_NAME: &str = "PneumaticPFC.fmu";
/// Environment variable naming the base FMU.
pub const ENV: &str = "PFC_BASE_FMU";

/// The base FMU: `explicit` (from `--base`) if given, else `env` (the value of [`ENV`]) if
/// set, else the first of `places` that is a file.
pub fn search(explicit: Option<&Path>, env: Option<&str>, places: &[PathBuf]) -> Result<PathBuf> {
    if let Some(path) = explicit {
        return existing(path, "--base");
    }
    if let Some(path) = env.filter(|v| !v.is_empty()) {
        return existing(Path::new(path), ENV);
    }
    if let Some(found) = places.iter().find(|p| p.is_file()) {
        return Ok(found.clone());
    }
    let looked: Vec<String> = places
        .iter()
        .map(|p| format!("  {}", p.display()))
        .collect();
    Err(Error::input(format!(
        "no base FMU found; looked in:\n{}\nbuild it with `make fmu` (or install with `make \
         install`), or name it with --base PATH or {ENV}=PATH",
        looked.join("\n")
    )))
}

/// [`search`] with this process's environment and the places of the module documentation,
/// for an FMU of FMI version `fmi_version` (2 or 3).
pub fn locate(explicit: Option<&Path>, fmi_version: u8) -> Result<PathBuf> {
    let env = std::env::var(ENV).ok();
    let exe = std::env::current_exe().ok();
    search(
        explicit,
        env.as_deref(),
        &places(exe.as_deref(), fmi_version),
    )
}

/// The places searched when neither `--base` nor [`ENV`] is given, in order, for the
/// executable `exe` and an FMU of FMI version `fmi_version`.
pub fn places(exe: Option<&Path>, fmi_version: u8) -> Vec<PathBuf> {
    let file = if fmi_version == 3 {
        Path::new("fmi3").join(FILE_NAME)
    } else {
        PathBuf::from(FILE_NAME)
    };
    let mut places = Vec::new();
    if let Some(bin) = exe.and_then(Path::parent) {
        places.push(bin.join(&file));
        places.push(
            bin.join("..")
                .join("share")
                .join("pneumatic-pfc")
                .join(&file),
        );
    }
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    places.push(workspace.join("target").join("fmu").join(&file));
    places
}

fn existing(path: &Path, source: &str) -> Result<PathBuf> {
    if path.is_file() {
        Ok(path.to_path_buf())
    } else {
        Err(Error::input(format!(
            "base FMU {} (from {source}) cannot be opened: no such file (build it with `make fmu`)",
            path.display()
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn explicit_and_environment_paths_decide_without_a_search() {
        let dir = tempfile::tempdir().unwrap();
        let fmu = dir.path().join("x.fmu");
        std::fs::write(&fmu, b"").unwrap();
        let other = dir.path().join("other.fmu");
        std::fs::write(&other, b"").unwrap();
        let places = [other.clone()];
        assert_eq!(
            search(Some(&fmu), Some("/nonexistent"), &places).unwrap(),
            fmu
        );
        assert_eq!(search(None, fmu.to_str(), &places).unwrap(), fmu);
        assert_eq!(search(None, Some(""), &places).unwrap(), other);
        let missing = dir.path().join("missing.fmu");
        let err = search(None, missing.to_str(), &places).unwrap_err();
        assert!(
            err.message().contains(ENV) && err.message().contains("missing.fmu"),
            "{err}"
        );
        let err = search(Some(&missing), None, &places).unwrap_err();
        assert!(err.message().contains("--base"), "{err}");
    }

    #[test]
    fn an_installed_layout_is_found_beside_the_executable() {
        let prefix = tempfile::tempdir().unwrap();
        let bin = prefix.path().join("bin");
        let share = prefix.path().join("share").join("pneumatic-pfc");
        std::fs::create_dir_all(&share).unwrap();
        std::fs::create_dir_all(&bin).unwrap();
        std::fs::write(share.join(FILE_NAME), b"").unwrap();
        let places = places(Some(&bin.join("pfc")), 2);
        let found = search(None, None, &places).unwrap();
        assert_eq!(
            found.canonicalize().unwrap(),
            share.join(FILE_NAME).canonicalize().unwrap()
        );
        // Beside the executable comes first.
        std::fs::write(bin.join(FILE_NAME), b"").unwrap();
        assert_eq!(search(None, None, &places).unwrap(), bin.join(FILE_NAME));
        // An FMI 3 FMU is looked for in fmi3/ of the same places.
        let fmi3 = places_in(&bin, 3);
        assert!(
            fmi3.iter().all(|p| p.parent().unwrap().ends_with("fmi3")),
            "{fmi3:?}"
        );
        assert!(search(None, None, &fmi3).is_err());
        std::fs::create_dir_all(share.join("fmi3")).unwrap();
        std::fs::write(share.join("fmi3").join(FILE_NAME), b"").unwrap();
        assert_eq!(
            search(None, None, &fmi3).unwrap().canonicalize().unwrap(),
            share.join("fmi3").join(FILE_NAME).canonicalize().unwrap()
        );
    }

    /// The places for an executable in `bin`, without the workspace's (which may hold a
    /// built FMU).
    fn places_in(bin: &Path, fmi_version: u8) -> Vec<PathBuf> {
        let mut all = places(Some(&bin.join("pfc")), fmi_version);
        all.pop();
        all
    }

    #[test]
    fn the_error_lists_every_place_looked_at() {
        let dir = tempfile::tempdir().unwrap();
        let places = [
            dir.path().join("a").join(FILE_NAME),
            dir.path().join("b").join(FILE_NAME),
        ];
        let err = search(None, None, &places).unwrap_err();
        assert_eq!(err.exit_code(), 2);
        for p in &places {
            assert!(err.message().contains(&p.display().to_string()), "{err}");
        }
    }
}
