//! Scripts in links: `#s=<version>.<base64url of the raw-deflated text>`
//! (player 1) and `&s2=…` (player 2) in the page's fragment. Links come
//! from strangers: the encoded text and what it inflates to are capped,
//! and every failure is an error saying which.

use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use base64::Engine;

use crate::script::MAX_SCRIPT_BYTES;

/// The link format's version: the part of the value before the '.'.
pub const LINK_VERSION: &str = "1";
/// The longest encoded script a link may carry, characters.
pub const MAX_ENCODED: usize = 16 * 1024;
/// The most a link's script may inflate to, bytes (then the script's own
/// cap applies).
pub const MAX_INFLATED: usize = 256 * 1024;

/// A script's text as a link value, `1.<base64url>`.
pub fn encode(text: &str) -> String {
    let packed = miniz_oxide::deflate::compress_to_vec(text.as_bytes(), 10);
    format!("{LINK_VERSION}.{}", URL_SAFE_NO_PAD.encode(packed))
}

/// The script text a link value carries, or why it cannot be read.
pub fn decode(value: &str) -> Result<String, String> {
    if value.len() > MAX_ENCODED {
        return Err(format!("the link's script is {} characters; at most {MAX_ENCODED}", value.len()));
    }
    let (version, data) = value.split_once('.').ok_or("the link's script has no version")?;
    if version != LINK_VERSION {
        return Err(format!("the link's script is in format {version:?}; this page reads {LINK_VERSION:?}"));
    }
    let packed = URL_SAFE_NO_PAD.decode(data).map_err(|_| "the link's script is not valid base64url (cut short?)")?;
    let text = miniz_oxide::inflate::decompress_to_vec_with_limit(&packed, MAX_INFLATED).map_err(|e| {
        if e.status == miniz_oxide::inflate::TINFLStatus::HasMoreOutput {
            format!("the link's script inflates to over {MAX_INFLATED} bytes")
        } else {
            "the link's script is damaged (cut short?)".to_string()
        }
    })?;
    if text.len() > MAX_SCRIPT_BYTES {
        return Err(format!("the link's script is {} bytes; at most {MAX_SCRIPT_BYTES}", text.len()));
    }
    String::from_utf8(text).map_err(|_| "the link's script is not UTF-8 text".to_string())
}

/// The fragment for player 1's script and, if given, player 2's:
/// `#s=…` or `#s=…&s2=…`.
pub fn fragment(p1: &str, p2: Option<&str>) -> String {
    match p2 {
        Some(p2) => format!("#s={}&s2={}", encode(p1), encode(p2)),
        None => format!("#s={}", encode(p1)),
    }
}

/// The encoded scripts in a fragment (with or without its '#'): player
/// 1's (`s`) and player 2's (`s2`), each if present. Other parameters are
/// ignored.
pub fn split_fragment(fragment: &str) -> [Option<&str>; 2] {
    let mut out = [None, None];
    for part in fragment.strip_prefix('#').unwrap_or(fragment).split('&') {
        match part.split_once('=') {
            Some(("s", v)) => out[0] = Some(v),
            Some(("s2", v)) => out[1] = Some(v),
            _ => {}
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_script_survives_the_link() {
        let text = "name = \"Heavy\"\n[body.torso]\nmass = 25.0\n";
        assert_eq!(decode(&encode(text)).as_deref(), Ok(text));
        let f = fragment(text, Some("servo = \"joint_spring\"\n"));
        let [a, b] = split_fragment(&f);
        assert_eq!(decode(a.unwrap()).unwrap(), text);
        assert_eq!(decode(b.unwrap()).unwrap(), "servo = \"joint_spring\"\n");
    }

    #[test]
    fn bad_links_are_errors() {
        assert!(decode("2.AAAA").unwrap_err().contains("format"));
        assert!(decode("nodot").unwrap_err().contains("version"));
        assert!(decode("1.!!!").unwrap_err().contains("base64"));
        let good = encode("name = \"x\"\n");
        assert!(decode(&good[..good.len() - 3]).is_err());
        let bomb = encode(&" ".repeat(MAX_INFLATED + 1));
        assert!(decode(&bomb).unwrap_err().contains("inflates"), "{}", bomb.len());
        assert!(decode(&"A".repeat(MAX_ENCODED + 1)).unwrap_err().contains("at most"));
    }
}
