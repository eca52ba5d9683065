//! Where the commands' inputs come from: the file given on the command line, or the
//! embedded default (the seed's 80-bridge inventory, the seed's S-curve route), and the
//! bridge source of `simulate` and `modal` ([`BridgeSource`]) with its one validation.

use anyhow::{Context, bail};
use curvebridge_bridge::BridgeSpec;
use curvebridge_study::inventory::Inventory;
use curvebridge_track::Route;
use std::path::{Path, PathBuf};

/// The inventory in `path`, or the embedded one.
pub fn inventory(path: Option<&Path>) -> anyhow::Result<Inventory> {
    Ok(match path {
        Some(p) => Inventory::from_path(p)?,
        None => Inventory::embedded_default(),
    })
}

/// The route in `path`, or the embedded one.
pub fn route(path: Option<&Path>) -> anyhow::Result<Route> {
    Ok(match path {
        Some(p) => Route::from_file(p)?,
        None => Route::embedded_default(),
    })
}

/// The bridge a command works on, one flattened argument group shared by `simulate` and
/// `modal`: a bridge of the inventory (`--bridge ID [--inventory FILE] [--route FILE]`) or
/// equal catalogue spans on a single left-hand test curve (`--span` with `--spans`,
/// `--pier-height`, `--radius`, `--b2`, `--delta-h`). Defaults the commands differ in are
/// the [`TestCurve`] each passes to [`BridgeSource::resolve`].
#[derive(clap::Args, Debug, Clone)]
pub struct BridgeSource {
    /// Bridge id in the inventory (instead of `--span`).
    #[arg(long, value_name = "ID", conflicts_with = "span")]
    pub bridge: Option<String>,
    /// Inventory CSV of `--bridge` (default: the embedded 80-bridge S-curve inventory).
    #[arg(long, value_name = "FILE", requires = "bridge")]
    pub inventory: Option<PathBuf>,
    /// Route TOML of the inventory (default: the embedded S-curve).
    #[arg(long, value_name = "FILE", requires = "bridge")]
    pub route: Option<PathBuf>,
    /// Span length of a catalogue girder (16, 20, 24 or 32 m) on the test curve.
    #[arg(long, value_name = "M")]
    pub span: Option<f64>,
    /// Number of equal spans, with `--span` (simulate: 2, modal: 3).
    #[arg(long, value_name = "N", conflicts_with = "bridge")]
    pub spans: Option<usize>,
    /// Height of every pier above its foundation (m), with `--span` (simulate: 20, modal: 12).
    #[arg(long, value_name = "M", conflicts_with = "bridge")]
    pub pier_height: Option<f64>,
    /// Radius of the left-hand test curve (m), with `--span` (simulate: required, modal: 400).
    #[arg(long, value_name = "M", conflicts_with = "bridge")]
    pub radius: Option<f64>,
    /// Girder centre spacing B2 (m), with `--span`.
    #[arg(
        long,
        value_name = "M",
        default_value_t = 1.8,
        conflicts_with = "bridge"
    )]
    pub b2: f64,
    /// Corrected height Δh of seed eq. (12): fixity depth of the foundation piles (m); sets
    /// the soil of the pile group (0: rigid foundation, pier clamped at the ground).
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.0,
        conflicts_with = "bridge"
    )]
    pub delta_h: f64,
}

/// What a command assumes for a test-curve bridge when an argument is not given.
pub struct TestCurve {
    pub spans: usize,
    pub pier_height_m: f64,
    /// `None`: `--radius` is required.
    pub radius_m: Option<f64>,
    /// The bridge's id from its spec, the pier height and the curve radius (m).
    pub id: fn(&BridgeSpec, f64, f64) -> String,
}

impl BridgeSource {
    /// Whether this is the bridge of the shipped system (`--bridge R400` on the embedded
    /// route), which every inventory gets as `curvebridge fmu` packs it.
    pub fn is_shipped_bridge(&self) -> bool {
        self.route.is_none()
            && self.bridge.as_deref() == Some(curvebridge_fmu_bridge_model::DEFAULT_BRIDGE_ID)
    }

