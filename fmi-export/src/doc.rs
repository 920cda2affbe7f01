//! `documentation/index.html`, generated: the model's own text, then its
//! default experiment, capabilities and every variable with unit and default.

use crate::vars::Declarations;
use crate::xml::{escape, start_text};
use crate::ModelInfo;
use std::fmt::Write;

pub fn index_html(info: &ModelInfo, decl: &Declarations) -> String {
    let mut h = String::new();
    let e = &info.default_experiment;
    write!(
        h,
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{name}</title>
<style>body{{font-family:sans-serif;max-width:75em;margin:2em auto;line-height:1.4}}
table{{border-collapse:collapse}}td,th{{border:1px solid #bbb;padding:2px 6px;text-align:left;vertical-align:top}}
code{{background:#f4f4f4}}</style></head><body>
<h1>{name} <small>({id}.fmu, FMI 2.0 Co-Simulation, version {version})</small></h1>
<p>{desc}</p>
{doc}
<h2>Default experiment</h2>
<p>start {start} s, stop {stop} s, communication step {step} s.</p>
<h2>Capabilities</h2>
<p>Variable communication step sizes; get/set and serialization of the FMU state;
any number of instances per process, each usable from its own thread.
Log categories: logEvents, logStatusWarning, logStatusDiscard, logStatusError,
logStatusFatal, logCalls, logAll (errors are always logged).</p>
<h2>Variables</h2>
<table><tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>default</th><th>range</th><th>description</th></tr>
"#,
        name = escape(info.model_name),
        id = escape(info.model_identifier),
        version = escape(info.version),
        desc = escape(info.description),
        doc = info.documentation,
        start = e.start_time,
        stop = e.stop_time,
        step = e.step_size,
    )
    .unwrap();
    for v in decl.variables() {
        let range = match (v.min, v.max) {
            (None, None) => String::new(),
            (lo, hi) => format!(
                "[{}, {}]",
                lo.map_or("-inf".into(), |x| x.to_string()),
                hi.map_or("inf".into(), |x| x.to_string())
            ),
        };
        writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&v.name),
            v.vr,
            v.causality.xml_name(),
            v.variability.xml_name(),
            v.kind.xml_name(),
            escape(v.unit.as_deref().unwrap_or("")),
            escape(&v.start.as_ref().map(start_text).unwrap_or_default()),
            range,
            escape(&v.description),
        )
        .unwrap();
    }
    h.push_str("</table>\n</body></html>\n");
    h
}
