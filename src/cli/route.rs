//! `curvebridge route`: print the alignment (chainage, plan position, heading, curvature,
//! cant) of a route file or of the embedded seed S-curve.

use curvebridge_track::{Element, Route, TrackPoint};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `curvebridge route`.
#[derive(clap::Args, Debug)]
#[command(after_help = "\
Examples:
  curvebridge route                         table of the seed S-curve every 50 m
  curvebridge route --step 10 --csv > s.csv  CSV with units in the column names
  curvebridge route --route line.toml --json
  curvebridge route --elements              start/end chainage, radius, hand, cant
  curvebridge route --toml > my-line.toml   the default route file, to edit
  curvebridge route --plot route.svg        plan, curvature, cant and heading figure

Conventions: heading from global X towards Z (Z is right of X, Y up); curvature
positive for a left-hand curve; cant positive when the right rail is higher
(h = 1.5 m · sin γ). The route file format is described in docs/track.md.")]
pub struct Args {
    /// Route file (TOML). Default: the embedded seed S-curve (examples/s-curve/route.toml).
    #[arg(long, value_name = "FILE")]
    pub route: Option<PathBuf>,
    /// Spacing of the printed points (m); the end of the route is always printed.
    #[arg(
        long,
        value_name = "M",
        default_value_t = 50.0,
        allow_negative_numbers = true
    )]
    pub step: f64,
    /// Print JSON (an array of objects whose keys carry their unit).
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Print CSV with a header naming each column and its unit.
    #[arg(long)]
    pub csv: bool,
    /// Print the element list instead of points.
    #[arg(long)]
    pub elements: bool,
    /// Print the route file itself (the annotated source for the embedded default): a
    /// starting point for your own line.
    #[arg(long, conflicts_with_all = ["json", "csv", "elements"])]
    pub toml: bool,
    /// Also draw the route (plan, curvature, cant, heading along the chainage) into this
    /// figure (.svg or .png).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
}

/// One printed point.
#[derive(serde::Serialize)]
struct Row {
    s_m: f64,
    x_m: f64,
    z_m: f64,
    heading_rad: f64,
    curvature_1_per_m: f64,
    cant_rad: f64,
    cant_mm: f64,
    element: &'static str,
    element_no: usize,
}

/// One printed element.
#[derive(serde::Serialize)]
struct ElementRow {
    element_no: usize,
    element: &'static str,
    start_m: f64,
    end_m: f64,
    length_m: f64,
    radius_m: Option<f64>,
    hand: Option<&'static str>,
    curvature_start_1_per_m: f64,
    curvature_end_1_per_m: f64,
    cant_start_mm: f64,
    cant_end_mm: f64,
    /// |Δh| / length (‰).
    cant_ramp_permille: f64,
    heading_change_deg: f64,
}

fn row(route: &Route, p: &TrackPoint) -> Row {
    let (kind, i) = route.element_at(p.s);
    Row {
        s_m: p.s,
        x_m: p.x,
        z_m: p.z,
        heading_rad: p.heading,
        curvature_1_per_m: p.curvature,
        cant_rad: p.cant,
        cant_mm: p.cant_height_m() * 1e3,
        element: kind.name(),
        element_no: i + 1,
    }
}

fn element_row(i: usize, e: &Element) -> ElementRow {
    ElementRow {
        element_no: i + 1,
        element: e.kind.name(),
        start_m: e.start_m,
        end_m: e.end_m,
        length_m: e.length_m(),
        radius_m: e.radius_m,
        hand: e.hand.map(|h| match h {
            curvebridge_track::Hand::Left => "left",
            curvebridge_track::Hand::Right => "right",
        }),
        curvature_start_1_per_m: e.curvature_start_1_per_m,
        curvature_end_1_per_m: e.curvature_end_1_per_m,
        cant_start_mm: e.cant_start_m * 1e3,
        cant_end_mm: e.cant_end_m * 1e3,
        cant_ramp_permille: (e.cant_end_m - e.cant_start_m).abs() / e.length_m() * 1e3,
        heading_change_deg: e.deflection_rad().to_degrees() + 0.0, // no "-0"
    }
}

