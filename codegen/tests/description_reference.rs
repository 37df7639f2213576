//! The description reference (the description evaluated numerically and integrated by
//! quadrature) against the compiled catalogue kernels: agreement where they must agree, and a
//! clear disagreement where the description is changed under a kernel.

use gallop_codegen::description_reference::DescriptionReference;
use gallop_codegen::ir::resolve_request;
use gallop_codegen::regen::{verify_catalogue, workspace_root};
use gallop_codegen::verify::{TOLERANCE, VerifyOptions, near_singular_points, verify_kernel};
use gallop_codegen::{STANDARD_DESCRIPTION, load_model};
use gallop_kernels::CATALOGUE;

fn request(name: &str) -> gallop_codegen::parse::KernelRequest {
    let text = STANDARD_DESCRIPTION.to_string();
    let entry = CATALOGUE
        .iter()
        .find(|k| k.name == name)
        .expect("catalogue kernel");
    let ins: Vec<String> = entry.in_plane.iter().map(|s| s.to_string()).collect();
    let outs: Vec<String> = entry.out_of_plane.iter().map(|k| format!("w{k}")).collect();
    let source = format!(
        "description {{ {text} }} kernel {name} = [{}; {}];",
        ins.join(", "),
        outs.join(", ")
    );
    let input: gallop_codegen::parse::MacroInput = syn::parse_str(&source).expect("parses");
    input.kernels.into_iter().next().expect("one kernel")
}

/// The check of catalogue kernel `name` against the reference of description `text`.
fn check_against(text: &str, name: &str, points: usize) -> gallop_codegen::verify::KernelCheck {
    let model = load_model(text).expect("description resolves");
    let spec = resolve_request(&model, &request(name)).expect("kernel resolves");
    let kernel = CATALOGUE
        .iter()
        .find(|k| k.name == name)
        .expect("catalogue kernel")
        .kernel;
    let options = VerifyOptions { points, seed: 11 };
    verify_kernel(&model, &spec, kernel, &options).expect("reference evaluates")
}

// Protects `regen --verify`: every catalogue kernel within 1e-10 of its matrices' largest
// entries at every near-singular point and at seeded box points (the full run is
// `regen --verify --points 1000`, docs/verification.md §1).
#[test]
fn every_catalogue_kernel_agrees_with_the_description_reference() {
    let points = near_singular_points().len() + 12;
    let checks = verify_catalogue(&workspace_root(), &VerifyOptions { points, seed: 2026 })
        .expect("every kernel checks");
    assert_eq!(checks.len(), CATALOGUE.len());
    for c in &checks {
        assert_eq!(c.points.len(), points);
        assert!(c.passes(), "{}: {}", c.kernel, c.describe_worst());
    }
    let worst = checks.iter().map(|c| c.worst_error()).fold(0.0, f64::max);
    println!(
        "{} kernels x {points} points: worst {worst:e}",
        checks.len()
    );
}

// Protects the check's power: a mass rule scaled by 1 + 1e-7 under the unchanged kernels
// shows in M as a disagreement of 1e-7 of its largest entry, named at its entry, and C's
// structural damping `2 xi sqrt(M K)` moves by half of it.
#[test]
fn a_changed_description_is_reported_at_its_entry() {
    let changed = STANDARD_DESCRIPTION.replace(
        "entry M[i in in_plane, j in in_plane] = m*int(phi[i]*phi[j]);",
        "entry M[i in in_plane, j in in_plane] = (1 + 1/10000000)*m*int(phi[i]*phi[j]);",
    );
    assert_ne!(
        changed, STANDARD_DESCRIPTION,
        "the rule is in the description"
    );
    let check = check_against(&changed, "sym1_anti1_w1to2", 10);
    assert!(!check.passes());
    let [m, c, k, h] = &check.worst;
    let scaled = 1e-7 / (1.0 + 1e-7);
    assert!((m.error - scaled).abs() < 1e-3 * scaled, "M: {m:?}");
    assert!(m.row < 2 && m.col < 2, "an in-plane entry: {m:?}");
    assert!(c.error > 0.1 * scaled && c.error < scaled, "C: {c:?}");
    assert!(
        k.error <= TOLERANCE && h.error <= TOLERANCE,
        "K {k:?}, H {h:?}"
    );
    assert!(check.describe_worst().starts_with("M["));
}

// Protects a wrong twist: a particular solution with `a² + 2 q²` for `a² + q²` (parity
// kept, so the generator accepts it) disagrees in H only, in an out-of-plane column.
#[test]
fn a_changed_twist_shows_in_h_only() {
    let changed = STANDARD_DESCRIPTION.replace(
        "let P = -(1 + r)*kappa*a^2/(a^2 + q^2);",
        "let P = -(1 + r)*kappa*a^2/(a^2 + 2*q^2);",
    );
    assert_ne!(changed, STANDARD_DESCRIPTION);
    let check = check_against(&changed, "sym1_anti1_w1to2", 10);
    let [m, c, k, h] = &check.worst;
    assert!(m.error <= TOLERANCE && c.error <= TOLERANCE && k.error <= TOLERANCE);
    assert!(h.error > 1e-6, "H: {h:?}");
    assert!(h.col >= 2, "an out-of-plane column: {h:?}");
}

// Protects second derivatives: the out-of-plane stiffness written `-T int(phi phi'')` (two
// nested `d`) gives the kernel's `T int(phi' phi')` to 1e-10.
#[test]
fn nested_derivatives_are_exact() {
    let changed = STANDARD_DESCRIPTION.replace(
        "entry K[i in out_of_plane, j in out_of_plane] = T*int(d(phi[i])*d(phi[j]));",
        "entry K[i in out_of_plane, j in out_of_plane] = -T*int(phi[i]*d(d(phi[j])));",
    );
    assert_ne!(changed, STANDARD_DESCRIPTION);
    let check = check_against(&changed, "sym1_w1to4", near_singular_points().len() + 10);
    assert!(check.passes(), "{}", check.describe_worst());
}

// Protects the failure of an integral: an integrand that is not finite on the span is an
// error naming the entry, never a number.
#[test]
fn a_non_finite_integrand_is_an_error_naming_the_entry() {
    let changed = STANDARD_DESCRIPTION.replace(
        "entry M[i in out_of_plane, j in out_of_plane] = m*int(phi[i]*phi[j]);",
        "entry M[i in out_of_plane, j in out_of_plane] = m*int(phi[i]*phi[j]/(phi[i]*phi[j]));",
    );
    let model = load_model(&changed).expect("resolves");
    let reference = DescriptionReference::new(&model, &request("sym1_w1")).expect("compiles");
    let err = reference
        .assemble(&near_singular_points()[0].inputs)
        .expect_err("0/0 at the supports");
    let text = err.to_string();
    assert!(
        text.starts_with("M[1, 1] of kernel `sym1_w1`: the integrand is NaN at s = "),
        "{text}"
    );
}
