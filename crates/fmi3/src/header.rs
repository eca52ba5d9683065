//! C declarations of the FMI 3.0 types as [`crate::types`] defines them, for the check
//! against the official headers: the chain "exports ≡ `types.rs` ≡ `fmi3Functions.h`".
//!
//! 1. [`crate::export_fmu3!`] assigns every export to its `fmi3…TYPE` (compile time);
//! 2. [`c_check`] writes, from the records of `types.rs`, each alias and function type in
//!    plain C types (`double`, `uint32_t`, `bool`, `void*` …): a `_Static_assert` that each
//!    alias is the official typedef, that each function type is compatible with the
//!    official one, a prototype of every exported function, and the value of each enum
//!    constant;
//! 3. `tests/header.rs` compiles that text after `#include "fmi3Functions.h"` with `cc`,
//!    which rejects any difference.

use std::collections::HashMap;
use std::fmt::Write as _;

use crate::types::{ALIASES, ENUMS, FUNCTION_TYPES};

/// C spelling of a Rust type of `types.rs` (aliases resolved down to C's own types).
fn c_type(ty: &str, aliases: &HashMap<&str, &str>) -> Result<String, String> {
    let ty: String = ty.split_whitespace().collect::<Vec<_>>().join(" ");
    let ty = ty.trim();
    if let Some(inner) = ty.strip_prefix("*const ").or(ty.strip_prefix("* const ")) {
        return Ok(format!("{} const*", c_type(inner, aliases)?));
    }
    if let Some(inner) = ty.strip_prefix("*mut ").or(ty.strip_prefix("* mut ")) {
        return Ok(format!("{}*", c_type(inner, aliases)?));
    }
    if let Some(cb) = ty.strip_prefix("fmi3").filter(|t| t.ends_with("Callback")) {
        // Callback pointers: the official typedef, checked on its own below.
        return Ok(format!("fmi3{cb}"));
    }
    Ok(match ty {
        "f32" => "float".into(),
        "f64" => "double".into(),
        "i8" => "int8_t".into(),
        "u8" => "uint8_t".into(),
        "i16" => "int16_t".into(),
        "u16" => "uint16_t".into(),
        "i32" => "int32_t".into(),
        "u32" => "uint32_t".into(),
        "i64" => "int64_t".into(),
        "u64" => "uint64_t".into(),
        "bool" => "bool".into(),
        "c_char" => "char".into(),
        "c_void" => "void".into(),
        "usize" => "size_t".into(),
        "()" => "void".into(),
        "fmi3Status" | "fmi3DependencyKind" | "fmi3IntervalQualifier" => ty.into(),
        _ => match aliases.get(ty) {
            Some(rhs) => c_type(rhs, aliases)?,
            None => return Err(format!("types.rs: cannot map Rust type '{ty}' to C")),
        },
    })
}

/// The C text checked by `tests/header.rs` (to be compiled after `fmi3Functions.h`).
pub fn c_check() -> Result<String, String> {
    let aliases: HashMap<&str, &str> = ALIASES.iter().copied().collect();
    let mut out = String::from(
        "/* GENERATED from crates/fmi3/src/types.rs by curvebridge_fmi3::header::c_check() */\n\
         #include <stdbool.h>\n#include <stddef.h>\n#include <stdint.h>\n\n",
    );
    for (name, _) in ALIASES {
        let c = c_type(name, &aliases)?;
        let _ = writeln!(
            out,
            "_Static_assert(__builtin_types_compatible_p({name}, {c}), \"{name} is {c}\");"
        );
    }
    for (e, var, val) in ENUMS {
        let _ = writeln!(
            out,
            "_Static_assert({var} == {val} && sizeof({e}) == sizeof(int), \"{e} {var} = {val}\");"
        );
    }
    for (name, ret, params) in FUNCTION_TYPES {
        let ps: Vec<String> = params
            .iter()
            .map(|p| c_type(p, &aliases))
            .collect::<Result<_, _>>()?;
        let ps = if ps.is_empty() {
            "void".to_string()
        } else {
            ps.join(", ")
        };
        let ret = c_type(ret, &aliases)?;
        let ptr = format!("{ret} (*)({ps})");
        if let Some(func) = name.strip_suffix("TYPE") {
            let _ = writeln!(
                out,
                "_Static_assert(__builtin_types_compatible_p({name}*, {ptr}), \"{name}\");"
            );
            let _ = writeln!(out, "{ret} {func}({ps});");
        } else if let Some(cb) = name.strip_suffix("Fn") {
            let _ = writeln!(
                out,
                "_Static_assert(__builtin_types_compatible_p({cb}, {ptr}), \"{cb}\");"
            );
        } else {
            return Err(format!(
                "types.rs: function type {name} ends neither in TYPE nor Fn"
            ));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_exported_function_has_a_type() {
        let types: Vec<&str> = crate::types::FUNCTION_TYPES
            .iter()
            .filter_map(|(n, _, _)| n.strip_suffix("TYPE"))
            .collect();
        for f in crate::types::FMI3_CS_FUNCTIONS {
            assert!(types.contains(f), "{f} has no fmi3…TYPE");
        }
        assert_eq!(crate::types::FMI3_CS_FUNCTIONS.len(), 75);
    }
}
