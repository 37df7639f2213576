//! The `parse` stage: description text (or proc-macro tokens) → [`Description`], an AST with
//! spans. The grammar is tokenizable by the Rust lexer, so one syn
//! parser serves `codegen/description/cable.gal` and `assembler!{ … }` alike.
//!
//! ```text
//! description := item*
//! item        := "coordinate" IDENT "from" INT "to" IDENT ";"
//!              | "parameter" IDENT ("[" range "]")? "=" path ("[" expr "]")? "in" unit ("," "positive")? ";"
//!              | "family" IDENT "[" range "]" ":" IDENT "{" stmt* "}"
//!              | "entry" IDENT "[" IDENT ("in" IDENT)? "," IDENT ("in" IDENT)? "]" ("=" | "+=") expr ";"
//! range       := IDENT "in" INT "..=" INT
//! stmt        := "let" IDENT "=" expr ";" | IDENT "=" expr ";" | "parity" ("even" | "odd") ";"
//!              | "if" ("odd" | "even") "(" expr ")" "{" stmt* "}" "else" "{" stmt* "}"
//!                (decided at generation time; the branches do not open a scope, so a `let`
//!                inside one is visible after it)
//! expr        := sums, products, unary minus, "^" (integer powers), calls f(expr, …),
//!                indexing name[expr, …], numbers, names
//! ```

use crate::symbolic::Rational;
use proc_macro2::{Ident, Span, TokenStream};
use syn::parse::{Parse, ParseStream};
use syn::{Token, braced, bracketed, parenthesized};

mod kw {
    syn::custom_keyword!(coordinate);
    syn::custom_keyword!(parameter);
    syn::custom_keyword!(family);
    syn::custom_keyword!(entry);
    syn::custom_keyword!(parity);
    syn::custom_keyword!(positive);
    syn::custom_keyword!(from);
    syn::custom_keyword!(to);
    syn::custom_keyword!(even);
    syn::custom_keyword!(odd);
    syn::custom_keyword!(kernel);
    syn::custom_keyword!(description);
}

/// A parsed description (docs/model.md §5–6 as data): coordinate, parameters, families, entries.
#[derive(Debug, Clone)]
pub struct Description {
    /// `coordinate s from 0 to l;`
    pub coordinate: Option<Coordinate>,
    /// Runtime parameters, in order.
    pub parameters: Vec<ParamDecl>,
    /// Trial-function families, in order.
    pub families: Vec<Family>,
    /// Matrix entry rules, in order.
    pub entries: Vec<EntryRule>,
}

/// The integration coordinate and its span `[0, l]`.
#[derive(Debug, Clone)]
pub struct Coordinate {
    /// The coordinate's name (`s`).
    pub var: Ident,
    /// The parameter that is the span (`l`).
    pub span_param: Ident,
    /// Where the declaration is.
    pub span: Span,
}

/// `IDENT in LO..=HI`: an index variable and its range.
#[derive(Debug, Clone)]
pub struct IndexRange {
    /// The index variable (`j`, `k`).
    pub var: Ident,
    /// Smallest index.
    pub lo: i64,
    /// Largest index.
    pub hi: i64,
}

/// `parameter b[j in 1..=8] = sym_roots[j - 1] in 1, positive;`
#[derive(Debug, Clone)]
pub struct ParamDecl {
    /// The name used in formulas.
    pub name: Ident,
    /// Index range for an indexed parameter.
    pub index: Option<IndexRange>,
    /// The `KernelInputs` field path (`span`, `aero.c2th`, `sym_roots`).
    pub field: Vec<Ident>,
    /// Index expression into the field (0-based), for an indexed parameter.
    pub field_index: Option<Expr>,
    /// Unit as written (`N m ^ 2`).
    pub unit: String,
    /// Declared positive (a fact the generator may use).
    pub positive: bool,
}

/// The plane of a family.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plane {
    /// `in_plane` (`v`).
    InPlane,
    /// `out_of_plane` (`w`, with its twist).
    OutOfPlane,
}

