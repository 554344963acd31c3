//! Vehicle files: one flat JSON object whose keys are FMI parameter names, so the variable
//! table is the schema (docs/parameters.md). Values are numbers (Real, Integer), strings
//! (Enumeration item names, String) or `true`/`false` (Boolean); keys starting with `$`
//! are comments. This module only reads that syntax (`fmu_package` writes the preset files); `setup` gives the
//! keys their meaning.
//!
//! A small hand-written reader instead of serde_json: the format is a flat object of
//! scalars, and the reader reports line numbers and rejects duplicate keys.

use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

/// The largest vehicle file read, bytes (16 MiB). A file of every vehicle parameter (the
/// shipped `resources/vehicles/*.json`) is under 9 kB; the cap only stops a wrong path (a
/// log, an image, a disk image) from being read into memory.
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// The text of the vehicle file at `path`: a regular file (after symlinks) of at most
/// [`MAX_FILE_BYTES`], checked before anything is read, so a FIFO, a device such as
/// /dev/zero or a directory is refused at once instead of blocking or filling memory.
pub fn read_text(path: &Path) -> Result<String, String> {
    let meta = std::fs::metadata(path).map_err(|e| format!("cannot read: {e}"))?;
    if !meta.is_file() {
        let kind = if meta.is_dir() {
            "a directory"
        } else {
            "a device, FIFO or socket"
        };
        return Err(format!("is {kind}, not a regular file"));
    }
    let too_big = |n: u64| {
        format!("is {n} bytes, more than the {MAX_FILE_BYTES} bytes a vehicle file may have")
    };
    if meta.len() > MAX_FILE_BYTES {
        return Err(too_big(meta.len()));
    }
    let file = std::fs::File::open(path).map_err(|e| format!("cannot read: {e}"))?;
    // Bounded also if the file grows between the check and the read.
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read: {e}"))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(too_big(bytes.len() as u64));
    }
    String::from_utf8(bytes).map_err(|e| format!("is not UTF-8 text: {e}"))
}

/// A scalar value of a vehicle file.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Number(f64),
    Str(String),
    Bool(bool),
    Null,
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Number(x) => write!(f, "{x}"),
            Value::Str(s) => write!(f, "\"{s}\""),
            Value::Bool(b) => write!(f, "{b}"),
            Value::Null => write!(f, "null"),
        }
    }
}

/// One `"key": value` pair with the line it starts on (1-based).
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub key: String,
    pub value: Value,
    pub line: usize,
}

struct Reader<'a> {
    s: &'a [u8],
    pos: usize,
    line: usize,
}

