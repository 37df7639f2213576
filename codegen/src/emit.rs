//! The `cse` and `emit` stages: the atoms a kernel's entries reach are bound once each, in
//! dependency order (each distinct transcendental evaluated once per call, each shared
//! integral and entry bound once), and the kernel becomes Rust tokens with `quote`, literals
//! through `Literal::f64_unsuffixed` (shortest round-trip). No loops over modes, no heap, no
//! quadrature: one straight-line function per trial set (docs/model.md §6).

use crate::ir::{LoweredKernel, MATRICES, rational_to_f64};
use crate::symbolic::{Atom, AtomId, Atoms, Func, Monomial, Poly, Rational, Support};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};
use std::collections::{BTreeMap, BTreeSet, HashMap};

/// How the emitted code names the `gallop-kernels` crate: `crate` inside it (regen),
/// `::gallop_kernels` elsewhere (the proc macro).
#[derive(Debug, Clone)]
pub struct EmitOptions {
    /// Path of the crate holding `KernelInputs`, `KernelMatrices` and `support`.
    pub crate_path: TokenStream,
}

impl EmitOptions {
    /// For kernels inside `gallop-kernels` (the catalogue).
    pub fn inside_kernels_crate() -> EmitOptions {
        EmitOptions {
            crate_path: quote!(crate),
        }
    }

    /// For kernels compiled into another crate.
    pub fn external() -> EmitOptions {
        EmitOptions {
            crate_path: quote!(::gallop_kernels),
        }
    }
}

/// Counts of a generated kernel, for `regen --stats`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct KernelCounts {
    /// Distinct libm calls per kernel call (`sin`, `cos`, `exp`, `exp_m1`, and one per
    /// `exp_pair`; each unreduced special function counted once; `sqrt` and `1/x` not).
    pub transcendental_calls: usize,
    /// The libm calls the same kernel makes without the `reduce` stage (one call per
    /// distinct special function, as a one-call-per-atom generator emits it), at least.
    pub before_reduction: LibmCalls,
    /// Bound subexpressions (integrals, entries).
    pub bindings: usize,
    /// Structurally nonzero entries over the four matrices.
    pub nonzero_entries: usize,
}

/// libm calls of one kernel call, by function.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct LibmCalls {
    /// `sin` calls.
    pub sin: usize,
    /// `cos` calls.
    pub cos: usize,
    /// `exp` calls.
    pub exp: usize,
    /// `exp_m1` calls.
    pub exp_m1: usize,
}

impl LibmCalls {
    /// All calls.
    pub fn total(&self) -> usize {
        self.sin + self.cos + self.exp + self.exp_m1
    }
}

/// The libm calls a kernel makes per call, at least: each `sin`, `cos`, `exp`, `exp_m1`
/// atom once, an `exp_pair` as one `exp`; of the unreduced special functions, `sinc` and
/// `(1 − cos x)/x` one `sin`, a real `E_p` one `exp`, a complex `E_p` (or higher trig
/// moment) the `exp`, `cos`, `sin` of its `e^y` (the support functions called more).
pub fn libm_calls(kernel: &LoweredKernel) -> LibmCalls {
    let mut c = LibmCalls::default();
    for a in reachable_atoms(kernel) {
        match kernel.atoms.get(a) {
            Atom::Func(Func::Sin, _) | Atom::CosMoment(0, _) | Atom::SinMoment(0, _) => c.sin += 1,
            Atom::Func(Func::Cos, _) => c.cos += 1,
            Atom::Func(Func::Exp, _) | Atom::Call(Support::ExpPair, _) | Atom::EpReal(..) => {
                c.exp += 1
            }
            Atom::Func(Func::Expm1, _) => c.exp_m1 += 1,
            Atom::EpComplex(..) | Atom::CosMoment(..) | Atom::SinMoment(..) => {
                c.exp += 1;
                c.cos += 1;
                c.sin += 1;
            }
            _ => {}
        }
    }
    c
}

