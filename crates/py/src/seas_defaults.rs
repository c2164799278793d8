//! What a Python `Ship` carries for its `seas()` calls: the ship file's
//! `[seas]` table, its folder and its windage.

use capsize::spec::seas::SeasSpec;
use capsize::{Ship, ShipFile};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// What a ship's `seas()` defaults to: its name in reports, the ship
/// file's `[seas]` table and the folder its relative paths are read from.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SeasDefaults {
    /// The ship's name (the file's `name`, else the hull's source).
    pub name: String,
    /// The ship file's `[seas]` table.
    pub spec: Option<SeasSpec>,
    /// The ship file's folder.
    pub base: Option<PathBuf>,
    /// The ship file's `[wind]` windage (for a mean wind).
    #[serde(default)]
    pub wind: Option<capsize::hydro::wind::Wind>,
}

impl SeasDefaults {
    /// The defaults of a ship file read from `path`.
    pub fn of_file(file: &ShipFile, path: &Path) -> Self {
        Self {
            name: if file.name.is_empty() {
                file.hull.source.clone()
            } else {
                file.name.clone()
            },
            spec: file.seas.clone(),
            base: Some(path.parent().unwrap_or(Path::new(".")).to_path_buf()),
            wind: file.wind.clone(),
        }
    }

    /// The defaults of a ship built in Python (named by its hull).
    pub fn of_ship(ship: &Ship) -> Self {
        Self {
            name: ship.hull_source.clone(),
            spec: None,
            base: None,
            wind: None,
        }
    }
}
