//! The packed FMU (`target/fmu/DualRotorCasing.fmu`) as a third-party importer sees it: loaded
//! through the `fmi` crate (its own unzip, model description parser and shared library loader),
//! instantiated for Co-Simulation and stepped. Value references come from the parsed model
//! description, by name.
//!
//! The FMU is built by `scripts/build-fmu`, which the project's test command runs before
//! `cargo test`.

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::traits::{FmiImport, FmiStatus};

/// LP spool speed of the runs, rad/s.
const LP_SPEED: f64 = 314.159;
/// Speed ratio HP/LP (counter-rotation).
const ETA: f64 = -1.7;
/// Communication step, s.
const H: f64 = 1e-3;

/// Where `scripts/build-fmu` puts the FMU: `$CARGO_TARGET_DIR/fmu/` if set (relative to the
/// crate root when relative), else `target/fmu/` under the crate root.
fn fmu_path() -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .filter(|d| !d.is_empty())
        .map(|d| root.join(d))
        .unwrap_or_else(|| root.join("target"));
    target.join("fmu").join("DualRotorCasing.fmu")
}

fn load() -> Fmi2Import {
    let path = fmu_path();
    assert!(
        path.is_file(),
        "{} not found: run scripts/build-fmu first (the project's test command scripts/test \
         builds it before cargo test)",
        path.display()
    );
    let import: Fmi2Import = fmi::import::from_path(&path)
        .unwrap_or_else(|e| panic!("fmi::import::from_path({}): {e}", path.display()));
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(
        md.guid,
        dual_rotor_casing::vars::GUID,
        "{} is stale (its GUID is not this crate's): rebuild it with scripts/build-fmu",
        path.display()
    );
    let cs = md
        .co_simulation
        .as_ref()
        .expect("the FMU declares Co-Simulation");
    assert_eq!(cs.model_identifier, "DualRotorCasing");
    import
}

/// The value reference of the Real variable `name`, from the packed FMU's model description:
/// the importer's lookup by name, which knows nothing of the crate's own table
/// (`dual_rotor_casing::vars::by_name`, used by the in-process tests).
fn imported_vr(import: &Fmi2Import, name: &str) -> u32 {
    let var = import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|e| panic!("variable {name}: {e}"));
    assert!(
        matches!(var.elem, ScalarVariableElement::Real(_)),
        "{name} is not a Real"
    );
    var.value_reference
}

/// The value references the tests use.
struct Vars {
    lp_speed: u32,
    hp_speed: u32,
    /// `disc[1].ux`, `disc[1].uy`, `rub.normal_force`, `lp.angle`, `hp.angle`.
    outputs: [u32; 5],
}

const UX: usize = 0;
const UY: usize = 1;
const FN: usize = 2;
const LP_ANGLE: usize = 3;
const HP_ANGLE: usize = 4;

impl Vars {
    fn new(import: &Fmi2Import) -> Self {
        Self {
            lp_speed: imported_vr(import, "lp.speed"),
            hp_speed: imported_vr(import, "hp.speed"),
            outputs: [
                "disc[1].ux",
                "disc[1].uy",
                "rub.normal_force",
                "lp.angle",
                "hp.angle",
            ]
            .map(|n| imported_vr(import, n)),
        }
    }
}

/// A Co-Simulation instance and the importer's copy of its time.
struct Run {
    inst: InstanceCS,
    t: f64,
}

impl Run {
    /// Instantiate, set the spool speeds (LP `lp_speed`, HP `ETA * lp_speed`), set up the
    /// experiment from t = 0 without stop time, enter and exit initialisation.
    fn start(import: &Fmi2Import, v: &Vars, name: &str, lp_speed: f64) -> Self {
        Self::start_with(import, v, name, lp_speed, &[])
    }

    /// As [`Run::start`], also setting the Real parameters `params` (name, value) before
    /// initialisation.
    fn start_with(
        import: &Fmi2Import,
        v: &Vars,
        name: &str,
        lp_speed: f64,
        params: &[(&str, f64)],
    ) -> Self {
        let mut inst = import
            .instantiate_cs(name, false, false)
            .unwrap_or_else(|e| panic!("instantiate_cs({name}): {e}"));
        ok(
            inst.set_real(&[v.lp_speed, v.hp_speed], &[lp_speed, ETA * lp_speed]),
            "set_real(speeds)",
        );
        for &(p, x) in params {
            ok(
                inst.set_real(&[imported_vr(import, p)], &[x]),
                &format!("set_real({p})"),
            );
        }
        ok(inst.setup_experiment(None, 0.0, None), "setup_experiment");
        ok(
            inst.enter_initialization_mode(),
            "enter_initialization_mode",
        );
        ok(inst.exit_initialization_mode(), "exit_initialization_mode");
        Self { inst, t: 0.0 }
    }

