// Compiles the variadic FMI logger shim (src/fmi2/logger.c): Rust cannot define a variadic
// function on stable, and FMUs call the logger printf-style.
fn main() {
    println!("cargo:rerun-if-changed=src/fmi2/logger.c");
    cc::Build::new()
        .file("src/fmi2/logger.c")
        .warnings(true)
        .compile("drillcosim_logger");
}
