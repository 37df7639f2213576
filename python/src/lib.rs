//! `gallop._gallop`: the Python extension module of gallop (docs/python.md). A thin layer over
//! the `gallop` library: every number comes from the same reports as the command line's JSON,
//! every error is the command line's one-sentence message as a Python exception, and every
//! computation runs with the interpreter released.

use gallop::assemblers::{self, AssemblerKind, Chosen};
use gallop::reports::assemble::AssembleReport;
use gallop::reports::map::MapReport;
use gallop::reports::state::StateReport;
use gallop::reports::sweep::SweepRow;
use gallop::study::StudyGrid;
use gallop_model::analysis::CaseAnalysis;
use gallop_model::map::MapRequest;
use gallop_model::stability::Circulatory;
use gallop_model::{Case, KernelInputs, Parameter};
use numpy::{Complex64, PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyType};
use std::path::PathBuf;

/// The exception `kind` of `gallop._errors` (`CaseError`, a `ValueError`, or
/// `AnalysisError`, a `RuntimeError`; both `GallopError`s) with `message`.
fn error(py: Python<'_>, kind: &str, message: String) -> PyErr {
    let class = py
        .import("gallop._errors")
        .and_then(|m| m.getattr(kind))
        .and_then(|c| c.cast_into::<PyType>().map_err(PyErr::from));
    match class {
        Ok(class) => PyErr::from_type(class, message),
        Err(_) => PyValueError::new_err(message),
    }
}

/// A [`error`] of kind `CaseError`: what the user gave is invalid.
fn case_error(py: Python<'_>, message: impl Into<String>) -> PyErr {
    error(py, "CaseError", message.into())
}

/// A [`error`] of kind `AnalysisError`: a valid case whose computation failed.
fn analysis_error(py: Python<'_>, message: impl Into<String>) -> PyErr {
    error(py, "AnalysisError", message.into())
}

/// The Python exception of an error of the library: `CaseError` for what the user gave
/// (a case, a value, an argument), `AnalysisError` otherwise; the message is the command
/// line's sentence.
fn to_py(py: Python<'_>, error: anyhow::Error) -> PyErr {
    let message = format!("{error:#}");
    use gallop_model::ModelError;
    use gallop_model::state::StateError;
    // A wind outside the model (beyond its limit, a swing of 90°, no hanging cable) is a
    // value the user gave, like a value of the case.
    let outside = |e: &StateError| {
        matches!(
            e,
            StateError::BadWind { .. }
                | StateError::NotHanging { .. }
                | StateError::SwingTooLarge { .. }
                | StateError::BeyondModelLimit { .. }
        )
    };
    let given = error.chain().any(|e| {
        e.downcast_ref::<gallop_model::case::CaseError>().is_some()
            || e.downcast_ref::<gallop_model::validate::InvalidValue>()
                .is_some()
            || e.downcast_ref::<StateError>().is_some_and(outside)
            || match e.downcast_ref::<ModelError>() {
                Some(ModelError::Case(_)) => true,
                Some(ModelError::State(s)) => outside(s),
                _ => false,
            }
    });
    if given {
        case_error(py, message)
    } else {
        analysis_error(py, message)
    }
}

/// A result of the library into a Python result.
fn py_result<T, E: Into<anyhow::Error>>(py: Python<'_>, result: Result<T, E>) -> PyResult<T> {
    result.map_err(|e| to_py(py, e.into()))
}

/// A JSON document (what the command line prints, [`gallop::output::json_value`]) as the
/// Python objects `json.loads` would make of its text: dicts in the same key order, lists,
/// `int`, `float` (the same doubles), `str`, `bool`, `None`.
fn from_json(py: Python<'_>, document: &serde_json::Value) -> PyResult<Py<PyAny>> {
    pythonize::pythonize(py, document)
        .map(Bound::unbind)
        .map_err(|e| analysis_error(py, format!("cannot convert the result to Python: {e}")))
}

