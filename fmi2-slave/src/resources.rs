//! The FMU's resource folder: `fmuResourceLocation` as a local path (a `file:` URI with
//! `%XX` escapes; FMI 3.0 gives a path) and the start values an FMU may carry in `resources/start_values.txt`.

/// The text of `start_values.txt` in the resource folder given as a `file:` URI, if there is
/// one. A location that is absent or not a local file URI means no start values.
pub(crate) fn start_values(resource_location: Option<&str>) -> Result<Option<String>, String> {
    start_values_in(resource_location.and_then(file_uri_path).as_deref())
}

/// The text of `start_values.txt` in the resource folder `folder` (a local path, as FMI 3.0
/// gives it), if there is one; no folder means no start values.
pub fn start_values_in(folder: Option<&str>) -> Result<Option<String>, String> {
    let Some(path) = folder else {
        return Ok(None);
    };
    let file = std::path::Path::new(path).join("start_values.txt");
    match std::fs::read_to_string(&file) {
        Ok(text) => Ok(Some(text)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(format!("cannot read {}: {e}", file.display())),
    }
}

/// The local path of a `file:` URI (`file:///p`, `file:/p` or `file://localhost/p`), with
/// `%XX` escapes decoded; on Windows `file:///C:/p` is `C:/p`.
fn file_uri_path(uri: &str) -> Option<String> {
    uri_path(uri, cfg!(windows))
}

/// [`file_uri_path`] for an OS with (`windows`) or without drive letters: a path `/X:...`
/// (a letter, then a colon) is a drive path `X:...` on Windows, where the leading slash
/// of the URI's path would make it invalid.
fn uri_path(uri: &str, windows: bool) -> Option<String> {
    let rest = uri.strip_prefix("file:")?;
    let rest = rest
        .strip_prefix("//localhost")
        .or_else(|| rest.strip_prefix("//"))
        .unwrap_or(rest);
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let path = String::from_utf8(out).ok()?;
    let b = path.as_bytes();
    if windows && b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && b[2] == b':' {
        return Some(path[1..].to_string());
    }
    Some(path)
}

#[cfg(test)]
mod tests {
    use super::uri_path;

    #[test]
    fn file_uris_become_local_paths() {
        for uri in [
            "file:///tmp/a b",
            "file:/tmp/a b",
            "file://localhost/tmp/a b",
        ] {
            assert_eq!(
                uri_path(&uri.replace(' ', "%20"), false).as_deref(),
                Some("/tmp/a b")
            );
        }
        // An escape at the very end is decoded; a cut one is refused.
        assert_eq!(uri_path("file:///r%41", false).as_deref(), Some("/rA"));
        assert_eq!(uri_path("file:///r%4", false).as_deref(), Some("/r%4"));
        assert_eq!(uri_path("file:///r%zz", false), None);
        assert_eq!(uri_path("http://host/r", false), None);
    }

    #[test]
    fn a_drive_letter_path_loses_its_leading_slash_on_windows_only() {
        assert_eq!(
            uri_path("file:///C:/fmu/resources", true).as_deref(),
            Some("C:/fmu/resources")
        );
        assert_eq!(
            uri_path("file:///C:/fmu/resources", false).as_deref(),
            Some("/C:/fmu/resources")
        );
        assert_eq!(uri_path("file:///c%3A/x", true).as_deref(), Some("c:/x"));
        assert_eq!(uri_path("file:///tmp/x", true).as_deref(), Some("/tmp/x"));
    }
}
