//! Recording a run: which variables (`<component>.<variable>`, `*` wildcards allowed;
//! by default every Real output that feeds no connection, the responses a user reads),
//! read per component in one `get_real` call, and where the rows go: held in a
//! [`Recording`], or streamed as CSV by a [`CsvStream`] that keeps only each column's
//! running extremes (memory independent of the run's length). CSV has the unit in each
//! column name.

use crate::error::Error;
use crate::loaded::LoadedFmu;
use curvebridge_cosim::{Causality, Subsystem, VarType, Variable};

/// A recorded column.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Column {
    /// `<component>.<variable>`.
    pub name: String,
    pub unit: Option<String>,
}

/// The recorded time series: `rows[i][j]` is column `j` at `times[i]` (s).
#[derive(Debug, Clone, Default)]
pub struct Recording {
    pub columns: Vec<Column>,
    pub times: Vec<f64>,
    pub rows: Vec<Vec<f64>>,
}

/// Extremes of one recorded column over the run.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Extremes {
    pub name: String,
    pub unit: Option<String>,
    pub min: f64,
    pub max: f64,
    /// max |value|.
    pub peak_abs: f64,
    pub last: f64,
}

/// Where the rows of a run go, one at a time (`CoSimulation::run_into`).
pub trait RowSink {
    /// The row of time `t` (s), one value per column.
    fn push(&mut self, t: f64, row: &[f64]) -> crate::Result<()>;
}

impl RowSink for Recording {
    fn push(&mut self, t: f64, row: &[f64]) -> crate::Result<()> {
        self.times.push(t);
        self.rows.push(row.to_vec());
        Ok(())
    }
}

/// Min, max and last value of every column, updated row by row.
#[derive(Debug, Clone)]
pub struct RunningExtremes {
    columns: Vec<Column>,
    min: Vec<f64>,
    max: Vec<f64>,
    last: Vec<f64>,
    rows: usize,
}

impl RunningExtremes {
    /// No rows yet for `columns`.
    pub fn new(columns: &[Column]) -> Self {
        let n = columns.len();
        RunningExtremes {
            columns: columns.to_vec(),
            min: vec![f64::INFINITY; n],
            max: vec![f64::NEG_INFINITY; n],
            last: vec![f64::NAN; n],
            rows: 0,
        }
    }

    /// Rows seen.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The extremes so far, as [`Recording::extremes`] gives them of the held rows.
    pub fn extremes(&self) -> Vec<Extremes> {
        self.columns
            .iter()
            .enumerate()
            .map(|(j, c)| Extremes {
                name: c.name.clone(),
                unit: c.unit.clone(),
                min: self.min[j],
                max: self.max[j],
                peak_abs: self.min[j].abs().max(self.max[j].abs()),
                last: self.last[j],
            })
            .collect()
    }
}

impl RowSink for RunningExtremes {
    fn push(&mut self, _t: f64, row: &[f64]) -> crate::Result<()> {
        for (j, &v) in row.iter().enumerate() {
            self.min[j] = self.min[j].min(v);
            self.max[j] = self.max[j].max(v);
        }
        self.last.copy_from_slice(row);
        self.rows += 1;
        Ok(())
    }
}

/// Rows written as CSV as they come (the header first), with the running extremes of
/// every column; no row is held. `None` as the writer keeps the extremes only.
pub struct CsvStream<W: std::io::Write> {
    out: Option<csv::Writer<W>>,
    extremes: RunningExtremes,
    field: String,
}

fn csv_error(e: impl std::fmt::Display) -> Error {
    Error::Record(format!("writing CSV: {e}"))
}

impl<W: std::io::Write> CsvStream<W> {
    /// A stream of `columns` into `out` (the header row is written now).
    pub fn new(out: Option<W>, columns: &[Column]) -> crate::Result<Self> {
        let out = match out {
            Some(w) => {
                let mut w = csv::Writer::from_writer(w);
                w.write_record(headers(columns)).map_err(csv_error)?;
                Some(w)
            }
            None => None,
        };
        Ok(CsvStream {
            out,
            extremes: RunningExtremes::new(columns),
            field: String::new(),
        })
    }

    /// Rows held in memory: none (a stream's memory does not grow with the run).
    pub fn held_rows(&self) -> usize {
        0
    }

    /// Flush the output; the extremes of the run.
    pub fn finish(mut self) -> crate::Result<RunningExtremes> {
        if let Some(w) = self.out.as_mut() {
            w.flush().map_err(csv_error)?;
        }
        Ok(self.extremes)
    }
}

impl<W: std::io::Write> RowSink for CsvStream<W> {
    fn push(&mut self, t: f64, row: &[f64]) -> crate::Result<()> {
        self.extremes.push(t, row)?;
        if let Some(w) = self.out.as_mut() {
            use std::fmt::Write;
            for v in std::iter::once(&t).chain(row) {
                self.field.clear();
                write!(self.field, "{v}").expect("writing to a String");
                w.write_field(&self.field).map_err(csv_error)?;
            }
            w.write_record(None::<&[u8]>).map_err(csv_error)?;
        }
        Ok(())
    }
}

/// Column headers: `time_s`, then `<component>.<variable>` with ` [unit]` when known.
fn headers(columns: &[Column]) -> Vec<String> {
    let mut h = vec!["time_s".to_string()];
    h.extend(columns.iter().map(|c| match &c.unit {
        Some(u) => format!("{} [{u}]", c.name),
        None => c.name.clone(),
    }));
    h
}

