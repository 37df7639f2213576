//! Aeroelastic stability of the complete model (SPEC §8): placeholder.

/// Options of [`critical_speed`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalOptions;

/// The complete model's critical speed.
#[derive(Debug, Clone, PartialEq)]
pub struct CompleteCritical;

/// Not yet.
pub fn critical_speed() {}
