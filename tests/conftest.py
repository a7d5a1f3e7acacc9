import os

from hypothesis import HealthCheck, settings

# CI runs reduced versions of the property studies with a fixed seed (derandomised: the same
# draws on every run, so a CI result is reproducible); SMS_MJ_FULL=1 runs the full, random ones.
FULL = os.environ.get("SMS_MJ_FULL") == "1"
settings.register_profile("ci", max_examples=25, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("full", max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("full" if FULL else "ci")