/// `family sym[j in 1..=8]: in_plane { … }`
#[derive(Debug, Clone)]
pub struct Family {
    /// Family name (`sym`, `anti`, `w`).
    pub name: Ident,
    /// Index variable and range.
    pub index: IndexRange,
    /// Plane.
    pub plane: Plane,
    /// Where the plane is written.
    pub plane_span: Span,
    /// Body statements.
    pub body: Vec<Stmt>,
}

pub use gallop_kernels::Parity;

/// A statement of a family body.
#[derive(Debug, Clone)]
pub enum Stmt {
    /// `let name = expr;` (local).
    Let(Ident, Expr),
    /// `name = expr;` (a field such as `phi`, `theta`).
    Field(Ident, Expr),
    /// `parity even;`
    Parity(Parity, Span),
    /// `if odd(k) { … } else { … }`
    If {
        /// True for `odd(…)`, false for `even(…)`.
        odd: bool,
        /// The tested integer expression.
        test: Expr,
        /// Statements when the test holds.
        then: Vec<Stmt>,
        /// Statements otherwise.
        otherwise: Vec<Stmt>,
    },
}

/// `entry M[i in in_plane, j in out_of_plane] = expr;` or `entry C[i, i] += expr;`.
#[derive(Debug, Clone)]
pub struct EntryRule {
    /// Matrix name (`M`, `C`, `K`, `H`).
    pub matrix: Ident,
    /// Row variable and its plane (none: every function).
    pub row: (Ident, Option<(Plane, Span)>),
    /// Column variable and its plane.
    pub col: (Ident, Option<(Plane, Span)>),
    /// `+=` rather than `=`.
    pub add: bool,
    /// The entry.
    pub expr: Expr,
}

/// A binary operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `^` (integer exponent)
    Pow,
}

/// A formula.
#[derive(Debug, Clone)]
pub enum Expr {
    /// An exact number.
    Num(Rational, Span),
    /// A name.
    Name(Ident),
    /// `name[a, b]`.
    Index(Ident, Vec<Expr>),
    /// `f(a, b)`.
    Call(Ident, Vec<Expr>),
    /// `a op b`.
    Binary(BinOp, Box<Expr>, Box<Expr>, Span),
    /// `-a`.
    Neg(Box<Expr>, Span),
}

impl Expr {
    /// Where the expression starts.
    pub fn span(&self) -> Span {
        match self {
            Expr::Num(_, s) | Expr::Neg(_, s) => *s,
            Expr::Binary(_, lhs, ..) => lhs.span(),
            Expr::Name(i) | Expr::Index(i, _) | Expr::Call(i, _) => i.span(),
        }
    }
}

/// Parses description text (the `.gal` file); spans carry line and column.
pub fn parse_description_text(text: &str) -> syn::Result<Description> {
    let tokens: TokenStream = text
        .parse()
        .map_err(|e: proc_macro2::LexError| syn::Error::new(e.span(), e.to_string()))?;
    syn::parse2(tokens)
}

impl Parse for Description {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let mut d = Description {
            coordinate: None,
            parameters: Vec::new(),
            families: Vec::new(),
            entries: Vec::new(),
        };
        while !input.is_empty() {
            let look = input.lookahead1();
            if look.peek(kw::coordinate) {
                let c = parse_coordinate(input)?;
                if d.coordinate.is_some() {
                    return Err(syn::Error::new(c.span, "a second `coordinate` declaration"));
                }
                d.coordinate = Some(c);
            } else if look.peek(kw::parameter) {
                d.parameters.push(parse_param(input)?);
            } else if look.peek(kw::family) {
                d.families.push(parse_family(input)?);
            } else if look.peek(kw::entry) {
                d.entries.push(parse_entry(input)?);
            } else {
                return Err(look.error());
            }
        }
        Ok(d)
    }
}

