//! `modelDescription.xml`: the committed copy matches the generated one, it parses, and it obeys
//! the FMI 2.0 rules on names, value references, start values, causality/variability, units and
//! ModelStructure.

use std::collections::{BTreeMap, HashSet};

use dual_rotor_casing::model::geometry::Geometry;
use dual_rotor_casing::vars::{self, GUID, MODEL_DESCRIPTION};

const REFRESH: &str = "modelDescription/modelDescription.xml differs from the one build.rs generates \
from src/vars/table.rs. If the interface change is intended, refresh the committed copy with \
`scripts/update-model-description` and commit it (check that no existing value reference \
changed: they are stable, see src/vars/vr.rs).";

fn committed() -> String {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    );
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {path}: {e}. {REFRESH}"))
}

#[test]
fn committed_copy_matches_generated() {
    let committed = committed();
    if committed != MODEL_DESCRIPTION {
        let line = committed
            .lines()
            .zip(MODEL_DESCRIPTION.lines())
            .position(|(a, b)| a != b)
            .map_or_else(
                || "the end (one is a prefix of the other)".to_string(),
                |i| format!("line {}", i + 1),
            );
        panic!("first difference at {line}. {REFRESH}");
    }
}

#[test]
fn guid_is_the_guid_attribute() {
    let root = parse(MODEL_DESCRIPTION);
    assert_eq!(root.attr("guid"), Some(GUID));
    let hex: Vec<usize> = GUID
        .trim_matches(['{', '}'])
        .split('-')
        .map(str::len)
        .collect();
    assert!(GUID.starts_with('{') && GUID.ends_with('}'), "{GUID}");
    assert_eq!(hex, [8, 4, 4, 4, 12], "{GUID}");
    assert!(
        GUID.trim_matches(['{', '}'])
            .chars()
            .all(|c| c == '-' || c.is_ascii_hexdigit()),
        "{GUID}"
    );
    assert_eq!(MODEL_DESCRIPTION.matches(GUID).count(), 1);
}

#[test]
fn parses_with_fmi_schema() {
    let md: fmi_schema::fmi2::Fmi2ModelDescription = MODEL_DESCRIPTION
        .parse()
        .unwrap_or_else(|e| panic!("fmi-schema rejects the file: {e:?}"));
    let table = vars::table::table(&Geometry::default_model(), &vars::table::INTERFACE);
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.guid, GUID);
    assert_eq!(md.num_variables(), table.len());
    let cs = md.co_simulation.as_ref().expect("CoSimulation element");
    assert_eq!(cs.model_identifier, "DualRotorCasing");
    let outputs = table
        .iter()
        .filter(|v| v.causality == vars::Causality::Output)
        .count();
    assert_eq!(md.model_structure.outputs.unknowns.len(), outputs);
    for (v, t) in md.model_variables.variables.iter().zip(&table) {
        assert_eq!(v.name, t.name);
        assert_eq!(v.value_reference, t.vr);
    }
}

#[test]
fn matches_the_table() {
    let root = parse(MODEL_DESCRIPTION);
    let table = vars::table::table(&Geometry::default_model(), &vars::table::INTERFACE);
    let svs = root
        .child("ModelVariables")
        .children_named("ScalarVariable");
    assert_eq!(svs.len(), table.len());
    for (sv, t) in svs.iter().zip(&table) {
        assert_eq!(sv.attr("name"), Some(t.name.as_str()));
        assert_eq!(sv.attr("valueReference"), Some(t.vr.to_string().as_str()));
        assert_eq!(
            sv.attr("description"),
            Some(t.description.as_str()),
            "{}",
            t.name
        );
        let ty = &sv.children[0];
        assert_eq!(ty.attr("unit"), t.unit, "{}", t.name);
        assert_eq!(ty.attr("displayUnit"), t.display_unit, "{}", t.name);
    }
}