/// Run `curvebridge route`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let route = super::source::route(args.route.as_deref())?;
    let text = if args.toml {
        match &args.route {
            Some(_) => route.to_toml_string(),
            None => curvebridge_track::route::DEFAULT_ROUTE_TOML.to_string(),
        }
    } else if args.elements {
        render_elements(&route, &args)?
    } else {
        render_points(&route, &args)?
    };
    print!("{text}");
    if let Some(path) = &args.plot {
        plot(&route, path)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

/// Four panels: plan seen from above (X to the right, −Z up so that a left-hand curve
/// turns left on the page), curvature, cant and heading against the chainage.
fn plot(route: &Route, path: &std::path::Path) -> anyhow::Result<()> {
    use curvebridge_plot::{Figure, LinePlot, Series};
    let step = (route.length() / 2000.0).max(0.5);
    let pts = route.sample(step)?;
    let along = |f: &dyn Fn(&TrackPoint) -> f64| pts.iter().map(|p| (p.s, f(p))).collect();
    let (xs, zs): (Vec<f64>, Vec<f64>) = pts.iter().map(|p| (p.x, -p.z)).unzip();
    let lo = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    // Equal scales on both plan axes (square panels).
    let half = 0.55 * (hi(&xs) - lo(&xs)).max(hi(&zs) - lo(&zs)).max(1.0);
    let (cx, cz) = (0.5 * (hi(&xs) + lo(&xs)), 0.5 * (hi(&zs) + lo(&zs)));
    let mut plan = LinePlot::new(route.name(), "X (m)", "−Z (m)").with_series(Series::from_xy(
        "centreline",
        &xs,
        &zs,
    ));
    plan.x_range = Some((cx - half, cx + half));
    plan.y_range = Some((cz - half, cz + half));
    let panels = vec![
        Figure::Line(plan),
        Figure::Line(
            LinePlot::new("Curvature (left +)", "s (m)", "ρ (1/km)")
                .with_series(Series::new("ρ", along(&|p| p.curvature * 1e3))),
        ),
        Figure::Line(
            LinePlot::new("Cant (right rail up +)", "s (m)", "h (mm)")
                .with_series(Series::new("h", along(&|p| p.cant_height_m() * 1e3))),
        ),
        Figure::Line(
            LinePlot::new("Heading", "s (m)", "α (°)")
                .with_series(Series::new("α", along(&|p| p.heading.to_degrees()))),
        ),
    ];
    let figure = Figure::Panels {
        title: String::new(),
        columns: 2,
        panels,
    };
    curvebridge_plot::save(&figure, path, (1200, 1200))?;
    Ok(())
}

fn render_points(route: &Route, args: &Args) -> anyhow::Result<String> {
    let rows: Vec<Row> = route
        .sample(args.step)?
        .iter()
        .map(|p| row(route, p))
        .collect();
    let mut out = String::new();
    if args.json {
        out = serde_json::to_string_pretty(&rows)? + "\n";
    } else if args.csv {
        out.push_str(
            "s_m,x_m,z_m,heading_rad,curvature_1_per_m,cant_rad,cant_mm,element,element_no\n",
        );
        for r in &rows {
            writeln!(
                out,
                "{},{},{},{},{},{},{},{},{}",
                r.s_m,
                r.x_m,
                r.z_m,
                r.heading_rad,
                r.curvature_1_per_m,
                r.cant_rad,
                r.cant_mm,
                r.element,
                r.element_no
            )?;
        }
    } else {
        writeln!(
            out,
            "{} ({}): {:.1} m, {} elements",
            route.name(),
            route.origin(),
            route.length(),
            route.elements().len()
        )?;
        writeln!(
            out,
            "{:>9} {:>10} {:>10} {:>9} {:>9} {:>8}  element",
            "s (m)", "X (m)", "Z (m)", "α (°)", "R (m)", "h (mm)"
        )?;
        for r in &rows {
            let radius = if r.curvature_1_per_m.abs() > 1e-12 {
                format!("{:.0}", 1.0 / r.curvature_1_per_m)
            } else {
                "∞".to_string()
            };
            writeln!(
                out,
                "{:>9.1} {:>10.2} {:>10.2} {:>9.3} {:>9} {:>8.1}  {} {}",
                r.s_m,
                r.x_m,
                r.z_m,
                r.heading_rad.to_degrees(),
                radius,
                r.cant_mm,
                r.element_no,
                r.element
            )?;
        }
        out.push_str("R is signed (left positive); h > 0 raises the right rail.\n");
    }
    Ok(out)
}

fn render_elements(route: &Route, args: &Args) -> anyhow::Result<String> {
    let rows: Vec<ElementRow> = route
        .elements()
        .iter()
        .enumerate()
        .map(|(i, e)| element_row(i, e))
        .collect();
    let opt = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
    let mut out = String::new();
    if args.json {
        out = serde_json::to_string_pretty(&rows)? + "\n";
    } else if args.csv {
        out.push_str("element_no,element,start_m,end_m,length_m,radius_m,hand,curvature_start_1_per_m,curvature_end_1_per_m,cant_start_mm,cant_end_mm,cant_ramp_permille,heading_change_deg\n");
        for r in &rows {
            writeln!(
                out,
                "{},{},{},{},{},{},{},{},{},{},{},{},{}",
                r.element_no,
                r.element,
                r.start_m,
                r.end_m,
                r.length_m,
                opt(r.radius_m),
                r.hand.unwrap_or(""),
                r.curvature_start_1_per_m,
                r.curvature_end_1_per_m,
                r.cant_start_mm,
                r.cant_end_mm,
                r.cant_ramp_permille,
                r.heading_change_deg
            )?;
        }
    } else {
        writeln!(
            out,
            "{} ({}): {:.1} m",
            route.name(),
            route.origin(),
            route.length()
        )?;
        writeln!(
            out,
            "{:>3}  {:<10} {:>9} {:>9} {:>8} {:>7} {:<5} {:>8} {:>8} {:>8} {:>8}",
            "no",
            "kind",
            "start (m)",
            "end (m)",
            "len (m)",
            "R (m)",
            "hand",
            "h0 (mm)",
            "h1 (mm)",
            "ramp (‰)",
            "Δα (°)"
        )?;
        for r in &rows {
            writeln!(
                out,
                "{:>3}  {:<10} {:>9.1} {:>9.1} {:>8.1} {:>7} {:<5} {:>8.1} {:>8.1} {:>8.2} {:>8.2}",
                r.element_no,
                r.element,
                r.start_m,
                r.end_m,
                r.length_m,
                opt(r.radius_m),
                r.hand.unwrap_or("-"),
                r.cant_start_mm,
                r.cant_end_mm,
                r.cant_ramp_permille,
                r.heading_change_deg
            )?;
        }
    }
    Ok(out)
}
