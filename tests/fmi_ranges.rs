//! Every Real parameter and input has a range, enforced when it is set: a value outside is an
//! fmi2Error whose message names the variable and the range; the bounds themselves are
//! accepted. The ranges are the `min` and `max` of `modelDescription.xml`.

mod common;

use common::fmi::{Fmu, W3000, logged};
use dual_rotor_casing::fmi2::ffi::Fmi2Status;
use dual_rotor_casing::vars::value::Number;
use dual_rotor_casing::vars::{Causality, Type, variables};

#[test]
fn huge_damping_and_bearing_stiffness_are_refused_naming_the_range() {
    for (name, needles) in [
        (
            "damping.alpha",
            &["fmi2SetReal", "`damping.alpha` = 1e300", "[0, 1000] 1/s"][..],
        ),
        (
            "bearing[1].kxx",
            &[
                "fmi2SetReal",
                "`bearing[1].kxx` = 1e300",
                "[1000, 1e10] N/m",
            ][..],
        ),
    ] {
        let f = Fmu::new(name);
        let m = f.mark();
        assert_eq!(f.set(name, 1e300), Fmi2Status::Error, "{name}");
        let log = f.since(m);
        assert!(logged(&log, Fmi2Status::Error, needles), "{log:?}");
        // The instance is in the error state until reset; then it runs as if nothing was set.
        assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Error);
        assert_eq!(f.reset(), Fmi2Status::Ok);
        assert_eq!(f.set("lp.speed", W3000), Fmi2Status::Ok);
        f.init(0.0, None);
        assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Ok);
    }
}

#[test]
fn every_real_parameter_and_input_accepts_its_bounds_and_nothing_beyond() {
    let f = Fmu::new("ranges");
    let reals = variables()
        .iter()
        .filter(|s| s.ty == Type::Real && s.causality != Causality::Output);
    let mut n = 0;
    for s in reals {
        let (min, max) = s.range.unwrap_or_else(|| panic!("{} has no range", s.name));
        for x in [min, max] {
            assert_eq!(f.set(&s.name, x), Fmi2Status::Ok, "{} = {x}", s.name);
        }
        let beyond = [max + max.abs().max(1.0), min - min.abs().max(1.0)];
        for x in beyond {
            let m = f.mark();
            assert_eq!(f.set(&s.name, x), Fmi2Status::Error, "{} = {x}", s.name);
            let range = format!("[{}, {}]", Number(min), Number(max));
            let needles = [s.name.as_str(), range.as_str()];
            assert!(
                logged(&f.since(m), Fmi2Status::Error, &needles),
                "{:?}",
                f.since(m)
            );
            assert_eq!(f.reset(), Fmi2Status::Ok);
        }
        n += 1;
    }
    assert!(n > 40, "{n} Real parameters and inputs");
}
