//! Tests of `tandem::control::multi_arm` (Caccavale & Villani).

#![allow(clippy::needless_range_loop)]

mod controller;
mod fault;
mod ft_sensor;
mod grasp;
mod helpers;
mod impedance;
mod inner_loop;
mod joint_torque;
mod kernel;
mod observer;
mod operating_point;
mod orientation;
mod plant;
mod safety;
mod trajectory;
mod tuning;
