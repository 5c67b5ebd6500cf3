//! Multi-point impedance control (Tsuji, Jazidie, Kaneko & Nagamachi).
