//! Tests of `tandem::control::multi_arm` (Caccavale & Villani).

mod controller;
mod fault;
mod grasp;
mod helpers;
mod impedance;
mod inner_loop;
mod orientation;
mod plant;
mod trajectory;
