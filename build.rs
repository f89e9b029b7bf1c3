//! Renders `modelDescription.xml` and its GUID from the variable table (`src/vars/table.rs`) and
//! the default geometry, into `$OUT_DIR/modelDescription.xml` and `$OUT_DIR/guid.rs`.
//!
//! The output is deterministic: no date or time, no randomness. The GUID is an FNV-1a 128-bit
//! hash of the XML rendered with an empty `guid` attribute, so it changes exactly when the
//! interface does.

// The library compiles these files too, and its build reports their lints: do not report them
// twice (or with the build script's narrower use, as dead code) here.
#[allow(dead_code, clippy::all)]
#[path = "src/model/bounds.rs"]
mod bounds;

#[allow(dead_code, clippy::all)]
#[path = "src/model/geometry.rs"]
mod geometry;

#[allow(dead_code, clippy::all)]
#[path = "src/sim/limits.rs"]
mod limits;

#[allow(dead_code, clippy::all)]
#[path = "src/vars/ranges.rs"]
mod ranges;

#[allow(dead_code, clippy::all)]
#[path = "src/vars/spec.rs"]
mod spec;

#[allow(dead_code, unused_imports, clippy::all)]
#[path = "src/vars/table.rs"]
mod table;

#[allow(dead_code, clippy::all)]
#[path = "src/vars/value.rs"]
mod value;

#[allow(dead_code, clippy::all)]
#[path = "src/vars/vr.rs"]
mod vr;

use std::io;
use std::path::PathBuf;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};

use table::{Causality, MODEL_IDENTIFIER, Type, VarSpec, Variability};
use value::Value;
const DESCRIPTION: &str = "Rub-impact dynamics of a dual-rotor aero-engine (LP and HP Timoshenko-beam rotors on \
bearings) with its casing: spool speeds and disc unbalances in; node, disc, bearing and rub \
responses out";

/// The SI base units of `<BaseUnit>`, in the order of [`table::UnitDef`]'s exponents.
const BASE_UNITS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

fn main() {
    for f in [
        "build.rs",
        "src/sim/limits.rs",
        "src/vars/ranges.rs",
        "src/vars/spec.rs",
        "src/vars/table.rs",
        "src/vars/value.rs",
        "src/vars/vr.rs",
        "src/model/bounds.rs",
        "src/model/geometry.rs",
        "data/default-geometry.json",
        "data/engine-scale-geometry.json",
    ] {
        println!("cargo:rerun-if-changed={f}");
    }

    let g = geometry::Geometry::from_json(geometry::DEFAULT_GEOMETRY_JSON)
        .unwrap_or_else(|e| panic!("data/default-geometry.json: {e}"));
    // The engine-scale geometry is bundled too (a `model.geometry` name that needs no file).
    geometry::Geometry::from_json(geometry::ENGINE_SCALE_GEOMETRY_JSON)
        .unwrap_or_else(|e| panic!("data/engine-scale-geometry.json: {e}"));
    assert!(
        vr::fits(&table::INTERFACE),
        "the interface's sizes exceed the value-reference blocks of src/vars/vr.rs"
    );
    let vars = table::table(&g, &table::INTERFACE);
    check(&vars);

    let unsigned = render(&vars, "").expect("render modelDescription.xml");
    let guid = format_guid(fnv1a_128(unsigned.as_bytes()));
    let xml = render(&vars, &guid).expect("render modelDescription.xml");

    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("OUT_DIR is set by cargo"));
    std::fs::write(out.join("modelDescription.xml"), &xml).expect("write modelDescription.xml");
    let guid_rs = format!(
        "/// The FMU's GUID: the `guid` attribute of `modelDescription.xml`, a hash of the interface.\n\
         pub const GUID: &str = \"{guid}\";\n"
    );
    std::fs::write(out.join("guid.rs"), guid_rs).expect("write guid.rs");
}