/// Every Real parameter and input declares `min` and `max`, the range its setter enforces,
/// with the start value inside; so does an Integer parameter with a range (`solver.modes`);
/// nothing else does.
#[test]
fn real_parameters_and_inputs_declare_their_range() {
    let root = parse(MODEL_DESCRIPTION);
    let svs = root
        .child("ModelVariables")
        .children_named("ScalarVariable");
    let number = |e: &Elem, a: &str| e.attr(a).map(|x| x.parse::<f64>().expect(a));
    for (sv, t) in svs.iter().zip(vars::variables()) {
        let ty = &sv.children[0];
        let settable = sv.attr("causality") != Some("output");
        let (min, max) = (number(ty, "min"), number(ty, "max"));
        if ty.name == "Real" && settable {
            let (lo, hi) = (min.expect(&t.name), max.expect(&t.name));
            assert_eq!(Some((lo, hi)), t.range, "{}", t.name);
            let start = number(ty, "start").unwrap();
            assert!(lo <= start && start <= hi, "{}: start {start}", t.name);
        } else if ty.name == "Integer" && settable && t.range.is_some() {
            assert_eq!(min.zip(max), t.range, "{}", t.name);
            let start = number(ty, "start").unwrap();
            assert!(
                min <= Some(start) && Some(start) <= max,
                "{}: start {start}",
                t.name
            );
        } else {
            assert_eq!((min, max), (None, None), "{}", t.name);
        }
    }
}

// ---- FMI 2.0 rules --------------------------------------------------------------------------

#[test]
fn root_and_child_order() {
    let root = parse(MODEL_DESCRIPTION);
    assert_eq!(root.name, "fmiModelDescription");
    assert_eq!(root.attr("fmiVersion"), Some("2.0"));
    assert_eq!(root.attr("variableNamingConvention"), Some("structured"));
    assert!(
        root.attr("generationDateAndTime").is_none(),
        "the file must be deterministic"
    );
    // The XSD's sequence.
    let order = [
        "ModelExchange",
        "CoSimulation",
        "UnitDefinitions",
        "TypeDefinitions",
        "LogCategories",
        "DefaultExperiment",
        "VendorAnnotations",
        "ModelVariables",
        "ModelStructure",
    ];
    let pos: Vec<usize> = root
        .children
        .iter()
        .map(|c| {
            order
                .iter()
                .position(|o| *o == c.name)
                .unwrap_or_else(|| panic!("unknown element {}", c.name))
        })
        .collect();
    assert!(
        pos.windows(2).all(|w| w[0] < w[1]),
        "children out of XSD order or repeated: {pos:?}"
    );
    let cs = root.child("CoSimulation");
    assert_eq!(cs.attr("modelIdentifier"), Some("DualRotorCasing"));
    assert_eq!(cs.attr("canNotUseMemoryManagementFunctions"), Some("true"));
    assert_eq!(
        cs.attr("canHandleVariableCommunicationStepSize"),
        Some("true")
    );
    let de = root.child("DefaultExperiment");
    for a in ["startTime", "stopTime", "stepSize"] {
        let x: f64 = de
            .attr(a)
            .unwrap_or_else(|| panic!("DefaultExperiment {a}"))
            .parse()
            .unwrap();
        assert!(x.is_finite() && x >= 0.0);
    }
}

#[test]
fn names_follow_the_structured_convention_and_are_unique() {
    for good in [
        "a",
        "_x1",
        "lp.node[3].ux",
        "a[1,2].b",
        "der(x)",
        "der(a.b[2],2)",
        "'q name'.x",
    ] {
        assert!(structured_name(good), "{good} should be accepted");
    }
    for bad in [
        "", "1a", "a.", ".a", "a..b", "a[]", "a[1", "a[x]", "a b", "a.1", "der(x", "a-b", "a[1]b",
    ] {
        assert!(!structured_name(bad), "{bad} should be rejected");
    }
    let root = parse(MODEL_DESCRIPTION);
    let mut seen = HashSet::new();
    for sv in root
        .child("ModelVariables")
        .children_named("ScalarVariable")
    {
        let name = sv.attr("name").expect("name");
        assert!(
            structured_name(name),
            "{name} violates the structured naming convention (FMI 2.0, 2.2.9)"
        );
        assert!(seen.insert(name), "duplicate name {name}");
    }
}

