#![allow(dead_code)]
pub mod analytic;
