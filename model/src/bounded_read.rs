//! Reading input files with a size limit (docs/case-files.md): a case file or a section table
//! larger than its limit is refused with a sentence saying so, after reading at most one byte
//! past the limit, so that a device such as `/dev/zero` or a huge file never fills memory.

use std::io::Read;
use std::path::Path;

/// Largest case file read (bytes): far beyond any hand-written case.
pub const CASE_FILE_LIMIT: u64 = 1 << 20;

/// Largest section table read (bytes): hundreds of thousands of rows.
pub const TABLE_LIMIT: u64 = 16 << 20;

/// Why a file was not read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ReadFailure {
    /// The operating system refused (the message of its error).
    Io(String),
    /// The file is larger than the limit (bytes).
    TooLarge(u64),
    /// The contents are not UTF-8 text.
    NotText,
}

impl ReadFailure {
    /// The reason as the end of a sentence after "case file X: " or "section table X: ":
    /// "the file cannot be read (…)", "the file is larger than 1 MiB, the limit for {what}".
    pub fn describe(&self, what: &str) -> String {
        match self {
            ReadFailure::Io(message) => format!("the file cannot be read ({message})"),
            ReadFailure::TooLarge(limit) => format!(
                "the file is larger than {}, the limit for {what}",
                human_size(*limit)
            ),
            ReadFailure::NotText => "the file is not UTF-8 text".to_string(),
        }
    }
}

/// `limit` bytes as MiB (the limits are whole MiB).
fn human_size(limit: u64) -> String {
    format!("{} MiB", limit >> 20)
}

/// The text of `path`, read up to `limit` bytes.
pub fn read_text(path: &Path, limit: u64) -> Result<String, ReadFailure> {
    if path.is_dir() {
        return Err(ReadFailure::Io("it is a directory".into()));
    }
    let file = std::fs::File::open(path).map_err(|e| ReadFailure::Io(e.to_string()))?;
    let mut bytes = Vec::new();
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| ReadFailure::Io(e.to_string()))?;
    if bytes.len() as u64 > limit {
        return Err(ReadFailure::TooLarge(limit));
    }
    String::from_utf8(bytes).map_err(|_| ReadFailure::NotText)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_device_without_end_is_refused_at_the_limit() {
        let zero = Path::new("/dev/zero");
        if zero.exists() {
            assert_eq!(read_text(zero, 4096), Err(ReadFailure::TooLarge(4096)));
        }
    }

    #[test]
    fn a_file_within_the_limit_is_read_and_one_beyond_is_refused() {
        let dir = std::env::temp_dir().join(format!("gallop-bounded-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("f.txt");
        std::fs::write(&path, "x".repeat(100)).unwrap();
        assert_eq!(read_text(&path, 100).unwrap().len(), 100);
        assert_eq!(read_text(&path, 99), Err(ReadFailure::TooLarge(99)));
        std::fs::write(&path, [0xff, 0xfe]).unwrap();
        assert_eq!(read_text(&path, 100), Err(ReadFailure::NotText));
        assert!(matches!(read_text(&dir, 100), Err(ReadFailure::Io(_))));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
