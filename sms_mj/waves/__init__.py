"""Wave impacts (thesis chapter 4): pulses, impact segmentation, synthetic sea states.

No MuJoCo here.  :mod:`.pulses` (half-sine, composite pulse, design pulses of table 4.5),
:mod:`.impacts` (conditioning and segmentation of deck records, section 4.3.1),
:mod:`.seastate` (seeded impact sequences after Savitsky & Brown).
"""