impl Reader<'_> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.pos).copied()
    }

    fn bump(&mut self) -> Option<u8> {
        let c = self.peek()?;
        self.pos += 1;
        if c == b'\n' {
            self.line += 1;
        }
        Some(c)
    }

    fn skip_ws(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\t' | b'\r' | b'\n')) {
            self.bump();
        }
    }

    fn fail<T>(&self, what: &str) -> Result<T, String> {
        Err(format!("line {}: {what}", self.line))
    }

    fn expect(&mut self, c: u8) -> Result<(), String> {
        self.skip_ws();
        if self.peek() == Some(c) {
            self.bump();
            Ok(())
        } else {
            self.fail(&format!("expected '{}'", c as char))
        }
    }

    fn string(&mut self) -> Result<String, String> {
        self.expect(b'"')?;
        let mut out: Vec<u8> = Vec::new();
        loop {
            // The plain run up to the next quote, backslash or newline, copied at once (a
            // byte at a time, 150,000 keys took half a second).
            let rest = self.s.get(self.pos..).unwrap_or_default();
            let run = rest
                .iter()
                .position(|c| matches!(c, b'"' | b'\\' | b'\n'))
                .unwrap_or(rest.len());
            out.extend_from_slice(&rest[..run]);
            self.pos += run;
            match self.bump() {
                None | Some(b'\n') => return self.fail("unterminated string"),
                Some(b'"') => break,
                Some(b'\\') => {
                    let c = match self.bump() {
                        Some(b'"') => '"',
                        Some(b'\\') => '\\',
                        Some(b'/') => '/',
                        Some(b'b') => '\u{8}',
                        Some(b'f') => '\u{c}',
                        Some(b'n') => '\n',
                        Some(b'r') => '\r',
                        Some(b't') => '\t',
                        Some(b'u') => {
                            let hex = self.s.get(self.pos..self.pos + 4).unwrap_or_default();
                            let code = std::str::from_utf8(hex)
                                .ok()
                                .and_then(|h| u32::from_str_radix(h, 16).ok())
                                .and_then(char::from_u32);
                            self.pos += 4;
                            match code {
                                Some(c) => c,
                                None => return self.fail("bad \\u escape"),
                            }
                        }
                        _ => return self.fail("bad escape in string"),
                    };
                    let mut buf = [0u8; 4];
                    out.extend_from_slice(c.encode_utf8(&mut buf).as_bytes());
                }
                Some(c) => out.push(c),
            }
        }
        String::from_utf8(out).or_else(|_| self.fail("string is not UTF-8"))
    }

    fn word(&mut self) -> &str {
        let start = self.pos;
        while matches!(
            self.peek(),
            Some(b'a'..=b'z' | b'A'..=b'Z' | b'0'..=b'9' | b'+' | b'-' | b'.')
        ) {
            self.bump();
        }
        std::str::from_utf8(&self.s[start..self.pos]).unwrap_or_default()
    }

    fn value(&mut self) -> Result<Value, String> {
        self.skip_ws();
        match self.peek() {
            Some(b'"') => Ok(Value::Str(self.string()?)),
            Some(b'{' | b'[') => self.fail(
                "nested objects and arrays are not part of the vehicle file format (one flat object of parameter names)",
            ),
            None => self.fail("value missing at end of file"),
            Some(_) => {
                let w = self.word().to_owned();
                match w.as_str() {
                    "true" => Ok(Value::Bool(true)),
                    "false" => Ok(Value::Bool(false)),
                    "null" => Ok(Value::Null),
                    _ if is_json_number(&w) => match w.parse::<f64>() {
                        Ok(x) if x.is_finite() => Ok(Value::Number(x)),
                        _ => self.fail(&format!("number {w} is out of range")),
                    },
                    _ => self.fail(&format!("'{w}' is not a JSON value")),
                }
            }
        }
    }
}

/// JSON number grammar: `-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?`.
fn is_json_number(w: &str) -> bool {
    let b = w.as_bytes();
    let mut i = 0;
    let digits = |i: &mut usize| {
        let s = *i;
        while *i < b.len() && b[*i].is_ascii_digit() {
            *i += 1;
        }
        *i > s
    };
    if b.get(i) == Some(&b'-') {
        i += 1;
    }
    if b.get(i) == Some(&b'0') {
        i += 1;
    } else if !digits(&mut i) {
        return false;
    }
    if b.get(i) == Some(&b'.') {
        i += 1;
        if !digits(&mut i) {
            return false;
        }
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(b.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        if !digits(&mut i) {
            return false;
        }
    }
    i == b.len()
}

/// Parses a vehicle file: one JSON object of scalars. Errors give the line.
pub fn parse(text: &str) -> Result<Vec<Entry>, String> {
    let mut r = Reader {
        s: text.as_bytes(),
        pos: 0,
        line: 1,
    };
    if r.s.starts_with("\u{feff}".as_bytes()) {
        r.pos = 3;
    }
    r.expect(b'{')?;
    let mut out: Vec<Entry> = Vec::new();
    // key -> line of its first occurrence: one lookup per key, linear in the file.
    let mut seen: HashMap<String, usize> = HashMap::new();
    r.skip_ws();
    if r.peek() == Some(b'}') {
        r.bump();
    } else {
        loop {
            r.skip_ws();
            let line = r.line;
            let key = r.string()?;
            r.expect(b':')?;
            let value = r.value()?;
            if let Some(first) = seen.insert(key.clone(), line) {
                return Err(format!(
                    "line {line}: key \"{key}\" given twice (first on line {first})"
                ));
            }
            out.push(Entry { key, value, line });
            r.skip_ws();
            match r.bump() {
                Some(b',') => continue,
                Some(b'}') => break,
                _ => return r.fail("expected ',' or '}'"),
            }
        }
    }
    r.skip_ws();
    if r.peek().is_some() {
        return r.fail("text after the closing '}'");
    }
    Ok(out)
}
