//! `index.html` of `gallop analyse` (docs/cli.md): one self-contained page per case folder —
//! the summary, the critical speeds with and without `H`, every plot inline and the
//! complete-model check — that opens in a browser with no network and no other file; and, for
//! several cases, an index page linking to each.

use crate::output_dir::OutputDir;
use crate::reports::critical::{CriticalPoint, CriticalReport};
use gallop_model::stability::CrossingKind;
use std::fmt::Write;

/// The style sheet of every page: readable from a laptop screen up; the plots scale to the
/// column and sit two abreast where there is room.
const STYLE: &str = "
body { font-family: system-ui, -apple-system, 'Segoe UI', sans-serif; margin: 0; color: #1b1b1b;
       background: #fafafa; line-height: 1.45; }
main { max-width: 1280px; margin: 0 auto; padding: 1rem 1.5rem 3rem; }
h1 { font-size: 1.5rem; margin: 0.5rem 0 0.25rem; }
h2 { font-size: 1.2rem; margin: 2rem 0 0.5rem; border-bottom: 1px solid #ddd; }
p.meta { margin: 0.1rem 0; color: #444; }
table { border-collapse: collapse; margin: 0.4rem 0 1rem; background: #fff; }
th, td { border: 1px solid #ccc; padding: 0.25rem 0.6rem; text-align: right; }
th { background: #f0f0f0; }
td.text, th.text { text-align: left; }
.figures { display: grid; grid-template-columns: repeat(auto-fill, minmax(min(100%, 520px), 1fr));
           gap: 1rem; }
figure { margin: 0; background: #fff; border: 1px solid #e2e2e2; padding: 0.4rem; }
figure svg { display: block; width: 100%; height: auto; }
figcaption { font-size: 0.85rem; color: #555; padding-top: 0.2rem; }
pre { background: #fff; border: 1px solid #e2e2e2; padding: 0.6rem; overflow-x: auto;
      font-size: 0.8rem; }
ul.files { columns: 3 16rem; font-size: 0.9rem; }
";

/// A group of plots on the page.
struct Section {
    heading: &'static str,
    /// What the plots show.
    about: &'static str,
    /// Whether a file (by name) belongs to the section.
    holds: fn(&str) -> bool,
}

/// The sections of plots, in page order; every SVG file of a case folder belongs to one.
const SECTIONS: [Section; 4] = [
    Section {
        heading: "Equilibrium path",
        about: "The swing of the cable plane and the prestress along the wind grid (the paper's \
                Fig. 6).",
        holds: |name| matches!(name, "swing.svg" | "tension.svg"),
    },
    Section {
        heading: "Stability",
        about: "The largest real part of the eigenvalues with H and with H neglected, and the \
                entries of the circulatory matrix H (Figs. 7–10).",
        holds: |name| matches!(name, "max_re.svg" | "circulatory.svg"),
    },
    Section {
        heading: "Critical modes",
        about: "The mode of each crossing with H along the span: v, w and theta each in its own \
                panel.",
        holds: |name| name.starts_with("mode_"),
    },
    Section {
        heading: COMPLETE,
        about: "The complete model of the paper's eqs. (7)–(8) beside the Galerkin model \
                (Figs. 3–5) and the complete critical speed against the polar inertia.",
        holds: |name| name.starts_with("complete_"),
    },
];

/// The heading of the complete-model section, which also shows the complete-model table.
const COMPLETE: &str = "Complete-model check";

/// Text with `&`, `<`, `>` and `"` escaped for HTML.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

/// The start of a page titled `title`, its style sheet inline.
fn head(title: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<main>\n",
        escape(title)
    )
}

const TAIL: &str = "</main>\n</body>\n</html>\n";

/// A table of the crossings of one setting of `H`.
fn crossings_table(out: &mut String, title: &str, points: &[CriticalPoint], stable: bool) {
    let _ = writeln!(out, "<h3>{}</h3>", escape(title));
    if points.is_empty() {
        let what = if stable { "stable" } else { "unstable" };
        let _ = writeln!(out, "<p>{what} over the whole wind grid</p>");
        return;
    }
    let jumps = points.iter().any(|p| p.jump_to_phi_deg.is_some());
    out.push_str(
        "<table>\n<tr><th>U (m/s)</th><th class=\"text\">stability</th>\
         <th class=\"text\">crossing</th><th>swing phi (°)</th><th>frequency (rad/s)</th>",
    );
    if jumps {
        out.push_str("<th>jumps to phi (°)</th>");
    }
    out.push_str("</tr>\n");
    for p in points {
        let change = match p.kind {
            CrossingKind::Loses => "loses",
            CrossingKind::Regains => "regains",
        };
        let _ = write!(
            out,
            "<tr><td>{:.6}</td><td class=\"text\">{change}</td><td class=\"text\">{}</td>\
             <td>{:.4}</td><td>{:.6}</td>",
            p.wind,
            p.bifurcation.name(),
            p.phi_deg,
            p.frequency
        );
        if jumps {
            let jump = p
                .jump_to_phi_deg
                .map_or(String::new(), |j| format!("{j:.4}"));
            let _ = write!(out, "<td>{jump}</td>");
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</table>\n");
}

/// The critical speeds with and without `H`, the folds and the model's limit.
fn critical_section(out: &mut String, report: &CriticalReport) {
    crossings_table(
        out,
        "With the circulatory matrix H",
        &report.with_circulatory,
        report.stable_at_start()[0],
    );
    crossings_table(
        out,
        "H neglected",
        &report.without_circulatory,
        report.stable_at_start()[1],
    );
    for f in &report.folds {
        let jump = f
            .jump_to_phi_deg
            .map_or(String::new(), |j| format!(" and it jumps to phi {j:.4}°"));
        let _ = writeln!(
            out,
            "<p>The path folds at U = {:.6} m/s, phi {:.4}°; a {} wind carries the cable \
             there{jump}.</p>",
            f.wind, f.phi_deg, f.reached_by
        );
    }
    if let Some(limit) = &report.model_limit {
        let _ = writeln!(out, "<p>{}</p>", escape(&limit.sentence()));
    }
}

/// An SVG document as an inline element of the page.
fn inline_svg(svg: &str) -> &str {
    let start = svg.find("<svg").unwrap_or(0);
    svg[start..].trim_end()
}

/// What `index.html` of one case shows besides its plots.
pub struct CasePage<'a> {
    /// The case's name (its file's stem).
    pub name: &'a str,
    /// The critical speeds with and without `H`.
    pub critical: &'a CriticalReport,
    /// The text of `summary.txt`.
    pub summary: &'a str,
    /// The complete-model lines of `summary.txt`.
    pub complete: &'a str,
}

impl CasePage<'_> {
    /// The page, with every SVG file of `files` inline under its section and a list of the
    /// folder's files (relative links, so the page and its folder move together).
    pub fn html(&self, files: &OutputDir) -> String {
        let mut out = head(&format!("gallop analyse: {}", self.name));
        let _ = writeln!(out, "<h1>gallop analyse: {}</h1>", escape(self.name));
        for line in self.summary.lines().skip(2).take_while(|l| !l.is_empty()) {
            let _ = writeln!(out, "<p class=\"meta\">{}</p>", escape(line));
        }
        out.push_str("<h2>Critical speeds</h2>\n");
        let _ = writeln!(
            out,
            "<p class=\"meta\">section {}{}; trial set {}; {} assembler</p>",
            escape(&self.critical.section.name),
            escape(self.critical.section.illustrative_label()),
            escape(&self.critical.trial.join(", ")),
            self.critical.assembler
        );
        critical_section(&mut out, self.critical);
        let svgs: Vec<(&str, &[u8])> = files
            .contents()
            .filter(|(name, _)| name.ends_with(".svg"))
            .collect();
        for section in SECTIONS {
            let members: Vec<&(&str, &[u8])> =
                svgs.iter().filter(|(n, _)| (section.holds)(n)).collect();
            let _ = writeln!(
                out,
                "<h2>{}</h2>\n<p>{}</p>",
                section.heading,
                escape(section.about)
            );
            if section.heading == COMPLETE {
                let _ = writeln!(out, "<pre>{}</pre>", escape(self.complete.trim()));
            }
            if members.is_empty() {
                out.push_str("<p>No plot in this section for this case.</p>\n");
                continue;
            }
            out.push_str("<div class=\"figures\">\n");
            for (name, contents) in members {
                let svg = String::from_utf8_lossy(contents);
                let _ = writeln!(
                    out,
                    "<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>",
                    inline_svg(&svg),
                    escape(name)
                );
            }
            out.push_str("</div>\n");
        }
        out.push_str("<h2>Summary</h2>\n");
        let _ = writeln!(out, "<pre>{}</pre>", escape(self.summary));
        out.push_str("<h2>Files</h2>\n<ul class=\"files\">\n");
        for name in files.names().chain(["summary.txt"]) {
            let _ = writeln!(out, "<li><a href=\"{0}\">{0}</a></li>", escape(name));
        }
        out.push_str("</ul>\n");
        out.push_str(TAIL);
        out
    }
}

/// The index page of several cases: each case's critical speeds and a link to its page.
pub fn index(cases: &[(String, &CriticalReport)]) -> String {
    let mut out = head("gallop analyse");
    out.push_str("<h1>gallop analyse</h1>\n<p>The critical speeds of every case; each heading opens the case's own page.</p>\n");
    for (name, report) in cases {
        let name = escape(name);
        let _ = writeln!(out, "<h2><a href=\"{name}/index.html\">{name}</a></h2>");
        critical_section(&mut out, report);
    }
    out.push_str(TAIL);
    out
}
