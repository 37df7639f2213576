//! `gallop-codegen`: the symbolic-to-code generator of gallop (DESIGN.md).
//!
//! Stages, each a module with a type at its boundary: [`symbolic`] (exact polynomials,
//! quasi-polynomials, closed-form integrals).

pub mod symbolic;
