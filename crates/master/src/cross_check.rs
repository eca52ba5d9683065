//! FMI Cross-Check test cases (the rules of modelica/fmi-cross-check): for each FMU of a
//! coupled pair, the folder `fmus/<2.0|3.0>/cs/<platform>/<tool>/<version>/<model>/` with
//! `<model>.fmu`, `<model>_in.csv` (the inputs, recorded from the coupled run),
//! `<model>_ref.csv` (at most [`MAX_REFERENCE_VARIABLES`] outputs of the FMU run alone
//! from that input file) and `<model>_ref.opt` (StepSize, StartTime, StopTime, RelTol).
//!
//! How the references are made:
//! 1. The two FMUs run coupled at their default parameters (an importer of a cross-check
//!    case sets none), every output connected to the input of the same name, with
//!    inputs held over each step of `StepSize` (Jacobi, no extrapolation).
//! 2. Each FMU's inputs are sampled every `m` steps, `m` the smallest that keeps the file
//!    within [`MAX_FILE_BYTES`]; inputs that never leave their start value are left out
//!    (the FMU keeps its start value, as the importer leaves it).
//! 3. Each FMU then runs alone as an importer runs a cross-check case (FMPy's
//!    `simulate_fmu` with `input=` and `output_interval=StepSize`): at each communication
//!    point `t_k = StartTime + k·StepSize` every input is set to the linear interpolation
//!    of the `_in.csv` rows around `t_k` (the values read back from the written text, so
//!    the importer's and this run's inputs are the same numbers), then it steps to
//!    `t_{k+1}`. Its outputs at the `_in.csv` times are the reference; the reference
//!    variables are the first outputs that vary, in variable order.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use curvebridge_cosim::{Causality, Start, Subsystem, VarType};

use crate::error::Error;
use crate::fmu::LoadOptions;
use crate::loaded::LoadedFmu;

/// The most reference variables a case may have (the cross-check rules).
pub const MAX_REFERENCE_VARIABLES: usize = 10;
/// The largest CSV file the rules allow (1 MB; FMPy's validator reads 1e6 bytes).
pub const MAX_FILE_BYTES: usize = 1_000_000;

/// What to write.
#[derive(Debug, Clone)]
pub struct Case<'a> {
    /// `2.0` or `3.0`.
    pub fmi_version: &'a str,
    /// Platform folders to write the same case into (`linux64`, `win64`, `x86_64-linux`…).
    pub platforms: Vec<String>,
    pub tool: &'a str,
    pub tool_version: &'a str,
    /// Communication step (s).
    pub step: f64,
    pub stop_time: f64,
}

/// One written case folder per FMU and platform.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Written {
    pub model: String,
    pub dirs: Vec<PathBuf>,
    pub inputs: usize,
    pub input_rows: usize,
    pub reference: Vec<String>,
}

fn err(what: impl Into<String>) -> Error {
    Error::System(what.into())
}

/// A loaded FMU's Real inputs and outputs by name.
struct Port {
    inputs: Vec<(String, u32, f64)>,
    outputs: Vec<(String, u32)>,
}

fn ports(f: &LoadedFmu) -> Port {
    let mut inputs = Vec::new();
    let mut outputs = Vec::new();
    for v in f.variables() {
        if v.var_type != VarType::Real {
            continue;
        }
        match v.causality {
            Causality::Input => {
                let start = match v.start {
                    Some(Start::Real(x)) => x,
                    _ => 0.0,
                };
                inputs.push((v.name.clone(), v.value_reference, start));
            }
            Causality::Output => outputs.push((v.name.clone(), v.value_reference)),
            _ => {}
        }
    }
    Port { inputs, outputs }
}

fn load(fmu: &Path, name: &str) -> crate::Result<LoadedFmu> {
    let mut f = LoadedFmu::load(fmu, name, &LoadOptions::default())?;
    f.set_no_rollback(true);
    Ok(f)
}

fn sim(e: curvebridge_cosim::SubsystemError, what: &str) -> Error {
    err(format!("{what}: {e}"))
}

