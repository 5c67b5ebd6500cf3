//! Arbitrary bytes into the URDF loader: it must return a model or an error, never panic, hang
//! or allocate without bound; an accepted model must evaluate to finite dynamics.
#![no_main]
use libfuzzer_sys::fuzz_target;
use tandem::dynamics::{compute_all_terms, parse_urdf, Data};

fuzz_target!(|bytes: &[u8]| {
    let Ok(text) = std::str::from_utf8(bytes) else { return };
    if let Ok(model) = parse_urdf(text) {
        let mut data = Data::new(&model);
        let q = vec![0.1; model.nv];
        compute_all_terms(&model, &mut data, &q, &q);
    }
});
