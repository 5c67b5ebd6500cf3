//! Integration tests of `tandem::control`.

mod common;
mod multi_arm;
