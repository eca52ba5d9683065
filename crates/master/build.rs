//! Compiles the variadic FMI 2.0 logger shim (csrc/logger.c): stable Rust cannot define a
//! C variadic function.

fn main() {
    println!("cargo:rerun-if-changed=csrc/logger.c");
    cc::Build::new()
        .file("csrc/logger.c")
        .warnings(true)
        .compile("curvebridge_fmi2_logger");
}