/// The assembler `name` (`generated`, `reference` or `None` for the default) for `case`,
/// with a Python warning where the default falls back to the reference assembler.
fn chosen(py: Python<'_>, case: &Case, name: Option<&str>) -> PyResult<Chosen> {
    let asked = match name {
        None => None,
        Some("generated") => Some(AssemblerKind::Generated),
        Some("reference") => Some(AssemblerKind::Reference),
        Some(other) => {
            return Err(case_error(
                py,
                format!(
                    "`assembler` is {other:?}: it must be \"generated\", \"reference\" or None"
                ),
            ));
        }
    };
    let chosen = py_result(py, assemblers::choose(&case.trial, asked))?;
    if let Some(note) = &chosen.note {
        let warnings = py.import("warnings")?;
        warnings.call_method1("warn", (note.as_str(),))?;
    }
    Ok(chosen)
}

/// A wind speed given from Python: finite and ≥ 0, named `field` in the error.
fn checked(py: Python<'_>, field: &str, value: f64) -> PyResult<f64> {
    py_result(py, gallop_model::validate::wind_speed(field, value))
}

/// A case of gallop (docs/case-files.md), validated by the same rules as a case file: read
/// with `Case.from_toml(path)`, or built from tables as in a case file,
/// `Case(cable={...}, section={...}, galerkin=None, wind=None, air=None)`.
#[pyclass(module = "gallop._gallop", name = "Case", frozen)]
struct PyCase {
    case: Case,
    /// The case-file text it was read from (for pickling).
    text: String,
    /// The folder a section table's path is relative to.
    base_dir: PathBuf,
    /// The name in messages.
    label: String,
    /// The changes made by `replace`, in order.
    changes: Vec<(Parameter, f64)>,
}

impl PyCase {
    fn from_text(
        py: Python<'_>,
        text: String,
        base_dir: PathBuf,
        label: String,
        changes: Vec<(Parameter, f64)>,
    ) -> PyResult<Self> {
        let read = Case::from_toml_str(&text, &base_dir, &label);
        let mut case = py_result(py, read)?;
        if !changes.is_empty() {
            case = py_result(py, case.replace(&changes))?;
        }
        Ok(Self {
            case,
            text,
            base_dir,
            label,
            changes,
        })
    }

    /// The parameters of `kwargs` (names as on the command line: `sag`, `damping`,
    /// `theta0_deg`, `mass`, `span`, `EA`, `EI`, `GJ`, `diameter`, `density`).
    fn parameters(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(Parameter, f64)>> {
        let mut out = Vec::new();
        if let Some(kwargs) = kwargs {
            let py = kwargs.py();
            for (key, value) in kwargs.iter() {
                let name: String = key.extract()?;
                let parameter = parameter(py, &name)?;
                let value: f64 = value
                    .extract()
                    .map_err(|_| case_error(py, format!("`{name}` must be a number")))?;
                out.push((parameter, value));
            }
        }
        Ok(out)
    }
}

/// The parameter `name` (`sag`, `damping`, `theta0_deg`, `mass`, `span`, `EA`, `EI`, `GJ`,
/// `diameter`, `density`).
fn parameter(py: Python<'_>, name: &str) -> PyResult<Parameter> {
    name.parse().map_err(|e: String| case_error(py, e))
}

#[pymethods]
impl PyCase {
    /// `Case(cable, section, galerkin=None, wind=None, air=None)`: a case from its tables,
    /// each a dict with the keys of the case file (docs/case-files.md); a section table's
    /// path is relative to the current folder.
    #[new]
    #[pyo3(signature = (cable, section, galerkin=None, wind=None, air=None))]
    fn new(
        py: Python<'_>,
        cable: &Bound<'_, PyDict>,
        section: &Bound<'_, PyDict>,
        galerkin: Option<&Bound<'_, PyDict>>,
        wind: Option<&Bound<'_, PyDict>>,
        air: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let tables = PyDict::new(py);
        tables.set_item("cable", cable)?;
        tables.set_item("section", section)?;
        for (name, table) in [("galerkin", galerkin), ("wind", wind), ("air", air)] {
            if let Some(table) = table {
                tables.set_item(name, table)?;
            }
        }
        let json: String = py
            .import("json")?
            .call_method1("dumps", (tables,))?
            .extract()?;
        let value: serde_json::Value = serde_json::from_str(&json)
            .map_err(|e| case_error(py, format!("the case's tables are not plain data: {e}")))?;
        let text = toml::to_string(&value)
            .map_err(|e| case_error(py, format!("the case's tables cannot be a case file: {e}")))?;
        let base_dir = std::env::current_dir()
            .map_err(|e| case_error(py, format!("the current folder is unknown: {e}")))?;
        Self::from_text(
            py,
            text,
            base_dir,
            "(case built in Python)".into(),
            Vec::new(),
        )
    }