/// The atoms reachable from the kernel's entries, in creation (= dependency) order (the
/// `cse` stage: everything else is dropped).
pub fn reachable_atoms(kernel: &LoweredKernel) -> Vec<AtomId> {
    let mut seen = BTreeSet::new();
    let mut stack: Vec<AtomId> = kernel
        .entries
        .iter()
        .chain(kernel.tangents.iter().flatten())
        .flatten()
        .flatten()
        .flatten()
        .copied()
        .collect();
    while let Some(a) = stack.pop() {
        if !seen.insert(a) {
            continue;
        }
        stack.extend(dependencies(&kernel.atoms, a));
    }
    seen.into_iter().collect()
}

fn dependencies(atoms: &Atoms, a: AtomId) -> Vec<AtomId> {
    match atoms.get(a) {
        Atom::Param { .. } | Atom::Pi => vec![],
        Atom::Func(_, p)
        | Atom::CosMoment(_, p)
        | Atom::SinMoment(_, p)
        | Atom::EpReal(_, p)
        | Atom::Let(_, p) => p.atoms().collect(),
        Atom::EpComplex(_, r, i) => r.atoms().chain(i.atoms()).collect(),
        Atom::Call(_, args) => args.iter().flat_map(|p| p.atoms()).collect(),
        Atom::Part(of, _) => vec![*of],
    }
}

/// Counts for `--stats` of a (reduced) kernel; `before_reduction` is the caller's (see
/// [`crate::generate_kernel`]).
pub fn counts(kernel: &LoweredKernel, before_reduction: LibmCalls) -> KernelCounts {
    let bindings = reachable_atoms(kernel)
        .into_iter()
        .filter(|&a| matches!(kernel.atoms.get(a), Atom::Let(..)))
        .count();
    let nonzero_entries = kernel
        .entries
        .iter()
        .flatten()
        .flatten()
        .filter(|e| e.is_some())
        .count();
    KernelCounts {
        transcendental_calls: libm_calls(kernel).total(),
        before_reduction,
        bindings,
        nonzero_entries,
    }
}

/// The kernel function `name(inputs) -> KernelMatrices<N>` and its type-erased twin
/// `name_row_major(inputs, m, c, k, h)`.
pub fn emit_kernel(kernel: &LoweredKernel, opts: &EmitOptions) -> TokenStream {
    let krate = &opts.crate_path;
    let n = kernel.spec.dim();
    let name = format_ident!("{}", kernel.spec.name);
    let erased = format_ident!("{}_row_major", kernel.spec.name);
    let names = Names::of(kernel);
    let lets = bindings(kernel, &names, krate, Sums::AsWritten);
    let sets = setters(&kernel.entries, &names, &format_ident!("out"));
    let into = format_ident!("{}_into", kernel.spec.name);
    let n_lit = Literal::usize_unsuffixed(n);
    let doc_into = format!(
        " The nonzero entries of `M, C, K, H` (docs/model.md §6) for the trial set {} (rows and columns in that order, positive convention), written into `out`, whose other entries must be zero.",
        kernel.spec.trial_set()
    );
    let doc = format!(
        " The Galerkin matrices `M, C, K, H` of docs/model.md §6 for the trial set {} (rows and columns in that order), in the positive convention.",
        kernel.spec.trial_set()
    );
    let doc_erased = format!(
        " [`{}`] written row-major into slices of at least {} entries each (a type-erased catalogue entry point; panics on shorter slices).",
        kernel.spec.name,
        n * n
    );
    quote! {
        #[doc = #doc_into]
        #[allow(non_snake_case, unused_variables, clippy::all)]
        #[inline]
        pub fn #into(inputs: &#krate::KernelInputs, out: &mut impl #krate::EntrySink) {
            #(#lets)*
            #(#sets)*
        }

        #[doc = #doc]
        pub fn #name(inputs: &#krate::KernelInputs) -> #krate::KernelMatrices<#n_lit> {
            let mut out = #krate::KernelMatrices::<#n_lit>::zeros();
            #into(inputs, &mut out);
            out
        }

        #[doc = #doc_erased]
        pub fn #erased(inputs: &#krate::KernelInputs, m: &mut [f64], c: &mut [f64], k: &mut [f64], h: &mut [f64]) {
            #into(inputs, &mut #krate::RowMajorSink::new(#n_lit, m, c, k, h));
        }
    }
}

