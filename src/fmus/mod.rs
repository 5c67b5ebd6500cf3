//! The models exported as FMUs; each fills in the hooks of [`crate::fmi2`].