#[test]
fn value_references_are_unique_and_follow_the_blocks() {
    let root = parse(MODEL_DESCRIPTION);
    let svs = root
        .child("ModelVariables")
        .children_named("ScalarVariable");
    let mut seen = HashSet::new();
    for (sv, t) in svs.iter().zip(vars::variables()) {
        let vr: u32 = sv
            .attr("valueReference")
            .expect("valueReference")
            .parse()
            .expect("unsigned");
        let name = sv.attr("name").unwrap();
        assert!(seen.insert(vr), "{name}: value reference {vr} twice");
        assert_eq!(
            vr,
            vars::vr::value_reference(t.var),
            "{name}: VR must be the one of its block (src/vars/vr.rs)"
        );
    }
}

/// Adding a node, a disc or a bearing shifts no existing value reference.
#[test]
fn a_bigger_interface_keeps_every_value_reference() {
    let g = Geometry::default_model();
    let base = vars::table::table(&g, &vars::table::INTERFACE);
    let i = vars::table::INTERFACE;
    let bigger = [
        vars::table::Sizes {
            lp_nodes: i.lp_nodes + 1,
            ..i
        },
        vars::table::Sizes {
            hp_nodes: i.hp_nodes + 1,
            casing_nodes: i.casing_nodes + 1,
            discs: i.discs + 1,
            bearings: i.bearings + 1,
            ..i
        },
    ];
    for sizes in bigger {
        assert!(vars::vr::fits(&sizes));
        let t = vars::table::table(&g, &sizes);
        assert!(t.len() > base.len());
        let by_name: BTreeMap<&str, u32> = t.iter().map(|s| (s.name.as_str(), s.vr)).collect();
        for s in &base {
            assert_eq!(by_name.get(s.name.as_str()), Some(&s.vr), "{}", s.name);
        }
        let unique: HashSet<u32> = t.iter().map(|s| s.vr).collect();
        assert_eq!(unique.len(), t.len(), "{sizes:?}: value references collide");
    }
    // The one more LP node is lp.node[15], after lp.node[14].
    let t = vars::table::table(&g, &bigger[0]);
    let vr = |n: &str| t.iter().find(|s| s.name == n).map(|s| s.vr);
    assert_eq!(vr("lp.node[15].ux"), Some(1150));
    assert_eq!(vr("lp.node[14].rz"), Some(1142));
}

