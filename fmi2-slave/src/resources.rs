//! The FMU's resource folder: `fmuResourceLocation` as a local path (a `file:` URI with
//! `%XX` escapes) and the start values an FMU may carry in `resources/start_values.txt`.

/// The text of `start_values.txt` in the resource folder given as a `file:` URI, if there is
/// one. A location that is absent or not a local file URI means no start values.
pub(crate) fn start_values(resource_location: Option<&str>) -> Result<Option<String>, String> {
    let Some(path) = resource_location.and_then(file_uri_path) else {
        return Ok(None);
    };
    let file = std::path::Path::new(&path).join("start_values.txt");
    match std::fs::read_to_string(&file) {
        Ok(text) => Ok(Some(text)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(format!("cannot read {}: {e}", file.display())),
    }
}

/// The local path of a `file:` URI (`file:///p`, `file:/p` or `file://localhost/p`), with
/// `%XX` escapes decoded.
fn file_uri_path(uri: &str) -> Option<String> {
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
    String::from_utf8(out).ok()
}
