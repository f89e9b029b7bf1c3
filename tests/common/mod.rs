#![allow(dead_code)]
pub mod analytic;
pub mod eigen;
