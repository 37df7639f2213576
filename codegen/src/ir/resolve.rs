//! Resolution: a parsed description checked and resolved into a [`Model`], and a kernel
//! request into a [`KernelSpec`]. Every mistake is a [`Diagnostic`] at the offending token.

use super::lower::Lowerer;
use super::{FUNCTIONS, KernelSpec, MATRICES, Model, TrialRef, field_path, input_field_len};
use crate::error::Diagnostic;
use crate::parse::{Description, FunctionName, KernelRequest, Plane};
use gallop_kernels::KernelInputs;
use proc_macro2::Span;
use std::collections::HashMap;

/// Resolves a parsed description: names, fields, planes and rules are checked, and each
/// family is evaluated at its first two indices so formula mistakes surface at once.
pub fn resolve(description: Description) -> Result<Model, Diagnostic> {
    let coordinate = description
        .coordinate
        .as_ref()
        .ok_or_else(|| Diagnostic::plain("the description needs `coordinate s from 0 to l;`"))?;
    let model = Model {
        coordinate: coordinate.var.to_string(),
        span_param: coordinate.span_param.to_string(),
        description: description.clone(),
    };
    check_parameters(&model)?;
    check_families(&model)?;
    check_entries(&model)?;
    for (fi, fam) in model.description.families.iter().enumerate() {
        for index in fam.index.lo..=(fam.index.lo + 1).min(fam.index.hi) {
            let trial = TrialRef {
                family: fi,
                index,
                name: format!("{}{index}", fam.name),
                plane: fam.plane,
            };
            let mut lower = Lowerer::new(&model);
            lower.fields(&trial)?;
        }
    }
    Ok(model)
}

fn check_parameters(model: &Model) -> Result<(), Diagnostic> {
    let d = &model.description;
    let mut seen: HashMap<String, Span> = HashMap::new();
    for p in &d.parameters {
        let name = p.name.to_string();
        if seen.insert(name.clone(), p.name.span()).is_some() {
            return Err(Diagnostic::at(
                p.name.span(),
                format!("parameter `{name}` is declared twice"),
            ));
        }
        if is_reserved_binding(&name) {
            return Err(Diagnostic::at(
                p.name.span(),
                format!(
                    "parameter name `{name}` is reserved for the generated code (`inputs`, `tangent`, `out`, `d_out`, raw identifiers, names starting with `d_` and names ending in `_<digits>`)"
                ),
            ));
        }
        if name == model.coordinate || name == "pi" || FUNCTIONS.contains(&name.as_str()) {
            return Err(Diagnostic::at(
                p.name.span(),
                format!("parameter `{name}` hides the coordinate, `pi` or a built-in function"),
            ));
        }
        let field = field_path(p);
        let Some(len) = input_field_len(&field) else {
            let known: Vec<&str> = KernelInputs::FIELDS.iter().map(|f| f.path).collect();
            return Err(Diagnostic::at(
                p.field[0].span(),
                format!(
                    "parameter `{name}` reads `{field}`, which is not a KernelInputs field (known: {})",
                    known.join(", ")
                ),
            ));
        };
        if len.is_some() != p.index.is_some() {
            return Err(Diagnostic::at(
                p.field[0].span(),
                format!(
                    "parameter `{name}`: `{field}` is {}",
                    if len.is_some() {
                        "an array: index it as `b[j in 1..=8] = field[j - 1]`"
                    } else {
                        "not an array"
                    }
                ),
            ));
        }
    }
    let span = d
        .parameters
        .iter()
        .find(|p| p.name == model.span_param)
        .ok_or_else(|| {
            Diagnostic::at(
                d.coordinate
                    .as_ref()
                    .map(|c| c.span_param.span())
                    .unwrap_or_else(Span::call_site),
                format!(
                    "the span `{}` of the coordinate is not a declared parameter",
                    model.span_param
                ),
            )
        })?;
    if !span.positive || span.index.is_some() {
        return Err(Diagnostic::at(
            span.name.span(),
            "the span parameter must be a plain `positive` parameter",
        ));
    }
    Ok(())
}

/// Names the emitted code uses for its own bindings (`inputs`, `tangent`, `out`, `int_3`,
/// `m_0_1`, the tangent parameters `d_l`, …), which a parameter must not take.
fn is_reserved_binding(name: &str) -> bool {
    let numbered = name
        .rsplit_once('_')
        .is_some_and(|(_, tail)| !tail.is_empty() && tail.bytes().all(|b| b.is_ascii_digit()));
    matches!(name, "inputs" | "tangent" | "out" | "d_out")
        || numbered
        || name.starts_with("r#")
        || name.starts_with(crate::differentiate::TANGENT_PREFIX)
}

