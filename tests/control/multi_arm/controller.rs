//! The controller end to end: configuration, validation, closed loop on the Rust plant.

use super::helpers::default_config;
use super::plant::{default_guesses, Plant};
use tandem::dynamics::spatial::Vec3;

#[test]
fn ik_smoke() {
    let cfg = default_config();
    let plant = Plant::from_config(&cfg, None, Vec3::new(0.6, 0.0, 0.5), &default_guesses());
    for a in &plant.arms {
        println!("q = {:?}", a.q);
    }
}
