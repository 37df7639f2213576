//! A progress bar on stderr for sweeps that take more than a moment, shown only when stderr is
//! a terminal (docs/cli.md keeps stdout for the result).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::time::Duration;

/// A progress bar over `len` steps, hidden unless stderr is a terminal; it appears only after
/// a moment, so quick runs print nothing.
pub fn bar(len: u64, what: &str) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr_with_hz(4));
    if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} ({eta})") {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(what.to_string());
    bar.enable_steady_tick(Duration::from_millis(250));
    bar
}

/// The label of an analysis's progress bar.
pub fn label(circulatory: gallop_model::stability::Circulatory) -> &'static str {
    match circulatory {
        gallop_model::stability::Circulatory::Kept => "sweep (with H)",
        gallop_model::stability::Circulatory::Neglected => "sweep (H neglected)",
    }
}
