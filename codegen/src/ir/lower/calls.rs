//! Built-in functions of formulas: `int` over the span, `d` in the coordinate, `sin`, `cos`
//! and `exp` of affine arguments, `expm1` and `sqrt` of constants.

use super::{EntryCtx, Lowerer, Scope};
use crate::error::Diagnostic;
use crate::ir::FUNCTIONS;
use crate::parse::Expr;
use crate::symbolic::{Atom, Func, Poly, Quasi, TermKey, integrate_span};
use proc_macro2::{Ident, Span};

impl Lowerer<'_> {
    /// A call of a built-in function of [`FUNCTIONS`].
    pub(super) fn call(
        &mut self,
        id: &Ident,
        args: &[Expr],
        scope: &Scope,
        ctx: Option<&EntryCtx>,
    ) -> Result<Quasi, Diagnostic> {
        let name = id.to_string();
        let [arg] = args else {
            return Err(Diagnostic::at(
                id.span(),
                format!("`{name}` takes exactly one argument"),
            ));
        };
        let v = self.eval(arg, scope, ctx)?;
        match name.as_str() {
            "int" => {
                if ctx.is_none() {
                    return Err(Diagnostic::at(id.span(), "`int` is for matrix entries"));
                }
                let p = integrate_span(&mut self.atoms, &self.h, &v)
                    .map_err(|e| Diagnostic::at(id.span(), e.to_string()))?;
                if p.is_zero() {
                    return Ok(Quasi::zero());
                }
                Ok(Quasi::constant(Poly::atom(
                    self.atoms.intern(Atom::Let("int".into(), p)),
                )))
            }
            "d" => Ok(v.derivative(&mut self.atoms)),
            "sin" | "cos" | "exp" => self.transcendental(&name, &v, id.span()),
            "expm1" | "sqrt" => {
                let c = v.as_constant().ok_or_else(|| {
                    Diagnostic::at(
                        arg.span(),
                        format!("`{name}` of a function of the coordinate is not supported"),
                    )
                })?;
                let f = if name == "sqrt" {
                    Func::Sqrt
                } else {
                    Func::Expm1
                };
                Ok(Quasi::constant(self.atoms.func(f, &c)))
            }
            _ => Err(Diagnostic::at(
                id.span(),
                format!(
                    "unknown function `{name}`: expected one of {}",
                    FUNCTIONS.join(", ")
                ),
            )),
        }
    }

    /// `sin`, `cos`, `exp` of a constant or of an affine function `A x + B` of the coordinate.
    fn transcendental(&mut self, name: &str, v: &Quasi, span: Span) -> Result<Quasi, Diagnostic> {
        let (a, b) = v.as_affine().ok_or_else(|| {
            Diagnostic::at(
                span,
                format!("`{name}` needs an argument linear in the coordinate"),
            )
        })?;
        if name == "exp" {
            let (exp, factor) =
                crate::symbolic::quasi::anchored_exp(&mut self.atoms, &self.h, &a, &b)
                    .map_err(|e| Diagnostic::at(span, e.to_string()))?;
            let key = TermKey {
                exp,
                ..TermKey::one()
            };
            return Ok(Quasi::zero().plus_term(key, factor));
        }
        // cos(A x + B) = cos(A x) cos B − sin(A x) sin B; sin(A x + B) = sin(A x) cos B + cos(A x) sin B
        let (cb, sb) = self.atoms.cos_sin(&b);
        let (c_coef, s_coef) = if name == "cos" {
            (cb, sb.neg())
        } else {
            (sb, cb)
        };
        let mut out = Quasi::zero();
        for (cos, coef) in [(true, c_coef), (false, s_coef)] {
            if let Some((trig, sign)) = crate::symbolic::quasi::canonical_trig(cos, &a) {
                let key = TermKey {
                    trig,
                    ..TermKey::one()
                };
                out = out.plus_term(key, coef.scale(sign.into()));
            }
        }
        Ok(out)
    }
}
