//! Compiles the variadic logger: stable Rust cannot define a C variadic
//! function, and fmi2CallbackLogger is one.
fn main() {
    println!("cargo:rerun-if-changed=c/logger.c");
    cc::Build::new()
        .file("c/logger.c")
        .warnings(true)
        .compile("fmi_test_logger");
}
