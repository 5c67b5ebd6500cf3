//! Percent-decoding of URIs and paths, shared by every check of a path (the resources folder
//! URI, resource paths in configurations, mesh references in URDFs): a check must hold for each
//! form a tool may read a path as, so it decodes first and checks every form.

/// Decodes `%XX` escapes. Strict: a malformed or truncated escape is an error. An escaped NUL is
/// always an error (it would cut the path short in C).
pub fn percent_decode(s: &[u8]) -> Result<Vec<u8>, String> {
    decode(s, true)
}

/// `s` and what repeated decoding makes of it (`%252e` → `%2e` → `.`), until nothing changes;
/// malformed escapes stay as they are (a tool that decodes leniently keeps them). An error if
/// some form holds a NUL.
pub fn decoded_forms(s: &str) -> Result<Vec<String>, String> {
    let mut forms = vec![s.to_string()];
    // each round removes two bytes per escape, so this ends
    loop {
        let last = forms.last().expect("one form");
        if last.contains('\0') {
            return Err("contains NUL".into());
        }
        let next = String::from_utf8_lossy(&decode(last.as_bytes(), false)?).into_owned();
        if &next == last {
            return Ok(forms);
        }
        forms.push(next);
    }
}

fn decode(s: &[u8], strict: bool) -> Result<Vec<u8>, String> {
    let mut out = Vec::with_capacity(s.len());
    let mut i = 0;
    while i < s.len() {
        if s[i] != b'%' {
            out.push(s[i]);
            i += 1;
            continue;
        }
        let hex = s.get(i + 1..i + 3);
        let value = hex
            .and_then(|h| std::str::from_utf8(h).ok())
            .and_then(|h| u8::from_str_radix(h, 16).ok());
        match (value, hex) {
            (Some(0), _) => return Err("percent-escape %00 (NUL) in path".into()),
            (Some(b), _) => {
                out.push(b);
                i += 3;
            }
            (None, _) if !strict => {
                out.push(b'%');
                i += 1;
            }
            (None, None) => return Err("truncated percent-escape".into()),
            (None, Some(h)) => {
                return Err(format!(
                    "malformed percent-escape '%{}'",
                    String::from_utf8_lossy(h)
                ));
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strict_and_repeated_decoding() {
        assert_eq!(percent_decode(b"a%20b%2Fc").unwrap(), b"a b/c");
        assert!(percent_decode(b"%zz").unwrap_err().contains("malformed"));
        assert!(percent_decode(b"%2").unwrap_err().contains("truncated"));
        assert!(percent_decode(b"%00").unwrap_err().contains("NUL"));
        assert_eq!(
            decoded_forms("%252e%252E/x%zz").unwrap(),
            ["%252e%252E/x%zz", "%2e%2E/x%zz", "../x%zz"]
        );
        assert_eq!(decoded_forms("plain/a.stl").unwrap(), ["plain/a.stl"]);
        assert!(decoded_forms("a%2500").unwrap_err().contains("NUL"));
    }
}