fn parse_coordinate(input: ParseStream) -> syn::Result<Coordinate> {
    let k: kw::coordinate = input.parse()?;
    let var: Ident = input.parse()?;
    input.parse::<kw::from>()?;
    let lo: syn::LitInt = input.parse()?;
    if lo.base10_parse::<i64>()? != 0 {
        return Err(syn::Error::new(
            lo.span(),
            "the coordinate must start from 0",
        ));
    }
    input.parse::<kw::to>()?;
    let span_param: Ident = input.parse()?;
    input.parse::<Token![;]>()?;
    Ok(Coordinate {
        var,
        span_param,
        span: k.span,
    })
}

fn parse_range(input: ParseStream) -> syn::Result<IndexRange> {
    let var: Ident = input.parse()?;
    input.parse::<Token![in]>()?;
    let lo: syn::LitInt = input.parse()?;
    input.parse::<Token![..=]>()?;
    let hi: syn::LitInt = input.parse()?;
    let (lo_v, hi_v) = (lo.base10_parse::<i64>()?, hi.base10_parse::<i64>()?);
    if lo_v > hi_v {
        return Err(syn::Error::new(hi.span(), "an empty index range"));
    }
    Ok(IndexRange {
        var,
        lo: lo_v,
        hi: hi_v,
    })
}

fn parse_param(input: ParseStream) -> syn::Result<ParamDecl> {
    input.parse::<kw::parameter>()?;
    let name: Ident = input.parse()?;
    let index = if input.peek(syn::token::Bracket) {
        let inner;
        bracketed!(inner in input);
        Some(parse_range(&inner)?)
    } else {
        None
    };
    input.parse::<Token![=]>()?;
    let mut field = vec![input.parse::<Ident>()?];
    while input.peek(Token![.]) {
        input.parse::<Token![.]>()?;
        field.push(input.parse()?);
    }
    let field_index = if input.peek(syn::token::Bracket) {
        let inner;
        bracketed!(inner in input);
        Some(inner.parse::<Expr>()?)
    } else {
        None
    };
    if index.is_some() != field_index.is_some() {
        return Err(syn::Error::new(
            name.span(),
            format!(
                "parameter `{name}`: an indexed parameter needs both `[j in lo..=hi]` and a field index"
            ),
        ));
    }
    input.parse::<Token![in]>()?;
    let mut unit = Vec::new();
    while !input.peek(Token![,]) && !input.peek(Token![;]) && !input.is_empty() {
        let tt: proc_macro2::TokenTree = input.parse()?;
        unit.push(tt.to_string());
    }
    if unit.is_empty() {
        return Err(input.error(format!(
            "parameter `{name}` needs a unit after `in` (`1` if none)"
        )));
    }
    let positive = if input.peek(Token![,]) {
        input.parse::<Token![,]>()?;
        input.parse::<kw::positive>()?;
        true
    } else {
        false
    };
    input.parse::<Token![;]>()?;
    Ok(ParamDecl {
        name,
        index,
        field,
        field_index,
        unit: unit.join(" "),
        positive,
    })
}

fn parse_plane(input: ParseStream) -> syn::Result<(Plane, Span)> {
    let id: Ident = input.parse()?;
    match id.to_string().as_str() {
        "in_plane" => Ok((Plane::InPlane, id.span())),
        "out_of_plane" => Ok((Plane::OutOfPlane, id.span())),
        other => Err(syn::Error::new(
            id.span(),
            format!("unknown plane `{other}`: expected `in_plane` or `out_of_plane`"),
        )),
    }
}

fn parse_family(input: ParseStream) -> syn::Result<Family> {
    input.parse::<kw::family>()?;
    let name: Ident = input.parse()?;
    let inner;
    bracketed!(inner in input);
    let index = parse_range(&inner)?;
    input.parse::<Token![:]>()?;
    let (plane, plane_span) = parse_plane(input)?;
    let body = parse_block(input)?;
    Ok(Family {
        name,
        index,
        plane,
        plane_span,
        body,
    })
}

fn parse_block(input: ParseStream) -> syn::Result<Vec<Stmt>> {
    let inner;
    braced!(inner in input);
    let mut body = Vec::new();
    while !inner.is_empty() {
        body.push(parse_stmt(&inner)?);
    }
    Ok(body)
}