/// Fail the build early on a table that could not be rendered into a valid file.
fn check(vars: &[VarSpec]) {
    let mut seen = std::collections::BTreeMap::new();
    for (i, v) in vars.iter().enumerate() {
        assert_eq!(v.index, i, "{}: index must be its position", v.name);
        if let Some(other) = seen.insert(v.vr, &v.name) {
            panic!("{} and {other} share the value reference {}", v.name, v.vr);
        }
        if let Some(Value::Real(x)) = &v.start {
            assert!(x.is_finite(), "{}: start value {x} is not finite", v.name);
        }
        // Every Real parameter and input declares its range, and starts inside it.
        let settable_real = v.ty == Type::Real && v.causality != Causality::Output;
        match (settable_real, v.range, &v.start) {
            (true, Some((min, max)), Some(Value::Real(x))) => {
                assert!(
                    min.is_finite() && max.is_finite() && min <= max,
                    "{}: range [{min}, {max}]",
                    v.name
                );
                assert!(
                    (min..=max).contains(x),
                    "{}: start {x} outside [{min}, {max}]",
                    v.name
                );
            }
            (false, None, _) => {}
            // An Integer parameter may declare a range; it starts inside it.
            (false, Some((min, max)), Some(Value::Integer(n))) if v.ty == Type::Integer => {
                assert!(
                    min <= max && (min..=max).contains(&f64::from(*n)),
                    "{}: start {n} outside [{min}, {max}]",
                    v.name
                );
            }
            (true, ..) => panic!(
                "{}: a Real parameter or input needs a range and a start",
                v.name
            ),
            (false, Some(_), _) => {
                panic!(
                    "{}: only Real and Integer parameters and inputs have a range",
                    v.name
                )
            }
        }
        if let Some(u) = v.unit {
            let def = table::UNITS.iter().find(|d| d.0 == u);
            let def = def.unwrap_or_else(|| panic!("{}: unit {u} is not in UNITS", v.name));
            if let Some(du) = v.display_unit {
                assert!(
                    def.2.iter().any(|d| d.0 == du),
                    "{}: display unit {du} is not defined for {u}",
                    v.name
                );
            }
        } else {
            assert!(
                v.display_unit.is_none(),
                "{}: display unit without a unit",
                v.name
            );
        }
    }
}

/// Rust's shortest round-trip representation of a finite float (`1.0`, `0.0001`, `1e-6`): all are
/// valid `xs:double` literals.
fn real(x: f64) -> String {
    assert!(
        x.is_finite(),
        "non-finite number {x} in modelDescription.xml"
    );
    format!("{x:?}")
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Continuous => "continuous",
        Variability::Discrete => "discrete",
    }
}

fn render(vars: &[VarSpec], guid: &str) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("guid", guid),
            ("description", DESCRIPTION),
            ("generationTool", &format!("{MODEL_IDENTIFIER} build.rs")),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|w| {
            co_simulation(w)?;
            unit_definitions(w)?;
            type_definitions(w)?;
            log_categories(w)?;
            default_experiment(w)?;
            model_variables(w, vars)?;
            model_structure(w, vars)
        })?;
    let mut xml = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    xml.push('\n');
    Ok(xml)
}

type W = Writer<Vec<u8>>;

fn co_simulation(w: &mut W) -> io::Result<()> {
    w.create_element("CoSimulation")
        .with_attributes([
            ("modelIdentifier", MODEL_IDENTIFIER),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "true"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ])
        .write_empty()?;
    Ok(())
}

