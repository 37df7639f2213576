//! All-or-nothing output folders (docs/cli.md: no partial output is left behind).
//!
//! The files (and sub-folders) are collected in memory, and the whole new folder is written
//! as a temporary folder beside the target. Where no target exists, one rename puts it in
//! place. Where one does, what the command does not replace is carried over into the new
//! folder as hard links (files of the user's, and sub-folders this run does not write), the
//! owned files this run no longer writes are left out (the leftovers of an earlier run), and
//! one atomic exchange of the two folders (Linux `renameat2(RENAME_EXCHANGE)`) replaces the
//! whole result in one step; the old folder, now at the temporary path, is removed. Where the
//! exchange is not available (another system, a target that is a mount point of its own, a
//! parent folder that cannot be written), the files are prepared inside the target and moved
//! into place one by one instead. Any failure before the result is in place removes the
//! temporary folder and leaves the target as it was.

use anyhow::{Context, Result, bail};
use std::fs;
use std::path::{Path, PathBuf};

/// Prefix of the temporary folders of this module (never carried over).
const STAGING_PREFIX: &str = ".gallop-";

/// The files of one output folder, written only by [`OutputDir::commit`].
#[derive(Debug, Default)]
pub struct OutputDir {
    files: Vec<(String, Vec<u8>)>,
    folders: Vec<(String, OutputDir)>,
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

    /// Adds a sub-folder `name` (a plain file name) with its own files.
    pub fn add_folder(&mut self, name: &str, folder: OutputDir) {
        self.folders.push((name.to_string(), folder));
    }

    /// Names of the files added so far.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.files.iter().map(|(n, _)| n.as_str())
    }

    /// Names and contents of the files added so far.
    pub fn contents(&self) -> impl Iterator<Item = (&str, &[u8])> {
        self.files.iter().map(|(n, c)| (n.as_str(), c.as_slice()))
    }

    /// Writes every file and sub-folder into `dir` (created if missing; same-named files
    /// replaced), or nothing; the files of `dir` (and of its sub-folders) that the command
    /// owns ([`OutputDir::owning`]) and did not write this time are removed, every other entry
    /// is kept. See the module documentation for how the result is put in place.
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
        let beside = parent.join(format!(".{name}{STAGING_PREFIX}{}", std::process::id()));
        match self.replace_whole(&beside, dir) {
            Ok(Replaced::Yes) => Ok(()),
            Ok(Replaced::Unsupported) => self.commit_in_place(dir),
            Err(e) => Err(e),
        }
    }

    /// The whole new folder written at `staging` and swapped in for `dir` in one step;
    /// [`Replaced::Unsupported`] (nothing changed) where the file system cannot.
    fn replace_whole(&self, staging: &Path, dir: &Path) -> Result<Replaced> {
        // A symbolic link to the folder is kept: its target is edited in place.
        let is_link = fs::symlink_metadata(dir).is_ok_and(|m| m.file_type().is_symlink());
        if is_link || fs::create_dir(staging).is_err() {
            return Ok(Replaced::Unsupported);
        }
        let result = (|| {
            self.write_tree(staging, dir)?;
            if !dir.exists() {
                fs::rename(staging, dir).with_context(|| cannot_write(dir))?;
                return Ok(Replaced::Yes);
            }
            self.carry_over(dir, staging)
                .with_context(|| cannot_write(dir))?;
            Ok(if exchange(staging, dir) {
                Replaced::Yes
            } else {
                Replaced::Unsupported
            })
        })();
        // After an exchange the staging path holds the old folder; otherwise the new one,
        // never put in place.
        if staging.exists() {
            let _ = fs::remove_dir_all(staging);
        }
        result
    }

    /// Writes the files and sub-folders into the empty folder `at`.
    fn write_tree(&self, at: &Path, dir: &Path) -> Result<()> {
        for (name, contents) in &self.files {
            fs::write(at.join(name), contents).with_context(|| cannot_write(dir))?;
        }
        for (name, folder) in &self.folders {
            let sub = at.join(name);
            fs::create_dir(&sub).with_context(|| cannot_write(dir))?;
            folder.write_tree(&sub, dir)?;
        }
        Ok(())
    }

    /// Hard-links into `new` every entry of `old` this folder neither writes nor owns (the
    /// user's files, sub-folders this run does not write), recursively into the sub-folders
    /// it writes.
    fn carry_over(&self, old: &Path, new: &Path) -> std::io::Result<()> {
        for entry in fs::read_dir(old)? {
            let entry = entry?;
            let name = entry.file_name().to_string_lossy().into_owned();
            if name.starts_with(STAGING_PREFIX) || self.files.iter().any(|(n, _)| *n == name) {
                continue;
            }
            let kind = entry.file_type()?;
            if let Some((_, folder)) = self.folders.iter().find(|(n, _)| *n == name) {
                if kind.is_dir() {
                    folder.carry_over(&entry.path(), &new.join(&name))?;
                }
                continue;
            }
            if kind.is_file() && self.owns.is_some_and(|owns| owns(&name)) {
                continue;
            }
            link_tree(&entry.path(), &new.join(&name))?;
        }
        Ok(())
    }

    /// The fallback of [`Self::commit`]: the files prepared in a temporary folder inside
    /// `dir` (on the file system they end on, whatever is mounted there) and moved into place
    /// one by one, then the owned leftovers removed; sub-folders first.
    fn commit_in_place(self, dir: &Path) -> Result<()> {
        fs::create_dir_all(dir).with_context(|| cannot_write(dir))?;
        let staging = dir.join(format!("{STAGING_PREFIX}{}", std::process::id()));
        let result = self.move_staged(&staging, dir);
        if staging.exists() {
            let _ = fs::remove_dir_all(&staging);
        }
        result
    }

    fn move_staged(self, staging: &Path, dir: &Path) -> Result<()> {
        fs::create_dir_all(staging).with_context(|| cannot_write(dir))?;
        for (name, contents) in &self.files {
            fs::write(staging.join(name), contents).with_context(|| cannot_write(dir))?;
        }
        let OutputDir {
            files,
            folders,
            owns,
        } = self;
        for (name, folder) in folders {
            folder.commit_in_place(&dir.join(name))?;
        }
        for (name, _) in &files {
            fs::rename(staging.join(name), dir.join(name)).with_context(|| cannot_write(dir))?;
        }
        remove_leftovers(dir, &files, owns)
    }
}

