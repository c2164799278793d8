//! Fixtures shared by the root package's integration tests: ship files of
//! box hulls and the numbers proptests feed to entry points.
#![allow(dead_code)]

/// A ship file of the box hull `source` (a `box:` spec) floating at the
/// volume ∇ (m³) with G at (0, 0, KG), followed by the TOML tables `extra`.
pub fn box_ship(source: &str, volume_m3: f64, kg_m: f64, extra: &str) -> String {
    format!(
        "name = \"box barge\"\n[hull]\nsource = \"{source}\"\n[loading]\n\
         volume_m3 = {volume_m3}\nkg_m = {kg_m}\nlcg_m = 0.0\n{extra}\n"
    )
}

/// The 100 × 20 × 10 m box barge at d = 4 m (∇ = 8000 m³) and KG `kg_m`,
/// with `extra` after its loading.
pub fn barge(kg_m: f64, extra: &str) -> String {
    box_ship("box:L=100,B=20,D=10", 8000.0, kg_m, extra)
}

/// The roll table of the box barges: k_xx = 7 m, 15 % added inertia, ζ = 0.05.
pub const ROLL: &str = "[roll]\n\
inertia = { kind = \"gyradius\", kxx_m = 7.0, added_fraction = 0.15 }\n\
damping = { kind = \"zeta\", zeta = 0.05 }\n";