/// Write the cross-check folders of the coupled pair `fmus` (model name, `.fmu`) under
/// `root`.
pub fn write(root: &Path, fmus: &[(&str, &Path)], case: &Case<'_>) -> crate::Result<Vec<Written>> {
    let h = case.step;
    let n = (case.stop_time / h).round() as usize;
    if h.is_nan() || h <= 0.0 || n == 0 || ((n as f64) * h - case.stop_time).abs() > 1e-9 {
        return Err(err(format!(
            "cross-check: stop time {} s is not a whole number of {h} s steps",
            case.stop_time
        )));
    }
    let times: Vec<f64> = (0..=n).map(|k| k as f64 * h).collect();
    // 1. The coupled run: the inputs each FMU receives at every communication point.
    let mut coupled: Vec<LoadedFmu> = fmus
        .iter()
        .map(|(name, p)| load(p, name))
        .collect::<crate::Result<_>>()?;
    let port: Vec<Port> = coupled.iter().map(ports).collect();
    // For each FMU, each input: (source FMU, its output's reference), by name.
    let mut wiring: Vec<Vec<Option<(usize, u32)>>> = Vec::new();
    for (i, p) in port.iter().enumerate() {
        wiring.push(
            p.inputs
                .iter()
                .map(|(name, _, _)| {
                    port.iter().enumerate().find_map(|(j, q)| {
                        (j != i)
                            .then(|| q.outputs.iter().find(|(o, _)| o == name))
                            .flatten()
                            .map(|(_, vr)| (j, *vr))
                    })
                })
                .collect(),
        );
    }
    for f in coupled.iter_mut() {
        f.setup(0.0, Some(case.stop_time))
            .map_err(|e| sim(e, "cross-check coupled run: set-up"))?;
    }
    let mut history: Vec<Vec<Vec<f64>>> = port.iter().map(|_| Vec::with_capacity(n + 1)).collect();
    let mut out_now: Vec<Vec<f64>> = vec![Vec::new(); coupled.len()];
    for (k, &t) in times.iter().enumerate() {
        for (j, f) in coupled.iter().enumerate() {
            let vrs: Vec<u32> = port[j].outputs.iter().map(|o| o.1).collect();
            out_now[j].resize(vrs.len(), 0.0);
            f.get_real(&vrs, &mut out_now[j])
                .map_err(|e| sim(e, "cross-check coupled run: outputs"))?;
        }
        for (i, f) in coupled.iter_mut().enumerate() {
            let mut vrs = Vec::new();
            let mut vals = Vec::new();
            let mut row = Vec::with_capacity(port[i].inputs.len());
            for ((_, vr, start), w) in port[i].inputs.iter().zip(&wiring[i]) {
                let v = match w {
                    Some((j, ovr)) => {
                        let o = port[*j]
                            .outputs
                            .iter()
                            .position(|x| x.1 == *ovr)
                            .unwrap_or(0);
                        out_now[*j][o]
                    }
                    None => *start,
                };
                vrs.push(*vr);
                vals.push(v);
                row.push(v);
            }
            history[i].push(row);
            if k == n {
                continue;
            }
            f.set_real(&vrs, &vals)
                .map_err(|e| sim(e, "cross-check coupled run: inputs"))?;
            if k == 0 {
                f.initialize()
                    .map_err(|e| sim(e, "cross-check coupled run: initialise"))?;
            }
        }
        if k < n {
            for f in coupled.iter_mut() {
                f.do_step(t, times[k + 1] - t)
                    .map_err(|e| sim(e, &format!("cross-check coupled run: step at {t} s")))?;
            }
        }
    }
    drop(coupled);
    // 2. and 3. per FMU.
    let mut written = Vec::new();
    for (i, (model, fmu)) in fmus.iter().enumerate() {
        let kept: Vec<usize> = (0..port[i].inputs.len())
            .filter(|&c| history[i].iter().any(|r| r[c] != port[i].inputs[c].2))
            .collect();
        let (in_csv, in_times, in_rows) = input_file(&port[i], &kept, &history[i], &times)?;
        let (ref_csv, reference) = standalone(
            fmu,
            model,
            &port[i],
            &kept,
            case,
            &times,
            (&in_times, &in_rows),
        )?;
        let opt = format!(
            "StepSize,{h:e}\nStartTime,0\nStopTime,{}\nRelTol,1e-4\n",
            case.stop_time
        );
        let mut dirs = Vec::new();
        for platform in &case.platforms {
            let dir = root
                .join("fmus")
                .join(case.fmi_version)
                .join("cs")
                .join(platform)
                .join(case.tool)
                .join(case.tool_version)
                .join(model);
            std::fs::create_dir_all(&dir)
                .map_err(|e| err(format!("cannot create {}: {e}", dir.display())))?;
            let put = |name: String, bytes: &[u8]| {
                let p = dir.join(name);
                std::fs::write(&p, bytes)
                    .map_err(|e| err(format!("cannot write {}: {e}", p.display())))
            };
            let fmu_bytes = std::fs::read(fmu)
                .map_err(|e| err(format!("cannot read {}: {e}", fmu.display())))?;
            put(format!("{model}.fmu"), &fmu_bytes)?;
            put(format!("{model}_in.csv"), in_csv.as_bytes())?;
            put(format!("{model}_ref.csv"), ref_csv.as_bytes())?;
            put(format!("{model}_ref.opt"), opt.as_bytes())?;
            dirs.push(dir);
        }
        written.push(Written {
            model: model.to_string(),
            dirs,
            inputs: kept.len(),
            input_rows: in_times.len(),
            reference,
        });
    }
    Ok(written)
}