    /// The bridge and the route it stands on; an error names the argument and its value.
    pub fn resolve(&self, defaults: &TestCurve) -> anyhow::Result<(BridgeSpec, Route)> {
        if let Some(id) = &self.bridge {
            let route = route(self.route.as_deref())?;
            let inventory = inventory(self.inventory.as_deref())?;
            // The shipped system's bridge (`curvebridge fmu`) stands on the embedded route
            // beside any inventory, as `fmu` packs it.
            if self.is_shipped_bridge() && inventory.find(id).is_none() {
                return Ok((curvebridge_fmu_bridge_model::seed_case_bridge(), route));
            }
            let row = inventory.get(id)?.to_spec();
            return Ok((row, route));
        }
        let span = self.span.context("give either --bridge ID or --span")?;
        let spans = self.spans.unwrap_or(defaults.spans);
        let pier_height = self.pier_height.unwrap_or(defaults.pier_height_m);
        let radius = self
            .radius
            .or(defaults.radius_m)
            .context("give --radius with --span")?;
        if !(span.is_finite() && (5.0..=100.0).contains(&span)) {
            bail!("--span {span} m is not in 5–100 m");
        }
        if !(1..=20).contains(&spans) {
            bail!("--spans {spans}: a bridge has 1–20 spans");
        }
        if !(pier_height.is_finite() && pier_height > 0.0 && pier_height <= 100.0) {
            bail!("--pier-height {pier_height} m is not in (0, 100]");
        }
        if !(radius.is_finite() && radius >= 100.0) {
            bail!("--radius {radius} m must be at least 100 m");
        }
        if !(self.b2.is_finite() && self.b2 > 0.0) {
            bail!("--b2 {} m must be positive", self.b2);
        }
        if !(self.delta_h.is_finite() && self.delta_h >= 0.0) {
            bail!("--delta-h {} m must be zero or positive", self.delta_h);
        }
        let route =
            Route::single_curve(radius, span * spans as f64).context("building the test curve")?;
        let mut spec = BridgeSpec::on_test_curve(
            "",
            spans,
            span,
            vec![pier_height; spans - 1],
            self.b2,
            self.delta_h,
        );
        spec.id = (defaults.id)(&spec, pier_height, radius);
        Ok((spec, route))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn test_curve(span: f64) -> BridgeSource {
        BridgeSource {
            bridge: None,
            inventory: None,
            route: None,
            span: Some(span),
            spans: None,
            pier_height: None,
            radius: None,
            b2: 1.8,
            delta_h: 0.0,
        }
    }

    const MODAL: TestCurve = TestCurve {
        spans: 3,
        pier_height_m: 12.0,
        radius_m: Some(400.0),
        id: |spec, _, radius| format!("{}x{}m-R{radius}", spec.n_spans, spec.span_m),
    };

    #[test]
    fn defaults_fill_what_is_not_given_and_one_rule_rejects_bad_values() {
        let (spec, route) = test_curve(24.0).resolve(&MODAL).unwrap();
        assert_eq!(
            (spec.n_spans, spec.pier_heights_m.clone()),
            (3, vec![12.0; 2])
        );
        assert_eq!(spec.id, "3x24m-R400");
        assert!(route.length() >= 72.0);
        let no_radius = TestCurve {
            radius_m: None,
            ..MODAL
        };
        let e = test_curve(24.0).resolve(&no_radius).unwrap_err();
        assert!(e.to_string().contains("--radius"), "{e}");
        type Change = fn(&mut BridgeSource);
        let changes: [(Change, &str); 5] = [
            (|s| s.spans = Some(0), "--spans 0"),
            (|s| s.radius = Some(50.0), "--radius 50"),
            (|s| s.pier_height = Some(-1.0), "--pier-height -1"),
            (|s| s.span = Some(f64::NAN), "--span NaN"),
            (|s| s.delta_h = -2.0, "--delta-h -2"),
        ];
        for (change, want) in changes {
            let mut s = test_curve(24.0);
            change(&mut s);
            let e = s.resolve(&MODAL).unwrap_err().to_string();
            assert!(e.contains(want), "{e}");
        }
    }

    #[test]
    fn an_inventory_bridge_stands_on_the_embedded_route() {
        let mut s = test_curve(24.0);
        s.span = None;
        s.bridge = Some("B07".into());
        let (spec, route) = s.resolve(&MODAL).unwrap();
        assert_eq!(spec.id, "B07");
        assert_eq!(route.length(), Route::embedded_default().length());
        s.bridge = Some("NOPE".into());
        assert!(s.resolve(&MODAL).unwrap_err().to_string().contains("NOPE"));
    }
}
