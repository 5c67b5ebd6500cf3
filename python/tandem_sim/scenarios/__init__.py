"""Scenarios that drive tandem's FMUs on the MuJoCo plants and write reports under build/reports/.

- `multiarm`: the cooperative impedance FMU MultiArmImpedance (Caccavale & Villani), issue 4.
"""
