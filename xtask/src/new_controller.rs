//! `cargo xtask new-controller NAME`: a new controller crate made from
//! `controller-template/`.
//!
//! NAME is the new FMU's modelIdentifier (a C identifier, e.g.
//! `CourseController`); the crate is its kebab-case (`course-controller`),
//! its library the snake case. Every file of the template is copied with
//! those three names replaced (the GUID is a hash of the modelIdentifier
//! and the variables, so it differs by itself), and the new crate's
//! `modelDescription/NAME.xml` is generated: the crate is then an FMU crate
//! like the others, packaged by `cargo xtask fmu` with no other edit.

use heck::ToSnakeCase;
use std::path::{Path, PathBuf};

/// The template: its folder, crate and modelIdentifier.
pub const TEMPLATE: &str = "controller-template";
const TEMPLATE_LIB: &str = "controller_template";
const TEMPLATE_ID: &str = "TemplateController";

/// The names of a new controller.
#[derive(Clone, Debug, PartialEq)]
pub struct Names {
    pub model_identifier: String,
    /// Crate and folder name.
    pub krate: String,
    lib: String,
}

impl Names {
    /// The names derived from `model_identifier`, or why it cannot be one.
    pub fn of(model_identifier: &str) -> Result<Names, String> {
        let mut chars = model_identifier.chars();
        let valid = chars.next().is_some_and(|c| c.is_ascii_alphabetic())
            && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !valid {
            return Err(format!(
                "`{model_identifier}`: a modelIdentifier must be a C identifier (a letter, then \
                 letters, digits or _), e.g. CourseController"
            ));
        }
        if model_identifier == TEMPLATE_ID {
            return Err(format!("`{TEMPLATE_ID}` is the template's own name"));
        }
        let snake = model_identifier.to_snake_case();
        Ok(Names {
            model_identifier: model_identifier.to_string(),
            krate: snake.replace('_', "-"),
            lib: snake,
        })
    }

    /// `text` of a template file with the template's names replaced by
    /// these.
    fn apply(&self, text: &str) -> String {
        text.replace(TEMPLATE_ID, &self.model_identifier)
            .replace(TEMPLATE, &self.krate)
            .replace(TEMPLATE_LIB, &self.lib)
    }
}

/// Copy the template under `root` into `root/<crate>` with the names of
/// `names`; returns the new folder. Refuses to overwrite anything.
pub fn create(root: &Path, names: &Names) -> Result<PathBuf, String> {
    let template = root.join(TEMPLATE);
    let dest = root.join(&names.krate);
    let md = root
        .join("modelDescription")
        .join(format!("{}.xml", names.model_identifier));
    for taken in [&dest, &md] {
        if taken.exists() {
            return Err(format!("{} already exists", taken.display()));
        }
    }
    let files = files_of(&template)?;
    let result = files.iter().try_for_each(|rel| {
        let src = template.join(rel);
        let text = std::fs::read_to_string(&src).map_err(|e| format!("{}: {e}", src.display()))?;
        let out = dest.join(rel);
        if let Some(dir) = out.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        std::fs::write(&out, names.apply(&text)).map_err(|e| format!("{}: {e}", out.display()))
    });
    if result.is_err() {
        // No half-made crate left behind to break the workspace.
        let _ = std::fs::remove_dir_all(&dest);
    }
    result.map(|()| dest)
}

/// The template's files (relative paths, sorted), without build output.
fn files_of(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    let mut stack = vec![PathBuf::new()];
    while let Some(rel) = stack.pop() {
        let abs = dir.join(&rel);
        let entries = std::fs::read_dir(&abs).map_err(|e| format!("{}: {e}", abs.display()))?;
        for e in entries {
            let e = e.map_err(|e| format!("{}: {e}", abs.display()))?;
            let name = e.file_name();
            if name == "target" || name.to_string_lossy().starts_with('.') {
                continue;
            }
            let path = rel.join(&name);
            if e.file_type().map_err(|e| e.to_string())?.is_dir() {
                stack.push(path);
            } else {
                out.push(path);
            }
        }
    }
    out.sort();
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_follow_the_model_identifier() {
        let n = Names::of("CourseController").unwrap();
        assert_eq!(n.krate, "course-controller");
        assert_eq!(n.lib, "course_controller");
        assert_eq!(Names::of("MPCv2").unwrap().krate, "mp-cv2");
        assert_eq!(
            Names::of("MyMPCController").unwrap().krate,
            "my-mpc-controller"
        );
        assert_eq!(Names::of("Lqr_2").unwrap().krate, "lqr-2");
        for bad in ["", "2Fast", "my-controller", "Café", TEMPLATE_ID] {
            assert!(Names::of(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn the_template_is_copied_with_its_names_replaced_and_nothing_overwritten() {
        let dir = tempfile::Builder::new()
            .prefix("xtask-new-")
            .tempdir()
            .unwrap();
        let t = dir.path().join(TEMPLATE);
        std::fs::create_dir_all(t.join("src")).unwrap();
        std::fs::create_dir_all(t.join("target")).unwrap();
        std::fs::write(
            t.join("Cargo.toml"),
            "name = \"controller-template\" # TemplateController\n",
        )
        .unwrap();
        std::fs::write(t.join("src/lib.rs"), "use controller_template::X;\n").unwrap();
        std::fs::write(t.join("target/junk"), "").unwrap();
        let n = Names::of("CourseController").unwrap();
        let dest = create(dir.path(), &n).unwrap();
        let read = |p: &str| std::fs::read_to_string(dest.join(p)).unwrap();
        assert_eq!(
            read("Cargo.toml"),
            "name = \"course-controller\" # CourseController\n"
        );
        assert_eq!(read("src/lib.rs"), "use course_controller::X;\n");
        assert!(!dest.join("target").exists());
        let e = create(dir.path(), &n).unwrap_err();
        assert!(e.contains("already exists"), "{e}");
    }
}