/// Whether [`OutputDir::replace_whole`] put the result in place.
enum Replaced {
    Yes,
    Unsupported,
}

/// `output folder … cannot be written`.
fn cannot_write(dir: &Path) -> String {
    format!("output folder {} cannot be written", dir.display())
}

/// Swaps the folders `a` and `b` in one step; false where the system cannot.
#[cfg(target_os = "linux")]
fn exchange(a: &Path, b: &Path) -> bool {
    use rustix::fs::{CWD, RenameFlags, renameat_with};
    renameat_with(CWD, a, CWD, b, RenameFlags::EXCHANGE).is_ok()
}

/// Swaps the folders `a` and `b` in one step; false where the system cannot.
#[cfg(not(target_os = "linux"))]
fn exchange(_a: &Path, _b: &Path) -> bool {
    false
}

/// `to` as a tree of hard links to `from` (symbolic links recreated, a file that cannot be
/// linked copied).
fn link_tree(from: &Path, to: &Path) -> std::io::Result<()> {
    let kind = fs::symlink_metadata(from)?.file_type();
    if kind.is_dir() {
        fs::create_dir(to)?;
        for entry in fs::read_dir(from)? {
            let entry = entry?;
            link_tree(&entry.path(), &to.join(entry.file_name()))?;
        }
        return Ok(());
    }
    #[cfg(unix)]
    if kind.is_symlink() {
        return std::os::unix::fs::symlink(fs::read_link(from)?, to);
    }
    if fs::hard_link(from, to).is_err() {
        fs::copy(from, to)?;
    }
    Ok(())
}

