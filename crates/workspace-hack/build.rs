//! Empty: a build script makes Cargo resolve the `[build-dependencies]`
//! (the host side's features; see `Cargo.toml`).
fn main() {}
