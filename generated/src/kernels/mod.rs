//! placeholder until regen runs
use crate::kernel::KernelEntry;
/// The catalogue.
pub const CATALOGUE: &[KernelEntry] = &[];
