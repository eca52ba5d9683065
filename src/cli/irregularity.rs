//! `curvebridge irregularity`: generate an FRA track-irregularity sample and write it as
//! CSV (profile, alignment, cross-level and the four rail irregularities, in m).

use anyhow::Context;
use curvebridge_track::{Irregularity, IrregularityParams, Sampling};
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `curvebridge irregularity`.
#[derive(clap::Args, Debug)]
#[command(after_help = "\
Examples:
  curvebridge irregularity --class 5 --length 2000 --seed 1 --out irr.csv
  curvebridge irregularity --class 6 --length 500 --band 2,80 --step 0.25 --out -
  curvebridge irregularity --class 5 --length 5000 --check --out irr.csv

Columns: s_m, profile_m, alignment_m, crosslevel_m, left_vertical_m, right_vertical_m,
left_lateral_m, right_lateral_m. Vertical is positive up, lateral positive to the
right, cross-level = right rail − left rail. The first 20 m fade in from zero. The same
class, length, seed and band give the same sample on every machine.")]
pub struct Args {
    /// FRA class, 1 (worst) to 6 (best); the seed paper uses 5.
    #[arg(long, default_value_t = 5)]
    pub class: u8,
    /// Sample length (m).
    #[arg(
        long,
        value_name = "M",
        default_value_t = 2000.0,
        allow_negative_numbers = true
    )]
    pub length: f64,
    /// Seed of the random phases.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Wavelength band MIN,MAX (m).
    #[arg(
        long,
        value_name = "MIN,MAX",
        default_value = "1,50",
        allow_hyphen_values = true
    )]
    pub band: String,
    /// Spacing of the output rows (m).
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.1,
        allow_negative_numbers = true
    )]
    pub step: f64,
    /// Output CSV file; `-` writes to standard output.
    #[arg(long, value_name = "FILE", default_value = "-")]
    pub out: PathBuf,
    /// Also print, on standard error, the sample's Welch PSD against the FRA target in
    /// each octave band (RMS and variance ratio per channel).
    #[arg(long)]
    pub check: bool,
}

fn parse_band(text: &str) -> anyhow::Result<(f64, f64)> {
    let bad = || anyhow::anyhow!("--band {text:?}: expected MIN,MAX in metres, e.g. 1,50");
    let (a, b) = text.split_once(',').ok_or_else(bad)?;
    let a: f64 = a.trim().parse().map_err(|_| bad())?;
    let b: f64 = b.trim().parse().map_err(|_| bad())?;
    Ok((a, b))
}

/// Run `curvebridge irregularity`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let (band_min_m, band_max_m) = parse_band(&args.band)?;
    let params = IrregularityParams {
        class: args.class,
        length_m: args.length,
        seed: args.seed,
        band_min_m,
        band_max_m,
        origin_m: 0.0,
    };
    params.validate()?;
    if !(args.step.is_finite() && args.step > 0.0) {
        anyhow::bail!("--step {}: must be > 0", args.step);
    }
    let rows = (args.length / args.step).floor() as usize + 1;
    if rows > 20_000_000 {
        anyhow::bail!(
            "--step {}: {rows} rows is too many (limit 20 million)",
            args.step
        );
    }
    let sampling = Sampling {
        step_m: Sampling::default().step_m.min(band_min_m / 4.0),
        ..Sampling::default()
    };
    let irr = Irregularity::generate_with(&params, &sampling)?;

    let mut text = String::with_capacity(rows * 120);
    text.push_str("s_m,profile_m,alignment_m,crosslevel_m,left_vertical_m,right_vertical_m,left_lateral_m,right_lateral_m\n");
    let mut sum2 = [0.0f64; 3];
    let mut counted = 0usize;
    for k in 0..rows {
        let s = k as f64 * args.step;
        let r = irr.at(s);
        if s >= sampling.fade_m {
            sum2[0] += r.profile * r.profile;
            sum2[1] += r.alignment * r.alignment;
            sum2[2] += r.crosslevel * r.crosslevel;
            counted += 1;
        }
        use std::fmt::Write as _;
        writeln!(
            text,
            "{s},{:e},{:e},{:e},{:e},{:e},{:e},{:e}",
            r.profile,
            r.alignment,
            r.crosslevel,
            r.left_vertical,
            r.right_vertical,
            r.left_lateral,
            r.right_lateral
        )?;
    }
    let to_stdout = args.out.as_os_str() == "-";
    if to_stdout {
        std::io::stdout().write_all(text.as_bytes())?;
    } else {
        std::fs::write(&args.out, &text)
            .with_context(|| format!("writing {}", args.out.display()))?;
    }
    let target = params.target_rms()?;
    let rms = |i: usize| (sum2[i] / counted.max(1) as f64).sqrt() * 1e3;
    eprintln!(
        "{}: {rows} rows, FRA class {} over {} m, band {}-{} m, seed {}; RMS profile {:.2} mm (closed form {:.2}), alignment {:.2} ({:.2}), cross-level {:.2} ({:.2})",
        if to_stdout {
            "stdout".to_string()
        } else {
            args.out.display().to_string()
        },
        params.class,
        params.length_m,
        band_min_m,
        band_max_m,
        params.seed,
        rms(0),
        target[0] * 1e3,
        rms(1),
        target[1] * 1e3,
        rms(2),
        target[2] * 1e3
    );
    if args.check {
        eprintln!(
            "{:<11} {:>16} {:>16} {:>16} {:>9}",
            "channel", "wavelength (m)", "target RMS (mm)", "sample RMS (mm)", "var ratio"
        );
        for r in curvebridge_track::irregularity::octave_check(&irr)? {
            eprintln!(
                "{:<11} {:>16} {:>16.3} {:>16.3} {:>9.3}",
                r.channel,
                format!("{:.2}-{:.2}", r.wavelength_min_m, r.wavelength_max_m),
                r.target_rms_m * 1e3,
                r.sample_rms_m * 1e3,
                r.ratio
            );
        }
    }
    Ok(())
}
