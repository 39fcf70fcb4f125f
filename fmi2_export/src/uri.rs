//! `fmuResourceLocation` URIs to paths.

use std::path::PathBuf;

fn hex(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hi = hex(*b.get(i + 1)?)?;
            let lo = hex(*b.get(i + 2)?)?;
            out.push(hi << 4 | lo);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// The local path of a `file:` URI (`file:///p`, `file://localhost/p`, `file:/p`, with
/// percent-escapes and Windows drive letters); `None` for other schemes, remote hosts or
/// malformed escapes.
pub(crate) fn file_uri_to_path(uri: &str) -> Option<PathBuf> {
    let scheme_end = uri.find(':')?;
    if !uri[..scheme_end].eq_ignore_ascii_case("file") {
        return None;
    }
    let rest = &uri[scheme_end + 1..];
    let path = if let Some(auth) = rest.strip_prefix("//") {
        let slash = auth.find('/')?;
        let host = &auth[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        &auth[slash..]
    } else if rest.starts_with('/') {
        rest
    } else {
        return None;
    };
    let decoded = percent_decode(path)?;
    let b = decoded.as_bytes();
    // "/C:/dir" -> "C:/dir"
    if b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && b[2] == b':' {
        return Some(PathBuf::from(&decoded[1..]));
    }
    Some(PathBuf::from(decoded))
}

#[cfg(test)]
mod tests {
    use super::file_uri_to_path as p;
    use std::path::PathBuf;

    #[test]
    fn file_uris() {
        let some = |s: &str| Some(PathBuf::from(s));
        assert_eq!(p("file:///tmp/a%20b/resources"), some("/tmp/a b/resources"));
        assert_eq!(p("file://localhost/tmp/x/"), some("/tmp/x/"));
        assert_eq!(p("FILE:/tmp/x"), some("/tmp/x"));
        assert_eq!(p("file:///C:/fmu/resources"), some("C:/fmu/resources"));
        assert_eq!(p("file:///%C3%A9t%C3%A9"), some("/été"));
        assert_eq!(p("file://server/share"), None);
        assert_eq!(p("http://x/y"), None);
        assert_eq!(p("file:relative"), None);
        assert_eq!(p("file:///bad%2"), None);
        assert_eq!(p("file:///bad%zz"), None);
        assert_eq!(p("/no/scheme"), None);
    }
}
