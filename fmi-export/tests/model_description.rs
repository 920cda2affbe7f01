//! The generated modelDescription.xml and GUID, for small models declared
//! here: the GUID changes exactly when the interface a master binds to
//! changes, and the XML carries what FMI 2.0 requires.
use fmi_export::{Context, Declarations, DefaultExperiment, Model, ModelInfo, Real, StepFailure};
use serde::{Deserialize, Serialize};

/// One model, in interface variants `V` (0 is the base).
#[derive(Clone, Serialize, Deserialize)]
struct Probe<const V: u8> {
    /// Handles do not serialize: declared again after a restore.
    #[serde(skip, default = "Probe::<V>::fresh_y")]
    y: Real,
}

impl<const V: u8> Probe<V> {
    fn fresh_y() -> Real {
        Self::new(&mut Declarations::new()).y
    }
}

impl<const V: u8> Model for Probe<V> {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Probe",
            model_identifier: "Probe",
            description: "a <probe> & \"friends\"",
            author: "tests",
            version: "1",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 2.5,
                tolerance: 1e-7,
                step_size: 0.125,
            },
            documentation: "",
            resources: &[],
        }
    }

    fn new(d: &mut Declarations) -> Self {
        let u = if V == 9 {
            d.integer("u").input(0).build().vr
        } else {
            d.real("u")
                .input(0.0)
                .unit("m")
                .description("the input")
                .build()
                .vr
        };
        struct Vr(u32);
        impl fmi_export::VarRef for Vr {
            fn vr(&self) -> u32 {
                self.0
            }
        }
        let p = d
            .real("p")
            .parameter(if V == 3 { 2.0 } else { 1.0 })
            .min(0.0);
        let p = if V == 7 { p.tunable() } else { p };
        let p = if V == 8 { p.max(10.0) } else { p };
        p.description(if V == 1 { "other words" } else { "a parameter" })
            .build();
        d.real("q").calculated_parameter().unit("s").build();
        let y = d
            .real(if V == 2 { "z" } else { "y" })
            .output()
            .unit(if V == 4 { "m/s" } else { "m" });
        let y = if V == 5 {
            y.depends_on(&[])
        } else {
            y.depends_on(&[&Vr(u)])
        };
        let y = y.build();
        if V == 6 {
            d.real("extra").output().depends_on(&[]).build();
        }
        Probe { y }
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        ctx.v[self.y] = 0.0;
        Ok(())
    }

    fn do_step(&mut self, _: &mut Context, _: f64, _: f64) -> Result<(), StepFailure> {
        Ok(())
    }
}

#[test]
fn the_guid_changes_exactly_when_the_interface_changes() {
    let base = fmi_export::guid::<Probe<0>>();
    assert_eq!(base, fmi_export::guid::<Probe<0>>(), "deterministic");
    assert_eq!(base.len(), 38);
    assert!(base.starts_with('{') && base.ends_with('}'));
    assert_eq!(
        fmi_export::guid::<Probe<1>>(),
        base,
        "a description is not interface"
    );
    let variants = [
        fmi_export::guid::<Probe<2>>(),
        fmi_export::guid::<Probe<3>>(),
        fmi_export::guid::<Probe<4>>(),
        fmi_export::guid::<Probe<5>>(),
        fmi_export::guid::<Probe<6>>(),
        fmi_export::guid::<Probe<7>>(),
        fmi_export::guid::<Probe<8>>(),
        fmi_export::guid::<Probe<9>>(),
    ];
    for (i, g) in variants.iter().enumerate() {
        assert_ne!(
            *g,
            base,
            "variant {} (rename, start, unit, dependencies, new variable, variability, max, type)",
            i + 2
        );
    }
    let mut all = variants.to_vec();
    all.sort();
    all.dedup();
    assert_eq!(all.len(), variants.len(), "every variant has its own guid");
}

#[test]
fn the_model_description_has_what_fmi_2_requires() {
    let x = fmi_export::model_description::<Probe<0>>();
    let has = |s: &str| assert!(x.contains(s), "missing {s}\n{x}");
    has(r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    has(r#"fmiVersion="2.0""#);
    has(&format!(r#"guid="{}""#, fmi_export::guid::<Probe<0>>()));
    has(r#"variableNamingConvention="structured""#);
    has(r#"description="a &lt;probe&gt; &amp; &quot;friends&quot;""#);
    for flag in [
        r#"modelIdentifier="Probe""#,
        r#"canHandleVariableCommunicationStepSize="true""#,
        r#"canGetAndSetFMUstate="true""#,
        r#"canSerializeFMUstate="true""#,
        r#"canBeInstantiatedOnlyOncePerProcess="false""#,
        r#"canInterpolateInputs="false""#,
        r#"canRunAsynchronuously="false""#,
        r#"providesDirectionalDerivative="false""#,
    ] {
        has(flag);
    }
    has(r#"<Unit name="m"><BaseUnit m="1"/></Unit>"#);
    has(r#"<Unit name="s"><BaseUnit s="1"/></Unit>"#);
    for cat in [
        "logEvents",
        "logStatusWarning",
        "logStatusDiscard",
        "logStatusError",
        "logStatusFatal",
        "logCalls",
        "logAll",
    ] {
        has(&format!(r#"<Category name="{cat}""#));
    }
    has(r#"<DefaultExperiment startTime="0.0" stopTime="2.5" tolerance="1e-7" stepSize="0.125"/>"#);
    // Value references are the declaration order; index = vr + 1.
    has(
        r#"<ScalarVariable name="u" valueReference="0" description="the input" causality="input" variability="continuous">"#,
    );
    has(r#"<Real unit="m" start="0.0"/>"#);
    has(
        r#"<ScalarVariable name="p" valueReference="1" description="a parameter" causality="parameter" variability="fixed" initial="exact">"#,
    );
    has(r#"<Real start="1.0" min="0.0"/>"#);
    has(
        r#"<ScalarVariable name="q" valueReference="2" causality="calculatedParameter" variability="fixed" initial="calculated">"#,
    );
    has(
        r#"<ScalarVariable name="y" valueReference="3" causality="output" variability="continuous" initial="calculated">"#,
    );
    // y depends on u within a communication point; the initial unknowns are
    // the calculated outputs and calculated parameters.
    has("<Outputs>\n      <Unknown index=\"4\" dependencies=\"1\"/>\n    </Outputs>");
    has("<InitialUnknowns>\n      <Unknown index=\"3\"/>\n      <Unknown index=\"4\"/>\n    </InitialUnknowns>");
    let no_deps = fmi_export::model_description::<Probe<5>>();
    assert!(
        no_deps.contains(r#"<Unknown index="4" dependencies=""/>"#),
        "an output with no direct feedthrough"
    );
}

#[test]
fn the_documentation_lists_every_variable() {
    let h = fmi_export::documentation::<Probe<0>>();
    assert!(h.starts_with("<!DOCTYPE html>"));
    for row in [
        "<code>u</code></td><td>0</td><td>input",
        "<code>p</code></td><td>1</td><td>parameter",
        "<code>y</code></td><td>3</td><td>output",
    ] {
        assert!(h.contains(row), "missing {row}");
    }
    assert!(h.contains("a &lt;probe&gt; &amp; &quot;friends&quot;"));
}