#[test]
fn causality_variability_initial_and_start() {
    let root = parse(MODEL_DESCRIPTION);
    let enums: HashSet<&str> = root
        .child("TypeDefinitions")
        .children_named("SimpleType")
        .iter()
        .filter(|t| t.children.first().is_some_and(|e| e.name == "Enumeration"))
        .map(|t| t.attr("name").unwrap())
        .collect();
    for sv in root
        .child("ModelVariables")
        .children_named("ScalarVariable")
    {
        let name = sv.attr("name").unwrap();
        // Defaults of the XSD.
        let causality = sv.attr("causality").unwrap_or("local");
        let variability = sv.attr("variability").unwrap_or("continuous");
        let initial = sv.attr("initial");
        assert_eq!(sv.children.len(), 1, "{name}: exactly one type element");
        let ty = &sv.children[0];
        let start = ty.attr("start");
        match ty.name.as_str() {
            "Real" | "Integer" | "Boolean" | "String" => {}
            "Enumeration" => {
                let d = ty
                    .attr("declaredType")
                    .unwrap_or_else(|| panic!("{name}: Enumeration needs declaredType"));
                assert!(
                    enums.contains(d),
                    "{name}: declaredType {d} is not an enumeration in TypeDefinitions"
                );
            }
            other => panic!("{name}: unknown type element {other}"),
        }
        if variability == "continuous" {
            assert_eq!(
                ty.name, "Real",
                "{name}: only Real variables may be continuous"
            );
        }
        match causality {
            "parameter" => {
                assert!(
                    matches!(variability, "fixed" | "tunable"),
                    "{name}: parameter must be fixed or tunable, is {variability}"
                );
                assert!(
                    matches!(initial, None | Some("exact")),
                    "{name}: parameter initial must be exact, is {initial:?}"
                );
                assert!(start.is_some(), "{name}: parameter needs a start value");
            }
            "input" => {
                assert!(
                    matches!(variability, "continuous" | "discrete"),
                    "{name}: input must be continuous or discrete"
                );
                assert!(initial.is_none(), "{name}: inputs must not have initial");
                assert!(start.is_some(), "{name}: input needs a start value");
            }
            "output" => {
                assert!(
                    matches!(variability, "continuous" | "discrete"),
                    "{name}: output must be continuous or discrete"
                );
                assert!(
                    matches!(initial, None | Some("calculated")),
                    "{name}: outputs are calculated here, is {initial:?}"
                );
                assert!(
                    start.is_none(),
                    "{name}: a calculated output must not have a start value"
                );
            }
            other => panic!("{name}: unexpected causality {other}"),
        }
        if let Some(s) = start {
            match ty.name.as_str() {
                "Real" => assert!(
                    s.parse::<f64>().is_ok_and(f64::is_finite),
                    "{name}: start {s}"
                ),
                "Integer" | "Enumeration" => assert!(s.parse::<i32>().is_ok(), "{name}: start {s}"),
                "Boolean" => assert!(
                    matches!(s, "true" | "false" | "1" | "0"),
                    "{name}: start {s}"
                ),
                _ => {}
            }
        }
    }
}

#[test]
fn enumeration_starts_are_items() {
    let root = parse(MODEL_DESCRIPTION);
    let items: BTreeMap<&str, Vec<&str>> = root
        .child("TypeDefinitions")
        .children_named("SimpleType")
        .iter()
        .map(|t| {
            (
                t.attr("name").unwrap(),
                t.child("Enumeration")
                    .children_named("Item")
                    .iter()
                    .map(|i| i.attr("value").unwrap())
                    .collect(),
            )
        })
        .collect();
    for sv in root
        .child("ModelVariables")
        .children_named("ScalarVariable")
    {
        let ty = &sv.children[0];
        if ty.name == "Enumeration" {
            let values = &items[ty.attr("declaredType").unwrap()];
            let start = ty.attr("start").unwrap();
            assert!(
                values.contains(&start),
                "{}: start {start} is not an item of its enumeration",
                sv.attr("name").unwrap()
            );
        }
    }
}

#[test]
fn units_and_display_units_are_defined() {
    let root = parse(MODEL_DESCRIPTION);
    let base = [
        "kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset",
    ];
    let mut units: BTreeMap<&str, HashSet<&str>> = BTreeMap::new();
    for u in root.child("UnitDefinitions").children_named("Unit") {
        let name = u.attr("name").unwrap();
        let bu = u.children_named("BaseUnit");
        assert!(bu.len() <= 1, "{name}: at most one BaseUnit");
        for b in &bu {
            for (k, v) in &b.attrs {
                assert!(
                    base.contains(&k.as_str()),
                    "{name}: unknown BaseUnit attribute {k}"
                );
                if k != "factor" && k != "offset" {
                    assert!(
                        v.parse::<i32>().is_ok_and(|e| e != 0),
                        "{name}: exponent {k}={v}"
                    );
                }
            }
        }
        let mut dus = HashSet::new();
        for du in u.children_named("DisplayUnit") {
            let d = du.attr("name").unwrap();
            let f: f64 = du.attr("factor").unwrap_or("1").parse().unwrap();
            assert!(f.is_finite() && f != 0.0, "{name}/{d}: factor {f}");
            assert!(dus.insert(d), "{name}: display unit {d} twice");
        }
        assert!(
            units.insert(name, dus).is_none(),
            "unit {name} defined twice"
        );
    }
    for sv in root
        .child("ModelVariables")
        .children_named("ScalarVariable")
    {
        let name = sv.attr("name").unwrap();
        let ty = &sv.children[0];
        if let Some(u) = ty.attr("unit") {
            let dus = units
                .get(u)
                .unwrap_or_else(|| panic!("{name}: unit {u} is not defined in UnitDefinitions"));
            if let Some(du) = ty.attr("displayUnit") {
                assert!(
                    dus.contains(du),
                    "{name}: display unit {du} is not defined for unit {u}"
                );
            }
        } else {
            assert!(
                ty.attr("displayUnit").is_none(),
                "{name}: displayUnit without unit"
            );
        }
    }
}

