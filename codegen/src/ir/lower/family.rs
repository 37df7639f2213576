//! The fields of one trial function: its family's body run at its index, each field checked
//! against the family's declared parity about mid-span.

use super::{Lowerer, Scope};
use crate::error::Diagnostic;
use crate::ir::TrialRef;
use crate::parse::{Family, Parity, Plane, Stmt};
use crate::symbolic::{Atom, Poly, Quasi};
use proc_macro2::Span;
use std::collections::HashMap;

impl Lowerer<'_> {
    /// The fields (`phi`, `theta`) of one trial function, checked against its declared parity.
    pub(in crate::ir) fn fields(
        &mut self,
        trial: &TrialRef,
    ) -> Result<HashMap<String, Quasi>, Diagnostic> {
        if let Some(f) = self.fields.get(&trial.name) {
            return Ok(f.clone());
        }
        let fam: &Family = &self.model.description.families[trial.family];
        let mut scope: Scope = vec![(
            fam.index.var.to_string(),
            Quasi::constant(Poly::int(trial.index.into())),
        )];
        let mut fields = HashMap::new();
        let mut parity = None;
        self.run(&fam.body, &trial.name, &mut scope, &mut fields, &mut parity)?;
        if !fields.contains_key("phi") {
            return Err(Diagnostic::at(
                fam.name.span(),
                format!("family `{}` defines no `phi`", fam.name),
            ));
        }
        if fam.plane == Plane::OutOfPlane && !fields.contains_key("theta") {
            return Err(Diagnostic::at(
                fam.name.span(),
                format!(
                    "out-of-plane family `{}` defines no twist `theta`",
                    fam.name
                ),
            ));
        }
        let Some((parity, parity_span)) = parity else {
            return Err(Diagnostic::at(
                fam.name.span(),
                format!(
                    "family `{}` declares no parity for {}",
                    fam.name, trial.name
                ),
            ));
        };
        for (name, f) in &fields {
            let mirrored = f.mirror();
            let holds = match parity {
                Parity::Even => mirrored == *f,
                Parity::Odd => mirrored == f.neg(),
            };
            if !holds {
                return Err(Diagnostic::at(
                    parity_span,
                    format!(
                        "{}: `{name}` is not {} about mid-span, as declared",
                        trial.name,
                        parity_word(parity)
                    ),
                ));
            }
        }
        self.fields.insert(trial.name.clone(), fields.clone());
        Ok(fields)
    }

    /// Runs a family body: each `let` binds, each field and the parity are defined once, and
    /// `if odd(…)` (or `even`) takes its branch at generation time.
    fn run(
        &mut self,
        body: &[Stmt],
        owner: &str,
        scope: &mut Scope,
        fields: &mut HashMap<String, Quasi>,
        parity: &mut Option<(Parity, Span)>,
    ) -> Result<(), Diagnostic> {
        for stmt in body {
            match stmt {
                Stmt::Let(name, e) => {
                    let v = self.eval(e, scope, None)?;
                    let plain = name.to_string();
                    let v =
                        self.bind_let(&format!("{}_{owner}", plain.trim_start_matches("r#")), v);
                    scope.push((name.to_string(), v));
                }
                Stmt::Field(name, e) => {
                    let v = self.eval(e, scope, None)?;
                    if fields.insert(name.to_string(), v).is_some() {
                        return Err(Diagnostic::at(
                            name.span(),
                            format!("field `{name}` is defined twice"),
                        ));
                    }
                }
                Stmt::Parity(p, span) => {
                    if parity.is_some() {
                        return Err(Diagnostic::at(*span, "the parity is declared twice"));
                    }
                    *parity = Some((*p, *span));
                }
                Stmt::If {
                    odd,
                    test,
                    then,
                    otherwise,
                } => {
                    let n = self.integer(test, scope)?;
                    let holds = (n.rem_euclid(2) == 1) == *odd;
                    self.run(
                        if holds { then } else { otherwise },
                        owner,
                        scope,
                        fields,
                        parity,
                    )?;
                }
            }
        }
        Ok(())
    }

    /// A multi-term constant `let` (`P`, `G` of the twist) becomes one binding of the kernel,
    /// so the description's structure shows in the code and products stay short; monomials
    /// and functions of the coordinate stay inline (they are exact algebra).
    fn bind_let(&mut self, name: &str, v: Quasi) -> Quasi {
        match v.as_constant() {
            Some(p) if p.0.len() >= 2 => Quasi::constant(Poly::atom(
                self.atoms.intern(Atom::Let(name.to_string(), p)),
            )),
            _ => v,
        }
    }
}

fn parity_word(p: Parity) -> &'static str {
    p.as_str()
}
