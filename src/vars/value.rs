//! The value of a variable: what fmi2Get/fmi2Set carry, what the table holds as start values,
//! what FMU states store. Import-free, so that `build.rs` compiles it too.

use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    /// Integer and enumeration variables.
    Integer(i32),
    Boolean(bool),
    Str(String),
}

impl Value {
    /// The number of a Real value.
    pub fn real(&self) -> Option<f64> {
        match self {
            Value::Real(x) => Some(*x),
            Value::Integer(_) | Value::Boolean(_) | Value::Str(_) => None,
        }
    }
}

/// Messages show numbers plain for everyday magnitudes and scientific otherwise (1e12, 1e-9,
/// 1e300), strings quoted.
impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{}", Number(*x)),
            Value::Integer(x) => write!(f, "{x}"),
            Value::Boolean(x) => write!(f, "{x}"),
            Value::Str(x) => write!(f, "{x:?}"),
        }
    }
}

/// A number as messages show it: plain in [1e-3, 1e6) and for 0, scientific otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Number(pub f64);

impl fmt::Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages() {
        for (x, s) in [
            (0.0, "0"),
            (1e-4, "1e-4"),
            (1e10, "1e10"),
            (10000.0, "10000"),
            (-1e5, "-100000"),
            (1e300, "1e300"),
            (0.01, "0.01"),
        ] {
            assert_eq!(Value::Real(x).to_string(), s);
        }
        assert_eq!(Value::Str("a".into()).to_string(), "\"a\"");
    }
}