    /// Reads and validates the case file at `path`.
    #[staticmethod]
    fn from_toml(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let label = path.display().to_string();
        let text = py_result(py, Case::read_text(&path))?;
        let base_dir = match path.parent() {
            Some(dir) if !dir.as_os_str().is_empty() => dir.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let base_dir = std::path::absolute(&base_dir).unwrap_or(base_dir);
        Self::from_text(py, text, base_dir, label, Vec::new())
    }

    /// The case with parameters changed (`case.replace(sag=4.0, damping=0.005)`), validated
    /// as a case file would be.
    #[pyo3(signature = (**kwargs))]
    fn replace(&self, py: Python<'_>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut changes = self.changes.clone();
        changes.extend(Self::parameters(kwargs)?);
        Self::from_text(
            py,
            self.text.clone(),
            self.base_dir.clone(),
            self.label.clone(),
            changes,
        )
    }

    /// The value of a parameter (`case.value("sag")`), in the units of the case file.
    fn value(&self, py: Python<'_>, name: &str) -> PyResult<f64> {
        Ok(parameter(py, name)?.value(&self.case))
    }

    /// The trial functions, in matrix order (`["sym1", "w1"]`).
    #[getter]
    fn trial(&self) -> Vec<String> {
        self.case.trial.names()
    }

    /// The reference state at `wind` (m/s): the document of `gallop state --format json`.
    fn state(&self, py: Python<'_>, wind: f64) -> PyResult<Py<PyAny>> {
        let wind = checked(py, "wind", wind)?;
        let case = &self.case;
        let document = py.detach(|| {
            let report = StateReport::at(case, wind)?;
            gallop::output::json_value(&report)
        });
        from_json(py, &py_result(py, document)?)
    }

    /// The Galerkin matrices at `wind` (m/s): `{"wind", "assembler", "trial", "M", "C", "K",
    /// "H"}` with the matrices as numpy arrays.
    #[pyo3(signature = (wind, assembler=None))]
    fn assemble(&self, py: Python<'_>, wind: f64, assembler: Option<&str>) -> PyResult<Py<PyAny>> {
        let wind = checked(py, "wind", wind)?;
        let chosen = chosen(py, &self.case, assembler)?;
        let case = &self.case;
        let report = py_result(py, py.detach(|| AssembleReport::at(case, wind, &chosen)))?;
        let out = PyDict::new(py);
        out.set_item("wind", report.wind)?;
        out.set_item("assembler", report.assembler.to_string())?;
        out.set_item("trial", report.trial.clone())?;
        for (name, rows) in [
            ("M", &report.m),
            ("C", &report.c),
            ("K", &report.k),
            ("H", &report.h),
        ] {
            let array = PyArray2::from_vec2(py, rows)
                .map_err(|e| analysis_error(py, format!("matrix {name}: {e}")))?;
            out.set_item(name, array)?;
        }
        Ok(out.into_any().unbind())
    }

    /// The spectrum along the wind grid (rows in path order, as `gallop sweep`): numpy arrays
    /// `wind`, `phi_deg`, `tension`, `max_re` and `eigenvalues` (complex, one row per wind,
    /// sorted by decreasing real part), with `H` kept unless `circulatory=False`.
    #[pyo3(signature = (circulatory=true, assembler=None))]
    fn sweep(
        &self,
        py: Python<'_>,
        circulatory: bool,
        assembler: Option<&str>,
    ) -> PyResult<Py<PyAny>> {
        let chosen = chosen(py, &self.case, assembler)?;
        let setting = if circulatory {
            Circulatory::Kept
        } else {
            Circulatory::Neglected
        };
        let case = &self.case;
        let rows = py_result(
            py,
            py.detach(|| -> anyhow::Result<Vec<SweepRow>> {
                let analysis = CaseAnalysis::new(case, chosen.assembler.as_ref())?;
                let result = analysis.analyse(setting, &|| {})?;
                Ok(SweepRow::rows(&result))
            }),
        )?;
        let out = PyDict::new(py);
        let column = |f: fn(&SweepRow) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
        out.set_item("wind", PyArray1::from_vec(py, column(|r| r.wind)))?;
        out.set_item("phi_deg", PyArray1::from_vec(py, column(|r| r.phi_deg)))?;
        out.set_item("tension", PyArray1::from_vec(py, column(|r| r.tension)))?;
        out.set_item("max_re", PyArray1::from_vec(py, column(|r| r.max_re)))?;
        let eigenvalues: Vec<Vec<Complex64>> = rows
            .iter()
            .map(|r| {
                r.eigenvalues
                    .iter()
                    .map(|[re, im]| Complex64::new(*re, *im))
                    .collect()
            })
            .collect();
        let eigenvalues = PyArray2::from_vec2(py, &eigenvalues)
            .map_err(|e| analysis_error(py, format!("eigenvalues: {e}")))?;
        out.set_item("eigenvalues", eigenvalues)?;
        Ok(out.into_any().unbind())
    }

    /// The critical speeds with and without `H`: the document of `gallop critical --format
    /// json` (with `sensitivities=True`, of `gallop critical --sensitivities`).
    #[pyo3(signature = (sensitivities=false, assembler=None))]
    fn critical(
        &self,
        py: Python<'_>,
        sensitivities: bool,
        assembler: Option<&str>,
    ) -> PyResult<Py<PyAny>> {
        let chosen = chosen(py, &self.case, assembler)?;
        let case = &self.case;
        let document = py.detach(|| {
            let report = gallop::analyse::critical_report(case, &chosen, sensitivities)?;
            gallop::output::json_value(&report)
        });
        from_json(py, &py_result(py, document)?)
    }

    /// The first critical speeds over a grid of sags, damping ratios and `theta0` (degrees),
    /// as `gallop study`: columns ready for `pandas.DataFrame` (the parameters varied, the
    /// four speeds with `nan` where there is none, `model_limit`, `error`).
    #[pyo3(signature = (sag=None, damping=None, theta0=None, assembler=None))]
    fn study(
        &self,
        py: Python<'_>,
        sag: Option<Vec<f64>>,
        damping: Option<Vec<f64>>,
        theta0: Option<Vec<f64>>,
        assembler: Option<&str>,
    ) -> PyResult<Py<PyAny>> {
        let asked = chosen(py, &self.case, assembler)?.kind;
        let grid = StudyGrid {
            axes: vec![
                (Parameter::Sag, sag.unwrap_or_default()),
                (Parameter::Damping, damping.unwrap_or_default()),
                (Parameter::Theta0Deg, theta0.unwrap_or_default()),
            ],
        };
        let case = &self.case;
        let document = py.detach(|| {
            let report = gallop::study::run(case, &grid, Some(asked))?;
            gallop::output::json_value(&report.rows)
        });
        let rows = from_json(py, &py_result(py, document)?)?;
        let columns = py.import("gallop._columns")?;
        Ok(columns.call_method1("columns", (rows,))?.unbind())
    }

    /// The row of `gallop study` for this case as it is: `loses_with_h`, `regains_with_h`,
    /// `loses_without_h`, `regains_without_h` (m/s, `None` where there is none on the wind
    /// grid), `model_limit`, and `error` (the sentence) only where the analysis failed, which
    /// is then a row rather than an exception, as a point of a study is. For batches of
    /// independent cases; `gallop.columns` turns a list of rows into columns.
    #[pyo3(signature = (assembler=None))]
    fn study_row(&self, py: Python<'_>, assembler: Option<&str>) -> PyResult<Py<PyAny>> {
        let chosen = chosen(py, &self.case, assembler)?;
        let case = &self.case;
        let document = py.detach(|| {
            let row = gallop::study::row(case, chosen.assembler.as_ref(), Vec::new());
            gallop::output::json_value(&row)
        });
        from_json(py, &py_result(py, document)?)
    }

    /// The critical speeds continued in one parameter: the document of `gallop map --vary
    /// NAME --from A --to B --format json`.
    #[pyo3(signature = (vary, start, stop, points=gallop_model::map::DEFAULT_POINTS, seeds=gallop_model::map::DEFAULT_SEEDS, assembler=None))]
    #[allow(clippy::too_many_arguments)]
    fn map(
        &self,
        py: Python<'_>,
        vary: &str,
        start: f64,
        stop: f64,
        points: usize,
        seeds: usize,
        assembler: Option<&str>,
    ) -> PyResult<Py<PyAny>> {
        let parameter = parameter(py, vary)?;
        let chosen = chosen(py, &self.case, assembler)?;
        let request = MapRequest {
            parameter,
            from: start,
            to: stop,
            points,
            seeds,
        };
        let case = &self.case;
        let document = py.detach(|| {
            let report = MapReport::compute(case, &chosen, &request)?;
            gallop::output::json_value(&report)
        });
        from_json(py, &py_result(py, document)?)
    }

    /// The complete model against the reduced one: the document of `gallop complete
    /// --format json` (`wind` of the static, modal and ratio checks, m/s; `load` the static
    /// `b3`, N/m, default the drag there).
    #[pyo3(signature = (wind=0.0, load=None))]
    fn complete(&self, py: Python<'_>, wind: f64, load: Option<f64>) -> PyResult<Py<PyAny>> {
        let wind = checked(py, "wind", wind)?;
        if let Some(b3) = load
            && let Err(e) = gallop_model::validate::static_load("load", b3)
        {
            return Err(case_error(py, e.to_string()));
        }
        let chosen = chosen(py, &self.case, None)?;
        let case = &self.case;
        let document = py.detach(|| {
            let report = gallop::analyse::complete_report(case, &chosen, wind, load)?;
            gallop::output::json_value(&report)
        });
        from_json(py, &py_result(py, document)?)
    }

    /// The kernel inputs at `wind` (m/s) (docs/model.md §6), for the catalogue kernels of
    /// `gallop.kernels`.
    fn kernel_inputs(&self, py: Python<'_>, wind: f64) -> PyResult<PyKernelInputs> {
        let wind = checked(py, "wind", wind)?;
        let case = &self.case;
        let point = py_result(py, py.detach(|| gallop_model::path::at_wind(case, wind)))?;
        Ok(PyKernelInputs {
            inputs: point.inputs,
        })
    }

    fn __reduce__(&self, py: Python<'_>) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
        let restore = py.import("gallop._gallop")?.getattr("_restore_case")?;
        let changes: Vec<(String, f64)> = self
            .changes
            .iter()
            .map(|(p, v)| (p.name().to_string(), *v))
            .collect();
        let args = (
            self.text.clone(),
            self.base_dir.clone(),
            self.label.clone(),
            changes,
        );
        Ok((
            restore.unbind(),
            args.into_pyobject(py)?.into_any().unbind(),
        ))
    }

    fn __repr__(&self) -> String {
        let c = &self.case.cable;
        format!(
            "Case({}: span {} m, sag {} m, mass {} kg/m, section {}, trial set {})",
            self.label, c.span, c.sag, c.mass, self.case.section.name, self.case.trial
        )
    }
}

/// Rebuilds a pickled case.
#[pyfunction]
fn _restore_case(
    py: Python<'_>,
    text: String,
    base_dir: PathBuf,
    label: String,
    changes: Vec<(String, f64)>,
) -> PyResult<PyCase> {
    let changes = changes
        .into_iter()
        .map(|(name, value)| Ok((parameter(py, &name)?, value)))
        .collect::<PyResult<Vec<_>>>()?;
    PyCase::from_text(py, text, base_dir, label, changes)
}

/// The inputs of every Galerkin kernel (docs/model.md §6): cable data in SI units, the state's
/// tension and curvature, the six aerodynamic coefficients and the Irvine roots.
#[pyclass(module = "gallop._gallop", name = "KernelInputs")]
#[derive(Clone)]
struct PyKernelInputs {
    inputs: KernelInputs,
}

#[pymethods]
impl PyKernelInputs {
    /// Every input by keyword (`span`, `mass`, `tension`, `ea`, `ei`, `gj`, `kappa`,
    /// `damping`, `c2th`, `c2v`, `c2w`, `c3th`, `c3v`, `c3w`, and `sym_roots`, eight numbers).
    #[new]
    #[pyo3(signature = (**kwargs))]
    fn new(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut inputs = KernelInputs::from_array(&[0.0; KernelInputs::COUNT]);
        if let Some(kwargs) = kwargs {
            for (key, value) in kwargs.iter() {
                let name: String = key.extract()?;
                set_input(&mut inputs, &name, &value)?;
            }
        }
        Ok(Self { inputs })
    }