/// The derivative entry points of a kernel with tangents ([`crate::differentiate`]):
/// `name_tangent(inputs, tangent) -> (KernelMatrices<N>, KernelMatrices<N>)` (the matrices and
/// their derivatives along `tangent`), `name_tangent_into` writing both into sinks, and
/// `name_tangent_row_major` into eight row-major slices.
pub fn emit_tangent_kernel(kernel: &LoweredKernel, opts: &EmitOptions) -> TokenStream {
    let krate = &opts.crate_path;
    let n = kernel.spec.dim();
    let base = &kernel.spec.name;
    let name = format_ident!("{base}_tangent");
    let into = format_ident!("{base}_tangent_into");
    let erased = format_ident!("{base}_tangent_row_major");
    let names = Names::of(kernel);
    let lets = bindings(kernel, &names, krate, Sums::Factored);
    let sets = setters(&kernel.entries, &names, &format_ident!("out"));
    let empty: crate::ir::MatrixEntries = Default::default();
    let tangent_sets = setters(
        kernel.tangents.as_ref().unwrap_or(&empty),
        &names,
        &format_ident!("d_out"),
    );
    let n_lit = Literal::usize_unsuffixed(n);
    let set = kernel.spec.trial_set();
    let doc_into = format!(
        " The nonzero entries of `M, C, K, H` for the trial set {set} into `out`, and of their directional derivatives along `tangent` (a tangent of every input, the Irvine roots among them) into `d_out`, whose other entries must be zero: exact derivatives of the closed forms of [`{base}`]."
    );
    let doc = format!(
        " The matrices of [`{base}`] and their directional derivatives along `tangent` (`d/dt` of each entry at `inputs + t tangent`, `t = 0`), exact."
    );
    let doc_erased = format!(
        " [`{base}_tangent`] written row-major into slices of at least {} entries each: the matrices into `m, c, k, h`, their derivatives into `dm, dc, dk, dh` (panics on shorter slices).",
        n * n
    );
    quote! {
        #[doc = #doc_into]
        #[allow(non_snake_case, unused_variables, clippy::all)]
        #[inline]
        pub fn #into(
            inputs: &#krate::KernelInputs,
            tangent: &#krate::KernelInputs,
            out: &mut impl #krate::EntrySink,
            d_out: &mut impl #krate::EntrySink,
        ) {
            #(#lets)*
            #(#sets)*
            #(#tangent_sets)*
        }

        #[doc = #doc]
        pub fn #name(
            inputs: &#krate::KernelInputs,
            tangent: &#krate::KernelInputs,
        ) -> (#krate::KernelMatrices<#n_lit>, #krate::KernelMatrices<#n_lit>) {
            let mut out = #krate::KernelMatrices::<#n_lit>::zeros();
            let mut d_out = #krate::KernelMatrices::<#n_lit>::zeros();
            #into(inputs, tangent, &mut out, &mut d_out);
            (out, d_out)
        }

        #[doc = #doc_erased]
        #[allow(clippy::too_many_arguments)]
        pub fn #erased(
            inputs: &#krate::KernelInputs,
            tangent: &#krate::KernelInputs,
            m: &mut [f64],
            c: &mut [f64],
            k: &mut [f64],
            h: &mut [f64],
            dm: &mut [f64],
            dc: &mut [f64],
            dk: &mut [f64],
            dh: &mut [f64],
        ) {
            #into(
                inputs,
                tangent,
                &mut #krate::RowMajorSink::new(#n_lit, m, c, k, h),
                &mut #krate::RowMajorSink::new(#n_lit, dm, dc, dk, dh),
            );
        }
    }
}

/// How the sums of the bindings are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Sums {
    /// Term by term, as the polynomial is (the kernels).
    AsWritten,
    /// With common factors taken out ([`factored_tokens`]; the derivative kernels, whose
    /// differentiated monomials share most of their factors).
    Factored,
}

