//! `modelDescription.xml` generated from the declarations, and the GUID.

use crate::logging::{Category, LOG_ALL};
use crate::vars::{Causality, Declarations, Initial, Start, Variable};
use crate::ModelInfo;
use sha2::{Digest, Sha256};
use std::fmt::Write;

/// Escape text for an XML attribute value.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' => out.push_str("&#10;"),
            c => out.push(c),
        }
    }
    out
}

/// The start value as the XML writes it.
pub fn start_text(s: &Start) -> String {
    match s {
        Start::Real(x) => format!("{x:?}"),
        Start::Integer(x) => x.to_string(),
        Start::Boolean(x) => x.to_string(),
        Start::String(x) => x.clone(),
    }
}

/// GUID: a SHA-256 of everything a master binds to (not the descriptions).
pub fn guid(info: &ModelInfo, decl: &Declarations) -> String {
    let mut h = Sha256::new();
    h.update(info.model_identifier.as_bytes());
    for v in decl.variables() {
        let line = format!(
            "|{}|{}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}",
            v.vr,
            v.name,
            v.kind,
            v.causality,
            v.variability,
            v.initial,
            v.unit,
            v.start,
            v.min,
            v.max,
            v.dependencies
        );
        h.update(line.as_bytes());
    }
    let d = h.finalize();
    let hex: String = d.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

fn type_element(v: &Variable) -> String {
    let mut attrs = String::new();
    if let Some(u) = &v.unit {
        write!(attrs, r#" unit="{}""#, escape(u)).unwrap();
    }
    if let Some(s) = &v.start {
        write!(attrs, r#" start="{}""#, escape(&start_text(s))).unwrap();
    }
    let num = |x: f64| {
        if v.kind == crate::vars::Kind::Integer {
            (x as i64).to_string()
        } else {
            format!("{x:?}")
        }
    };
    if let Some(m) = v.min {
        write!(attrs, r#" min="{}""#, num(m)).unwrap();
    }
    if let Some(m) = v.max {
        write!(attrs, r#" max="{}""#, num(m)).unwrap();
    }
    format!("<{}{attrs}/>", v.kind.xml_name())
}

pub fn model_description(info: &ModelInfo, decl: &Declarations) -> String {
    let mut x = String::new();
    let e = &info.default_experiment;
    writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
    writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" author="{}" version="{}" generationTool="fmi-export {}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        escape(info.model_name),
        guid(info, decl),
        escape(info.description),
        escape(info.author),
        escape(info.version),
        env!("CARGO_PKG_VERSION"),
    )
    .unwrap();
    writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        escape(info.model_identifier)
    )
    .unwrap();

    let mut units: Vec<&str> = decl
        .variables()
        .iter()
        .filter_map(|v| v.unit.as_deref())
        .collect();
    units.sort_unstable();
    units.dedup();
    if !units.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for u in units {
            let exps = crate::units::base_units(u).expect("unit checked at declaration");
            let mut base = String::new();
            for (name, e) in crate::units::BASE_NAMES.iter().zip(exps) {
                if e != 0 {
                    write!(base, r#" {name}="{e}""#).unwrap();
                }
            }
            writeln!(
                x,
                r#"    <Unit name="{}"><BaseUnit{base}/></Unit>"#,
                escape(u)
            )
            .unwrap();
        }
        x.push_str("  </UnitDefinitions>\n");
    }

    x.push_str("  <LogCategories>\n");
    for c in Category::ALL {
        writeln!(
            x,
            r#"    <Category name="{}" description="{}"/>"#,
            c.name(),
            escape(c.description())
        )
        .unwrap();
    }
    writeln!(
        x,
        r#"    <Category name="{LOG_ALL}" description="Every category above"/>"#
    )
    .unwrap();
    x.push_str("  </LogCategories>\n");

    writeln!(
        x,
        r#"  <DefaultExperiment startTime="{:?}" stopTime="{:?}" tolerance="{:?}" stepSize="{:?}"/>"#,
        e.start_time, e.stop_time, e.tolerance, e.step_size
    )
    .unwrap();

    x.push_str("  <ModelVariables>\n");
    for v in decl.variables() {
        let mut attrs = format!(r#"name="{}" valueReference="{}""#, escape(&v.name), v.vr);
        if !v.description.is_empty() {
            write!(attrs, r#" description="{}""#, escape(&v.description)).unwrap();
        }
        write!(
            attrs,
            r#" causality="{}" variability="{}""#,
            v.causality.xml_name(),
            v.variability.xml_name()
        )
        .unwrap();
        if let Some(i) = v.initial {
            write!(attrs, r#" initial="{}""#, i.xml_name()).unwrap();
        }
        writeln!(x, "    <!-- {} -->", v.vr + 1).unwrap();
        writeln!(x, "    <ScalarVariable {attrs}>").unwrap();
        writeln!(x, "      {}", type_element(v)).unwrap();
        x.push_str("    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n");

    x.push_str("  <ModelStructure>\n");
    let outputs: Vec<&Variable> = decl
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    if !outputs.is_empty() {
        x.push_str("    <Outputs>\n");
        for v in &outputs {
            match &v.dependencies {
                Some(deps) => {
                    let mut idx: Vec<u32> = deps.iter().map(|d| d + 1).collect();
                    idx.sort_unstable();
                    idx.dedup();
                    let list: Vec<String> = idx.iter().map(u32::to_string).collect();
                    writeln!(
                        x,
                        r#"      <Unknown index="{}" dependencies="{}"/>"#,
                        v.vr + 1,
                        list.join(" ")
                    )
                    .unwrap();
                }
                None => writeln!(x, r#"      <Unknown index="{}"/>"#, v.vr + 1).unwrap(),
            }
        }
        x.push_str("    </Outputs>\n");
    }
    let initial: Vec<&Variable> = decl
        .variables()
        .iter()
        .filter(|v| {
            (v.causality == Causality::Output
                && matches!(v.initial, Some(Initial::Approx) | Some(Initial::Calculated)))
                || v.causality == Causality::CalculatedParameter
        })
        .collect();
    if !initial.is_empty() {
        x.push_str("    <InitialUnknowns>\n");
        for v in initial {
            writeln!(x, r#"      <Unknown index="{}"/>"#, v.vr + 1).unwrap();
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n");
    x.push_str("</fmiModelDescription>\n");
    x
}
