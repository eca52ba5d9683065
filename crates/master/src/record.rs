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
/// every column; no row is held. `None` as the writer keeps the extremes only. Values are
/// written in the shortest form that reads back to the same `f64` (`ryu`: `1e-5`, `0.0`),
/// numbers need no quoting, so a row is formatted straight into one line buffer.
pub struct CsvStream<W: std::io::Write> {
    out: Option<W>,
    extremes: RunningExtremes,
    line: Vec<u8>,
    number: ryu::Buffer,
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
                w.flush().map_err(csv_error)?;
                Some(w.into_inner().map_err(csv_error)?)
            }
            None => None,
        };
        Ok(CsvStream {
            out,
            extremes: RunningExtremes::new(columns),
            line: Vec::new(),
            number: ryu::Buffer::new(),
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
            self.line.clear();
            for (k, &v) in std::iter::once(&t).chain(row).enumerate() {
                if k > 0 {
                    self.line.push(b',');
                }
                self.line
                    .extend_from_slice(self.number.format(v).as_bytes());
            }
            self.line.push(b'\n');
            w.write_all(&self.line).map_err(csv_error)?;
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
    use super::{Column, CsvStream, Recording, RowSink, glob};

    #[test]
    fn a_stream_writes_what_a_recording_holds_and_the_same_extremes() {
        let columns = vec![
            Column {
                name: "a.x".into(),
                unit: Some("m".into()),
            },
            Column {
                name: "b.y".into(),
                unit: None,
            },
        ];
        let rows = [
            (0.0, [1e-5, -0.0]),
            (0.001, [-2.5, 3.0e12]),
            (0.002, [f64::NAN, 1.0 / 3.0]),
        ];
        let mut rec = Recording {
            columns: columns.clone(),
            ..Default::default()
        };
        let mut stream = CsvStream::new(Some(Vec::new()), &columns).unwrap();
        for (t, r) in &rows {
            rec.push(*t, r).unwrap();
            stream.push(*t, r).unwrap();
        }
        assert_eq!(stream.held_rows(), 0);
        let bytes = stream.out.take().unwrap();
        let ext = stream.finish().unwrap();
        assert_eq!(ext.rows(), 3);
        let (a, b) = (rec.extremes(), ext.extremes());
        for (x, y) in a.iter().zip(&b) {
            assert_eq!((x.min, x.max, x.peak_abs), (y.min, y.max, y.peak_abs));
            assert!(x.last == y.last || (x.last.is_nan() && y.last.is_nan()));
        }
        // Every value reads back to the same bits.
        let text = String::from_utf8(bytes).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next().unwrap(), "time_s,a.x [m],b.y");
        for ((t, r), line) in rows.iter().zip(lines) {
            let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
            assert_eq!(v[0].to_bits(), t.to_bits());
            for (got, want) in v[1..].iter().zip(r) {
                assert!(got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()));
            }
        }
    }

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
