//! All-or-nothing output folders (docs/cli.md: no partial output is left behind).
//!
//! Files are collected in memory, written to a fresh temporary folder beside the target and
//! only then moved into place; any failure removes the temporary folder.

use anyhow::{Context, Result, bail};
use std::fs;
use std::path::{Path, PathBuf};

/// The files of one output folder, written only by [`OutputDir::commit`].
#[derive(Debug, Default)]
pub struct OutputDir {
    files: Vec<(String, Vec<u8>)>,
}

impl OutputDir {
    /// An empty set of files.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a file `name` (a plain file name) with `contents`.
    pub fn add(&mut self, name: &str, contents: impl Into<Vec<u8>>) {
        self.files.push((name.to_string(), contents.into()));
    }

    /// Names of the files added so far.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.files.iter().map(|(n, _)| n.as_str())
    }

    /// Names and contents of the files added so far.
    pub fn contents(&self) -> impl Iterator<Item = (&str, &[u8])> {
        self.files.iter().map(|(n, c)| (n.as_str(), c.as_slice()))
    }

    /// Writes every file into `dir` (created if missing; same-named files replaced), or nothing.
    pub fn commit(self, dir: &Path) -> Result<()> {
        if dir.exists() && !dir.is_dir() {
            bail!("output folder {} exists and is not a folder", dir.display());
        }
        let parent = match dir.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let name = dir
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "out".into());
        let staging = parent.join(format!(".{name}.gallop-{}", std::process::id()));
        let result = self.write_staged(&staging, dir);
        if staging.exists() {
            let _ = fs::remove_dir_all(&staging);
        }
        result
    }

    fn write_staged(self, staging: &Path, dir: &Path) -> Result<()> {
        fs::create_dir_all(staging)
            .with_context(|| format!("output folder {} cannot be written", dir.display()))?;
        for (name, contents) in &self.files {
            fs::write(staging.join(name), contents)
                .with_context(|| format!("output folder {} cannot be written", dir.display()))?;
        }
        if !dir.exists() {
            fs::rename(staging, dir)
                .with_context(|| format!("output folder {} cannot be written", dir.display()))?;
            return Ok(());
        }
        for (name, _) in &self.files {
            fs::rename(staging.join(name), dir.join(name))
                .with_context(|| format!("output folder {} cannot be written", dir.display()))?;
        }
        Ok(())
    }
}