/// `let` statements binding every reachable atom once, in dependency order, each followed by
/// its reciprocal where one is used.
fn bindings(
    kernel: &LoweredKernel,
    names: &Names,
    krate: &TokenStream,
    sums: Sums,
) -> Vec<TokenStream> {
    let mut lets = Vec::new();
    for a in reachable_atoms(kernel) {
        if let Some(value) = atom_value(&kernel.atoms, a, names, krate, sums) {
            let id = &names.bindings[&a];
            lets.push(quote! { let #id = #value; });
        }
        if let Some(recip) = names.reciprocals.get(&a) {
            let r = atom_ref(&kernel.atoms, a, names);
            lets.push(quote! { let #recip = 1.0 / #r; });
        }
    }
    lets
}

/// `sink.m(r, c, value);` for every nonzero entry of `entries`.
fn setters(entries: &crate::ir::MatrixEntries, names: &Names, sink: &Ident) -> Vec<TokenStream> {
    let mut sets = Vec::new();
    for (mi, matrix) in MATRICES.iter().enumerate() {
        let setter = format_ident!("{}", matrix.to_lowercase());
        for (r, row) in entries[mi].iter().enumerate() {
            for (c, entry) in row.iter().enumerate() {
                if let Some(a) = entry {
                    let id = &names.bindings[a];
                    let (r, c) = (Literal::usize_unsuffixed(r), Literal::usize_unsuffixed(c));
                    sets.push(quote! { #sink.#setter(#r, #c, #id); });
                }
            }
        }
    }
    sets
}

/// The identifiers of a kernel's bindings and of the reciprocals it multiplies by.
struct Names {
    /// Every bound atom (see [`binding_names`]).
    bindings: HashMap<AtomId, Ident>,
    /// `1/a`, bound once after `a`, for every atom `a` some binding divides by: the kernel
    /// then multiplies (`x * l_inv_41`) instead of dividing at each use (a division costs
    /// several multiplications; the product differs from the quotient by at most one
    /// rounding).
    reciprocals: HashMap<AtomId, Ident>,
}

impl Names {
    fn of(kernel: &LoweredKernel) -> Names {
        let bindings = binding_names(kernel);
        let order = reachable_atoms(kernel);
        // Numbers above every binding's, so no reciprocal name meets another name.
        let mut counter = order.len();
        let mut reciprocals = HashMap::new();
        for a in divided_atoms(&kernel.atoms, &order) {
            counter += 1;
            let base = match kernel.atoms.get(a) {
                Atom::Part(of, imag) => {
                    let (first, second) = kernel.atoms.part_fields(*of);
                    format!("{}_{}", bindings[of], if *imag { second } else { first })
                }
                _ => bindings[&a].to_string(),
            };
            reciprocals.insert(a, format_ident!("{}_inv_{}", base, counter));
        }
        Names {
            bindings,
            reciprocals,
        }
    }
}

/// The atoms some reachable binding raises to a negative power, in `order`.
fn divided_atoms(atoms: &Atoms, order: &[AtomId]) -> Vec<AtomId> {
    let mut divided = BTreeSet::new();
    for &a in order {
        let polys: Vec<&Poly> = match atoms.get(a) {
            Atom::Param { .. } | Atom::Pi | Atom::Part(..) => vec![],
            Atom::Func(_, p)
            | Atom::CosMoment(_, p)
            | Atom::SinMoment(_, p)
            | Atom::EpReal(_, p)
            | Atom::Let(_, p) => vec![p],
            Atom::EpComplex(_, r, i) => vec![r, i],
            Atom::Call(_, args) => args.iter().collect(),
        };
        for p in polys {
            for m in p.0.keys() {
                divided.extend(m.0.iter().filter(|&&(_, e)| e < 0).map(|&(b, _)| b));
            }
        }
    }
    order
        .iter()
        .copied()
        .filter(|a| divided.contains(a))
        .collect()
}

/// Names of the bindings: parameters by their description name, entries `m_0_1` by their
/// first position, everything else `<kind>_<n>`.
fn binding_names(kernel: &LoweredKernel) -> HashMap<AtomId, Ident> {
    let mut names = HashMap::new();
    let tangents = kernel.tangents.iter().map(|t| (t, "d"));
    for (entries, prefix) in std::iter::once((&kernel.entries, "")).chain(tangents) {
        for (mi, matrix) in MATRICES.iter().enumerate() {
            for (r, row) in entries[mi].iter().enumerate() {
                for (c, entry) in row.iter().enumerate() {
                    if let Some(a) = entry {
                        names.entry(*a).or_insert_with(|| {
                            format_ident!("{prefix}{}_{}_{}", matrix.to_lowercase(), r, c)
                        });
                    }
                }
            }
        }
    }
    // Parameters keep their description names; claim them first so no binding shadows one.
    for a in reachable_atoms(kernel) {
        if let Atom::Param { name, .. } = kernel.atoms.get(a) {
            names.insert(a, Ident::new(name, Span::call_site()));
        }
    }
    let mut counter = 0usize;
    for a in reachable_atoms(kernel) {
        if names.contains_key(&a) {
            continue;
        }
        let kind = match kernel.atoms.get(a) {
            Atom::Param { name, .. } => {
                names.insert(a, Ident::new(name, Span::call_site()));
                continue;
            }
            Atom::Pi => {
                names.insert(a, format_ident!("pi"));
                continue;
            }
            Atom::Func(f, _) => match f {
                Func::Sqrt => "sqrt",
                Func::Exp => "exp",
                Func::Expm1 => "expm1",
                Func::Cos => "cos",
                Func::Sin => "sin",
                Func::Inv => "inv",
            },
            Atom::CosMoment(0, _) => "sinc",
            Atom::CosMoment(..) => "cosm",
            Atom::SinMoment(..) => "sinm",
            Atom::EpReal(..) | Atom::EpComplex(..) => "ep",
            Atom::Call(f, _) => match f {
                Support::ExpPair => "exp",
                Support::SincFrom => "sinc",
                Support::OneMinusCosFrom => "omc",
                Support::EpRealFrom(_) | Support::EpFrom(_) | Support::Ep1ImagFrom => "ep",
            },
            Atom::Part(..) => continue,
            Atom::Let(kind, _) if kind != "int" && kind != "entry" => {
                let taken = |n: &str| names.values().any(|v: &Ident| v == n);
                let name = if taken(kind) {
                    counter += 1;
                    format!("{kind}_{counter}")
                } else {
                    kind.clone()
                };
                names.insert(a, Ident::new(&name, Span::call_site()));
                continue;
            }
            Atom::Let(kind, _) => kind.as_str(),
        };
        counter += 1;
        names.insert(a, format_ident!("{}_{}", kind, counter));
    }
    names
}

/// The right-hand side binding atom `a`, or `None` for atoms used inline (`Part`).
fn atom_value(
    atoms: &Atoms,
    a: AtomId,
    names: &Names,
    krate: &TokenStream,
    sums: Sums,
) -> Option<TokenStream> {
    let poly = |p: &Poly| poly_tokens(atoms, p, names);
    Some(match atoms.get(a) {
        Atom::Param { source, .. } => source.parse().unwrap_or_else(|_| quote!(f64::NAN)),
        Atom::Pi => quote!(::core::f64::consts::PI),
        Atom::Func(f, arg) => {
            let x = poly(arg);
            match f {
                Func::Sqrt => quote!((#x).sqrt()),
                Func::Exp => quote!((#x).exp()),
                Func::Expm1 => quote!((#x).exp_m1()),
                Func::Cos => quote!((#x).cos()),
                Func::Sin => quote!((#x).sin()),
                Func::Inv => quote!(1.0 / (#x)),
            }
        }
        Atom::CosMoment(0, y) => {
            let y = poly(y);
            quote!(#krate::support::sinc(#y))
        }
        Atom::CosMoment(p, y) => {
            let (p, y) = (Literal::u32_unsuffixed(*p), poly(y));
            quote!(#krate::support::cos_moment(#p, #y))
        }
        Atom::SinMoment(p, y) => {
            let (p, y) = (Literal::u32_unsuffixed(*p), poly(y));
            quote!(#krate::support::sin_moment(#p, #y))
        }
        Atom::EpReal(p, y) => {
            let (p, y) = (Literal::u32_unsuffixed(*p), poly(y));
            quote!(#krate::support::ep_real(#p, #y))
        }
        Atom::EpComplex(p, re, im) => {
            let (p, re, im) = (Literal::u32_unsuffixed(*p), poly(re), poly(im));
            quote!(#krate::support::ep(#p, #krate::support::C64::new(#re, #im)))
        }
        Atom::Call(f, args) => {
            let args: Vec<TokenStream> = args.iter().map(poly).collect();
            let (name, order) = match f {
                Support::ExpPair => ("exp_pair", None),
                Support::SincFrom => ("sinc_from", None),
                Support::OneMinusCosFrom => ("one_minus_cos_from", None),
                Support::EpRealFrom(p) => ("ep_real_from", Some(*p)),
                Support::EpFrom(p) => ("ep_from", Some(*p)),
                Support::Ep1ImagFrom => ("ep1_imag_from", None),
            };
            let name = format_ident!("{}", name);
            let order = order.map(|p| {
                let p = Literal::u32_unsuffixed(p);
                quote!(#p,)
            });
            quote!(#krate::support::#name(#order #(#args),*))
        }
        Atom::Part(..) => return None,
        Atom::Let(_, value) => match sums {
            Sums::AsWritten => poly(value),
            Sums::Factored => factored_tokens(atoms, value, names),
        },
    })
}

/// A reference to atom `a` in an expression.
fn atom_ref(atoms: &Atoms, a: AtomId, names: &Names) -> TokenStream {
    if let Atom::Part(of, imag) = atoms.get(a) {
        let id = &names.bindings[of];
        let (first, second) = atoms.part_fields(*of);
        let field = format_ident!("{}", if *imag { second } else { first });
        return quote!(#id.#field);
    }
    let id = &names.bindings[&a];
    quote!(#id)
}

/// `p` with common factors taken out, greedily (a multivariate Horner scheme): the factor
/// shared by the most terms — an atom, or the reciprocal binding of one — is written once,
/// `f * (the terms it divides) + (the others)`, recursively; ties go to the earliest atom, so
/// the text is deterministic. The value is `p`'s, up to rounding.
fn factored_tokens(atoms: &Atoms, p: &Poly, names: &Names) -> TokenStream {
    let terms: Vec<(Monomial, Rational)> = p.0.iter().map(|(m, c)| (m.clone(), *c)).collect();
    horner(atoms, terms, names)
}

fn horner(atoms: &Atoms, terms: Vec<(Monomial, Rational)>, names: &Names) -> TokenStream {
    let flat = |terms: Vec<(Monomial, Rational)>| {
        let poly = Poly(terms.into_iter().collect());
        poly_tokens(atoms, &poly, names)
    };
    if terms.len() < 2 {
        return flat(terms);
    }
    // A factor is an atom to a positive power, or to a negative one through its reciprocal.
    let mut counts: BTreeMap<(AtomId, bool), usize> = BTreeMap::new();
    for (m, _) in &terms {
        for &(a, e) in &m.0 {
            let inverse = e < 0;
            if !inverse || names.reciprocals.contains_key(&a) {
                *counts.entry((a, inverse)).or_insert(0) += 1;
            }
        }
    }
    let best = counts
        .iter()
        .filter(|(_, n)| **n >= 2)
        .max_by(|x, y| x.1.cmp(y.1).then(y.0.cmp(x.0)))
        .map(|(k, _)| *k);
    let Some((factor, inverse)) = best else {
        return flat(terms);
    };
    let step = if inverse { 1 } else { -1 };
    let (with, without): (Vec<_>, Vec<_>) = terms
        .into_iter()
        .partition(|(m, _)| m.0.iter().any(|&(a, e)| a == factor && (e < 0) == inverse));
    let inner: Vec<(Monomial, Rational)> = with
        .into_iter()
        .map(|(m, c)| {
            let reduced =
                m.0.iter()
                    .map(|&(a, e)| if a == factor { (a, e + step) } else { (a, e) })
                    .filter(|&(_, e)| e != 0)
                    .collect();
            (Monomial(reduced), c)
        })
        .collect();
    let f = if inverse {
        let recip = &names.reciprocals[&factor];
        quote!(#recip)
    } else {
        atom_ref(atoms, factor, names)
    };
    let inner = horner(atoms, inner, names);
    let head = quote!(#f * (#inner));
    if without.is_empty() {
        head
    } else {
        let rest = horner(atoms, without, names);
        quote!(#head + #rest)
    }
}

/// `Σ c Π atom^e` as a Rust expression: `c * a * b * b * d_inv_9`, negative powers through
/// the reciprocal bindings (`/ (d)` for an atom without one); powers above 2 by `powi`.
fn poly_tokens(atoms: &Atoms, p: &Poly, names: &Names) -> TokenStream {
    if p.is_zero() {
        return quote!(0.0);
    }
    let mut out = TokenStream::new();
    for (i, (m, c)) in p.0.iter().enumerate() {
        let value = rational_to_f64(c);
        let magnitude = value.abs();
        let negative = value < 0.0;
        let mut num: Vec<TokenStream> = Vec::new();
        let mut den: Vec<TokenStream> = Vec::new();
        for &(a, e) in &m.0 {
            let recip = names.reciprocals.get(&a).filter(|_| e < 0);
            let r = match recip {
                Some(recip) => quote!(#recip),
                None => atom_ref(atoms, a, names),
            };
            let factor = match e.abs() {
                1 => r,
                2 => quote!(#r * #r),
                k => {
                    let k = Literal::i32_unsuffixed(k);
                    quote!(#r.powi(#k))
                }
            };
            if e > 0 || recip.is_some() {
                num.push(factor)
            } else {
                den.push(factor)
            }
        }
        let mut term = if magnitude != 1.0 || num.is_empty() {
            let lit = Literal::f64_unsuffixed(magnitude);
            std::iter::once(quote!(#lit)).chain(num).collect::<Vec<_>>()
        } else {
            num
        };
        let mut tokens = term.remove(0);
        for f in term {
            tokens = quote!(#tokens * #f);
        }
        if !den.is_empty() {
            let mut d = den.remove(0);
            for f in den {
                d = quote!(#d * #f);
            }
            tokens = quote!(#tokens / (#d));
        }
        out = match (i, negative) {
            (0, false) => tokens,
            (0, true) => quote!(-#tokens),
            (_, false) => quote!(#out + #tokens),
            (_, true) => quote!(#out - #tokens),
        };
    }
    out
}

/// A readable listing of a lowered kernel (the `symbolic`/`cse` stages printed): every bound
/// atom in evaluation order, then the nonzero entries, for `regen --explain NAME`.
pub fn explain(kernel: &LoweredKernel) -> String {
    let names = binding_names(kernel);
    let atoms = &kernel.atoms;
    let mut out = format!(
        "kernel {} for {}\n",
        kernel.spec.name,
        kernel.spec.trial_set()
    );
    for a in reachable_atoms(kernel) {
        let Some(name) = names.get(&a) else { continue };
        let named = |b: AtomId| match atoms.get(b) {
            Atom::Part(of, imag) => names.get(of).map(|n| {
                let (first, second) = atoms.part_fields(*of);
                format!("{n}.{}", if *imag { second } else { first })
            }),
            _ => names.get(&b).map(|n| n.to_string()),
        };
        let show = |p: &Poly| atoms.show_named(p, &named);
        let value = match atoms.get(a) {
            Atom::Param { source, .. } => source.clone(),
            Atom::Pi => "pi".into(),
            Atom::Let(_, p) => show(p),
            Atom::Func(f, p) => format!("{}({})", format!("{f:?}").to_lowercase(), show(p)),
            Atom::CosMoment(0, y) => format!("sinc({})", show(y)),
            Atom::CosMoment(k, y) => format!("cos_moment({k}, {})", show(y)),
            Atom::SinMoment(k, y) => format!("sin_moment({k}, {})", show(y)),
            Atom::EpReal(k, y) => format!("E_{k}({})", show(y)),
            Atom::EpComplex(k, re, im) => format!("E_{k}({} + i ({}))", show(re), show(im)),
            Atom::Call(f, args) => {
                let args: Vec<String> = args.iter().map(show).collect();
                format!("{f:?}({})", args.join(", "))
            }
            Atom::Part(..) => continue,
        };
        out.push_str(&format!("  {name} = {value}\n"));
    }
    let trial: Vec<&str> = kernel
        .spec
        .functions
        .iter()
        .map(|f| f.name.as_str())
        .collect();
    for (mi, matrix) in MATRICES.iter().enumerate() {
        for (r, row) in kernel.entries[mi].iter().enumerate() {
            for (c, entry) in row.iter().enumerate() {
                if let Some(a) = entry {
                    out.push_str(&format!(
                        "{matrix}[{}, {}] = {}\n",
                        trial[r], trial[c], names[a]
                    ));
                }
            }
        }
    }
    out
}
