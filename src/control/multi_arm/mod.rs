//! Cooperative multi-arm impedance control (Caccavale & Villani).