/// Removes the owned files of `dir` that were not written this time.
fn remove_leftovers(
    dir: &Path,
    written: &[(String, Vec<u8>)],
    owns: Option<fn(&str) -> bool>,
) -> Result<()> {
    let Some(owns) = owns else {
        return Ok(());
    };
    let entries = fs::read_dir(dir)
        .with_context(|| format!("output folder {} cannot be read", dir.display()))?;
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        let was_written = written.iter().any(|(n, _)| *n == name);
        if !was_written && owns(&name) && entry.path().is_file() {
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

#[cfg(test)]
mod tests {
    use super::*;

    fn owned(name: &str) -> bool {
        name.ends_with(".csv")
    }

    fn folder(files: &[(&str, &str)]) -> OutputDir {
        let mut out = OutputDir::new().owning(owned);
        for (name, text) in files {
            out.add(name, *text);
        }
        out
    }

    fn read(path: &Path) -> String {
        fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
    }

    // Protects a fresh folder: every file and sub-folder written, nothing left beside it.
    #[test]
    fn a_new_folder_is_written_whole() {
        let root = tempfile::tempdir().expect("temp");
        let dir = root.path().join("out");
        let mut top = folder(&[("summary.txt", "s")]);
        top.add_folder("a", folder(&[("path.csv", "1")]));
        top.commit(&dir).expect("commit");
        assert_eq!(read(&dir.join("summary.txt")), "s");
        assert_eq!(read(&dir.join("a/path.csv")), "1");
        let names: Vec<_> = fs::read_dir(root.path())
            .expect("list")
            .map(|e| e.expect("entry").file_name())
            .collect();
        assert_eq!(names, ["out"], "no temporary folder is left");
    }

    // Protects the replacement of an earlier result: new files in, same-named files replaced,
    // the owned leftovers of the earlier run (at the top and in a sub-folder) gone, the user's
    // files and a sub-folder this run does not write kept with their contents, and, on Linux,
    // the whole folder swapped in one step (the folder itself is a new one).
    #[test]
    fn an_earlier_result_is_replaced_in_one_step() {
        let root = tempfile::tempdir().expect("temp");
        let dir = root.path().join("out");
        let mut before = folder(&[("sweep.csv", "old"), ("stale.csv", "old")]);
        before.add_folder("a", folder(&[("path.csv", "old"), ("gone.csv", "old")]));
        before.add_folder("b", folder(&[("path.csv", "b")]));
        before.commit(&dir).expect("first commit");
        fs::write(dir.join("notes.txt"), "mine").expect("user file");
        fs::write(dir.join("a/notes.txt"), "mine too").expect("user file");
        #[cfg(target_os = "linux")]
        let inode = {
            use std::os::unix::fs::MetadataExt;
            fs::metadata(&dir).expect("meta").ino()
        };

        let mut after = folder(&[("sweep.csv", "new")]);
        after.add_folder("a", folder(&[("path.csv", "new")]));
        after.commit(&dir).expect("second commit");

        assert_eq!(read(&dir.join("sweep.csv")), "new");
        assert_eq!(read(&dir.join("a/path.csv")), "new");
        assert!(!dir.join("stale.csv").exists());
        assert!(!dir.join("a/gone.csv").exists());
        assert_eq!(read(&dir.join("notes.txt")), "mine");
        assert_eq!(read(&dir.join("a/notes.txt")), "mine too");
        assert_eq!(read(&dir.join("b/path.csv")), "b");
        #[cfg(target_os = "linux")]
        {
            use std::os::unix::fs::MetadataExt;
            let now = fs::metadata(&dir).expect("meta").ino();
            assert_ne!(
                now, inode,
                "the folder was exchanged, not edited file by file"
            );
        }
        let left: Vec<_> = fs::read_dir(root.path())
            .expect("list")
            .map(|e| e.expect("entry").file_name())
            .collect();
        assert_eq!(left, ["out"], "the old folder is removed");
    }

    // Protects the fallback: the in-place commit gives the same folder.
    #[test]
    fn the_in_place_fallback_gives_the_same_result() {
        let root = tempfile::tempdir().expect("temp");
        let dir = root.path().join("out");
        folder(&[("sweep.csv", "old"), ("stale.csv", "old")])
            .commit(&dir)
            .expect("first commit");
        fs::write(dir.join("notes.txt"), "mine").expect("user file");
        let mut after = folder(&[("sweep.csv", "new")]);
        after.add_folder("a", folder(&[("path.csv", "new")]));
        after.commit_in_place(&dir).expect("in place");
        assert_eq!(read(&dir.join("sweep.csv")), "new");
        assert_eq!(read(&dir.join("a/path.csv")), "new");
        assert!(!dir.join("stale.csv").exists());
        assert_eq!(read(&dir.join("notes.txt")), "mine");
        assert!(
            fs::read_dir(&dir).expect("list").all(|e| !e
                .expect("entry")
                .file_name()
                .to_string_lossy()
                .starts_with('.')),
            "no temporary folder is left"
        );
    }

    // Protects nothing-written on failure: a file in the way of a sub-folder fails the commit
    // and leaves the earlier result as it was.
    #[test]
    fn a_failure_leaves_the_earlier_result() {
        let root = tempfile::tempdir().expect("temp");
        let dir = root.path().join("out");
        folder(&[("sweep.csv", "old")]).commit(&dir).expect("first");
        let mut after = folder(&[("sweep.csv", "new")]);
        after.add_folder("x/y", folder(&[("path.csv", "new")]));
        assert!(after.commit(&dir).is_err());
        assert_eq!(read(&dir.join("sweep.csv")), "old");
        let left: Vec<_> = fs::read_dir(root.path())
            .expect("list")
            .map(|e| e.expect("entry").file_name())
            .collect();
        assert_eq!(left, ["out"]);
    }
}
