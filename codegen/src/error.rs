//! Errors of the generator, as values: one readable sentence, with the place in the
//! description or macro input when there is one.

use proc_macro2::Span;
use thiserror::Error;

/// A mistake in a description, a catalogue or a kernel request, at `span` when known.
#[derive(Debug, Clone, Error)]
#[error("{message}")]
pub struct Diagnostic {
    /// Where the mistake is (a token of the description or of the macro input).
    pub span: Option<Span>,
    /// What is wrong, as one sentence naming the item at fault.
    pub message: String,
}

impl Diagnostic {
    /// A diagnostic at `span`.
    pub fn at(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            span: Some(span),
            message: message.into(),
        }
    }

    /// A diagnostic with no place (catalogue, files).
    pub fn plain(message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            span: None,
            message: message.into(),
        }
    }

    /// `file:line:col: message` for a description read from `file` (spans of text parsed
    /// outside a proc macro carry line and column).
    pub fn render(&self, file: &str) -> String {
        match self.span {
            Some(span) => {
                let start = span.start();
                format!(
                    "{file}:{}:{}: {}",
                    start.line,
                    start.column + 1,
                    self.message
                )
            }
            None => format!("{file}: {}", self.message),
        }
    }

    /// The `compile_error!` of this diagnostic at its span (the proc-macro front end).
    pub fn to_compile_error(&self) -> proc_macro2::TokenStream {
        syn::Error::new(self.span.unwrap_or_else(Span::call_site), &self.message).to_compile_error()
    }
}

impl From<syn::Error> for Diagnostic {
    fn from(e: syn::Error) -> Diagnostic {
        Diagnostic::at(e.span(), e.to_string())
    }
}

/// An error of the `regen` front end: a diagnostic in a named file, or a file-system error.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum RegenError {
    /// A mistake in the description or the catalogue, rendered with its place.
    #[error("{0}")]
    Description(String),
    /// A file could not be read or written.
    #[error("cannot {action} `{path}`: {source}")]
    Io {
        /// `read` or `write`.
        action: &'static str,
        /// The file.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
}