/// The `_in.csv` text of the kept inputs, sampled every `m` steps (the smallest `m` that
/// fits [`MAX_FILE_BYTES`]), and the times and values read back from that text.
#[allow(clippy::type_complexity)]
fn input_file(
    port: &Port,
    kept: &[usize],
    history: &[Vec<f64>],
    times: &[f64],
) -> crate::Result<(String, Vec<f64>, Vec<Vec<f64>>)> {
    let n = times.len() - 1;
    for m in (1..=n).filter(|&m| n.is_multiple_of(m)) {
        let mut text = String::from("time");
        for &c in kept {
            write!(text, ",{}", port.inputs[c].0).ok();
        }
        text.push('\n');
        let mut rows_t = Vec::new();
        let mut rows = Vec::new();
        for k in (0..=n).step_by(m) {
            let mut line = format!("{:e}", times[k]);
            for &c in kept {
                write!(line, ",{:.7e}", history[k][c]).ok();
            }
            text.push_str(&line);
            text.push('\n');
            // The numbers an importer reads.
            let mut parts = line
                .split(',')
                .map(|s| s.parse::<f64>().unwrap_or(f64::NAN));
            rows_t.push(parts.next().unwrap_or(f64::NAN));
            rows.push(parts.collect());
            if text.len() > MAX_FILE_BYTES {
                break;
            }
        }
        if text.len() <= MAX_FILE_BYTES {
            return Ok((text, rows_t, rows));
        }
    }
    Err(err(format!(
        "cross-check: {} inputs do not fit a {MAX_FILE_BYTES}-byte input file",
        kept.len()
    )))
}

/// numpy's `interp` as FMPy's `Input.interpolate` computes it, at `t` over `rows`.
fn interpolate(t: f64, times: &[f64], rows: &[Vec<f64>], out: &mut [f64]) {
    let i0 = times.partition_point(|&x| x < t);
    if i0 == 0 || i0 == times.len() {
        let r = &rows[if i0 == 0 { 0 } else { times.len() - 1 }];
        out.copy_from_slice(r);
        return;
    }
    let (t0, t1) = (times[i0 - 1], times[i0]);
    let w0 = (t1 - t) / (t1 - t0);
    let w1 = 1.0 - w0;
    for ((o, a), b) in out.iter_mut().zip(&rows[i0 - 1]).zip(&rows[i0]) {
        *o = w0 * a + w1 * b;
    }
}

