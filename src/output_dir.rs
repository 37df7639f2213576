//! All-or-nothing output folders (docs/cli.md: no partial output is left behind).
//!
//! Files are collected in memory, written to a fresh temporary folder (inside the target where
//! it exists, else beside it: on the file system the files end on) and only then moved into
//! place; any failure removes the temporary folder.

use anyhow::{Context, Result, bail};
use std::fs;
use std::path::{Path, PathBuf};

/// The files of one output folder, written only by [`OutputDir::commit`].
#[derive(Debug, Default)]
pub struct OutputDir {
    files: Vec<(String, Vec<u8>)>,
    /// Which file names of the folder this command owns: one it owns but does not write this
    /// time is left from an earlier run, and removed.
    owns: Option<fn(&str) -> bool>,
}

impl OutputDir {
    /// An empty set of files.
    pub fn new() -> Self {
        Self::default()
    }

    /// Declares the file names this command owns in the folder (see [`OutputDir::commit`]).
    pub fn owning(mut self, owns: fn(&str) -> bool) -> Self {
        self.owns = Some(owns);
        self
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

    /// Writes every file into `dir` (created if missing; same-named files replaced), or nothing;
    /// then removes the files of `dir` that the command owns ([`OutputDir::owning`]) and did
    /// not write this time, the leftovers of an earlier run. Other files are left alone.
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
        // The files are prepared on the file system they end on: inside `dir` where it exists
        // (it may be a mount point of its own), else beside it, where it is created.
        let staging = if dir.is_dir() {
            dir.join(format!(".gallop-{}", std::process::id()))
        } else {
            parent.join(format!(".{name}.gallop-{}", std::process::id()))
        };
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
        self.remove_leftovers(dir)
    }

    /// Removes the owned files of `dir` that were not written this time.
    fn remove_leftovers(&self, dir: &Path) -> Result<()> {
        let Some(owns) = self.owns else {
            return Ok(());
        };
        let entries = fs::read_dir(dir)
            .with_context(|| format!("output folder {} cannot be read", dir.display()))?;
        for entry in entries.flatten() {
            let name = entry.file_name().to_string_lossy().into_owned();
            let written = self.files.iter().any(|(n, _)| *n == name);
            if !written && owns(&name) && entry.path().is_file() {
                fs::remove_file(entry.path()).with_context(|| {
                    format!(
                        "{} in the output folder cannot be removed",
                        entry.path().display()
                    )
                })?;
            }
        }
        Ok(())
    }
}