#[test]
fn model_structure_lists_exactly_the_outputs() {
    let root = parse(MODEL_DESCRIPTION);
    let outputs: Vec<String> = root
        .child("ModelVariables")
        .children_named("ScalarVariable")
        .iter()
        .enumerate()
        .filter(|(_, sv)| sv.attr("causality") == Some("output"))
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    assert!(!outputs.is_empty());
    let ms = root.child("ModelStructure");
    let names: Vec<&str> = ms.children.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(
        names,
        ["Outputs", "InitialUnknowns"],
        "no Derivatives in Co-Simulation without states exposed; no empty lists"
    );
    let listed = |list: &str| -> Vec<String> {
        ms.child(list)
            .children_named("Unknown")
            .iter()
            .map(|u| u.attr("index").unwrap().to_string())
            .collect()
    };
    assert_eq!(
        listed("Outputs"),
        outputs,
        "Outputs must list every output, in order, and nothing else"
    );
    for u in ms.child("Outputs").children_named("Unknown") {
        assert_eq!(
            u.attr("dependencies"),
            Some(""),
            "outputs have no direct feed-through"
        );
    }
    // FMI 2.0 section 2.2.8: outputs with initial approx/calculated (all of ours), calculated
    // parameters (none) and ME states/derivatives (none), in index order.
    assert_eq!(listed("InitialUnknowns"), outputs);
}

// ---- The structured naming grammar (FMI 2.0, section 2.2.9) ---------------------------------
//
// name            = identifier | "der(" identifier ["," unsignedInteger] ")"
// identifier      = B-name [arrayIndices] {"." B-name [arrayIndices]}
// B-name          = nondigit {digit | nondigit} | Q-name
// nondigit        = "_" | "a".."z" | "A".."Z"
// Q-name          = "'" (Q-char | escape) {Q-char | escape} "'"
// arrayIndices    = "[" unsignedInteger {"," unsignedInteger} "]"

fn structured_name(s: &str) -> bool {
    let Some(inner) = s.strip_prefix("der(") else {
        return identifier_all(s);
    };
    let Some(inner) = inner.strip_suffix(')') else {
        return false;
    };
    // A comma may also sit inside array indices or a Q-name: try the whole first.
    identifier_all(inner)
        || inner.rsplit_once(',').is_some_and(|(id, n)| {
            identifier_all(id) && !n.is_empty() && n.bytes().all(|c| c.is_ascii_digit())
        })
}

fn identifier_all(s: &str) -> bool {
    let b = s.as_bytes();
    let mut i = 0;
    loop {
        match b_name(b, i) {
            Some(j) => i = j,
            None => return false,
        }
        if i < b.len() && b[i] == b'[' {
            match array_indices(b, i) {
                Some(j) => i = j,
                None => return false,
            }
        }
        if i == b.len() {
            return true;
        }
        if b[i] != b'.' {
            return false;
        }
        i += 1;
    }
}

fn nondigit(c: u8) -> bool {
    c == b'_' || c.is_ascii_alphabetic()
}