fn parse_stmt(input: ParseStream) -> syn::Result<Stmt> {
    if input.peek(Token![let]) {
        input.parse::<Token![let]>()?;
        let name: Ident = input.parse()?;
        input.parse::<Token![=]>()?;
        let e: Expr = input.parse()?;
        input.parse::<Token![;]>()?;
        return Ok(Stmt::Let(name, e));
    }
    if input.peek(kw::parity) {
        let k: kw::parity = input.parse()?;
        let look = input.lookahead1();
        let p = if look.peek(kw::even) {
            input.parse::<kw::even>()?;
            Parity::Even
        } else if look.peek(kw::odd) {
            input.parse::<kw::odd>()?;
            Parity::Odd
        } else {
            return Err(look.error());
        };
        input.parse::<Token![;]>()?;
        return Ok(Stmt::Parity(p, k.span));
    }
    if input.peek(Token![if]) {
        input.parse::<Token![if]>()?;
        let look = input.lookahead1();
        let odd = if look.peek(kw::odd) {
            input.parse::<kw::odd>()?;
            true
        } else if look.peek(kw::even) {
            input.parse::<kw::even>()?;
            false
        } else {
            return Err(look.error());
        };
        let inner;
        parenthesized!(inner in input);
        let test: Expr = inner.parse()?;
        let then = parse_block(input)?;
        input.parse::<Token![else]>()?;
        let otherwise = parse_block(input)?;
        return Ok(Stmt::If {
            odd,
            test,
            then,
            otherwise,
        });
    }
    let name: Ident = input.parse()?;
    input.parse::<Token![=]>()?;
    let e: Expr = input.parse()?;
    input.parse::<Token![;]>()?;
    Ok(Stmt::Field(name, e))
}

fn parse_entry(input: ParseStream) -> syn::Result<EntryRule> {
    input.parse::<kw::entry>()?;
    let matrix: Ident = input.parse()?;
    let inner;
    bracketed!(inner in input);
    let row = parse_entry_index(&inner)?;
    inner.parse::<Token![,]>()?;
    let col = parse_entry_index(&inner)?;
    if !inner.is_empty() {
        return Err(inner.error("an entry has exactly two indices"));
    }
    let add = if input.peek(Token![+=]) {
        input.parse::<Token![+=]>()?;
        true
    } else {
        input.parse::<Token![=]>()?;
        false
    };
    let expr: Expr = input.parse()?;
    input.parse::<Token![;]>()?;
    Ok(EntryRule {
        matrix,
        row,
        col,
        add,
        expr,
    })
}

fn parse_entry_index(input: ParseStream) -> syn::Result<(Ident, Option<(Plane, Span)>)> {
    let var: Ident = input.parse()?;
    if input.peek(Token![in]) {
        input.parse::<Token![in]>()?;
        Ok((var, Some(parse_plane(input)?)))
    } else {
        Ok((var, None))
    }
}

impl Parse for Expr {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        parse_sum(input)
    }
}

fn parse_sum(input: ParseStream) -> syn::Result<Expr> {
    let mut lhs = parse_product(input)?;
    loop {
        let op = if input.peek(Token![+]) && !input.peek(Token![+=]) {
            BinOp::Add
        } else if input.peek(Token![-]) && !input.peek(Token![-=]) {
            BinOp::Sub
        } else {
            return Ok(lhs);
        };
        let span = input.span();
        let _: proc_macro2::TokenTree = input.parse()?;
        let rhs = parse_product(input)?;
        lhs = Expr::Binary(op, Box::new(lhs), Box::new(rhs), span);
    }
}

fn parse_product(input: ParseStream) -> syn::Result<Expr> {
    let mut lhs = parse_unary(input)?;
    loop {
        let op = if input.peek(Token![*]) {
            BinOp::Mul
        } else if input.peek(Token![/]) {
            BinOp::Div
        } else {
            return Ok(lhs);
        };
        let span = input.span();
        let _: proc_macro2::TokenTree = input.parse()?;
        let rhs = parse_unary(input)?;
        lhs = Expr::Binary(op, Box::new(lhs), Box::new(rhs), span);
    }
}