fn unit_definitions(w: &mut W) -> io::Result<()> {
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for (name, exponents, display) in table::UNITS {
                w.create_element("Unit")
                    .with_attribute(("name", *name))
                    .write_inner_content(|w| {
                        let exps: Vec<(&str, String)> = BASE_UNITS
                            .iter()
                            .zip(exponents)
                            .filter(|(_, e)| **e != 0)
                            .map(|(b, e)| (*b, e.to_string()))
                            .collect();
                        w.create_element("BaseUnit")
                            .with_attributes(exps.iter().map(|(b, e)| (*b, e.as_str())))
                            .write_empty()?;
                        for (du, factor) in *display {
                            w.create_element("DisplayUnit")
                                .with_attribute(("name", *du))
                                .with_attribute(("factor", real(*factor).as_str()))
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

fn type_definitions(w: &mut W) -> io::Result<()> {
    w.create_element("TypeDefinitions")
        .write_inner_content(|w| {
            for (name, items) in table::ENUMERATIONS {
                w.create_element("SimpleType")
                    .with_attribute(("name", *name))
                    .write_inner_content(|w| {
                        w.create_element("Enumeration").write_inner_content(|w| {
                            for (item, value, description) in *items {
                                w.create_element("Item")
                                    .with_attribute(("name", *item))
                                    .with_attribute(("value", value.to_string().as_str()))
                                    .with_attribute(("description", *description))
                                    .write_empty()?;
                            }
                            Ok(())
                        })?;
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

fn log_categories(w: &mut W) -> io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, description) in table::LOG_CATEGORIES {
            w.create_element("Category")
                .with_attribute(("name", *name))
                .with_attribute(("description", *description))
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

fn default_experiment(w: &mut W) -> io::Result<()> {
    w.create_element("DefaultExperiment")
        .with_attribute(("startTime", "0"))
        .with_attribute(("stopTime", real(table::DEFAULT_STOP_TIME).as_str()))
        .with_attribute(("stepSize", real(limits::DEFAULT_STEP).as_str()))
        .write_empty()?;
    Ok(())
}

fn model_variables(w: &mut W, vars: &[VarSpec]) -> io::Result<()> {
    w.create_element("ModelVariables")
        .write_inner_content(|w| {
            for (i, v) in vars.iter().enumerate() {
                // Comment the 1-based index that ModelStructure refers to.
                w.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(
                    " Index {} ",
                    i + 1
                ))))?;
                scalar_variable(w, v)?;
            }
            Ok(())
        })?;
    Ok(())
}

fn scalar_variable(w: &mut W, v: &VarSpec) -> io::Result<()> {
    let vr = v.vr.to_string();
    // `initial` is left at its default everywhere: exact for parameters, calculated for
    // outputs, and not allowed for inputs.
    w.create_element("ScalarVariable")
        .with_attribute(("name", v.name.as_str()))
        .with_attribute(("valueReference", vr.as_str()))
        .with_attribute(("description", v.description.as_str()))
        .with_attribute(("causality", causality(v.causality)))
        .with_attribute(("variability", variability(v.variability)))
        .write_inner_content(|w| {
            let start = v.start.as_ref().map(|s| match s {
                Value::Real(x) => real(*x),
                Value::Integer(n) => n.to_string(),
                Value::Boolean(b) => b.to_string(),
                Value::Str(s) => s.clone(),
            });
            let mut attrs: Vec<(&str, &str)> = Vec::new();
            let tag = match v.ty {
                Type::Real => "Real",
                Type::Integer => "Integer",
                Type::Boolean => "Boolean",
                Type::String => "String",
                Type::Enumeration(declared) => {
                    attrs.push(("declaredType", declared));
                    "Enumeration"
                }
            };
            if let Some(u) = v.unit {
                attrs.push(("unit", u));
            }
            if let Some(du) = v.display_unit {
                attrs.push(("displayUnit", du));
            }
            let range = v.range.map(|(min, max)| match v.ty {
                // Integer bounds are whole numbers: written without a decimal point.
                Type::Integer => (format!("{}", min as i64), format!("{}", max as i64)),
                _ => (real(min), real(max)),
            });
            if let Some((min, max)) = &range {
                attrs.push(("min", min.as_str()));
                attrs.push(("max", max.as_str()));
            }
            if let Some(s) = &start {
                attrs.push(("start", s.as_str()));
            }
            w.create_element(tag).with_attributes(attrs).write_empty()?;
            Ok(())
        })?;
    Ok(())
}

fn model_structure(w: &mut W, vars: &[VarSpec]) -> io::Result<()> {
    // 1-based indices of the outputs in ModelVariables.
    let outputs: Vec<String> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            if outputs.is_empty() {
                return Ok(());
            }
            // No direct feed-through: every output is computed from the states.
            w.create_element("Outputs").write_inner_content(|w| {
                for i in &outputs {
                    w.create_element("Unknown")
                        .with_attribute(("index", i.as_str()))
                        .with_attribute(("dependencies", ""))
                        .write_empty()?;
                }
                Ok(())
            })?;
            // FMI 2.0 section 2.2.8: the outputs with initial="approx" or "calculated" (all of ours),
            // plus calculated parameters and (Model Exchange) states and derivatives, of which there
            // are none. No `dependencies` attribute: each may depend on all knowns.
            w.create_element("InitialUnknowns")
                .write_inner_content(|w| {
                    for i in &outputs {
                        w.create_element("Unknown")
                            .with_attribute(("index", i.as_str()))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

/// FNV-1a, 128 bits.
fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013b;
    bytes
        .iter()
        .fold(OFFSET, |h, &b| (h ^ u128::from(b)).wrapping_mul(PRIME))
}

/// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
fn format_guid(h: u128) -> String {
    let s = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &s[0..8],
        &s[8..12],
        &s[12..16],
        &s[16..20],
        &s[20..32]
    )
}