    /// The inputs as a dict of the keyword names.
    fn to_dict(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let out = PyDict::new(py);
        for field in KernelInputs::FIELDS {
            let key = field.path.trim_start_matches("aero.");
            match field.len {
                None => out.set_item(key, self.inputs.field(field.path, 0).unwrap_or(f64::NAN))?,
                Some(_) => out.set_item(key, self.inputs.sym_roots.to_vec())?,
            }
        }
        Ok(out.into_any().unbind())
    }

    fn __repr__(&self) -> String {
        format!("KernelInputs({:?})", self.inputs)
    }
}

/// Sets the input `name` of `inputs` to `value`.
fn set_input(inputs: &mut KernelInputs, name: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
    let py = value.py();
    if name == "sym_roots" {
        let roots: Vec<f64> = value.extract()?;
        if roots.len() != inputs.sym_roots.len() {
            return Err(case_error(
                py,
                format!(
                    "`sym_roots` has {} numbers: it must have {}",
                    roots.len(),
                    inputs.sym_roots.len()
                ),
            ));
        }
        inputs.sym_roots.copy_from_slice(&roots);
        return Ok(());
    }
    let path = KernelInputs::FIELDS
        .iter()
        .map(|f| f.path)
        .find(|p| p.trim_start_matches("aero.") == name && *p != "sym_roots")
        .ok_or_else(|| case_error(py, format!("`{name}` is not a kernel input")))?;
    let x: f64 = value
        .extract()
        .map_err(|_| case_error(py, format!("`{name}` must be a number")))?;
    if let Some(slot) = inputs.field_mut(path, 0) {
        *slot = x;
    }
    Ok(())
}

/// The names of the catalogue kernels.
#[pyfunction]
fn kernel_names() -> Vec<&'static str> {
    gallop_kernels::CATALOGUE.iter().map(|e| e.name).collect()
}

/// The functions of catalogue kernel `name`, in matrix order.
#[pyfunction]
fn kernel_trial(py: Python<'_>, name: &str) -> PyResult<Vec<String>> {
    let entry = entry(py, name)?;
    let mut out: Vec<String> = entry.in_plane.iter().map(|s| s.to_string()).collect();
    out.extend(entry.out_of_plane.iter().map(|k| format!("w{k}")));
    Ok(out)
}

fn entry(py: Python<'_>, name: &str) -> PyResult<&'static gallop_kernels::KernelEntry> {
    gallop_kernels::CATALOGUE
        .iter()
        .find(|e| e.name == name)
        .ok_or_else(|| case_error(py, format!("`{name}` is not a catalogue kernel")))
}

/// Runs catalogue kernel `name` on `inputs` (checked as every assembler checks them): `{"M",
/// "C", "K", "H"}` as numpy arrays.
#[pyfunction]
fn kernel_assemble(py: Python<'_>, name: &str, inputs: &PyKernelInputs) -> PyResult<Py<PyAny>> {
    let entry = entry(py, name)?;
    py_result(py, gallop_model::validate::kernel_inputs(&inputs.inputs))?;
    let n = entry.dim();
    let (mut m, mut c, mut k, mut h) = (
        vec![0.0; n * n],
        vec![0.0; n * n],
        vec![0.0; n * n],
        vec![0.0; n * n],
    );
    entry
        .assemble_row_major(&inputs.inputs, &mut m, &mut c, &mut k, &mut h)
        .map_err(|e| analysis_error(py, e.to_string()))?;
    let out = PyDict::new(py);
    for (key, values) in [("M", m), ("C", c), ("K", k), ("H", h)] {
        let rows: Vec<Vec<f64>> = values.chunks(n).map(<[f64]>::to_vec).collect();
        let array = PyArray2::from_vec2(py, &rows)
            .map_err(|e| analysis_error(py, format!("matrix {key}: {e}")))?;
        out.set_item(key, array)?;
    }
    Ok(out.into_any().unbind())
}

/// The parameters a study or a map may vary, by name.
#[pyfunction]
fn parameters(py: Python<'_>) -> PyResult<Py<PyAny>> {
    let names: Vec<&str> = Parameter::ALL.iter().map(|p| p.name()).collect();
    Ok(PyList::new(py, names)?.into_any().unbind())
}

/// Seconds of each of `repeats` runs of `case.critical()`'s analysis inside Rust (the report
/// built, not converted for Python), one after the other with the interpreter released: the
/// yardstick of the Python benchmark (`python/bench/bench.py`), measured in the same process.
#[pyfunction]
#[pyo3(signature = (case, repeats, sensitivities=false))]
fn _critical_seconds_in_rust(
    py: Python<'_>,
    case: &PyCase,
    repeats: usize,
    sensitivities: bool,
) -> PyResult<Vec<f64>> {
    let chosen = chosen(py, &case.case, None)?;
    let case = &case.case;
    let times = py.detach(|| -> anyhow::Result<Vec<f64>> {
        (0..repeats)
            .map(|_| {
                let start = std::time::Instant::now();
                let report = gallop::analyse::critical_report(case, &chosen, sensitivities)?;
                let seconds = start.elapsed().as_secs_f64();
                std::hint::black_box(report);
                Ok(seconds)
            })
            .collect()
    });
    py_result(py, times)
}

#[pymodule]
fn _gallop(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyCase>()?;
    m.add_class::<PyKernelInputs>()?;
    m.add_function(wrap_pyfunction!(_restore_case, m)?)?;
    m.add_function(wrap_pyfunction!(kernel_names, m)?)?;
    m.add_function(wrap_pyfunction!(kernel_trial, m)?)?;
    m.add_function(wrap_pyfunction!(kernel_assemble, m)?)?;
    m.add_function(wrap_pyfunction!(parameters, m)?)?;
    m.add_function(wrap_pyfunction!(_critical_seconds_in_rust, m)?)?;
    Ok(())
}