    fn step(&mut self) {
        let r = self.inst.do_step(self.t, H, true);
        ok(r, &format!("do_step({}, {H})", self.t));
        self.t += H;
    }

    fn get(&mut self, vrs: &[u32]) -> Vec<f64> {
        let mut x = vec![f64::NAN; vrs.len()];
        ok(self.inst.get_real(vrs, &mut x), "get_real");
        x
    }

    /// `n` steps; the outputs after each.
    fn record(&mut self, v: &Vars, n: usize) -> Vec<Vec<f64>> {
        (0..n)
            .map(|_| {
                self.step();
                self.get(&v.outputs)
            })
            .collect()
    }
}

/// A call that must succeed with status OK (not Warning).
fn ok(r: Result<Fmi2Res, Fmi2Error>, what: &str) {
    match r {
        Ok(Fmi2Res::OK) => {}
        other => panic!("{what}: {other:?}, expected Ok(OK)"),
    }
}

/// A call that must be refused with fmi2Error (not Discard, not Fatal, not a crash).
fn is_error<T: std::fmt::Debug>(r: Result<T, Fmi2Error>, what: &str) {
    assert!(
        matches!(r, Err(Fmi2Error::Error)),
        "{what}: {r:?}, expected Err(Error)"
    );
}

/// The bit patterns of a row of outputs, for exact comparison (NaN-safe, sign of zero kept).
fn row_bits(row: &[f64]) -> Vec<u64> {
    row.iter().map(|x| x.to_bits()).collect()
}

fn bits(rec: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rec.iter().map(|row| row_bits(row)).collect()
}

#[test]
fn steps_200_ms_with_finite_moving_outputs_and_exact_spool_angles() {
    let import = load();
    let v = Vars::new(&import);
    let mut run = Run::start(&import, &v, "run", LP_SPEED);
    let before = run.get(&v.outputs);
    assert!(before.iter().all(|x| x.is_finite()), "{before:?}");
    let rec = run.record(&v, 200);
    assert!((run.t - 0.2).abs() < 1e-12, "t = {}", run.t);
    for (k, row) in rec.iter().enumerate() {
        assert!(
            row.iter().all(|x| x.is_finite()),
            "step {}: non-finite output {row:?}",
            k + 1
        );
    }
    let last = rec.last().unwrap();
    for (i, speed) in [(LP_ANGLE, LP_SPEED), (HP_ANGLE, ETA * LP_SPEED)] {
        let expect = speed * run.t;
        assert!(
            (last[i] - expect).abs() <= 1e-9 * expect.abs(),
            "spool angle {} at t = {}, expected speed * t = {expect}",
            last[i],
            run.t
        );
    }
    // The unbalance drives the disc off its rest position, and it keeps moving.
    let r = last[UX].hypot(last[UY]);
    assert!(r > 0.0, "disc 1 at rest: {last:?}");
    assert!(
        rec.windows(2).any(|w| w[0][UX] != w[1][UX]),
        "disc[1].ux never changes"
    );
    assert!(last[FN] >= 0.0, "normal force {} < 0", last[FN]);
    // The speeds read back as set.
    let speeds = run.get(&[v.lp_speed, v.hp_speed]);
    assert_eq!(speeds, [LP_SPEED, ETA * LP_SPEED]);
    ok(run.inst.terminate(), "terminate");
    let after = run.get(&v.outputs);
    assert_eq!(row_bits(&after), row_bits(last), "terminate moved outputs");
}