/// End of the B-name starting at `i`.
fn b_name(b: &[u8], i: usize) -> Option<usize> {
    match b.get(i)? {
        &c if nondigit(c) => {
            let mut j = i + 1;
            while j < b.len() && (nondigit(b[j]) || b[j].is_ascii_digit()) {
                j += 1;
            }
            Some(j)
        }
        b'\'' => {
            let mut j = i + 1;
            let start = j;
            loop {
                match *b.get(j)? {
                    b'\'' if j > start => return Some(j + 1),
                    b'\\' => {
                        let e = *b.get(j + 1)?;
                        if !br#"'"?\abfnrtv"#.contains(&e) {
                            return None;
                        }
                        j += 2;
                    }
                    c if nondigit(c)
                        || c.is_ascii_digit()
                        || br##"!#$%&()*+,-./:;<>=?@[]^{}|~ "##.contains(&c) =>
                    {
                        j += 1
                    }
                    _ => return None,
                }
            }
        }
        _ => None,
    }
}

/// End of the `[int{,int}]` starting at `i` (which is `[`).
fn array_indices(b: &[u8], i: usize) -> Option<usize> {
    let mut j = i + 1;
    loop {
        let start = j;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        if j == start {
            return None;
        }
        match *b.get(j)? {
            b',' => j += 1,
            b']' => return Some(j + 1),
            _ => return None,
        }
    }
}

// ---- A small element tree over quick-xml ----------------------------------------------------

#[derive(Debug)]
struct Elem {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<Elem>,
}

impl Elem {
    fn attr(&self, k: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(a, _)| a == k)
            .map(|(_, v)| v.as_str())
    }
    fn child(&self, name: &str) -> &Elem {
        let mut it = self.children.iter().filter(|c| c.name == name);
        let c = it
            .next()
            .unwrap_or_else(|| panic!("<{}> has no <{name}>", self.name));
        assert!(
            it.next().is_none(),
            "<{}> has more than one <{name}>",
            self.name
        );
        c
    }
    fn children_named(&self, name: &str) -> Vec<&Elem> {
        self.children.iter().filter(|c| c.name == name).collect()
    }
}

fn elem(e: &quick_xml::events::BytesStart) -> Elem {
    let name = e.name().as_ref().to_string();
    let mut attrs = Vec::new();
    for a in e.attributes() {
        let a = a.unwrap_or_else(|err| panic!("bad attribute in <{name}>: {err}"));
        let k = a.key.as_ref().to_string();
        let v = a
            .normalized_value(quick_xml::XmlVersion::Explicit1_0)
            .unwrap()
            .into_owned();
        assert!(
            attrs.iter().all(|(x, _)| *x != k),
            "<{name}>: attribute {k} twice"
        );
        attrs.push((k, v));
    }
    Elem {
        name,
        attrs,
        children: Vec::new(),
    }
}

/// Parse with quick-xml, panicking on anything malformed; returns the root element.
fn parse(xml: &str) -> Elem {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    reader.config_mut().check_end_names = true;
    let mut stack: Vec<Elem> = vec![Elem {
        name: String::new(),
        attrs: Vec::new(),
        children: Vec::new(),
    }];
    loop {
        match reader
            .read_event()
            .unwrap_or_else(|e| panic!("XML error at {}: {e}", reader.error_position()))
        {
            Event::Start(e) => stack.push(elem(&e)),
            Event::Empty(e) => stack.last_mut().unwrap().children.push(elem(&e)),
            Event::End(_) => {
                let done = stack.pop().unwrap();
                stack
                    .last_mut()
                    .expect("unbalanced end tag")
                    .children
                    .push(done);
            }
            Event::Text(t) => assert!(
                t.as_ref().chars().all(char::is_whitespace),
                "unexpected text {t:?}"
            ),
            Event::Decl(d) => {
                assert_eq!(d.version().unwrap().as_ref(), "1.0");
                assert_eq!(d.encoding().unwrap().unwrap().as_ref(), "UTF-8");
            }
            Event::Comment(_) => {}
            Event::Eof => break,
            other => panic!("unexpected XML event {other:?}"),
        }
    }
    assert_eq!(stack.len(), 1, "unclosed elements");
    let mut doc = stack.pop().unwrap();
    assert_eq!(doc.children.len(), 1, "exactly one root element");
    doc.children.pop().unwrap()
}
