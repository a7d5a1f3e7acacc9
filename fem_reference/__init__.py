"""fem_reference: the in-house 2D non-linear FEM solver that validates the MuJoCo models.

Total-Lagrangian planar FEM after the thesis (chapter 2, appendices B–F), independent of
MuJoCo and of ``sms_mj`` (it imports neither).  Modules: :mod:`.structure` (the versioned
TOML format), :mod:`.elements` (one element per module), :mod:`.assembly`, :mod:`.static`
(Newton load control, displacement control, arc-length), :mod:`.dynamic` (Radau/BDF,
HHT-α/Newmark), :mod:`.modal`, :mod:`.excitation` (deck motion), :mod:`.validation`.
"""
__version__ = "0.1.0"