#[test]
fn fmu_state_round_trip_replays_bit_identically() {
    let import = load();
    let v = Vars::new(&import);
    let mut run = Run::start(&import, &v, "state", LP_SPEED);
    for _ in 0..100 {
        run.step();
    }
    assert!((run.t - 0.1).abs() < 1e-12, "t = {}", run.t);
    let at_save = run.get(&v.outputs);
    let t_save = run.t;
    let state = run.inst.get_fmu_state().expect("get_fmu_state");
    let first = run.record(&v, 50);

    ok(run.inst.set_fmu_state(&state).ok(), "set_fmu_state");
    run.t = t_save;
    assert_eq!(
        row_bits(&run.get(&v.outputs)),
        row_bits(&at_save),
        "set_fmu_state did not restore the outputs at t = 0.1 s"
    );
    let second = run.record(&v, 50);
    let ux = |rec: &[Vec<f64>]| rec.iter().map(|r| r[UX].to_bits()).collect::<Vec<_>>();
    assert_eq!(ux(&first), ux(&second), "disc[1].ux differs after restore");
    assert_eq!(bits(&first), bits(&second), "outputs differ after restore");
    assert!(
        first.windows(2).any(|w| w[0][UX] != w[1][UX]),
        "disc[1].ux constant over the 50 steps: the comparison would be vacuous"
    );

    // The same state serialised, deserialised into a fresh instance (never initialised) of
    // the same import, continues identically there too.
    let bytes = run
        .inst
        .serialize_fmu_state(&state)
        .expect("serialize_fmu_state");
    assert!(!bytes.is_empty());
    let mut other = Run {
        inst: import
            .instantiate_cs("restored", false, false)
            .expect("instantiate_cs"),
        t: t_save,
    };
    let copy = other
        .inst
        .deserialize_fmu_state(&bytes)
        .expect("deserialize_fmu_state");
    ok(other.inst.set_fmu_state(&copy).ok(), "set_fmu_state(copy)");
    let third = other.record(&v, 50);
    assert_eq!(
        bits(&first),
        bits(&third),
        "deserialised state continues differently"
    );
}

/// The round trip again, through contact onsets and releases: with a 10 um clearance disc 1
/// rubs the casing on and off between t = 0.1 s and 0.15 s.
#[test]
fn fmu_state_round_trip_through_rub_contact() {
    let import = load();
    let v = Vars::new(&import);
    let contact = import
        .model_description()
        .model_variable_by_name("rub.contact")
        .expect("variable rub.contact")
        .value_reference;
    let mut run = Run::start_with(&import, &v, "contact", LP_SPEED, &[("rub.clearance", 1e-5)]);
    for _ in 0..100 {
        run.step();
    }
    let t_save = run.t;
    let state = run.inst.get_fmu_state().expect("get_fmu_state");
    let mut flags = Vec::new();
    let mut first = Vec::new();
    for _ in 0..50 {
        run.step();
        first.push(run.get(&v.outputs));
        let mut b = [0];
        ok(run.inst.get_boolean(&[contact], &mut b), "get_boolean");
        flags.push(b[0] != 0);
    }
    for (k, (row, &touch)) in first.iter().zip(&flags).enumerate() {
        assert!(row.iter().all(|x| x.is_finite()), "step {k}: {row:?}");
        assert_eq!(
            touch,
            row[FN] > 0.0,
            "step {k}: rub.contact = {touch} but rub.normal_force = {}",
            row[FN]
        );
    }
    assert!(
        flags.iter().any(|&c| c) && flags.iter().any(|&c| !c),
        "no contact onset or release in the window: {flags:?}"
    );
    ok(run.inst.set_fmu_state(&state).ok(), "set_fmu_state");
    run.t = t_save;
    let second = run.record(&v, 50);
    assert_eq!(
        bits(&first),
        bits(&second),
        "replay through contact differs"
    );
}

#[test]
fn instances_side_by_side_are_independent_and_reproducible() {
    let import = load();
    let v = Vars::new(&import);
    let mut a = Run::start(&import, &v, "a", LP_SPEED);
    let mut b = Run::start(&import, &v, "b", 0.6 * LP_SPEED);
    let mut c = Run::start(&import, &v, "c", LP_SPEED);
    let (mut ra, mut rb, mut rc) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..100 {
        a.step();
        b.step();
        c.step();
        ra.push(a.get(&v.outputs));
        rb.push(b.get(&v.outputs));
        rc.push(c.get(&v.outputs));
    }
    assert_eq!(bits(&ra), bits(&rc), "same inputs, different results");
    let (la, lb) = (ra.last().unwrap(), rb.last().unwrap());
    assert!(
        la[UX] != lb[UX] && la[UY] != lb[UY],
        "different speeds, same disc motion: {la:?} vs {lb:?}"
    );
    let expect = 0.6 * LP_SPEED * b.t;
    assert!(
        (lb[LP_ANGLE] - expect).abs() <= 1e-9 * expect,
        "b's lp.angle {} is not its own speed * t = {expect}",
        lb[LP_ANGLE]
    );
}

