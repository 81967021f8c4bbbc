//! Scripts in links: `#s=<version>.<base64url of the raw-deflated text>`
//! (player 1) and `&s2=…` (player 2) in the page's fragment. The deflate
//! runs with a preset dictionary, the default fighter's script as version 1
//! froze it (`link-dictionary.toml`), so that a script that resembles it,
//! even written out in full, makes a short link. Links come from strangers:
//! the encoded text and what it inflates to are capped, and every failure
//! is an error saying which.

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

/// Version 1's preset dictionary. Never edit it: links already shared
/// refer back into it (a test pins its hash); a new one is a new version.
pub const DICTIONARY: &str = include_str!("link-dictionary.toml");

/// Raw deflate of `bytes` as if it followed `dictionary`: only the bytes
/// after the dictionary's own (sync-flushed, so they end on a byte).
pub fn pack(dictionary: &[u8], bytes: &[u8]) -> Vec<u8> {
    use miniz_oxide::deflate::core::{compress, create_comp_flags_from_zip_params, CompressorOxide, TDEFLFlush};
    let mut c = CompressorOxide::new(create_comp_flags_from_zip_params(10, -15, 0));
    let mut out = vec![0; 2 * (dictionary.len() + bytes.len()) + 64];
    let mut run = |mut input: &[u8], flush, at: &mut usize| loop {
        let (status, read, wrote) = compress(&mut c, input, &mut out[*at..], flush);
        *at += wrote;
        input = &input[read..];
        if input.is_empty() || status != miniz_oxide::deflate::core::TDEFLStatus::Okay {
            return;
        }
    };
    let mut at = 0;
    run(dictionary, TDEFLFlush::Sync, &mut at);
    let prefix = at;
    run(bytes, TDEFLFlush::Finish, &mut at);
    out[prefix..at].to_vec()
}

/// Why `unpack` failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unpacked {
    /// It inflates to more than the limit.
    TooLarge,
    /// It is not a whole deflate stream.
    Damaged,
}

/// What `pack(dictionary, …)` packed, at most `limit` bytes of it.
pub fn unpack(dictionary: &[u8], packed: &[u8], limit: usize) -> Result<Vec<u8>, Unpacked> {
    // The dictionary goes first as deflate's stored (uncompressed, not
    // final) blocks, for the packed bytes to refer back into.
    let mut stream = Vec::with_capacity(dictionary.len() + packed.len() + 16);
    for chunk in dictionary.chunks(0xffff) {
        let n = chunk.len() as u16;
        stream.push(0);
        stream.extend_from_slice(&n.to_le_bytes());
        stream.extend_from_slice(&(!n).to_le_bytes());
        stream.extend_from_slice(chunk);
    }
    stream.extend_from_slice(packed);
    let mut out =
        miniz_oxide::inflate::decompress_to_vec_with_limit(&stream, dictionary.len() + limit).map_err(|e| {
            if e.status == miniz_oxide::inflate::TINFLStatus::HasMoreOutput {
                Unpacked::TooLarge
            } else {
                Unpacked::Damaged
            }
        })?;
    out.drain(..dictionary.len());
    Ok(out)
}

/// How a kind of link packs its text: `<version>.<base64url of the text
/// raw-deflated against dictionary>`, and the caps a stranger's link meets;
/// `what` names it in errors ("the link's script").
pub struct LinkFormat<'a> {
    /// Names the link in messages.
    pub what: &'a str,
    /// The part before the '.'.
    pub version: &'a str,
    /// The preset dictionary (never changed within a version).
    pub dictionary: &'a [u8],
    /// The longest value read, characters.
    pub max_encoded: usize,
    /// The most it may inflate to, bytes.
    pub max_inflated: usize,
}

impl LinkFormat<'_> {
    /// `text` as a link value.
    pub fn seal(&self, text: &str) -> String {
        format!("{}.{}", self.version, URL_SAFE_NO_PAD.encode(pack(self.dictionary, text.as_bytes())))
    }

    /// The text a link value carries, or why it cannot be read.
    pub fn open(&self, value: &str) -> Result<String, String> {
        let what = self.what;
        if value.len() > self.max_encoded {
            return Err(format!("{what} is {} characters; at most {}", value.len(), self.max_encoded));
        }
        let (version, data) = value.split_once('.').ok_or_else(|| format!("{what} has no version"))?;
        if version != self.version {
            return Err(format!("{what} is in format {version:?}; this page reads {:?}", self.version));
        }
        let packed = URL_SAFE_NO_PAD.decode(data).map_err(|_| format!("{what} is not valid base64url (cut short?)"))?;
        let text = unpack(self.dictionary, &packed, self.max_inflated).map_err(|e| match e {
            Unpacked::TooLarge => format!("{what} inflates to over {} bytes", self.max_inflated),
            Unpacked::Damaged => format!("{what} is damaged (cut short?)"),
        })?;
        String::from_utf8(text).map_err(|_| format!("{what} is not UTF-8 text"))
    }
}

/// Script links, version 1.
const SCRIPT_LINK: LinkFormat<'static> = LinkFormat {
    what: "the link's script",
    version: LINK_VERSION,
    dictionary: DICTIONARY.as_bytes(),
    max_encoded: MAX_ENCODED,
    max_inflated: MAX_INFLATED,
};

/// A script's text as a link value, `1.<base64url>`.
pub fn encode(text: &str) -> String {
    SCRIPT_LINK.seal(text)
}

/// The script text a link value carries, or why it cannot be read.
pub fn decode(value: &str) -> Result<String, String> {
    let text = SCRIPT_LINK.open(value)?;
    if text.len() > MAX_SCRIPT_BYTES {
        return Err(format!("the link's script is {} bytes; at most {MAX_SCRIPT_BYTES}", text.len()));
    }
    Ok(text)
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
    fn the_dictionary_of_version_1_never_changes() {
        assert_eq!(crate::snapshot::fnv1a64(DICTIONARY.as_bytes()), 9058353794824582822);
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
