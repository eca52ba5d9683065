//! The C header of the exported functions, generated from [`crate::types`] (the Rust
//! source of the C types, read as text), so that the chain
//! "exports ≡ `types.rs` ≡ official FMI 2.0 headers" is checked end to end:
//!
//! 1. [`crate::export_fmu!`] assigns every export to its `fmi2…TYPE` of `types.rs` (compile
//!    time);
//! 2. this module writes those types as C prototypes in plain C types (`double`,
//!    `unsigned int`, `void*` …), with `_Static_assert`s on the callback struct's layout
//!    taken from the Rust definitions;
//! 3. a test compiles the header together with the official `fmi2Functions.h` with `cc`,
//!    which rejects any prototype that differs from the standard's.
//!
//! The generated file is kept as `crates/fmi2/include/curvebridge_fmi2.h`.

use std::collections::HashMap;

use crate::types::*;

const TYPES_RS: &str = include_str!("types.rs");

/// C spelling of a Rust type from `types.rs`.
fn c_type(ty: &str, aliases: &HashMap<String, String>) -> crate::Result<String> {
    let ty = ty.trim();
    if let Some(inner) = ty.strip_prefix("*const ") {
        return Ok(format!("{} const*", c_type(inner, aliases)?));
    }
    if let Some(inner) = ty.strip_prefix("*mut ") {
        return Ok(format!("{}*", c_type(inner, aliases)?));
    }
    Ok(match ty {
        "f64" => "double".into(),
        "c_int" | "i32" => "int".into(),
        "c_uint" | "u32" => "unsigned int".into(),
        "c_char" => "char".into(),
        "c_void" => "void".into(),
        "usize" => "size_t".into(),
        "fmi2Status" | "fmi2Type" | "fmi2StatusKind" | "fmi2CallbackFunctions" => ty.into(),
        _ => match aliases.get(ty) {
            Some(rhs) => c_type(rhs, aliases)?,
            None => {
                return Err(crate::Error::Header(format!(
                    "cannot map Rust type '{ty}' to C"
                )));
            }
        },
    })
}

/// Split a parameter list at top-level commas.
fn split_params(s: &str) -> Vec<String> {
    let (mut depth, mut cur, mut out) = (0i32, String::new(), Vec::new());
    for ch in s.chars() {
        match ch {
            '(' | '<' => depth += 1,
            ')' | '>' => depth -= 1,
            ',' if depth == 0 => {
                out.push(std::mem::take(&mut cur));
                continue;
            }
            _ => {}
        }
        cur.push(ch);
    }
    if !cur.trim().is_empty() {
        out.push(cur);
    }
    out.into_iter().map(|p| p.trim().to_string()).collect()
}

/// The `(name, C prototype)` of every `fmi2…TYPE` function type in `types.rs`.
pub fn prototypes() -> crate::Result<Vec<(String, String)>> {
    // Drop comments, join into statements.
    let code: String = TYPES_RS
        .lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join(" ");
    let mut aliases = HashMap::new();
    let mut fns = Vec::new();
    for stmt in code.split(';') {
        // A statement may follow a `}` (struct or enum) in the same chunk.
        let Some(at) = stmt.find("pub type ") else {
            continue;
        };
        let rest = &stmt[at + "pub type ".len()..];
        let stmt = stmt.trim();
        let Some((name, rhs)) = rest.split_once('=') else {
            return Err(crate::Error::Header(format!("cannot parse '{stmt}'")));
        };
        let (name, rhs) = (
            name.trim().to_string(),
            rhs.split_whitespace().collect::<Vec<_>>().join(" "),
        );
        if let Some(sig) = rhs.strip_prefix("unsafe extern \"C\" fn(") {
            fns.push((name, sig.to_string()));
        } else {
            aliases.insert(name, rhs);
        }
    }
    let mut out = Vec::new();
    for (name, sig) in fns {
        let Some(func) = name.strip_suffix("TYPE") else {
            continue;
        };
        let close = sig
            .rfind(')')
            .ok_or_else(|| crate::Error::Header(format!("bad signature of {name}")))?;
        let params = split_params(&sig[..close]);
        let ret = sig[close + 1..].trim();
        let ret = match ret.strip_prefix("->") {
            Some(r) => c_type(r, &aliases)?,
            None => "void".into(),
        };
        let ps: crate::Result<Vec<String>> = params.iter().map(|p| c_type(p, &aliases)).collect();
        let ps = ps?;
        let ps = if ps.is_empty() {
            "void".to_string()
        } else {
            ps.join(", ")
        };
        out.push((func.to_string(), format!("{ret} {func}({ps});")));
    }
    Ok(out)
}