/// Run `fmu` alone from the input rows; the `_ref.csv` text and its variables.
fn standalone(
    fmu: &Path,
    model: &str,
    port: &Port,
    kept: &[usize],
    case: &Case<'_>,
    times: &[f64],
    input: (&[f64], &[Vec<f64>]),
) -> crate::Result<(String, Vec<String>)> {
    let (in_t, in_rows) = input;
    let mut f = load(fmu, model)?;
    let what = |s: &str| format!("cross-check run of {model} alone: {s}");
    let vrs: Vec<u32> = kept.iter().map(|&c| port.inputs[c].1).collect();
    let mut u = vec![0.0; vrs.len()];
    let out_vrs: Vec<u32> = port.outputs.iter().map(|o| o.1).collect();
    let mut y = vec![0.0; out_vrs.len()];
    let mut samples: Vec<(f64, Vec<f64>)> = Vec::new();
    // FMPy's order: enter initialisation, inputs at the start, exit, outputs at the start;
    // then per step the inputs at its start, the step, the outputs at its end.
    f.setup(0.0, Some(case.stop_time))
        .map_err(|e| sim(e, &what("set-up")))?;
    interpolate(times[0], in_t, in_rows, &mut u);
    if !vrs.is_empty() {
        f.set_real(&vrs, &u).map_err(|e| sim(e, &what("inputs")))?;
    }
    f.initialize().map_err(|e| sim(e, &what("initialise")))?;
    let mut next_sample = 0;
    for (k, &t) in times.iter().enumerate() {
        if k > 0 {
            let t0 = times[k - 1];
            interpolate(t0, in_t, in_rows, &mut u);
            if !vrs.is_empty() {
                f.set_real(&vrs, &u).map_err(|e| sim(e, &what("inputs")))?;
            }
            f.do_step(t0, t - t0)
                .map_err(|e| sim(e, &what(&format!("step at {t0} s"))))?;
        }
        if next_sample < in_t.len() && (t - in_t[next_sample]).abs() <= 1e-9 {
            f.get_real(&out_vrs, &mut y)
                .map_err(|e| sim(e, &what("outputs")))?;
            samples.push((t, y.clone()));
            next_sample += 1;
        }
    }
    drop(f);
    let chosen = reference_variables(&port.outputs, &samples);
    let mut text = String::from("time");
    for &j in &chosen {
        write!(text, ",{}", port.outputs[j].0).ok();
    }
    text.push('\n');
    for (t, row) in &samples {
        write!(text, "{t:e}").ok();
        for &j in &chosen {
            write!(text, ",{:e}", row[j]).ok();
        }
        text.push('\n');
    }
    if text.len() > MAX_FILE_BYTES {
        return Err(err(format!(
            "cross-check: the reference of {model} exceeds {MAX_FILE_BYTES} bytes"
        )));
    }
    Ok((
        text,
        chosen.iter().map(|&j| port.outputs[j].0.clone()).collect(),
    ))
}

/// The reference variables: of the outputs that vary, the first of each kind (the name
/// with its indices removed, `wheelset[3].rail_y` → `wheelset[].rail_y`), at most
/// [`MAX_REFERENCE_VARIABLES`] spread evenly over the kinds in variable order; outputs
/// that do not vary only when too few do.
fn reference_variables(outputs: &[(String, u32)], samples: &[(f64, Vec<f64>)]) -> Vec<usize> {
    let varies = |j: usize| samples.iter().any(|s| s.1[j] != samples[0].1[j]);
    let kind = |name: &str| {
        let mut k = String::new();
        let mut depth = 0;
        for c in name.chars() {
            match c {
                '[' => {
                    depth += 1;
                    k.push(c);
                }
                ']' => {
                    depth -= 1;
                    k.push(c);
                }
                _ if depth > 0 => {}
                _ => k.push(c),
            }
        }
        k
    };
    let mut kinds: Vec<String> = Vec::new();
    let mut first: Vec<usize> = Vec::new();
    for j in (0..outputs.len()).filter(|&j| varies(j)) {
        let k = kind(&outputs[j].0);
        if !kinds.contains(&k) {
            kinds.push(k);
            first.push(j);
        }
    }
    let m = MAX_REFERENCE_VARIABLES;
    let mut chosen: Vec<usize> = if first.len() <= m {
        first
    } else {
        (0..m).map(|i| first[i * first.len() / m]).collect()
    };
    for j in 0..outputs.len() {
        if chosen.len() >= m {
            break;
        }
        if !chosen.contains(&j) && (varies(j) || chosen.len() < m) {
            chosen.push(j);
        }
    }
    chosen.sort_unstable();
    chosen
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FMPy's interpolation: held before the first and after the last row, exact at the
    /// rows, linear between.
    #[test]
    fn interpolation_is_fmpys() {
        let t = [0.0, 1.0, 3.0];
        let rows = vec![vec![1.0], vec![3.0], vec![-1.0]];
        let mut o = [0.0];
        for (at, want) in [
            (-1.0, 1.0),
            (0.0, 1.0),
            (0.5, 2.0),
            (1.0, 3.0),
            (2.0, 1.0),
            (3.0, -1.0),
            (9.0, -1.0),
        ] {
            interpolate(at, &t, &rows, &mut o);
            assert_eq!(o[0], want, "at {at}");
        }
    }
}
