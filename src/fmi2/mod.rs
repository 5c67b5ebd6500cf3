//! Generic FMI 2.0 co-simulation layer: C ABI, state machine, variable table, model description.
