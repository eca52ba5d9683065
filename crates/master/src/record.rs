//! Recording a run: which variables (`<component>.<variable>`, `*` wildcards allowed),
//! read per component in one `get_real` call, kept as rows, written as CSV with the unit
//! in each column name, and summarised by their extremes.

use crate::error::Error;
use crate::fmu::FmuSubsystem;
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
        let mut h = vec!["time_s".to_string()];
        h.extend(self.columns.iter().map(|c| match &c.unit {
            Some(u) => format!("{} [{u}]", c.name),
            None => c.name.clone(),
        }));
        h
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

/// Resolve `<component>.<variable>` names (longest component-name match), or take every
/// Real output when `names` is empty.
pub(crate) fn probes(
    fmus: &[FmuSubsystem],
    components: &[String],
    names: &[String],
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
        for (c, f) in fmus.iter().enumerate() {
            for v in f.variables() {
                if v.causality == Causality::Output && v.var_type == VarType::Real {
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
