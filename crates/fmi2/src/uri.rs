//! Decoding `fmuResourceLocation` (RFC 8089 file URIs) into a folder path.

use std::path::PathBuf;

/// The folder a `file:` URI names: `file:///abs/path/`, `file:/abs/path`,
/// `file://localhost/abs/path`, with or without a trailing slash, percent-encoded
/// (spaces, UTF-8). Anything else is an error message, never a panic.
pub fn resource_dir_from_uri(uri: &str) -> Result<PathBuf, String> {
    let scheme_len = "file:".len();
    if uri.len() < scheme_len
        || !uri.is_char_boundary(scheme_len)
        || !uri[..scheme_len].eq_ignore_ascii_case("file:")
    {
        return Err(format!("fmuResourceLocation \"{uri}\" is not a file: URI"));
    }
    let rest = &uri[scheme_len..];
    let path = if let Some(after) = rest.strip_prefix("//") {
        // An authority follows: empty or localhost, then the absolute path.
        let slash = after
            .find('/')
            .ok_or_else(|| format!("fmuResourceLocation \"{uri}\" has no path"))?;
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "fmuResourceLocation \"{uri}\" names a remote host \"{host}\""
            ));
        }
        &after[slash..]
    } else if rest.starts_with('/') {
        rest
    } else {
        return Err(format!(
            "fmuResourceLocation \"{uri}\" is not an absolute file URI"
        ));
    };
    if path.contains(['?', '#']) {
        return Err(format!(
            "fmuResourceLocation \"{uri}\" has a query or fragment"
        ));
    }
    let bytes = percent_decode(path)
        .ok_or_else(|| format!("fmuResourceLocation \"{uri}\" has a bad percent escape"))?;
    let mut path = bytes_to_path(bytes)
        .ok_or_else(|| format!("fmuResourceLocation \"{uri}\" is not a valid path"))?;
    // "/abs/path/" and "/abs/path" name the same folder; keep the root as it is.
    while path.len() > 1 && path.ends_with('/') {
        path.pop();
    }
    Ok(windows_drive(path).into())
}

fn percent_decode(s: &str) -> Option<Vec<u8>> {
    let raw = s.as_bytes();
    let mut out = Vec::with_capacity(raw.len());
    let mut k = 0;
    while k < raw.len() {
        if raw[k] == b'%' {
            let hex = raw.get(k + 1..k + 3)?;
            let hex = std::str::from_utf8(hex).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            k += 3;
        } else {
            out.push(raw[k]);
            k += 1;
        }
    }
    Some(out)
}

// Paths are handled as UTF-8 strings: every importer we know encodes UTF-8, and a string
// keeps the slash handling portable.
fn bytes_to_path(bytes: Vec<u8>) -> Option<String> {
    let s = String::from_utf8(bytes).ok()?;
    (!s.contains('\0')).then_some(s)
}

/// On Windows `file:///C:/dir` decodes to `/C:/dir`; drop the slash before the drive.
fn windows_drive(path: String) -> String {
    let b = path.as_bytes();
    if cfg!(windows) && b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && b[2] == b':' {
        path[1..].to_owned()
    } else {
        path
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_the_usual_forms() {
        for (uri, want) in [
            ("file:///tmp/a%20b/resources/", "/tmp/a b/resources"),
            ("file:///tmp/a%20b/resources", "/tmp/a b/resources"),
            ("file:/tmp/x", "/tmp/x"),
            ("file://localhost/tmp/x/", "/tmp/x"),
            ("FILE:///tmp/%C3%A9t%C3%A9", "/tmp/été"),
            ("file:///tmp/été/", "/tmp/été"),
            ("file:///", "/"),
        ] {
            assert_eq!(resource_dir_from_uri(uri), Ok(PathBuf::from(want)), "{uri}");
        }
    }

    #[test]
    fn odd_uris_are_errors_not_panics() {
        for uri in [
            "",
            "file:",
            "file:relative/x",
            "http://x/y",
            "file://server/share",
            "file:///a%2",
            "file:///a%zz",
            "file:///%FF",
            "fi",
            "file:///a%00b",
            "é",
            "file:///a?b",
        ] {
            assert!(resource_dir_from_uri(uri).is_err(), "{uri}");
        }
    }
}
