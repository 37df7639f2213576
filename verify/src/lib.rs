//! `gallop-verify`: the independent verification harness of `gallop` (DESIGN.md): a quadrature
//! reference assembler whose twist comes from a numerical boundary-value solve, sharing
//! *inputs* (`KernelInputs`) with the generated kernels and never formulas.
pub mod complete;
