//! Parameters that name files: the contract's rule, which a master needs
//! to find the file a run reads and to ship it with the run (a study on
//! a cluster whose workers share no folder with the client).

use std::path::Path;

/// A String parameter whose name ends in `_file` names a file
/// (`vehicle.surface_file`; a controller's own table likewise).
pub fn names_file(name: &str) -> bool {
    name.ends_with("_file")
}

/// The path a file parameter's value names: a value without a directory
/// part is a file of the FMU's resources (None), anything else a path,
/// relative to the process's working directory.
pub fn as_path(value: &str) -> Option<&Path> {
    (value.contains('/') || value.contains('\\')).then(|| Path::new(value))
}

/// The path the value of parameter `name` names, if it names a file by
/// a path.
pub fn named_path<'a>(name: &str, value: &'a str) -> Option<&'a Path> {
    names_file(name).then(|| as_path(value)).flatten()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::VehicleParams;
    use fmi_export::{Block, Declarations, Kind};

    #[test]
    fn the_surface_table_is_the_vehicles_file_parameter() {
        let mut d = Declarations::new();
        Block::<VehicleParams>::declare_under(&mut d, "vehicle");
        let files: Vec<(&str, Kind)> = d
            .variables()
            .iter()
            .filter(|v| names_file(&v.name))
            .map(|v| (v.name.as_str(), v.kind))
            .collect();
        assert_eq!(files, [("vehicle.surface_file", Kind::String)]);
    }

    #[test]
    fn a_value_with_a_directory_is_a_path_and_a_bare_name_a_resource() {
        assert_eq!(as_path("surfaces_avl.csv"), None);
        assert_eq!(as_path("data/s.csv"), Some(Path::new("data/s.csv")));
        assert_eq!(as_path("C:\\s.csv"), Some(Path::new("C:\\s.csv")));
        assert_eq!(
            named_path("vehicle.surface_file", "data/s.csv"),
            Some(Path::new("data/s.csv"))
        );
        assert_eq!(named_path("vehicle.dynamic_pressure", "a/b"), None);
    }
}