fn parse_unary(input: ParseStream) -> syn::Result<Expr> {
    if input.peek(Token![-]) {
        let span = input.span();
        input.parse::<Token![-]>()?;
        let e = parse_unary(input)?;
        return Ok(Expr::Neg(Box::new(e), span));
    }
    parse_power(input)
}

fn parse_power(input: ParseStream) -> syn::Result<Expr> {
    let base = parse_primary(input)?;
    if input.peek(Token![^]) {
        let span = input.span();
        input.parse::<Token![^]>()?;
        let exp = parse_unary(input)?;
        return Ok(Expr::Binary(
            BinOp::Pow,
            Box::new(base),
            Box::new(exp),
            span,
        ));
    }
    Ok(base)
}

fn parse_primary(input: ParseStream) -> syn::Result<Expr> {
    if input.peek(syn::token::Paren) {
        let inner;
        parenthesized!(inner in input);
        let e: Expr = inner.parse()?;
        if !inner.is_empty() {
            return Err(inner.error("unexpected token in parentheses"));
        }
        return Ok(e);
    }
    if input.peek(syn::LitInt) {
        let lit: syn::LitInt = input.parse()?;
        let n = lit.base10_parse::<i128>()?;
        if n.unsigned_abs() >= 1 << 64 {
            return Err(syn::Error::new(
                lit.span(),
                "an integer above 2^64 is out of the exact range",
            ));
        }
        return Ok(Expr::Num(Rational::from_integer(n), lit.span()));
    }
    if input.peek(syn::LitFloat) {
        let lit: syn::LitFloat = input.parse()?;
        let value = decimal_to_rational(lit.base10_digits())
            .ok_or_else(|| syn::Error::new(lit.span(), "a number must be a plain decimal with at most about 19 significant digits and |exponent| ≤ 19"))?;
        return Ok(Expr::Num(value, lit.span()));
    }
    if input.peek(syn::Ident) {
        let name: Ident = input.parse()?;
        if input.peek(syn::token::Paren) {
            let inner;
            parenthesized!(inner in input);
            return Ok(Expr::Call(name, parse_args(&inner)?));
        }
        if input.peek(syn::token::Bracket) {
            let inner;
            bracketed!(inner in input);
            return Ok(Expr::Index(name, parse_args(&inner)?));
        }
        return Ok(Expr::Name(name));
    }
    Err(input.error("expected a number, a name, or `(`"))
}

fn parse_args(input: ParseStream) -> syn::Result<Vec<Expr>> {
    let list = input.parse_terminated(Expr::parse, Token![,])?;
    Ok(list.into_iter().collect())
}

/// `12.5`, `1e-3` → exact rational.
fn decimal_to_rational(digits: &str) -> Option<Rational> {
    let (mantissa, exp) = match digits.split_once(['e', 'E']) {
        Some((m, e)) => (m, e.parse::<i32>().ok()?),
        None => (digits, 0),
    };
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let n: i128 = format!("{int}{frac}").parse().ok()?;
    let shift = exp - frac.len() as i32;
    let power = 10_i128.checked_pow(shift.unsigned_abs())?;
    let value = if shift >= 0 {
        Rational::from_integer(n.checked_mul(power)?)
    } else {
        Rational::new(n, power)
    };
    // Keep literals far from the i128 range so exact products cannot overflow.
    (value.numer().unsigned_abs() < 1 << 64 && value.denom().unsigned_abs() < 1 << 64)
        .then_some(value)
}

/// A trial function named in a kernel request, `sym2` → (`sym`, 2).
#[derive(Debug, Clone)]
pub struct FunctionName {
    /// The whole name as written.
    pub ident: Ident,
    /// Family part (`sym`).
    pub family: String,
    /// Index part (`2`); `None` when the name has no digits.
    pub index: Option<i64>,
}

/// `kernel my_kernel = [sym2, anti1; w1, w3];`
#[derive(Debug, Clone)]
pub struct KernelRequest {
    /// The function name to generate.
    pub name: Ident,
    /// In-plane functions, in order.
    pub in_plane: Vec<FunctionName>,
    /// Out-of-plane functions, in order.
    pub out_of_plane: Vec<FunctionName>,
    /// Where the `[...]` is.
    pub span: Span,
}

