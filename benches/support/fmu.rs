//! fmi2DoStep through the C ABI (filled in below).
#![allow(dead_code)]
pub fn available() -> Vec<String> {
    Vec::new()
}
pub struct DoStepCase;
impl DoStepCase {
    pub fn new(_: &str) -> Self {
        unimplemented!()
    }
}
impl super::Case for DoStepCase {
    fn step(&mut self) {}
    fn position(&self) -> usize {
        0
    }
    fn len(&self) -> usize {
        1
    }
}
