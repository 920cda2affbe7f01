//! The parts of an FMI 2.0 `modelDescription.xml` that a co-simulation
//! master needs, read with quick-xml.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// FMI base type of a scalar variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    /// Enumerations are handled as Integers (FMI 2.0 section 2.2.7).
    Enumeration,
}

impl VarType {
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Enumeration => "Enumeration",
        }
    }

    /// The fmi2Get/Set function family the type goes through.
    pub fn family(self) -> VarType {
        match self {
            VarType::Enumeration => VarType::Integer,
            t => t,
        }
    }
}

pub use fmi2_types::{Causality, Variability};

#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub ty: VarType,
    /// Declared unit ("" when none); from the type's declaredType is not
    /// followed: the project's FMUs declare units on the variable.
    pub unit: String,
    pub start: Option<String>,
    /// Declared bounds (`min`, `max` of the type element), as written.
    pub min: Option<String>,
    pub max: Option<String>,
    pub description: String,
    /// For outputs: indices (0-based, into `variables`) of the variables this
    /// output depends on directly; `None` = not declared, which FMI 2.0
    /// defines as "depends on every input".
    pub dependencies: Option<Vec<usize>>,
}

#[derive(Clone, Debug)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    /// generationTool ("" when none), e.g. "PythonFMU 0.7.0".
    pub generation_tool: String,
    pub model_identifier: String,
    pub can_handle_variable_step: bool,
    pub default_start: Option<f64>,
    pub default_stop: Option<f64>,
    pub default_step: Option<f64>,
    pub variables: Vec<Variable>,
}

impl ModelDescription {
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    pub fn outputs(&self) -> impl Iterator<Item = (usize, &Variable)> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
    }

    pub fn inputs(&self) -> impl Iterator<Item = (usize, &Variable)> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Input)
    }

    /// Does output `out` (index) depend directly on input `inp` (index)?
    pub fn feeds_through(&self, out: usize, inp: usize) -> bool {
        match &self.variables[out].dependencies {
            None => true,
            Some(d) => d.contains(&inp),
        }
    }
}

fn line_of(text: &str, pos: usize) -> usize {
    text.as_bytes()[..pos.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

fn attr(e: &BytesStart, key: &str) -> Result<Option<String>, String> {
    for a in e.attributes() {
        let a = a.map_err(|e| e.to_string())?;
        if a.key.as_ref() == key.as_bytes() {
            return a
                .unescape_value()
                .map(|v| Some(v.into_owned()))
                .map_err(|e| e.to_string());
        }
    }
    Ok(None)
}

fn parse_f64(v: Option<String>, what: &str) -> Result<Option<f64>, String> {
    v.map(|s| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| format!("{what} = {s:?} is not a number"))
    })
    .transpose()
}

/// Parse `modelDescription.xml` text; errors name the line.
pub fn parse(text: &str) -> Result<ModelDescription, String> {
    let mut reader = Reader::from_str(text);
    let mut md = ModelDescription {
        fmi_version: String::new(),
        model_name: String::new(),
        guid: String::new(),
        generation_tool: String::new(),
        model_identifier: String::new(),
        can_handle_variable_step: false,
        default_start: None,
        default_stop: None,
        default_step: None,
        variables: Vec::new(),
    };
    let mut st = ParseState::default();
    loop {
        let pos = reader.buffer_position() as usize;
        let ev = reader
            .read_event()
            .map_err(|e| format!("line {}: malformed XML: {e}", line_of(text, pos)))?;
        let at = |msg: String| format!("line {}: {msg}", line_of(text, pos));
        match ev {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                element(&e, &mut md, &mut st).map_err(at)?;
            }
            Event::End(e) if e.name().as_ref() == b"Outputs" => st.in_outputs = false,
            _ => {}
        }
    }
    if !st.root_seen {
        return Err("no <fmiModelDescription> element".into());
    }
    if md.fmi_version != "2.0" {
        return Err(format!(
            "fmiVersion {:?}: only FMI 2.0 is supported",
            md.fmi_version
        ));
    }
    if md.model_identifier.is_empty() {
        return Err("no <CoSimulation modelIdentifier=...>: not a Co-Simulation FMU".into());
    }
    // The binary's file name is built from it: anything but a C
    // identifier (FMI 2.0 section 2.2.1) could name a file outside the FMU.
    if !is_c_identifier(&md.model_identifier) {
        return Err(format!(
            "modelIdentifier {:?} is not a C identifier (FMI 2.0: letters, digits and _, not starting with a digit)",
            md.model_identifier
        ));
    }
    check_variables(&md.variables)?;
    Ok(md)
}

