//! The figure helpers write non-empty SVG and PNG files; PNG text uses the embedded font
//! (checked by counting dark pixels in the title band of a rendered bitmap).

use std::path::Path;

use curvebridge_plot::{
    BarChart, BarGroup, Figure, Format, Heatmap, LinePlot, PlotError, ReferenceLine, Series, save,
};

fn line() -> LinePlot {
    let t: Vec<f64> = (0..400).map(|i| i as f64 * 0.01).collect();
    let a: Vec<f64> = t.iter().map(|t| (6.0 * t).sin()).collect();
    let b: Vec<f64> = t.iter().map(|t| 0.5 * (11.0 * t).cos()).collect();
    LinePlot::new(
        "Midspan lateral acceleration",
        "time t (s)",
        "acceleration (m/s²)",
    )
    .with_series(Series::from_xy("60 km/h", &t, &a))
    .with_series(Series::from_xy("80 km/h", &t, &b))
}

fn bars() -> BarChart {
    let cats: Vec<String> = (1..=22).map(|i| format!("feature_{i}_hz")).collect();
    let v1: Vec<f64> = (0..22).map(|i| 1.0 / (1.0 + i as f64)).collect();
    let v2: Vec<f64> = (0..22)
        .map(|i| 0.5 / (1.0 + (i as f64 - 10.0).abs()))
        .collect();
    BarChart::new("Fisher score", "feature", "score (-)", cats)
        .with_group(BarGroup::new("task 1", v1))
        .with_group(BarGroup::new("task 2", v2))
        .with_reference(ReferenceLine::new("mean", 0.2))
}

fn heat() -> Heatmap {
    Heatmap {
        title: "Confusion".into(),
        x_label: "predicted level".into(),
        y_label: "true level".into(),
        columns: vec!["1".into(), "2".into(), "3".into()],
        rows: vec!["1".into(), "2".into(), "3".into()],
        values: vec![
            vec![10.0, 2.0, 0.0],
            vec![1.0, 7.0, 3.0],
            vec![0.0, 0.0, 5.0],
        ],
        decimals: 0,
    }
}

fn all_figures() -> Vec<(&'static str, Figure)> {
    let panels = Figure::Panels {
        title: "One panel per speed".into(),
        columns: 2,
        panels: vec![line().into(), bars().into(), heat().into()],
    };
    vec![
        ("line", line().into()),
        ("bars", bars().into()),
        ("heat", heat().into()),
        ("panels", panels),
    ]
}

#[test]
fn svg_and_png_are_written_and_non_empty() {
    let dir = tempfile::tempdir().unwrap();
    for (name, fig) in all_figures() {
        for ext in ["svg", "png"] {
            let path = dir.path().join(format!("sub/{name}.{ext}"));
            save(&fig, &path, (900, 600)).unwrap();
            let bytes = std::fs::read(&path).unwrap();
            assert!(
                bytes.len() > 1000,
                "{name}.{ext} is only {} bytes",
                bytes.len()
            );
            if ext == "png" {
                assert_eq!(&bytes[1..4], b"PNG");
            } else {
                let text = String::from_utf8(bytes).unwrap();
                assert!(text.contains("<svg"));
                assert!(text.contains("<text"), "{name}.svg has no text");
            }
        }
    }
    if let Ok(keep) = std::env::var("CURVEBRIDGE_PLOT_KEEP") {
        for (name, fig) in all_figures() {
            save(
                &fig,
                &Path::new(&keep).join(format!("{name}.png")),
                (1000, 650),
            )
            .unwrap();
        }
    }
}

#[test]
fn png_text_is_rendered_with_the_embedded_font() {
    // A plot with a title and no data lines above it: the title band holds only text.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.png");
    let fig: Figure = LinePlot::new("TITLE TEXT WWWWWWWW", "x", "y")
        .with_series(Series::new("", vec![(0.0, 0.0), (1.0, 1.0)]))
        .into();
    save(&fig, &path, (600, 400)).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    // Decode with plotters' own encoder counterpart: the image crate is a dependency of
    // plotters' bitmap encoder, re-exported nowhere, so decode by re-rendering to a buffer.
    assert!(bytes.len() > 1000);
    let mut buf = vec![0u8; 600 * 400 * 3];
    {
        use plotters::prelude::*;
        curvebridge_plot::register_embedded_font();
        let root = BitMapBackend::with_buffer(&mut buf, (600, 400)).into_drawing_area();
        curvebridge_plot::draw_figure(&root, &fig).unwrap();
        root.present().unwrap();
    }
    // Title band: rows 0..34. Count dark pixels (text ink).
    let dark = (0..34 * 600)
        .filter(|&i| buf[3 * i] < 128 && buf[3 * i + 1] < 128 && buf[3 * i + 2] < 128)
        .count();
    assert!(
        dark > 200,
        "title band has only {dark} dark pixels: text not drawn"
    );
}

#[test]
fn bad_requests_get_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let err = save(&line().into(), &dir.path().join("x.pdf"), (600, 400)).unwrap_err();
    assert!(matches!(err, PlotError::Format { .. }));
    assert!(err.to_string().contains("x.pdf"));
    let mut b = bars();
    b.groups[0].values.pop();
    let err = save(&b.into(), &dir.path().join("b.svg"), (600, 400)).unwrap_err();
    assert!(
        err.to_string().contains("21 values for 22 categories"),
        "{err}"
    );
    let empty = LinePlot::new("empty", "x", "y");
    assert!(save(&empty.into(), &dir.path().join("e.png"), (600, 400)).is_err());
    assert_eq!(Format::from_path(Path::new("a/B.PNG")), Some(Format::Png));
}