#[test]
fn bad_calls_return_error_status() {
    let import = load();
    let v = Vars::new(&import);
    let md = import.model_description();
    let unknown = md
        .get_model_variables()
        .map(|s| s.value_reference)
        .max()
        .unwrap()
        + 1;

    // An unknown value reference: set and get are refused. The instance is then in the error
    // state (no more steps) until an earlier FMU state is restored.
    let mut run = Run::start(&import, &v, "unknown_vr", LP_SPEED);
    let mut reference = Run::start(&import, &v, "reference", LP_SPEED);
    for _ in 0..10 {
        run.step();
        reference.step();
    }
    let state = run.inst.get_fmu_state().expect("get_fmu_state");
    is_error(
        run.inst.set_real(&[unknown], &[1.0]),
        "set_real(unknown value reference)",
    );
    is_error(
        run.inst.set_real(&[v.lp_speed, u32::MAX], &[1.0, 2.0]),
        "set_real(u32::MAX)",
    );
    let mut x = [0.0];
    is_error(
        run.inst.get_real(&[unknown], &mut x),
        "get_real(unknown value reference)",
    );
    is_error(
        run.inst.do_step(run.t, H, true),
        "do_step in the error state",
    );
    ok(
        run.inst.set_fmu_state(&state).ok(),
        "set_fmu_state after error",
    );
    assert_eq!(
        run.get(&[v.lp_speed]),
        [LP_SPEED],
        "the refused set_real changed lp.speed"
    );
    let got = run.record(&v, 20);
    let want = reference.record(&v, 20);
    assert_eq!(bits(&got), bits(&want), "recovered run differs");

    // Bad communication steps, each on a fresh instance: negative, zero, NaN, infinite, and a
    // communication point that is not the FMU's time.
    let bad: [(f64, f64); 5] = [
        (0.0, -H),
        (0.0, 0.0),
        (0.0, f64::NAN),
        (0.0, f64::INFINITY),
        (0.5, H),
    ];
    for (k, (tc, h)) in bad.into_iter().enumerate() {
        let mut run = Run::start(&import, &v, &format!("bad_step_{k}"), LP_SPEED);
        is_error(
            run.inst.do_step(tc, h, true),
            &format!("do_step({tc}, {h})"),
        );
        // Reset brings it back to a fresh instance that runs normally.
        ok(run.inst.reset(), "reset");
        ok(
            run.inst
                .set_real(&[v.lp_speed, v.hp_speed], &[LP_SPEED, ETA * LP_SPEED]),
            "set_real after reset",
        );
        ok(
            run.inst.setup_experiment(None, 0.0, None),
            "setup_experiment",
        );
        ok(run.inst.enter_initialization_mode(), "enter_init");
        ok(run.inst.exit_initialization_mode(), "exit_init");
        run.t = 0.0;
        run.step();
        let out = run.get(&v.outputs);
        let expect = LP_SPEED * H;
        assert!(
            (out[LP_ANGLE] - expect).abs() <= 1e-9 * expect,
            "after reset: lp.angle {} vs {expect}",
            out[LP_ANGLE]
        );
    }

    // Bad sets after initialisation, each on a fresh instance: an output, a fixed
    // parameter, a non-finite input.
    let sets = [
        ("disc[1].ux", 1.0),
        ("disc[1].unbalance_phase", 0.5),
        ("lp.speed", f64::NAN),
        ("disc[1].unbalance", f64::INFINITY),
    ];
    for (k, (name, x)) in sets.into_iter().enumerate() {
        let mut run = Run::start(&import, &v, &format!("bad_set_{k}"), LP_SPEED);
        is_error(
            run.inst.set_real(&[imported_vr(&import, name)], &[x]),
            &format!("set_real({name} = {x}) after initialisation"),
        );
    }

    // A damaged serialised FMU state is refused, not restored.
    let mut run = Run::start(&import, &v, "serialised", LP_SPEED);
    for _ in 0..10 {
        run.step();
    }
    let state = run.inst.get_fmu_state().expect("get_fmu_state");
    let bytes = run
        .inst
        .serialize_fmu_state(&state)
        .expect("serialize_fmu_state");
    let n = bytes.len();
    let mut flipped = bytes.clone();
    flipped[n / 2] ^= 0x40;
    let damaged: [(&str, &[u8]); 4] = [
        ("empty", &[]),
        ("truncated", &bytes[..n - 1]),
        ("a flipped bit", &flipped),
        ("the first byte only", &bytes[..1]),
    ];
    for (what, b) in damaged {
        let mut fresh = import
            .instantiate_cs("damaged", false, false)
            .expect("instantiate_cs");
        is_error(
            fresh.deserialize_fmu_state(b).map(|_| ()),
            &format!("deserialize_fmu_state({what})"),
        );
    }
}