/// The whole header text.
pub fn c_header() -> crate::Result<String> {
    let mut h = String::from(
        "/* curvebridge FMI 2.0 co-simulation exports.\n * GENERATED from crates/fmi2/src/types.rs by curvebridge_fmi2::header::c_header();\n * do not edit (the test `header_matches_types_and_official_headers` regenerates and\n * compiles it against the official FMI 2.0 headers). */\n#ifndef CURVEBRIDGE_FMI2_H\n#define CURVEBRIDGE_FMI2_H\n\n#include <stddef.h>\n#include \"fmi2FunctionTypes.h\"\n\n",
    );
    for (_, p) in prototypes()? {
        h.push_str(&p);
        h.push('\n');
    }
    let sz = std::mem::size_of::<fmi2CallbackFunctions>();
    h.push_str("\n/* Layout of the C types as Rust defines them. */\n");
    h.push_str(&format!(
        "_Static_assert(sizeof(fmi2CallbackFunctions) == {sz}, \"fmi2CallbackFunctions size\");\n"
    ));
    for (field, off) in [
        (
            "logger",
            std::mem::offset_of!(fmi2CallbackFunctions, logger),
        ),
        (
            "allocateMemory",
            std::mem::offset_of!(fmi2CallbackFunctions, allocateMemory),
        ),
        (
            "freeMemory",
            std::mem::offset_of!(fmi2CallbackFunctions, freeMemory),
        ),
        (
            "stepFinished",
            std::mem::offset_of!(fmi2CallbackFunctions, stepFinished),
        ),
        (
            "componentEnvironment",
            std::mem::offset_of!(fmi2CallbackFunctions, componentEnvironment),
        ),
    ] {
        h.push_str(&format!(
            "_Static_assert(offsetof(fmi2CallbackFunctions, {field}) == {off}, \"{field} offset\");\n"
        ));
    }
    for (ty, sz) in [
        ("fmi2Status", std::mem::size_of::<fmi2Status>()),
        ("fmi2Type", std::mem::size_of::<fmi2Type>()),
        ("fmi2StatusKind", std::mem::size_of::<fmi2StatusKind>()),
    ] {
        h.push_str(&format!(
            "_Static_assert(sizeof({ty}) == {sz}, \"{ty} size\");\n"
        ));
    }
    for (name, v) in [
        ("fmi2OK", fmi2Status::fmi2OK as i32),
        ("fmi2Warning", fmi2Status::fmi2Warning as i32),
        ("fmi2Discard", fmi2Status::fmi2Discard as i32),
        ("fmi2Error", fmi2Status::fmi2Error as i32),
        ("fmi2Fatal", fmi2Status::fmi2Fatal as i32),
        ("fmi2Pending", fmi2Status::fmi2Pending as i32),
        ("fmi2CoSimulation", fmi2Type::fmi2CoSimulation as i32),
        ("fmi2ModelExchange", fmi2Type::fmi2ModelExchange as i32),
        ("fmi2DoStepStatus", fmi2StatusKind::fmi2DoStepStatus as i32),
        (
            "fmi2PendingStatus",
            fmi2StatusKind::fmi2PendingStatus as i32,
        ),
        (
            "fmi2LastSuccessfulTime",
            fmi2StatusKind::fmi2LastSuccessfulTime as i32,
        ),
        ("fmi2Terminated", fmi2StatusKind::fmi2Terminated as i32),
    ] {
        h.push_str(&format!(
            "_Static_assert({name} == {v}, \"{name} value\");\n"
        ));
    }
    h.push_str("\n#endif /* CURVEBRIDGE_FMI2_H */\n");
    Ok(h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prototypes_cover_the_34_functions() {
        let names: Vec<String> = prototypes().unwrap().into_iter().map(|(n, _)| n).collect();
        assert_eq!(names, FMI2_CS_FUNCTIONS.map(String::from).to_vec());
        let p = prototypes().unwrap();
        let do_step = &p.iter().find(|(n, _)| n == "fmi2DoStep").unwrap().1;
        assert_eq!(
            do_step,
            "fmi2Status fmi2DoStep(void*, double, double, int);"
        );
    }
}
