#[path = "elements.rs"]
#[allow(dead_code)]
mod el;