fn check_families(model: &Model) -> Result<(), Diagnostic> {
    let mut seen: HashMap<String, Span> = HashMap::new();
    for f in &model.description.families {
        let name = f.name.to_string();
        if seen.insert(name.clone(), f.name.span()).is_some() {
            return Err(Diagnostic::at(
                f.name.span(),
                format!("family `{name}` is declared twice"),
            ));
        }
        if name.ends_with(|c: char| c.is_ascii_digit()) {
            return Err(Diagnostic::at(
                f.name.span(),
                format!("family name `{name}` must not end in a digit (the index is appended)"),
            ));
        }
        if f.index.lo < 1 {
            return Err(Diagnostic::at(
                f.index.var.span(),
                format!("family `{name}`: indices start at 1"),
            ));
        }
    }
    Ok(())
}

fn check_entries(model: &Model) -> Result<(), Diagnostic> {
    let mut blocks: Vec<(String, Option<Plane>, Option<Plane>)> = Vec::new();
    for rule in &model.description.entries {
        let name = rule.matrix.to_string();
        if !MATRICES.contains(&name.as_str()) {
            return Err(Diagnostic::at(
                rule.matrix.span(),
                format!("unknown matrix `{name}`: expected one of M, C, K, H (docs/model.md §6)"),
            ));
        }
        let (row_plane, col_plane) = (rule.row.1.map(|p| p.0), rule.col.1.map(|p| p.0));
        if rule.add {
            if rule.row.0 != rule.col.0 || row_plane.is_some() || col_plane.is_some() {
                return Err(Diagnostic::at(
                    rule.matrix.span(),
                    "a `+=` rule is a diagonal rule over every function: write it `X[i, i] += …`",
                ));
            }
        } else {
            if row_plane.is_none() || col_plane.is_none() {
                return Err(Diagnostic::at(
                    rule.row.0.span(),
                    "an `=` rule names the plane of each index: `X[i in in_plane, j in out_of_plane] = …`",
                ));
            }
            if rule.row.0 == rule.col.0 {
                return Err(Diagnostic::at(
                    rule.col.0.span(),
                    "the row and column of a block need different names",
                ));
            }
            let block = (name.clone(), row_plane, col_plane);
            if blocks.contains(&block) {
                return Err(Diagnostic::at(
                    rule.matrix.span(),
                    format!("the block of `{name}` for these planes is defined twice"),
                ));
            }
            blocks.push(block);
        }
    }
    Ok(())
}

/// Resolves a kernel request: every name a known family with an index in its range, in the
/// right plane, no function twice.
pub fn resolve_request(model: &Model, request: &KernelRequest) -> Result<KernelSpec, Diagnostic> {
    if request.name.to_string().starts_with("r#") {
        return Err(Diagnostic::at(
            request.name.span(),
            "a kernel name must be a plain identifier, not a raw one",
        ));
    }
    let mut functions = Vec::new();
    for (names, plane) in [
        (&request.in_plane, Plane::InPlane),
        (&request.out_of_plane, Plane::OutOfPlane),
    ] {
        if names.is_empty() {
            return Err(Diagnostic::at(
                request.span,
                format!(
                    "kernel `{}` needs at least one {} function",
                    request.name,
                    plane_word(plane)
                ),
            ));
        }
        for n in names {
            let trial = resolve_function(model, n, plane)?;
            if functions.contains(&trial) {
                return Err(Diagnostic::at(
                    n.ident.span(),
                    format!("trial function `{}` appears twice", trial.name),
                ));
            }
            functions.push(trial);
        }
    }
    Ok(KernelSpec {
        name: request.name.to_string(),
        functions,
        in_plane_count: request.in_plane.len(),
    })
}

fn plane_word(p: Plane) -> &'static str {
    match p {
        Plane::InPlane => "in-plane",
        Plane::OutOfPlane => "out-of-plane",
    }
}

fn resolve_function(model: &Model, n: &FunctionName, plane: Plane) -> Result<TrialRef, Diagnostic> {
    let families = &model.description.families;
    let Some((fi, fam)) = families
        .iter()
        .enumerate()
        .find(|(_, f)| f.name == n.family)
    else {
        let known: Vec<String> = families
            .iter()
            .map(|f| format!("{}<{}>", f.name, f.index.var))
            .collect();
        return Err(Diagnostic::at(
            n.ident.span(),
            format!(
                "unknown trial function `{}`: the families are {}",
                n.ident,
                known.join(", ")
            ),
        ));
    };
    let Some(index) = n.index else {
        return Err(Diagnostic::at(
            n.ident.span(),
            format!(
                "trial function `{}` needs an index, e.g. `{}1`",
                n.ident, fam.name
            ),
        ));
    };
    if index < fam.index.lo || index > fam.index.hi {
        return Err(Diagnostic::at(
            n.ident.span(),
            format!(
                "trial function `{}`: index {index} is outside {}..={} of family `{}`",
                n.ident, fam.index.lo, fam.index.hi, fam.name
            ),
        ));
    }
    if fam.plane != plane {
        return Err(Diagnostic::at(
            n.ident.span(),
            format!(
                "trial function `{}` is {}, but it is listed with the {} functions",
                n.ident,
                plane_word(fam.plane),
                plane_word(plane)
            ),
        ));
    }
    Ok(TrialRef {
        family: fi,
        index,
        name: format!("{}{index}", fam.name),
        plane,
    })
}
