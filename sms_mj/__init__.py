"""sms-mj: shock-mitigating seats on a moving deck, simulated in MuJoCo."""
__version__ = "0.1.0"

G = 9.80665  # standard gravity, m/s² (used only to convert g-labelled input and output)