fn is_c_identifier(s: &str) -> bool {
    let mut c = s.chars();
    c.next()
        .is_some_and(|f| f.is_ascii_alphabetic() || f == '_')
        && c.all(|x| x.is_ascii_alphanumeric() || x == '_')
}

/// FMI 2.0 section 2.2.7: a variable's name is unique; its valueReference
/// is unique per base type except for aliases, variables with the same
/// value. An alias set may hold at most one variable the environment sets
/// (input or parameter): two would write one value with two meanings.
fn check_variables(vars: &[Variable]) -> Result<(), String> {
    let mut names = std::collections::HashSet::new();
    let mut set_by_env: std::collections::HashMap<(VarType, u32), &str> =
        std::collections::HashMap::new();
    for v in vars {
        if !names.insert(v.name.as_str()) {
            return Err(format!("variable name `{}` is declared twice", v.name));
        }
        if matches!(v.causality, Causality::Input | Causality::Parameter) {
            let key = (v.ty.family(), v.vr);
            if let Some(other) = set_by_env.insert(key, &v.name) {
                return Err(format!(
                    "`{other}` and `{}` share the {} valueReference {}, and both are inputs or parameters (FMI 2.0 allows one in an alias set)",
                    v.name,
                    v.ty.family().name(),
                    v.vr
                ));
            }
        }
    }
    Ok(())
}

#[derive(Default)]
struct ParseState {
    root_seen: bool,
    in_outputs: bool,
    /// A ScalarVariable was opened and its type element not yet read.
    type_pending: bool,
}

fn element(e: &BytesStart, md: &mut ModelDescription, st: &mut ParseState) -> Result<(), String> {
    match e.name().as_ref() {
        b"fmiModelDescription" => {
            st.root_seen = true;
            md.fmi_version = attr(e, "fmiVersion")?.unwrap_or_default();
            md.model_name = attr(e, "modelName")?.unwrap_or_default();
            md.guid = attr(e, "guid")?.ok_or("fmiModelDescription has no guid")?;
            md.generation_tool = attr(e, "generationTool")?.unwrap_or_default();
        }
        b"CoSimulation" => {
            md.model_identifier =
                attr(e, "modelIdentifier")?.ok_or("CoSimulation has no modelIdentifier")?;
            md.can_handle_variable_step =
                attr(e, "canHandleVariableCommunicationStepSize")?.as_deref() == Some("true");
        }
        b"DefaultExperiment" => {
            md.default_start = parse_f64(attr(e, "startTime")?, "startTime")?;
            md.default_stop = parse_f64(attr(e, "stopTime")?, "stopTime")?;
            md.default_step = parse_f64(attr(e, "stepSize")?, "stepSize")?;
        }
        b"ScalarVariable" => {
            md.variables.push(scalar_variable(e)?);
            st.type_pending = true;
        }
        b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration" => {
            // Only the first type element after a ScalarVariable is its
            // type (others are in TypeDefinitions).
            if let (true, Some(v)) = (st.type_pending, md.variables.last_mut()) {
                st.type_pending = false;
                v.ty = match e.name().as_ref() {
                    b"Real" => VarType::Real,
                    b"Integer" => VarType::Integer,
                    b"Boolean" => VarType::Boolean,
                    b"String" => VarType::String,
                    _ => VarType::Enumeration,
                };
                v.unit = attr(e, "unit")?.unwrap_or_default();
                v.start = attr(e, "start")?;
                v.min = attr(e, "min")?;
                v.max = attr(e, "max")?;
            }
        }
        b"Outputs" => st.in_outputs = true,
        b"Unknown" if st.in_outputs => {
            let index: usize = attr(e, "index")?
                .ok_or("Outputs/Unknown without index")?
                .parse()
                .map_err(|_| "Outputs/Unknown index is not an integer")?;
            let n = md.variables.len();
            if index == 0 || index > n {
                return Err(format!("Outputs/Unknown index {index} out of 1..{n}"));
            }
            let deps = match attr(e, "dependencies")? {
                None => None,
                Some(s) => Some(
                    s.split_whitespace()
                        .map(|d| match d.parse::<usize>() {
                            Ok(i) if i >= 1 && i <= n => Ok(i - 1),
                            _ => Err(format!("dependency index {d:?} out of 1..{n}")),
                        })
                        .collect::<Result<Vec<_>, _>>()?,
                ),
            };
            md.variables[index - 1].dependencies = deps;
        }
        _ => {}
    }
    Ok(())
}

