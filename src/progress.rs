//! A progress bar on stderr for sweeps that take more than a moment, shown only when stderr is
//! a terminal (docs/cli.md keeps stdout for the result).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::time::Duration;

/// A progress bar over a number of steps, drawn only when stderr is a terminal and then only
/// after a moment, so quick runs print nothing. Off a terminal there is no bar at all and a
/// [`Progress::step`] costs one branch (a hidden `indicatif` bar would still lock and read the
/// clock on every step). The bar is cleared when this is dropped, on success or error alike.
pub struct Progress(Option<ProgressBar>);

impl Progress {
    /// A bar over `len` steps labelled `what`.
    pub fn new(len: u64, what: &str) -> Self {
        if !std::io::stderr().is_terminal() {
            return Progress(None);
        }
        let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr_with_hz(4));
        if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} ({eta})") {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(what.to_string());
        bar.enable_steady_tick(Duration::from_millis(250));
        Progress(Some(bar))
    }

    /// One step done.
    pub fn step(&self) {
        if let Some(bar) = &self.0 {
            bar.inc(1);
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        if let Some(bar) = self.0.take() {
            bar.finish_and_clear();
        }
    }
}

/// The label of an analysis's progress bar.
pub fn label(circulatory: gallop_model::stability::Circulatory) -> &'static str {
    match circulatory {
        gallop_model::stability::Circulatory::Kept => "sweep (with H)",
        gallop_model::stability::Circulatory::Neglected => "sweep (H neglected)",
    }
}
