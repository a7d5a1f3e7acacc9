"""fem_reference: the in-house 2D non-linear FEM solver (independent of MuJoCo and sms_mj).

A stub until its own issue; it must never import ``mujoco`` or ``sms_mj``.
"""