impl Recording {
    /// Min, max, peak |value| and last value of every column.
    pub fn extremes(&self) -> Vec<Extremes> {
        self.columns
            .iter()
            .enumerate()
            .map(|(j, c)| {
                let vals = self.rows.iter().map(|r| r[j]);
                let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
                for v in vals {
                    min = min.min(v);
                    max = max.max(v);
                }
                Extremes {
                    name: c.name.clone(),
                    unit: c.unit.clone(),
                    min,
                    max,
                    peak_abs: min.abs().max(max.abs()),
                    last: self.rows.last().map_or(f64::NAN, |r| r[j]),
                }
            })
            .collect()
    }

    /// Column headers: `time_s`, then `<component>.<variable>` with ` [unit]` when known.
    pub fn headers(&self) -> Vec<String> {
        headers(&self.columns)
    }

    /// Write as CSV with a header row.
    pub fn write_csv<W: std::io::Write>(&self, out: W) -> crate::Result<()> {
        let mut w = csv::Writer::from_writer(out);
        let e = |e: csv::Error| Error::Record(format!("writing CSV: {e}"));
        w.write_record(self.headers()).map_err(e)?;
        for (t, row) in self.times.iter().zip(&self.rows) {
            let mut rec = vec![t.to_string()];
            rec.extend(row.iter().map(|v| v.to_string()));
            w.write_record(rec).map_err(e)?;
        }
        w.flush()
            .map_err(|e| Error::Record(format!("writing CSV: {e}")))
    }
}

/// Group (component, value reference) probes by component, keeping column positions.
pub(crate) fn batches(probes: &[(usize, u32)]) -> Vec<(usize, Vec<u32>, Vec<usize>)> {
    let mut out: Vec<(usize, Vec<u32>, Vec<usize>)> = Vec::new();
    for (j, &(c, vr)) in probes.iter().enumerate() {
        match out.iter_mut().find(|b| b.0 == c) {
            Some(b) => {
                b.1.push(vr);
                b.2.push(j);
            }
            None => out.push((c, vec![vr], vec![j])),
        }
    }
    out
}

pub(crate) type Probes = (Vec<(usize, u32)>, Vec<Column>);

/// Resolve `<component>.<variable>` names (longest component-name match). When `names`
/// is empty: every Real output that is the source of no connection in `connected`
/// ((component, value reference) pairs) — what a user reads, not the coupling signals —
/// or, when every output feeds a connection, every Real output.
pub(crate) fn probes(
    fmus: &[LoadedFmu],
    components: &[String],
    names: &[String],
    connected: &std::collections::HashSet<(usize, u32)>,
) -> crate::Result<Probes> {
    let mut probes = Vec::new();
    let mut columns = Vec::new();
    let mut push = |c: usize, v: &Variable| {
        probes.push((c, v.value_reference));
        columns.push(Column {
            name: format!("{}.{}", components[c], v.name),
            unit: v.unit.clone(),
        });
    };
    if names.is_empty() {
        let output = |v: &Variable| v.causality == Causality::Output && v.var_type == VarType::Real;
        let any_free = fmus.iter().enumerate().any(|(c, f)| {
            f.variables()
                .iter()
                .any(|v| output(v) && !connected.contains(&(c, v.value_reference)))
        });
        for (c, f) in fmus.iter().enumerate() {
            for v in f.variables() {
                if output(v) && !(any_free && connected.contains(&(c, v.value_reference))) {
                    push(c, v);
                }
            }
        }
        return Ok((probes, columns));
    }
    for name in names {
        if name.contains('*') {
            let mut matched = false;
            for (c, f) in fmus.iter().enumerate() {
                for v in f.variables() {
                    if v.var_type == VarType::Real
                        && glob(name, &format!("{}.{}", components[c], v.name))
                    {
                        push(c, v);
                        matched = true;
                    }
                }
            }
            if !matched {
                return Err(Error::Record(format!(
                    "output pattern '{name}' matches no Real variable"
                )));
            }
            continue;
        }
        let c = crate::params::component_of(name, components).ok_or_else(|| {
            Error::Record(format!(
                "output '{name}' must be <component>.<variable> with a component of the system ({})",
                components.join(", ")
            ))
        })?;
        let var = &name[components[c].len() + 1..];
        let v = fmus[c]
            .variables()
            .iter()
            .find(|v| v.name == var)
            .ok_or_else(|| {
                Error::Record(format!(
                    "output '{name}': component '{}' has no variable '{var}'",
                    components[c]
                ))
            })?;
        if v.var_type != VarType::Real {
            return Err(Error::Record(format!(
                "output '{name}' is {:?}; only Real variables are recorded",
                v.var_type
            )));
        }
        push(c, v);
    }
    Ok((probes, columns))
}

/// Whether `text` matches `pattern`, where `*` stands for any run of characters.
pub fn glob(pattern: &str, text: &str) -> bool {
    let parts: Vec<&str> = pattern.split('*').collect();
    if parts.len() == 1 {
        return pattern == text;
    }
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if !text.starts_with(first) || text.len() < first.len() + last.len() || !text.ends_with(last) {
        return false;
    }
    let mut rest = &text[first.len()..text.len() - last.len()];
    for mid in &parts[1..parts.len() - 1] {
        match rest.find(mid) {
            Some(i) => rest = &rest[i + mid.len()..],
            None => return false,
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::glob;

    #[test]
    fn glob_matches_runs_of_characters() {
        assert!(glob("bridge.*", "bridge.span[1].accel"));
        assert!(glob("*.accel", "bridge.span[1].accel"));
        assert!(glob("bridge.span[*].a*l", "bridge.span[12].accel"));
        assert!(glob("a*a", "aa"));
        assert!(!glob("a*a", "a"));
        assert!(!glob("bridge.*.peak", "bridge.span[1].accel"));
        assert!(glob("exact", "exact") && !glob("exact", "exactly"));
    }
}
