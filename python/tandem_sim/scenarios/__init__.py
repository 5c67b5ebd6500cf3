"""Scenarios that drive tandem's FMUs on the MuJoCo plants and write reports under build/reports/.

- `multipoint`: the multi-point impedance FMUs (Tsuji et al., Section 5 and more).
"""
