//! Integration tests of the multi-point impedance controller (src/control/multi_point).

#![allow(
    clippy::needless_range_loop,
    clippy::too_many_arguments,
    clippy::type_complexity,
    clippy::useless_format
)]

mod alloc;
mod common;

mod allocation;
mod closed_loop;
mod fast_paths;
mod fig3;
mod kernels;
mod projector;
mod robustness;
mod spatial;

#[global_allocator]
static GLOBAL: alloc::CountingAllocator = alloc::CountingAllocator;