fn scalar_variable(e: &BytesStart) -> Result<Variable, String> {
    let name = attr(e, "name")?.ok_or("ScalarVariable without name")?;
    let vr = attr(e, "valueReference")?
        .ok_or_else(|| format!("{name}: no valueReference"))?
        .parse::<u32>()
        .map_err(|_| format!("{name}: valueReference is not an unsigned integer"))?;
    let causality = attr(e, "causality")?
        .map_or(Ok(Causality::default()), |c| c.parse())
        .map_err(|e| format!("{name}: {e}"))?;
    let variability = attr(e, "variability")?
        .map_or(Ok(Variability::default()), |v| v.parse())
        .map_err(|e| format!("{name}: {e}"))?;
    Ok(Variable {
        name,
        vr,
        causality,
        variability,
        // Until the type element arrives.
        ty: VarType::Real,
        unit: String::new(),
        start: None,
        min: None,
        max: None,
        description: attr(e, "description")?.unwrap_or_default(),
        dependencies: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
  <CoSimulation modelIdentifier="M" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real unit="m" start="1" min="0" max="1e3"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="0" causality="output"><Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2" dependencies="1"/><Unknown index="3" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn reads_variables_units_and_dependencies() {
        let md = parse(XML).unwrap();
        assert_eq!(md.model_identifier, "M");
        assert_eq!(md.default_step, Some(0.1));
        assert_eq!(md.variables.len(), 3);
        assert_eq!(md.variables[0].unit, "m");
        assert_eq!(md.variables[0].min.as_deref(), Some("0"));
        assert_eq!(md.variables[0].max.as_deref(), Some("1e3"));
        assert_eq!(md.variables[1].min, None);
        assert_eq!(md.variables[2].ty, VarType::Integer);
        assert_eq!(md.variables[2].unit, "");
        assert_eq!(md.variables[0].causality, Causality::Input);
        assert_eq!(md.variables[0].variability, Variability::Continuous);
        assert!(md.feeds_through(1, 0));
        assert!(!md.feeds_through(2, 0));
    }

    #[test]
    fn errors_name_the_line() {
        let bad = XML.replace(r#"valueReference="1""#, r#"valueReference="x""#);
        let e = parse(&bad).unwrap_err();
        assert!(
            e.starts_with("line 7:") && e.contains("y: valueReference"),
            "{e}"
        );
    }

    /// What other tools write and a strict schema reader rejects: vendor
    /// annotations (top level and per variable), the ME-only attribute
    /// `canHandleMultipleSetPerTimeInstant`, type definitions whose `Real`
    /// elements come before the variables, attributes we do not read.
    #[test]
    fn reads_annotations_and_attributes_it_does_not_know() {
        let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="T" guid="{t}" generationTool="x" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="T" canHandleVariableCommunicationStepSize="true"><SourceFiles><File name="t.c"/></SourceFiles></CoSimulation>
  <TypeDefinitions><SimpleType name="Length"><Real quantity="Length" unit="km"/></SimpleType></TypeDefinitions>
  <VendorAnnotations><Tool name="vendor"><anything at="all"/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" variability="discrete" canHandleMultipleSetPerTimeInstant="false">
      <Real declaredType="Length" unit="m" nominal="2" start="1"/>
      <Annotations><Tool name="vendor"/></Annotations>
    </ScalarVariable>
    <ScalarVariable name="s" valueReference="0" causality="parameter" variability="fixed"><String start="a"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#;
        let md = parse(xml).unwrap();
        assert_eq!(md.variables.len(), 2);
        let u = &md.variables[0];
        assert_eq!((u.unit.as_str(), u.start.as_deref()), ("m", Some("1")));
        assert_eq!(u.variability, Variability::Discrete);
        assert_eq!((u.min.as_deref(), u.max.as_deref()), (None, None));
        assert_eq!(md.variables[1].ty, VarType::String);
        assert_eq!(md.variables[1].start.as_deref(), Some("a"));
    }

    #[test]
    fn model_identifier_must_be_a_c_identifier() {
        for bad in ["/abs/path/Model", "../M", "M.so", "1M", "M x", ""] {
            let xml = XML.replace(
                r#"modelIdentifier="M""#,
                &format!("modelIdentifier=\"{bad}\""),
            );
            assert!(parse(&xml).is_err(), "{bad:?} accepted");
        }
        let e = parse(&XML.replace(r#"modelIdentifier="M""#, r#"modelIdentifier="/abs/K""#))
            .unwrap_err();
        assert!(
            e.contains(r#"modelIdentifier "/abs/K" is not a C identifier"#),
            "{e}"
        );
        let ok = XML.replace(r#"modelIdentifier="M""#, r#"modelIdentifier="_Model_2""#);
        assert_eq!(parse(&ok).unwrap().model_identifier, "_Model_2");
    }

    #[test]
    fn aliases_are_allowed_but_not_two_set_by_the_environment() {
        // y (output, Real, vr 1) aliased by a local: the same value.
        let alias = XML.replace(
            "  </ModelVariables>",
            r#"<ScalarVariable name="y_alias" valueReference="1"><Real/></ScalarVariable></ModelVariables>"#,
        );
        parse(&alias).unwrap();
        // An Integer with the vr of a Real input: another base type.
        let other_type = XML.replace(
            "  </ModelVariables>",
            r#"<ScalarVariable name="k" valueReference="0" causality="parameter" variability="fixed"><Integer start="1"/></ScalarVariable></ModelVariables>"#,
        );
        parse(&other_type).unwrap();
        let two_inputs = XML.replace(
            "  </ModelVariables>",
            r#"<ScalarVariable name="u2" valueReference="0" causality="input"><Real start="0"/></ScalarVariable></ModelVariables>"#,
        );
        let e = parse(&two_inputs).unwrap_err();
        assert!(
            e.contains("`u` and `u2` share the Real valueReference 0"),
            "{e}"
        );
        let twice = XML.replace(r#"name="n""#, r#"name="y""#);
        let e = parse(&twice).unwrap_err();
        assert!(e.contains("variable name `y` is declared twice"), "{e}");
    }

    #[test]
    fn unknown_causality_or_variability_names_the_variable() {
        let bad = XML.replace(
            r#"causality="output"><Real"#,
            r#"causality="output" variability="often"><Real"#,
        );
        let e = parse(&bad).unwrap_err();
        assert!(e.contains("y: unknown variability \"often\""), "{e}");
        let bad = XML.replace(r#"causality="input""#, r#"causality="in""#);
        let e = parse(&bad).unwrap_err();
        assert!(e.contains("u: unknown causality \"in\""), "{e}");
    }
}
