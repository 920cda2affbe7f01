//! With the `logger` feature, compiles the C shim of the variadic
//! fmi2CallbackLogger (stable Rust cannot define a C variadic function).
fn main() {
    #[cfg(feature = "logger")]
    {
        println!("cargo:rerun-if-changed=c/logger.c");
        cc::Build::new()
            .file("c/logger.c")
            .warnings(true)
            .compile("fmi2_types_logger");
    }
}