/// The input of `assembler!{ … }`: an optional inline description and kernel requests.
#[derive(Debug, Clone)]
pub struct MacroInput {
    /// `description { … }`, when given (otherwise the standard one).
    pub description: Option<Description>,
    /// The tokens of that description as text (what a kernel's `NAME_source()` repeats).
    pub description_text: Option<String>,
    /// The kernels to generate.
    pub kernels: Vec<KernelRequest>,
}

impl Parse for MacroInput {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let mut out = MacroInput {
            description: None,
            description_text: None,
            kernels: Vec::new(),
        };
        while !input.is_empty() {
            let look = input.lookahead1();
            if look.peek(kw::description) {
                let k: kw::description = input.parse()?;
                if out.description.is_some() {
                    return Err(syn::Error::new(k.span, "a second inline description"));
                }
                let inner;
                braced!(inner in input);
                out.description_text = Some(inner.cursor().token_stream().to_string());
                out.description = Some(inner.parse()?);
            } else if look.peek(kw::kernel) {
                out.kernels.push(input.parse()?);
            } else {
                return Err(look.error());
            }
        }
        if out.kernels.is_empty() {
            return Err(
                input.error("expected at least one `kernel NAME = [in-plane; out-of-plane];`")
            );
        }
        Ok(out)
    }
}

impl Parse for KernelRequest {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        input.parse::<kw::kernel>()?;
        let name: Ident = input.parse()?;
        input.parse::<Token![=]>()?;
        let span = input.span();
        let inner;
        bracketed!(inner in input);
        let mut in_plane = Vec::new();
        while !inner.is_empty() && !inner.peek(Token![;]) {
            in_plane.push(parse_function_name(&inner)?);
            if inner.peek(Token![,]) {
                inner.parse::<Token![,]>()?;
            } else if !inner.peek(Token![;]) && !inner.is_empty() {
                return Err(inner.error("expected `,` or `;` between trial functions"));
            }
        }
        inner.parse::<Token![;]>().map_err(|e| {
            syn::Error::new(
                e.span(),
                "expected `;` between the in-plane and out-of-plane functions",
            )
        })?;
        let mut out_of_plane = Vec::new();
        while !inner.is_empty() {
            out_of_plane.push(parse_function_name(&inner)?);
            if !inner.is_empty() {
                inner.parse::<Token![,]>()?;
            }
        }
        input.parse::<Token![;]>()?;
        Ok(KernelRequest {
            name,
            in_plane,
            out_of_plane,
            span,
        })
    }
}

fn parse_function_name(input: ParseStream) -> syn::Result<FunctionName> {
    let ident: Ident = input.parse()?;
    Ok(split_function_name(ident))
}

/// Splits `sym12` into `("sym", Some(12))`.
pub fn split_function_name(ident: Ident) -> FunctionName {
    let text = ident.to_string();
    let cut = text.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    let (family, digits) = text.split_at(cut);
    FunctionName {
        family: family.to_string(),
        index: digits.parse().ok(),
        ident,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Protects exact decimals: literals become exact rationals, never rounded floats.
    #[test]
    fn decimals_are_exact_rationals() {
        assert_eq!(decimal_to_rational("0.5"), Some(Rational::new(1, 2)));
        assert_eq!(decimal_to_rational("1e-3"), Some(Rational::new(1, 1000)));
        assert_eq!(
            decimal_to_rational("2.5e2"),
            Some(Rational::from_integer(250))
        );
        assert_eq!(decimal_to_rational("1e40"), None);
    }

    // Protects the split of trial-function names into family and index.
    #[test]
    fn function_names_split_into_family_and_index() {
        let f = split_function_name(Ident::new("anti12", Span::call_site()));
        assert_eq!((f.family.as_str(), f.index), ("anti", Some(12)));
        let f = split_function_name(Ident::new("sym", Span::call_site()));
        assert_eq!((f.family.as_str(), f.index), ("sym", None));
    }
}
