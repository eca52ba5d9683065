//! `documentation/index.html` of an FMI 3.0 FMU: the FMI 2.0 layer's page (model
//! description and variable table) over the FMI 3.0 variable table, with the FMI section
//! saying what the FMI 3.0 FMU does.

use curvebridge_cosim::{Subsystem, Variable};
use curvebridge_fmi2::ModelInfo;

/// The variable table under a name, for the FMI 2.0 page generator.
struct Table<'a> {
    name: &'a str,
    vars: Vec<Variable>,
}

impl Subsystem for Table<'_> {
    fn model_name(&self) -> &str {
        self.name
    }
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn set_real(&mut self, _: &[u32], _: &[f64]) -> curvebridge_cosim::Result<()> {
        Ok(())
    }
    fn get_real(&self, _: &[u32], _: &mut [f64]) -> curvebridge_cosim::Result<()> {
        Ok(())
    }
    fn setup(&mut self, _: f64, _: Option<f64>) -> curvebridge_cosim::Result<()> {
        Ok(())
    }
    fn initialize(&mut self) -> curvebridge_cosim::Result<()> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64) -> curvebridge_cosim::Result<()> {
        Ok(())
    }
    fn save_state(&self, _: &mut Vec<u8>) -> curvebridge_cosim::Result<()> {
        Ok(())
    }
    fn restore_state(&mut self, _: &[u8]) -> curvebridge_cosim::Result<()> {
        Ok(())
    }
    fn reset(&mut self) -> curvebridge_cosim::Result<()> {
        Ok(())
    }
}

/// The page of an FMI 3.0 FMU.
pub fn index_html(
    info: &ModelInfo,
    model: &dyn Subsystem,
    token: &str,
    about_html: &str,
) -> curvebridge_fmi2::Result<String> {
    let table = Table {
        name: model.model_name(),
        vars: crate::model_description::fmi3_variables(model.variables())?,
    };
    let page = curvebridge_fmi2::documentation::index_html(info, &table, token, about_html);
    let (Some(a), Some(b)) = (page.find("<h2>FMI</h2>"), page.find("<h2>Variables</h2>")) else {
        return Ok(page); // the FMI 2.0 page changed shape: keep it whole
    };
    let exp_start = page[a..b].find("<p>Default experiment").map(|k| a + k);
    let fmi = format!(
        "<h2>FMI</h2>\n<p>FMI 3.0 co-simulation, modelIdentifier <code>{}</code>, \
         instantiationToken <code>{token}</code>. Variable communication step, FMU state \
         get/set/serialise supported; event mode, clocks, arrays, intermediate updates and \
         derivatives are not. Float64, Int32, Boolean and String variables; value references \
         are unique over all types (Float64 keep the FMI 2.0 ones) and the independent \
         variable <code>time</code> is added. Non-finite Float64 inputs are refused with \
         fmi3Error. Log categories: logEvents, logCalls, logStatusWarning, logStatusError, \
         logStatusFatal (errors are always logged).</p>\n",
        info.model_identifier
    );
    let rest = exp_start.unwrap_or(b);
    Ok(format!("{}{fmi}{}", &page[..a], &page[rest..])
        .replace("Real</td>", "Float64</td>")
        .replace("Integer</td>", "Int32</td>"))
}
