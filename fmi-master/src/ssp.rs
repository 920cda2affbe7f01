//! SSP 1.0 export: `SystemStructure.ssd` with the FMUs under `resources/`,
//! every name-rule connection listed, and the scenario's parameters as
//! inline ParameterValues on each component.

use crate::md::VarType;
use crate::run::Prepared;
use crate::scenario::Value;
use std::io::Write;
use std::path::Path;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn type_element(t: VarType) -> &'static str {
    match t {
        VarType::Real => "<ssc:Real/>",
        VarType::Integer => "<ssc:Integer/>",
        VarType::Boolean => "<ssc:Boolean/>",
        VarType::String => "<ssc:String/>",
        VarType::Enumeration => "<ssc:Integer/>",
    }
}

/// `resources/<modelIdentifier>.fmu`, or `resources/<role>-<id>.fmu` when
/// two different FMU files share a modelIdentifier.
fn fmu_file(p: &Prepared, m: usize) -> String {
    let f = &p.fmus[m].1;
    let id = &f.md.model_identifier;
    let shared = p
        .fmus
        .iter()
        .any(|(_, g)| g.md.model_identifier == *id && g.path != f.path);
    if shared {
        format!("resources/{}-{id}.fmu", p.fmus[m].0)
    } else {
        format!("resources/{id}.fmu")
    }
}

/// The SystemStructure.ssd text; `tool` is its generationTool.
pub fn ssd(p: &Prepared, tool: &str) -> String {
    let mut s = String::new();
    s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    s += &format!(
        "<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\" version=\"1.0\" name=\"{}\" \
generationTool=\"{}\">\n",
        esc(&p.scenario.name),
        esc(tool)
    );
    s += &format!(
        "  <ssd:System name=\"{}\" description=\"{}\">\n    <ssd:Elements>\n",
        esc(&p.scenario.name),
        esc(&p.scenario.description)
    );
    for (m, (role, f)) in p.fmus.iter().enumerate() {
        s += &format!("      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\">\n", esc(role), fmu_file(p, m));
        s += "        <ssd:Connectors>\n";
        // String outputs that feed nothing are left out: SSP tools need
        // not record them, and fmpy's simulate_ssp cannot read Strings.
        let connected: Vec<usize> = p
            .schedule
            .connections
            .iter()
            .filter(|c| c.from.member == m)
            .map(|c| c.from.var)
            .collect();
        let listed =
            f.md.inputs()
                .chain(f.md.outputs())
                .filter(|(i, v)| v.ty != VarType::String || connected.contains(i));
        for v in listed.map(|(_, v)| v) {
            let kind = if v.causality == crate::md::Causality::Input {
                "input"
            } else {
                "output"
            };
            s += &format!(
                "          <ssd:Connector name=\"{}\" kind=\"{kind}\">{}</ssd:Connector>\n",
                esc(&v.name),
                type_element(v.ty)
            );
        }
        s += "        </ssd:Connectors>\n";
        if !p.parameters[m].is_empty() {
            s += "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n";
            s += &format!("              <ssv:ParameterSet version=\"1.0\" name=\"{}\">\n                <ssv:Parameters>\n", esc(role));
            for (i, v) in &p.parameters[m] {
                let ty = match v {
                    Value::Real(_) => "Real",
                    Value::Integer(_) => "Integer",
                    Value::Boolean(_) => "Boolean",
                    Value::String(_) => "String",
                };
                s += &format!(
                    "                  <ssv:Parameter name=\"{}\"><ssv:{ty} value=\"{}\"/></ssv:Parameter>\n",
                    esc(&f.md.variables[*i].name),
                    esc(&v.text())
                );
            }
            s += "                </ssv:Parameters>\n              </ssv:ParameterSet>\n";
            s += "            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n";
        }
        s += "      </ssd:Component>\n";
    }
    s += "    </ssd:Elements>\n    <ssd:Connections>\n";
    for c in &p.schedule.connections {
        let from = &p.fmus[c.from.member];
        let to = &p.fmus[c.to.member];
        s += &format!(
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>\n",
            esc(&from.0),
            esc(&from.1.md.variables[c.from.var].name),
            esc(&to.0),
            esc(&to.1.md.variables[c.to.var].name)
        );
    }
    s += "    </ssd:Connections>\n  </ssd:System>\n";
    // The step as an OSP annotation: libcosim takes its algorithm from it
    // and has none without (it crashes unless its caller gives a step).
    s += &format!(
        "  <ssd:DefaultExperiment startTime=\"{:?}\" stopTime=\"{:?}\">\n    <ssd:Annotations>\n      \
<ssc:Annotation type=\"com.opensimulationplatform\">\n        <osp:Algorithm>\
<osp:FixedStepAlgorithm baseStepSize=\"{:?}\"/></osp:Algorithm>\n      </ssc:Annotation>\n    \
</ssd:Annotations>\n  </ssd:DefaultExperiment>\n",
        p.settings.start, p.settings.stop, p.settings.step
    );
    s += "</ssd:SystemStructureDescription>\n";
    s
}

/// Write the .ssp archive (through a temporary name).
pub fn write(p: &Prepared, path: &Path, tool: &str) -> Result<(), String> {
    let tmp = crate::record::partial(path);
    let err = |e: String| format!("{}: {e}", path.display());
    let file = std::fs::File::create(&tmp).map_err(|e| err(e.to_string()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    zip.start_file("SystemStructure.ssd", opts)
        .map_err(|e| err(e.to_string()))?;
    zip.write_all(ssd(p, tool).as_bytes())
        .map_err(|e| err(e.to_string()))?;
    let mut done = Vec::new();
    for m in 0..p.fmus.len() {
        let name = fmu_file(p, m);
        if done.contains(&name) {
            continue;
        }
        let bytes = std::fs::read(&p.fmus[m].1.path)
            .map_err(|e| err(format!("{}: {e}", p.fmus[m].1.path.display())))?;
        // FMUs are zips already: store them.
        let stored = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Stored);
        zip.start_file(name.as_str(), stored)
            .map_err(|e| err(e.to_string()))?;
        zip.write_all(&bytes).map_err(|e| err(e.to_string()))?;
        done.push(name);
    }
    zip.finish().map_err(|e| err(e.to_string()))?;
    std::fs::rename(&tmp, path).map_err(|e| err(e.to_string()))
}
