//! Thin PyO3 bindings: NumPy out, core errors as Python exceptions. No logic lives here.

use ldsample::generator::{catalogue as core_catalogue, Generator as CoreGenerator, Output, Params, Value};
use ldsample::parallel::with_workers;
use ldsample::Error;
use numpy::{IntoPyArray, PyArray2, PyArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyString};

fn to_py(e: Error) -> PyErr {
    match e {
        Error::Failed(m) => PyRuntimeError::new_err(m),
        other => PyValueError::new_err(other.message().to_string()),
    }
}

fn to_params(params: Option<&Bound<'_, PyDict>>) -> PyResult<Params> {
    let mut out = Params::new();
    if let Some(dict) = params {
        for (k, v) in dict.iter() {
            let key: String = k.extract().map_err(|_| PyTypeError::new_err("parameter names must be strings"))?;
            let val = if v.is_instance_of::<PyBool>() {
                Value::Bool(v.extract()?)
            } else if v.is_instance_of::<PyInt>() {
                Value::Int(v.extract().map_err(|_| PyValueError::new_err(format!("parameter {key} is out of the 64-bit integer range")))?)
            } else if v.is_instance_of::<PyFloat>() {
                Value::Float(v.extract()?)
            } else if v.is_instance_of::<PyString>() {
                Value::Str(v.extract()?)
            } else if let Ok(i) = v.extract::<i64>() {
                Value::Int(i)
            } else if let Ok(f) = v.extract::<f64>() {
                Value::Float(f)
            } else {
                return Err(PyTypeError::new_err(format!("parameter {key} must be a bool, int, float or str; got {}", v.get_type().name()?)));
            };
            out.insert(key, val);
        }
    }
    Ok(out)
}

/// A built generator; `fill(start, n)` returns rows start..start+n as an (n, d) array.
#[pyclass(module = "ldsample._core", frozen)]
struct Generator {
    inner: CoreGenerator,
}

#[pymethods]
impl Generator {
    #[new]
    #[pyo3(signature = (name, d, scramble="none", seed=None, size=None, params=None))]
    fn new(name: &str, d: usize, scramble: &str, seed: Option<u64>, size: Option<u64>, params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let p = to_params(params)?;
        let inner = CoreGenerator::new(name, d, scramble, seed, size, &p).map_err(to_py)?;
        Ok(Generator { inner })
    }

    #[getter]
    fn name(&self) -> &'static str {
        self.inner.name()
    }

    #[getter]
    fn d(&self) -> usize {
        self.inner.dim()
    }

    /// Rows that exist (point sets: N; sequences: the index limit).
    #[getter]
    fn capacity(&self) -> u128 {
        self.inner.capacity()
    }

    #[pyo3(signature = (start, n, dtype="float64", workers=None))]
    fn fill<'py>(&self, py: Python<'py>, start: u64, n: u64, dtype: &str, workers: Option<usize>) -> PyResult<Bound<'py, PyAny>> {
        let d = self.inner.dim();
        let elem = match dtype {
            "float64" | "uint64" => 8,
            "float32" | "uint32" => 4,
            other => return Err(PyValueError::new_err(format!("unknown dtype '{other}'; allowed: float64, float32, uint32, uint64"))),
        };
        let len = ldsample::limits::check_output(n, d as u64, elem).map_err(to_py)?;
        let shape = [n as usize, d];
        macro_rules! run {
            ($t:ty, $variant:ident) => {{
                let mut buf: Vec<$t> = ldsample::alloc::zeroed(len);
                let g = &self.inner;
                py.allow_threads(|| with_workers(workers, || g.fill(start, Output::$variant(&mut buf))))
                    .map_err(to_py)?
                    .map_err(to_py)?;
                let arr: Bound<'py, PyArray2<$t>> = buf.into_pyarray(py).reshape(shape)?;
                Ok(arr.into_any())
            }};
        }
        match dtype {
            "float64" => run!(f64, F64),
            "float32" => run!(f32, F32),
            "uint32" => run!(u32, U32),
            _ => run!(u64, U64),
        }
    }

    fn __repr__(&self) -> String {
        format!("Generator('{}', d={})", self.inner.name(), self.inner.dim())
    }
}

/// Every generator: name, kind, doc, randomizations, params, integer output, max_dim.
#[pyfunction]
fn catalogue(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    core_catalogue()
        .into_iter()
        .map(|g| {
            let d = PyDict::new(py);
            d.set_item("name", g.name)?;
            d.set_item("kind", g.kind)?;
            d.set_item("doc", g.doc)?;
            d.set_item("randomizations", g.randomizations.to_vec())?;
            let params: Vec<(String, String, String)> =
                g.params.iter().map(|p| (p.name.to_string(), p.default.to_string(), p.doc.to_string())).collect();
            d.set_item("params", params)?;
            d.set_item("integer", g.integer)?;
            d.set_item("max_dim", g.max_dim)?;
            Ok(d)
        })
        .collect()
}

/// Bytes one output may take before it is refused.
#[pyfunction]
fn max_output_bytes() -> u64 {
    ldsample::limits::max_output_bytes()
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Generator>()?;
    m.add_function(wrap_pyfunction!(catalogue, m)?)?;
    m.add_function(wrap_pyfunction!(max_output_bytes, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
